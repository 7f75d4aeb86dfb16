# magcal_io: tables with line numbers, magnetometer file formats, the calibration file (JSON).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of input files (Debian libssl-dev)
add_library(magcal_io STATIC table.cpp magnetometer_reader.cpp calibration_file.cpp json_text.cpp sha256.cpp
                             atomic_write.cpp imu_csv.cpp)
target_link_libraries(magcal_io PUBLIC magcal_common magcal_calibration nlohmann_json::nlohmann_json
                      PRIVATE OpenSSL::Crypto)
# magcal_session: the workstation's session file (JSON), Qt-free so the report library, the CLI and
# fuzz_session_json read it. Its own library: it needs magcal_evaluation, which links magcal_io.
add_library(magcal_session STATIC session_file.cpp)
target_link_libraries(magcal_session PUBLIC magcal_io magcal_evaluation)
