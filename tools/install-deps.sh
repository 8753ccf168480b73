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
  nlohmann-json3-dev libxxhash-dev libeigen3-dev libboost-dev
  # The Slurm tests start a real single-node Slurm (tools/local-slurm/).
  slurmctld slurmd slurm-client munge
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
# Without systemd, the packages' install scripts would start munged and the
# Slurm daemons on their default paths, which nothing here would track or
# stop: a policy that refuses service starts prevents it during the install.
if [ ! -e /usr/sbin/policy-rc.d ]; then
  printf '#!/bin/sh\nexit 101\n' | "${sudo_cmd[@]}" tee /usr/sbin/policy-rc.d >/dev/null
  "${sudo_cmd[@]}" chmod 755 /usr/sbin/policy-rc.d
  trap '"${sudo_cmd[@]}" rm -f /usr/sbin/policy-rc.d' EXIT
fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
