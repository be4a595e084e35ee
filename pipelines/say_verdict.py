#!/usr/bin/env python3
"""The one sentence that ends a coupled run of Makefile.runs: the verdict of verdict.json with
the growth per cycle of what governs it and its confidence interval, and where the plots and the
run folder are.

    say_verdict.py RUN/verdict.json [PLOT.png ...]
"""
import argparse
import json
import os
import sys


def governing_growth(v):
    """(name, growth dict) of what decided the verdict: a mode's modal velocity or the tip plunge."""
    gov = v.get("governing", "tip_plunge")
    if gov.startswith("mode "):
        label = gov[len("mode "):]
        for m in v.get("modes", []):
            if m.get("mode") == label:
                return gov, m["velocity"]
    return "tip plunge", v["plunge_m"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("verdict", help="verdict.json (del.verdict/1)")
    ap.add_argument("plots", nargs="*", help="plots of the run")
    a = ap.parse_args()
    try:
        with open(a.verdict) as f:
            v = json.load(f)
        name, g = governing_growth(v)
        lo, hi = g["growth_per_cycle_interval"]
        level = 100 * v.get("confidence_level_of_intervals", 0.95)
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"say_verdict.py: {a.verdict}: {e}")
    run = os.path.dirname(a.verdict) or "."
    plots = [p for p in a.plots if os.path.exists(p)]
    where = f"; plots {', '.join(plots)}" if plots else ""
    num = lambda x: "unbounded" if x is None else f"{x:+.4f}"  # null: no fit bounds it yet
    cat = v.get("category", {}).get("label")
    kind = f"{v['class']}, {cat}" if cat and cat != v["class"] else v["class"]
    fi = v.get("frequency_interval_hz") or [None, None]
    freq = f", {v['frequency_hz']:.3f} Hz" + (f" [{fi[0]:.3f}, {fi[1]:.3f}]" if None not in fi else "")
    print(f"{os.path.basename(os.path.normpath(run))}: {kind} (confidence {v['confidence']:.2f}){freq}, "
          f"{name} growth {num(g['growth_per_cycle'])} per cycle ({level:.0f} % interval {num(lo)} to {num(hi)})"
          f"{where}; run folder {run}/")


if __name__ == "__main__":
    main()
