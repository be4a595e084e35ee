#!/usr/bin/env bash
# Parallel benchmark on the production FX-35 tunnel mesh (docs/results/parallel-scaling.md):
#  1. partition --report for 2, 4, ..., 64 slabs, L = 1 and L = 4 (ghost share, cells, halo bytes),
#     and bench_rcb: the same measures for recursive coordinate bisection (the next decomposition);
#  2. bench_halo: the measured cost of one halo exchange on 2 ranks (and 4 with --oversubscribe);
#  3. the serial CPU time per step of delrun (rigid flow and coupled), K steps;
#  4. the efficiency model at 2 to 64 ranks (pipelines/scaling_model.py);
#  5. strong scaling, 1 against 2 ranks, L = 1 and L = 4, of the time-accurate flow and of the
#     coupled step, with the bit-for-bit comparison of the results, when this delrun has
#     --partition (skipped, and said so, if not; a mode this delrun refuses on 2 ranks is named).
# Figures are printed, nothing is asserted. Takes a few minutes on 2 cores.
# Usage: pipelines/bench_parallel.sh [build-folder] [work-folder]   (env: STEPS=K, default 20;
#        LAUNCH="mpirun --oversubscribe -n" style prefix: the rank count is appended)
# As root, Open MPI's mpirun refuses to start unless OMPI_ALLOW_RUN_AS_ROOT=1 and
# OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 are set: this script sets them for itself when run as root.
set -euo pipefail
build=${1:-build}
if [[ -n ${2:-} ]]; then work=$2; else work=$(mktemp -d); trap 'rm -rf "$work"' EXIT; fi
steps=${STEPS:-20}
launch=${LAUNCH:-mpirun -n}
here=$(cd "$(dirname "$0")" && pwd)
bin=$build/bin
mkdir -p "$work"
if [[ $(id -u) -eq 0 ]]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
for p in wingmesh modes advfront partition delrun bench_halo bench_rcb; do
  [[ -x $bin/$p ]] || { echo "bench_parallel: $bin/$p is not built (make -f Makefile.runs build-all)" >&2; exit 3; }
done
command -v mpirun > /dev/null || { echo "bench_parallel: no mpirun on PATH" >&2; exit 3; }

echo "machine: $(nproc) cores, $(awk '/MemTotal/{printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
# The production mesh of Makefile.runs `flow MESH_RES=production` (coarse wing, ~64 k nodes).
wing=$work/wing.h5 mesh=$work/mesh-production.h5 modes=$work/modes.h5
[[ -f $wing ]] || "$bin/wingmesh" "$here/../data/wings/fx35-tdt.toml" --resolution coarse -q -o "$wing" > /dev/null
[[ -f $modes ]] || "$bin/modes" "$wing" -q -o "$modes" > /dev/null
[[ -f $mesh ]] || "$bin/advfront" "$wing" --resolution production -q -o "$mesh" > /dev/null

echo "== 1. partition --report (production mesh)"
"$bin/partition" "$mesh" --report 2,4:64:x2 --ghost-layers 1 --report-json "$work/report-L1.json"
"$bin/partition" "$mesh" --report 2,4:64:x2 --ghost-layers 4 --report-json "$work/report-L4.json"
"$bin/partition" "$mesh" --report 2,4:64:x2 --ghost-layers 4 --halo-schedule per-stage --report-json "$work/report-L4-stage.json"

echo "== 1b. the next decomposition: recursive coordinate bisection against slabs (one ghost layer)"
"$bin/bench_rcb" "$mesh"

echo "== 2. bench_halo: one exchange, measured"
halo=$work/halo.csv
: > "$halo"
for np in 2 4; do
  for L in 1 4; do
    extra=()
    (( np > $(nproc) )) && extra=(--oversubscribe) && echo "($np ranks on $(nproc) cores: oversubscribed, times inflated)"
    $launch "$np" "${extra[@]}" "$bin/bench_halo" "$mesh" --ghost-layers "$L" --exchanges 4000 | tee "$work/halo-$np-$L.txt"
    grep '^  csv: [0-9]' "$work/halo-$np-$L.txt" | sed 's/^  csv: //' >> "$halo"
  done
done

# per_step RUN: the summary line of a delrun coupled run -> "wall_s_per_step cpu_ms_flow cpu_ms_motion ..."
summary() { grep -m1 -h 'delrun coupled: finished' "$1"; }  # one line (rank 0's) even if every rank printed
wall_per_step() { summary "$1" | sed -E 's/.* ([0-9]+) this run, ([0-9.e+-]+) s wall.*/\2 \1/' | awk '{printf "%.4f", $1 / $2}'; }
cpu_per_step() { summary "$1" | sed -E 's/.*per step CPU ms: flow ([0-9.e+-]+), mesh motion ([0-9.e+-]+), structure ([0-9.e+-]+), coupling ([0-9.e+-]+),.*/\1 \2 \3 \4/'; }

echo "== 3. serial delrun, $steps steps on the production mesh (Mach 0.93, 0.08 kg/m^3)"
common=("$mesh" "$wing" "$modes" --mach 0.93 --density 0.08 --steady-max-steps 5 --max-steps "$steps" --no-plot -q)
for mode in rigid coupled; do
  flag=(); [[ $mode == rigid ]] && flag=(--rigid)
  rm -rf "$work/run-$mode-np1"
  "$bin/delrun" "${common[@]}" "${flag[@]}" -o "$work/run-$mode-np1" > "$work/run-$mode-np1.log" 2>&1
  read -r flow motion structure coupling <<< "$(cpu_per_step "$work/run-$mode-np1.log")"
  echo "$mode step: CPU ms flow $flow, mesh motion $motion, structure $structure, coupling $coupling; wall $(wall_per_step "$work/run-$mode-np1.log") s"
