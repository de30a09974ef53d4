#!/usr/bin/env python3
"""The crown base against resolution in 2-D (docs/validation.md §3, "The crown base against
resolution in 2-D"): reads the sph-batch table of crown_base_2d.json and writes

  OUT/crown_base_2d.md          R/D0 and H_c/D0 at fixed t* per level, their change from the
                                finest level, the local exponents of R per window of t*,
                                and the observed order of convergence of R where three levels
                                are monotone
  OUT/img/crown_base_2d.png     R/D0 and H_c/D0 against t*, one curve per level

    /usr/bin/python3 bench/validation/crown_base_2d/report.py \\
        bench/validation/crown_base_2d/results -o docs/

The crown base is measured exactly as in the campaign (campaign_report.crown_radius: the
frames from t* = 0.2 until the base falls or jumps; R = D_base/2, outcomes.md), and the local
exponents are the campaign's windows (campaign_report.windowed_exponents), so the 2-D numbers
read like §5 of docs/validation_campaign.md. The planar crown is not Yarin-Weiss's
axisymmetric one, so nothing here is compared with their prefactor: the study asks only
whether R(t*) converges as Δx shrinks with the film's δ held fixed.
"""
import argparse
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import campaign_report as cr  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TIMES = (0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0)


def observed_order(levels, values):
    """p from three levels r1 < r2 < r3 (D/dx) and their values, for a monotone sequence whose
    error falls as dx^p: (f2 - f1)/(f3 - f2) = (h1^p - h2^p)/(h2^p - h3^p), solved by bisection.
    None when the differences change sign or do not shrink (no asymptotic convergence)."""
    (r1, r2, r3), (f1, f2, f3) = levels, values
    d12, d23 = f2 - f1, f3 - f2
    if not (math.isfinite(d12) and math.isfinite(d23)) or d12 * d23 <= 0 or abs(d23) >= abs(d12):
        return None
    h1, h2, h3 = 1 / r1, 1 / r2, 1 / r3
    ratio = abs(d12 / d23)

    def g(p):
        return (h1 ** p - h2 ** p) / (h2 ** p - h3 ** p) - ratio

    lo, hi = 0.01, 8.0
    if g(lo) * g(hi) > 0:
        return None
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g(lo) * g(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def sensitivity_section(folder, out):
    """What the late base answers to (sensitivity.json): per variant and level, R/D0 at fixed t*
    with its change from the reference case of that level, the local exponents of R and H_c/D0
    at t* = 4; and a plot of R/D0 against t* per variant. Nothing when the table is not there
    (run.sh --sensitivity runs it)."""
    if folder is None or not (folder / "outcomes.json").exists():
        return []
    rows, _ = cr.read_folder(folder)
    done = [c for c in rows if c.ok]
    if not done:
        return []

    def variant(c):
        return c.name.rsplit("_res", 1)[0]

    ref = {c.level: c for c in done if variant(c) == "reference"}
    md = ["", "## What the late base answers to: one input changed at a time", "",
          "`bench/validation/crown_base_2d/sensitivity.json` (`run.sh --sensitivity`): the same case with the "
          "viscosity ×¼ and ×4, the sound speed ×2 (c0 = 20 U: a quarter of the compressibility), no surface "
          "tension, no surface tension with the viscosity ×¼ and ×1/16 (both of Yarin–Weiss's assumptions), "
          "and a free-slip wall (`numerics.wall_slip`: no shear from the wall), at D/Δx = 25 and 35 (the "
          "reference and the case without surface tension at ν ×¼ also at 50), and that last case at 35 with the "
          "sound speed ×2, with no density diffusion, with half of it (δ = 0.05) and with a wider kernel (h = 1.6 Δx; the solver's inviscid numerics). R/D0 as above (the campaign's "
          "frames); in brackets the change from the reference case of the same level.", ""]
    table, fits = cr.sensitivity_table(sorted(done, key=lambda c: (c.level, c["index"])),
                                       lambda c: ref.get(c.level), variant)
    md += table

    levels = sorted({c.level for c in done})
    fig, axes = plt.subplots(1, len(levels), figsize=(5 * len(levels), 4), squeeze=False)
    for ax, L in zip(axes[0], levels):
        for c in (c for c in done if c.level == L):
            f = fits[c]
            if not isinstance(f, str):
                ax.plot(f["t"], f["r"], label=variant(c))
        ax.set(xlabel="t*", ylabel="R/D0 (crown base)", title=f"2-D, D/Δx = {L}: one input changed")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(out / "img" / "crown_base_2d_sensitivity.png", dpi=110)
    md += ["", "![R/D0 against t* per variant](img/crown_base_2d_sensitivity.png)"]
    return md


def sheet_section(csv_file):
    """The crown sheet's thickness per level and t* (sheet_thickness.py's CSV beside the
    table), in spacings and in D0; nothing when the CSV is not there (the snapshots it comes
    from are a separate run: run.sh --sheet)."""
    if not csv_file.exists():
        return []
    rows = [ln.split(",") for ln in csv_file.read_text().splitlines() if ln and not ln.startswith("#")][1:]
    cells = {(int(r[0]), float(r[1])): (float(r[2]), float(r[3])) for r in rows}
    levels = sorted({k[0] for k in cells})
    times = sorted({k[1] for k in cells})
    md = ["", "## Thickness of the crown sheet (normal to it, median over its height)", "",
          "From the particle snapshots (`bench/validation/sheet_thickness.py`, the measurement in its header): the main body's "
          "outermost wall in layers of 2 Δx from 3 Δx above the film to 80 % of the crown's height, its "
          "area per height, normal to the sheet. In Δx and (in brackets) in D0. The pair force reaches 5 Δx.", "",
          "| D/Δx | " + " | ".join(f"t* = {t:g}" for t in times) + " |", "| --- |" + " --- |" * len(times)]
    for L in levels:
        md.append(f"| {L} | " + " | ".join(
            f"{cells[(L, t)][0]:.1f} ({cells[(L, t)][1]:.3f})" if (L, t) in cells else "–" for t in times) + " |")
    return md


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("table", help="sph-batch output folder of crown_base_2d.json")
    ap.add_argument("-o", "--out", default="docs", help="folder for crown_base_2d.md and img/")
    ap.add_argument("--sensitivity", help="sph-batch output folder of sensitivity.json (optional)")
    args = ap.parse_args()
    rows, meta = cr.read_folder(args.table)
    if meta is None:
        sys.exit(f"crown_base_2d: no outcomes.json or outcomes.csv in {args.table}")
    done = sorted((c for c in rows if c.ok), key=lambda c: c.level)
    missing = [c.name + f" ({c.state()})" for c in rows if not c.ok]
    if not done:
        sys.exit(f"crown_base_2d: no finished case in {args.table}")
    out = pathlib.Path(args.out)
    (out / "img").mkdir(parents=True, exist_ok=True)

    fits = {c.level: cr.yarin_weiss_fit(c) for c in done}
    finest = done[-1]
    R = {c.level: cr.crown_base_at(fits[c.level], TIMES) for c in done}
    H = {c.level: [cr.nearest(c.series["t_star"], c.series["H_c"] / c["D0"], t) for t in TIMES] for c in done}

    root = pathlib.Path(__file__).resolve().parents[3]
    table = pathlib.Path(args.table).resolve()
    shown = table.relative_to(root) if table.is_relative_to(root) else table
    md = ["# The crown base against resolution in 2-D", "",
          "<!-- Generated by bench/validation/crown_base_2d/report.py from the sph-batch table; "
          "do not edit by hand. -->", "",
          f"Table: `{shown}`. Solver {meta.get('sph_version')}, "
          f"{cr.records_made_by(rows, [meta['git_commit']] if meta.get('git_commit') else [])}. "
          "A planar water drop (D = 2 mm) at U = 3.5 m/s on a 0.4 mm film, δ = h_f/D0 held at 0.20 at every "
          "level (whole film layers: 5, 7, 10 and 15 at D/Δx = 25, 35, 50, 75), run to t*_end = 6 as the "
          "campaign's wet cases. R = D_base/2 (outcomes.md) and the frames of the fit are the campaign's "
          "(`campaign_report.crown_radius`); t* counts from the first contact. Reading: "
          "docs/validation.md §3, \"The crown base against resolution in 2-D\".", ""]
    if missing:
        md += ["Not finished: " + ", ".join(missing) + ".", ""]

    md += ["## The cases", "",
           "| D/Δx | δ | particles | steps | wall time [s] | regime | droplets | H_c,max/D0 | t*_Hmax |",
           "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for c in done:
        md.append(f"| {c.level} | {c['delta']:.3f} | {int(c['N_drop'] + c['N_film'] + c['N_wall'])} | {int(c['steps'])} | "
                  f"{c['wall_time_s']:.0f} | {c.row.get('regime')} | {int(c['N_s_counted'])} | "
                  f"{c['H_c_max'] / c['D0']:.3f} | {c['t_star_H_max']:.1f} |")

    for title, table in (("R/D0 (crown base; \"–\" after the fit ends)", R), ("H_c/D0 (crown height)", H)):
        md += ["", f"## {title} at fixed t*, and its change from D/Δx = {finest.level}", "",
               "| D/Δx | " + " | ".join(f"t* = {t:g}" for t in TIMES) + " |",
               "| --- |" + " --- |" * len(TIMES)]
        for c in done:
            cells = [cr.value_cell(v, f, c is not finest) for v, f in zip(table[c.level], table[finest.level])]
            md.append(f"| {c.level} | " + " | ".join(cells) + " |")

    md += ["", "## Local exponent of R per window of t* (from the first contact)", "",
           "| D/Δx | " + " | ".join(f"{lo:g}–{hi:g}" for lo, hi in cr.YW_WINDOWS) + " | whole run n | fit ends |",
           "| --- |" + " --- |" * (len(cr.YW_WINDOWS) + 2)]
    for c in done:
        f = fits[c.level]
        if isinstance(f, str):
            md.append(f"| {c.level} | " + " | ".join("–" for _ in cr.YW_WINDOWS) + f" | {f} | – |")
            continue
        w = cr.windowed_exponents(f)
        cut = f"t* = {f['cut'][0]:.1f} ({f['cut'][1]})" if f["cut"] else "t*_end"
        md.append(f"| {c.level} | " + " | ".join("–" if x is None else f"{x:.2f}" for x in w)
                  + f" | {f['n']:.3f} | {cut} |")

    if len(done) >= 3:
        md += ["", "## Observed order of convergence of R/D0 (the three finest levels)", "",
               "p from (R₂ − R₁)/(R₃ − R₂) = (Δx₁ᵖ − Δx₂ᵖ)/(Δx₂ᵖ − Δx₃ᵖ); \"none\" where the differences change "
               "sign or do not shrink, i.e. the three levels are not yet in the asymptotic range.", "",
               "| t* | " + " | ".join(f"{t:g}" for t in TIMES) + " |", "| --- |" + " --- |" * len(TIMES)]
        three = done[-3:]
        cells = []
        for k in range(len(TIMES)):
            p = observed_order([c.level for c in three], [R[c.level][k] for c in three])
            cells.append("none" if p is None else f"{p:.2f}")
        md.append("| p | " + " | ".join(cells) + " |")

    md += sheet_section(pathlib.Path(args.table) / "sheet_thickness.csv")
    md += sensitivity_section(pathlib.Path(args.sensitivity) if args.sensitivity else None, out)

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for c in done:
        t = c.series["t_star"]
        axes[0].plot(t, c.series["D_base"] / (2 * c["D0"]), label=f"D/Δx = {c.level}")
        axes[1].plot(t, c.series["H_c"] / c["D0"], label=f"D/Δx = {c.level}")
    axes[0].set(xlabel="t*", ylabel="R/D0 (crown base)", title="2-D crown base, U = 3.5 m/s, δ = 0.2")
    axes[1].set(xlabel="t*", ylabel="H_c/D0", title="2-D crown height")
    for a in axes:
        a.grid(alpha=0.3)
        a.legend()
    fig.tight_layout()
    fig.savefig(out / "img" / "crown_base_2d.png", dpi=110)
    md += ["", "![R/D0 and H_c/D0 against t*](img/crown_base_2d.png)", ""]
    (out / "crown_base_2d.md").write_text("\n".join(md))
    print(f"crown_base_2d: {len(done)} levels -> {out / 'crown_base_2d.md'}")


if __name__ == "__main__":
    main()
