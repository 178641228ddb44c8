#!/usr/bin/env bash
# Installs every build, test and run-time dependency of htamp from Debian 12 packages.
# Idempotent: apt-get skips what is already installed. The list is ../shared/notes/deps.md
# plus the two packages Debian forgets (libqhull-dev for MuJoCo's CMake config, the Boost
# libraries OMPL links) and CLI11 for the command line; matplotlib draws the reports' figures, Slurm
# with munge runs the one-node cluster of the Slurm test (tools/slurm-local.sh), and clang with its runtime
# builds the fuzz targets (tools/fuzz.sh).
set -euo pipefail
PKGS=(
  cmake g++ make pkg-config
  libmujoco-dev libqhull-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libfcl-dev libccd-dev
  liburdfdom-dev liburdfdom-headers-dev
  libeigen3-dev
  libosmesa6-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libpng-dev ffmpeg
  python3-matplotlib
  slurmctld slurmd slurm-client munge
  clang libclang-rt-14-dev
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
