"""Before/after comparison of two builds of the hot-path benchmarks, for a change to the
runtime or the simulator: runs the same benchmark programs of BUILD_A and BUILD_B in
alternation, ROUNDS times (so both see the same machine load), and prints the median CPU
time of every benchmark in each build and the change. On a shared machine a single run of
each says little; alternating rounds and medians do.

Usage: ab_compare.py BUILD_A BUILD_B [--rounds N] [--filter REGEX]
       [--programs bench_controller,bench_plant,bench_simulation]"""

import argparse
import collections
import json
import os
import statistics
import subprocess


def run(build, program, flt):
    exe = os.path.join(build, "bench", program)
    out = subprocess.run([exe, f"--benchmark_filter={flt}", "--benchmark_repetitions=3",
                          "--benchmark_report_aggregates_only=true", "--benchmark_format=json"],
                         capture_output=True, text=True, check=True).stdout
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            yield b["run_name"], b["cpu_time"] * scale[b["time_unit"]]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("build_a")
    ap.add_argument("build_b")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--filter", default=".")
    ap.add_argument("--programs", default="bench_controller,bench_plant,bench_simulation")
    args = ap.parse_args()
    cpu = collections.defaultdict(list)
    for _ in range(args.rounds):
        for tag, build in (("a", args.build_a), ("b", args.build_b)):
            for program in args.programs.split(","):
                for name, ns in run(build, program, args.filter):
                    cpu[(name, tag)].append(ns)
    names = sorted({name for name, _ in cpu})
    print(f"{'benchmark':42s} {'A (ns)':>12s} {'B (ns)':>12s} {'change':>8s}   medians of {args.rounds} rounds")
    for name in names:
        a, b = statistics.median(cpu[(name, "a")]), statistics.median(cpu[(name, "b")])
        print(f"{name:42s} {a:12.1f} {b:12.1f} {100 * (b - a) / a:+7.1f}%")


if __name__ == "__main__":
    main()
