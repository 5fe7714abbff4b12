#!/usr/bin/env bash
# Installs every Debian package orangesim uses (apt-get, idempotent), then configures and builds
# into build/. Run on Debian 12 as root or with sudo. Usage: scripts/setup.sh [--no-install] [--debug]
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_type=Release
install=1
for arg in "$@"; do
  case "$arg" in
    --no-install) install=0 ;;
    --debug) build_type=Debug ;;
    -h|--help) sed -n '2,3p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option '$arg'" >&2; exit 2 ;;
  esac
done

# One list, grouped by the library that needs them; later issues add theirs here.
packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config
  # core/ and cli/
  libeigen3-dev libfmt-dev libspdlog-dev libcli11-dev libyaml-cpp-dev nlohmann-json3-dev
  # grasp/
  libopencv-dev libtiff-dev
  # sim/
  libbullet-dev liburdfdom-dev liburdfdom-tools libtinyxml2-dev
  # trial/: the grasp wrench hull (epsilon, volume)
  libqhull-dev
  # plan/: OMPL; its CMake config names three Boost libraries whose -dev packages it does not pull
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  # render/: EGL and desktop GL through libepoxy, Mesa's llvmpipe as the renderer (no GPU)
  libepoxy-dev libegl1 libopengl0 libgl1 libegl-mesa0 libgl1-mesa-dri
  # orange/: libtorch (CPU); tcmalloc, without which its training runs 6-8x slower here; OpenBLAS,
  # without which Debian's libblas.so.3 is the reference BLAS and the networks run 2-3x slower
  libtorch-dev libgoogle-perftools-dev libopenblas0-openmp
  # orange/: oneDNN's headers (the library itself comes with libtorch), for inference plans
  libdnnl-dev
  # tests and benchmarks (python3: the layout check and the golden records' script)
  libgtest-dev libgmock-dev libbenchmark-dev python3
  # tests: the sanitizer build and the fuzz targets (scripts/sanitize.sh: clang, libFuzzer)
  clang libclang-rt-14-dev
  # tests: the depth TIFFs open in the Python readers Jacquard users have (Debian's, no imagecodecs)
  python3-numpy python3-tifffile python3-imageio python3-pil python3-opencv
  # sweep report: the plots (scripts/plot_sweep.py)
  python3-matplotlib
  # sweeps on a cluster (scripts/slurm/), and the one-node cluster its test starts
  slurmctld slurmd slurm-client munge
)

if [ "$install" = 1 ]; then
  sudo=""
  if [ "$(id -u)" != 0 ]; then
    command -v sudo >/dev/null || { echo "setup.sh: run as root or install sudo" >&2; exit 1; }
    sudo="sudo"
  fi
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ "${#missing[@]}" -gt 0 ]; then
    echo "setup.sh: installing ${#missing[@]} Debian packages: ${missing[*]}"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "setup.sh: all ${#packages[@]} Debian packages already installed"
  fi
fi

jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$here" -B "$here/build" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
cmake --build "$here/build" --parallel "$jobs"
echo "setup.sh: built into $here/build ($build_type)"
