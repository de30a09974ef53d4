"""The impact model on the validation campaign (issue 7, validation.md §5): the section of
docs/validation_campaign.md that campaign_report.py adds after the SPH targets.

What it does, all from the tables and through libimpactmodel's own programs:

  1. picks the level to fit (the finest D/dx with at least MIN_FIT_ROWS usable rows, wet ones
     among them once any level has wet rows, else the one with most), copies that level's
     table byte for byte next to the model (so the model's provenance sha256 names a file
     that stays in the repository while the campaign goes on),
  2. holds out ceil(n/5) of the n usable cases by a fixed rule (hold_out() below),
  3. runs `impact-fit TABLE -o MODELS/dropwall_fit_campaign_resL.json --hold-out ... --report
     --points` and libimpactmodel/scripts/plot_fit.py on the points,
  4. reads the held-out errors and the held-out regime confusion from the model file that
     impact-fit wrote (fit_quality.held_out) and the per-case predictions from its points CSV,
  5. evaluates the fitted model and the built-in reference models (bai-gosman-2002,
     orourke-amsden-2000, kuhnke-ahamed-2022) with `impact-eval MODEL --csv GRID` on regime
     grids and on the held-out cases, and draws the regime maps (img/campaign_regime_map.png).

Nothing here re-implements a model: every regime, threshold and output comes from the library.
"""
import contextlib
import csv
import io
import json
import math
import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

MIN_FIT_ROWS = 10        # fit the finest level that has this many usable rows
HOLD_OUT_FRACTION = 5    # hold out ceil(n / 5) cases
REFERENCES = [("bai-gosman-2002", "Bai–Gosman 2002 (OpenFOAM)", "tab:blue", "--"),
              ("orourke-amsden-2000", "O'Rourke–Amsden 2000", "tab:green", "-."),
              ("kuhnke-ahamed-2022", "Kuhnke-type (Ahamed 2022)", "tab:orange", ":")]
REGIMES = ["deposition", "rebound", "spread", "crown", "splash", "thermal-breakup"]
REGIME_COLOURS = {"deposition": "#4c72b0", "rebound": "#8172b2", "spread": "#64b5cd", "crown": "#55a868",
                  "splash": "#c44e52", "thermal-breakup": "#937860"}
# Properties of the map panels' liquids where no campaign case gives them (validation.md §3-4).
WATER = dict(rho=998.0, mu=1.0e-3, sigma=0.0728, D=2.0e-3)
WE_RANGE = (1.0, 1.0e4)
DELTA_MAX = 0.6
OH_RANGE = (1.0e-3, 1.0)
GRID = (160, 121)        # We points x delta (or Oh) points per panel


def _fmt(x, digits=3):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    return f"{x:.{digits}g}"


def _pct(x):
    """A fraction as a percentage: two significant digits below 10 %, whole percent above."""
    if not math.isfinite(x):
        return "–"
    return f"{100 * x:.2g} %" if abs(x) < 0.1 else f"{100 * x:.0f} %"


def _num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def usable(c):
    """A case the fit can use: it ran (status ok) and has capillarity and viscosity."""
    return c.ok and c["sigma"] > 0 and c["mu"] > 0 and c["D0"] > 0 and c["U"] > 0


def k_cossali(c):
    we = c["rho"] * c["U"] ** 2 * c["D0"] / c["sigma"]
    oh = c["mu"] / math.sqrt(c["rho"] * c["sigma"] * c["D0"])
    return we * oh ** -0.4


