"""Runs the C++ benchmark binary once and prints each library/flat pair with its ratio.

    .venv/bin/python benchmarks/cpp_ratios.py build/release/benchmarks/unicycle_benchmarks

A pair is NAME_Library (through the compiled library) and NAME_Flat; the closed loop has also
NAME_HeaderOnly (the headers alone), and its Step and Command variants share one flat loop,
ClosedLoop_Flat. Repetitions are interleaved at random so that no variant gets a better moment of
the machine; the figure is the median.
"""

import json
import subprocess
import sys


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "build/release/benchmarks/unicycle_benchmarks"
    out = subprocess.run(
        [binary, "--benchmark_format=json", "--benchmark_min_time=0.2", "--benchmark_repetitions=5",
         "--benchmark_enable_random_interleaving=true", "--benchmark_report_aggregates_only=true"],
        check=True, capture_output=True, text=True).stdout
    times = {b["run_name"]: b["cpu_time"] for b in json.loads(out)["benchmarks"] if b.get("aggregate_name") == "median"}

    def flat_of(op):
        return times.get(op + "_Flat", times.get("ClosedLoop_Flat"))

    print("| operation (double) | library [ns] | flat loop [ns] | library / flat |")
    print("|---|---:|---:|---:|")
    for name in sorted(times):
        for suffix, label in (("_Library", ""), ("_HeaderOnly", " (header-only)")):
            if name.endswith(suffix):
                op = name[: -len(suffix)]
                lib, flat = times[name], flat_of(op)
                print(f"| {op}{label} | {lib:.1f} | {flat:.1f} | {lib / flat:.2f} |")
    extended, paper = times.get("ClosedLoopCommandExtended_Library"), times.get("ClosedLoopCommand_Library")
    if extended and paper:
        print(f"\nThe closed loop with the estimates beyond the paper's / with the paper's: {extended / paper:.2f}")


if __name__ == "__main__":
    main()
