# MagCal Workstation: magnetometer calibration and heading correction for micro-AHRS units.
# Dependencies point one way: app -> ui -> device -> core.
cmake_minimum_required(VERSION 3.22)
# C is declared because Debian's VTK package pulls in MPI::MPI_C (see README, "Known traps").
project(MagCalWorkstation VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MAGCAL_BUILD_GUI "Build the Qt/VTK workstation (ui/ and magcal-workstation)" ON)
option(MAGCAL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MAGCAL_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(MAGCAL_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)

# Sanitizer trees (./magcal.sh sanitize): "address" = ASan + UBSan, "thread" = TSan. Every target
# of the tree is instrumented so that errors in the libraries are caught, not only in the tests.
set(MAGCAL_SANITIZE "" CACHE STRING "Sanitizer build: empty, address (ASan+UBSan) or thread (TSan)")
# libFuzzer targets (magcal_fuzzers) live in an ASan tree built by clang: every library gets the
# coverage instrumentation too, so one cold build serves the fuzzers and the ASan test run.
if(MAGCAL_BUILD_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  if(MAGCAL_SANITIZE STREQUAL "thread")
    message(FATAL_ERROR "MAGCAL_BUILD_FUZZ needs MAGCAL_SANITIZE=address (or empty), not thread")
  endif()
  set(MAGCAL_SANITIZE address)
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(MAGCAL_FUZZ_FLAGS -fsanitize=fuzzer)
  add_custom_target(magcal_fuzzers)
endif()
if(MAGCAL_SANITIZE STREQUAL "address")
  set(MAGCAL_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined)
elseif(MAGCAL_SANITIZE STREQUAL "thread")
  set(MAGCAL_SANITIZE_FLAGS -fsanitize=thread)
elseif(NOT MAGCAL_SANITIZE STREQUAL "")
  message(FATAL_ERROR "MAGCAL_SANITIZE must be empty, address or thread, not '${MAGCAL_SANITIZE}'")
endif()
if(MAGCAL_SANITIZE_FLAGS)
  add_compile_options(${MAGCAL_SANITIZE_FLAGS} -fno-omit-frame-pointer)
  add_link_options(${MAGCAL_SANITIZE_FLAGS})
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SERIALPORT REQUIRED IMPORTED_TARGET libserialport)

if(MAGCAL_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Charts Concurrent PrintSupport Svg Test LinguistTools)
  find_package(MPI COMPONENTS C)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel FiltersSources FiltersCore InteractionStyle InteractionWidgets
    RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType GUISupportQt)
endif()

# Where the project's data lives, so tests and programs find it without ../shared.
set(MAGCAL_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/tests/data)
set(MAGCAL_RESOURCES_DIR ${PROJECT_SOURCE_DIR}/resources)

# Each layer is added once its folder has a CMakeLists.txt.
macro(magcal_add_layer dir)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endmacro()
magcal_add_layer(core)
magcal_add_layer(device)
if(MAGCAL_BUILD_GUI)
  magcal_add_layer(ui)
endif()
magcal_add_layer(app)

if(MAGCAL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  magcal_add_layer(tests)
endif()
if(MAGCAL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  magcal_add_layer(bench)
endif()

add_subdirectory(packaging)
