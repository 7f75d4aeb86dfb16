# libFuzzer targets, one per codec: fuzz_<codec> in bin/. Needs clang (-fsanitize=fuzzer).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "MAGCAL_BUILD_FUZZ needs clang (CXX=clang++); fuzz targets skipped")
  return()
endif()
set(MAGCAL_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
# The codecs are rebuilt with the sanitizers so that errors inside them are caught too.
file(GLOB MAGCAL_FUZZ_CODEC_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/device/codecs/*.cpp)
add_library(magcal_codecs_fuzz STATIC ${MAGCAL_FUZZ_CODEC_SOURCES})
target_link_libraries(magcal_codecs_fuzz PUBLIC magcal_common)
target_compile_options(magcal_codecs_fuzz PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

add_custom_target(magcal_fuzzers)
foreach(codec xsens motioncal nmea mahrs)
  add_executable(fuzz_${codec} fuzz_${codec}.cpp)
  target_link_libraries(fuzz_${codec} PRIVATE magcal_codecs_fuzz)
  target_compile_options(fuzz_${codec} PRIVATE ${MAGCAL_FUZZ_FLAGS})
  target_link_options(fuzz_${codec} PRIVATE ${MAGCAL_FUZZ_FLAGS})
  add_dependencies(magcal_fuzzers fuzz_${codec})
endforeach()
