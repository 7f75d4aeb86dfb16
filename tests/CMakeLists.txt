# tests/: one folder per layer. Each test binary is registered with gtest_discover_tests.
# Tests find their data through the MAGCAL_TEST_DATA_DIR compile definition.
# magcal_add_gtest(NAME SOURCES... LIBS libs...): one GoogleTest binary, discovered into ctest.
set(MAGCAL_SANITIZE_TEST_TIMEOUT 300 CACHE STRING "Timeout (s) of one test case in a sanitizer tree")
function(magcal_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    MAGCAL_TEST_DATA_DIR="${MAGCAL_TEST_DATA_DIR}"
    MAGCAL_RESOURCES_DIR="${MAGCAL_RESOURCES_DIR}"
    MAGCAL_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  # In a sanitizer tree every test case carries the label sanitize and a shorter timeout
  # (a case that hangs under the sanitizer must fail, not hold CI for ten minutes).
  if(MAGCAL_SANITIZE)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_PREFIX "${name}."
      PROPERTIES TIMEOUT ${MAGCAL_SANITIZE_TEST_TIMEOUT} LABELS sanitize)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

# magcal_add_gtests_in_folder(LIBS...): every *_test.cpp of the calling folder is its own binary.
function(magcal_add_gtests_in_folder)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  foreach(source ${tests})
    get_filename_component(name ${source} NAME_WE)
    magcal_add_gtest(${name} SOURCES ${source} LIBS ${ARGN})
  endforeach()
endfunction()

foreach(layer core device app ui fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    if(NOT layer STREQUAL "ui" OR MAGCAL_BUILD_GUI)
      add_subdirectory(${layer})
    endif()
  endif()
endforeach()