done
read -r flow motion structure coupling <<< "$(cpu_per_step "$work/run-coupled-np1.log")"
t1=$(awk -v a="$flow" -v b="$motion" 'BEGIN{printf "%.1f", a + b}')
rep=$(awk -v a="$structure" -v b="$coupling" 'BEGIN{printf "%.2f", a + b}')

echo "== 4. efficiency model (coupled step: T1 = flow + mesh motion = $t1 ms, replicated structure + coupling = $rep ms)"
/usr/bin/python3 "$here/scaling_model.py" --report "$work/report-L1.json" --report "$work/report-L4.json" \
  --report "$work/report-L4-stage.json" \
  --halo "$halo" --t1-ms "$t1" --rep-ms "$rep"

echo "== 5. strong scaling, 1 and 2 ranks, L = 1 and L = 4 ($steps steps)"
help=$("$bin/delrun" --help 2>&1 || true)  # (not piped into grep -q: under pipefail its early exit fails the pipe)
if [[ $help != *--partition* ]]; then
  echo "skipped: this delrun has no --partition option yet (the parallel delrun); rerun this script once it has"
  exit 0
fi
for L in 1 4; do "$bin/partition" "$mesh" --parts 2 --ghost-layers "$L" -q -o "$work/part-2x$L.h5" > /dev/null; done
# same A B DATASET...: "bit for bit equal" or the first dataset that differs (h5diff without a
# tolerance compares exactly).
same() {
  local a=$1 b=$2 ds
  shift 2
  for ds in "$@"; do h5diff -q "$a" "$b" "$ds" > /dev/null 2>&1 || { echo "DIFFERENT in $ds"; return; }; done
  echo "bit for bit equal"
}
# The time-accurate flow about the rigid wing (fixed mesh): wall time of the step loop.
flow_wall() { grep -m1 -h 'delrun flow (time-accurate)' "$1" | sed -E 's/.*\(([0-9]+) this run, ([0-9.e+-]+) s\).*/\2 \1/' | awk '{printf "%.4f", $1 / $2}'; }
flow=("$mesh" "$wing" --mach 0.93 --density 0.08 --max-steps "$steps" --no-plot -q)
rm -rf "$work/flow-np1"
"$bin/delrun" "${flow[@]}" -o "$work/flow-np1" > "$work/flow-np1.log" 2>&1
f1=$(flow_wall "$work/flow-np1.log")
echo "flow, 1 rank: wall $f1 s per step"
for L in 1 4; do
  run=$work/flow-np2-L$L
  rm -rf "$run"
  if $launch 2 "$bin/delrun" "${flow[@]}" --partition "$work/part-2x$L.h5" -o "$run" > "$run.log" 2>&1; then
    f2=$(flow_wall "$run.log")
    echo "flow, 2 ranks, L = $L: wall $f2 s per step, efficiency $(awk -v a="$f1" -v b="$f2" 'BEGIN{printf "%.0f", 100 * a / (2 * b)}') %;" \
      "history /series against 1 rank: $(same "$work/flow-np1/history.h5" "$run/history.h5" /series)," \
      "flow.h5 /flow/W: $(same "$work/flow-np1/flow.h5" "$run/flow.h5" /flow/W)"
  else
    echo "flow, 2 ranks, L = $L: failed (exit $?): $(grep -m1 -i 'error\|refuse\|not' "$run.log")"
  fi
done
# The coupled step (the production case).
w1=$(wall_per_step "$work/run-coupled-np1.log")
for L in 1 4; do
  run=$work/run-coupled-np2-L$L
  rm -rf "$run"
  if ! $launch 2 "$bin/delrun" "${common[@]}" --partition "$work/part-2x$L.h5" -o "$run" > "$run.log" 2>&1; then
    echo "coupled, 2 ranks, L = $L: not run by this delrun: $(grep -m1 -v '^$' "$run.log")"
    continue
  fi
  w2=$(wall_per_step "$run.log")
  read -r flow2 motion2 structure2 coupling2 <<< "$(cpu_per_step "$run.log")"
  eff=$(awk -v a="$w1" -v b="$w2" 'BEGIN{printf "%.0f", 100 * a / (2 * b)}')
  echo "coupled, 2 ranks, L = $L: wall $w2 s per step (1 rank $w1 s), efficiency $eff %; rank-0 CPU ms flow $flow2," \
    "mesh motion $motion2; history.h5 against 1 rank: $(same "$work/run-coupled-np1/history.h5" "$run/history.h5" /series /state/displacement /state/velocity)"
  # Wall time per first-bending cycle on 2 ranks: steps per cycle (status.json) times wall per step.
  /usr/bin/python3 - "$run/status.json" "$w2" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
steps_per_cycle = s["end_time_s"] / s["first_bending_cycles_total"] / s["dt_s"]
print(f"  {steps_per_cycle:.0f} steps per first-bending cycle: {steps_per_cycle * float(sys.argv[2]) / 3600:.2f} h wall per cycle on 2 ranks")
PY
done
