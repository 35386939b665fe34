# Shared by the ci/ entry points: package installation and the Release build.
# Sourced, not executed. Every entry point works on a fresh Debian 12 machine as root.
set -euo pipefail

HIL_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
HIL_BUILD_DIR="$HIL_ROOT/build/release"

# Everything the build, the tests and the CI stages need, by Debian package name.
HIL_PACKAGES=(
  build-essential cmake ninja-build git pkg-config ccache
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libbox2d-dev libboost-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm openocd
  clang-14 libclang-rt-14-dev
  user-mode-linux kmod iproute2 can-utils python3-can socat procps util-linux
  chromium libxml2-utils zlib1g-dev python3 tshark
)

hil_log() { printf '[%s] %s\n' "$(date +%H:%M:%S)" "$*"; }

# Installs only what is missing, so a re-run on a prepared machine never touches apt.
hil_install_packages() {
  local missing=()
  local p
  for p in "${HIL_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  if ((${#missing[@]} == 0)); then
    hil_log "packages: all ${#HIL_PACKAGES[@]} present"
    return
  fi
  if [[ $(id -u) -ne 0 ]]; then
    echo "error: missing Debian packages: ${missing[*]}" >&2
    echo "       run as root, or install them with: sudo apt-get install -y ${missing[*]}" >&2
    exit 2
  fi
  hil_log "packages: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends "${missing[@]}"
}

# Configures once, then builds incrementally with both cores: the targets named, or all of them.
# Every compile goes through ccache (cmake/HilCompilerCache.cmake), in ccache's own cache directory
# unless CCACHE_DIR names another.
hil_build() {
  if [[ ! -f "$HIL_BUILD_DIR/build.ninja" ]]; then
    hil_log "configure: Release into $HIL_BUILD_DIR"
    (cd "$HIL_ROOT" && cmake --preset release)
  fi
  local targets=()
  (($# > 0)) && targets=(--target "$@")
  hil_log "build: cmake --build ${targets[*]:-(every target)} (2 jobs)"
  cmake --build "$HIL_BUILD_DIR" -j2 "${targets[@]}"
}
