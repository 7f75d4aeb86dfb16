# The file-parser fuzzers (core/fuzz, device/fuzz/fuzz_recording.cpp), built by clang in their own
# ASan tree (./magcal.sh: build-asan/bin, exported as MAGCAL_FUZZ_DIR). Each fuzzes for a fixed time from
# seeds taken from tests/data, and every crash input kept in a crashes/<target>/ folder is replayed.
# Both are skipped (77) when the fuzzers are not built.
set(MAGCAL_FUZZ_DEFAULT_DIR ${CMAKE_BINARY_DIR}-asan/bin)
set(MAGCAL_FUZZ_SECONDS 20 CACHE STRING "How long each file-parser fuzzer runs in the tests (s)")
set(run ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh)

# magcal_add_fuzz_test(TARGET CRASHES folder SEEDS folders-or-files...)
function(magcal_add_fuzz_test target)
  cmake_parse_arguments(ARG "" "CRASHES" "SEEDS" ${ARGN})
  add_test(NAME ${target} COMMAND sh ${run} fuzz ${MAGCAL_FUZZ_DEFAULT_DIR} ${target}
                                     ${MAGCAL_FUZZ_SECONDS} ${ARG_SEEDS})
  math(EXPR limit "${MAGCAL_FUZZ_SECONDS} + 120")
  set_tests_properties(${target} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${limit} LABELS fuzz)
  if(EXISTS ${ARG_CRASHES})
    add_test(NAME ${target}_regressions
             COMMAND sh ${run} replay ${MAGCAL_FUZZ_DEFAULT_DIR} ${target} ${ARG_CRASHES})
    set_tests_properties(${target}_regressions PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
                                                          LABELS fuzz)
  endif()
endfunction()

set(data ${MAGCAL_TEST_DATA_DIR})
set(core ${PROJECT_SOURCE_DIR}/core/fuzz)
magcal_add_fuzz_test(fuzz_sample_file CRASHES ${core}/crashes/sample_file
  SEEDS ${data}/ck-explorer/acc_mag_log.csv ${data}/xio-fusion/sensor_data.csv
        ${data}/broad/01_undisturbed_slow_rotation_A_28p57Hz.csv ${core}/seeds/sample_file)
magcal_add_fuzz_test(fuzz_heading_csv CRASHES ${core}/crashes/heading_csv
  SEEDS ${core}/seeds/heading_csv)
magcal_add_fuzz_test(fuzz_calibration_json CRASHES ${core}/crashes/calibration_json
  SEEDS ${core}/seeds/calibration_json)
magcal_add_fuzz_test(fuzz_heading_model CRASHES ${core}/crashes/heading_model
  SEEDS ${core}/seeds/heading_model)
magcal_add_fuzz_test(fuzz_session_json CRASHES ${core}/crashes/session_json
  SEEDS ${core}/seeds/session_json)
magcal_add_fuzz_test(fuzz_recording CRASHES ${PROJECT_SOURCE_DIR}/device/fuzz/crashes/recording
  SEEDS ${PROJECT_SOURCE_DIR}/device/fuzz/seeds/recording)
