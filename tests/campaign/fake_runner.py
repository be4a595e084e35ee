#!/usr/bin/python3
"""A stand-in for `make boundary-point` in the boundary-search test: the response of a point is a
known function of density, made into a history by synthetic_run (first bending at 2 Hz growing at
s(rho) with 2 % noise) and classified by the real classify.

    fake_runner.py <bin> <case> MACH=<m> RHO=<rho>
    fake_runner.py --saturate <bin> <case> MACH=<m> RHO=<rho>   a growing response levels off at
                                                               ten times its start (a limit cycle)
    fake_runner.py --saturate-unstable <bin> <case> MACH=<m> RHO=<rho>   the same, but its verdict
                                       calls the levelled-off window unstable at +0.0064 per cycle
                                       [+0.0021, +0.0108] (what classify read on a real limit cycle)
    fake_runner.py --invert-above <rho1> [--no-growth] <bin> <case> MACH=<m> RHO=<rho>
                                       above rho1 a cell inverts: the run "exits 1" leaving what
                                       delrun leaves (status.json failed, end_reason "cell inversion
                                       at ...", the verdict up to it; no verdict.json); --no-growth:
                                       that verdict has no growth rate (only the amplitude ratio)
    fake_runner.py --fail-above <rho1> [--not-unstable] <bin> <case> MACH=<m> RHO=<rho>
                                       above rho1 the flow fails after the response grew: what
                                       delrun leaves (end_reason "flow failure at ...", the verdict
                                       up to it unstable from the amplitude reached, its own growth
                                       0: only the amplitude ratio); --not-unstable: a failure at
                                       the first cycle, the verdict up to it undecided
    fake_runner.py <bin> <case> RHO=<rho> MACH=<m> Q=<q>     a search over the dynamic pressure q (Pa) at
                                                            this density (agard_search.py)

Response model: neutral density rho0(M) = 0.06 + 2 (M - 0.90)^2 kg/m^3 and growth rate
s = 1.2 (sqrt(rho / rho0) - 1) 1/s (not linear in density: the interpolation is not exact).
Over q: the speed V = sqrt(2 q / rho), neutral at V0(M) = 300 + 400 (M - 0.96)^2 m/s, s = 1.2 (V / V0 - 1)
1/s (not linear in q), in run folders M<m>-q<q>.
Each run appends a line to <case>/runs.log.
"""
import json
import math
import os
import subprocess
import sys


def rho0(mach):
    return 0.06 + 2 * (mach - 0.90) ** 2


def v0(mach):
    return 300 + 400 * (mach - 0.96) ** 2


def main():
    args = sys.argv[1:]
    kind, invert_above, no_growth, failure = "growth", None, False, "cell inversion"
    unstable_window = False
    if args and args[0] in ("--saturate", "--saturate-unstable"):
        kind, unstable_window, args = "saturate", args[0] == "--saturate-unstable", args[1:]
    if args and args[0] in ("--invert-above", "--fail-above"):
        failure = "cell inversion" if args[0] == "--invert-above" else "flow failure"
        invert_above, args = float(args[1]), args[2:]
    if args and args[0] in ("--no-growth", "--not-unstable"):
        no_growth, args = True, args[1:]
    bin_dir, case = args[0], args[1]
    kv = dict(x.split("=", 1) for x in args[2:])
    mach, rho = kv["MACH"], kv["RHO"]
    if "Q" in kv:
        speed = math.sqrt(2 * float(kv["Q"]) / float(rho))
        s = 1.2 * (speed / v0(float(mach)) - 1)
        run = os.path.join(case, f"M{mach}-q{kv['Q']}")
    else:
        s = 1.2 * (math.sqrt(float(rho) / rho0(float(mach))) - 1)
        run = os.path.join(case, f"M{mach}-rho{rho}")
    if invert_above is not None and float(rho) > invert_above:
        if failure == "flow failure":
            return flow_failure(case, run, mach, rho, s, no_growth)
        return inversion(case, run, mach, rho, s, no_growth)
    subprocess.check_call([os.path.join(bin_dir, "synthetic_run"), f"{kind}:{s!r}:0.02", mach, rho, run])
    subprocess.check_call([os.path.join(bin_dir, "classify"), "-q", os.path.join(run, "history.h5"), "-o",
                           os.path.join(run, "verdict.json")], stdout=subprocess.DEVNULL)
    if unstable_window:
        with open(os.path.join(run, "verdict.json")) as f:
            v = json.load(f)
        if v["class"] != "stable" and (v.get("envelope") or {}).get("ratio", 0) > 2:
            v["class"] = "unstable"
            v["plunge_m"]["growth_per_cycle"] = 0.0064
            v["plunge_m"]["growth_per_cycle_interval"] = [0.0021, 0.0108]
            v.pop("governing", None)
            with open(os.path.join(run, "verdict.json"), "w") as f:
                json.dump(v, f)
    with open(os.path.join(case, "runs.log"), "a") as f:
        f.write(f"{mach} {rho}\n")


