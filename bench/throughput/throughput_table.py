#!/usr/bin/env python3
"""Writes the throughput table of docs/performance.md (between the THROUGHPUT markers) from a
Google Benchmark JSON file produced by sph_throughput_bench."""
import json
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOC = ROOT / "docs/performance.md"


def main(path):
    data = json.load(open(path))
    ctx = data["context"]
    # The fastest of the repetitions (this machine is a shared VM whose timings swing by up to
    # 2x between runs; the fastest run is the least disturbed estimate of the code's cost),
    # with the median beside it.
    runs = {}
    for b in data["benchmarks"]:
        if b.get("run_type", "iteration") == "iteration":
            runs.setdefault(b["run_name"], []).append(b)
    rows, medians = [], {}
    for name, reps_ in runs.items():
        reps_.sort(key=lambda b: b["real_time"])
        rows.append(reps_[0])
        medians[name] = reps_[len(reps_) // 2]["real_time"]
    reps = max((len(r) for r in runs.values()), default=0)
    lines = [f"Machine: {ctx.get('host_name', '?')}, {ctx['num_cpus']} CPUs at {ctx['mhz_per_cpu']} MHz, "
             f"solver built Release, date {ctx['date']}; each row is the fastest of {reps} repetitions "
             f"(median in brackets).", "",
             "| fluid particles | wall particles | threads | ms / step | fluid particle-steps/s | per core | "
             "all particle-steps/s per core | candidates / particle | list rebuilds / step |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    per_core_1t = {}
    all_1t = {}
    median_1t = {}  # fluid particle-steps/s per core of the median repetition, 1 thread
    for b in rows:
        fluid = int(b["fluid"])
        threads = int(b["threads"])
        ms = b["real_time"] if b["time_unit"] == "ms" else b["real_time"] / 1e6
        everything = (fluid + int(b["walls"])) / (ms / 1000) / threads
        if threads == 1:
            per_core_1t[fluid] = b["per_core"]
            all_1t[fluid] = everything
            median_1t[fluid] = b["per_core"] * b["real_time"] / medians[b["run_name"]]
        lines.append(f"| {fluid:,} | {int(b['walls']):,} | {threads} | {ms:.1f} ({medians[b['run_name']]:.1f}) | "
                     f"{b['fluid_particle_steps_per_s']:.3g} | "
                     f"{b['per_core']:.3g} | {everything:.3g} | {b['candidates_per_particle']:.1f} | "
                     f"{b['rebuilds_per_step']:.2f} |")
    if per_core_1t:
        lo, hi = min(per_core_1t.values()), max(per_core_1t.values())
        alo, ahi = min(all_1t.values()), max(all_1t.values())
        lines += ["", f"At 1 thread the throughput per fluid particle varies by {100 * (hi / lo - 1):.0f} % and per "
                      f"particle (fluid + wall) by {100 * (ahi / alo - 1):.0f} % between {min(per_core_1t):,} and "
                      f"{max(per_core_1t):,} fluid particles (target: cost flat within 25 %); by the median "
                      f"repetitions, per fluid particle by "
                      f"{100 * (max(median_1t.values()) / min(median_1t.values()) - 1):.0f} %."]
    doc = DOC.read_text()
    doc = re.sub(r"<!-- THROUGHPUT -->.*<!-- /THROUGHPUT -->",
                 "<!-- THROUGHPUT -->\n" + "\n".join(lines) + "\n<!-- /THROUGHPUT -->", doc, flags=re.S)
    DOC.write_text(doc)
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1])
