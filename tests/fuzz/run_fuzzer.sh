#!/bin/sh
# Runs one libFuzzer target from the ASan tree (./magcal.sh builds it in build-asan/bin and exports
# MAGCAL_FUZZ_DIR). Exit 77 (ctest: skipped) when the target is not built.
#   run_fuzzer.sh fuzz DIR TARGET SECONDS SEED...  fuzz for SECONDS from the seeds (folders, whose
#       files are copied, or files, of which the first 4 KiB are taken: tests/data holds large CSVs)
#   run_fuzzer.sh replay DIR TARGET FOLDER        run every input of FOLDER once (crash regressions)
# A crash leaves its input in $MAGCAL_TEST_OUTPUT/fuzz-crashes/: add it to the target's crashes/.
set -u
mode=$1 dir=${MAGCAL_FUZZ_DIR:-$2} target=$3
shift 3
f="$dir/$target"
[ -x "$f" ] || { echo "no $f: fuzzer not built"; exit 77; }
if [ "$mode" = replay ]; then
  # Files one by one: a folder argument would make libFuzzer fuzz and write into it.
  set -- "$1"/*
  [ -e "$1" ] || { echo "no regression inputs"; exit 0; }
  exec "$f" -rss_limit_mb=2048 -malloc_limit_mb=512 -timeout=10 "$@"
fi
seconds=$1
shift
out=${MAGCAL_TEST_OUTPUT:-${TMPDIR:-/tmp}}/fuzz-crashes
mkdir -p "$out"
corpus=$(mktemp -d) || exit 1
n=0
for seed in "$@"; do
  if [ -d "$seed" ]; then
    cp "$seed"/* "$corpus"/
  else
    n=$((n + 1))
    head -c 4096 "$seed" >"$corpus/head$n-$(basename "$seed")"
  fi
done
"$f" "$corpus" -max_total_time="$seconds" -rss_limit_mb=2048 -malloc_limit_mb=512 -timeout=10 \
  -print_final_stats=1 -artifact_prefix="$out/$target-"
rc=$?
rm -rf "$corpus"
[ $rc -eq 0 ] || echo "crash input kept in $out/ (add it to the target's crashes/ folder)"
exit $rc
