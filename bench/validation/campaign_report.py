#!/usr/bin/env python3
"""The validation campaign's report (issue 7; targets: shared/physics/validation.md §3-4).

Reads the outcome tables that sph-batch wrote for the campaign's batch files
(bench/validation/campaign/campaign_res*.json), one folder per resolution, and writes

  OUT/validation_campaign.md        every target at every resolution: tolerance, measured, result
  OUT/img/campaign_*.png            beta_max vs We, beta(t*), theta trend, convergence, crown radius,
                                    splash onset, crown height, secondary droplets
  OUT/data/campaign_targets.csv     the same verdicts as a table (what tests and scripts read)
  MODELS/dropwall_fit_campaign_resL.json (+ folder)  the impact model fitted on the campaign, with
                                    held-out errors and the regime map img/campaign_regime_map.png
                                    (section 9, campaign_model.py; MODELS is --models, default OUT/models)

--studies (run-length studies, §7) and --sensitivity (a level case rerun with inputs changed,
§5) name folders of studies that are shown beside the levels and never judged.

    /usr/bin/python3 bench/validation/campaign_report.py \\
        bench/validation/campaign/results/res16 bench/validation/campaign/results/res24 \\
        bench/validation/campaign/results/res32 bench/validation/campaign/results/res40 \\
        bench/validation/campaign/results/res48 -o docs/ --levels 16,24,32,40,48 \\
        --impact-bin build/release/libimpactmodel --models data/models

(bench/validation/run_campaign.sh runs it after the batches.) A folder may be missing or half
run: a level without a table reads "not run", a pending case "not run", a case that failed
"failed: <message>"; none of them is ever a pass. Every result is computed here from the
tables and the tolerances below; nothing in the markdown is typed by hand.

Inputs per folder: outcomes.json (rows and time series; sph-batch writes it with
outcomes.csv and outcomes_series.h5 -- the HDF5 file holds the same series and is not needed,
so h5py is not a dependency). outcomes.csv alone is accepted too (no time series: the
targets that need series then read "no time series").

Correlations: the formulas mirror libimpactmodel/src/correlations/correlations.cpp (the
project's one implementation; references there and in validation.md §3-4). The tables carry
the C++ values of Laan's beta_max (beta_laan, libsph impact_case.cpp laanMaxSpread) and
Cossali's K_c (K_cossali, cossaliSplashThreshold) for every case; the report checks its
formulas against those columns and stops if they disagree, so the two cannot drift apart.
"""
import argparse
import collections
import csv
import itertools
import json
import math
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import campaign_model  # noqa: E402

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# ---------------------------------------------------------------------------------------------
# Tolerances. validation.md §3-4 states them; where it names a check without a number the
# report's reading is given here and repeated in the markdown.
BETA_LAAN_TOL = 0.10          # §3: beta_max within ±10 % of Laan ...
BETA_WE_RANGE = (25.0, 450.0)  # ... over We 25-450 for water-like liquids
WATER_LIKE_OH_MAX = 0.01      # "water-like": Oh below this (water 2.6e-3; glycerol-85 0.25)
CONVERGENCE_TOL = 0.03        # §3: change below 3 % between the two finest resolutions
RIOBOO_EXPONENT = 0.5         # §3: beta ~ t*^1/2 over 0.05 < t* < 0.3 (Rioboo et al. 2002)
RIOBOO_WINDOW = (0.05, 0.30)  # closed window (frames at 0.05, 0.10, ..., 0.30)
RIOBOO_TOL = 0.05             # validation.md names no tolerance: the report uses §4's ±0.05
THETA_SIZE_FACTOR = 2.0       # §3 "roughly in size": SPH slope within a factor 2 of Pasandideh-Fard's
YW_EXPONENT = 0.5             # §4: exponent 0.5 ± 0.05 ...
YW_EXPONENT_TOL = 0.05
YW_PREFACTOR_TOL = 0.15       # ... and prefactor within 15 %
YW_FIT_FROM = 0.2             # crown-base frames used from t* = 0.2 (past the first contact)
YW_MIN_FRAMES = 4
YW_WINDOWS = ((0.2, 1.0), (1.0, 2.0), (2.0, 3.0), (3.0, 4.5), (4.5, 6.0))  # local exponents, §5 (shown)
YW_FALL_DX = 0.5              # a fall of R by more than half a particle spacing ends the fit (see crown_radius)
YW_JUMP = 2.0                 # a step of R above twice the largest of the last YW_JUMP_FRAMES ends the fit ...
YW_JUMP_FRAMES = 5            # ... (half a t* at the campaign's output interval) ...
EDGE_N_FROM = 1.0              # the lamella's edge: its exponent from the frames with t* >= this (lamella_edge_fit)
YW_JUMP_MIN_DX = 2.0          # ... when it is also above two particle spacings (see crown_radius)
COSSALI_TOL = 0.15            # §4: splash onset in K within 15 % of K_c
COSSALI_OH_MIN = 7e-3         # §4: the Oh range usually quoted for Cossali's fit
OKAWA_EXPONENT = 1.8          # §4: N ~ K^1.8 (Okawa et al. 2006), shown, not a tolerance
ONSET_OUTCOMES_MAX = 12       # missing cases up to which every splash / no-splash outcome of theirs is tried
CROWN_FORMED_H = 0.1          # outcomes.md: a crown is H_c,max > 0.1 D0
TEAR_FRAMES = 2               # a fall of beta this many frames after its maximum or sooner ends the spreading
LEVELS_DEFAULT = (16, 24, 32)  # run_campaign.sh passes all of its levels
ROOT = pathlib.Path(__file__).resolve().parents[2]


def shown(path):
    """A path as the page shows it: relative to the repository when inside it."""
    p = pathlib.Path(path).resolve()
    try:
        return str(p.relative_to(ROOT))
    except ValueError:
        return str(path)


def legend(ax, **kw):
    if ax.get_legend_handles_labels()[0]:
        ax.legend(**kw)


# ---------------------------------------------------------------------------------------------
# Correlations: mirror of libimpactmodel/src/correlations/correlations.cpp.
def laan(we, re, a=1.24):
    """Laan et al., Phys. Rev. Applied 2, 044018 (2014): beta Re^-1/5 = P^1/2/(A + P^1/2)."""
    sp = math.sqrt(we * re ** -0.4)
    return re ** 0.2 * sp / (a + sp)


def roisman(we, re):
    """Roisman, Phys. Fluids 21, 052104 (2009)."""
    return 0.87 * re ** 0.2 - 0.40 * re ** 0.4 / math.sqrt(we)


def slope_bound(x, lower_bound):
    """Which way the true least-squares slope of y over x can lie from the measured one when
    y_i is only a lower bound where lower_bound[i] (a maximum not yet reached at t*_end). The
    slope is sum_i (x_i - mean x) y_i / sum_i (x_i - mean x)^2, so raising y_i raises it when
    x_i is above the mean and lowers it below. "≥": every bound lies above the mean, the true
    slope is at least the measured one; "≤": every bound below, at most; "?": bounds on both
    sides; "": no bound that moves the slope (none, or only at the mean)."""
    x = np.asarray(x, float)
    side = x[np.asarray(lower_bound, bool)] - x.mean()
    side = side[np.abs(side) > 1e-9 * max(1.0, float(np.abs(x).max()))]
    if side.size == 0:
        return ""
    return "≥" if (side > 0).all() else "≤" if (side < 0).all() else "?"


def theta_trend_verdict(theta_rad, lower_bound, slope, ratio):
    """(result, note, relation) of the θ-trend target for a least-squares slope of β_max over
    θ and its ratio to Pasandideh-Fard's (negative) slope. lower_bound[i]: β_max at θ_i is a
    lower bound (β still growing at t*_end). slope_bound() says which way the true slope lies;
    the reference slope is negative, so a true slope ≤ the measured one (bounds below the mean
    angle) is a true ratio ≥ the measured one, and the other way round. A verdict that bound
    could overturn is undetermined, one it cannot stands. relation: "≥", "≤", "?" (bounds on
    both sides) or ""."""
    theta = np.asarray(theta_rad, float)
    bounds = np.asarray(lower_bound, bool)
    lo, hi = 1 / THETA_SIZE_FACTOR, THETA_SIZE_FACTOR
    if slope >= 0:
        res, note = FAIL, "β_max does not fall as θ rises"
    elif lo <= ratio <= hi:
        res, note = PASS, ""
    else:
        res, note = FAIL, f"slope {ratio:.2f}× Pasandideh-Fard's"
    rel = {"≤": "≥", "≥": "≤", "?": "?", "": ""}[slope_bound(theta, bounds)]
    if not rel:
        return res, note, ""
    angles = ", ".join(f"{np.degrees(t):g}" for t in theta[bounds])
    why = f"β_max at θ = {angles}° is a lower bound"
    if rel == "≥":      # the true slope is steeper: the true ratio is at least the measured one
        stands = res == FAIL and ratio > hi
    elif rel == "≤":    # the true slope is flatter: the true ratio is at most the measured one
        stands = res == FAIL and (slope >= 0 or ratio < lo)
    else:
        stands = False
    if stands:
        return res, f"{note}; {why}, which can only take the ratio further out", rel
    return "undetermined", f"{why} (true ratio {rel} {ratio:.2f}); the case needs a longer run", rel


def pasandideh(we, re, theta_deg):
    """Pasandideh-Fard et al., Phys. Fluids 8, 650 (1996), theta_a taken as the static angle."""
    th = math.radians(theta_deg)
    return math.sqrt((we + 12.0) / (3.0 * (1.0 - math.cos(th)) + 4.0 * we / math.sqrt(re)))


def cossali(delta):
    """Cossali, Coghe & Marengo, Exp. Fluids 22, 463 (1997): K_c = 2100 + 5880 delta^1.44."""
    return 2100.0 + 5880.0 * delta ** 1.44


def yarin_weiss(delta):
    """Yarin & Weiss, J. Fluid Mech. 283, 141 (1995): R/D0 = (2/(3 delta))^1/4 (t* - t0*)^1/2."""
    return (2.0 / (3.0 * delta)) ** 0.25


# ---------------------------------------------------------------------------------------------
# Verdicts. A result is one of: pass, FAIL, not run, failed: <msg>, incomplete, undetermined.
PASS, FAIL = "pass", "FAIL"


class Verdict:
    def __init__(self, result, measured="", note=""):
        self.result, self.measured, self.note = result, measured, note

    @property
    def passed(self):
        return self.result == PASS


def pct(x):
    return f"{100 * x:+.1f} %" if math.isfinite(x) else "–"


def fmt(x, digits=4):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    return f"{x:.{digits}g}"


def grouped_failures(cases):
    """[(state, [names])] of the failed cases, one entry per distinct failure (the film rule
    refuses a whole series with one message), in the order of first appearance."""
    groups = {}
    for c in cases:
        if not c.ok and c.status != "pending":
            groups.setdefault(c.state(), []).append(c.name)
    return list(groups.items())


def named(names):
    return names[0] if len(names) == 1 else f"{len(names)} cases ({', '.join(names)})"


def summarise(cases):
    """The cases without an outcome, briefly: how many have not run, and each distinct
    failure once with the cases it hit (messages cut at 160 characters; the "Failed cases"
    list of the page has them whole)."""
    pending = [c for c in cases if c.status == "pending"]
    cut = lambda m: m if len(m) <= 160 else m[:159] + "…"  # noqa: E731
    failed = [f"{named(names)}: {cut(state)}" for state, names in grouped_failures(cases)]
    return ([f"{len(pending)} case(s) not run"] if pending else []) + failed


def within(value, target, tol):
    """Verdict of |value - target| <= tol; says by how much a miss misses."""
    off = abs(value - target)
    if off <= tol:
        return PASS, ""
    return FAIL, f"misses by {off - tol:.3g}"


def within_rel(value, ref, tol):
    dev = value / ref - 1
    if abs(dev) <= tol:
        return PASS, dev, ""
    return FAIL, dev, f"misses ±{100 * tol:.0f} % by {100 * (abs(dev) - tol):.1f} points"


def brief(name_verdicts):
    """'3 case(s) not run; name: failed ...; name: undetermined ...'."""
    pending = [n for n, v in name_verdicts if v.result == "not run"]
    rest = [f"{n}: {v.result}" + (f" ({v.note})" if v.note else "") for n, v in name_verdicts if v.result != "not run"]
    return "; ".join(([f"{len(pending)} case(s) not run"] if pending else []) + rest)


def combine(name_verdicts):
    """Level verdict of a per-case target: pass only when every expected case ran and passed."""
    vs = [v for _, v in name_verdicts]
    if not vs:
        return Verdict("not run", "no case")
    fails = [(n, v) for n, v in name_verdicts if v.result == FAIL]
    done = [(n, v) for n, v in name_verdicts if v.result in (PASS, FAIL)]
    missing = [(n, v) for n, v in name_verdicts if v.result not in (PASS, FAIL)]
    measured = f"{sum(v.passed for v in vs)}/{len(vs)} cases pass" + \
        (f" ({len(vs) - len(done)} without a result)" if len(done) < len(vs) else "")
    if fails:
        worst = "; ".join(f"{n}: {v.measured}" + (f" ({v.note})" if v.note else "") for n, v in fails)
        return Verdict(FAIL, measured, worst)
    if not done:
        kinds = sorted({v.result.split(":")[0] for v in vs})
        if kinds == ["not run"]:
            return Verdict("not run", f"0/{len(vs)} cases ran")
        return Verdict("incomplete", measured, brief(missing))
    if missing:
        return Verdict("incomplete", measured, brief(missing))
    return Verdict(PASS, measured)


# ---------------------------------------------------------------------------------------------
# Tables.
NUMERIC_TEXT = {"case", "status", "message", "hash", "source", "liquid", "regime", "splash_kind"}


def number(v):
    if v is None or v == "":
        return math.nan
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


