# libFuzzer targets, one per codec, and the recording reader: fuzz_<name> in bin/. Needs clang; the
# flags and magcal_fuzzers come from the top-level CMakeLists.txt, which instruments every library
# of the tree (the codecs included) for coverage, ASan and UBSan.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "MAGCAL_BUILD_FUZZ needs clang (CXX=clang++); fuzz targets skipped")
  return()
endif()
foreach(codec xsens motioncal nmea mahrs)
  add_executable(fuzz_${codec} fuzz_${codec}.cpp)
  target_link_libraries(fuzz_${codec} PRIVATE magcal_codecs)
  target_compile_options(fuzz_${codec} PRIVATE ${MAGCAL_FUZZ_FLAGS})
  target_link_options(fuzz_${codec} PRIVATE ${MAGCAL_FUZZ_FLAGS})
  add_dependencies(magcal_fuzzers fuzz_${codec})
endforeach()

# The recording reader alone: the fuzzer needs none of the transports or threads of magcal_device.
add_library(magcal_recording_reader_fuzz STATIC
            ${PROJECT_SOURCE_DIR}/device/recording/recording_reader.cpp)
target_link_libraries(magcal_recording_reader_fuzz PUBLIC magcal_common
                      nlohmann_json::nlohmann_json)
add_executable(fuzz_recording fuzz_recording.cpp)
target_link_libraries(fuzz_recording PRIVATE magcal_recording_reader_fuzz)
target_compile_options(fuzz_recording PRIVATE ${MAGCAL_FUZZ_FLAGS})
target_link_options(fuzz_recording PRIVATE ${MAGCAL_FUZZ_FLAGS})
add_dependencies(magcal_fuzzers fuzz_recording)
