#!/usr/bin/env python3
"""Turns the raw surface-tension measurements into the solver's calibration tables and the
report plots (issue 3, docs/validation.md §2):

  docs/data/laplace_2d.csv   (sph_laplace_report)  -> data/calibration/pair_force_strength.csv
  docs/data/laplace_3d.csv   (sph_laplace_report ... 3)
  docs/data/sessile_2d.csv, sessile_3d.csv (sph_wetting_report) -> data/calibration/pair_force_wetting.csv
                                                    -> docs/img/surface_tension_calibration.png
  docs/data/capillarity_2d.csv (sph_capillarity_report) and
  docs/data/oscillation_2d.csv (sph_oscillation_report) -> the ST-TABLE of docs/validation.md
  docs/data/*_csf.csv (the same reports with model csf-free-surface) -> its CSF-TABLE

    /usr/bin/python3 bench/validation/surface_tension_report.py

The strength factor of one (dimension, H/dx) is 1 / mean(sigma_eff/sigma_continuum) over the
drop resolutions measured; a range enters the table only if at least three resolutions were
measured and every one lies within 5 % of the mean (so a range whose sigma drifts with R is
never offered to users). Drops smaller than MIN_R_OVER_H interaction ranges are left out:
there the pair force reaches across most of the drop and sigma_eff departs by about 25 per
cent (3-D, R/dx = 6 at H/dx = 5: 1.05 against 0.83-0.85 at R/dx = 8-10); the table's
r_over_dx_min tells the solver and the scenario builders the smallest drop it holds for.
The wetting table lists, for every wall ratio lambda, the angle
measured from each starting shape and drop resolution R/dx; the solver averages the starts,
inverts the curve of each resolution and interpolates between resolutions in dx/R.
Rebuilding the solver compiles the new tables in.
"""
import collections
import csv
import math
import pathlib
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
KERNEL, SMOOTHING = "cubic-spline", 1.3  # the discretisation every measurement here used
MAX_SPREAD = 0.05
MIN_RESOLUTIONS = 3
MIN_R_OVER_H = 1.6
# The drop resolutions of the wetting calibration (R/dx of the sessile sweeps that enter the
# table; the solver interpolates between them in dx/R at the case's drop resolution): at
# R = 10 dx caps laid down on the lattice read back within 2.3 deg (3-D) and 3.4 deg (2-D).
# A cap as thin as the force's range H is pulled down by all of it, so the same lambda wets
# less on a larger drop: 2-D 30 deg needs lambda = 1.1 at R/dx = 10 and 1.5 at R/dx = 20. In 3-D
# the R = 10 dx curve alone spread the 30 deg request at R = 8 dx into a film (no cap), so the
# R = 8 dx sweep is tabled too (2026-12-18): on it no cap flatter than 37.7 deg holds, and the
# solver refuses 30 deg below R = 10 dx instead of returning a film. (An impact's wetting radius
# is the hemisphere of its drop's volume, 2^(1/3) D/2: 10.1 dx at D/dx = 16, on the 10 curve.)
WETTING_R_OVER_DX = {2: (10, 15, 20), 3: (8, 10)}
# An earlier 3-D sweep at R = 8 dx, mostly from 90 deg, on a plate of half-width 2.1 R (since
# outgrown by caps below ~45 deg), at a fixed 10 capillary times: plotted, not tabled.
SMALL_PLATE_3D = "docs/data/sessile_3d_small_plate.csv"


def read(path):
    path = ROOT / path
    return list(csv.DictReader(path.open())) if path.exists() else []


def strength_table():
    out = []
    series = {}
    for dim, name in ((2, "docs/data/laplace_2d.csv"), (3, "docs/data/laplace_3d.csv")):
        by_range = collections.defaultdict(list)
        for r in read(name):
            if int(r["r_over_dx"]) < MIN_R_OVER_H * float(r["range_ratio"]):
                continue
            by_range[float(r["range_ratio"])].append((int(r["r_over_dx"]), float(r["sigma_eff_over_continuum"])))
        for rng, pts in sorted(by_range.items()):
            pts.sort()
            series[(dim, rng)] = pts
            values = [v for _, v in pts]
            mean = sum(values) / len(values)
            spread = max(abs(v / mean - 1) for v in values)
            if len(values) >= MIN_RESOLUTIONS and spread <= MAX_SPREAD:
                out.append(dict(dimension=dim, kernel=KERNEL, smoothing_ratio=SMOOTHING, range_ratio=f"{rng:g}",
                                strength_factor=f"{1 / mean:.5f}", r_over_dx_min=pts[0][0], r_over_dx_max=pts[-1][0],
                                spread=f"{spread:.4f}", source=name))
    return out, series