class Case:
    """One row of an outcome table, with its time series (lists of floats, NaN for null)."""

    def __init__(self, row, series, folder):
        self.row = row
        self.series = {k: np.array([number(x) for x in v]) for k, v in (series or {}).items()}
        self.folder = folder

    def __getitem__(self, key):
        v = self.row.get(key)
        return v if key in NUMERIC_TEXT else number(v)

    @property
    def name(self):
        return self.row["case"]

    @property
    def status(self):
        return self.row.get("status") or "pending"

    @property
    def ok(self):
        return self.status == "ok"

    @property
    def level(self):
        r = number(self.row.get("resolution"))
        return int(round(r)) if math.isfinite(r) else None

    @property
    def wet(self):
        h = self["h_f"]
        return math.isfinite(h) and h > 0

    @property
    def oh(self):
        oh = self["Oh"]
        if math.isfinite(oh):
            return oh
        denom = self["rho"] * self["sigma"] * self["D"]
        return self["mu"] / math.sqrt(denom) if denom > 0 else math.inf  # sigma = 0: no capillarity

    @property
    def before_guard(self):
        """The record was made before the wall guard existed (sph/boundary/wall_guard.hpp): its
        count of guard corrections is empty. Such a run may have lost particles into the wall."""
        return self.status not in ("pending", "invalid") and not math.isfinite(self["wall_guard_corrections"])

    @property
    def refused(self):
        """The solver refused the inputs (a ConfigError when the case was built, e.g. a contact
        angle outside the wetting calibration): the case is outside the solver's domain. It is
        reported as failed on its own row and left out of the aggregate targets."""
        return self.status == "invalid"

    def state(self):
        """'not run' / 'failed (<status>): <message>' for a case that has no outcome."""
        if self.ok:
            return None
        if self.status == "pending":
            return "not run"
        msg = (self.row.get("message") or "").replace("|", "/").replace("\n", " ")
        return f"failed ({self.status}): {msg}"

    def brief_state(self):
        """state() for a per-case table cell: the message up to its first parenthesis (the
        page's "Failed cases" list has it whole)."""
        st = self.state()
        if st is None or st == "not run":
            return st
        head, _, msg = st.partition("): ")
        short = msg.split(" (")[0]
        return f"{head}): {short}{' …' if short != msg else ''}"


def records_made_by(cases, writers=()):
    """Which commits made the finished rows, as text: "records made by commit a (3 cases), b (1)".

    A row names the build of its record (table format 1.3); a table before that named only the
    commit that wrote it (`writers`), said so when no row names one."""
    made = collections.Counter(c.row.get("git_commit") for c in cases if c.ok and c.row.get("git_commit"))
    if not made:
        return ("tables written by commit " + ", ".join(sorted(writers))) if writers else "no commit recorded"
    order = sorted(made.items(), key=lambda kv: (-kv[1], kv[0]))
    parts = [f"{commit} ({n} case{'s' if n != 1 else ''})" for commit, n in order]
    return "records made by commit " + ", ".join(parts)


REMEASURED = "crown_remeasure"  # FOLDER/crown_remeasure/<hash>.csv: a case's crowns measured again


def with_remeasured_edge(c):
    """A record made before D_lamella existed, with the lamella's edge measured again on the
    case's particle files (`sph_crown_remeasure CASE.json FILES -o FOLDER/crown_remeasure/<hash>.csv`)
    merged into its series at the frames of those files (NaN at the others). The files' D_base
    must be the record's: they were measured with the record's definitions, on its frames."""
    path = c.folder / REMEASURED / f"{c.row.get('hash')}.csv"
    if "D_lamella" in c.series or not path.exists() or "t_star" not in c.series:
        return c
    lines = [ln for ln in path.read_text().splitlines() if ln and not ln.startswith("#")]
    t, base = c.series["t_star"], c.series.get("D_base")
    edge = np.full(len(t), np.nan)
    for r in csv.DictReader(lines):
        k = int(np.argmin(np.abs(t - float(r["t_star"])))) if len(t) else -1
        if k < 0 or abs(t[k] - float(r["t_star"])) > 1e-6:
            raise SystemExit(f"campaign_report: {path}: {r['file']} is at t* = {r['t_star']}, no frame of the record")
        rb = number(r["D_base"])
        if base is not None and not (np.isnan(rb) and np.isnan(base[k])) and not abs(rb - base[k]) <= 1e-9 * abs(base[k]):
            raise SystemExit(f"campaign_report: {path}: D_base {rb} at t* = {r['t_star']} is not the record's "
                             f"{base[k]} (measured with other definitions, or of another case)")
        edge[k] = number(r["D_lamella"])
    c.series["D_lamella"] = edge
    return c


def read_folder(folder):
    folder = pathlib.Path(folder)
    js, cs = folder / "outcomes.json", folder / "outcomes.csv"
    if js.exists():
        doc = json.loads(js.read_text())
        meta = {k: doc.get(k) for k in ("sph_version", "solver_version", "git_commit", "batch", "name",
                                        "format_version", "outcome_format_version")}
        return [with_remeasured_edge(Case({k: v for k, v in r.items() if k != "time_series"}, r.get("time_series"),
                                          folder))
                for r in doc.get("cases", [])], meta
    if cs.exists():
        lines = [ln for ln in cs.read_text().splitlines() if ln and not ln.startswith("#")]
        rows = list(csv.DictReader(lines))
        return [Case(r, None, folder) for r in rows], {}
    return [], None


def check_correlations(cases):
    """The report's formulas against the C++ values in the tables (one implementation)."""
    for c in cases:
        if not math.isfinite(c["We"]):
            continue
        if math.isfinite(c["beta_laan"]):
            mine = laan(c["We"], c["Re"])
            if abs(mine / c["beta_laan"] - 1) > 1e-6:
                sys.exit(f"campaign_report: Laan's beta_max of {c.name} is {mine} here but {c['beta_laan']} in "
                         f"{c.folder} (libsph laanMaxSpread): the formulas have drifted apart")
        if math.isfinite(c["K_cossali"]):
            mine = cossali(c["delta"])
            if abs(mine / c["K_cossali"] - 1) > 1e-6:
                sys.exit(f"campaign_report: Cossali's K_c of {c.name} is {mine} here but {c['K_cossali']} in "
                         f"{c.folder} (libsph cossaliSplashThreshold): the formulas have drifted apart")


# ---------------------------------------------------------------------------------------------
# Measurements on one case.
def loglog_slope(x, y):
    x, y = np.asarray(x, float), np.asarray(y, float)
    keep = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    if keep.sum() < 3:
        return None
    p = np.polyfit(np.log(x[keep]), np.log(y[keep]), 1)
    return p[0], math.exp(p[1]), int(keep.sum())


def onset_verdict(ks, splash, kc):
    """The splash-onset verdict of cases sorted by K (splash: whether each splashed) against
    Cossali's K_c: (result, onset, bracket, note, late). The onset is bracketed by the highest
    K without splash below the lowest K from which every case splashes; late says the onset
    lies above K_c (1 + tol), which the report follows with the tables' account of the cause."""
    hi_i = next((i for i in range(len(ks)) if all(splash[i:])), None)
    if hi_i is None:  # nothing splashes at the top of the range
        if ks[-1] >= kc * (1 + COSSALI_TOL):
            return FAIL, None, f"> {ks[-1]:.0f}", f"no splash up to K = {ks[-1]:.0f} = {pct(ks[-1] / kc - 1)} of K_c", True
        return "undetermined", None, f"> {ks[-1]:.0f}", "no splash in the range; it ends below K_c (1 + tol)", False
    if hi_i == 0:  # everything splashes
        if ks[0] <= kc * (1 - COSSALI_TOL):
            return FAIL, None, f"< {ks[0]:.0f}", f"splash already at K = {ks[0]:.0f} = {pct(ks[0] / kc - 1)} of K_c", False
        return "undetermined", None, f"< {ks[0]:.0f}", "every case splashes; the range starts above K_c (1 − tol)", False
    k_lo, k_hi = ks[hi_i - 1], ks[hi_i]
    onset = math.sqrt(k_lo * k_hi)
    res, _, note = within_rel(onset, kc, COSSALI_TOL)
    if any(splash[:hi_i]):
        note = (note + "; " if note else "") + "splash also below the onset at K = " + \
            ", ".join(f"{k:.0f}" for k, s in zip(ks[:hi_i], splash[:hi_i]) if s)
    return res, onset, f"{k_lo:.0f}–{k_hi:.0f}", note, res == FAIL and onset > kc


def onset_outcomes_agree(ks, splash, unknown_ks, kc, result):
    """Whether every splash / no-splash outcome of the cases without a result (at K = unknown_ks)
    leaves the onset verdict at `result`: then those cases cannot overturn it. A case below the
    highest K without splash, for instance, can never move the bracket. Tried exhaustively, up to
    ONSET_OUTCOMES_MAX such cases (beyond that, or for a case without a K, the answer is no)."""
    if len(unknown_ks) > ONSET_OUTCOMES_MAX or not all(math.isfinite(k) for k in unknown_ks):
        return False
    for outcome in itertools.product((False, True), repeat=len(unknown_ks)):
        merged = sorted(zip(list(ks) + list(unknown_ks), list(splash) + list(outcome)))
        if onset_verdict([k for k, _ in merged], [s for _, s in merged], kc)[0] != result:
            return False
    return True


def early_exponent(c):
    """Exponent n of beta = a t*^n over RIOBOO_WINDOW, or a reason string."""
    if "t_star" not in c.series or "beta" not in c.series:
        return "no time series"
    t, b = c.series["t_star"], c.series["beta"]
    lo, hi = RIOBOO_WINDOW
    sel = (t >= lo - 1e-9) & (t <= hi + 1e-9)
    fit = loglog_slope(t[sel], b[sel])
    if fit is None:
        return f"fewer than 3 frames with beta > 0 in {lo} <= t* <= {hi}"
    return fit


def sheet_tear(c):
    """How the spreading of a dry-wall drop ended: (t*_tear, relative fall of beta, ended) for
    the first frame after t*_max at which beta fell faster than any contact line can recede,
    None when beta only receded at physical speed up to t*_end, or a reason string.

    A receding rim is at most as fast as a free sheet retracting, Taylor-Culick's
    v = sqrt(2 sigma / (rho h)) (Culick 1960), and the thinnest sheet the particles can hold is
    one spacing thick, h = dx: beta cannot fall by more than 2 v dt*/U in a frame of dt*. A
    faster fall means the main body (outcomes.md: the most massive liquid body on the wall)
    changed: the lamella tore and a ring or the centre holds more mass than the whole sheet
    did. "ended": the tear came within TEAR_FRAMES frames of the maximum, so beta_max is the
    spread at which the sheet tore, not where its contact line stopped."""
    if "t_star" not in c.series or "beta" not in c.series:
        return "no time series"
    t, b = c.series["t_star"], c.series["beta"]
    t_max = c["t_star_max"]
    if not math.isfinite(t_max):
        return "no t*_max"
    if not all(math.isfinite(c[k]) and c[k] > 0 for k in ("sigma", "rho", "dx", "U")):
        return "no sigma, rho, dx or U"
    speed = math.sqrt(2 * c["sigma"] / (c["rho"] * c["dx"]))
    after = [k for k in range(1, len(t)) if t[k] > t_max + 1e-9 and math.isfinite(b[k]) and math.isfinite(b[k - 1])]
    for rank, k in enumerate(after):
        if b[k] < b[k - 1] - 2 * speed * (t[k] - t[k - 1]) / c["U"]:
            return t[k], b[k] / b[k - 1] - 1, rank < TEAR_FRAMES
    return None


def crown_radius(c):
    """(t*, R/D0, cut) of the frames with a crown base (R = D_base/2), from YW_FIT_FROM on; cut
    is (t*, "falls" or "jumps") of the frame that ended the fit, None when none did."""
    if "D_base" not in c.series:
        return None
    t, r = c.series["t_star"], c.series["D_base"] / (2 * c["D0"])
    keep = np.isfinite(t) & np.isfinite(r) & (r > 0) & (t >= YW_FIT_FROM - 1e-9)
    t, r = t[keep], r[keep]
    # The crown base only grows, and slows as it grows. The first frame where R falls, or jumps
    # by more than YW_JUMP times the largest of its last YW_JUMP_FRAMES steps, ends the fit: the
    # "outermost r in the film band" has then moved off the crown (a splashed droplet that
    # landed on the film further out, or a wave at the domain's edge). The jump is measured
    # against the recent steps, not against all before it: the early base moves several
    # spacings a frame, and a fragment that lands a few spacings ahead of a slow late base
    # (in the 2-D study at D/dx = 75, 16 spacings at t* = 2.8 against 3 a frame) would hide
    # behind those early steps. R is the position of one particle, so it moves in steps of the
    # lattice: a base that stood still for a few frames and then moves on by a spacing is not a
    # jump, so a jump must also exceed YW_JUMP_MIN_DX spacings; and it jitters by a small part
    # of a spacing from frame to frame (at D/dx = 32 by 0.02 dx as the base creeps), so a fall
    # counts only beyond YW_FALL_DX spacings.
    dx = c["dx"] / c["D0"]
    dx = dx if np.isfinite(dx) else 0.0
    end, how = len(r), None
    steps = np.diff(r)
    for k in range(1, len(r)):
        step, recent = steps[k - 1], steps[max(0, k - 1 - YW_JUMP_FRAMES):k - 1]
        jumps = len(recent) > 0 and step > YW_JUMP * max(recent.max(), 0.0) and step > YW_JUMP_MIN_DX * dx
        how = "falls" if step < -YW_FALL_DX * dx else "jumps" if jumps else None
        if how:
            end = k
            break
    return t[:end], r[:end], ((t[end], how) if end < len(t) else None)


def yarin_weiss_fit(c):
    """Two fits of the crown radius: prefactor C with the exponent held at 1/2,
    (R/D0)^2 = C^2 (t* - t0*) (as sph::diagnostics::fitCrownRadiusLaw), and the free power law
    R/D0 = a (t* - t0*)^n with t0* scanned below the first frame (least squares in log R)."""
    tr = crown_radius(c)
    if tr is None:
        return "no time series"
    t, r, cut = tr
    if len(t) < YW_MIN_FRAMES:
        return f"{len(t)} frames with a crown base (need {YW_MIN_FRAMES})"
    fit = power_law_fits(t, r)
    if fit is None:
        return "crown base does not grow"
    return dict(fit, cut=cut)


def power_law_fits(t, r):
    """yarin_weiss_fit's two fits of a radius r(t*) [D0]; None when r² does not grow."""
    slope, icpt = np.polyfit(t, r ** 2, 1)
    if slope <= 0:
        return None
    C, t0_half = math.sqrt(slope), -icpt / slope
    best = None
    for t0 in np.linspace(t[0] - 2.0, t[0] - 0.01, 400):
        x = np.log(t - t0)
        p, res, *_ = np.polyfit(x, np.log(r), 1, full=True)
        sse = float(res[0]) if len(res) else 0.0
        if best is None or sse < best[0]:
            best = (sse, p[0], math.exp(p[1]), t0)
    _, n, a, t0 = best
    return dict(C=C, t0_half=t0_half, n=n, a=a, t0=t0, frames=len(t), t=t, r=r,
                t0_at_edge=abs(t0 - (t[0] - 2.0)) < 1e-9)


