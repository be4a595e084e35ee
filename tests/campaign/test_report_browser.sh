#!/usr/bin/env bash
# The campaign report in a real browser: synthetic runs of every category through modal-ke,
# classify, collect_verdicts, plot_map, campaign_status and campaign_report; the page is opened
# from disk by headless Chromium and screenshotted, and the screenshot must show the map and the
# table (pixels of the category colours: stable green, bending-torsion red, chimney cyan, from
# the map's markers and the table's swatches) and the per-point plots below (a tall page).
# Skipped (exit 77) when chromium is not installed (pipelines/install-deps.sh --browser).
set -euo pipefail
bin=$1 src=$2 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
py=/usr/bin/python3
browser=$(command -v chromium || command -v chromium-browser || true)
[[ -n $browser ]] || { echo "SKIP: chromium not installed"; exit 77; }
i=0
for kind in stable neutral lco unstable chimney; do
  i=$((i + 1))
  run=$work/M0.9$i-rho0.0$((i + 2))0
  "$bin/synthetic_run" $kind 0.9$i 0.0$((i + 2)) "$run" > /dev/null
  "$bin/modal-ke" -q "$run/history.h5" "$run/modes.h5" -o "$run/modal-ke.h5"
  "$bin/classify" -q "$run/history.h5" "$run/modal-ke.h5" -o "$run/verdict.json" > /dev/null
done
$py "$src/pipelines/collect_verdicts.py" "$work"/M*/verdict.json -o "$work/verdicts.csv"
$py "$src/pipelines/plot_map.py" "$work/verdicts.csv" -o "$work/map.png"
$py "$src/pipelines/campaign_status.py" "$work"/M* "$work/M0.99-rho0.5" --json "$work/status.json" > /dev/null
$py "$src/pipelines/campaign_report.py" "$work/verdicts.csv" --map "$work/map.png" --status "$work/status.json" \
  -o "$work/report.html"
# A fresh profile: nothing of the machine's browser state is read or kept.
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir="$work/profile" \
  --window-size=1300,6000 --screenshot="$work/shot.png" "file://$work/report.html" > "$work/browser.log" 2>&1 || {
  cat "$work/browser.log"; exit 1; }
$py - "$work/shot.png" <<'PY'
import sys
import matplotlib.image as mpimg
import numpy as np
img = mpimg.imread(sys.argv[1])[:, :, :3]
h, w = img.shape[:2]
assert (h, w) == (6000, 1300), (h, w)
def rows_with(hex_colour, tol=0.03):
    c = np.array([int(hex_colour[i:i + 2], 16) / 255 for i in (1, 3, 5)])
    hit = np.all(np.abs(img - c) < tol, axis=2)
    return np.nonzero(hit.any(axis=1))[0], int(hit.sum())
for name, colour in (("stable", "#2ca02c"), ("bending-torsion flutter", "#d62728"), ("chimney", "#17becf")):
    rows, n = rows_with(colour)
    assert n >= 50, f"{name} ({colour}): {n} pixels in the screenshot"
    print(f"{name}: {n} pixels, first at row {rows[0]}")
# The per-point figures fill the page below the table: non-white content deep down the page.
content = np.nonzero((img < 0.9).any(axis=2).any(axis=1))[0]
assert content.max() > 3000, f"page content ends at row {content.max()}"
print(f"screenshot {w}x{h}, content down to row {content.max()}")
PY
echo "campaign report: rendered by $(basename "$browser") and checked"
