# magcal_export: a calibration file in the formats autopilots, firmware and MATLAB read
# (docs/calibration-file.md, "Exports"). Every *.cpp here is built.
file(GLOB MAGCAL_EXPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(magcal_export STATIC ${MAGCAL_EXPORT_SOURCES})
target_link_libraries(magcal_export PUBLIC magcal_common magcal_io)
