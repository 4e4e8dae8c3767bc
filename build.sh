#!/usr/bin/env bash
# kinsim build entry point.
#   ./build.sh build   install missing Debian packages, configure Release, build into build/
#   ./build.sh test    build, then run every test with ctest
#   ./build.sh demo    build, then render (and analyse) the default scene into out/demo/
#   ./build.sh install [PREFIX]   build, then install the libraries, CMake package, kinsim and
#                      the Python module (PREFIX/lib/python3.X/dist-packages/kinsim)
#   ./build.sh sanitize  build with clang, ASan and UBSan into build-sanitize/, run the tests
#   ./build.sh fuzz [SECONDS]    build the libFuzzer targets there, run each SECONDS (default 60)
set -euo pipefail
cd "$(dirname "$0")"

BUILD_DIR=${KINSIM_BUILD_DIR:-build}
JOBS=${KINSIM_JOBS:-$(nproc)}

# Everything kinsim needs, from Debian 12's archive only.
PACKAGES=(
  build-essential cmake pkg-config git
  libembree-dev libassimp-dev libtinygltf-dev libeigen3-dev libpcl-dev libopenexr-dev
  libosmesa6-dev libflann-dev libsvm-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libpng-dev libjpeg-dev libtbb-dev libgtest-dev libbenchmark-dev assimp-testmodels
  libopen3d-dev  # optional: the Open3D rows of kinsim bench core
  slurm-wlm munge  # the one-node Slurm cluster of the dataset job-array test
  python3-dev pybind11-dev python3-pybind11 python3-numpy  # the Python module (python/)
  python3-pytest python3-matplotlib python3-pil  # its tests (tests/python), examples/python
  # render --layout rosbag (Debian's ROS 1 packages), and the Python reader its test checks with
  librosbag-storage-dev libsensor-msgs-dev libtf2-msgs-dev libgeometry-msgs-dev
  python3-rosbag python3-sensor-msgs python3-tf2-msgs python3-geometry-msgs
  # the tests that open dataset --browse's index.html and bench all's report.html headless
  chromium fonts-dejavu-core
)
# The sanitizer and fuzzing builds only.
SANITIZE_PACKAGES=(clang-14 libfuzzer-14-dev)

install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "build.sh: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

configure_and_build() {
  install_packages ${EXTRA_PACKAGES[@]+"${EXTRA_PACKAGES[@]}"}
  local launcher=()
  # A compiler cache, when the machine has one, makes rebuilds of unchanged files free; paths
  # under the checkout are hashed relative to it, so every clone shares the cache.
  if command -v ccache >/dev/null 2>&1; then
    export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
    launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@"
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

# The sanitizer build: clang (for libFuzzer), ASan + UBSan, its own folder.
configure_sanitized() {
  BUILD_DIR=${KINSIM_SANITIZE_DIR:-build-sanitize}
  EXTRA_PACKAGES=("${SANITIZE_PACKAGES[@]}")
  CC=clang-14 CXX=clang++-14 configure_and_build -DKINSIM_SANITIZE=ON "$@"
}

# Leaks are reported too; an error of either sanitizer fails the test that hit it.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/fuzz/lsan-suppressions.txt}

run_fuzzers() {
  local seconds=${1:-60}
  local failed=0
  for target in "$BUILD_DIR"/tests/fuzz/fuzz_*; do
    [ -x "$target" ] || continue
    local name
    name=$(basename "$target")
    local corpus="tests/fuzz/corpus/${name#fuzz_}"
    local work="$BUILD_DIR/fuzz-corpus/${name#fuzz_}"
    local budget=(-max_total_time="$seconds")
    # KINSIM_FUZZ_RUNS: a fixed number of inputs from a fixed seed and an empty work corpus, so a
    # run is the same every time (CI); without it, SECONDS of fresh mutations that build on the
    # inputs earlier runs kept.
    if [ -n "${KINSIM_FUZZ_RUNS:-}" ]; then
      work="$BUILD_DIR/fuzz-corpus-fixed/${name#fuzz_}"
      rm -rf "$work"
      budget+=(-runs="$KINSIM_FUZZ_RUNS" -seed=1)
    fi
    mkdir -p "$work"
    echo "build.sh: $name for ${seconds} s at most (seeds: $corpus)" >&2
    # New inputs go to the build folder's corpus; the repository's seeds stay as committed.
    if ! "$target" "${budget[@]}" -timeout=20 -rss_limit_mb=2048 -max_len=65536 \
        -print_final_stats=1 -artifact_prefix="$BUILD_DIR/fuzz-" "$work" "$corpus" \
        >"$BUILD_DIR/$name.log" 2>&1; then
      echo "build.sh: $name found a failure; see $BUILD_DIR/$name.log and $BUILD_DIR/fuzz-*" >&2
      tail -40 "$BUILD_DIR/$name.log" >&2
      failed=1
    fi
  done
  return $failed
}

cmd=${1:-build}
shift || true
case "$cmd" in
  build)
    configure_and_build "$@"
    ;;
  test)
    configure_and_build
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" "$@"
    ;;
  demo)
    configure_and_build
    rm -rf out/demo
    "$BUILD_DIR/apps/kinsim/kinsim" demo --out out/demo "$@"
    ;;
  install)
    prefix=${1:-/usr/local}
    configure_and_build -DCMAKE_INSTALL_PREFIX="$prefix"
    cmake --install "$BUILD_DIR"
    ;;
  sanitize)
    configure_sanitized
    # Left out: the quick benchmark (a timing run; under ASan its PCL and Open3D baselines alone
    # take over 5 minutes, and the BenchCore tests run its code) and the installed-package check
    # (an uninstrumented project linking the instrumented libraries).
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" \
      -E '^BenchAll\.|^installed_package_builds_examples$' "$@"
    ;;
  fuzz)
    configure_sanitized
    run_fuzzers "${1:-60}"
    ;;
  *)
    echo "usage: ./build.sh build|test|demo|install [PREFIX]|sanitize|fuzz [SECONDS]" >&2
    exit 2
    ;;
esac
