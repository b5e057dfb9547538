#!/usr/bin/python3
"""Markdown table of granmix_bench_kernels results (Google Benchmark JSON, --benchmark_out).

  perf/kernels_table.py RESULTS.json [MORE.json ...]

One row per kernel, one column per (backend, N): ns per particle from the median of the
repetitions; "cpu" uses the benchmark's CPU time (the main thread's: right for 1 thread and
robust to a loaded machine), "wall" its real time.
"""
import json
import sys

UNIT = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def main():
    rows = {}
    cols = []
    for path in sys.argv[1:]:
        with open(path) as f:
            data = json.load(f)
        for b in data["benchmarks"]:
            if b.get("aggregate_name", "median") != "median":
                continue
            name, backend, reps = b["run_name"].split("/")[:3]
            n = int(b["N"])
            col = "%s N=%d" % (backend, n)
            if col not in cols:
                cols.append(col)
            u = UNIT[b["time_unit"]]
            rows.setdefault(name, {})[col] = (b["cpu_time"] * u / n, b["real_time"] * u / n)
    print("| kernel | " + " | ".join(cols) + " |")
    print("|---" * (len(cols) + 1) + "|")
    for name, v in rows.items():
        print("| %s | %s |" % (name, " | ".join(("%.1f / %.1f" % v[c]) if c in v else "" for c in cols)))
    print("\n(ns per particle per call, median of the repetitions: CPU time / wall time)")


if __name__ == "__main__":
    main()
