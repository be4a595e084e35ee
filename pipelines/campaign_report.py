#!/usr/bin/python3
"""A campaign's report as one static HTML page (images embedded, no server, opens from disk):
the Mach x density map, the table of every point's verdict, and per point the tip response
(plunge and pitch against time, the verdict's window shaded), the phase plot (pitch against
plunge over the window) and the kinetic energy per mode.

    campaign_report.py verdicts.csv [--map map.png] [--status status.json] -o report.html

Every verdict listed in verdicts.csv is read with its history.h5 and, when beside it,
modal-ke.h5 (the run folder of verdict.json). Points of a status table (campaign_status.py
--json) that have no verdict yet are listed with their state.
"""
import argparse
import base64
import csv
import html
import io
import json
import os
import sys

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def png_data(fig):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=80)
    plt.close(fig)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode()


def file_data(path):
    with open(path, "rb") as f:
        return "data:image/png;base64," + base64.b64encode(f.read()).decode()


def history(path):
    with h5py.File(path, "r") as f:
        names = [n.decode() if isinstance(n, bytes) else n for n in f["series_columns"][()]]
        data = f["series"][()]
        chord = float(f.attrs.get("root_chord", 0.0)) or 1.0
    col = {n: data[:, i] for i, n in enumerate(names)}
    return col, chord


def point_figure(folder, v):
    """Tip response, phase plot and modal energies of one point, as an embedded PNG."""
    hist = os.path.join(folder, "history.h5")
    mke = os.path.join(folder, "modal-ke.h5")
    fig, ax = plt.subplots(1, 3, figsize=(15, 3.6), gridspec_kw={"width_ratios": [2, 1, 1.6]})
    try:
        col, chord = history(hist)
    except (OSError, KeyError) as e:
        ax[0].text(0.5, 0.5, f"no history: {e}", ha="center", transform=ax[0].transAxes)
        return png_data(fig)
    t, h, p = col["time"], col["tip_plunge"] / chord, np.degrees(col["tip_pitch"])
    w0, w1 = v.get("window_s", [t[0], t[-1]])
    ax[0].plot(t, h, lw=0.8, label="plunge / c_r")
    ax[0].axvspan(w0, w1, color="0.85", zorder=0, label="verdict window")
    ax0b = ax[0].twinx()
    ax0b.plot(t, p, lw=0.6, color="C1")
    ax0b.set_ylabel("tip pitch (deg)", color="C1")
    ax[0].set_xlabel("time (s)")
    ax[0].set_ylabel("tip plunge / root chord")
    ax[0].set_title("tip response")
    sel = (t >= w0) & (t <= w1)
    ax[1].plot(h[sel], p[sel], lw=0.7, color="C2")
    ax[1].set_xlabel("plunge / c_r")
    ax[1].set_ylabel("pitch (deg)")
    ph = v.get("pitch_phase_deg")
    ax[1].set_title("phase plot" + (f" (pitch {ph:+.0f}° from plunge)" if ph is not None else ""))
    if os.path.exists(mke):
        with h5py.File(mke, "r") as f:
            tm = f["time"][()].ravel()
            ke = f["kinetic_energy"][()]
            labels = [l.decode() if isinstance(l, bytes) else l for l in f["labels"][()]]
        k = min(4, ke.shape[1])
        ax[2].stackplot(tm, ke[:, :k].T, labels=labels[:k], alpha=0.85)
        ax[2].legend(fontsize=7, loc="upper right")
        ax[2].set_ylabel("kinetic energy (J)")
    else:
        ax[2].text(0.5, 0.5, "no modal-ke.h5", ha="center", transform=ax[2].transAxes)
    ax[2].set_xlabel("time (s)")
    ax[2].set_title("kinetic energy per mode")
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    return png_data(fig)


