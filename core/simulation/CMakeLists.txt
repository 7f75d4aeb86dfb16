# magcal_simulation: readings from a known error model and motion, with the truth beside them.
# Every *.cpp here is built (calibration scenarios, walks, turntables).
file(GLOB MAGCAL_SIMULATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(magcal_simulation STATIC ${MAGCAL_SIMULATION_SOURCES})
target_link_libraries(magcal_simulation PUBLIC magcal_common magcal_calibration)
# Walk and turntable scenarios use the heading frames; that module is added after this one.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../heading/CMakeLists.txt)
  target_link_libraries(magcal_simulation PUBLIC magcal_heading)
endif()
