#!/usr/bin/env python3
"""How thick is the crown sheet, in particle spacings and in drop diameters? (docs/validation.md
§3: "The crown base against resolution in 2-D" and "What the 3-D crown base answers to".)

If the sheet thins to a fixed number of spacings at every level, its thickness is set by the
discretisation (the pair force's range is 5 Δx), not by the flow, and a quantity that depends
on it (the rim's capillary retraction, the crown height) cannot converge; if it keeps a fixed
fraction of D0, it is resolved.

Two ways in, both through sph_snapshot_csv (bench/validation/snapshot_to_csv.cpp):

  1. a batch run with snapshots (`sph-batch BATCH.json --snapshots`): every ok case's
     snapshots DIR/snapshots/<case>/snapshots/snap_<k>.h5 (one per outcome frame; frame k is
     entry k of the case's time series), read at t* = 1, 2, 3, 4, 5:

         /usr/bin/python3 bench/validation/sheet_thickness.py RUN_DIR \\
             --csv-tool build/release/bench/validation/sph_snapshot_csv -o OUT.csv

  2. particle files of one case given by hand — snapshots or the 10-minute saves
     (checkpoints) of a run in progress, which sph-batch takes at an outcome frame — with the
     case's record (DIR/cases/<hash>.json) for Δx, D0, h_f and the frames' times:

         /usr/bin/python3 bench/validation/sheet_thickness.py --record CASE.json SAVE.h5 ... \\
             --csv-tool build/release/bench/validation/sph_snapshot_csv -o OUT.csv

One row per case and time goes to OUT (CSV: resolution, t*, thickness in Δx and in D0, sides
measured, case). The measurement, per particle file:
  1. the main body: the largest set of fluid particles linked by distances below 1.5 Δx
     (the crown, the lamella and the film; detached droplets are other sets);
  2. the horizontal coordinate is x in 2-D (a planar drop symmetric about x = 0: both halves
     are read, one "side" each) and r = sqrt(x² + y²) in 3-D (z up; one side);
  3. in each layer of height 2 Δx from h_f + 3 Δx up to 80 % of the main body's top on that
     side, the crown wall is the outermost run of main-body particles whose gaps in the
     horizontal coordinate stay below 2 Δx (a disordered sheet is linked diagonally, so a
     thinner layer or a smaller gap splits it). Its horizontal width is its liquid over the
     layer's height and its length along the wall: each particle stands for Δx^d of liquid
     (m/ρ), and the wall's length is 1 in 2-D (per unit depth) and φ r̄ in 3-D, with r̄ the
     run's mean radius and φ the liquid's angular span (π/2 when the file holds the quarter
     x, y ≥ 0, as a checkpoint of a case between mirror planes does; 2π for a whole domain,
     and for a snapshot, which sph-batch writes as the unfolded whole flow), so
     w = n Δx^d / (2 Δx · length);
  4. the sheet is inclined: its mid-line x_m(z) has slope s = dx_m/dz, and the thickness
     normal to it is w / sqrt(1 + s²);
  5. the sheet's thickness is the median over the layers (the rim at the top and the foot at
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
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

LINK_DX = 1.5        # particles closer than this many spacings belong to one body
LAYER_DX = 2.0       # height of a layer, and the largest gap inside the wall
FOOT_DX = 3.0        # layers start this many spacings above the film's surface
TOP_FRACTION = 0.8   # and end at this fraction of the main body's height on that side
MIN_LAYERS = 3       # fewer measured layers: no thickness for that side
TIMES = (1.0, 2.0, 3.0, 4.0, 5.0)
FRAME_TOL = 0.051    # a file is read as frame t* when it lies this close to it


def read_particles(tool, path):
    """(header dict, structured array x, y, z, vx, vy, vz, kind, block) of a particle file."""
    run = subprocess.run([tool, str(path)], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"sheet_thickness: {tool} could not read {path}: {run.stderr.strip()}")
    out = run.stdout
    header, rows = {}, []
    for ln in out.splitlines():
        if ln.startswith("#"):
            key, _, value = ln[1:].strip().partition(" ")
            header[key] = value
        else:
            rows.append(ln)
    data = np.genfromtxt(io.StringIO("\n".join(rows)), delimiter=",", names=True)
    return header, data


def main_body(points, dx):
    """Indices of the largest set of points linked by distances < LINK_DX dx."""
    # query_pairs takes distances ≤ r; the link is strictly shorter than LINK_DX dx.
    pairs = cKDTree(points).query_pairs(LINK_DX * dx * (1.0 - 1e-12), output_type="ndarray")
    n = len(points)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    return np.flatnonzero(label == np.argmax(np.bincount(label)))


def wall_layers(h, z, dx, film_top):
    """(z, h_in, h_out, n) of the crown wall in each layer, h the horizontal coordinate (≥ 0)."""
    if len(z) == 0:
        return []
    top = film_top + TOP_FRACTION * (z.max() - film_top)
    layers = []
    z0 = film_top + FOOT_DX * dx
    while z0 + LAYER_DX * dx <= top:
        hs = np.sort(h[(z >= z0) & (z < z0 + LAYER_DX * dx)])[::-1]
        if len(hs):
            k = 0
            while k + 1 < len(hs) and hs[k] - hs[k + 1] < LAYER_DX * dx:
                k += 1
            layers.append((z0 + 0.5 * LAYER_DX * dx, hs[k], hs[0], k + 1))
        z0 += LAYER_DX * dx
    return layers


def sheet_thickness(layers, dx, dimension, span):
    """Median normal thickness of the wall over its layers (None when too few). span: the
    liquid's angular span in 3-D (the wall's length in a layer is span × its mean radius)."""
    if len(layers) < MIN_LAYERS:
        return None
    zl = np.array([l[0] for l in layers])
    mid = np.array([0.5 * (l[1] + l[2]) for l in layers])
    count = np.array([l[3] for l in layers], float)
    length = np.ones_like(mid) if dimension == 2 else span * mid
    width = count * dx ** dimension / (LAYER_DX * dx * length)
    slope = np.gradient(mid, zl)
    return float(np.median(width / np.sqrt(1.0 + slope ** 2)))


def angular_span(x, y, dx):
    """The angular span of the liquid around the axis: π/2 when it lies in the quarter x, y ≥ 0
    (a checkpoint of a case between two mirror planes holds that quarter), π in a half x ≥ 0
    or y ≥ 0 (one mirror plane), 2π otherwise (a whole domain, or a snapshot, which sph-batch
    writes as the unfolded whole flow). A particle within a spacing of a plane counts as on it."""
    halves = int(x.min() > -dx) + int(y.min() > -dx)
    return 2 * math.pi / 2 ** halves


def measure(d, dx, film_top, dimension):
    """The sheet thickness on each side of one particle file's particles d (a list, empty
    when unmeasured)."""
    fluid = d["kind"] == 0
    if dimension == 2:
        pts = np.stack([d["x"][fluid], d["y"][fluid]], axis=1)
    else:
        pts = np.stack([d["x"][fluid], d["y"][fluid], d["z"][fluid]], axis=1)
    body = pts[main_body(pts, dx)]
    out = []
    if dimension == 2:
        for side in (1.0, -1.0):
            half = side * body[:, 0] > 0
            out.append(sheet_thickness(wall_layers(side * body[half, 0], body[half, 1], dx, film_top), dx, 2, None))
    else:
        r = np.hypot(body[:, 0], body[:, 1])
        span = angular_span(body[:, 0], body[:, 1], dx)
        out.append(sheet_thickness(wall_layers(r, body[:, 2], dx, film_top), dx, 3, span))
    return [t for t in out if t is not None]


def row(case, resolution, t_star, sides, dx, d0):
    t = float(np.mean(sides))
    print(f"{case}, D/dx = {resolution:g}, t* = {t_star:.2f}: sheet {t / dx:.2f} dx = {t / d0:.4f} D0 "
          f"(sides {', '.join(f'{s / dx:.2f}' for s in sides)} dx)")
    return (case, int(round(resolution)), t_star, t / dx, t / d0, len(sides))


def from_run(run, tool):
    """Rows of every ok case of a batch run with --snapshots, at TIMES."""
    doc = json.loads((run / "outcomes.json").read_text())
    rows = []
    for c in doc["cases"]:
        if c.get("status") != "ok":
            print(f"sheet_thickness: {c['case']} is {c.get('status')}, skipped", file=sys.stderr)
            continue
        snaps = run / "snapshots" / c["case"] / "snapshots"
        ts = c["time_series"]["t_star"]
        dx, d0, hf = c["dx"], c["D0"], c["h_f"]
        dim = int(c.get("dimension", 2))
        for t_star in TIMES:
            k = min(range(len(ts)), key=lambda i: abs((ts[i] if ts[i] is not None else -9) - t_star))
            snap = snaps / f"snap_{k:06d}.h5"
            if abs(ts[k] - t_star) > FRAME_TOL or not snap.exists():
                continue
            sides = measure(read_particles(tool, snap)[1], dx, hf, dim)
            if sides:
                rows.append(row(c["case"], c["resolution"], t_star, sides, dx, d0))
    return rows


def record_frame(rec, time):
    """The frame of a case's record that a particle file holding the simulation's time `time`
    (s) was taken at, or None when no frame lies within FRAME_TOL t* of it. The series' t is
    the time since contact; a file holds the simulation's time, which starts at the first
    frame (t[0] < 0: the drop falls through its gap first)."""
    ts = rec["time_series"]
    t_sim = np.asarray(ts["t"], float) - ts["t"][0]
    k = int(np.argmin(np.abs(t_sim - time)))
    return k if abs(t_sim[k] - time) <= FRAME_TOL * rec["row"]["D0"] / rec["row"]["U"] else None


def files_at_frames(record_path, files, tool, script):
    """(record, frame, particles) of each particle file of one case, at the record's frame of
    the time it holds; a file at no frame is skipped with a line on stderr naming `script`."""
    rec = json.loads(pathlib.Path(record_path).read_text())
    for f in files:
        header, d = read_particles(tool, f)
        time = float(header["time_s"])
        k = record_frame(rec, time)
        if k is None:
            print(f"{script}: {f}: time {time:.6g} s is no frame of the record, skipped", file=sys.stderr)
            continue
        yield rec, k, d


def from_files(record_path, files, tool):
    """Rows of the given particle files of one case, each at the record's frame of its time."""
    rows = []
    for rec, k, d in files_at_frames(record_path, files, tool, "sheet_thickness"):
        r = rec["row"]
        t_star = rec["time_series"]["t_star"][k]
        sides = measure(d, r["dx"], r["h_f"], int(r["dimension"]))
        if sides:
            rows.append(row(r["case"], r["resolution"], t_star, sides, r["dx"], r["D0"]))
    return sorted(rows, key=lambda x: x[2])


