# magcal_calibration: error model, fitters, quality and verdict. Every *.cpp here is built, so
# files added by others (coverage, sample acceptance) join without editing this list.
file(GLOB MAGCAL_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(magcal_calibration STATIC ${MAGCAL_CALIBRATION_SOURCES})
target_link_libraries(magcal_calibration PUBLIC magcal_common)
if(TARGET magcal_geomag)
  target_link_libraries(magcal_calibration PUBLIC magcal_geomag)
endif()
