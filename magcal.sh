#!/usr/bin/env bash
# MagCal Workstation: one script for set-up, build, tests and the demo.
#   ./magcal.sh setup   install the Debian packages the build needs (idempotent, quiet when present)
#   ./magcal.sh build   Release build into build/, programs in build/bin/
#   ./magcal.sh test    setup + build + every test (GUI tests under Xvfb) and the fuzzers
#   ./magcal.sh demo    setup + build + open the workstation on the simulated AHRS and reference IMU
#   ./magcal.sh bench   setup + build + run the benchmarks in bench/
#   ./magcal.sh package setup + build + the Debian package (cpack -G DEB) in build/
#   ./magcal.sh sanitize  ASan+UBSan build and tests (build-asan/), TSan on threaded tests (build-tsan/)
set -euo pipefail
cd "$(dirname "$0")"
ROOT=$(pwd)
BUILD_DIR=${MAGCAL_BUILD_DIR:-$ROOT/build}

# Debian 12 package names; each line says why it is needed.
PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config  # toolchain; ccache keeps rebuilds short
  libeigen3-dev            # linear algebra of every fitter and filter
  nlohmann-json3-dev       # calibration files and JSON output
  libssl-dev               # SHA-256 (libcrypto) of input files in calibration provenance
  libserialport-dev        # real serial ports: listing with USB details, configuration
  libgtest-dev libgmock-dev libbenchmark-dev  # tests and benchmarks
  qtbase5-dev qttools5-dev qttools5-dev-tools libqt5charts5-dev libqt5svg5-dev libqt5opengl5-dev  # GUI
  libvtk9-qt-dev libvtk9-dev libopenmpi-dev   # 3-D view (Debian's VTK references MPI)
  xvfb xauth libgl1-mesa-dri  # GUI tests and screenshots without a display
  x11-utils                # xwininfo: the package test sees the installed workstation's window
  fonts-wqy-microhei       # CJK glyphs for the Simplified Chinese user interface
  poppler-utils            # pdftoppm, pdftotext: the report test renders every PDF page
  clang libclang-rt-14-dev    # libFuzzer targets for the protocol codecs
  libsqlite3-dev libpq-dev    # calibration history: embedded SQLite file, or a shared PostgreSQL
  postgresql               # a real server for the history tests (a private cluster, see test_postgres_start)
)

# ccache hits across clones of the repository (CI builds a fresh clone in another folder).
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$ROOT}
export CCACHE_NOHASHDIR=1

log() { printf '[magcal] %s\n' "$*" >&2; }

need_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

cmd_setup() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then return 0; fi
  log "installing ${#missing[@]} Debian packages: ${missing[*]}"
  need_root env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  need_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

cmd_build() {
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  if [ ! -f "$BUILD_DIR/build.ninja" ]; then
    cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" ${MAGCAL_CMAKE_ARGS:-}
  fi
  cmake --build "$BUILD_DIR" -j "$(nproc)"
}

cmd_fuzz_build() {
  # The codec and file-parser fuzzers are built by clang in the ASan tree (see cmd_sanitize).
  sanitize_configure "$BUILD_DIR-asan" address
  cmake --build "$BUILD_DIR-asan" -j "$(nproc)" --target magcal_fuzzers
}

# --- sanitizers (./magcal.sh sanitize) ---
# ASan + UBSan over core, device, app and their tests (GUI and benchmarks off), then TSan over the
# tests that run threads (reader threads, recorder, simulator, pty/tcp transports, CLI stream/record).
# -O1 -g1 keeps the cold build short; assertions stay on. Reports stop at the first error.
SANITIZE_TSAN_TESTS=(device_stream_test device_transport_pty_test device_transport_tcp_test
  device_simulator_test device_writeback_test device_stream_backlog_test device_xsens_connect_test
  device_recorder_full_disk_test core_neural_mlp_test cli_stream_e2e_test cli_stream_record_test
  cli_writecal_e2e_test)