def lamella_edge_fit(c, base_fit):
    """yarin_weiss_fit's fits on the lamella's edge R_l = D_lamella/2 (outcome_definitions.md;
    records made since 2026-12-25 have it), over the frames of the base's fit that have an
    edge: the base's cut (a droplet landing further out) ends this fit too, and the edge, read
    in annuli of 2 Δx, is not cut on its own steps. None without the column; a text when too
    few frames have an edge or it does not grow."""
    if "D_lamella" not in c.series or isinstance(base_fit, str):
        return None
    t, rl = c.series["t_star"], c.series["D_lamella"] / (2 * c["D0"])
    keep = np.isfinite(t) & np.isfinite(rl) & (rl > 0)
    keep &= np.array([np.any(np.abs(base_fit["t"] - x) < 1e-9) for x in t])
    t, rl = t[keep], rl[keep]
    if len(t) < YW_MIN_FRAMES:
        return f"{len(t)} frames with a lamella's edge (need {YW_MIN_FRAMES})"
    fit = power_law_fits(t, rl)
    if fit is None:
        return "the lamella's edge does not grow"
    # Before the crown has formed (t* < EDGE_N_FROM) the edge is slow (local exponent 0.26 at
    # t* = 0.2–1 in the ideal case at D/dx = 32) and follows no power law, and a free t0* then
    # runs to the edge of its scan (n = 1.2 there); the edge's exponent is the log-log slope
    # from contact over the later frames, as crown_jump.py's fits.
    late = t >= EDGE_N_FROM - 1e-9
    fit["n_late"] = float(np.polyfit(np.log(t[late]), np.log(rl[late]), 1)[0]) if late.sum() >= 3 else None
    return fit


def windowed_exponents(fit):
    """The local exponent of the crown radius in each of YW_WINDOWS: the slope of log R against
    log t* over the window's frames, t* counted from the first contact. One n for the whole run
    can hide a base that follows t^1/2 early and lags later; this shows when it changes. The
    origin is the contact, not the whole-run fit's t0*: a single power law forced through a
    base that slows moves its t0* towards the first frame, and a window's slope near t0* is
    then set by t0* rather than by R. None where the window holds fewer than three frames of
    the fit."""
    t, r = fit["t"], fit["r"]
    out = []
    for lo, hi in YW_WINDOWS:
        sel = (t >= lo - 1e-9) & (t <= hi + 1e-9)
        out.append(float(np.polyfit(np.log(t[sel]), np.log(r[sel]), 1)[0]) if sel.sum() >= 3 else None)
    return out


SENSITIVITY_TIMES = (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)  # t* of the R/D0 columns of a sensitivity table
# and of the table of a case across levels, with t* = 4.5: sensitivity_res40's ideal case ends there
ACROSS_LEVEL_TIMES = (1.0, 2.0, 3.0, 4.0, 4.5, 5.0, 6.0)


def nearest(t, v, t_star):
    """v at the frame nearest t_star (NaN where no frame lies within half an output interval of
    the wet cases, 0.1)."""
    if len(t) == 0:
        return math.nan
    k = int(np.argmin(abs(t - t_star)))
    return float(v[k]) if abs(t[k] - t_star) <= 0.051 else math.nan


def crown_base_at(fit, times):
    """R/D0 at `times`, from the frames yarin_weiss_fit keeps (crown_radius's): after the base
    falls or jumps (a droplet landing further out) the "outermost r in the film band" is no
    longer the crown's, so those frames are NaN, as is every time of a fit that failed."""
    if isinstance(fit, str):  # too few frames with a crown base
        return [math.nan for _ in times]
    return [nearest(fit["t"], fit["r"], ts) for ts in times]


def value_cell(v, ref, with_change):
    """A table cell: v to three places, with its change from ref in brackets when asked and
    both are finite; "–" for no value."""
    if not math.isfinite(v):
        return "–"
    rel = f" ({100 * (v / ref - 1):+.1f} %)" if with_change and math.isfinite(ref) else ""
    return f"{v:.3f}{rel}"


def sensitivity_table(cases, reference_of, label_of, times=SENSITIVITY_TIMES):
    """The table of a study that changes one input of a case at a time (the 2-D study's
    sensitivity.json, the 3-D sensitivity_res24.json): per case R/D0 at `times` with its change
    from reference_of(case) (None: no change shown), the local exponents of R in YW_WINDOWS,
    H_c/D0 at t* = 4 and the steps. Returns (markdown lines, {case: fit}); keyed by the case, not
    its name, since studies at two levels repeat the same case names."""
    fits = {c: yarin_weiss_fit(c) for c in cases}
    md = ["| case | D/Δx | Re | " + " | ".join(f"R/D0 t* = {t:g}" for t in times) + " | "
          + " | ".join(f"n {lo:g}–{hi:g}" for lo, hi in YW_WINDOWS) + " | H_c/D0 t* = 4 | steps |",
          "| --- | --- | --- |" + " --- |" * (len(times) + len(YW_WINDOWS) + 2)]
    for c in cases:
        base = reference_of(c)
        R = crown_base_at(fits[c], times)
        refs = crown_base_at(fits[base], times) if base is not None else [math.nan] * len(times)
        cells = [value_cell(v, f, base is not None and base is not c) for v, f in zip(R, refs)]
        f = fits[c]
        w = [None] * len(YW_WINDOWS) if isinstance(f, str) else windowed_exponents(f)
        h4 = nearest(c.series["t_star"], c.series["H_c"] / c["D0"], 4.0) if "H_c" in c.series else math.nan
        md.append(f"| {label_of(c)} | {c.level} | {c['Re']:.0f} | " + " | ".join(cells) + " | "
                  + " | ".join("–" if x is None else f"{x:.2f}" for x in w)
                  + f" | {'–' if not math.isfinite(h4) else f'{h4:.3f}'} | {int(c['steps'])} |")
    return md, fits


def across_levels_table(cases, label_of, times=SENSITIVITY_TIMES):
    """The same inputs at each level: study cases grouped by name (the studies at 24, 32 and 40
    repeat the sweeps), for every name run at two levels or more, R/D0 at `times` with its
    change from the next coarser level, and the change Yarin–Weiss's C ∝ δ^−¼ alone gives for
    the two levels' films (whole layers: δ differs by level). A drift with resolution larger
    than the film's share is the discretisation's. Returns markdown lines ([] when no name
    repeats)."""
    by_name = {}
    for c in cases:
        by_name.setdefault(c.name, []).append(c)
    groups = [sorted(g, key=lambda c: c.level) for g in by_name.values() if len({c.level for c in g}) >= 2]
    if not groups:
        return []
    fits = {c: yarin_weiss_fit(c) for g in groups for c in g}
    md = ["| case | D/Δx | δ | " + " | ".join(f"R/D0 t* = {t:g}" for t in times)
          + " | change from δ alone | t*_end |",
          "| --- | --- | --- |" + " --- |" * (len(times) + 2)]
    for g in groups:
        prev = None
        for c in g:
            R = crown_base_at(fits[c], times)
            refs = crown_base_at(fits[prev], times) if prev is not None else [math.nan] * len(times)
            film = (f"{100 * ((c['delta'] / prev['delta']) ** -0.25 - 1):+.1f} %" if prev is not None else "–")
            md.append(f"| {label_of(c)} | {c.level} | {c['delta']:.3f} | "
                      + " | ".join(value_cell(v, f, prev is not None) for v, f in zip(R, refs))
                      + f" | {film} | {c['t_star_end']:g} |")
            prev = c
    return md


def record_inputs(c):
    """The resolved impact inputs of a row's record (DIR/cases/<hash>.json, 'impact'), flattened
    to dotted names ("numerics.wall_slip"); {} when the record is not there."""
    rec = pathlib.Path(c.folder) / "cases" / f"{c.row.get('hash')}.json"
    if not rec.exists():
        return {}

    def flat(d, head=""):
        out = {}
        for k, v in d.items():
            out.update(flat(v, f"{head}{k}.") if isinstance(v, dict) else {f"{head}{k}": v})
        return out
    return flat(json.loads(rec.read_text()).get("impact", {}))


def changed_inputs(c, ref):
    """What a study case changes against its reference, from the two records' inputs (names
    left out): "numerics.wall_slip = free-slip; liquid.viscosity = 0.00025". None when a record
    is missing."""
    a, b = record_inputs(c), record_inputs(ref)
    if not a or not b:
        return None
    keys = sorted(k for k in set(a) | set(b) if not k.endswith("name") and a.get(k) != b.get(k))
    return "; ".join(f"{k} = {a.get(k, 'default')}" for k in keys) or "none"


