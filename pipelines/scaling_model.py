#!/usr/bin/env python3
"""Parallel efficiency model of delrun on spanwise slabs (docs/results/parallel-scaling.md).

    E(N) = (T1/N) / (T1/N * w(N) + T_rep + T_halo(N))

T1: the serial step's CPU time that divides over ranks (flow and mesh motion); T_rep: the part
every rank repeats (the replicated structure and the load sum); w(N): the busiest rank's cells
over its fair share (partition --report "work": ghost-cell work plus imbalance), so that
T1/N * (w - 1) is T_ghost_work(N) (with per-use exchanges the ghosts are not computed and w is the
slabs' overlap of cells and imbalance only); T_halo(N): the exchanges of a step (the report's schedule)
each costing the exchange measured on 2 ranks (bench_halo) scaled by the busiest rank's bytes,
plus a latency per extra neighbour. No overlap of exchanges and work is assumed (the bound
with full overlap is 1 / w(N), also printed).

Usage: scaling_model.py --report L1.json [--report L4.json ...] --halo halo.csv --t1-ms 287
       [--rep-ms 1.5] [--alpha-us 5] [--ranks 2 4 8 16 32 64]
halo.csv: lines "ranks,L,nodes,sent_max,us_5comp,us_5comp_median,us_1comp,us_1comp_median"
(bench_halo's csv lines); the 2-rank line of each L is the reference.
"""
import argparse
import csv
import json
import sys


def load_halo(path):
    rows = {}
    with open(path) as f:
        for r in csv.reader(f):
            if not r or not r[0].strip().isdigit():
                continue
            ranks, layers = int(r[0]), int(r[1])
            rows[(ranks, layers)] = {"sent_max": float(r[3]), "us5": float(r[4]), "us1": float(r[6])}
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", action="append", required=True, help="partition --report-json output (one per L)")
    ap.add_argument("--halo", required=True, help="bench_halo csv lines")
    ap.add_argument("--t1-ms", type=float, required=True, help="serial CPU ms per step that divides over ranks")
    ap.add_argument("--rep-ms", type=float, default=0.0, help="CPU ms per step every rank repeats")
    ap.add_argument("--alpha-us", type=float, default=5.0, help="latency per extra neighbour message, us")
    ap.add_argument("--ranks", type=int, nargs="+", default=[2, 4, 8, 16, 32, 64])
    a = ap.parse_args()
    halo = load_halo(a.halo)
    print("| L, exchanges | N | work w(N) | neighbours (max) | KiB/exchange (max rank) | exchanges/step | T1/N ms | ghost work ms | halo ms | E(N) | E bound 1/w |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for path in a.report:
        d = json.load(open(path))
        reps = {r["n_parts"]: r for r in d["reports"]}
        if not reps:
            continue
        first = next(iter(reps.values()))
        layers = first["ghost_layers"]
        label = f"{layers} {first['schedule'].get('mode', '')}".strip()
        ref = halo.get((2, layers))
        if ref is None:
            sys.exit(f"scaling_model: no 2-rank bench_halo line for L = {layers} in {a.halo}")
        for n in a.ranks:
            r = reps.get(n)
            if r is None:
                continue
            sched = r["schedule"]
            w = r["work"]["max"]
            nb = max(s["neighbours"] for s in r["slabs"])
            sent = max(s["sent_nodes"] for s in r["slabs"])
            scale = sent / ref["sent_max"]
            lat = a.alpha_us * max(0, nb - 1)
            t_x5 = ref["us5"] * scale + lat
            t_x1 = ref["us1"] * scale + lat
            t_halo = 1e-3 * (sched["state_per_step"] * t_x5 + sched["scalar_per_step"] * t_x1)
            t_n = a.t1_ms / n
            ghost = t_n * (w - 1.0)
            e = t_n / (t_n * w + a.rep_ms + t_halo)
            print(f"| {label} | {n} | {w:.2f} | {nb} | {40.0 * sent / 1024:.0f} | {sched['state_per_step']}"
                  f"{' + ' + str(sched['scalar_per_step']) + ' scalar' if sched['scalar_per_step'] else ''} | "
                  f"{t_n:.2f} | {ghost:.2f} | {t_halo:.2f} | {100 * e:.0f} % | {100 / w:.0f} % |")


if __name__ == "__main__":
    main()
