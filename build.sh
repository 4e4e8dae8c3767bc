#!/usr/bin/env bash
# kinsim build entry point.
#   ./build.sh build   install missing Debian packages, configure Release, build into build/
#   ./build.sh test    build, then run every test with ctest
#   ./build.sh demo    build, then render (and analyse) the default scene into out/demo/
#   ./build.sh install [PREFIX]   build, then install the libraries, CMake package and kinsim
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
  slurm-wlm munge  # the one-node Slurm cluster of the dataset job-array test
)

install_packages() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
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
  install_packages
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
  *)
    echo "usage: ./build.sh build|test|demo|install [PREFIX]" >&2
    exit 2
    ;;
esac
