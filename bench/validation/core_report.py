#!/usr/bin/env python3
"""Turns docs/data/core_validation.csv (written by sph_core_report) into the convergence plot
docs/img/core_convergence.png and the table between the CORE-TABLE markers of
docs/validation.md. Pass/fail is computed from each row's value and target, never typed.

    /usr/bin/python3 bench/validation/core_report.py
"""
import csv
import pathlib
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
CSV = ROOT / "docs/data/core_validation.csv"
PNG = ROOT / "docs/img/core_convergence.png"
DOC = ROOT / "docs/validation.md"

LABELS = {
    "kernel_sum": ("Kernel lattice sum |ΣW Δx³ − 1| (3-D)", "h/Δx", lambda r: r / 10),
    "hydrostatic_pressure": ("Hydrostatic tank: max pressure error / ρgH", "H/Δx", lambda r: r),
    "poiseuille_l2": ("Poiseuille: L2 error of u(y) at steady state", "L/Δx", lambda r: r),
    "taylor_green_decay": ("Taylor–Green Re = 100: |decay-rate error|", "L/Δx", lambda r: r),
}


def main():
    rows = list(csv.DictReader(CSV.open()))
    PNG.parent.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(1, 4, figsize=(18, 4.2))
    for ax, (check, (title, xlabel, xmap)) in zip(axes, LABELS.items()):
        variants = sorted({r["variant"] for r in rows if r["check"] == check})
        for v in variants:
            pts = sorted((int(r["resolution"]), abs(float(r["value"]))) for r in rows
                         if r["check"] == check and r["variant"] == v and r["pass"] != "error")
            if pts:
                ax.loglog([xmap(p[0]) for p in pts], [p[1] for p in pts], "o-", label=v)
        targets = {float(r["target"]) for r in rows if r["check"] == check and r["pass"] != "error"}
        for t in targets:
            ax.axhline(t, color="k", ls="--", lw=0.8)
        ax.set_title(title, fontsize=9)
        ax.set_xlabel(xlabel)
        ax.legend(fontsize=7)
        ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(PNG, dpi=90)

    lines = ["| check | variant | resolution | measured | target | result | note |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        if r["pass"] == "error":
            lines.append(f"| {r['check']} | {r['variant']} | {r['resolution']} | error | | error | {r['note']} |")
            continue
        value, target = float(r["value"]), float(r["target"])
        res = LABELS[r["check"]][2](int(r["resolution"]))
        lines.append(f"| {r['check']} | {r['variant']} | {res:g} | {value:.4g} | {target:g} | "
                     f"{'pass' if abs(value) <= target else 'FAIL'} | {r['note']} |")
    table = "\n".join(lines)
    doc = DOC.read_text()
    doc = re.sub(r"<!-- CORE-TABLE -->.*<!-- /CORE-TABLE -->",
                 "<!-- CORE-TABLE -->\n" + table + "\n<!-- /CORE-TABLE -->", doc, flags=re.S)
    DOC.write_text(doc)
    print(f"wrote {PNG.relative_to(ROOT)} and the table in {DOC.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
