"""Runs the C++ benchmark binary once and prints each library/flat pair with its ratio.

    .venv/bin/python benchmarks/cpp_ratios.py build/release/benchmarks/unicycle_benchmarks

A pair is NAME_Library (through the compiled library) and NAME_Flat; the closed loop has also
NAME_HeaderOnly (the headers alone), and its Step and Command variants share one flat loop,
ClosedLoop_Flat. Repetitions are interleaved at random so that no variant gets a better moment of
the machine; the figure is the median. The ratios of the estimates beyond the paper's to the
paper's are printed from the medians and from the minima of the repetitions: a shared machine
only ever adds time, so the minimum is the figure nearest the code's own cost.
"""

import json
import subprocess
import sys


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "build/release/benchmarks/unicycle_benchmarks"
    out = subprocess.run(
        [binary, "--benchmark_format=json", "--benchmark_min_time=0.2", "--benchmark_repetitions=5",
         "--benchmark_enable_random_interleaving=true"],
        check=True, capture_output=True, text=True).stdout
    runs = json.loads(out)["benchmarks"]
    times = {b["run_name"]: b["cpu_time"] for b in runs if b.get("aggregate_name") == "median"}
    fastest = {}
    for b in runs:
        if b.get("run_type") == "iteration":
            fastest[b["run_name"]] = min(fastest.get(b["run_name"], float("inf")), b["cpu_time"])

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
    print()
    for label, mine, theirs in (
            ("The closed loop with the estimates beyond the paper's / with the paper's",
             "ClosedLoopCommandExtended_Library", "ClosedLoopCommand_Library"),
            ("The estimator of the disturbances beyond the paper's / the paper's estimator",
             "ExtendedEstimatorUpdate", "EstimatorUpdate_Library")):
        if mine in times and theirs in times:
            print(f"{label}: {times[mine] / times[theirs]:.2f} (medians), "
                  f"{fastest[mine] / fastest[theirs]:.2f} (minima: {fastest[mine]:.1f} / {fastest[theirs]:.1f} ns)")


if __name__ == "__main__":
    main()
