#!/usr/bin/env bash
# Installs the Debian 12 packages tadell needs, only those that are missing.
# With --test, also those only the tests need (the one-node Slurm cluster of
# tests/slurm/slurm_test.sh).
# Needs root (apt-get); otherwise prints the command to run and fails.
set -euo pipefail

PACKAGES=(
  g++ make cmake ninja-build git pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev libspdlog-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib zlib1g-dev
  pybind11-dev python3-dev python3-pandas python3-sklearn python3-yaml
  python3-pip python3-venv python3-setuptools python3-wheel
)
TEST_PACKAGES=(slurm-wlm munge)
if [ "${1:-}" = --test ]; then
  PACKAGES+=("${TEST_PACKAGES[@]}")
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    SUDO=sudo
  else
    echo "install-deps: these Debian packages are missing: ${missing[*]}" >&2
    echo "install-deps: run as root:  apt-get update && apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
