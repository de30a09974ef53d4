#!/usr/bin/env python3
"""Writes the wet-wall impact table of docs/performance.md (between the IMPACT markers) from
the JSON records of sph_impact_bench (bench/run_impact_bench.sh): per (resolution, threads)
the fastest repetition by wall time, with the median beside it, and the wall time to t* = 5
projected from it (issue 6's target: under 30 minutes on 2 cores for about 1M particles)."""
import argparse
import pathlib
import sys
import statistics

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
from bench_tables import grouped_records, write_block  # noqa: E402

TARGET_S = 30 * 60


def hours(s):
    return f"{s / 3600:.1f} h" if s >= 3600 else f"{s / 60:.0f} min"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("records", nargs="+")
    args = ap.parse_args()
    groups = grouped_records(args.records, lambda r: (r["resolution"], r["threads"]))
    first = next(iter(groups.values()))[0]
    reps = max(len(g) for g in groups.values())
    lines = [f"Solver {first['version']} commit {first['git_commit']}, built Release, pair-batch kernels "
             f"`{first['simd']}`; water D = 2 mm at U = {first['speed_m_per_s']:g} m/s over a "
             f"{first['film_thickness_m'] * 1e3:g} mm film (δ ≈ 0.2), θ = 90°, pair force H = 5 Δx, quarter domain "
             f"(mirror planes), {first['steps']} steps from the start; each row is the fastest of {reps} "
             f"repetition{'s' if reps != 1 else ''} (median s/step in brackets). \"Particles\" counts fluid, mirror "
             f"ghosts and walls. Command: `bench/run_impact_bench.sh`.", "",
             "| D/Δx | fluid | ghosts | walls | particles | threads | s / step | fluid particle-steps/s per core | "
             "all particle-steps/s per core | candidates / fluid particle | mean Δt [s] | steps to t* = 5 | "
             "projected wall time to t* = 5 | vs 30 min |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for (res, threads), g in sorted(groups.items()):
        g.sort(key=lambda r: r["wall_s"])
        b = g[0]
        med = statistics.median(r["seconds_per_step"] for r in g)
        lines.append(
            f"| {res:g} | {b['fluid_particles']:,} | {b['mirror_ghosts']:,} | {b['wall_particles']:,} | "
            f"{b['particles']:,} | {threads} | {b['seconds_per_step']:.3f} ({med:.3f}) | "
            f"{b['fluid_particle_steps_per_s_per_core']:.3g} | {b['particle_steps_per_s_per_core']:.3g} | "
            f"{b['candidates_per_fluid_particle']:.0f} | {b['mean_dt_s']:.3g} | {b['projected_steps']:,.0f} | "
            f"{hours(b['projected_wall_s'])} | {b['projected_wall_s'] / TARGET_S:.1f}× |")
    write_block("IMPACT", lines)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
