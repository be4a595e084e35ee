#!/usr/bin/env bash
# Runs every benchmark that is built and prints its figures (nothing is asserted here: speed and
# memory are measured, not tested). Usage: pipelines/bench.sh [build-folder]
set -uo pipefail
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
echo "machine: $(nproc) cores, $(awk '/MemTotal/{printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
for b in "$build"/bin/bench_*; do
  [[ -x $b ]] || continue
  case $(basename "$b") in bench_halo | bench_rcb) continue ;; esac  # on the production mesh: bench_parallel.sh below
  echo "== $(basename "$b")"
  "$b"
done
# The mesher against its peers on the FX-35 coarse tunnel surface.
if [[ -x $here/bench_mesh.sh && -x $build/bin/wingmesh ]]; then
  work=$(mktemp -d)
  "$build/bin/wingmesh" "$here/../data/wings/fx35-tdt.toml" --resolution coarse -q -o "$work/wing.h5" > /dev/null
  echo "== bench_mesh.sh (FX-35 TDT, coarse)"
  "$here/bench_mesh.sh" "$build" "$work/wing.h5" --resolution coarse
  rm -rf "$work"
fi
# The parallel figures on the production mesh (halo exchange under mpirun, the partition report,
# the efficiency model; strong scaling once delrun runs in parallel).
if [[ -x $here/bench_parallel.sh && -x $build/bin/bench_halo ]] && command -v mpirun > /dev/null; then
  echo "== bench_parallel.sh (FX-35 TDT, production tunnel mesh)"
  "$here/bench_parallel.sh" "$build" || echo "bench_parallel.sh failed (exit $?)"
fi
exit 0