def fmt(x, spec):
    try:
        return format(float(x), spec)
    except (TypeError, ValueError):
        return "–"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("--map", help="the map PNG (plot_map.py)")
    ap.add_argument("--status", help="the status table as JSON (campaign_status.py --json)")
    ap.add_argument("--title", default="Flutter campaign")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.csv)))
    status = {}
    if a.status and os.path.exists(a.status):
        for s in json.load(open(a.status)):
            status[s["point"]] = s
    esc = html.escape
    out = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{esc(a.title)}</title><style>"
           "body{font-family:sans-serif;margin:1.5em;max-width:1300px} table{border-collapse:collapse}"
           "td,th{border:1px solid #bbb;padding:3px 7px;font-size:13px} th{background:#eee}"
           ".sw{display:inline-block;width:12px;height:12px;border:1px solid #333;margin-right:4px}"
           "img{max-width:100%} h2{margin-top:1.5em}</style></head><body>",
           f"<h1>{esc(a.title)}</h1>"]
    if a.map and os.path.exists(a.map):
        out.append(f"<h2 id='map'>Stability map</h2><img id='map-image' alt='stability map' src='{file_data(a.map)}'>")
    out.append("<h2 id='table'>Points</h2><table id='points'><tr><th>Mach</th><th>density (kg/m³)</th>"
               "<th>category</th><th>class</th><th>confidence</th><th>frequency (Hz) [interval]</th>"
               "<th>growth per cycle [interval]</th><th>damping ratio</th><th>state</th></tr>")
    points = []
    for r in rows:
        name = os.path.basename(os.path.dirname(os.path.abspath(r["verdict"])))
        st = status.get(name, {}).get("state", "")
        colour = r.get("colour") or "#9e9e9e"
        out.append(f"<tr><td>{fmt(r['mach'], 'g')}</td><td>{fmt(r['density'], 'g')}</td>"
                   f"<td><span class='sw' style='background:{esc(colour)}'></span>"
                   f"<a href='#{esc(name)}'>{esc(r.get('category', ''))}</a></td><td>{esc(r['class'])}</td>"
                   f"<td>{fmt(r['confidence'], '.2f')}</td>"
                   f"<td>{fmt(r['frequency_hz'], '.3f')} [{fmt(r.get('frequency_lo_hz'), '.3f')}, "
                   f"{fmt(r.get('frequency_hi_hz'), '.3f')}]</td>"
                   f"<td>{fmt(r.get('growth_per_cycle'), '+.4f')} [{fmt(r.get('growth_per_cycle_lo'), '+.4f')}, "
                   f"{fmt(r.get('growth_per_cycle_hi'), '+.4f')}]</td><td>{fmt(r.get('damping_ratio'), '.4f')}</td>"
                   f"<td>{esc(st)}</td></tr>")
        points.append((name, r))
    listed = {n for n, _ in points}
    for name, s in sorted(status.items()):
        if name not in listed:
            out.append(f"<tr><td>{fmt(s.get('mach'), 'g')}</td><td>{fmt(s.get('density'), 'g')}</td>"
                       f"<td>–</td><td>–</td><td>–</td><td>–</td><td>–</td><td>–</td>"
                       f"<td>{esc(s['state'])} {esc(s.get('message', ''))}</td></tr>")
    out.append("</table>")
    for name, r in points:
        v = json.load(open(r["verdict"]))
        cat = v.get("category", {})
        notes = "; ".join(v.get("notes", []))
        out.append(f"<h2 id='{esc(name)}'><span class='sw' style='background:{esc(cat.get('colour', '#9e9e9e'))}'>"
                   f"</span>{esc(name)}: {esc(cat.get('label', v['class']))}</h2>"
                   f"<p>{esc(v['class'])}, confidence {fmt(v['confidence'], '.2f')}, "
                   f"{fmt(v['frequency_hz'], '.3f')} Hz. {esc(notes)}</p>"
                   f"<img class='point' alt='response of {esc(name)}' "
                   f"src='{point_figure(os.path.dirname(os.path.abspath(r['verdict'])), v)}'>")
    out.append("</body></html>\n")
    tmp = a.output + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(out))
    os.replace(tmp, a.output)
    print(f"campaign_report: {len(points)} points -> {a.output}")


if __name__ == "__main__":
    sys.exit(main())
