#!/usr/bin/python3
"""Gathers the verdicts of many run folders into one CSV table (the input of plot_map.py).

    collect_verdicts.py runs/*/verdict.json -o verdicts.csv

Mach number and density come from the run's history.h5 (its resolved configuration, keys
`mach` and `density`), or else from a folder name of the form M0.93-rho0.080.

The first columns are the headline figures (class, category and its colour, measured frequency
with its interval, the governing growth per cycle with its interval); then every number of every
verdict, flattened: nested keys joined by '.', two-element intervals as '.lo' and '.hi', modes as
'modes.<label>.<key>' (docs/verdict.md names each).
"""
import argparse
import csv
import json
import os
import re
import sys
import tomllib

import h5py

FIELDS = ["mach", "density", "class", "category", "colour", "decided", "confidence", "frequency_hz",
          "frequency_lo_hz", "frequency_hi_hz", "governing", "growth_per_cycle", "growth_per_cycle_lo",
          "growth_per_cycle_hi", "growth_rate_per_s", "growth_rate_lo_per_s", "growth_rate_hi_per_s",
          "damping_ratio", "amplitude_m", "dominant_mode", "bending_torsion", "chimney",
          "single_dof", "beating", "more_cycles_to_decide", "verdict"]
SKIP = {"schema", "producer", "command_line", "created", "history", "modal_ke", "notes"}


def flatten(v, prefix=""):
    """Every number, string and bool of a verdict as {dotted.key: value}."""
    out = {}
    if isinstance(v, dict):
        for k, x in v.items():
            if not prefix and k in SKIP:
                continue
            out.update(flatten(x, f"{prefix}{k}."))
    elif isinstance(v, list):
        if len(v) == 2 and all(x is None or isinstance(x, (int, float)) for x in v):
            out[prefix + "lo"], out[prefix + "hi"] = ("" if x is None else x for x in v)
        else:
            for i, x in enumerate(v):
                key = x.get("mode", str(i)) if isinstance(x, dict) else str(i)
                out.update(flatten(x, f"{prefix}{key}."))
    else:
        out[prefix.rstrip(".")] = "" if v is None else v
    return out


def governing_growth(v):
    """The growth that decided: the governing mode's modal velocity, else the tip plunge."""
    gov = v.get("governing", "tip_plunge")
    for m in v.get("modes", []):
        if gov == "mode " + m["mode"]:
            return m["velocity"]
    return v["plunge_m"]


def conditions(verdict_path, v):
    hist = v.get("history", {}).get("path", "")
    if hist and not os.path.isabs(hist) and not os.path.exists(hist):
        hist = os.path.join(os.path.dirname(verdict_path), os.path.basename(hist))
    try:
        with h5py.File(hist, "r") as f:
            cfg = f.attrs.get("config", "")
            cfg = cfg.decode() if isinstance(cfg, bytes) else str(cfg)
        c = tomllib.loads(cfg)
        return float(c["mach"]), float(c["density"])
    except (OSError, KeyError, ValueError, tomllib.TOMLDecodeError):
        pass
    m = re.search(r"M([0-9.]+)-rho([0-9.]+)", os.path.abspath(verdict_path))
    if not m:
        sys.exit(f"collect_verdicts: {verdict_path}: no Mach/density in the history config or the folder name")
    return float(m.group(1)), float(m.group(2).rstrip("."))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("verdicts", nargs="+")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    rows = []
    for p in a.verdicts:
        v = json.load(open(p))
        if v.get("schema") != "del.verdict/1":
            sys.exit(f"collect_verdicts: {p}: not a del.verdict/1 file")
        mach, rho = conditions(p, v)
        dom = v.get("dominant_modes") or [{}]
        g = governing_growth(v)
        cat = v.get("category", {"name": v["class"], "colour": ""})
        fi = v.get("frequency_interval_hz", [None, None])
        gi, ri = g["growth_per_cycle_interval"], g["growth_rate_interval_per_s"]
        blank = lambda x: "" if x is None else x
        row = {"mach": mach, "density": rho, "class": v["class"], "category": cat["name"], "colour": cat["colour"],
               "decided": v.get("decided", ""), "confidence": v["confidence"], "frequency_hz": v["frequency_hz"],
               "frequency_lo_hz": blank(fi[0]), "frequency_hi_hz": blank(fi[1]), "governing": v.get("governing", ""),
               "growth_per_cycle": blank(g["growth_per_cycle"]), "growth_per_cycle_lo": blank(gi[0]),
               "growth_per_cycle_hi": blank(gi[1]), "growth_rate_per_s": blank(g["growth_rate_per_s"]),
               "growth_rate_lo_per_s": blank(ri[0]), "growth_rate_hi_per_s": blank(ri[1]),
               "damping_ratio": blank(g["damping_ratio"]), "amplitude_m": blank(v["plunge_m"]["amplitude"]),
               "dominant_mode": dom[0].get("mode", ""),
               **{k: v["flags"].get(k, "") for k in ("bending_torsion", "chimney", "single_dof", "beating")},
               "more_cycles_to_decide": blank(v.get("more_cycles_to_decide", "")), "verdict": p}
        for k, x in flatten(v).items():
            row.setdefault(k, x)
        rows.append(row)
    rows.sort(key=lambda r: (r["mach"], r["density"]))
    extra = sorted({k for r in rows for k in r} - set(FIELDS))
    tmp = a.output + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, FIELDS + extra, restval="")
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, a.output)
    print(f"collect_verdicts: {len(rows)} runs -> {a.output}")


if __name__ == "__main__":
    main()
