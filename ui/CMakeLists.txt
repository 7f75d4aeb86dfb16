# ui/: Qt widgets, wizard pages, VTK views and charts on top of core/ and device/.
# VTK stays in the few *_vtk.cpp translation units behind pimpl headers, so most of the GUI
# compiles without VTK headers.
file(GLOB MAGCAL_UI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/wizard/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/wizard/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/live/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/live/*.h)
# The report library (ui/report/, Qt Gui + Svg only), so the magcal CLI can render reports without
# the widgets or VTK.
add_subdirectory(report)
add_library(magcal_ui STATIC ${MAGCAL_UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/ui/icons.qrc)
set_target_properties(magcal_ui PROPERTIES AUTOMOC ON AUTORCC ON AUTOUIC ON)
target_include_directories(magcal_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(magcal_ui PUBLIC
  Qt5::Widgets Qt5::Charts Qt5::Concurrent Qt5::PrintSupport Qt5::Svg magcal_report magcal_core
  PRIVATE ${VTK_LIBRARIES})
if(TARGET magcal_device)
  target_link_libraries(magcal_ui PUBLIC magcal_device)
endif()
target_compile_definitions(magcal_ui PUBLIC MAGCAL_RESOURCES_DIR="${MAGCAL_RESOURCES_DIR}")
vtk_module_autoinit(TARGETS magcal_ui MODULES ${VTK_LIBRARIES})

# Translations: .ts (Qt Linguist sources) -> .qm next to the programs, loaded at start-up.
file(GLOB MAGCAL_TS_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/ui/translations/*.ts)
set_source_files_properties(${MAGCAL_TS_FILES} PROPERTIES
  OUTPUT_LOCATION ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/translations)
qt5_add_translation(MAGCAL_QM_FILES ${MAGCAL_TS_FILES})
add_custom_target(magcal_translations ALL DEPENDS ${MAGCAL_QM_FILES})
add_dependencies(magcal_ui magcal_translations)
add_dependencies(magcal_report magcal_translations)
# `cmake --build <dir> --target magcal_lupdate` refreshes the .ts files from the sources (never in a
# normal build: it edits the source tree). -I lets lupdate read the headers the .cpp files include,
# without which it cannot resolve `magcal::ui::Class::` and files tr() under a wrong context.
add_custom_target(magcal_lupdate
  COMMAND Qt5::lupdate -I ${PROJECT_SOURCE_DIR} -locations none
          ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR}/app/magcal-workstation -ts ${MAGCAL_TS_FILES}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} VERBATIM)
