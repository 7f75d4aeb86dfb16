# tests/ui: QTest programs, one per ui_*_test.cpp, run under Xvfb by ./magcal.sh test.
# Screenshots go to $MAGCAL_TEST_OUTPUT (or a temporary folder).
file(GLOB ui_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui_*_test.cpp)
foreach(source ${ui_tests})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/ui_test_support.cpp)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE magcal_ui Qt5::Test ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
  target_compile_definitions(${name} PRIVATE
    MAGCAL_TEST_DATA_DIR="${MAGCAL_TEST_DATA_DIR}" MAGCAL_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  add_test(NAME ${name} COMMAND ${name})
  # RUN_SERIAL: the wizard collects in real time; sharing the 2 cores with other tests slows it.
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 LABELS gui RUN_SERIAL TRUE
    ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=900000")
endforeach()
# The soak test can sample the GUI thread's stack during a stall (MAGCAL_STALL_TRACE).
target_sources(ui_live_soak_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/stall_sampler.cpp
                                         ${CMAKE_CURRENT_SOURCE_DIR}/proc_stat.cpp)
# The report test runs `magcal report` (and simulate, fit) and renders its PDFs with pdftoppm.
add_dependencies(ui_report_pdf_test magcal)
# The export test compares the workstation's files with `magcal export`'s.
add_dependencies(ui_export_test magcal)
# The wizard's full-disk test fails chosen files with ENOSPC/EIO through the test-only LD_PRELOAD
# shim (tests/app/CMakeLists.txt), loading it by re-running itself.
if(TARGET fail_io_preload)
  add_dependencies(ui_wizard_full_disk_test fail_io_preload)
  target_compile_definitions(ui_wizard_full_disk_test PRIVATE
    MAGCAL_FAIL_IO_PRELOAD="$<TARGET_FILE:fail_io_preload>")
endif()