def particle_file_arguments(doc):
    """The command line of a script that reads particle files (this one, crown_jump.py): a
    batch run with snapshots, or with --record the particle files of one case."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("inputs", nargs="+", help="a sph-batch output folder run with --snapshots, or with --record "
                                              "the particle files (snapshots, checkpoints) of that case")
    ap.add_argument("--record", help="the case record (DIR/cases/<hash>.json) of the particle files given")
    ap.add_argument("--csv-tool", required=True, help="the sph_snapshot_csv program")
    ap.add_argument("-o", "--out", required=True, help="CSV to write")
    return ap


def read_inputs(ap, args, files_reader, run_reader):
    """The rows of the inputs the command line named: files_reader(record, files, tool) for
    particle files with --record, run_reader(run folder, tool) for one batch run."""
    if args.record:
        return files_reader(args.record, args.inputs, args.csv_tool)
    if len(args.inputs) == 1:
        return run_reader(pathlib.Path(args.inputs[0]), args.csv_tool)
    ap.error("several inputs need --record (they are the particle files of one case)")


def main():
    ap = particle_file_arguments(__doc__)
    args = ap.parse_args()
    rows = read_inputs(ap, args, from_files, from_run)
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.open("w") as f:
        f.write("# crown sheet thickness normal to the sheet, median over its height (sheet_thickness.py)\n")
        f.write("resolution,t_star,thickness_dx,thickness_D0,sides,case\n")
        for r in rows:
            f.write(f"{r[1]},{r[2]:g},{r[3]:.3f},{r[4]:.5f},{r[5]},{r[0]}\n")
    print(f"sheet_thickness: {len(rows)} rows -> {out}")


if __name__ == "__main__":
    main()
