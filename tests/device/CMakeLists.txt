# Unit and pseudo-terminal tests of device/: each *_test.cpp is one binary (codec tests need only
# magcal_codecs; transport and simulator tests get magcal_device too).
if(TARGET magcal_codecs)
  set(device_test_libs magcal_codecs)
  if(TARGET magcal_device)
    list(APPEND device_test_libs magcal_device)
  endif()
  magcal_add_gtests_in_folder(${device_test_libs})
elseif(TARGET magcal_device)
  magcal_add_gtests_in_folder(magcal_device)
endif()

# libFuzzer targets are built by clang in the ASan tree (./magcal.sh: build-asan/bin, exported as
# MAGCAL_FUZZ_DIR). Each runs for a bounded time; skipped (77) when the binary is not there.
set(MAGCAL_FUZZ_DEFAULT_DIR ${CMAKE_BINARY_DIR}-asan/bin)
# Seeds (the worked frames) are copied to a scratch corpus so the source tree is never written.
foreach(codec xsens motioncal nmea mahrs)
  set(seeds ${PROJECT_SOURCE_DIR}/device/fuzz/seeds/${codec})
  add_test(NAME device_fuzz_${codec}
    COMMAND sh -c "d=\${MAGCAL_FUZZ_DIR:-${MAGCAL_FUZZ_DEFAULT_DIR}}; f=\"$d/fuzz_${codec}\"; \
[ -x \"$f\" ] || { echo \"no $f: fuzzer not built\"; exit 77; }; \
t=$(mktemp -d) && cp ${seeds}/* \"$t\"/ && \
\"$f\" \"$t\" -max_total_time=20 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1; \
rc=$?; rm -rf \"$t\"; exit $rc")
  set_tests_properties(device_fuzz_${codec} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS fuzz)
endforeach()
