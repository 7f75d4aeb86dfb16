# End-to-end tests of the command-line programs (they run build/bin/magcal and friends).
magcal_add_gtests_in_folder(magcal_core)
file(GLOB app_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${app_tests})
  get_filename_component(name ${source} NAME_WE)
  add_dependencies(${name} magcal)
  if(TARGET magcal-sim)
    add_dependencies(${name} magcal-sim)
  endif()
endforeach()

# Test-only LD_PRELOAD shim that fails writes to chosen files with EIO (tests/support/).
add_library(fail_io_preload MODULE ${PROJECT_SOURCE_DIR}/tests/support/fail_io_preload.c)
target_link_libraries(fail_io_preload PRIVATE ${CMAKE_DL_LIBS})
if(TARGET cli_io_error_test)
  add_dependencies(cli_io_error_test fail_io_preload)
  target_compile_definitions(cli_io_error_test PRIVATE
    MAGCAL_FAIL_IO_PRELOAD="$<TARGET_FILE:fail_io_preload>")
endif()
