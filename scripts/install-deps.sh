#!/usr/bin/env bash
# Installs the Debian packages greenwater builds and tests with; skips what is present.
# Called by both README commands (make all-cases, make test), so a fresh machine needs nothing else.
# --with-slurm also installs Slurm and munge for the local-cluster test (tests/study/stage_slurm.cpp,
# `make deps-slurm`); without them that test skips. --with-fuzz adds clang 14 with libFuzzer for
# `make fuzz` (docs/hardening.md).
set -euo pipefail
pkgs=(g++ cmake make pkg-config git
      libeigen3-dev libhdf5-dev hdf5-tools libcli11-dev libfmt-dev libspdlog-dev
      libgtest-dev libgmock-dev libtomlplusplus-dev
      python3-h5py python3-numpy python3-matplotlib)
for a in "$@"; do
  case "$a" in
    --with-slurm) pkgs+=(slurm-wlm munge) ;;
    --with-fuzz) pkgs+=(clang-14 libclang-rt-14-dev libomp-14-dev) ;;  # make fuzz (docs/hardening.md)
    *) echo "install-deps: unknown option $a" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
