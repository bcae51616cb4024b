#!/usr/bin/env python3
"""CPU time per plan of benchmark rows, two or more twolink_bench builds interleaved.

On a shared VM the load changes from minute to minute: builds timed one after the
other differ by 10-30 % for no reason of their own. This runs every binary once
per round, round after round, and prints the median CPU time of each row per
binary (and its ratio to the first binary), so that each round sees the same
load for every build.

    tools/bench_interleaved.py [--rounds N] [--min-time S] ROW[,ROW...] BINARY [BINARY...]
    tools/bench_interleaved.py BM_OptimalH61,BM_OptimalTorqueH61 old/twolink_bench build/bench/twolink_bench

A row a binary does not have (an older build) is shown as "-".
"""
import json
import statistics
import subprocess
import sys


def run_once(binary, rows, min_time):
    pattern = "^(" + "|".join(rows) + ")$"
    out = subprocess.run([binary, "--benchmark_filter=" + pattern, "--benchmark_format=json",
                          "--benchmark_min_time=" + str(min_time)],
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"bench_interleaved: {binary} failed:\n{out.stderr[-2000:]}")
    times = {}
    for b in json.loads(out.stdout)["benchmarks"]:
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b["time_unit"]]
        times[b["name"]] = b["cpu_time"] * scale  # [us]
    return times


def main():
    args = sys.argv[1:]
    rounds, min_time = 5, 0.2
    while args[:1] and args[0].startswith("--"):
        if args[0] == "--rounds" and len(args) >= 2:
            rounds, args = int(args[1]), args[2:]
        elif args[0] == "--min-time" and len(args) >= 2:
            min_time, args = float(args[1]), args[2:]
        else:
            sys.exit(__doc__)
    if len(args) < 2:
        sys.exit(__doc__)
    rows, binaries = [r for r in args[0].split(",") if r], args[1:]
    samples = {b: {r: [] for r in rows} for b in binaries}
    for _ in range(rounds):
        for binary in binaries:
            for row, t in run_once(binary, rows, min_time).items():
                samples[binary][row].append(t)
    print(f"median CPU time per plan [us] over {rounds} interleaved rounds")
    print("row".ljust(24) + "".join(f"{b[-40:]:>42}" for b in binaries))
    for row in rows:
        first = None
        cells = []
        for binary in binaries:
            values = samples[binary][row]
            if not values:
                cells.append("-")
                continue
            median = statistics.median(values)
            first = first or median
            cells.append(f"{median:.1f} (x{median / first:.3f})")
        print(row.ljust(24) + "".join(f"{c:>42}" for c in cells))


if __name__ == "__main__":
    main()
