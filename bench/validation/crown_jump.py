#!/usr/bin/env python3
"""Does the crown base move as the kinematic discontinuity its own lamella sets?
(docs/validation.md §3, "Why the ideal crown base grows slower than √t".)

In Yarin–Weiss's theory the crown base is a kinematic discontinuity between the lamella
spreading from the drop (thickness h_l, radial velocity u_l) and the film ahead of it (h_f,
u_f). In the base's frame
the two streams meet and turn up into the sheet; without surface tension, gravity and the
sheet's own inertia, the radial momentum they bring in balances (Yarin & Weiss, J. Fluid
Mech. 283, 141 (1995); Roisman & Tropea, J. Fluid Mech. 472, 373 (2002), with σ = 0):

    h_l (u_l − Ṙ)² = h_f (Ṙ − u_f)²   ⇒   Ṙ_jump = (u_l √h_l + u_f √h_f) / (√h_l + √h_f).

Yarin–Weiss's R ∝ √t is this condition with a lamella as thick as the film (h_l = h_f, so
Ṙ = u_l / 2) moving at the free-spreading velocity u_l = R / t: then Ṙ t / R = ½. A lamella
thinner than the film (h_l < h_f), or slower than R / t, gives a local exponent
n_loc = Ṙ t / R below ½. This script measures, from the particles, where the lamella ends
(r_in) and its state there, and compares

  * the jump condition's speed Ṙ_jump (film at rest, u_f = 0) and exponent
    n_jump = Ṙ_jump t / r_in with the measured speeds and exponents n = Ṙ t / R of the
    lamella's edge r_in and of the crown base R of the record (D_base / 2: where the film's
    surface first rises, docs/outcomes);
  * the lamella with Yarin–Weiss's assumptions: h_l / h_f (1 in Yarin–Weiss) and u_l t / r_in
    (1 in Yarin–Weiss).

Without surface tension the film is drawn up into the sheet over a ramp ("the foot", R − r_in,
a fraction of D0 wide): the record's R is the ramp's toe, r_in its heel.

Two ways in, both through sph_snapshot_csv (bench/validation/snapshot_to_csv.cpp), as
sheet_thickness.py:

  1. a batch run with snapshots (`sph-batch BATCH.json --snapshots`), every frame from t* = 0.5:

         /usr/bin/python3 bench/validation/crown_jump.py RUN_DIR \\
             --csv-tool build/release/bench/validation/sph_snapshot_csv -o OUT.csv

  2. particle files of one case (snapshots or the saves sph-batch takes at outcome frames)
     with the case's record (DIR/cases/<hash>.json):

         /usr/bin/python3 bench/validation/crown_jump.py --record CASE.json SAVE.h5 ... \\
             --csv-tool build/release/bench/validation/sph_snapshot_csv -o OUT.csv

The measurement, per particle file (3-D, z up, r = √(x² + y²)):
  1. the main body (sheet_thickness.main_body: fluid particles linked below 1.5 Δx), so that
     flying droplets and the lamella's stray particles do not count;
  2. the radial profile of its column thickness (the particles' volume, Δx³ each, over each
     annulus' area) and mean radial velocity, in bins of 2 Δx from 0.2 R to R;
  3. r_in is the bin where the radial velocity peaks (inside it the lamella accelerates
     outward, outside it the foot slows it down); h_l and u_l are the mean of that bin and
     the one inside it. The lamella is "whole" (column whole = 1) when every bin from 0.2 R
     to r_in holds at least a layer (h ≥ Δx): a layer thinner than a particle is no longer a
     layer, it breaks into stray particles, and a broken lamella's reading is of its remains
     or of the foot;
  4. the speeds: the slope of a straight line through R(t) over the record's frames within
     ±0.3 t* of t, and through r_in(t) over the files within ±0.3 t* (or the files' spacing,
     when that is wider) — R and r_in are read on particles, so a single frame's difference
     is a whole spacing or none.
"""
import json
import math
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from sheet_thickness import (angular_span, files_at_frames, main_body,  # noqa: E402
                             particle_file_arguments, read_inputs, read_particles)