def wetting_table():
    """The calibration rows: the sweeps at the calibration resolutions (other resolutions are
    plotted, to show the resolution dependence, but not tabled)."""
    out = []
    for dim, name in ((2, "docs/data/sessile_2d.csv"), (3, "docs/data/sessile_3d.csv")):
        for r in read(name):
            if int(r["r_over_dx"]) not in WETTING_R_OVER_DX[dim]:
                continue
            # nan: the drop wetted out to the plate's edge (no cap); 180: it does not touch the
            # wall (it hovers on the wall pressure, a spacing above it): neither has a cap angle.
            if not 0 < float(r["contact_angle_deg"]) < 179.9:
                continue
            out.append(dict(dimension=dim, kernel=KERNEL, smoothing_ratio=SMOOTHING, range_ratio=r["range_ratio"],
                            wall_ratio=r["wall_ratio"], contact_angle_deg=r["contact_angle_deg"],
                            r_over_dx=r["r_over_dx"], start=r["start"]))
    return out


def write(path, header, rows, comment):
    path = ROOT / path
    with path.open("w", newline="") as f:
        for line in comment.strip().splitlines():
            f.write("# " + line + "\n")
        w = csv.DictWriter(f, fieldnames=header, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def main():
    strength, series = strength_table()
    write("data/calibration/pair_force_strength.csv",
          ["dimension", "kernel", "smoothing_ratio", "range_ratio", "strength_factor", "r_over_dx_min",
           "r_over_dx_max", "spread", "source"], strength,
          """Strength calibration of the Tartakovsky-Meakin pair force: s = strength_factor x the continuum
estimate of sph-method.md section 4, measured with the Laplace law of a static drop
(mechanical pressure) for R/dx in [r_over_dx_min, r_over_dx_max]; spread = max |sigma/sigma_target - 1|.
Generated by bench/validation/surface_tension_report.py -- do not edit by hand.""")
    wetting = wetting_table()
    write("data/calibration/pair_force_wetting.csv",
          ["dimension", "kernel", "smoothing_ratio", "range_ratio", "wall_ratio", "contact_angle_deg", "r_over_dx",
           "start"], wetting,
          """Wetting calibration of the pair force: static contact angle of a sessile drop (2-D or 3-D) measured
for each wall ratio lambda = s_lw/s_ll, from each starting shape (start = initial angle in deg).
Generated by bench/validation/surface_tension_report.py -- do not edit by hand.""")

    fig, axes = plt.subplots(1, 3, figsize=(16, 4.6))
    ax = axes[0]
    for (dim, rng), pts in sorted(series.items()):
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=f"{dim}-D, H = {rng:g} dx")
    ax.set_xlabel("R/dx")
    ax.set_ylabel("sigma_eff / sigma_continuum")
    ax.set_title("Laplace test: effective surface tension")
    ax.grid(alpha=0.3)
    ax.legend()
    ax = axes[1]
    by_start = collections.defaultdict(list)
    for dim, name, plate in ((2, "docs/data/sessile_2d.csv", ""), (3, "docs/data/sessile_3d.csv", ""),
                             (3, SMALL_PLATE_3D, "2.1 R plate")):
        for r in read(name):
            if 0 < float(r["contact_angle_deg"]) < 179.9:
                by_start[(dim, r["range_ratio"], int(r["r_over_dx"]), int(r["start"]), plate)].append(
                    (float(r["wall_ratio"]), float(r["contact_angle_deg"])))
    # One panel per dimension: the resolutions and starts of each, the Young-Dupre estimate on both.
    lam = [i / 100 for i in range(0, 101)]
    for ax, dim in ((axes[1], 2), (axes[2], 3)):
        for (d, rng, res, start, plate), pts in sorted(by_start.items()):
            if d != dim:
                continue
            pts.sort()
            tabled = res in WETTING_R_OVER_DX[dim] and not plate
            why = "" if tabled else f" ({plate + ', ' if plate else ''}not tabled)"
            ax.plot([p[0] for p in pts], [p[1] for p in pts], ("o" if dim == 2 else "s") + ("-" if tabled else ":"),
                    mfc=None if tabled else "none", label=f"R/dx = {res}, start {start} deg{why}")
        ax.plot(lam, [math.degrees(math.acos(max(-1, min(1, 2 * l - 1)))) for l in lam], "k--",
                label="Young-Dupre estimate")
        ax.set_xlabel("wall ratio lambda = s_lw / s_ll")
        ax.set_ylabel("static contact angle [deg]")
        ax.set_title(f"Sessile drop {dim}-D: wetting calibration")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    png = ROOT / "docs/img/surface_tension_calibration.png"
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110)
    print("wrote", len(strength), "strength rows,", len(wetting), "wetting rows and", png.relative_to(ROOT))
    write_table(strength, wetting)
    write_csf_table()