# ---------------------------------------------------------------------------------------------
class Report:
    def __init__(self, folders, levels, out, impact_bin=None, models=None, studies=(), sensitivity=()):
        self.levels = list(levels)
        self.out = pathlib.Path(out)
        self.root = ROOT
        self.impact_bin = impact_bin
        self.models = pathlib.Path(models) if models else self.out / "models"
        self.cases = []          # every row of every table
        self.meta = {}
        self.meta_commits = set()
        self.folders = []
        for f in folders:
            rows, meta = read_folder(f)
            self.folders.append((pathlib.Path(f), meta is not None, len(rows)))
            if meta:
                self.meta.setdefault("version", set()).add(meta.get("sph_version") or meta.get("solver_version"))
                # The outcome definitions: a table's own format_version before 1.3, then its
                # outcome_format_version (the records', apart from the table's layout).
                self.meta.setdefault("format", set()).add(meta.get("outcome_format_version") or
                                                          meta.get("format_version"))
            self.cases += rows
            if meta and meta.get("git_commit"):  # a table before format 1.3 named its writer only
                self.meta_commits.add(meta["git_commit"])
        check_correlations(self.cases)
        self.by_level = {L: [c for c in self.cases if c.level == L] for L in self.levels}
        extra = sorted({c.level for c in self.cases if c.level not in self.levels and c.level is not None})
        for L in extra:  # a table at a resolution not asked for is still reported
            self.levels.append(L)
            self.by_level[L] = [c for c in self.cases if c.level == L]
        self.targets = []        # (target, tolerance, level, Verdict)
        self.md = []
        # Studies: the same cases as a level with one input changed (runlength_res24: t*_end),
        # read beside the levels, never mixed into their targets.
        self.studies = []
        for f in studies:
            rows, meta = read_folder(f)
            if meta is not None:
                self.studies.append((pathlib.Path(f), rows))
        # Sensitivity studies: a level case rerun with physical or numerical inputs changed
        # (sensitivity_res24: the wall's slip, the viscosity, the surface tension), to see what
        # its crown base answers to; shown in §5, never judged.
        self.sensitivity = []
        for f in sensitivity:
            rows, meta = read_folder(f)
            if meta is not None:
                self.sensitivity += [c for c in rows if c.ok and c.wet]

    # -- selections ---------------------------------------------------------------------------
    def dry(self, L, theta90=None):
        cs = [c for c in self.by_level[L] if not c.wet]
        if theta90 is True:
            cs = [c for c in cs if abs(c["theta_deg"] - 90) < 1e-6]
        return cs

    def wet(self, L):
        return [c for c in self.by_level[L] if c.wet]

    @staticmethod
    def group_key(c):
        """(liquid, nominal film thickness / D: the sweep's value, else h_f)."""
        hf = number(c.row.get("sweep_film_thickness"))
        if not math.isfinite(hf):
            hf = c["h_f"]
        return c["liquid"], round(hf / c["D"], 3)

    def groups(self, L):
        """Wet cases of level L by group; every group any level has is a key (empty where L
        lacks it), so the levels' rows line up."""
        out = {self.group_key(c): [] for c in self.cases if c.wet}
        for c in self.wet(L):
            out[self.group_key(c)].append(c)
        return {k: sorted(v, key=lambda c: c["U"]) for k, v in sorted(out.items())}

    def inside_cossali(self, key):
        return all(c.oh >= COSSALI_OH_MIN for c in self.cases if c.wet and self.group_key(c) == key)

    def beta_target_case(self, c):
        return (c["liquid"] == "water" or c.oh < WATER_LIKE_OH_MAX) and abs(c["theta_deg"] - 90) < 1e-6 and \
            (not math.isfinite(c["We"]) or BETA_WE_RANGE[0] <= c["We"] <= BETA_WE_RANGE[1])

    def add(self, target, tol, L, v):
        self.targets.append((target, tol, L, v))

    def absent(self, L, cs):
        """Why a group has no cases at a level ('' when it has some)."""
        return "" if cs else "no table" if self.level_missing(L) else "no case at this level"

    def level_missing(self, L):
        return not self.by_level[L]

    # -- §3 dry wall --------------------------------------------------------------------------
    def beta_max(self):
        md = self.md
        md += ["## 1. Dry wall: maximum spread (validation.md §3)", "",
               f"β_max = D_max/D0 against Laan et al. (2014), Roisman (2009) and Pasandideh-Fard et al. (1996, "
               f"the static θ used as θ_a). Target: within ±{100 * BETA_LAAN_TOL:.0f} % of Laan for water-like "
               f"liquids (Oh < {WATER_LIKE_OH_MAX}) over We {BETA_WE_RANGE[0]:g}–{BETA_WE_RANGE[1]:g} at θ = 90°; "
               "the other rows (85 % glycerol, θ ≠ 90°) are shown against the three correlations without a "
               "tolerance. \"reached\": β had its maximum inside the run (not still growing at t*_end).", "",
               "| case | D/Δx | We | Re | Oh | β_max | t*_max | reached | Laan | vs Laan | Roisman | vs Roisman "
               "| Pasandideh-Fard | vs P-F | result |",
               "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for L in self.levels:
            per = []
            for c in self.dry(L):
                target = self.beta_target_case(c)
                st = c.brief_state()
                if st:
                    md.append(f"| {c.name} | {L} | {fmt(c['We'])} | {fmt(c['Re'])} | {fmt(c['Oh'], 3)} | – | – | – "
                              f"| {fmt(c['beta_laan'], 3)} | – | – | – | – | – | {st} |")
                    if target:
                        per.append((c.name, Verdict(st)))
                    continue
                b, we, re, th = c["beta_max"], c["We"], c["Re"], c["theta_deg"]
                lb, rb, pb = c["beta_laan"], roisman(we, re), pasandideh(we, re, th)
                reached = c["beta_max_reached"] == 1
                if target:
                    res, dev, note = within_rel(b, lb, BETA_LAAN_TOL)
                    if not reached and b > (1 + BETA_LAAN_TOL) * lb:  # a lower bound already too high
                        res, note = FAIL, note + "; β still growing at t*_end: β_max ≥ " + fmt(b, 3)
                    elif not reached:
                        res, note = "undetermined", "β still growing at t*_end: β_max ≥ " + fmt(b, 3)
                    v = Verdict(res, pct(dev), note)
                    per.append((c.name, v))
                    result = res + (f" ({note})" if note else "")
                else:
                    result = "– (no tolerance: " + ("not water-like" if c.oh >= WATER_LIKE_OH_MAX else
                                                   "θ ≠ 90°" if abs(th - 90) > 1e-6 else "We outside 25–450") + ")"
                md.append(f"| {c.name} | {L} | {fmt(we)} | {fmt(re)} | {fmt(c.oh, 3)} | {b:.3f} | {fmt(c['t_star_max'], 3)} "
                          f"| {'yes' if reached else 'no'} | {lb:.3f} | {pct(b / lb - 1)} | {rb:.3f} | {pct(b / rb - 1)} "
                          f"| {pb:.3f} | {pct(b / pb - 1)} | {result} |")
            if self.level_missing(L):
                self.add("β_max vs Laan (water, θ = 90°, We 25–450)", f"±{100 * BETA_LAAN_TOL:.0f} %", L,
                         Verdict("not run", "no table"))
            else:
                self.add("β_max vs Laan (water, θ = 90°, We 25–450)", f"±{100 * BETA_LAAN_TOL:.0f} %", L, combine(per))
        md += ["", "![beta_max vs We](img/campaign_beta_max.png)", ""]
        self.plot_beta_max()

    def early_time(self):
        md = self.md
        lo, hi = RIOBOO_WINDOW
        md += ["## 2. Dry wall: early spreading β ∝ t*^n (Rioboo et al. 2002)", "",
               f"Least-squares slope of log β against log t* over the frames with {lo} ≤ t* ≤ {hi} (closed, so "
               f"the frames at both ends count). Target n = ½; validation.md names no tolerance, this report "
               f"uses ±{RIOBOO_TOL} (that of §4's crown-radius exponent). Geometry alone (a sphere cut by the "
               "wall) gives β = 2√t* at small t*.", "",
               "| case | D/Δx | frames | n | prefactor a (β = a t*^n) | result |", "| --- | --- | --- | --- | --- | --- |"]
        for L in self.levels:
            per = []
            for c in self.dry(L):
                st = c.brief_state()
                if st:
                    md.append(f"| {c.name} | {L} | – | – | – | {st} |")
                    if not c.refused:
                        per.append((c.name, Verdict(st)))
                    continue
                fit = early_exponent(c)
                if isinstance(fit, str):
                    md.append(f"| {c.name} | {L} | – | – | – | undetermined: {fit} |")
                    per.append((c.name, Verdict("undetermined", "", fit)))
                    continue
                n, a, k = fit
                res, note = within(n, RIOBOO_EXPONENT, RIOBOO_TOL)
                per.append((c.name, Verdict(res, f"n = {n:.3f}", note)))
                md.append(f"| {c.name} | {L} | {k} | {n:.3f} | {a:.3f} | {res}{' (' + note + ')' if note else ''} |")
            self.add("early-time exponent vs Rioboo's ½ (dry cases)", f"±{RIOBOO_TOL}", L,
                     combine(per) if not self.level_missing(L) else Verdict("not run", "no table"))
        md += ["", "![beta(t*)](img/campaign_beta_t.png)", ""]
        self.plot_beta_t()

    def theta_trend(self):
        md = self.md
        md += ["## 3. Dry wall: contact angle (water, U = 2 m/s)", "",
               "Target: β_max falls as θ rises, like Pasandideh-Fard's formula in sign and roughly in size. "
               f"Measured: the least-squares slope dβ_max/dθ over the cases that ran, against the slope of "
               f"Pasandideh-Fard's β_max at the same (We, Re, θ); \"roughly in size\" is read as within a factor "
               f"{THETA_SIZE_FACTOR:g}. Angles outside the 3-D wetting calibration of the binary that ran the "
               "case are refused by the solver and listed as failed with its message (the message names the "
               "range). The 3-D wetting calibration was remeasured on 2026-12-16 and ships since 2026-12-17 "
               "(docs/validation.md §2; range 26.8–167.9° since its low-angle rows settled, θ = 90° at "
               "λ = 0.523): a case of an outcome-format "
               "1.0 table ran with the previous table, in which θ = 90° meant λ = 0.482 (≈ 95° by today's "
               "measure) and θ = 120° meant λ = 0.22 (≈ 128°), range 39.6–134.8°. \"≥\": β was still growing "
               "at t*_end, a lower bound. A lower bound can only raise β_max at its angle, which steepens the "
               "fitted slope when the angle is below the cases' mean and flattens it above; so the ratio is a "
               "bound too (≥ or ≤), and a verdict the bound could overturn is undetermined.", "",
               "| D/Δx | θ [°] that ran | β_max | slope SPH [1/rad] | slope P-F [1/rad] | ratio | result |",
               "| --- | --- | --- | --- | --- | --- | --- |"]
        for L in self.levels:
            cs = [c for c in self.dry(L) if c["liquid"] == "water" and abs(c["U"] - 2.0) < 0.05 * 2.0]
            cs.sort(key=lambda c: c["theta_deg"])
            ran = [c for c in cs if c.ok]
            failed = summarise([c for c in cs if not c.refused])
            name = "θ trend of β_max vs Pasandideh-Fard (sign, size; the angles the solver accepts)"
            tol = f"same sign, ratio in [1/{THETA_SIZE_FACTOR:g}, {THETA_SIZE_FACTOR:g}]"
            if len({c['theta_deg'] for c in ran}) < 2:
                v = Verdict("not run" if all(c.status == "pending" or c.refused for c in cs) else "incomplete",
                            f"{len(ran)} angle(s) ran", "; ".join(failed))
                self.add(name, tol, L, v)
                angles = ", ".join(f"{c['theta_deg']:g}" for c in ran) or "–"
                md.append(f"| {L} | {angles} | – | – | – | – | {v.result} |")
                continue
            th = np.radians([c["theta_deg"] for c in ran])
            b = np.array([c["beta_max"] for c in ran])
            pf = np.array([pasandideh(c["We"], c["Re"], c["theta_deg"]) for c in ran])
            s_sph, s_pf = np.polyfit(th, b, 1)[0], np.polyfit(th, pf, 1)[0]
            ratio = s_sph / s_pf
            bounds = [c["beta_max_reached"] != 1 for c in ran]
            res, note, rel = theta_trend_verdict(th, bounds, s_sph, ratio)
            if failed and res == PASS:
                res = "incomplete"
            shown = f"{rel} {ratio:.2f}" if rel in ("≥", "≤") else f"{ratio:.2f}"
            v = Verdict(res, f"slope ratio {shown}", "; ".join([note] + failed if note else failed))
            self.add(name, tol, L, v)
            angles = ", ".join(f"{c['theta_deg']:g}" for c in ran)
            betas = ", ".join(f"{'≥ ' if lb else ''}{x:.3f}" for x, lb in zip(b, bounds))
            md.append(f"| {L} | {angles} | {betas} | {s_sph:.3f} | {s_pf:.3f} | {shown} | {res}"
                      f"{' (' + note + ')' if note else ''} |")
        fails = sorted({(c["theta_deg"], c.state()) for c in self.cases if not c.wet and c.state()
                        and c.state() != "not run" and abs(c["theta_deg"] - 90) > 1e-6})
        if fails:
            md += ["", "Refused or failed angles:", ""] + [f"- θ = {t:g}°: {s}" for t, s in fails]
        md += ["", "![theta trend](img/campaign_theta.png)", ""]
        self.plot_theta()

    def convergence(self):
        md = self.md
        ran_levels = [L for L in sorted(self.levels)]
        fine = ran_levels[-2:] if len(ran_levels) >= 2 else ran_levels
        md += ["## 4. Dry wall: resolution convergence", "",
               f"Change of β_max between the two finest resolutions (D/Δx = {' and '.join(map(str, fine))}); "
               f"target below {100 * CONVERGENCE_TOL:.0f} %. All levels are listed; \"≥\": β was still growing at "
               "t*_end, so the value is β at t*_end, a lower bound, and a change between lower bounds is "
               "undetermined (the case needs a longer run).", "",
               "| case | " + " | ".join(f"β_max D/Δx={L}" for L in sorted(self.levels)) + " | change | result |",
               "| --- | " + " | ".join("---" for _ in self.levels) + " | --- | --- |"]
        names = []
        for c in self.cases:
            if not c.wet and c.name not in names:
                names.append(c.name)
        per = []
        for n in names:
            vals = {}
            for L in sorted(self.levels):
                c = next((c for c in self.by_level[L] if c.name == n), None)
                vals[L] = c
            cells = []
            for L in sorted(self.levels):
                c = vals[L]
                cells.append("not run" if c is None else "not run" if c.status == "pending" else
                             f"failed ({c.status})" if not c.ok else
                             f"{'' if c['beta_max_reached'] == 1 else '≥ '}{c['beta_max']:.3f}"
                             f"{' †' if c.before_guard else ''}")
            if len(fine) < 2:
                v = Verdict("not run", "one level")
            else:
                a, b = vals[fine[0]], vals[fine[1]]
                if a is None or b is None or not a.ok or not b.ok:
                    miss = [f"D/Δx={L}: " + ("not run" if vals[L] is None else vals[L].state()) for L in fine
                            if vals[L] is None or not vals[L].ok]
                    v = Verdict("not run" if all("not run" in m for m in miss) else "failed", "", "; ".join(miss))
                else:
                    ch = b["beta_max"] / a["beta_max"] - 1
                    growing = [str(L) for L in fine if vals[L]["beta_max_reached"] != 1]
                    if growing:
                        v = Verdict("undetermined", pct(ch), f"β still growing at t*_end at D/Δx = "
                                    f"{' and '.join(growing)}: the change compares β at t*_end, not β_max")
                    else:
                        res = PASS if abs(ch) < CONVERGENCE_TOL else FAIL
                        note = "" if res == PASS else \
                            f"misses {100 * CONVERGENCE_TOL:.0f} % by {100 * (abs(ch) - CONVERGENCE_TOL):.1f} points"
                        tears = [sheet_tear(vals[L]) for L in fine]
                        if res == FAIL and all(isinstance(x, tuple) and x[2] for x in tears):
                            note += ("; at both levels the spreading ended with the sheet tearing (t* = " +
                                     ", ".join(f"{x[0]:.2f} at D/Δx = {L}" for x, L in zip(tears, fine)) +
                                     "): β_max is the spread at the tear, and the tear moves with resolution")
                        v = Verdict(res, pct(ch), note)
            if not any(c is not None and c.refused for c in vals.values()):
                per.append((n, v))
            md.append(f"| {n} | " + " | ".join(cells) + f" | {v.measured or '–'} | {v.result}"
                      f"{' (' + v.note + ')' if v.note else ''} |")
        self.add(f"β_max change D/Δx {fine[0]}→{fine[-1]} (dry cases)", f"< {100 * CONVERGENCE_TOL:.0f} %",
                 "/".join(map(str, fine)), combine(per) if per else Verdict("not run", "no case"))
        md.append("")
        if any(c.before_guard for c in self.cases if not c.wet):
            md += ["†: run before the wall guard existed (its record counts no guard corrections); such a "
                   "run may have lost particles into the wall (docs/validation.md §3, \"Fluid in the wall\").", ""]
        md += self.guard_table(names)
        md += self.tear_table(names)
        md += ["![convergence](img/campaign_convergence.png)", ""]
        self.plot_convergence()

    def case_level_table(self, intro, names, cell):
        """A table of one cell per case (rows, `names`) and level (columns): cell(c) for the
        level's case of that name, None when the level has none."""
        levels = sorted(self.levels)
        md = [intro, "", "| case | " + " | ".join(f"D/Δx={L}" for L in levels) + " |",
              "| --- | " + " | ".join("---" for _ in levels) + " |"]
        for n in names:
            cells = [cell(next((c for c in self.by_level[L] if c.name == n), None)) for L in levels]
            md.append(f"| {n} | " + " | ".join(cells) + " |")
        return md + [""]

    def guard_table(self, names):
        """How often the wall guard put a fluid particle back out of the wall, per dry case and
        level (particle-steps; "–": run before the guard)."""
        def cell(c):
            g = math.nan if c is None else c["wall_guard_corrections"]
            return f"{int(g)}" if math.isfinite(g) else "–"
        return self.case_level_table(
            "Wall-guard corrections per dry case (a particle put back out of the wall in one step counts "
            "once; \"–\": run before the guard, or not run):", names, cell)

    def tear_table(self, names):
        """How the spreading ended, per dry case and level (sheet_tear)."""
        def cell(c):
            if c is None or not c.ok:
                return "–"
            if c["beta_max_reached"] != 1:
                return "spreading"
            x = sheet_tear(c)
            return (x if isinstance(x, str) else "receded" if x is None else
                    f"torn at t* = {x[0]:.2f} ({pct(x[1])})" if x[2] else f"receded, torn at t* = {x[0]:.2f}")
        return self.case_level_table(
            "How the spreading ended, per dry case and level. The main body is the most massive liquid "
            "body on the wall (outcomes.md), so when the lamella tears β falls in one frame by more than a "
            "contact line can recede: a rim retracts at most at Taylor–Culick's speed √(2σ/(ρh)) (Culick "
            "1960), fastest for the thinnest sheet the particles hold, h = Δx. \"torn\": the first fall "
            f"faster than that came within {TEAR_FRAMES} frames of the maximum, so β_max is the spread at "
            "which the sheet tore, not where its contact line stopped (the time and the fall of β in that "
            "frame are given); \"receded, torn at\": the sheet tore later, after receding; \"receded\": "
            "no such fall up to t*_end; \"spreading\": β still growing at t*_end.", names, cell)

    # -- §4 wet wall --------------------------------------------------------------------------
    def crown_radius(self):
        md = self.md
        md += ["## 5. Wet wall: crown radius against Yarin & Weiss (1995)", "",
               f"R = D_base/2 (outcomes.md) over the frames with t* ≥ {YW_FIT_FROM}, up to the first frame where "
               f"R falls, or jumps by more than {YW_JUMP:g}× the largest of its last {YW_JUMP_FRAMES} steps and more than "
               f"{YW_JUMP_MIN_DX:g} particle spacings (the outermost liquid in "
               "the film band has then left the crown: a splashed droplet landing on the film further out, or "
               "a wave at the domain's edge; the frames used are listed). Prefactor C from "
               "(R/D0)² = C² (t* − t0*) (exponent held at ½, as `sph::diagnostics::fitCrownRadiusLaw`) against "
               f"(2/(3δ))^¼ at the case's δ (the film is whole particle layers, so δ is that of the run, not the "
               f"nominal 0.1/0.2); exponent n from R/D0 = a (t* − t0*)^n with t0* fitted as well. Targets: n = "
               f"{YW_EXPONENT} ± {YW_EXPONENT_TOL}, C within ±{100 * YW_PREFACTOR_TOL:.0f} %. Cases without a crown "
               f"(H_c,max ≤ {CROWN_FORMED_H} D0) are listed, not judged.", "",
               "| case | D/Δx | δ | frames (t*) | n | t0* (free) | C | C_YW | C vs YW | result n | result C |",
               "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        self.yw = {}
        # The wet cases without an outcome (not run, or refused: films thinner than five layers)
        # are most of a level's rows until its wet sweep runs; they are counted below the table
        # instead of a row each, so the page shows the cases that ran.
        without_outcome = []
        for L in self.levels:
            per_n, per_c = [], []
            for c in self.wet(L):
                st = c.brief_state()
                if st:
                    without_outcome.append(c)
                    if not c.refused:
                        per_n.append((c.name, Verdict(st)))
                        per_c.append((c.name, Verdict(st)))
                    continue
                cyw = yarin_weiss(c["delta"])
                if not c["H_c_max"] > CROWN_FORMED_H * c["D0"]:
                    md.append(f"| {c.name} | {L} | {c['delta']:.3f} | – | – | – | – | {cyw:.3f} | – | no crown "
                              f"(H_c,max/D0 = {fmt(c['H_c_max'] / c['D0'], 3)}) | – |")
                    continue
                fit = yarin_weiss_fit(c)
                if isinstance(fit, str):
                    md.append(f"| {c.name} | {L} | {c['delta']:.3f} | – | – | – | – | {cyw:.3f} | – | undetermined: {fit} "
                              f"| undetermined |")
                    per_n.append((c.name, Verdict("undetermined", "", fit)))
                    per_c.append((c.name, Verdict("undetermined", "", fit)))
                    continue
                self.yw[(L, c.name)] = (c, fit)
                rn, nn = within(fit["n"], YW_EXPONENT, YW_EXPONENT_TOL)
                rc, dev, nc = within_rel(fit["C"], cyw, YW_PREFACTOR_TOL)
                per_n.append((c.name, Verdict(rn, f"n = {fit['n']:.3f}", nn)))
                per_c.append((c.name, Verdict(rc, pct(dev), nc)))
                window = f"{fit['frames']} ({fit['t'][0]:.2f}–{fit['t'][-1]:.2f}" + \
                    (f"; R {fit['cut'][1]} at {fit['cut'][0]:.2f})" if fit["cut"] is not None else ")")
                t0s = f"{fit['t0']:.3f}" + (" (scan edge)" if fit["t0_at_edge"] else "")
                md.append(f"| {c.name} | {L} | {c['delta']:.3f} | {window} | {fit['n']:.3f} | {t0s} "
                          f"| {fit['C']:.3f} | {cyw:.3f} | {pct(dev)} | {rn}{' (' + nn + ')' if nn else ''} "
                          f"| {rc}{' (' + nc + ')' if nc else ''} |")
            nr = Verdict("not run", "no table") if self.level_missing(L) else None
            self.add("crown radius exponent vs Yarin–Weiss ½", f"±{YW_EXPONENT_TOL}", L, nr or combine(per_n))
            self.add("crown radius prefactor vs Yarin–Weiss (2/(3δ))^¼", f"±{100 * YW_PREFACTOR_TOL:.0f} %", L,
                     nr or combine(per_c))
        md += self.without_outcome_lines(without_outcome)
        md += self.windowed_exponent_table()
        md += self.lamella_edge_table()
        md += ["", "![crown radius](img/campaign_crown_radius.png)", ""]
        self.plot_crown_radius()
        self.crown_base_sensitivity()

    def level_twin(self, c):
        """The level row with the same inputs as a study row (the same case hash), or None."""
        return next((o for o in self.cases if o.ok and o.row.get("hash") == c.row.get("hash")), None)

    def crown_base_sensitivity(self):
        """A level case rerun with inputs changed (bench/validation/campaign/sensitivity_res24.json,
        sensitivity_res32.json): its crown base per variant against the level case itself, one
        reference per study folder, in the 2-D study's table (sensitivity_table)."""
        md = self.md
        md += ["### What the 3-D crown base answers to: a level case with inputs changed", ""]
        cases = self.sensitivity
        if not cases:
            md += ["No 3-D sensitivity study has run (`bench/validation/campaign/sensitivity_res24.json`; "
                   "`build/release/apps/sph-batch bench/validation/campaign/sensitivity_res24.json -o "
                   "bench/validation/campaign/results/sensitivity_res24 --threads 2`).", ""]
            return
        refs = {c.folder: c for c in cases if self.level_twin(c) is not None}

        def name(c):
            ref = refs.get(c.folder)
            if ref is c:
                return f"reference (the D/Δx = {c.level} level case)"
            return (changed_inputs(c, ref) if ref is not None else None) or c.name
        labels = {c: name(c) for c in cases}  # changed_inputs reads two records: once per case
        # A study whose level case has not run (sensitivity_res40: the ideal case only) names its
        # rows as a study of the same case at another level does, with the reference missing said.
        named_at = {c.name: labels[c] for c in cases if refs.get(c.folder) is not None}
        for c in cases:
            if refs.get(c.folder) is None and c.name in named_at:
                labels[c] = f"{named_at[c.name]} (D/Δx = {c.level} reference not run)"
        md += ["Each study reruns one case of a level. The reference is the level case itself (the same inputs "
               "and hash, so the same record); the other rows change the inputs named in the first column. Each "
               "is read as §5 reads a case (R = D_base/2, the fit's frames); in brackets the change of R from "
               "the reference. A diagnostic: the inputs are changed to see which one the late base answers to, "
               "and nothing here is counted among the targets.", ""]
        table, fits = sensitivity_table(cases, lambda c: refs.get(c.folder), labels.get)
        md += table + [""]
        across = across_levels_table(cases, labels.get, times=ACROSS_LEVEL_TIMES)
        if across:
            md += ["The same inputs at each level (the cases the studies repeat): R/D0 with, in brackets, its change "
                   "from the next coarser level; the film is whole particle layers, so δ differs by level, and the "
                   "column \"change from δ alone\" is what Yarin–Weiss's C ∝ δ^−¼ gives for the two films. A change "
                   "beyond that is the resolution's.", ""] + across + [""]
        for c in cases:
            f = fits[c]
            if isinstance(f, str):
                fit = f"no fit: {f}"
            else:
                # The §5 tolerances applied to a diagnostic case: does the base follow Yarin–Weiss
                # when the case meets their assumptions? Shown, not counted among the targets.
                rn, _ = within(f["n"], YW_EXPONENT, YW_EXPONENT_TOL)
                rc, dev, _ = within_rel(f["C"], yarin_weiss(c["delta"]), YW_PREFACTOR_TOL)
                cut = f" (fit to t* = {f['t'][-1]:.2f}, R {f['cut'][1]} at {f['cut'][0]:.2f})" if f["cut"] else ""
                fit = (f"whole-run fit{cut} n = {f['n']:.3f} ({'inside' if rn == PASS else 'outside'} ½ ± "
                       f"{YW_EXPONENT_TOL}), C = {f['C']:.3f} against Yarin–Weiss's {yarin_weiss(c['delta']):.3f} at "
                       f"δ = {c['delta']:.3f}: {pct(dev)} ({'inside' if rc == PASS else 'outside'} "
                       f"±{100 * YW_PREFACTOR_TOL:.0f} %)")
            last = " (the last frame)" if c["t_star_H_max"] >= c["t_star_end"] - 1e-6 else ""
            md.append(f"- {labels[c]}: {fit}; c0 = {c['c0']:.1f} m/s; {c['regime']}, H_c,max/D0 = "
                      f"{c['H_c_max'] / c['D0']:.3f} at t* = {c['t_star_H_max']:.2f}{last}.")
        edge = self.lamella_edge_rows([(labels[c], c.level, c, fits[c]) for c in cases])
        if edge:
            md += ["", "The lamella's edge R_l = D_lamella/2 of the study cases that have it (§5, \"The lamella's "
                   "edge\"; for records made before it, measured again on the case's snapshots or saves by "
                   f"`sph_crown_remeasure`, in `{REMEASURED}/<hash>.csv` beside the table), fitted over the "
                   "frames of the base's fit that have an edge:", ""] + edge
        md += ["", "![crown base sensitivity](img/campaign_crown_base_sensitivity.png)", ""]
        fig, ax = plt.subplots(figsize=(6, 6.5))
        for c in cases:
            f = fits[c]
            if not isinstance(f, str):
                ax.loglog(f["t"], f["r"], "-", label=f"D/Δx = {c.level}: {labels[c]}")
        x = np.array([0.2, 6.0])
        for delta, style in zip(sorted({round(c["delta"], 3) for c in cases}), ("k--", "k:", "k-.")):
            ax.loglog(x, yarin_weiss(delta) * np.sqrt(x), style, lw=0.8, label=f"Yarin–Weiss C √t*, δ = {delta:.3f}")
        ax.set(xlabel="t*", ylabel="R/D0 (crown base)", title="3-D crown base: a level case with inputs changed")
        ax.grid(alpha=0.3, which="both")
        # Below the axes: with a row per study case the legend would cover the curves.
        legend(ax, fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.12))
        fig.tight_layout()
        self.save(fig, "campaign_crown_base_sensitivity.png")

    def windowed_exponent_table(self):
        """The local exponents (windowed_exponents) of every fitted case: shown, not judged."""
        if not self.yw:
            return []
        heads = [f"{lo:g}–{hi:g}" for lo, hi in YW_WINDOWS]
        out = ["", "How the exponent changes with time: the local exponent d ln R / d ln t* in windows of t* "
               "(t* from the first contact; each window's frames of the fit above fitted alone, at least 3; "
               "\"–\": fewer). A base that follows Yarin–Weiss's ½ early and falls behind it later shows as "
               "exponents that fall from window to window. Shown, not judged.", "",
               "| case | D/Δx | " + " | ".join(f"n over t* {h}" for h in heads) + " |",
               "| --- | --- | " + " | ".join("---" for _ in heads) + " |"]
        for (L, name), (_, fit) in self.yw.items():
            out.append(f"| {name} | {L} | " + " | ".join("–" if n is None else f"{n:.2f}"
                                                        for n in windowed_exponents(fit)) + " |")
        return out

    def lamella_edge_table(self):
        """The lamella's edge of the level cases fitted in §5 (lamella_edge_rows)."""
        if not self.yw:
            return []
        rows = self.lamella_edge_rows([(name, L, c, fit) for (L, name), (c, fit) in self.yw.items()])
        out = ["", "### The lamella's edge: the crown's foot from the inside", "",
               "D_base is read where the film's surface first rises: the outer end (toe) of a foot over which "
               "the film is drawn up into the crown wall. The lamella's edge R_l = D_lamella/2 is its inner end, "
               "where the lamella's radial velocity peaks (docs/outcome_definitions.md; Yarin–Weiss's kinematic "
               "discontinuity). Fitted over the base's frames: C with the exponent held at ½, against the same "
               "(2/(3δ))^¼, and the exponent n as the log-log slope from contact over the frames from "
               f"t* = {EDGE_N_FROM:g} on (before the crown has formed the edge follows no power law, and a free t0* "
               "runs to the edge of its scan); the foot is R − R_l. Shown, not judged: the targets "
               "above are on D_base, as outcomes.md defines the crown base. Records made before 2026-12-25 "
               "have no D_lamella; `sph_crown_remeasure` measures it on a case's snapshots or saves.", ""]
        return out + (rows or ["No fitted case's record has D_lamella yet."])

    @staticmethod
    def lamella_edge_rows(fitted, times=(1.0, 2.0, 3.0, 4.0)):
        """The table of the lamella's edge R_l = D_lamella/2 of the cases (label, D/Δx, case, its
        base's fit) that have it, fitted as the base over the base's frames (lamella_edge_fit);
        [] when none has it. Shown, not judged (outcomes.md's crown base is D_base)."""
        rows = []
        for name, L, c, fit in fitted:
            lf = lamella_edge_fit(c, fit)
            if lf is None:
                continue
            if isinstance(lf, str):
                rows.append(f"| {name} | {L} | {c['delta']:.3f} | {lf} | – | – | – | – | – | – |")
                continue
            cyw = yarin_weiss(c["delta"])
            edge = [nearest(lf["t"], lf["r"], ts) for ts in times]
            base = crown_base_at(fit, times)
            foot = [b - e for b, e in zip(base, edge)]
            win = " / ".join("–" if n is None else f"{n:.2f}" for n in windowed_exponents(lf))
            n_late = "–" if lf["n_late"] is None else f"{lf['n_late']:.3f}"
            rows.append(f"| {name} | {L} | {c['delta']:.3f} | {lf['frames']} ({lf['t'][0]:.2f}–{lf['t'][-1]:.2f}) "
                        f"| {n_late} | {win} | {lf['C']:.3f} | {pct(lf['C'] / cyw - 1)} | "
                        + ", ".join(fmt(e, 3) for e in edge) + " | " + ", ".join(fmt(f, 3) for f in foot) + " |")
        if not rows:
            return []
        heads = ", ".join(f"{ts:g}" for ts in times)
        wins = " / ".join(f"{lo:g}–{hi:g}" for lo, hi in YW_WINDOWS)
        return [f"| case | D/Δx | δ | frames (t*) | n from t* = {EDGE_N_FROM:g} | n over t* {wins} | C | C vs YW | R_l/D0 at t* = {heads} "
                f"| foot (R − R_l)/D0 at t* = {heads} |",
                "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"] + rows

    @staticmethod
    def without_outcome_lines(cases):
        """One line per level for the cases a per-case table leaves out: how many have not run
        (named when few) and each distinct failure with its cases (the "Failed cases" list of the
        page has the messages whole)."""
        if not cases:
            return []
        out = ["", "Not in the table (the cases without an outcome):", ""]
        for L in sorted({c.level for c in cases}):
            at = [c for c in cases if c.level == L]
            pending = [c.name for c in at if c.status == "pending"]
            parts = ([f"{len(pending)} not run" + (f" ({', '.join(pending)})" if len(pending) <= 4 else "")]
                     if pending else [])
            groups = {}
            for c in at:
                if c.status != "pending":
                    groups.setdefault(c.brief_state(), []).append(c.name)
            parts += [f"{len(names)} {state}" for state, names in groups.items()]
            out.append(f"- D/Δx = {L}: " + "; ".join(parts))
        return out

    def splash_onset(self):
        md = self.md
        md += ["## 6. Wet wall: splash onset against Cossali et al. (1997)", "",
               "Per liquid and film, the cases sorted by K = We Oh^−0.4; a case splashes when its regime is "
               "`splash` (a secondary droplet detached, outcomes.md). The onset is bracketed by the highest K "
               "without splash below the lowest K from which every case splashes; the measured onset is the "
               f"bracket's geometric mean, target within ±{100 * COSSALI_TOL:.0f} % of K_c = 2100 + 5880 δ^1.44 "
               f"at the run's δ. Cossali's fit is quoted for Oh > {COSSALI_OH_MIN:g} (to be checked against the "
               "paper); millimetre water drops (Oh ≈ 2.6e-3) lie outside it, so the water rows are a comparison "
               "outside the fit's range and 50 % glycerol (Oh ≈ 0.015) is the one inside.", "",
               "| liquid | film h_f/D | D/Δx | δ (run) | Oh | cases (K: regime) | onset bracket K | onset K | K_c "
               "| vs K_c | result |",
               "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        self.onsets = []
        causes = []
        for L in self.levels:
            groups = self.groups(L)
            if not groups:
                for liquid in ("water", "glycerol-50"):
                    self.add(f"splash onset K vs Cossali K_c ({liquid})", f"±{100 * COSSALI_TOL:.0f} %", L,
                             Verdict("not run", "no table" if self.level_missing(L) else "no wet case"))
            for (liquid, hfd), cs in groups.items():
                ran = sorted([c for c in cs if c.ok], key=lambda c: c["K"])
                missing = summarise(cs)
                inside = self.inside_cossali((liquid, hfd))
                label = f"splash onset K vs Cossali K_c ({liquid}, h_f/D = {hfd:g}" + \
                        ("" if inside else ", outside the fit's Oh range") + ")"
                tol = f"±{100 * COSSALI_TOL:.0f} %"
                listing = ", ".join(f"{fmt(c['K'])}: {c['regime']}" for c in ran) or "–"
                if not ran:
                    v = Verdict("not run" if all(c.status == "pending" for c in cs) else "incomplete", "",
                                "; ".join(missing) or self.absent(L, cs))
                    self.add(label, tol, L, v)
                    md.append(f"| {liquid} | {hfd:g} | {L} | – | {fmt(cs[0].oh, 3) if cs else '–'} | – | – | – | – | – "
                              f"| {v.result} |")
                    continue
                kc = float(np.median([c["K_cossali"] for c in ran]))
                delta = float(np.median([c["delta"] for c in ran]))
                ks = [c["K"] for c in ran]
                splash = [c["regime"] == "splash" for c in ran]
                res, onset, bracket, note, late = onset_verdict(ks, splash, kc)
                if late:
                    causes.append(self.no_splash_causes(L, liquid, hfd, ran, kc))
                if missing:
                    # A case without an outcome overturns the verdict only if one of its
                    # possible outcomes (splash or not) would; otherwise the verdict stands.
                    unknown = [c["K"] for c in cs if not c.ok]
                    stands = onset_outcomes_agree(ks, splash, unknown, kc, res)
                    if not stands:
                        res = "incomplete"
                    note = (note + "; " if note else "") + "; ".join(missing) + \
                        ("; no outcome of theirs can change the verdict, at K = "
                         f"{', '.join(f'{k:.0f}' for k in sorted(unknown))}" if stands else "")
                measured = f"onset {bracket}" if onset is None else f"onset {onset:.0f} ({pct(onset / kc - 1)})"
                self.add(label, tol, L, Verdict(res, measured, note))
                self.onsets.append((L, liquid, hfd, ran, kc, onset))
                md.append(f"| {liquid} | {hfd:g} | {L} | {delta:.3f} | {fmt(ran[0].oh, 3)} | {listing} | {bracket} | "
                          f"{fmt(onset, 4)} | {kc:.0f} | {pct(onset / kc - 1) if onset else '–'} | {res}"
                          f"{' (' + note + ')' if note else ''} |")
        if causes:
            md += ["", "Where the onset lies above K_c (1 + tol), what the tables say about the cause (computed "
                       "from the cases; no physical input was changed to move the onset):", ""]
            md += causes
        md += ["", "![splash onset](img/campaign_splash_onset.png)", ""]
        self.plot_splash_onset()

    def no_splash_causes(self, L, liquid, hfd, ran, kc):
        """One bullet: the facts of a late onset (no splash, or splash only far above K_c) that
        point at its cause (run length, resolution, the liquid left on the wall), computed
        from the cases."""
        crowns = [c for c in ran if c["H_c_max"] > CROWN_FORMED_H * c["D0"]]
        rising = [c for c in crowns if c["t_star_H_max"] >= c["t_star_end"] - 1e-6]
        above = [c for c in ran if c["K"] >= kc]
        parts = []
        if rising:
            ends = ", ".join(sorted({f"{c['t_star_end']:g}" for c in rising}))
            parts.append(f"run length: the crown was still rising at the last frame (t*_end = {ends}) in "
                         f"{len(rising)} of {len(crowns)} crown cases, so a rim break-up after t*_end is outside "
                         f"the run")
        # The run-length study (§7) repeats level cases with a longer run: a case that did not
        # splash here but splashes there confirms the run length as a cause.
        for c, o in ((c, self.partner(c)) for _, rows in self.studies for c in rows if c.ok and c.wet):
            if o is None or o not in ran or self.group_key(o) != (liquid, hfd):
                continue
            if c["t_star_end"] > o["t_star_end"] and o["regime"] != "splash" and c["regime"] == "splash":
                parts.append(f"confirmed by the run-length study: K = {c['K']:.0f}, a {o['regime']} at t*_end = "
                             f"{o['t_star_end']:g}, splashes when run to t*_end = {c['t_star_end']:g} (first droplet "
                             f"at t* = {self.first_splash_time(c):.2f}): the t*_end = {o['t_star_end']:g} runs put the "
                             f"onset too high from this K on")
        # A secondary droplet of diameter 0.1 D0 spans 0.1 L particle spacings at D/Δx = L.
        parts.append(f"resolution: at D/Δx = {L} a droplet of 0.1 D0 is {0.1 * L:.1f} Δx across "
                     f"(about {math.pi / 6 * (0.1 * L) ** 3:.0f} particles); the finer levels test this")
        fragments = [c for c in above if c["N_deposited"] > 0]
        if fragments:
            parts.append("liquid pieces left on the film or wall apart from the main body (deposited, not splashed): "
                         + ", ".join(f"K = {c['K']:.0f}: {c['N_deposited']:.0f}" for c in fragments))
        parts.append("no gas phase (the air under the rim is not modelled)")
        return f"- {liquid}, h_f/D = {hfd:g}, D/Δx = {L}: " + "; ".join(parts) + "."

    def crown_height(self):
        md = self.md
        md += ["## 7. Wet wall: crown height and its time against U", "",
               "Target (the seed paper; Cossali et al. 2004): H_c,max and t*_Hmax both rise with the impact speed. "
               "Measured: the least-squares slopes of H_c,max/D0 and t*_Hmax against U over the cases with a crown "
               "(at least 3); pass when both are positive. A maximum at the last frame (t*_Hmax = t*_end) is a "
               "lower bound on both and is marked ≥. Raising a value at a U above the cases' mean can only "
               "steepen a least-squares slope, and below the mean only flatten it; so a positive slope stands when "
               "every bound lies above the mean U, a non-positive one when every bound lies below, and any other "
               "verdict is undetermined (the crown was still rising, the case needs a longer run); † marks a maximum reached after the crown-base series jumped "
               "(section 5), i.e. possibly set by splashed liquid that landed on the film rather than by the "
               "crown (outcomes.md counts any main-body liquid above the film at r > D0/2 as crown).", "",
               "| liquid | film h_f/D | D/Δx | U [m/s]: H_c,max/D0 @ t*_Hmax | slope H [s/m] | slope t* [s/m] | result |",
               "| --- | --- | --- | --- | --- | --- | --- |"]
        for L in self.levels:
            groups = self.groups(L)
            if not groups:
                self.add("H_c,max and t*_Hmax rise with U", "both slopes > 0", L,
                         Verdict("not run", "no table" if self.level_missing(L) else "no wet case"))
            for (liquid, hfd), cs in groups.items():
                ran = [c for c in cs if c.ok and c["H_c_max"] > CROWN_FORMED_H * c["D0"]]
                missing = summarise(cs)
                label = f"H_c,max and t*_Hmax rise with U ({liquid}, h_f/D = {hfd:g})"
                cells = ", ".join(f"{c['U']:.3g}: {c['H_c_max'] / c['D0']:.3f} @ "
                                  f"{'≥' if c['t_star_H_max'] >= c['t_star_end'] - 1e-6 else ''}{c['t_star_H_max']:.2f}"
                                  f"{'†' if self.after_crown_window(L, c) else ''}"
                                  for c in ran) or "–"
                if len(ran) < 3:
                    v = Verdict("not run" if not ran and all(c.status == "pending" for c in cs) else
                                "incomplete" if missing else "undetermined",
                                f"{len(ran)} crown case(s)", "; ".join(missing) or self.absent(L, cs) or "fewer than 3 cases with a crown")
                    self.add(label, "both slopes > 0", L, v)
                    md.append(f"| {liquid} | {hfd:g} | {L} | {cells} | – | – | {v.result} |")
                    continue
                u = np.array([c["U"] for c in ran])
                sh = np.polyfit(u, [c["H_c_max"] / c["D0"] for c in ran], 1)[0]
                st = np.polyfit(u, [c["t_star_H_max"] for c in ran], 1)[0]
                res = PASS if sh > 0 and st > 0 else FAIL
                note = "" if res == PASS else ", ".join(
                    s for s, bad in (("H_c,max does not rise", sh <= 0), ("t*_Hmax does not rise", st <= 0)) if bad)
                # A maximum at the last frame is only a lower bound on H_c,max and on t*_Hmax (the
                # crown was still rising). slope_bound() says which way the true slopes can lie:
                # with every bound above the mean U they can only be steeper, so a positive
                # measured slope stands; with every bound below, only flatter, so a non-positive
                # one stands; any other verdict is undetermined.
                censored = [c["t_star_H_max"] >= c["t_star_end"] - 1e-6 for c in ran]
                rel = slope_bound(u, censored)
                if rel:
                    stands = (res == PASS and rel == "≥") or (res == FAIL and rel == "≤")
                    bounded = [c for c, b in zip(ran, censored) if b]
                    ends = ", ".join(sorted({f"{c['t_star_end']:.3g}" for c in bounded}))
                    speeds = ", ".join(f"{c['U']:.3g}" for c in bounded)
                    why = (f"H_c still rising at t*_end = {ends} at U = {speeds} m/s "
                           f"({'above' if rel == '≥' else 'below' if rel == '≤' else 'on both sides of'} the mean "
                           f"U = {u.mean():.3g} m/s): their maxima and times are lower bounds")
                    if stands:
                        note = (note + "; " if note else "") + (
                            f"{why}, which can only make the true slopes {'steeper' if rel == '≥' else 'flatter'}")
                    else:
                        res = "undetermined"
                        way = {"≥": "steeper", "≤": "flatter"}.get(rel, "either way")
                        note = f"{why}, so the true slopes may be {way}; the cases need longer runs"
                if missing:
                    res = "incomplete" if res == PASS else res
                    note = (note + "; " if note else "") + "; ".join(missing)
                self.add(label, "both slopes > 0", L, Verdict(res, f"slopes {sh:.3f}, {st:.3f} s/m", note))
                md.append(f"| {liquid} | {hfd:g} | {L} | {cells} | {sh:.3f} | {st:.3f} | {res}"
                          f"{' (' + note + ')' if note else ''} |")
        md += ["", "![crown height](img/campaign_crown_height.png)", ""]
        self.plot_crown_height()
        self.run_length()

    def partner(self, c):
        """The level case that a study case repeats with another t*_end (same liquid, U, h_f,
        resolution and angle), or None."""
        L = c.level
        for o in self.by_level.get(L, []):
            if o.ok and o["liquid"] == c["liquid"] and abs(o["U"] - c["U"]) < 1e-9 and \
                    abs(o["h_f"] - c["h_f"]) < 1e-12 and abs(o["theta_deg"] - c["theta_deg"]) < 1e-9 and \
                    abs(o["t_star_end"] - c["t_star_end"]) > 1e-9:
                return o
        return None

    @staticmethod
    def first_splash_time(c):
        """t* of the first frame that counted a secondary droplet (NaN when none did)."""
        t, n = c.series.get("t_star"), c.series.get("N_s_counted")
        if t is None or n is None:
            return math.nan
        hit = np.nonzero(np.nan_to_num(n) > 0)[0]
        return float(t[hit[0]]) if hit.size else math.nan

    @staticmethod
    def crown_gap(a, b):
        """Largest |H_c(a) − H_c(b)|/D0 over the frames both runs have (the same t*), and that t* range."""
        ta, ha, tb, hb = (x.series.get(k) for x in (a, b) for k in ("t_star", "H_c"))
        if ta is None or tb is None or ha is None or hb is None:
            return math.nan, math.nan
        end = min(np.nanmax(ta), np.nanmax(tb))
        grid = ta[(ta >= 0) & (ta <= end + 1e-9)]
        ia = np.interp(grid, ta, np.nan_to_num(ha))
        ib = np.interp(grid, tb, np.nan_to_num(hb))
        return float(np.max(np.abs(ia - ib)) / a["D0"]) if grid.size else math.nan, end

    def run_length(self):
        """§7's crowns peak at the last frame of a t*_end = 3 run: the same case run longer says
        whether the crown peaks, and whether its rim breaks up, after the shorter run ended."""
        md = self.md
        pairs = [(c, self.partner(c)) for _, rows in self.studies for c in rows if c.ok and c.wet]
        pairs = [(c, o) for c, o in pairs if o is not None]
        md += ["### Run length: a level case and the same case run to another t*_end", ""]
        if not pairs:
            md += ["No run-length study has run (bench/validation/campaign/runlength_res24.json; "
                   "`build/release/apps/sph-batch bench/validation/campaign/runlength_res24.json -o "
                   "bench/validation/campaign/results/runlength_res24 --threads 2`).", ""]
            return
        md += ["A wet case of a level table and the same case in a run-length study with another t*_end (the "
               "study's batch file: the same inputs but "
               "t*_end, so the lateral domain grows with the Yarin–Weiss radius at t*_end). Columns: the crown's "
               "maximum and its time; the first frame that counted a secondary droplet; the droplets left at the end; "
               "the splashed mass; the largest difference of H_c/D0 between the two runs over the frames both have "
               "(same physics, different domain width: it should be small).", "",
               "| case | D/Δx | K | t*_end | regime | H_c,max/D0 @ t*_Hmax | first droplet at t* | N_s at end (counted) "
               "| splashed mass | max ΔH_c/D0 to t* = shorter end |",
               "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for c, o in pairs:
            gap, end = self.crown_gap(c, o)
            for x in sorted((o, c), key=lambda y: y["t_star_end"]):
                ts = self.first_splash_time(x)
                peak = "≥" if x["t_star_H_max"] >= x["t_star_end"] - 1e-6 else ""
                md.append(f"| {x.name} | {x.level} | {x['K']:.0f} | {x['t_star_end']:g} | {x['regime']} | "
                          f"{x['H_c_max'] / x['D0']:.3f} @ {peak}{x['t_star_H_max']:.2f} | "
                          f"{'–' if math.isnan(ts) else f'{ts:.2f}'} | {x['N_s']:.0f} ({x['N_s_counted']:.0f}) | "
                          f"{x['splashed_mass_fraction'] * 100:.1f} % | "
                          f"{'' if x is o else f'{gap:.3f} (t* ≤ {end:g})'} |")
        md.append("")
        for c, o in pairs:
            short, long_ = sorted((o, c), key=lambda y: y["t_star_end"])
            peaked = long_["t_star_H_max"] < long_["t_star_end"] - 1e-6
            ts = self.first_splash_time(long_)
            late = math.isfinite(ts) and ts > short["t_star_end"] + 1e-9
            md.append(f"- **{long_.name} (K = {long_['K']:.0f}, D/Δx = {long_.level})**: "
                      + (f"the crown peaks at t* = {long_['t_star_H_max']:.2f}, H_c,max/D0 = "
                         f"{long_['H_c_max'] / long_['D0']:.3f} (the t*_end = {short['t_star_end']:g} run read "
                         f"≥ {short['H_c_max'] / short['D0']:.3f})" if peaked else
                         f"the crown is still rising at t*_end = {long_['t_star_end']:g} "
                         f"(H_c/D0 = {long_['H_c_max'] / long_['D0']:.3f})")
                      + "; " + (f"a secondary droplet first detaches at t* = {ts:.2f}, after the shorter run "
                                f"ended: at this K the t*_end = {short['t_star_end']:g} runs miss a late splash"
                                if late else
                                f"the first secondary droplet is counted at t* = {ts:.2f}, inside the shorter run"
                                if math.isfinite(ts) else
                                f"no secondary droplet detaches up to t* = {long_['t_star_end']:g}"
                                + (f" (K below Cossali's K_c = {long_['K_cossali']:.0f}: none expected)"
                                   if long_["K"] <= long_["K_cossali"] else
                                   f", but the crown is still rising there, so a later break-up is not ruled out (K "
                                   f"{pct(long_['K'] / long_['K_cossali'] - 1)} from Cossali's K_c = "
                                   f"{long_['K_cossali']:.0f})" if not peaked else
                                   f": run length does not explain this case's missing splash (K "
                                   f"{pct(long_['K'] / long_['K_cossali'] - 1)} from Cossali's K_c = "
                                   f"{long_['K_cossali']:.0f})"))
                      + ".")
        md += self.study_onsets(pairs)
        md += ["", "![run length](img/campaign_run_length.png)", ""]
        self.plot_run_length(pairs)

    def study_onsets(self, pairs):
        """The splash onset the longer runs bracket, per level, liquid, film and run length (as §6
        brackets it: the highest K without splash below the lowest K from which all splash)."""
        groups = {}
        for c, o in pairs:  # grouped as the level case is (a study case may set its film in the base)
            groups.setdefault((c.level, *self.group_key(o), c["t_star_end"]), []).append(c)
        lines = []
        for (L, liquid, hfd, t_end), cs in sorted(groups.items()):
            cs = sorted(cs, key=lambda c: c["K"])
            splash = [c["regime"] == "splash" for c in cs]
            first = next((i for i in range(len(cs)) if all(splash[i:])), None)
            kc = float(np.median([c["K_cossali"] for c in cs]))
            head = f"- Onset in the runs to t*_end = {t_end:g} ({liquid}, h_f/D = {hfd:g}, D/Δx = {L}): "
            if first is None:
                lines.append(head + f"no splash up to K = {cs[-1]['K']:.0f}.")
            elif first == 0:
                lines.append(head + f"every case splashes, from K = {cs[0]['K']:.0f}.")
            else:
                lo, hi = cs[first - 1]["K"], cs[first]["K"]
                onset = math.sqrt(lo * hi)
                res, _, note = within_rel(onset, kc, COSSALI_TOL)
                lines.append(head + f"between K = {lo:.0f} and {hi:.0f}, onset {onset:.0f} = {pct(onset / kc - 1)} of "
                             f"Cossali's K_c = {kc:.0f} ({res} against ±{100 * COSSALI_TOL:.0f} %"
                             f"{'; ' + note if note else ''}; not a level result, shown beside §6).")
        return lines

    def plot_run_length(self, pairs):
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
        for c, o in pairs:
            # The shorter run dashed, wide and on top: where the runs agree it would hide under the longer one.
            for x, style in zip(sorted((o, c), key=lambda y: y["t_star_end"]),
                                (dict(ls="--", lw=2.5, zorder=3), dict(ls="-", lw=1.2, zorder=2))):
                lab = f"{x.name}, D/Δx={x.level}, t*_end={x['t_star_end']:g}"
                t = x.series.get("t_star")
                if t is None:
                    continue
                a1.plot(t, x.series["H_c"] / x["D0"], label=lab, **style)
                a2.plot(t, x.series["N_s_counted"], label=lab, **style)
        self.save_two_panels(fig, (a1, a2), "t*", ("H_c / D0", "secondary droplets counted"),
                             "campaign_run_length.png")

    def after_crown_window(self, L, c):
        """H_c,max came after the crown-base series fell or jumped (section 5's fit window ended)."""
        fit = self.yw.get((L, c.name))
        cut = fit[1]["cut"] if fit else None
        return cut is not None and c["t_star_H_max"] >= cut[0] - 1e-9

    def secondary(self):
        md = self.md
        md += ["## 8. Secondary droplets against K", "",
               "Target (validation.md §4): the number of secondary droplets grows steeply with K above the "
               "threshold; Okawa et al. (2006) report N ∝ K^1.8 (coefficient unchecked, so only the sign is judged). "
               "N is `N_s_counted` (distinct droplets over the run, each counted once). Measured: the log–log slope "
               "of N against K over the cases above K_c with N > 0 (at least 3); pass when it is positive.", "",
               "| liquid | film h_f/D | D/Δx | K: N_s | slope above K_c | Okawa | result |",
               "| --- | --- | --- | --- | --- | --- | --- |"]
        for L in self.levels:
            groups = self.groups(L)
            if not groups:
                self.add("secondary droplets grow with K above K_c", "log-log slope > 0", L,
                         Verdict("not run", "no table" if self.level_missing(L) else "no wet case"))
            for (liquid, hfd), cs in groups.items():
                ran = sorted([c for c in cs if c.ok], key=lambda c: c["K"])
                missing = summarise(cs)
                label = f"secondary droplets grow with K above K_c ({liquid}, h_f/D = {hfd:g})"
                cells = ", ".join(f"{c['K']:.0f}: {c['N_s_counted']:.0f}" for c in ran) or "–"
                above = [c for c in ran if c["K"] > c["K_cossali"] and c["N_s_counted"] > 0]
                fit = loglog_slope([c["K"] for c in above], [c["N_s_counted"] for c in above])
                # A case without an outcome can enter the slope only if its K (an input) lies above
                # K_c; those at or below it cannot change the verdict, whatever they give.
                could_enter = [c for c in cs if not c.ok and not c["K"] <= c["K_cossali"]]
                held = "; ".join(missing) + ("; all at K <= K_c, so none can enter the slope"
                                             if missing and not could_enter else "")
                if fit is None:
                    v = Verdict("not run" if not ran and all(c.status == "pending" for c in cs) else
                                "incomplete" if could_enter else "undetermined",
                                f"{len(above)} splashing case(s) above K_c",
                                "; ".join(missing) if could_enter else
                                "; ".join(x for x in (held, self.absent(L, cs), "fewer than 3 splashing cases above K_c")
                                          if x))
                    self.add(label, "log-log slope > 0", L, v)
                    md.append(f"| {liquid} | {hfd:g} | {L} | {cells} | – | {OKAWA_EXPONENT} | {v.result} |")
                    continue
                res = PASS if fit[0] > 0 else FAIL
                note = "" if res == PASS else "N does not grow with K"
                if missing:
                    res = "incomplete" if could_enter else res
                    note = (note + "; " if note else "") + held
                self.add(label, "log-log slope > 0", L, Verdict(res, f"slope {fit[0]:.2f}", note))
                md.append(f"| {liquid} | {hfd:g} | {L} | {cells} | {fit[0]:.2f} | {OKAWA_EXPONENT} | {res}"
                          f"{' (' + note + ')' if note else ''} |")
        md += ["", "![secondary droplets](img/campaign_secondary.png)", ""]
        self.plot_secondary()

    # -- plots --------------------------------------------------------------------------------
    def save(self, fig, name):
        (self.out / "img").mkdir(parents=True, exist_ok=True)
        fig.savefig(self.out / "img" / name, dpi=110)
        plt.close(fig)

    def save_two_panels(self, fig, axes, xlabel, ylabels, name):
        """Labels, grid and the legend (left panel) of a two-panel figure, then save()."""
        for a, ylabel in zip(axes, ylabels):
            a.set_xlabel(xlabel)
            a.set_ylabel(ylabel)
            a.grid(alpha=0.3)
        legend(axes[0], fontsize=6)
        fig.tight_layout()
        self.save(fig, name)

    @staticmethod
    def empty(ax, text="no data yet"):
        ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color="0.5")

    def level_axes(self, title, **kw):
        n = len(self.levels)
        fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.8), squeeze=False, **kw)
        fig.suptitle(title, fontsize=10)
        return fig, axes[0]

    def plot_beta_max(self):
        fig, axes = self.level_axes("β_max vs We (dry wall, θ = 90°): SPH against the correlations", sharey=True)
        liquids = {"water": (998, 1.0e-3, 0.0728, 2.0e-3), "glycerol-85": (1220, 0.109, 0.066, 2.45e-3)}
        for ax, L in zip(axes, self.levels):
            for liq, (rho, mu, sig, d) in liquids.items():
                u = np.linspace(0.5, 5, 200)
                we, re = rho * u ** 2 * d / sig, rho * u * d / mu
                ls = "-" if liq == "water" else "--"
                la = np.array([laan(a, b) for a, b in zip(we, re)])
                ax.plot(we, la, "k" + ls, lw=1.2, label=f"Laan ({liq})")
                if liq == "water":
                    ax.fill_between(we, 0.9 * la, 1.1 * la, color="0.85", label="Laan ±10 %")
                ax.plot(we, [roisman(a, b) for a, b in zip(we, re)], ls, color="tab:blue", lw=0.9,
                        label=f"Roisman ({liq})")
                ax.plot(we, [pasandideh(a, b, 90) for a, b in zip(we, re)], ls, color="tab:green", lw=0.9,
                        label=f"Pasandideh-Fard ({liq})")
            pts = [c for c in self.dry(L, theta90=True) if c.ok]
            for liq, mk in (("water", "o"), ("glycerol-85", "s")):
                p = [c for c in pts if c["liquid"] == liq]
                if p:
                    ax.plot([c["We"] for c in p], [c["beta_max"] for c in p], mk, color="tab:red", ms=6,
                            mfc="none" if liq != "water" else "tab:red", label=f"SPH {liq}")
            if not pts:
                self.empty(ax)
            ax.set_xscale("log")
            ax.set_xlim(10, 1000)
            ax.set_title(f"D/Δx = {L}", fontsize=9)
            ax.set_xlabel("We")
            ax.grid(alpha=0.3)
        axes[0].set_ylabel("β_max")
        legend(axes[0], fontsize=6, loc="upper left")
        fig.tight_layout()
        self.save(fig, "campaign_beta_max.png")

    def plot_beta_t(self):
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
        styles = {L: s for L, s in zip(sorted(self.levels), ["-", "--", ":", "-."] * 3)}
        any_ = False
        cmap = plt.get_cmap("viridis")
        dry = [c for c in self.cases if not c.wet and c.ok and abs(c["theta_deg"] - 90) < 1e-6 and "beta" in c.series]
        us = sorted({(c["liquid"], c["U"]) for c in dry})
        for c in dry:
            i = us.index((c["liquid"], c["U"]))
            col = cmap(i / max(1, len(us) - 1))
            t, b = c.series["t_star"], c.series["beta"]
            lab = f"{c['liquid']} U={c['U']:g}, {c.level}"
            a1.plot(t, b, styles[c.level], color=col, lw=1, label=lab)
            k = (t > 0) & (b > 0)
            a2.loglog(t[k], b[k], styles[c.level], color=col, lw=1)
            any_ = True
        tt = np.linspace(0.02, 1, 50)
        a2.loglog(tt, 2 * np.sqrt(tt), "k-", lw=0.8, label="2 t*^½ (slope ½)")
        a2.axvspan(*RIOBOO_WINDOW, color="0.9")
        if not any_:
            self.empty(a1)
        a1.set_xlabel("t*")
        a1.set_ylabel("β")
        a1.set_title("β(t*), dry wall θ = 90° (line style: D/Δx)", fontsize=9)
        a2.set_xlabel("t*")
        a2.set_title(f"early spreading; shaded: fit window {RIOBOO_WINDOW}", fontsize=9)
        a2.set_xlim(0.02, 3)
        a2.set_ylim(0.2, 6)
        legend(a1, fontsize=5, ncol=2)
        legend(a2, fontsize=7)
        for a in (a1, a2):
            a.grid(alpha=0.3, which="both")
        fig.tight_layout()
        self.save(fig, "campaign_beta_t.png")

    def plot_theta(self):
        fig, ax = plt.subplots(figsize=(5.5, 4))
        th = np.linspace(20, 160, 100)
        # Pasandideh-Fard at the water U = 2 m/s groups (nominal D).
        rho, mu, sig, d, u = 998, 1.0e-3, 0.0728, 2.0e-3, 2.0
        we, re = rho * u * u * d / sig, rho * u * d / mu
        ax.plot(th, [pasandideh(we, re, x) for x in th], "g-", label="Pasandideh-Fard (water, 2 m/s)")
        ax.axvspan(40, 135, color="0.93", label="3-D wetting calibration")
        any_ = False
        for L, mk in zip(sorted(self.levels), "os^dv"):
            cs = [c for c in self.dry(L) if c.ok and c["liquid"] == "water" and abs(c["U"] - 2) < 0.1]
            cs.sort(key=lambda c: c["theta_deg"])
            if cs:
                ax.plot([c["theta_deg"] for c in cs], [c["beta_max"] for c in cs], mk + "-", label=f"SPH D/Δx = {L}")
                any_ = True
        if not any_:
            self.empty(ax)
        ax.set_xlabel("θ [°]")
        ax.set_ylabel("β_max")
        legend(ax, fontsize=7)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        self.save(fig, "campaign_theta.png")

    def plot_convergence(self):
        fig, ax = plt.subplots(figsize=(5.5, 4))
        names = sorted({c.name for c in self.cases if not c.wet and c.ok})
        for n in names:
            pts = sorted((c.level, c["beta_max"] / c["beta_laan"]) for c in self.cases
                         if c.name == n and c.ok and math.isfinite(c["beta_laan"]))
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", ms=4, label=n)
        if not names:
            self.empty(ax)
        ax.axhspan(1 - BETA_LAAN_TOL, 1 + BETA_LAAN_TOL, color="0.9")
        ax.axhline(1, color="k", lw=0.8)
        ax.set_xticks(sorted(self.levels))
        ax.set_xlabel("D/Δx")
        ax.set_ylabel("β_max / β_Laan")
        legend(ax, fontsize=6)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        self.save(fig, "campaign_convergence.png")

    def plot_crown_radius(self):
        fig, axes = self.level_axes("crown base radius (R = D_base/2) against Yarin–Weiss", sharey=True)
        for ax, L in zip(axes, self.levels):
            fits = [(c, f) for (l2, _), (c, f) in self.yw.items() if l2 == L]
            for c, f in fits:
                line, = ax.loglog(f["t"] - f["t0_half"], f["r"], "o", ms=3, label=f"{c.name}")
                x = np.linspace(0.05, max(4.0, float(f["t"][-1] - f["t0_half"])), 20)
                ax.loglog(x, yarin_weiss(c["delta"]) * np.sqrt(x), "-", color=line.get_color(), lw=0.6)
            if not fits:
                self.empty(ax)
            ax.set_title(f"D/Δx = {L} (lines: YW at the run's δ)", fontsize=8)
            ax.set_xlabel("t* − t0*")
            ax.grid(alpha=0.3, which="both")
            if fits:
                legend(ax, fontsize=5)
        axes[0].set_ylabel("R/D0")
        fig.tight_layout()
        self.save(fig, "campaign_crown_radius.png")

    def plot_splash_onset(self):
        fig, axes = self.level_axes("regime against K (filled: splash); band: K_c ± 15 %")
        for ax, L in zip(axes, self.levels):
            rows = [o for o in self.onsets if o[0] == L]
            for j, (_, liquid, hfd, ran, kc, onset) in enumerate(rows):
                ks = [c["K"] for c in ran]
                sp = [c["regime"] == "splash" for c in ran]
                ax.scatter([k for k, s in zip(ks, sp) if s], [j] * sum(sp), c="tab:red", s=20)
                ax.scatter([k for k, s in zip(ks, sp) if not s], [j] * (len(sp) - sum(sp)), facecolors="none",
                           edgecolors="tab:blue", s=20)
                ax.plot([kc * (1 - COSSALI_TOL), kc * (1 + COSSALI_TOL)], [j, j], "-", color="0.6", lw=6, alpha=0.5)
                ax.plot([kc], [j], "k|", ms=12)
                if onset:
                    ax.plot([onset], [j], "kx")
            if not rows:
                self.empty(ax)
            ax.set_yticks(range(len(rows)))
            ax.set_yticklabels([f"{o[1]}\nh_f/D={o[2]:g}" for o in rows], fontsize=6)
            ax.set_ylim(-0.7, max(len(rows), 1) - 0.3)
            ax.set_xscale("log")
            ax.set_xlabel("K = We Oh^−0.4")
            ax.set_title(f"D/Δx = {L}", fontsize=9)
            ax.grid(alpha=0.3, axis="x")
        fig.tight_layout()
        self.save(fig, "campaign_splash_onset.png")

    def plot_crown_height(self):
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
        any_ = False
        for L, ls in zip(sorted(self.levels), ["-", "--", ":"] * 3):
            for (liquid, hfd), cs in self.groups(L).items():
                ran = [c for c in cs if c.ok and c["H_c_max"] > CROWN_FORMED_H * c["D0"]]
                if not ran:
                    continue
                any_ = True
                lab = f"{liquid} h_f/D={hfd:g}, D/Δx={L}"
                a1.plot([c["U"] for c in ran], [c["H_c_max"] / c["D0"] for c in ran], "o" + ls, ms=4, label=lab)
                a2.plot([c["U"] for c in ran], [c["t_star_H_max"] for c in ran], "o" + ls, ms=4, label=lab)
        if not any_:
            self.empty(a1)
            self.empty(a2)
        self.save_two_panels(fig, (a1, a2), "U [m/s]", ("H_c,max / D0", "t*_Hmax"), "campaign_crown_height.png")

    def plot_secondary(self):
        fig, ax = plt.subplots(figsize=(5.5, 4))
        any_ = False
        kcs = set()
        for L, mk in zip(sorted(self.levels), "os^dv"):
            for (liquid, hfd), cs in self.groups(L).items():
                ran = [c for c in cs if c.ok]
                if not ran:
                    continue
                any_ = True
                kcs |= {round(c["K_cossali"]) for c in ran}
                ax.plot([c["K"] for c in ran], [max(c["N_s_counted"], 0.5) for c in ran], mk, ms=5,
                        label=f"{liquid} h_f/D={hfd:g}, D/Δx={L}")
        for kc in sorted(kcs):
            ax.axvline(kc, color="0.6", lw=0.8)
        k = np.linspace(1000, 20000, 20)
        if any_:
            ax.plot(k, 1.0 * (k / 2500) ** OKAWA_EXPONENT, "k--", lw=0.8, label="∝ K^1.8 (Okawa; shape only)")
        else:
            self.empty(ax)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("K = We Oh^−0.4 (vertical lines: K_c)")
        ax.set_ylabel("N_s counted (0 drawn at 0.5)")
        legend(ax, fontsize=6)
        ax.grid(alpha=0.3, which="both")
        fig.tight_layout()
        self.save(fig, "campaign_secondary.png")

    # -- the page -----------------------------------------------------------------------------
    def status_table(self):
        md = ["## The campaign's cases", "",
              "| D/Δx | table | cases | ok | not run | failed |", "| --- | --- | --- | --- | --- | --- |"]
        for L in self.levels:
            cs = self.by_level[L]
            # the table the level's rows came from (each case keeps its folder)
            folder = ", ".join(sorted({shown(pathlib.Path(c.folder)) for c in cs})) or "–"
            md.append(f"| {L} | {folder if cs else 'not run'} | {len(cs)} | {sum(c.ok for c in cs)} | "
                      f"{sum(c.status == 'pending' for c in cs)} | {sum(c.status not in ('ok', 'pending') for c in cs)} |")
        failed = [c for c in self.cases if c.status not in ("ok", "pending")]
        if failed:
            md += ["", "Failed cases (recorded by sph-batch with the solver's message; one line per level and message):", ""]
            for L in self.levels:
                md += [f"- D/Δx = {L}, {named(names)}: {state}" for state, names in grouped_failures(self.by_level[L])]
        return md + [""]

    def ordered_targets(self):
        """Targets grouped by kind (first appearance), then by level, then by name."""
        family = lambda t: t.split(" (")[0]  # noqa: E731
        first = {}
        for i, (t, *_) in enumerate(self.targets):
            first.setdefault(family(t), i)
        order = {str(L): i for i, L in enumerate(self.levels)}
        return sorted(self.targets, key=lambda r: (first[family(r[0])], order.get(str(r[2]), 99), r[0]))

    def glance_table(self):
        """One row per target, one column per level: the result only (the targets table below has
        the numbers). A user sees at once which targets pass where, and which levels have not run."""
        rows = {}
        for target, tol, L, v in self.ordered_targets():
            if target.startswith("case accepted by the solver"):
                continue  # refusals are per case, listed in the targets table
            rows.setdefault((target, tol), {})[str(L)] = v.result.split(" (")[0]
        cols = [str(L) for L in self.levels]
        cols += sorted({L for cells in rows.values() for L in cells if L not in cols})  # pairs such as 40/48
        md = ["## At a glance", "",
              "Each target's result per resolution D/Δx (\"–\": the target has no row at that level). Numbers, "
              "tolerances and notes: the targets table below.", "",
              "| target | tolerance | " + " | ".join(f"D/Δx = {c}" for c in cols) + " |",
              "| --- | --- | " + " | ".join("---" for _ in cols) + " |"]
        for (target, tol), cells in rows.items():
            md.append(f"| {target} | {tol} | " + " | ".join(
                ("**pass**" if cells[c] == PASS else cells[c]) if c in cells else "–" for c in cols) + " |")
        passes = sum(v.result == PASS for *_, v in self.targets)
        md += ["", f"{passes} of {len(self.targets)} target rows pass.", ""]
        return md

    def summary_table(self):
        md = ["## Targets", "",
              "Every result below is computed by this script from the tables (a level or case that has not run "
              "reads \"not run\", a failed case \"failed\", a target with cases still missing \"incomplete\"; none "
              "of those is a pass). A case the solver refuses (status `invalid`: inputs outside its calibration, "
              "e.g. a contact angle outside the 3-D wetting calibration of the binary that ran it) is a failed row of its own "
              "at the end of the table and is left out of the aggregate targets it would belong to. Details and per-case numbers are in the sections that follow.", "",
              "<!-- CAMPAIGN-TARGETS -->",
              "| target | tolerance | D/Δx | measured | result | note |", "| --- | --- | --- | --- | --- | --- |"]
        for target, tol, L, v in self.ordered_targets():
            md.append(f"| {target} | {tol} | {L} | {v.measured} | {v.result} | {v.note.replace('|', '/')} |")
        md.append("<!-- /CAMPAIGN-TARGETS -->")
        counts = {}
        for *_, v in self.targets:
            kind = v.result.split(" (")[0].split(":")[0]
            counts[kind] = counts.get(kind, 0) + 1
        md += ["", "Tally: " + ", ".join(f"{k} {n}" for k, n in sorted(counts.items())), ""]
        return md

    def refused_rows(self):
        """One row per level and refusal message (a series refused by one rule is one row)."""
        for L in self.levels:
            refused = [c for c in self.by_level[L] if c.refused]
            for state, names in grouped_failures(refused):
                subject = names[0] if len(names) == 1 else f"{names[0]} and {len(names) - 1} more"
                self.add(f"case accepted by the solver: {subject}", "–", L,
                         Verdict(state, "refused" if len(names) == 1 else "refused: " + ", ".join(names)))

    def write(self):
        self.beta_max()
        self.early_time()
        self.theta_trend()
        self.convergence()
        self.crown_radius()
        self.splash_onset()
        self.crown_height()
        self.secondary()
        self.refused_rows()
        # §5: the impact model fitted on the campaign (campaign_model.py).
        self.md += campaign_model.ModelSection(
            self, self.impact_bin, self.models, Verdict, ROOT,
            dict(laan=laan, cossali=cossali, beta_tol=BETA_LAAN_TOL, beta_we_range=BETA_WE_RANGE,
                 cossali_tol=COSSALI_TOL)).write()
        commits = records_made_by(self.cases, self.meta_commits)
        versions = ", ".join(sorted(x for x in self.meta.get("version", []) if x)) or "–"
        formats = ", ".join(sorted(str(x) for x in self.meta.get("format", []) if x)) or "–"
        head = ["# Validation campaign: drop impacts against the literature", "",
                "<!-- Generated by bench/validation/campaign_report.py from the sph-batch tables; do not edit by "
                "hand. -->", "",
                "3-D drop impacts on dry and wetted walls (quarter domains between mirror planes, "
                "`\"symmetry\": \"mirror\"`) at D/Δx = " + ", ".join(map(str, self.levels)) +
                ", compared with the targets of `shared/physics/validation.md` §3–4. Batch files: "
                "`bench/validation/campaign/campaign_res*.json`. Regenerate (resumes; a killed run restarts where it "
                "stopped):", "",
                "```sh",
                "cmake --build build/release --target sph-batch impact-fit impact-eval",
                "bench/validation/run_campaign.sh --level all --threads 1 --ranks 2   # or --level 16 first; "
                "--stop-after N runs a level in pieces",
                "bench/validation/run_campaign.sh --report-only   # the page, its plots and the fitted model only",
                "# which runs:",
                "/usr/bin/python3 bench/validation/campaign_report.py bench/validation/campaign/results/res{16,24,32,40,48} \\",
                "    -o docs/ --levels 16,24,32,40,48 --studies bench/validation/campaign/results/runlength_res24 \\",
                "    --sensitivity bench/validation/campaign/results/sensitivity_res24 bench/validation/campaign/results/sensitivity_res32 \\",
                "    --impact-bin build/release/libimpactmodel --models data/models",
                "```", "",
                f"Tables read: {', '.join(shown(f) + ('' if p else ' (missing)') for f, p, _ in self.folders)}. "
                f"Solver version {versions}; {commits}; outcome format {formats}. The verdicts below are "
                "also in [data/campaign_targets.csv](data/campaign_targets.csv). Outcome format 1.0 measured the 3-D "
                "contact diameter as the 99th percentile of r, which on these coarse impacts read lattice spokes and "
                "the debris of the torn lamella (β_max scattered by ±20 % with the wall ratio); 1.1 measures the "
                "wetted front (docs/outcome_definitions.md). Formats up to 1.1 counted every body apart from the "
                "main one as a secondary droplet, liquid left on the wall included (the rims of torn lamellae; on "
                "a wet wall the drop's puddle in a crater whose film had parted, 46 % of the drop at rest); 1.2 "
                "counts those as deposited, not splashed. sph-batch reruns the cases of an older table.", "",
                "Caveats stated once: the solver has no gas phase, so gas-driven splashing on a dry wall (Xu, Zhang "
                "& Nagel 2005; Riboux & Gordillo 2014) cannot appear and is not tuned for; no physical input is "
                "tuned per case; a film is whole particle layers, so δ differs a little from the nominal 0.1/0.2 and "
                "between resolutions (each comparison uses the run's δ); Pasandideh-Fard's advancing angle is taken "
                "as the static angle the wetting calibration sets.", ""]
        page = head + self.status_table() + self.glance_table() + self.summary_table() + self.md
        self.out.mkdir(parents=True, exist_ok=True)
        (self.out / "validation_campaign.md").write_text("\n".join(page) + "\n")
        (self.out / "data").mkdir(parents=True, exist_ok=True)
        with (self.out / "data" / "campaign_targets.csv").open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["target", "tolerance", "resolution", "measured", "result", "note"])
            for target, tol, L, v in self.ordered_targets():
                w.writerow([target, tol, L, v.measured, v.result, v.note])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("tables", nargs="+", help="sph-batch output folders (outcomes.json or outcomes.csv)")
    ap.add_argument("-o", "--output", default="docs", help="output folder (markdown; img/ and data/ inside)")
    ap.add_argument("--levels", default=",".join(map(str, LEVELS_DEFAULT)),
                    help="resolutions D/dx the campaign has (a level without a table reads 'not run')")
    ap.add_argument("--impact-bin", default=str(ROOT / "build" / "release" / "libimpactmodel"),
                    help="folder with impact-fit and impact-eval (default: build/release/libimpactmodel)")
    ap.add_argument("--studies", nargs="*", default=[],
                    help="sph-batch folders of studies that repeat level cases with one input changed "
                         "(results/runlength_res24); reported in their own subsection, not in the targets")
    ap.add_argument("--models", default=None,
                    help="where the fitted model goes (default OUT/models; run_campaign.sh: data/models)")
    ap.add_argument("--sensitivity", nargs="*", default=[],
                    help="sph-batch folders of studies that rerun a level case with inputs changed "
                         "(results/sensitivity_res24); shown in §5, not in the targets")
    a = ap.parse_args()
    levels = [int(x) for x in a.levels.split(",") if x]
    Report(a.tables, levels, a.output, a.impact_bin, a.models, a.studies, a.sensitivity).write()
    print(f"campaign_report: wrote {pathlib.Path(a.output) / 'validation_campaign.md'}")


if __name__ == "__main__":
    main()
