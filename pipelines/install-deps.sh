#!/usr/bin/env bash
# Installs the Debian packages the toolchain needs, when missing. As root it runs apt-get;
# otherwise it prints the exact command to run and stops (exit 1). Idempotent: a machine that
# has everything is left alone in well under a second.
#   pipelines/install-deps.sh          build, test (gmsh, clang-format included) and plot dependencies
#   pipelines/install-deps.sh --peers  also the meshers/solvers the benchmarks compare against
#   pipelines/install-deps.sh --browser  also chromium, for the validation test that renders the
#                                      campaign report (optional: the default suite does not need it)
set -euo pipefail

packages=(build-essential cmake pkg-config git
          libeigen3-dev liblapack-dev libopenblas-dev libopenmpi-dev openmpi-bin
          libcgal-dev libhdf5-dev hdf5-tools libcli11-dev libboost-test-dev
          libtomlplusplus-dev nlohmann-json3-dev
          python3 python3-matplotlib python3-h5py time
          gmsh            # the default suite's import_gmsh test fills a surface with gmsh
          clang-format)   # the code_format test holds the C++ files to .clang-format
peers=(python3-netgen tetgen calculix-ccx)
browser=(chromium)
for arg in "$@"; do
  case $arg in
    --peers) packages+=("${peers[@]}") ;;
    --browser) packages+=("${browser[@]}") ;;
    *) echo "install-deps: unknown option $arg (--peers, --browser)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

if [[ $(id -u) -ne 0 ]]; then
  echo "install-deps: missing packages; run as root:" >&2
  echo "  apt-get update && apt-get install -y ${missing[*]}" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done" >&2