def verdict(ok):
    return "pass" if ok else "**miss**"


def calibrated_range(wetting, dim, res):
    """(lowest, highest) angle of the wetting curve at drop resolution res, the starts averaged
    per wall ratio as the solver does (SurfaceTensionCalibration::wallRatio)."""
    by_ratio = collections.defaultdict(list)
    for w in wetting:
        if w["dimension"] == dim and int(w["r_over_dx"]) == res:
            by_ratio[float(w["wall_ratio"])].append(float(w["contact_angle_deg"]))
    means = [sum(v) / len(v) for v in by_ratio.values()]
    return (min(means), max(means)) if means else None


def write_table(strength, wetting):
    """The pass/fail table of docs/validation.md §2, computed from the measurement files."""
    rows = []
    factors = {(int(r["dimension"]), float(r["range_ratio"])): float(r["strength_factor"]) for r in strength}
    for r in read("docs/data/laplace_2d.csv"):
        key = (2, float(r["range_ratio"]))
        if key != (2, 5.0) or key not in factors:
            continue
        err = float(r["sigma_eff_over_continuum"]) * factors[key] - 1
        rows.append(("Laplace 2-D, H = 5 dx (calibrated; the factor is one number for all R)",
                     f"R/dx = {r['r_over_dx']}", f"{100 * err:+.1f} %", "3 %", verdict(abs(err) <= 0.03)))
    for r in sorted(read("docs/data/laplace_3d.csv"), key=lambda r: int(r["r_over_dx"])):
        key = (3, float(r["range_ratio"]))
        if key not in factors or int(r["r_over_dx"]) < MIN_R_OVER_H * key[1]:
            continue
        err = float(r["sigma_eff_over_continuum"]) * factors[key] - 1
        rows.append((f"Laplace 3-D, H = {key[1]:g} dx (calibrated; one factor for all R)",
                     f"R/dx = {r['r_over_dx']}", f"{100 * err:+.1f} %", "3 %", verdict(abs(err) <= 0.03)))
    cap = read("docs/data/capillarity_2d.csv")
    for dim, table_rows in ((2, cap), (3, read("docs/data/capillarity_3d.csv"))):
        sessile = [r for r in table_rows if r["check"] == "sessile_angle"]
        # a requested angle with no row at a resolution that has rows has not run (a refused
        # one has a row, value "refused")
        for res in sorted({int(r["r_over_dx"]) for r in sessile}):
            have = {int(r["target"]) for r in sessile if int(r["r_over_dx"]) == res}
            for target in (30, 60, 90, 120, 150):
                if target not in have:
                    sessile.append(dict(check="sessile_angle", r_over_dx=str(res), target=str(target), value=""))
        sessile.sort(key=lambda r: (int(r["r_over_dx"]), int(r["target"])))
        for r in sessile:
            if not r["value"]:
                rows.append((f"Sessile drop {dim}-D, requested {r['target']} deg", f"R/dx = {r['r_over_dx']}",
                             "no row: not run", "5 deg", "not run"))
                continue
            # the start sph_capillarity_report uses: another than the calibration's
            start = 135 if dim == 3 and int(r["target"]) >= 150 else 90
            if r["value"] == "refused":
                # The tabled curve nearest the drop's resolution (between two the solver needs
                # both; the nearer is named, the solver's message names the one that refused).
                res = int(r["r_over_dx"])
                tabled = sorted(WETTING_R_OVER_DX[dim], key=lambda t: abs(t - res))[0]
                span = calibrated_range(wetting, dim, tabled)
                where = f"outside the R/dx = {tabled} curve's range [{span[0]:.1f}, {span[1]:.1f}] deg" if span else \
                    "outside the calibrated range"
                rows.append((f"Sessile drop {dim}-D, requested {r['target']} deg", f"R/dx = {r['r_over_dx']}",
                             f"refused by the solver: {where}", "5 deg", "**miss**"))
                continue
            if math.isnan(float(r["value"])):
                rows.append((f"Sessile drop {dim}-D, requested {r['target']} deg (start {start} deg)",
                             f"R/dx = {r['r_over_dx']}",
                             "no cap: spread into a film too thin for the angle measure", "5 deg", "**miss**"))
                continue
            err = float(r["value"]) - float(r["target"])
            rows.append((f"Sessile drop {dim}-D, requested {r['target']} deg (start {start} deg)",
                         f"R/dx = {r['r_over_dx']}", f"{float(r['value']):.1f} deg ({err:+.1f})", "5 deg",
                         verdict(abs(err) <= 5)))
    for r in cap:
        if r["check"] == "square_patch":
            res = float(r["r_over_dx"])
            circ, spur = float(r["value"]), float(r["extra"])
            ok = circ >= 1 - 0.5 / res and spur <= 0.01
            rows.append(("Square patch 2-D: circularity r_min/r_max after 8 capillary times; max speed / (sigma/mu)",
                         f"R/dx = {r['r_over_dx']}", f"{circ:.3f}; {spur:.1e}",
                         f">= 1 - 0.5 dx/R = {1 - 0.5 / res:.3f}; 1 %", verdict(ok)))
    for r in read("docs/data/oscillation_2d.csv"):
        ratio = float(r["period_ratio"])
        rows.append(("Oscillating drop 2-D, mode 2: period / Rayleigh period", f"R/dx = {r['r_over_dx']}",
                     f"{ratio:.3f}", "5 %", verdict(abs(ratio - 1) <= 0.05)))
    table = ["| check | resolution | result | target | verdict |", "| --- | --- | --- | --- | --- |"]
    table += [f"| {a} | {b} | {c} | {d} | {e} |" for a, b, c, d, e in rows]
    doc_path = ROOT / "docs/validation.md"
    doc = doc_path.read_text()
    if "<!-- ST-TABLE -->" in doc:
        doc = re.sub(r"<!-- ST-TABLE -->.*<!-- /ST-TABLE -->",
                     "<!-- ST-TABLE -->\n" + "\n".join(table) + "\n<!-- /ST-TABLE -->", doc, flags=re.S)
        doc_path.write_text(doc)
        print("wrote the ST-TABLE of docs/validation.md,", len(rows), "rows")


