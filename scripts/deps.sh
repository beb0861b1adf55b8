#!/usr/bin/env bash
# Installs ssi's build and test dependencies, all Debian 12 packages by name.
# The list here is the one README.md documents; .ci/run and quickstart.sh use it.
set -euo pipefail
PKGS=(
  build-essential cmake pkg-config       # toolchain
  libginac-dev libcln-dev                # derive/: symbolic derivation
  libgsl-dev                             # host cross-checks, GSL solvers, odeiv2
  gnuplot-nox                            # ssi figures (PNG + SVG)
  gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm   # embedded targets
  clang libclang-rt-14-dev clang-tidy cppcheck                # fuzzing, sanitizers, analysis
)
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