SLOPE_HALF_WIDTH = 0.3      # a speed from the frames within this many t* of the file's
FIGURE_TIMES = (1.5, 3.0, 4.0)  # the figure's panels: the files nearest these t*
SLICES = {}                 # t* -> the plane y ≈ 0 of that file, for the figure
FIRST_T_STAR = 0.5          # frames before this (the crown forming) are not read
BIN_DX = 2.0                # radial bins of this many spacings
INNER_FROM = 0.2            # the lamella is searched from this fraction of R outward


def radial_profile(r, vr, radius, dx, span):
    """(bin centres, column thickness, mean radial velocity) of the main body's particles in
    radial bins of BIN_DX spacings from INNER_FROM R to R; a bin's thickness is its particles'
    volume (Δx³ each) over its annulus' area."""
    edges = np.arange(INNER_FROM * radius, radius + 1e-12, BIN_DX * dx)
    centres, thick, vel = [], [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (r >= lo) & (r < hi)
        centres.append(0.5 * (lo + hi))
        thick.append(sel.sum() * dx ** 3 / (0.5 * span * (hi * hi - lo * lo)))
        vel.append(vr[sel].mean() if sel.any() else np.nan)  # an empty bin: no velocity
    return np.array(centres), np.array(thick), np.array(vel)


def jump_speed(h_l, u_l, h_f, u_f=0.0):
    """Ṙ of a kinematic discontinuity between a lamella (h_l, u_l) and a film (h_f, u_f)."""
    a, b = math.sqrt(h_l), math.sqrt(h_f)
    return (u_l * a + u_f * b) / (a + b)


def line_slope(t, y, t_at, half_width=SLOPE_HALF_WIDTH):
    """Slope of a straight line through y(t) over |t − t_at| ≤ half_width, or None with
    fewer than three points."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    sel = np.isfinite(y) & (np.abs(t - t_at) <= half_width + 1e-9)
    if sel.sum() < 3:
        return None
    return float(np.polyfit(t[sel], y[sel], 1)[0])


def measure(d, rec, k):
    """The base and its lamella in the particle file d at the record's frame k (None when
    the frame has no crown base): r_in, the lamella's edge, is where the lamella's radial
    velocity peaks (inside it the lamella accelerates outward, outside it the base's foot
    slows it down), and the lamella's state (h_l, u_l) is the mean of that bin and the one
    inside it."""
    row, ts = rec["row"], rec["time_series"]
    dx, d0, hf, u = row["dx"], row["D0"], row["h_f"], row["U"]
    if ts["D_base"][k] is None:
        return None
    radius = 0.5 * ts["D_base"][k]
    fluid = d["kind"] == 0
    pts = np.stack([d["x"][fluid], d["y"][fluid], d["z"][fluid]], axis=1)
    vel = np.stack([d["vx"][fluid], d["vy"][fluid]], axis=1)
    body = main_body(pts, dx)
    pts, vel = pts[body], vel[body]
    r = np.hypot(pts[:, 0], pts[:, 1])
    vr = (pts[:, 0] * vel[:, 0] + pts[:, 1] * vel[:, 1]) / np.maximum(r, 1e-30)
    centres, thick, speed = radial_profile(r, vr, radius, dx, angular_span(pts[:, 0], pts[:, 1], dx))
    if np.isfinite(speed).sum() < 3:
        return None
    i = int(np.nanargmax(speed))
    if i == 0 or not np.isfinite(speed[i - 1]):
        return None
    # A lamella is whole when every bin from 0.2 R to its edge holds at least a layer of
    # particles; once it has broken, the peak may be in the foot and the reading is not of a
    # lamella.
    whole = bool(np.all(thick[:i + 1] >= dx))
    r_in = float(centres[i])
    h_l = float(thick[i - 1:i + 1].mean())
    u_l = float(speed[i - 1:i + 1].mean())
    t_star = ts["t_star"][k]
    t = t_star * d0 / u
    # The plane y ≈ 0, x > 0 for the figure: in a quarter domain the mirror plane's side.
    cut = (pts[:, 1] >= 0) & (pts[:, 1] < dx) & (pts[:, 0] > 0)
    SLICES[t_star] = (pts[cut, 0] / d0, pts[cut, 2] / d0, vr[cut] / u, radius / d0, r_in / d0, hf / d0)
    jump = jump_speed(h_l, u_l, hf)
    return dict(resolution=int(round(row["resolution"])), t_star=t_star, R_D0=radius / d0,
                r_in_D0=r_in / d0, foot_D0=(radius - r_in) / d0, foot_dx=(radius - r_in) / dx,
                whole=int(whole), hl_hf=h_l / hf, hl_dx=h_l / dx, ul_U=u_l / u, ul_t_r=u_l * t / r_in,
                Rdot_jump_U=jump / u, n_jump=jump * t / r_in, case=row["case"])


def with_speeds(rows, rec):
    """Add to each row (of one case, sorted in time) the measured speeds of the record's base R
    (the foot's toe; from the D_base series, every frame) and of the lamella's edge r_in (the
    heel; from the rows themselves), and the local exponents n = Ṙ t / R they give."""
    ts = rec["time_series"]
    d0 = rec["row"]["D0"]
    r_out = [np.nan if v is None else 0.5 * v / d0 for v in ts["D_base"]]
    t_rows = [x["t_star"] for x in rows]
    r_rows = [x["r_in_D0"] for x in rows]
    for i, x in enumerate(rows):
        s_out = line_slope(ts["t_star"], r_out, x["t_star"])
        # Saves lie farther apart than frames: the window reaches at least the file before
        # and the one after.
        gaps = [t_rows[j + 1] - t_rows[j] for j in (i - 1, i) if 0 <= j < len(rows) - 1]
        s_in = line_slope(t_rows, r_rows, x["t_star"], max([SLOPE_HALF_WIDTH] + gaps))
        x["Rdot_U"] = float("nan") if s_out is None else s_out
        x["n_out"] = float("nan") if s_out is None else s_out * x["t_star"] / x["R_D0"]
        x["rdot_in_U"] = float("nan") if s_in is None else s_in
        x["n_in"] = float("nan") if s_in is None else s_in * x["t_star"] / x["r_in_D0"]
        print(f"{x['case']}, D/dx = {x['resolution']}, t* = {x['t_star']:.2f}: R/D0 {x['R_D0']:.3f}, "
              f"lamella edge r_in/D0 {x['r_in_D0']:.3f} (foot {x['foot_D0']:.3f} D0 = {x['foot_dx']:.1f} dx); "
              f"{'whole' if x['whole'] else 'broken'}, h_l/h_f {x['hl_hf']:.2f} ({x['hl_dx']:.2f} dx), u_l/U {x['ul_U']:.3f} (u_l t/r_in {x['ul_t_r']:.2f}); "
              f"speeds/U: R {x['Rdot_U']:.3f}, r_in {x['rdot_in_U']:.3f}, jump {x['Rdot_jump_U']:.3f}; "
              f"n: R {x['n_out']:.2f}, r_in {x['n_in']:.2f}, jump {x['n_jump']:.2f}")
    return rows


def from_run(run, tool):
    """Rows of every ok 3-D wet case of a batch run with --snapshots, one per frame from
    t* = FIRST_T_STAR on."""
    rows = []
    for rec_path in sorted((run / "cases").glob("*.json")):
        rec = json.loads(rec_path.read_text())
        row = rec["row"]
        if row.get("status") != "ok" or int(row.get("dimension", 3)) != 3 or not row.get("h_f"):
            continue
        snaps = run / "snapshots" / row["case"] / "snapshots"
        case_rows = []
        for k, t_star in enumerate(rec["time_series"]["t_star"]):
            snap = snaps / f"snap_{k:06d}.h5"
            if t_star is None or t_star < FIRST_T_STAR - 1e-9 or not snap.exists():
                continue
            out = measure(read_particles(tool, snap)[1], rec, k)
            if out:
                case_rows.append(out)
        rows += with_speeds(case_rows, rec)
    return rows


def from_files(record_path, files, tool):
    """Rows of the given particle files of one case, each at the record's frame of its time."""
    rows, rec = [], None
    for rec, k, d in files_at_frames(record_path, files, tool, "crown_jump"):
        out = measure(d, rec, k)
        if out:
            rows.append(out)
    return with_speeds(sorted(rows, key=lambda x: x["t_star"]), rec) if rows else []


def figure(path, title):
    """The plane y ≈ 0 at the files nearest FIGURE_TIMES, coloured by the radial velocity,
    with the lamella's edge r_in and the crown base R marked."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    times = sorted({min(SLICES, key=lambda t: abs(t - want)) for want in FIGURE_TIMES})
    reach = max(SLICES[t][3] for t in times)  # the panels share the largest R's axes
    fig, axes = plt.subplots(len(times), 1, figsize=(6.5, 0.45 * 6.5 + 1.6 * (len(times) - 1)), squeeze=False)
    for ax, t_star in zip(axes[:, 0], times):
        x, z, ur, radius, r_in, hf = SLICES[t_star]
        pts = ax.scatter(x, z, c=ur, s=1.5, cmap="viridis", vmin=0, vmax=1, rasterized=True)
        ax.axvline(r_in, color="tab:orange", lw=1, label="lamella edge r_in")
        ax.axvline(radius, color="tab:red", lw=1, label="crown base R (record)")
        ax.axhline(hf, color="k", lw=0.5, ls=":", label="film surface at rest")
        ax.set_xlim(0, 1.35 * reach)
        ax.set_ylim(0, 0.45 * reach)
        ax.set_aspect("equal")
        ax.set_ylabel("z / D0")
        ax.set_title(f"t* = {t_star:.2f}", fontsize=9)
        fig.colorbar(pts, ax=ax, label="u_r / U", fraction=0.03)
    axes[-1, 0].set_xlabel("r / D0 (the plane y ≈ 0, one spacing thick)")
    axes[0, 0].legend(loc="upper left", fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"crown_jump: figure -> {path}")


COLUMNS = ("resolution", "t_star", "R_D0", "r_in_D0", "foot_D0", "foot_dx", "whole", "hl_hf", "hl_dx", "ul_U", "ul_t_r",
           "Rdot_U", "rdot_in_U", "Rdot_jump_U", "n_out", "n_in", "n_jump", "case")


def main():
    ap = particle_file_arguments(__doc__)
    ap.add_argument("--figure", help="also draw the plane y ≈ 0 at t* ≈ 1.5, 3, 4 to this PNG")
    args = ap.parse_args()
    rows = read_inputs(ap, args, from_files, from_run)
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.open("w") as f:
        f.write("# the crown base against its kinematic-discontinuity jump condition (crown_jump.py)\n")
        f.write(",".join(COLUMNS) + "\n")
        for r in rows:
            f.write(",".join(r[c] if c == "case" else f"{r[c]:.5g}" for c in COLUMNS) + "\n")
    print(f"crown_jump: {len(rows)} rows -> {out}")
    if args.figure and SLICES:
        r0 = rows[0] if rows else None
        title = (f"{r0['case']} at D/Δx = {r0['resolution']}: the crown's foot" if r0 else "the crown's foot")
        figure(args.figure, title)


if __name__ == "__main__":
    main()
