#!/usr/bin/python3
"""granmix whole-scene scaling: time per particle-step against N (1.6k, 16k, 160k, 1.6M: the
settled paper bed replicated 1, 10, 100, 1000 times along z) and threads (Serial; OpenMP 1 and 2), Hooke and
Hertz, every configuration run --runs times, interleaved (round robin, reversed on odd runs).
Builds nothing.

  perf/scaling.py [--build build-perf] [--runs 3] [--laws hooke,hertz] [--replicas 1,10,100]
                  [--configs serial:1,openmp:1,openmp:2] [--order cells] [--json out.json]

Steps per run (timed/warm-up) shrink with N so that each run takes seconds: see STEPS.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
STEPS = {1: (2000, 300), 10: (500, 100), 100: (100, 30), 1000: (20, 10)}  # replicas -> (timed, warm-up)


def loadavg():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build-perf"))
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--laws", default="hooke,hertz")
    ap.add_argument("--replicas", default="1,10,100")
    ap.add_argument("--configs", default="serial:1,openmp:1,openmp:2")
    ap.add_argument("--order", default="cells", help="storage order (granmix_bench_scene --order)")
    ap.add_argument("--json")
    a = ap.parse_args()
    exe = os.path.join(a.build, "perf", "granmix_bench_scene")
    if not os.access(exe, os.X_OK):
        sys.exit("missing %s (this script builds nothing)" % exe)
    laws = a.laws.split(",")
    reps = [int(x) for x in a.replicas.split(",")]
    configs = [(c.split(":")[0], int(c.split(":")[1])) for c in a.configs.split(",")]
    jobs = [(law, r, b, t) for law in laws for r in reps for (b, t) in configs]
    started = time.strftime("%Y-%m-%d %H:%M:%S %Z")
    records = []
    for run in range(a.runs):
        for law, r, b, t in (jobs if run % 2 == 0 else list(reversed(jobs))):
            steps, warmup = STEPS.get(r, (100, 30))
            cmd = [exe, "--law", law, "--n-replicas", str(r), "--backend", b, "--threads", str(t), "--steps", str(steps),
                   "--warmup", str(warmup), "--order", a.order, "--format", "json"]
            load = loadavg()
            out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
            j = json.loads(out.strip().splitlines()[-1])
            rec = {"run": run, "law": law, "replicas": r, "backend": b, "threads": t, "cmd": " ".join(cmd),
                   "load_before": load, "load_after": loadavg(), "particles": j["particles"], "steps": steps,
                   "us_wall": j["us_per_particle_step"][0],
                   "us_cpu": 1e6 * j["cpu_s"][0] / (j["particles"] * steps), "rebuilds": j["rebuilds"][0],
                   "bytes_per_particle": j["engine_view_bytes_per_particle"],
                   "by_group": j["view_bytes_per_particle_by_group"], "rss_delta_per_particle": j["rss_delta_bytes_per_particle"],
                   "peak_rss_bytes": j["peak_rss_bytes"], "neighbor_capacity": j["neighbor_capacity"]}
            records.append(rec)
            print("run %d %-5s N=%-6d %-6s x%d  %.4f us wall  %.4f us cpu  rebuilds %d  (load %s)" %
                  (run, law, rec["particles"], b, t, rec["us_wall"], rec["us_cpu"], rec["rebuilds"], load), flush=True)

    def med(law, r, b, t, key):
        return statistics.median(x[key] for x in records if (x["law"], x["replicas"], x["backend"], x["threads"]) == (law, r, b, t))

    def best(law, r, b, t, key):
        return min(x[key] for x in records if (x["law"], x["replicas"], x["backend"], x["threads"]) == (law, r, b, t))

    print("\nscaling: %s, %d runs each, medians (us per particle-step, wall clock)" % (started, a.runs))
    head = "| law | N | " + " | ".join("%s x%d" % c for c in configs)
    if ("openmp", 1) in configs and ("openmp", 2) in configs:
        head += " | speed-up 2 vs 1 thread"
    print(head + " | View bytes/particle | rebuilds (median) |")
    print("|" + "---|" * (head.count("|") + 2))
    for law in laws:
        for r in reps:
            n = next(x["particles"] for x in records if x["law"] == law and x["replicas"] == r)
            cells = ["%.4f" % med(law, r, b, t, "us_wall") for (b, t) in configs]
            if ("openmp", 1) in configs and ("openmp", 2) in configs:
                cells.append("%.2f" % (med(law, r, "openmp", 1, "us_wall") / med(law, r, "openmp", 2, "us_wall")))
            b0, t0 = configs[0]
            cells.append("%.0f" % med(law, r, b0, t0, "bytes_per_particle"))
            cells.append("%g" % med(law, r, b0, t0, "rebuilds"))
            print("| %s | %d | %s |" % (law, n, " | ".join(cells)))
    print("\nbest of the %d runs (minimum wall time; on a shared machine the least disturbed run):" % a.runs)
    for law in laws:
        for r in reps:
            n = next(x["particles"] for x in records if x["law"] == law and x["replicas"] == r)
            cells = ["%.4f" % best(law, r, b, t, "us_wall") for (b, t) in configs]
            if ("openmp", 1) in configs and ("openmp", 2) in configs:
                cells.append("%.2f" % (best(law, r, "openmp", 1, "us_wall") / best(law, r, "openmp", 2, "us_wall")))
            print("| %s | %d | %s |" % (law, n, " | ".join(cells)))
    print("\nsame, process CPU time per particle-step (1-thread configurations only are load-robust):")
    for law in laws:
        for r in reps:
            n = next(x["particles"] for x in records if x["law"] == law and x["replicas"] == r)
            print("| %s | %d | %s |" % (law, n, " | ".join("%.4f" % med(law, r, b, t, "us_cpu") for (b, t) in configs)))
    print("\nspread across N (max/min of the medians, wall):")
    for law in laws:
        for (b, t) in configs:
            v = [med(law, r, b, t, "us_wall") for r in reps]
            c = [med(law, r, b, t, "us_cpu") for r in reps]
            print("  %s %s x%d: wall %.2f, cpu %.2f" % (law, b, t, max(v) / min(v), max(c) / min(c)))
    loads = [float(x["load_before"].split()[0]) for x in records]
    print("load average (1-min) over the runs: %.2f - %.2f" % (min(loads), max(loads)))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"started": started, "args": vars(a), "records": records}, f, indent=2)


if __name__ == "__main__":
    main()
