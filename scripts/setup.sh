#!/usr/bin/env bash
# Installs Strata's build and test dependencies from Debian 12's packages (idempotent).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config clang clang-format libclang-rt-14-dev
  libeigen3-dev libbullet-dev libbullet-extras-dev liburdfdom-dev liburdfdom-headers-dev libtinyxml-dev
  libopencv-dev cyclonedds-dev cyclonedds-tools libyaml-cpp-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev openssl iproute2 python3 util-linux
  libwebsockets-dev python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
)
# The Foxglove tests run Node clients; Debian's nodejs/npm only where node or npm is missing
# (Debian's npm may not install beside a node that came another way).
if ! command -v node > /dev/null || ! command -v npm > /dev/null; then
  packages+=(nodejs npm)
fi
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "strata: all ${#packages[@]} build dependencies are installed"
  exit 0
fi
echo "strata: installing ${#missing[@]} Debian packages: ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
