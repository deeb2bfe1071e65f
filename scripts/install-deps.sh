#!/usr/bin/env bash
# Installs every Debian 12 package that gur's build, tests, fuzzers and
# benchmarks need, from Debian's archive only (nothing is downloaded from
# anywhere else). Idempotent: packages already installed are left alone, and
# apt-get runs only when something is missing. Run as root (or with sudo).
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build ccache make pkg-config
  clang libclang-rt-14-dev clang-format clang-tidy
  # float/ and the CLI
  nlohmann-json3-dev libcli11-dev
  # exact/ (CGAL reference)
  libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev libboost-dev libboost-graph-dev
  # sim/ (the MuJoCo world): MuJoCo 2.2.2; its CMake config finds OpenGL
  # (libgl-dev, libopengl-dev for CMake's GLVND preference) and names
  # libqhull's include directory (libqhull-dev)
  libmujoco-dev libgl-dev libopengl-dev libqhull-dev
  # tests and benchmarks
  catch2 librapidcheck-dev libbenchmark-dev valgrind python3
  # benchmarks/peers/: Orocos BFL's Kalman and particle filters
  liborocos-bfl-dev
  # python/: the `import gur` module and its tests
  pybind11-dev python3-dev python3-numpy python3-pytest
  # certification at scale: a single-node Slurm cluster for the array-job
  # test, GNU parallel for the multi-machine recipe
  slurm-wlm munge parallel
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages are already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