# Cases left out of the ASan run: they repeat, many times over, code that other cases run under
# ASan too, and take longer than MAGCAL_SANITIZE_TEST_TIMEOUT there. FamilyBar trains and judges
# all 9 members on 3 seeds (40 s in the release tree, over 300 s under ASan at load 3); each member's
# own case (Members/Family.*, about 40 s under ASan) stays in.
SANITIZE_ASAN_SKIP='^core_evaluation_family_test[.]FamilyBar[.]'

# The ASan tree is built by clang and holds the libFuzzer targets too (one cold build for both);
# the TSan tree by gcc.
sanitize_configure() { # dir kind
  [ -f "$1/build.ninja" ] && return 0
  local compilers=(CC=gcc CXX=g++) fuzz=OFF
  if [ "$2" = address ]; then compilers=(CC=clang CXX=clang++); fuzz=ON; fi
  env "${compilers[@]}" cmake -S "$ROOT" -B "$1" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DCMAKE_C_FLAGS_DEBUG="-O1 -g1" -DMAGCAL_SANITIZE="$2" \
    -DMAGCAL_BUILD_FUZZ=$fuzz -DMAGCAL_BUILD_GUI=OFF -DMAGCAL_BUILD_BENCH=OFF \
    $(command -v ccache >/dev/null && echo -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
}

cmd_sanitize() {
  local asan="$BUILD_DIR-asan" tsan="$BUILD_DIR-tsan"
  export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=0:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:print_summary=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1:report_error_type=1}
  export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:history_size=4}
  export MAGCAL_TEST_OUTPUT=${MAGCAL_TEST_OUTPUT:-$BUILD_DIR/test-output}
  mkdir -p "$MAGCAL_TEST_OUTPUT"
  log "AddressSanitizer + UndefinedBehaviorSanitizer: $asan"
  sanitize_configure "$asan" address
  cmake --build "$asan" -j "$(nproc)"
  ctest --test-dir "$asan" -L "^sanitize$" -E "$SANITIZE_ASAN_SKIP" --output-on-failure -j 2
  log "ThreadSanitizer (threaded tests only): $tsan"
  sanitize_configure "$tsan" thread
  cmake --build "$tsan" -j "$(nproc)" --target magcal magcal-sim "${SANITIZE_TSAN_TESTS[@]}"
  local only
  only=$(IFS='|'; echo "${SANITIZE_TSAN_TESTS[*]}")
  ctest --test-dir "$tsan" -L "^sanitize$" -R "^($only)[.]" --output-on-failure -j 2
}

cmd_package() {
  # cpack in the build tree, so `test` reuses the build; GUI, icons and man pages included.
  (cd "$BUILD_DIR" && cpack -G DEB >&2)
  log "package: $(ls -t "$BUILD_DIR"/magcal-workstation_*.deb | head -n 1)"
}

# The history tests' PostgreSQL: a private, throw-away cluster on a Unix socket in a temporary
# folder (no TCP port, no system service touched). PostgreSQL refuses to run as root, so as root
# the server runs as the 'postgres' user the Debian package creates. Exports MAGCAL_TEST_PG; if it
# cannot start, the PostgreSQL tests skip on a developer machine and fail in CI (CI=true).
PG_TEST_DIR=""
PG_TEST_BIN=""
test_postgres_start() {
  [ -n "${MAGCAL_TEST_PG:-}" ] && return 0
  PG_TEST_BIN=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1)
  if [ -z "$PG_TEST_BIN" ] || [ ! -x "$PG_TEST_BIN/initdb" ]; then
    log "PostgreSQL server not installed: history tests run on SQLite only"
    return 1
  fi
  local as=()
  PG_TEST_DIR=$(mktemp -d /tmp/magcal-pg.XXXXXX)
  if [ "$(id -u)" -eq 0 ]; then
    as=(runuser -u postgres --)
    chown postgres "$PG_TEST_DIR"
  fi
  "${as[@]}" "$PG_TEST_BIN/initdb" -D "$PG_TEST_DIR/data" -U magcal --auth=trust -E UTF8 >"$PG_TEST_DIR/initdb.log" 2>&1 &&
    "${as[@]}" "$PG_TEST_BIN/pg_ctl" -D "$PG_TEST_DIR/data" -l "$PG_TEST_DIR/server.log" -w -t 60 \
      -o "-k $PG_TEST_DIR -c listen_addresses=''" start >/dev/null &&
    "${as[@]}" "$PG_TEST_BIN/createdb" -h "$PG_TEST_DIR" -U magcal magcal_test || {
    log "PostgreSQL test server did not start (logs in $PG_TEST_DIR)"
    return 1
  }
  export MAGCAL_TEST_PG="host=$PG_TEST_DIR user=magcal dbname=magcal_test"
  log "PostgreSQL test server running: MAGCAL_TEST_PG=\"$MAGCAL_TEST_PG\""
}

