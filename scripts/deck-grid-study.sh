#!/usr/bin/env bash
# Deck-grid convergence of the deck flow and its loads on study cases (docs/deckflow.md,
# "Grid convergence on the study's cases").
#
#   scripts/deck-grid-study.sh RUNS OUT "CELLS..." CASE...
#   e.g. scripts/deck-grid-study.sh runs /tmp/grid "750 1500 3000 6000" cg47_ss7_h150_u18
#
# For each case (its motion.h5 and ship file taken from a finished study in RUNS) and each
# target cell count, runs deckflow --cells N and loads into OUT/<case>/cells_N/, then prints one
# row per case and grid: cell size, CPU seconds, shipped volume and the load maxima, and writes
# them to OUT/grid.csv. BIN (default build/bin) names the executables.
set -euo pipefail
if [[ $# -lt 4 ]]; then
  sed -n '2,12p' "$0" >&2
  exit 2
fi
RUNS=$1 OUT=$2 CELLS=$3
shift 3
BIN=${BIN:-build/bin}
mkdir -p "$OUT"
for c in "$@"; do
  ship=${c%%_*}
  motion=$RUNS/$c/motion.h5
  [[ -f $motion ]] || { echo "deck-grid-study: $motion: no such file (run the study first)" >&2; exit 2; }
  for n in $CELLS; do
    d=$OUT/$c/cells_$n
    mkdir -p "$d"
    if [[ ! -f $d/loads.h5 ]]; then
      echo "[grid] $c cells=$n" >&2
      /usr/bin/time -f '%U %S' -o "$d/time" "$BIN/deckflow" -q --ship "data/ships/$ship.toml" --motion "$motion" \
        --cells "$n" --out "$d/deckflow.h5" 2> "$d/log.deckflow"
      "$BIN/loads" -q --deckflow "$d/deckflow.h5" --out "$d/loads.h5" 2> "$d/log.loads"
    fi
  done
done
/usr/bin/python3 - "$OUT" "$CELLS" "$@" <<'EOF'
import sys, h5py, csv
out, cells, cases = sys.argv[1], sys.argv[2].split(), sys.argv[3:]
cols = ["case", "cells", "dx_m", "cpu_s", "inflow_m3", "max_volume_m3"]
surf = ["deck", "bulwark_port", "bulwark_stbd", "bulkhead"]
for s in surf:
    cols += [f"{s}_force_max_kN", f"{s}_force_h3_kN", f"{s}_p_max_kPa"]
rows = []
for c in cases:
    for n in cells:
        d = f"{out}/{c}/cells_{n}"
        u, s_ = (float(x) for x in open(f"{d}/time").read().split()[-2:])
        with h5py.File(f"{d}/deckflow.h5", "r") as f:
            x = f["grid/x"][:]
            dx = float(x[1] - x[0])
            inflow = float(f["budget/inflow"][-1])
            vmax = float(f["budget/volume"][:].max())
        r = [c, n, dx, u + s_, inflow, vmax]
        with h5py.File(f"{d}/loads.h5", "r") as f:
            for s in surf:
                g = f.get(f"surfaces/{s}/stats")
                if g is None:
                    r += [float("nan")] * 3
                    continue
                r += [float(g["normal_force/maximum"][()]) / 1e3, float(g["normal_force/mean_highest_third"][()]) / 1e3,
                      float(g["max_pressure/maximum"][()]) / 1e3]
        rows.append(r)
with open(f"{out}/grid.csv", "w", newline="") as fh:
    w = csv.writer(fh)
    w.writerow(cols)
    w.writerows(rows)
fmt = lambda v: v if isinstance(v, str) else f"{v:.4g}"
print(" ".join(cols))
for r in rows:
    print(" ".join(fmt(v) for v in r))
EOF