def write_csf_table():
    """The pass/fail table of the CSF model (docs/validation.md §2, "CSF"): sigma goes in
    directly, so Laplace is sigma_eff/sigma itself, with no factor."""
    rows = []
    for dim in (2, 3):
        for r in read(f"docs/data/laplace_{dim}d_csf.csv"):
            err = float(r["sigma_eff_over_sigma"]) - 1
            rows.append((f"Laplace {dim}-D, sigma_eff/sigma (no calibration)", f"R/dx = {r['r_over_dx']}",
                         f"{float(r['sigma_eff_over_sigma']):.3f} ({100 * err:+.1f} %)", "3 %",
                         verdict(abs(err) <= 0.03)))
    for r in read("docs/data/capillarity_2d_csf.csv"):
        if r["check"] == "square_patch":
            res = float(r["r_over_dx"])
            circ, spur = float(r["value"]), float(r["extra"])
            ok = circ >= 1 - 0.5 / res and spur <= 0.01
            rows.append(("Square patch 2-D: circularity after 8 capillary times; max speed / (sigma/mu)",
                         f"R/dx = {r['r_over_dx']}", f"{circ:.3f}; {spur:.1e}",
                         f">= {1 - 0.5 / res:.3f}; 1 %", verdict(ok)))
    for dim in (2, 3):
        for r in read(f"docs/data/oscillation_{dim}d_csf.csv"):
            ratio = float(r["period_ratio"])
            err = 1 / ratio - 1
            rows.append((f"Oscillating drop {dim}-D, mode 2: period / Rayleigh (frequency error)",
                         f"R/dx = {r['r_over_dx']}", f"{ratio:.3f} ({100 * err:+.1f} %)", "5 %",
                         verdict(abs(err) <= 0.05)))
    table = ["| check | resolution | result | target | verdict |", "| --- | --- | --- | --- | --- |"]
    table += [f"| {a} | {b} | {c} | {d} | {e} |" for a, b, c, d, e in rows]
    doc_path = ROOT / "docs/validation.md"
    doc = doc_path.read_text()
    if "<!-- CSF-TABLE -->" in doc:
        doc = re.sub(r"<!-- CSF-TABLE -->.*<!-- /CSF-TABLE -->",
                     "<!-- CSF-TABLE -->\n" + "\n".join(table) + "\n<!-- /CSF-TABLE -->", doc, flags=re.S)
        doc_path.write_text(doc)
        print("wrote the CSF-TABLE of docs/validation.md,", len(rows), "rows")


if __name__ == "__main__":
    main()
