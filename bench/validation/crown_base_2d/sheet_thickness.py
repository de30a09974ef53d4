#!/usr/bin/env python3
"""How thick is the crown sheet, in particle spacings and in drop diameters, at each level of
the 2-D crown-base study? (docs/validation.md §3, "The crown base against resolution in 2-D".)

If the sheet thins to a fixed number of spacings at every level, its thickness is set by the
discretisation (the pair force's range is 5 Δx), not by the flow, and a quantity that depends
on it (the rim's capillary retraction, the crown height) cannot converge; if it keeps a fixed
fraction of D0, it is resolved.

Reads the particle snapshots that `sph-batch crown_base_2d.json --snapshots` writes
(DIR/snapshots/<case>/snapshots/snap_<k>.h5, one per outcome frame; frame k is entry k of
the case's time series) through sph_snapshot_csv (bench/validation/snapshot_to_csv.cpp), and
writes one row per level and time to OUT (CSV, committed beside the study's table):

    /usr/bin/python3 bench/validation/crown_base_2d/sheet_thickness.py RUN_DIR \\
        --csv-tool build/release/bench/validation/sph_snapshot_csv \\
        -o bench/validation/crown_base_2d/results/sheet_thickness.csv

The measurement, per snapshot (a planar drop, symmetric about x = 0; both halves are read):
  1. the main body: the largest set of fluid particles linked by distances below 1.5 Δx
     (the crown, the lamella and the film; detached droplets are other sets);
  2. in each layer of height 2 Δx from h_f + 3 Δx up to 80 % of the main body's top on that
     side, the crown wall is the outermost run of main-body particles whose gaps along x stay
     below 2 Δx (a disordered sheet is linked diagonally, so a thinner layer or a smaller gap
     splits it); its horizontal width is its area over the layer's height,
     w = n Δx² / (2 Δx) with n particles (each stands for Δx² of liquid, m/ρ);
  3. the sheet is inclined: its mid-line x_m(y) has slope s = dx_m/dy, and the thickness
     normal to it is w / sqrt(1 + s²);
  4. the sheet's thickness is the median over the layers (the rim at the top and the foot at
     the film are thicker and are the ends of the range, not its middle).
"""
import argparse
import io
import json
import math
import pathlib
import subprocess
import sys

import numpy as np

LINK_DX = 1.5        # particles closer than this many spacings belong to one body
LAYER_DX = 2.0       # height of a layer, and the largest gap along x inside the wall
FOOT_DX = 3.0        # layers start this many spacings above the film's surface
TOP_FRACTION = 0.8   # and end at this fraction of the main body's height on that side
MIN_LAYERS = 3       # fewer measured layers: no thickness for that side
TIMES = (1.0, 2.0, 3.0, 4.0, 5.0)


def read_snapshot(tool, path):
    out = subprocess.run([tool, str(path)], check=True, capture_output=True, text=True).stdout
    lines = [ln for ln in out.splitlines() if not ln.startswith("#")]
    data = np.genfromtxt(io.StringIO("\n".join(lines)), delimiter=",", names=True)
    return data


def main_body(x, y, dx):
    """Indices of the largest set of points linked by distances < LINK_DX dx (grid + BFS)."""
    link = LINK_DX * dx
    cell = {}
    keys = np.floor(np.stack([x, y], axis=1) / link).astype(np.int64)
    for i, (a, b) in enumerate(keys):
        cell.setdefault((a, b), []).append(i)
    label = np.full(len(x), -1, dtype=np.int64)
    sizes = []
    for start in range(len(x)):
        if label[start] >= 0:
            continue
        lab = len(sizes)
        label[start] = lab
        stack, n = [start], 0
        while stack:
            i = stack.pop()
            n += 1
            a, b = keys[i]
            for da in (-1, 0, 1):
                for db in (-1, 0, 1):
                    for j in cell.get((a + da, b + db), ()):
                        if label[j] < 0 and (x[j] - x[i]) ** 2 + (y[j] - y[i]) ** 2 < link * link:
                            label[j] = lab
                            stack.append(j)
        sizes.append(n)
    return np.flatnonzero(label == int(np.argmax(sizes)))


