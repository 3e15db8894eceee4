#!/usr/bin/env bash
# Installs every Debian 12 package rotorforge needs to build, test, plot and benchmark.
# Idempotent: apt-get skips what is already installed. Uses sudo when not root.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev                      # linear algebra (design/)
  libnlopt-dev libnlopt-cxx-dev      # global + local tuning
  coinor-libipopt-dev                # constrained tuning refinement
  libsdp-dev liblapack-dev libblas-dev  # CSDP, the SDP solver behind the LMI layer
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libkainjow-mustache-dev            # templates for the generated header
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox                        # plots
  libcmark-gfm-dev libcmark-gfm-extensions-dev  # report.html: Markdown with tables to HTML
  help2man                           # the man page, from `rotorforge --help`
  chromium                           # test that report.html opens with every image (about 45 s of apt-get)
  clang libclang-rt-14-dev           # libFuzzer and sanitizer runtimes
  gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib  # Cortex-M4F compile check of the header
  qemu-system-arm                    # runs the header on an emulated Cortex-M4F (tests/target)
  python3 python3-numpy python3-scipy python3-cvxopt  # benchmark comparisons
  librandom123-dev                   # counter-based random streams of the Monte Carlo draws
  libopenmpi-dev openmpi-bin         # verification campaigns split over MPI ranks (mpirun)
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
