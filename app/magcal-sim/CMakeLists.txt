# magcal-sim: the simulated micro-AHRS and Xsens reference on pseudo-terminals or TCP ports.
add_executable(magcal-sim main.cpp ${PROJECT_SOURCE_DIR}/app/magcal/arguments.cpp)
target_include_directories(magcal-sim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(magcal-sim PRIVATE magcal_device)
