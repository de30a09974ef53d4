#!/usr/bin/env python3
"""Writes the SPHERIC dam-break table of docs/performance.md (between the SPHERIC markers)
from the JSON records of sph_spheric_dam_break (bench/run_spheric.sh): per (dp, threads) the
fastest repetition, with the median wall time beside it, against the DualSPHysics 5.4
reference of issue 6 (dp = 0.02 m, 2 threads: 0.0233 s physical in 41.3 s, 192k fluid
particle-steps/s per core)."""
import argparse
import pathlib
import sys
import statistics

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
from bench_tables import grouped_records, write_block  # noqa: E402

REF_PHYS_PER_WALL = 0.0233 / 41.3
REF_PER_CORE = 192e3


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--end-time", type=float, default=0.0233)
    ap.add_argument("records", nargs="+")
    args = ap.parse_args()
    groups = grouped_records(args.records, lambda r: (r["dp_m"], r["threads"]))
    first = next(iter(groups.values()))[0]
    reps = max(len(g) for g in groups.values())
    lines = [f"Machine: {first['host']}, {first['cpu']}, {first['cpus']} CPUs (a shared VM: other engineers "
             f"were compiling and running at the same time), solver {first['version']} commit {first['git_commit']}, "
             f"built Release; {args.end_time:g} s of physical time from rest; each row is the fastest of {reps} "
             f"repetition{'s' if reps != 1 else ''} (median wall time in brackets). \"Per CPU-second\" divides by the process's CPU time "
             f"(all threads) instead of wall time: the machine was oversubscribed, so wall time counts the time other "
             f"processes held the cores. Command: `bench/run_spheric.sh`.", "",
             "| dp [m] | fluid | wall | threads | steps | list rebuilds | wall s | physical s / wall s | "
             "vs reference | fluid particle-steps/s | per core | vs reference | CPU s | per CPU-second | "
             "vs reference | neighbours / fluid particle | candidates |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for (dp, threads), g in sorted(groups.items()):
        g.sort(key=lambda r: r["wall_s"])
        b = g[0]
        med = statistics.median(r["wall_s"] for r in g)
        rate = b["physical_s_per_wall_s"]
        per_core = b["fluid_particle_steps_per_s_per_core"]
        cpu = min(g, key=lambda r: r["cpu_s"])
        per_cpu = cpu["fluid_particle_steps_per_cpu_s"]
        ref = dp == 0.02 and threads == 2
        lines.append(
            f"| {dp:g} | {b['fluid_particles']:,} | {b['wall_particles']:,} | {threads} | {b['steps']} | "
            f"{b['list_rebuilds']} | {b['wall_s']:.2f} ({med:.2f}) | {rate:.3g} | "
            f"{(f'{rate / REF_PHYS_PER_WALL:.2f}×' if ref else '')} | {b['fluid_particle_steps_per_s']:.3g} | "
            f"{per_core:.3g} | {per_core / REF_PER_CORE:.2f}× | {cpu['cpu_s']:.1f} | {per_cpu:.3g} | "
            f"{per_cpu / REF_PER_CORE:.2f}× | {b['neighbours_per_fluid_particle']:.1f} | "
            f"{b['candidates_per_fluid_particle']:.1f} |")
    lines += ["", f"Reference (issue 6): DualSPHysics 5.4, dp = 0.02 m, 2 threads: {REF_PHYS_PER_WALL:.3g} physical s "
                  f"per wall s (0.0233 s in 41.3 s), {REF_PER_CORE:.3g} fluid particle-steps/s per core; target ≥ 4× "
                  f"both ({4 * REF_PHYS_PER_WALL:.3g} and {4 * REF_PER_CORE:.3g})."]
    write_block("SPHERIC", lines)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
