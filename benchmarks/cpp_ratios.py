"""Runs the C++ benchmark binary once and prints each library/flat pair with its ratio.

    .venv/bin/python benchmarks/cpp_ratios.py build/bench/benchmarks/unicycle_benchmarks
"""

import json
import subprocess
import sys


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "build/bench/benchmarks/unicycle_benchmarks"
    out = subprocess.run([binary, "--benchmark_format=json", "--benchmark_min_time=0.3"], check=True,
                         capture_output=True, text=True).stdout
    times = {b["name"]: b["cpu_time"] for b in json.loads(out)["benchmarks"]}
    print("| operation (double) | library [ns] | flat loop [ns] | library / flat |")
    print("|---|---:|---:|---:|")
    for name in times:
        if not name.endswith("_Library"):
            continue
        op = name[: -len("_Library")]
        lib, flat = times[name], times[op + "_Flat"]
        print(f"| {op} | {lib:.1f} | {flat:.1f} | {lib / flat:.2f} |")


if __name__ == "__main__":
    main()