def hold_out(cases):
    """The held-out cases, a fixed rule: m = ceil(n/5) of the n usable cases, spread over the
    groups (wall: dry or wet) x (SPH regime) -- one to each of the m largest groups when there
    are more groups than m, else one to each and the rest by D'Hondt on the group sizes; a group
    keeps at least one case for the fit (groups of one case are never held out of). Within a
    group sorted by (K = We Oh^-0.4, name), its m_g cases sit at positions floor((j + 1/2) n_g/m_g).
    Ties go to the group that sorts first by (dry before wet, regime name). Deterministic: the
    same rows give the same list whatever order the table has. Returns (held, all sorted)."""
    key = lambda c: (c.wet, k_cossali(c), c.name)  # noqa: E731
    order = sorted(cases, key=key)
    n = len(order)
    if n < 2:
        return [], order
    m = -(-n // HOLD_OUT_FRACTION)
    groups = {}
    for c in order:
        groups.setdefault((c.wet, c["regime"] or ""), []).append(c)
    names = sorted(groups)
    open_ = [g for g in names if len(groups[g]) >= 2] or names
    cap = {g: max(len(groups[g]) - 1, 1) for g in names}
    alloc = {g: 0 for g in names}
    by_size = sorted(open_, key=lambda g: (-len(groups[g]), names.index(g)))
    for g in by_size[:m]:
        alloc[g] = 1
    while sum(alloc.values()) < m:
        free = [g for g in open_ if alloc[g] < cap[g]] or [g for g in names if alloc[g] < len(groups[g])]
        g = max(free, key=lambda g: (len(groups[g]) / (alloc[g] + 1), -names.index(g)))
        alloc[g] += 1
    held = []
    for g in names:
        cs, mg = groups[g], alloc[g]
        held += [cs[int(math.floor((j + 0.5) * len(cs) / mg))] for j in range(mg)]
    return sorted(held, key=key), order


def brackets_wet_threshold(cases):
    """Whether the wet rows hold a case that splashed and one that did not: the least a fit
    needs to place a wet splash threshold between them."""
    wet = [c for c in cases if c.wet]
    return any(c["regime"] == "splash" for c in wet) and any(c["regime"] != "splash" for c in wet)


def holds_out_a_wet_case(cases):
    """Whether hold_out() takes a wet case from these rows: it never takes a group's last case,
    so a level whose wet splash and wet non-splash are one case each keeps both for the fit
    and has no held-out error on the wet wall."""
    return any(c.wet for c in hold_out(cases)[0])


def choose_level(report):
    """(level, usable cases): the finest level with >= MIN_FIT_ROWS usable rows, else the level
    with the most usable rows (the finer on a tie); (None, []) when no level has any. Levels
    are first sifted by the wet wall, by the strictest of these tests that any level passes:
      1. its wet rows bracket the splash threshold (brackets_wet_threshold) and its hold-out
         takes a wet case (holds_out_a_wet_case), so both walls are fitted and tested;
      2. its wet rows bracket the threshold;
      3. none.
    A fit without a wet splash and a wet non-splash cannot place the wet threshold (it keeps
    Cossali's), and one whose held-out cases are all dry reports no held-out error on the wet
    wall; so a finer level whose wet cases have only begun does not replace a coarser fit of
    both walls."""
    counts = {L: [c for c in report.by_level[L] if usable(c)] for L in report.levels}
    tests = [lambda cs: brackets_wet_threshold(cs) and holds_out_a_wet_case(cs), brackets_wet_threshold,
             lambda cs: True]
    # The strictest test some level passes (the last passes every level, and ends the search).
    test = next(t for t in tests if t is tests[-1] or any(t(cs) for cs in counts.values()))
    rich = [L for L, cs in counts.items() if len(cs) >= MIN_FIT_ROWS and test(cs)]
    if rich:
        L = max(rich)
    else:
        L = max(counts, key=lambda L: (len(counts[L]), L), default=None)
    if L is None or not counts[L]:
        return None, []
    return L, counts[L]


class ModelSection:
    def __init__(self, report, impact_bin, models_dir, verdict, root, correlations):
        self.r = report
        self.corr = correlations
        self.Verdict = verdict
        self.root = pathlib.Path(root)
        self.bin = pathlib.Path(impact_bin).resolve() if impact_bin else None
        self.models = pathlib.Path(models_dir).resolve()
        self.fit_exe = self.bin / "impact-fit" if self.bin else None
        self.eval_exe = self.bin / "impact-eval" if self.bin else None
        self.md = []
        self.model_path = None
        self.spec = None
        self.points = []
        self.held = []
        self.level = None
        self.error = None

    # -- running the library's programs ------------------------------------------------------
    def run(self, args, what):
        p = subprocess.run([str(a) for a in args], capture_output=True, text=True, cwd=self.root)
        if p.returncode != 0:
            msg = (p.stderr.strip().splitlines() or ["exit status " + str(p.returncode)])[-1]
            raise RuntimeError(f"{what} failed: {msg}")
        return p.stdout

    def evaluate(self, model, rows):
        """impact-eval MODEL --csv on rows of dicts (D0, U, rho, mu, sigma, theta_deg, h_f):
        a list of result dicts (regime, threshold, criterion, beta_max, ...), one per row."""
        keys = ["D0", "U", "rho", "mu", "sigma", "theta_deg", "h_f"]
        table = np.array([[float(row.get(k, 90.0 if k == "theta_deg" else 0.0)) for k in keys] for row in rows])
        cols = self.evaluate_table(model, keys, table)
        names = list(cols)
        return [dict(zip(names, vals)) for vals in zip(*cols.values())]

    def evaluate_table(self, model, keys, table):
        """impact-eval MODEL --csv on an (n, len(keys)) array: {output column: tuple of n strings}."""
        tmp = self.r.out / "data" / "campaign_model_eval.csv"
        tmp.parent.mkdir(parents=True, exist_ok=True)
        np.savetxt(tmp, table, delimiter=",", header=",".join(keys), comments="", fmt="%.17g")
        try:
            out = self.run([self.eval_exe, model, "--csv", tmp], f"impact-eval {shown_model(model)}")
        finally:
            tmp.unlink()
        lines = out.splitlines()
        header = lines[0].split(",")
        body = [ln.split(",") for ln in lines[1:]]
        if len(body) != len(table):
            raise RuntimeError(f"impact-eval {model}: {len(body)} results for {len(table)} impacts")
        return dict(zip(header, zip(*body))) if body else {h: () for h in header}

    # -- the fit --------------------------------------------------------------------------------
    def fit(self):
        self.level, cases = choose_level(self.r)
        if self.level is None:
            raise RuntimeError("no level has a usable row (status ok, with surface tension) yet")
        self.cases = cases
        self.held, self.order = hold_out(cases)
        folder = next(c.folder for c in cases)
        table = folder / "outcomes.json"
        if not table.exists():
            table = folder / "outcomes.csv"
        name = f"dropwall_fit_campaign_res{self.level}"
        self.model_path = self.models / f"{name}.json"
        self.side = self.models / name
        self.side.mkdir(parents=True, exist_ok=True)
        snapshot = self.side / table.name
        # Byte for byte: the sha256 in the model's provenance then names this file.
        shutil.copyfile(table, snapshot)
        # The snapshot must hold the rows this report chose the hold-out from (a batch may have
        # replaced the table in between): compare the ok case names.
        ok_now = {c.get("case") for c in read_rows(snapshot) if c.get("status") == "ok"}
        if ok_now != {c.name for c in self.r.by_level[self.level] if c.ok}:
            raise RuntimeError(f"{table} changed while the report ran; run it again")
        args = [self.fit_exe, rel(snapshot, self.root), "-o", rel(self.model_path, self.root),
                "--report", rel(self.side / "report.txt", self.root),
                "--points", rel(self.side / "points.csv", self.root), "--folds", "0"]
        if self.held:
            args += ["--hold-out", ",".join(c.name for c in self.held)]
        before = self.model_path.read_text() if self.model_path.exists() else None
        self.log = self.run(args, "impact-fit")
        self.spec = json.loads(self.model_path.read_text())
        if before is not None and same_fit(json.loads(before), self.spec):
            # The same fit from the same table: keep the committed file, whose generator block
            # (the fitting build and the time) is then still true, so a report regenerated on
            # unchanged records leaves the model byte for byte as it was.
            self.model_path.write_text(before)
            self.spec = json.loads(before)
        # One committed campaign model: the file (and side folder) of a coarser level fitted
        # before goes once the level fitted moves up.
        for old in self.models.glob("dropwall_fit_campaign_res*.json"):
            if old != self.model_path:
                old.unlink()
                shutil.rmtree(old.with_suffix(""), ignore_errors=True)
        with (self.side / "points.csv").open() as f:
            self.points = list(csv.DictReader(f))
        # libimpactmodel/scripts/plot_fit.py's parity plots, in this process (matplotlib is loaded).
        scripts = str(self.root / "libimpactmodel" / "scripts")
        if scripts not in sys.path:
            sys.path.insert(0, scripts)
        import plot_fit  # noqa: E402
        argv, sys.argv = sys.argv, ["plot_fit.py", str(self.side / "points.csv")]
        try:
            with contextlib.redirect_stdout(io.StringIO()):
                plot_fit.main()
        finally:
            sys.argv = argv

    # -- the page --------------------------------------------------------------------------------
    def write(self):
        md = self.md
        md += ["## 9. The impact model fitted on the campaign (validation.md §5)", ""]
        if not (self.fit_exe and self.fit_exe.exists() and self.eval_exe.exists()):
            md += [f"Not built: `impact-fit` and `impact-eval` were not found in `{self.bin}` "
                   "(`cmake --build build/release --target impact-fit impact-eval`; "
                   "`run_campaign.sh --build DIR` or `campaign_report.py --impact-bin DIR`).", ""]
            self.r.add("impact model fitted on the campaign", "–", "–", self.Verdict("not run", "not built"))
            return md
        try:
            self.fit()
        except RuntimeError as e:
            self.error = str(e)
            md += [f"The fit did not run: {self.error}.", ""]
            self.r.add("impact model fitted on the campaign", "–", self.level or "–",
                       self.Verdict("not run", "no fit", self.error))
        if self.spec:
            md += self.fit_part()
            md += self.targets_part()
        md += self.map_part()
        return md

    def fit_part(self):
        L, n, held = self.level, len(self.cases), self.held
        q = self.spec["fit_quality"]
        tab = self.spec["provenance"]["tables"][0]
        model_link = os.path.relpath(self.model_path, self.r.out)
        side_link = os.path.relpath(self.side, self.r.out)
        md = [f"`impact-fit` on the D/Δx = {L} table ({tab['rows']} rows with status ok, "
              f"{tab.get('rows_skipped_status', 0)} not run or failed; the level is the finest with at least "
              f"{MIN_FIT_ROWS} usable rows whose wet rows hold a splash and a non-splash and whose held-out "
              f"cases include a wet one, where any level has them (`choose_level()`), else the one with "
              f"most): **{n} usable cases, {n - len(held)} fitted, "
              f"{len(held)} held out** ({100 * len(held) / n:.0f} %). Model file "
              f"[{shown_model(self.model_path)}]({model_link}); its fit report, the points, the parity plots and "
              f"the table it was fitted on (a byte copy, sha256 {tab['sha256'][:12]}…) are in "
              f"[{shown_model(self.side)}/]({side_link}).", "",
              "Hold-out rule (fixed, `hold_out()` in `bench/validation/campaign_model.py`): m = ⌈n/5⌉ cases, "
              "spread over the groups wall (dry/wet) × SPH regime — one to each of the m largest groups, or one "
              "to each group and the rest in proportion to the group sizes (D'Hondt) — never the last case of a "
              "group; within a group (sorted by K = We Oh^−0.4, then name) its m_g cases sit at positions "
              "⌊(j + ½) n_g/m_g⌋. Groups here: " +
              ", ".join(f"{'wet' if w else 'dry'}/{r} {sum(1 for c in self.cases if (c.wet, c['regime']) == (w, r))}"
                        for w, r in sorted({(c.wet, c["regime"]) for c in self.cases})) + ". Held out: " +
              (", ".join(f"`{c.name}`" for c in held) or "none (fewer than 2 cases)") + ".", ""]
        ho = q.get("held_out")
        if not ho:
            md += ["No held-out errors (no case held out).", ""]
            self.r.add("impact model: held-out cases", "–", L, self.Verdict("not run", "none held out"))
            return md
        tr = q.get("training", {}).get("outputs", {})
        md += ["### Held-out errors per output", "",
               "From `fit_quality.held_out` of the model file (computed by `impact-fit` on the held-out rows; the "
               "fitted rows' numbers beside them). n is the number of held-out values; an RMS over n values has a "
               "sampling uncertainty of about 1/√(2n) of itself.", "",
               "| output | n held out | RMS | max abs | RMS relative | n fitted | RMS fitted | ±(RMS) from n |",
               "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        outs = ho.get("outputs", {})
        for name in sorted(outs):
            s, t = outs[name], tr.get(name, {})
            md.append(f"| {name} | {s['n']} | {_fmt(s['rms'])} | {_fmt(s['max_abs'])} | "
                      f"{_pct(s['rms_relative'])} | {t.get('n', 0)} | {_fmt(t.get('rms'))} | "
                      f"{_pct(1 / math.sqrt(2 * s['n']))} |")
        if not outs:
            md.append("| (no output measured on the held-out rows) | 0 | – | – | – | – | – | – |")
        md += [""]
        md += self.confusion_part(ho, "held-out")
        md += self.held_cases_part()
        md += self.worth_part()
        return md

    def confusion_part(self, block, what):
        conf = block["regime_confusion"]
        labels, mat = conf["labels_rows_table_columns_model"], conf["matrix"]
        used = [i for i in range(len(labels)) if any(mat[i]) or any(row[i] for row in mat)]
        total = sum(map(sum, mat))
        right = sum(mat[i][i] for i in range(len(labels)))
        md = [f"### Regime confusion on the {what} cases", "",
              f"Rows: the SPH regime of the table; columns: the fitted model's. {right} of {total} {what} cases "
              "in the SPH regime.", "",
              "| SPH \\ model | " + " | ".join(labels[j] for j in used) + " |",
              "| --- | " + " | ".join("---" for _ in used) + " |"]
        for i in used:
            if any(mat[i]):
                md.append(f"| {labels[i]} | " + " | ".join(str(mat[i][j]) for j in used) + " |")
        self.r.add("impact model: held-out regimes (fitted model)", "reported (§5 states no tolerance)",
                   self.level, self.Verdict("reported", f"{right}/{total} in the SPH regime"))
        return md + [""]

    def held_cases_part(self):
        """The held-out cases one by one: the fitted and the reference models' regimes (through
        impact-eval) and the outputs the table has."""
        pts = {p["case"]: p for p in self.points}
        rows = [dict(D0=c["D0"], U=c["U"], rho=c["rho"], mu=c["mu"], sigma=c["sigma"], theta_deg=c["theta_deg"]
                     if math.isfinite(c["theta_deg"]) else 90.0, h_f=c["h_f"] if c.wet else 0.0) for c in self.cases]
        self.ref_regimes = {fam: [r["regime"] for r in self.evaluate(fam, rows)] for fam, *_ in REFERENCES}
        names = [c.name for c in self.cases]
        held = {c.name for c in self.held}
        md = ["### The held-out cases", "",
              "SPH outcome against the fitted model (its points CSV) and the reference models' regimes "
              "(impact-eval on the same inputs).", "",
              "| case | wall | We | K | δ | SPH regime | fitted | " +
              " | ".join(lab.split(" (")[0] for _, lab, *_ in REFERENCES) +
              " | β_max SPH / fitted / Laan | H_c,max/D0 SPH / fitted | N_s SPH / fitted |",
              "| --- | --- | --- | --- | --- | --- | --- | " + " | ".join("---" for _ in REFERENCES) +
              " | --- | --- | --- |"]
        for c in self.held:
            p = pts.get(c.name, {})
            i = names.index(c.name)
            beta = "–"
            if p.get("beta_max"):
                reached = _num(c["beta_max_reached"])
                beta = f"{_fmt(_num(p['beta_max']))} / {_fmt(_num(p['model_beta_max']))} / " \
                       f"{_fmt(_num(p['laan_2014']))}" + (" (not reached)" if reached == 0 else "")
            hc = f"{_fmt(_num(p.get('H_c_max_over_D0')))} / {_fmt(_num(p.get('model_H_c_max_over_D0')))}" \
                if p.get("H_c_max_over_D0") else "–"
            ns = f"{_fmt(_num(p.get('N_s')))} / {_fmt(_num(p.get('model_N_s')))}" if p.get("N_s") else "–"
            md.append(f"| {c.name} | {'wet' if c.wet else 'dry'} | {_fmt(_num(p.get('We')))} | "
                      f"{_fmt(_num(p.get('K')), 4)} | {_fmt(_num(p.get('delta')))} | {p.get('table_regime', '–')} | "
                      f"{p.get('model_regime', '–')} | " +
                      " | ".join(self.ref_regimes[fam][i] for fam, *_ in REFERENCES) +
                      f" | {beta} | {hc} | {ns} |")
        # Splash / no splash, the one regime question every model answers, on held-out and all cases.
        md += ["", "Splash or not (the one regime question all four models answer; SPH `splash` against "
               "everything else):", "", "| model | held-out cases right | all usable cases right |",
               "| --- | --- | --- |"]
        sph = [c["regime"] == "splash" for c in self.cases]
        fitted = [pts.get(c.name, {}).get("model_regime") == "splash" for c in self.cases]
        hmask = [c.name in held for c in self.cases]

        def score(pred):
            h = sum(p == s for p, s, m in zip(pred, sph, hmask) if m)
            a = sum(p == s for p, s in zip(pred, sph))
            return f"{h}/{sum(hmask)}", f"{a}/{len(sph)}"

        self.scores = {"fitted": score(fitted)}
        md.append(f"| fitted (this campaign) | {self.scores['fitted'][0]} | {self.scores['fitted'][1]} "
                  f"({len(self.cases) - len(self.held)} of them fitted) |")
        for fam, lab, *_ in REFERENCES:
            self.scores[fam] = score([x == "splash" for x in self.ref_regimes[fam]])
            md.append(f"| {lab} | {self.scores[fam][0]} | {self.scores[fam][1]} |")
        return md + [""]

    def worth_part(self):
        """What the fit is worth, in numbers: which sub-models the rows could fit, the
        coefficients' standard errors, the held-out β_max against Laan's on the same rows."""
        q = self.spec["fit_quality"]
        subs = q.get("submodels", {})
        fitted = [k for k, v in subs.items() if v.get("fitted", True)]
        kept = [k for k, v in subs.items() if not v.get("fitted", True)]
        md = ["### What the fit is worth", "",
              f"- **{len(self.cases) - len(self.held)} fitted rows.** {len(fitted)} of {len(subs)} sub-models were "
              f"fitted ({', '.join(f'{k} on {points(subs[k])} points' for k in fitted) or 'none'}); "
              f"{len(kept)} kept the published correlation or the family default: " +
              ("; ".join(f"{k} ({short_note(subs[k])})" for k in kept) or "none") + "."]
        loose = []
        for sname, sub in self.spec["submodels"].items():
            if sname not in fitted:
                continue
            for cname, c in sub.get("coefficients", {}).items():
                v, se = c.get("value", 0.0), c.get("std_error", 0.0)
                if se and v and abs(se / v) > 0.5:
                    loose.append(f"{sname}.{cname} = {_fmt(v)} ± {_fmt(se, 2)} ({100 * abs(se / v):.0f} %)")
        md.append(f"- **Coefficients with a standard error above 50 % of their value: {len(loose)}**" +
                  (": " + "; ".join(loose) if loose else "") + ".")
        # beta_max held out: fitted against Laan's correlation on the same rows.
        pts = {p["case"]: p for p in self.points}
        fb, lb = [], []
        for c in self.held:
            p = pts.get(c.name, {})
            if p.get("beta_max") and p.get("model_beta_max") and _num(c["beta_max_reached"]) != 0:
                d = _num(p["beta_max"])
                fb.append(_num(p["model_beta_max"]) - d)
                lb.append(_num(p["laan_2014"]) - d)
        if fb:
            rms = lambda e: math.sqrt(sum(x * x for x in e) / len(e))  # noqa: E731
            md.append(f"- **β_max on the {len(fb)} held-out dry row(s): fitted RMS {_fmt(rms(fb))}, Laan (2014) "
                      f"RMS {_fmt(rms(lb))}** on the same rows.")
        if hasattr(self, "scores"):
            md.append(f"- **Splash or not on the {len(self.held)} held-out cases: fitted {self.scores['fitted'][0]}"
                      "; " + ", ".join(f"{lab.split(' (')[0]} {self.scores[fam][0]}" for fam, lab, *_ in REFERENCES)
                      + ".**")
        nmin = min((s["n"] for s in q.get("held_out", {}).get("outputs", {}).values()), default=0)
        nmax = max((s["n"] for s in q.get("held_out", {}).get("outputs", {}).values()), default=0)
        md.append(f"- Each held-out error above rests on {nmin}–{nmax} values: an RMS from 2 values is uncertain by "
                  "about ±50 % of itself, from 1 value it is a single residual. The validity box the model file "
                  "states (`validity`: " + ", ".join(f"{k} {_fmt(v[0])}–{_fmt(v[1])}" for k, v in
                                                      self.spec.get("validity", {}).items()) +
                  ") is where its rows lie, not where it has been shown to hold.")
        return md + [""]

    def _model_target_row(self, name, devs, tol, where, submodel, kept):
        """One §5 row: the worst relative deviation of (deviation, abscissa) pairs against ±tol,
        or "not fitted" when the submodel kept its reference; added to the tally, returned as
        the markdown row."""
        worst = max(devs, key=lambda d: abs(d[0]))
        if not (submodel or {}).get("fitted", True):
            v = self.Verdict("not fitted", kept, short_note(submodel))
        else:
            v = self.Verdict("pass" if abs(worst[0]) <= tol else "FAIL",
                             f"worst {100 * worst[0]:+.1f} % at " + where.format(worst[1]),
                             "" if abs(worst[0]) <= tol else f"misses ±{100 * tol:.0f} % by "
                             f"{100 * (abs(worst[0]) - tol):.1f} points")
        self.r.add(name, f"±{100 * tol:.0f} %", self.level, v)
        return f"| {name} | ±{100 * tol:.0f} % | {v.measured} | {v.result}" + (f" ({v.note})" if v.note else "") + " |"

    def targets_part(self):
        """validation.md §5: the fitted model's β_max and wet splash threshold against §3 and §4
        with the same tolerances (the model evaluated through impact-eval)."""
        c = self.corr
        subs = self.spec["fit_quality"].get("submodels", {})
        w = WATER
        md = ["### The fitted model against §3 and §4", "",
              f"validation.md §5: its β_max and splash threshold within the tolerances of §3 and §4. The model "
              f"evaluated by impact-eval for water, D = {1e3 * w['D']:g} mm, θ = 90°.", "",
              "| target | tolerance | measured | result |", "| --- | --- | --- | --- |"]
        wes = np.geomspace(c["beta_we_range"][0], c["beta_we_range"][1], 8)
        rows = [dict(D0=w["D"], U=math.sqrt(x * w["sigma"] / (w["rho"] * w["D"])), rho=w["rho"], mu=w["mu"],
                     sigma=w["sigma"], h_f=0.0) for x in wes]
        res = self.evaluate(str(self.model_path), rows)
        devs = [(_num(r["beta_max"]) / c["laan"](_num(r["We"]), _num(r["Re"])) - 1, _num(r["We"])) for r in res]
        md.append(self._model_target_row(
            f"fitted model β_max vs Laan (water, We {c['beta_we_range'][0]:g}–{c['beta_we_range'][1]:g})",
            devs, c["beta_tol"], "We = {:.0f}", subs.get("beta_max"), "Laan's A kept"))
        deltas = [0.1, 0.2, 0.3, 0.5]
        rows = [dict(D0=w["D"], U=3.0, rho=w["rho"], mu=w["mu"], sigma=w["sigma"], h_f=dl * w["D"]) for dl in deltas]
        res = self.evaluate(str(self.model_path), rows)
        devs = [(_num(r["threshold"]) / c["cossali"](dl) - 1, dl) for r, dl in zip(res, deltas)]
        md.append(self._model_target_row("fitted model wet splash threshold K_c(δ) vs Cossali (δ 0.1–0.5)", devs,
                                         c["cossali_tol"], "δ = {:g}", subs.get("splash_threshold_wet"),
                                         "Cossali's K_c kept"))
        return md + [""]

    # -- regime maps ----------------------------------------------------------------------------
    def panels(self):
        """(title, kind, liquid properties, SPH points): a wet panel (We, δ) per liquid of the wet
        cases (water always), and one dry panel (We, Oh)."""
        L = self.level
        cases = self.cases if self.level is not None else []
        liquids = {"water": dict(WATER)}
        for c in cases:
            if c.wet and c["liquid"] not in liquids:
                liquids[c["liquid"]] = dict(rho=c["rho"], mu=c["mu"], sigma=c["sigma"], D=nominal_d(c))
            if c.wet and c["liquid"] == "water":
                liquids["water"] = dict(rho=c["rho"], mu=c["mu"], sigma=c["sigma"], D=nominal_d(c))
        out = []
        for liq, props in liquids.items():
            pts = [c for c in cases if c.wet and c["liquid"] == liq]
            out.append((f"wet wall: {liq}, D = {1e3 * props['D']:g} mm" + (f" (SPH D/Δx = {L})" if L else ""),
                        "wet", props, pts))
        out.append(("dry wall (h_f = 0), We–Oh" + (f" (SPH D/Δx = {L})" if L else ""), "dry", dict(WATER),
                    [c for c in cases if not c.wet]))
        return out

    def grid(self, kind, props):
        """The panel's grid as impact-eval input: We (x) by δ or Oh (y), row-major in y."""
        we = np.geomspace(*WE_RANGE, GRID[0])
        y = np.linspace(0.0, DELTA_MAX, GRID[1]) if kind == "wet" else np.geomspace(*OH_RANGE, GRID[1])
        W, Yg = np.meshgrid(we, y)
        rho, sigma, d = props["rho"], props["sigma"], props["D"]
        mu = np.full(W.shape, props["mu"]) if kind == "wet" else Yg * math.sqrt(rho * sigma * d)
        hf = Yg * d if kind == "wet" else np.zeros(W.shape)
        n = W.size
        table = np.column_stack([np.full(n, d), np.sqrt(W.ravel() * sigma / (rho * d)), np.full(n, rho), mu.ravel(),
                                 np.full(n, sigma), np.full(n, 90.0), hf.ravel()])
        return we, y, table

    def map_part(self):
        models = [(str(self.model_path), f"fitted, campaign D/Δx = {self.level}", "k", "-")] if self.spec else []
        models += [(fam, lab, col, ls) for fam, lab, col, ls in REFERENCES]
        panels = self.panels()
        fig, axes = plt.subplots(1, len(panels), figsize=(6.0 * len(panels), 7.4), squeeze=False)
        notes = []
        held = {c.name for c in self.held}
        for ax, (title, kind, props, pts) in zip(axes[0], panels):
            we, y, table = self.grid(kind, props)
            X, Y = np.meshgrid(we, y)
            handles = []
            for k, (model, lab, col, ls) in enumerate(models):
                res = self.evaluate_table(model, ["D0", "U", "rho", "mu", "sigma", "theta_deg", "h_f"], table)
                index = {name: i for i, name in enumerate(REGIMES)}
                reg = np.array([index.get(x, -1) for x in res["regime"]])
                reg = reg.reshape(len(y), len(we))
                if k == 0 and self.spec:
                    # The fitted model's regimes as the background.
                    present = sorted(set(reg.ravel()) - {-1})
                    cmap = ListedColormap([REGIME_COLOURS[REGIMES[i]] for i in range(len(REGIMES))])
                    ax.pcolormesh(X, Y, np.ma.masked_less(reg, 0), cmap=cmap, vmin=-0.5, vmax=len(REGIMES) - 0.5,
                                  alpha=0.22, shading="nearest")
                    for i in present:
                        handles.append(Line2D([], [], color=REGIME_COLOURS[REGIMES[i]], lw=8, alpha=0.3,
                                              label=f"fitted: {REGIMES[i]}"))
                lw = 2.2 if k == 0 and self.spec else 1.6
                splash = (reg == REGIMES.index("splash")).astype(float)
                if 0 < splash.sum() < splash.size:
                    ax.contour(X, Y, splash, levels=[0.5], colors=[col], linestyles=[ls], linewidths=[lw])
                    # An inline label where the boundary crosses the panel's upper row band.
                    row = int(0.97 * (len(y) - 1)) - 4 * k
                    cross = np.flatnonzero(np.diff(splash[row]) != 0)
                    if cross.size:
                        ax.text(we[cross[0]] * 1.08, y[row], short_label(lab), color=col, fontsize=7,
                                ha="left", va="center", zorder=6,
                                bbox=dict(boxstyle="round,pad=0.15", fc="w", ec="none", alpha=0.7))
                # The other regime borders of the model, thin.
                for i in sorted(set(reg.ravel()) - {-1, REGIMES.index("splash")}):
                    ind = (reg == i).astype(float)
                    if 0 < ind.sum() < ind.size:
                        ax.contour(X, Y, ind, levels=[0.5], colors=[col], linestyles=[ls], linewidths=[0.7],
                                   alpha=0.7)
                handles.append(Line2D([], [], color=col, ls=ls, lw=lw,
                                      label=lab + ": " + threshold_label(model, res, kind, len(we), len(y), y)))
            # SPH points coloured by the SPH regime; held-out ones ringed.
            for c in pts:
                wc = c["rho"] * c["U"] ** 2 * c["D0"] / c["sigma"]
                yc = c["h_f"] / c["D0"] if kind == "wet" else c["mu"] / math.sqrt(c["rho"] * c["sigma"] * c["D0"])
                reg = c["regime"] if c["regime"] in REGIME_COLOURS else "deposition"
                ax.plot(wc, yc, "o", ms=7, color=REGIME_COLOURS[reg], mec="k" if c.name in held else "w",
                        mew=1.8 if c.name in held else 0.6, zorder=5)
            for reg in sorted({c["regime"] for c in pts if c["regime"] in REGIME_COLOURS}):
                handles.append(Line2D([], [], marker="o", ls="", color=REGIME_COLOURS[reg], label=f"SPH: {reg}"))
            if held & {c.name for c in pts}:
                handles.append(Line2D([], [], marker="o", ls="", mfc="none", mec="k", mew=1.8, label="held out"))
            ax.set_xscale("log")
            ax.set_xlim(*WE_RANGE)
            ax.set_xlabel("We = ρ U² D / σ (wall-normal U)", fontsize=8)
            if kind == "wet":
                ax.set_ylim(0, DELTA_MAX)
                ax.set_ylabel("δ = h_f / D")
                rho, sigma, d = props["rho"], props["sigma"], props["D"]
                top = ax.secondary_xaxis("top", functions=(lambda w: np.sqrt(np.maximum(w, 1e-12) * sigma / (rho * d)),
                                                           lambda u: rho * np.asarray(u) ** 2 * d / sigma))
                top.set_xlabel(f"U [m/s] (ρ = {props['rho']:g} kg/m³, μ = {props['mu']:g} Pa s, σ = {sigma:g} N/m)",
                               fontsize=7)
                ax.tick_params(labelsize=8)
            else:
                ax.set_yscale("log")
                ax.set_ylim(*OH_RANGE)
                ax.set_ylabel("Oh = μ / √(ρ σ D)")
            ax.set_title(title, fontsize=9)
            ax.grid(alpha=0.25, lw=0.4)
            ax.legend(handles=handles, fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=1,
                      framealpha=0.9)
            notes.append((title, len(pts)))
        fig.suptitle("Regime maps: thick lines splash boundaries, thin lines the other regime borders "
                     "(every regime from impact-eval)", fontsize=9)
        fig.tight_layout()
        self.r.save(fig, "campaign_regime_map.png")
        if self.spec:
            shutil.copyfile(self.r.out / "img" / "campaign_regime_map.png", self.side / "regime_map.png")
        md = ["### Regime map: the fitted model against the reference models", "",
              "![regime maps](img/campaign_regime_map.png)", "",
              "Each model evaluated by `impact-eval MODEL --csv GRID` on a "
              f"{GRID[0]} × {GRID[1]} grid per panel (no threshold re-implemented here); the background is the "
              "fitted model's regime, the lines each model's splash boundary (thick) and its other regime borders "
              "(thin); the legend gives each model's splash criterion with the threshold values impact-eval "
              "returned on the panel. Points: the campaign's SPH cases at the fitted level, coloured by their SPH "
              "regime, the held-out ones ringed in black. Panels: " +
              "; ".join(f"{t} ({n} SPH point(s))" for t, n in notes) +
              ". The dry panel (water's ρ and σ, D = 2 mm, μ varied) holds every liquid: the dry thresholds "
              "depend on We and Oh only. Every model here is isothermal (T_wall not given).", ""]
        if not self.spec:
            md.insert(2, "No fitted model yet: the map shows the reference models only.")
            md.insert(3, "")
        return md


def same_fit(a, b):
    """Two model files hold the same fit: equal apart from their generator block (which build
    wrote them, and when)."""
    return {k: v for k, v in a.items() if k != "generator"} == {k: v for k, v in b.items() if k != "generator"}


def short_label(lab):
    return "fitted" if lab.startswith("fitted") else lab.split(" ")[0].replace("Kuhnke-type", "Kuhnke")


def threshold_label(model, res, kind, nx, ny, y):
    """The splash criterion and threshold values impact-eval returned on this panel: on a dry
    panel at its lowest and highest Oh, on a wet one at δ = 0 and at the δ rows nearest 0.1 and 0.5."""
    crit = {"We": "We", "K": "We Oh^-0.4", "K_kuhnke": "We^½Re^¼", "E2": "E²", "Oh_Re^1.25": "Oh Re^1.25"}

    def at(j):
        k = j * nx + nx // 2
        return crit.get(res["criterion"][k], res["criterion"][k]), _num(res["threshold"][k])

    if kind == "dry":
        (c0, t0), (_, t1) = at(0), at(ny - 1)
        if abs(t0 - t1) <= 1e-9 * max(abs(t0), 1):
            return f"{c0} > {_fmt(t0)}"
        return f"{c0} > {_fmt(t0)} (Oh {_fmt(y[0])}) … {_fmt(t1)} (Oh {_fmt(y[-1])})"
    parts = []
    for target in (0.0, 0.1, 0.5):
        j = int(np.argmin(np.abs(np.asarray(y) - target)))
        c, t = at(j)
        parts.append(f"δ={y[j]:.2g}: {c} > {_fmt(t)}")
    return "; ".join(parts)


def nominal_d(c):
    """The case's nominal diameter D (the table's D0 is the discretised drop's)."""
    d = c["D"]
    return d if math.isfinite(d) and d > 0 else c["D0"]


def points(sub):
    return sub.get("points", 0)


def short_note(sub):
    note = sub.get("note", "")
    for key in ("not fitted (", "constraint violation: "):
        if note.startswith(key):
            note = note[len(key):]
    return note.split("): kept")[0].split(": kept")[0]


def read_rows(path):
    path = pathlib.Path(path)
    if path.suffix == ".json":
        return json.loads(path.read_text()).get("cases", [])
    lines = [ln for ln in path.read_text().splitlines() if ln and not ln.startswith("#")]
    return list(csv.DictReader(lines))


def rel(path, root):
    """A path relative to the repository when inside it (what the model's provenance records)."""
    p = pathlib.Path(path).resolve()
    try:
        return str(p.relative_to(pathlib.Path(root).resolve()))
    except ValueError:
        return str(p)


def shown_model(path):
    s = str(path)
    here = pathlib.Path(__file__).resolve().parents[2]
    try:
        return str(pathlib.Path(s).resolve().relative_to(here))
    except (ValueError, OSError):
        return s
