#!/usr/bin/env python3
"""Instructions per plan of a benchmark, counted by valgrind's callgrind.

On a shared VM the benchmark times of two builds taken minutes apart differ by
10-30 %; the number of instructions a plan executes does not. This runs one
benchmark of each given twolink_bench binary under callgrind, counts the
instructions inside twolink::Planner::plan and the calls to it, and prints
instructions per plan (and the ratio to the first binary).

    tools/bench_instructions.py [--function NAME] BENCHMARK[,BENCHMARK...] BINARY [BINARY...]
    tools/bench_instructions.py BM_OptimalPaper61 old/bench/twolink_bench build/bench/twolink_bench
    tools/bench_instructions.py BM_OptimalH61,BM_OptimalTorqueH61,BM_PickPlaceOptimal \
        old/bench/twolink_bench build/bench/twolink_bench

Any row of twolink_bench that plans through the counted function works, the
geometric and jerk-limited rows too (one plan of those takes up to a second
under callgrind). A row that a binary does not have (an older build) is
reported as absent, and the ratios then refer to the first binary that has it.

--function  the planning function counted (default twolink::Planner::plan); an
            older build planned through another, e.g. twolink::plan_optimal

Needs valgrind (apt-get install valgrind). Instruction counts do not see cache
misses or the CPU's speed: a change in memory traffic still needs the timing.
"""
import re
import subprocess
import sys
import tempfile

def has_benchmark(binary, benchmark):
    listed = subprocess.run([binary, "--benchmark_list_tests=true",
                             "--benchmark_filter=^" + benchmark + "$"],
                            capture_output=True, text=True)
    return listed.returncode == 0 and benchmark in listed.stdout.split()


def instructions_per_plan(binary, benchmark, function):
    plan = function + "("
    with tempfile.NamedTemporaryFile(suffix=".callgrind") as out:
        run = subprocess.run(
            ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out.name,
             "--toggle-collect=" + plan + "*", binary,
             "--benchmark_filter=^" + benchmark + "$", "--benchmark_min_time=0.2"],
            capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit(f"bench_instructions: {binary} failed under valgrind:\n{run.stderr[-2000:]}")
        total = re.search(r"Collected : (\d+)", run.stderr)
        if not total:
            sys.exit(f"bench_instructions: no callgrind total for {binary}")
        # Callgrind names a function once, "(id) name", then by "(id)" alone; a call
        # line "calls=N ..." follows each "cfn=" line of the callee.
        text = open(out.name).read()
        ids = set(re.findall(r"^c?fn=\((\d+)\) " + re.escape(plan), text, re.M))
        calls = 0
        lines = text.splitlines()
        for i, line in enumerate(lines[:-1]):
            m = re.match(r"cfn=\((\d+)\)", line)
            if m and m.group(1) in ids:
                calls += int(lines[i + 1].split("=")[1].split()[0])
        if calls == 0:
            sys.exit(f"bench_instructions: {benchmark} did not call {function} in {binary}")
        return int(total.group(1)) / calls, calls


def main():
    args = sys.argv[1:]
    function = "twolink::Planner::plan"
    if args[:1] == ["--function"] and len(args) >= 2:
        function, args = args[1], args[2:]
    if len(args) < 2:
        sys.exit(__doc__)
    benchmarks, binaries = [b for b in args[0].split(",") if b], args[1:]
    for benchmark in benchmarks:
        first = None
        for binary in binaries:
            if not has_benchmark(binary, benchmark):
                print(f"{benchmark}  absent from {binary}")
                continue
            per_plan, calls = instructions_per_plan(binary, benchmark, function)
            first = first or per_plan
            print(f"{benchmark}  {per_plan / 1e6:9.3f} M instructions per plan ({calls} plans)"
                  f"  x{per_plan / first:.3f}  {binary}")


if __name__ == "__main__":
    main()