test_postgres_stop() {
  [ -n "$PG_TEST_DIR" ] || return 0
  local as=()
  [ "$(id -u)" -eq 0 ] && as=(runuser -u postgres --)
  "${as[@]}" "$PG_TEST_BIN/pg_ctl" -D "$PG_TEST_DIR/data" -m fast -w stop >/dev/null 2>&1 || true
  rm -rf "$PG_TEST_DIR"
}

cmd_test() {
  cmd_setup
  cmd_build
  # The package test (tests/packaging/test_package.sh) installs this .deb into a scratch root.
  if [ -x "$BUILD_DIR/bin/magcal-workstation" ]; then cmd_package; fi
  test_postgres_start || true
  trap test_postgres_stop EXIT
  cmd_fuzz_build
  export MAGCAL_FUZZ_DIR="$BUILD_DIR-asan/bin"
  export QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-xcb}
  export MAGCAL_TEST_OUTPUT=${MAGCAL_TEST_OUTPUT:-$BUILD_DIR/test-output}
  mkdir -p "$MAGCAL_TEST_OUTPUT"
  # Every test, GUI ones included, runs under a virtual X server with Mesa's software OpenGL.
  xvfb-run -a -s "-screen 0 1600x1000x24 +extension GLX" \
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j 2 --timeout 900
  # The sanitizer trees (ASan + UBSan over every core/device/app test, TSan over the threaded
  # ones) are part of every run, CI included. MAGCAL_TEST_SANITIZE=0 leaves them out of a quick
  # local run; `./magcal.sh sanitize` runs them alone.
  if [ "${MAGCAL_TEST_SANITIZE:-1}" != 0 ]; then cmd_sanitize; fi
}

cmd_demo() {
  cmd_setup
  cmd_build
  if [ -x "$BUILD_DIR/bin/magcal-workstation" ]; then
    if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
      log "no display found: starting the workstation under Xvfb (screenshots only)"
      exec xvfb-run -a -s "-screen 0 1600x1000x24 +extension GLX" "$BUILD_DIR/bin/magcal-workstation" --demo
    fi
    exec "$BUILD_DIR/bin/magcal-workstation" --demo
  fi
  log "the GUI is not built yet: running the CLI demo on simulated data instead"
  exec "$BUILD_DIR/bin/magcal" demo
}

cmd_bench() {
  cmd_setup
  cmd_build
  for b in "$BUILD_DIR"/bin/bench_*; do [ -x "$b" ] && "$b"; done
}

case "${1:-}" in
  setup) cmd_setup ;;
  build) cmd_setup; cmd_build ;;
  test) cmd_test ;;
  demo) cmd_demo ;;
  bench) cmd_bench ;;
  package) cmd_setup; cmd_build; cmd_package ;;
  sanitize) cmd_setup; cmd_sanitize ;;
  *) echo "usage: $0 setup|build|test|demo|bench|package|sanitize" >&2; exit 64 ;;
esac
