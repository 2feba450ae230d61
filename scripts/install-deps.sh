#!/usr/bin/env bash
# Installs every Debian 12 package HeRO needs to build, test and benchmark.
# Idempotent: packages already present are left as they are. Run as root on a fresh machine.
set -euo pipefail

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps.sh: run as root (it calls apt-get install)" >&2
  exit 1
fi

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # maths, configuration, XML
  libeigen3-dev libyaml-cpp-dev libtinyxml2-dev nlohmann-json3-dev
  # bus: lcm-gen lives in liblcm-bin; LCM's pkg-config file needs glib's
  liblcm-dev liblcm-bin libglib2.0-dev
  # perception data types (sensor-data checks, odometry algorithms)
  libpcl-dev libopencv-dev
  # maps and planning: OctoMap occupancy maps, FCL collision checking, OMPL sampling planners
  liboctomap-dev libfcl-dev libompl-dev
  # tests and benchmarks; clang with its sanitizer/libFuzzer runtimes for the XML loader's fuzz run
  libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev
  # hero-tree draw renders trees with Graphviz dot
  graphviz
  # hero campaign's runs under GNU parallel (commands.txt); a ctest runs it
  parallel
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps.sh: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps.sh: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps.sh: done"
