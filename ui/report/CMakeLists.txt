# ui/report: the calibration report (model, vector charts, PDF and HTML) with Qt Gui and Svg only:
# no widgets, no VTK, so the magcal CLI links it too (`magcal report`). It reads sessions through
# magcal_session (core/io/session_file.cpp).
add_library(magcal_report STATIC
  report_model.cpp report_model.h
  report_document.cpp report_document.h
  report_charts.cpp report_charts.h
  report_render.cpp report_render.h
  core_messages.cpp core_messages.h ${CMAKE_CURRENT_SOURCE_DIR}/../session_file.h)
target_include_directories(magcal_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(magcal_report PUBLIC Qt5::Gui Qt5::Svg magcal_core magcal_session)
target_compile_definitions(magcal_report PRIVATE MAGCAL_VERSION="${PROJECT_VERSION}")