def wall_layers(x, y, dx, film_top):
    """(y, x_in, x_out, n) of the crown wall in each layer of one half (x > 0) of the main body."""
    if len(y) == 0:
        return []
    top = film_top + TOP_FRACTION * (y.max() - film_top)
    layers = []
    y0 = film_top + FOOT_DX * dx
    while y0 + LAYER_DX * dx <= top:
        xs = np.sort(x[(y >= y0) & (y < y0 + LAYER_DX * dx)])[::-1]
        if len(xs):
            k = 0
            while k + 1 < len(xs) and xs[k] - xs[k + 1] < LAYER_DX * dx:
                k += 1
            layers.append((y0 + 0.5 * LAYER_DX * dx, xs[k], xs[0], k + 1))
        y0 += LAYER_DX * dx
    return layers


def sheet_thickness(layers, dx):
    """Median normal thickness of the wall over its layers (None when too few)."""
    if len(layers) < MIN_LAYERS:
        return None
    yl = np.array([l[0] for l in layers])
    mid = np.array([0.5 * (l[1] + l[2]) for l in layers])
    width = np.array([l[3] * dx / LAYER_DX for l in layers])
    slope = np.gradient(mid, yl)
    return float(np.median(width / np.sqrt(1.0 + slope ** 2)))


def measure(tool, snap, dx, film_top):
    d = read_snapshot(tool, snap)
    fluid = d["kind"] == 0
    x, y = d["x"][fluid], d["y"][fluid]
    body = main_body(x, y, dx)
    xb, yb = x[body], y[body]
    out = []
    for side in (1.0, -1.0):
        half = side * xb > 0
        out.append(sheet_thickness(wall_layers(side * xb[half], yb[half], dx, film_top), dx))
    return [t for t in out if t is not None]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", help="sph-batch output folder of crown_base_2d.json run with --snapshots")
    ap.add_argument("--csv-tool", required=True, help="the sph_snapshot_csv program")
    ap.add_argument("-o", "--out", required=True, help="CSV to write")
    args = ap.parse_args()
    run = pathlib.Path(args.run_dir)
    doc = json.loads((run / "outcomes.json").read_text())
    rows = []
    for c in doc["cases"]:
        if c.get("status") != "ok":
            print(f"sheet_thickness: {c['case']} is {c.get('status')}, skipped", file=sys.stderr)
            continue
        snaps = run / "snapshots" / c["case"] / "snapshots"
        ts = c["time_series"]["t_star"]
        dx, d0, hf = c["dx"], c["D0"], c["h_f"]
        for t_star in TIMES:
            k = min(range(len(ts)), key=lambda i: abs((ts[i] if ts[i] is not None else -9) - t_star))
            snap = snaps / f"snap_{k:06d}.h5"
            if abs(ts[k] - t_star) > 0.051 or not snap.exists():
                continue
            sides = measure(args.csv_tool, snap, dx, hf)
            if not sides:
                continue
            t = float(np.mean(sides))
            rows.append((int(round(c["resolution"])), t_star, t / dx, t / d0, len(sides)))
            print(f"D/dx = {rows[-1][0]}, t* = {t_star}: sheet {t / dx:.2f} dx = {t / d0:.4f} D0 "
                  f"(sides {', '.join(f'{s / dx:.2f}' for s in sides)} dx)")
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.open("w") as f:
        f.write("# crown sheet thickness normal to the sheet, median over its height (sheet_thickness.py)\n")
        f.write("resolution,t_star,thickness_dx,thickness_D0,sides\n")
        for r in rows:
            f.write(f"{r[0]},{r[1]:g},{r[2]:.3f},{r[3]:.5f},{r[4]}\n")
    print(f"sheet_thickness: {len(rows)} rows -> {out}")


if __name__ == "__main__":
    main()
