#!/usr/bin/env bash
# MagCal Workstation: one script for set-up, build, tests and the demo.
#   ./magcal.sh setup   install the Debian packages the build needs (idempotent, quiet when present)
#   ./magcal.sh build   Release build into build/, programs in build/bin/
#   ./magcal.sh test    setup + build + every test (GUI tests under Xvfb)
#   ./magcal.sh demo    setup + build + open the workstation on the simulated AHRS and reference IMU
#   ./magcal.sh bench   setup + build + run the benchmarks in bench/
#   ./magcal.sh package setup + build + the Debian package (cpack -G DEB) in build/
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
  # libFuzzer needs clang; the codec targets build alone in their own tree.
  local dir="$BUILD_DIR-fuzz"
  if [ ! -f "$dir/build.ninja" ]; then
    CC=clang CXX=clang++ cmake -S "$ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DMAGCAL_BUILD_GUI=OFF -DMAGCAL_BUILD_TESTS=OFF -DMAGCAL_BUILD_BENCH=OFF -DMAGCAL_BUILD_FUZZ=ON \
      $(command -v ccache >/dev/null && echo -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake --build "$dir" -j "$(nproc)" --target magcal_fuzzers
}

cmd_package() {
  # cpack in the build tree, so `test` reuses the build; GUI, icons and man pages included.
  (cd "$BUILD_DIR" && cpack -G DEB >&2)
  log "package: $(ls -t "$BUILD_DIR"/magcal-workstation_*.deb | head -n 1)"
}

cmd_test() {
  cmd_setup
  cmd_build
  # The package test (tests/packaging/test_package.sh) installs this .deb into a scratch root.
  if [ -x "$BUILD_DIR/bin/magcal-workstation" ]; then cmd_package; fi
  if [ -f "$ROOT/device/fuzz/CMakeLists.txt" ]; then
    cmd_fuzz_build
    export MAGCAL_FUZZ_DIR="$BUILD_DIR-fuzz/bin"
  fi
  export QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-xcb}
  export MAGCAL_TEST_OUTPUT=${MAGCAL_TEST_OUTPUT:-$BUILD_DIR/test-output}
  mkdir -p "$MAGCAL_TEST_OUTPUT"
  # Every test, GUI ones included, runs under a virtual X server with Mesa's software OpenGL.
  xvfb-run -a -s "-screen 0 1600x1000x24 +extension GLX" \
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j 2 --timeout 900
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
  *) echo "usage: $0 setup|build|test|demo|bench|package" >&2; exit 64 ;;
esac
