#!/usr/bin/env bash
# Installs the Debian 12 packages ppipe needs to build, test and run.
# Idempotent: asks apt-get only for the packages that are not installed yet,
# and does nothing at all (no apt-get update) when everything is present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  lammps liblammps-dev openmpi-bin libopenmpi-dev
  voro++-dev libhdf5-dev libyaml-cpp-dev libsqlite3-dev sqlite3
  libspdlog-dev libfmt-dev libgtest-dev libgmock-dev libcli11-dev
  nlohmann-json3-dev libxxhash-dev libeigen3-dev
  gnuplot-nox fonts-dejavu-core chromium libxml2-dev
)
# ppipe report (docs/report.md): gnuplot-nox draws the figures (its
# pngcairo and svg terminals need no X server), in DejaVu Sans; the tests
# parse the SVGs with libxml2 and load the page in headless Chromium.

# The fuzz target of the recipe reader needs clang and its libFuzzer
# (tools/bench/fuzz_recipe.sh); the rest of the project builds with gcc.
if [ "${1:-}" = "--fuzz" ]; then packages+=(clang libfuzzer-14-dev); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