def inversion(case, run, mach, rho, s, no_growth):
    """What delrun leaves when a cell inverts after 3 cycles of growth at s (1/s, 2 Hz)."""
    os.makedirs(run, exist_ok=True)
    g = math.exp(s * 0.5) - 1  # growth per cycle (amplitude ratio per cycle - 1)
    cycles = 3.0
    ratio = (1 + g) ** (cycles - 1)
    verdict = {"class": "undecided" if no_growth else "unstable", "category": "", "decided": False,
               "confidence": 0.5, "growth_per_cycle": None if no_growth else g,
               "growth_per_cycle_interval": [None, None] if no_growth else [0.9 * g, 1.1 * g],
               "frequency_hz": 2.0, "at_first_bending_cycles": cycles}
    why = (f"cell inversion at t = {cycles * 0.5:.6g} s ({cycles:.2f} first-bending cycles): tip amplitude reached "
           f"0.312 root chords ({ratio:.3g} times the first cycle's); verdict up to it: {verdict['class']}")
    st = {"state": "failed", "step": 1000, "first_bending_cycles_done": cycles, "first_bending_cycles_total": 20,
          "tip_amplitude_root_chords": 0.312, "message": "a fluid cell inverted at t = 1.5 s (step 1001)",
          "end_reason": why, "verdict": verdict}
    with open(os.path.join(run, "status.json"), "w") as f:
        json.dump(st, f, indent=1)
    with open(os.path.join(case, "runs.log"), "a") as f:
        f.write(f"{mach} {rho} inverted\n")
    return 1


def flow_failure(case, run, mach, rho, s, not_unstable):
    """What delrun leaves when the flow fails after 3 cycles of growth at s (1/s, 2 Hz): the verdict
    up to it unstable from the amplitude reached, classify's growth 0 (a window too short); with
    `not_unstable`, a failure within the first cycle (ratio 1, the verdict undecided)."""
    os.makedirs(run, exist_ok=True)
    g = math.exp(s * 0.5) - 1
    cycles = 0.8 if not_unstable else 3.0
    ratio = 1.0 if not_unstable else (1 + g) ** (cycles - 1)
    cls = "undecided" if not_unstable else "unstable"
    verdict = {"class": cls, "category": "undecided", "decided": False, "confidence": 0.0,
               "growth_per_cycle": 0.0, "growth_per_cycle_interval": [0.0, 0.0], "frequency_hz": 0.0,
               "at_first_bending_cycles": cycles}
    first = "non-physical flow state at node 12 (x = 0.1, 0.2, 0.3): rho = -0.01, p = 3"
    why = (f"flow failure at t = {cycles * 0.5:.6g} s ({cycles:.2f} first-bending cycles; {first}): tip amplitude "
           f"reached 0.412 root chords ({ratio:.3g} times the first cycle's); verdict up to it: {cls} [undecided], "
           f"confidence 0.000, growth +0.0000 per cycle [+0.0000, +0.0000], 0.000 Hz")
    st = {"state": "failed", "step": 1000, "first_bending_cycles_done": cycles, "first_bending_cycles_total": 20,
          "tip_amplitude_root_chords": 0.412, "message": first + "\nlast good state saved", "end_reason": why,
          "verdict": verdict}
    with open(os.path.join(run, "status.json"), "w") as f:
        json.dump(st, f, indent=1)
    with open(os.path.join(case, "runs.log"), "a") as f:
        f.write(f"{mach} {rho} flow failure\n")
    return 1


if __name__ == "__main__":
    sys.exit(main())
