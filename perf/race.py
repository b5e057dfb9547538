#!/usr/bin/python3
"""granmix against LAMMPS on the same bed, side by side, in one run (builds nothing).

  perf/race.py [--build build-perf] [--runs 3] [--steps 2000] [--warmup 500] [--replicas 1]
               [--laws hooke,hertz] [--backend openmp] [--threads 1] [--json out.json]

For each law the settled bed is taken from granmix's cache (granmix_bench_scene --write-bed,
replicated --replicas times along z) and written as LAMMPS input (perf/lammps/make_lammps.py)
under BUILD/perf-lammps/. Then, --runs times, granmix_bench_scene and `lmp` (one process,
one core, OMP_NUM_THREADS=1) run the same number of warm-up and timed steps, interleaved and
alternating which code goes first. Times: granmix's timed advance() (wall and process CPU),
LAMMPS's "Loop time" of the timed run (wall; CPU = loop time x its "% CPU use"). The table
gives medians per particle-step and the ratio granmix / LAMMPS. /proc/loadavg is recorded with
every run.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def loadavg():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def run_granmix(exe, law, replicas, backend, threads, steps, warmup):
    cmd = [exe, "--law", law, "--n-replicas", str(replicas), "--backend", backend, "--threads", str(threads),
           "--steps", str(steps), "--warmup", str(warmup), "--format", "json"]
    load = loadavg()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    r = json.loads(out.strip().splitlines()[-1])
    n = r["particles"]
    return {"code": "granmix", "law": law, "cmd": " ".join(cmd), "load_before": load, "load_after": loadavg(),
            "particles": n, "steps": steps, "wall_s": r["wall_s"][0], "cpu_s": r["cpu_s"][0],
            "us_wall": 1e6 * r["wall_s"][0] / (n * steps), "us_cpu": 1e6 * r["cpu_s"][0] / (n * steps),
            "rebuilds": r["rebuilds"][0], "engine_view_bytes_per_particle": r["engine_view_bytes_per_particle"],
            "peak_rss_bytes": r["peak_rss_bytes"]}


LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
CPU = re.compile(r"([0-9.]+)% CPU use")
SECTION = re.compile(r"^(Pair|Neigh|Comm|Output|Modify|Other)\s*\|(.*)$", re.M)
MEM = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = ([0-9.]+)")
BUILDS = re.compile(r"Neighbor list builds = (\d+)")


def run_lammps(lmp, folder, law, steps, warmup):
    cmd = [lmp, "-in", "in." + law, "-var", "warmup", str(warmup), "-var", "steps", str(steps), "-log", "none", "-nocite"]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    load = loadavg()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True, cwd=folder, env=env).stdout
    loops = LOOP.findall(out)
    if len(loops) < 2:
        raise RuntimeError("no timed run in LAMMPS output:\n" + out[-3000:])
    loop, procs, nsteps, atoms = loops[-1]
    loop, nsteps, atoms = float(loop), int(nsteps), int(atoms)
    timed = out[out.rfind("Loop time of"):]
    cpu_pct = float(CPU.search(timed).group(1))
    sections = {}
    for name, rest in SECTION.findall(timed):
        cols = [c.strip() for c in rest.split("|")]
        sections[name] = float(cols[1]) if cols[1] else 0.0
    builds = BUILDS.findall(out)
    mem = MEM.findall(out)
    return {"code": "lammps", "law": law, "cmd": " ".join(cmd) + "  (cwd " + folder + ")", "load_before": load,
            "load_after": loadavg(), "particles": atoms, "steps": nsteps, "wall_s": loop, "cpu_s": loop * cpu_pct / 100,
            "cpu_pct": cpu_pct, "us_wall": 1e6 * loop / (atoms * nsteps), "us_cpu": 1e6 * loop * cpu_pct / 100 / (atoms * nsteps),
            "sections_s": sections, "neighbor_builds_total": int(builds[-1]) if builds else None,
            "memory_mbytes_per_rank": float(mem[-1]) if mem else None}


def interleaved(runs, laws):
    """(run, law, code) in the order of an interleaved series: each run goes through the laws,
    the two codes alternating which goes first."""
    for r in range(runs):
        for law in laws:
            for code in (["granmix", "lammps"] if r % 2 == 0 else ["lammps", "granmix"]):
                yield r, law, code


def prepare(build, law, replicas):
    folder = os.path.join(build, "perf-lammps", "r%d" % replicas, law)
    bed = os.path.join(folder, "bed.csv")
    if not os.path.exists(os.path.join(folder, "in." + law)):
        os.makedirs(folder, exist_ok=True)
        subprocess.run([os.path.join(build, "perf", "granmix_bench_scene"), "--law", law, "--n-replicas", str(replicas),
                        "--write-bed", bed], check=True)
        subprocess.run([sys.executable, os.path.join(HERE, "lammps", "make_lammps.py"), "--bed", bed, "--out", folder,
                        "--replicas", str(replicas)], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(folder, "mapping.json")) as f:
        return folder, json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build-perf"))
    ap.add_argument("--lmp", default="/usr/bin/lmp")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--warmup", type=int, default=500)
    ap.add_argument("--replicas", type=int, default=1)
    ap.add_argument("--laws", default="hooke,hertz")
    ap.add_argument("--backend", default="openmp")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--json", help="write every run's record here")
    a = ap.parse_args()
    exe = os.path.join(a.build, "perf", "granmix_bench_scene")
    for p in (exe, a.lmp):
        if not os.access(p, os.X_OK):
            sys.exit("missing executable %s (this script builds nothing)" % p)
    laws = a.laws.split(",")
    folders = {law: prepare(a.build, law, a.replicas) for law in laws}

    started = time.strftime("%Y-%m-%d %H:%M:%S %Z")
    records = []
    for r, law, code in interleaved(a.runs, laws):
        if code == "granmix":
            rec = run_granmix(exe, law, a.replicas, a.backend, a.threads, a.steps, a.warmup)
        else:
            rec = run_lammps(a.lmp, folders[law][0], law, a.steps, a.warmup)
        rec["run"] = r
        records.append(rec)
        print("run %d %-7s %-5s N=%d  %.4f us/particle-step wall, %.4f cpu  (load %s)" %
              (r, code, law, rec["particles"], rec["us_wall"], rec["us_cpu"], rec["load_before"]), flush=True)

    print("\nrace: %s, %d runs, %d warm-up + %d timed steps, %d replica(s), granmix %s x %d thread(s), LAMMPS 1 core"
          % (started, a.runs, a.warmup, a.steps, a.replicas, a.backend, a.threads))
    print("| law | N | granmix wall | LAMMPS wall | ratio wall | granmix CPU | LAMMPS CPU | ratio CPU | load (1-min) |")
    print("|---|---|---|---|---|---|---|---|---|")
    summary = {}
    for law in laws:
        g = [x for x in records if x["law"] == law and x["code"] == "granmix"]
        l = [x for x in records if x["law"] == law and x["code"] == "lammps"]
        gw, lw = statistics.median(x["us_wall"] for x in g), statistics.median(x["us_wall"] for x in l)
        gc, lc = statistics.median(x["us_cpu"] for x in g), statistics.median(x["us_cpu"] for x in l)
        loads = [float(x["load_before"].split()[0]) for x in g + l]
        summary[law] = {"granmix_us_wall": gw, "lammps_us_wall": lw, "ratio_wall": gw / lw, "granmix_us_cpu": gc,
                        "lammps_us_cpu": lc, "ratio_cpu": gc / lc}
        print("| %s | %d | %.4f | %.4f | %.2f | %.4f | %.4f | %.2f | %.2f-%.2f |" %
              (law, g[0]["particles"], gw, lw, gw / lw, gc, lc, gc / lc, min(loads), max(loads)))
    print("(us per particle-step, medians of %d runs; CPU = process CPU time; LAMMPS CPU = Loop time x %%CPU)" % a.runs)
    for law in laws:
        l = [x for x in records if x["law"] == law and x["code"] == "lammps"]
        sec = {k: statistics.median(x["sections_s"].get(k, 0) for x in l) for k in l[0]["sections_s"]}
        tot = sum(sec.values())
        print("LAMMPS %s sections (median s): " % law + ", ".join("%s %.3f (%.0f%%)" % (k, v, 100 * v / tot) for k, v in sec.items()))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"started": started, "args": vars(a), "mapping": {k: v[1] for k, v in folders.items()},
                       "records": records, "summary": summary}, f, indent=2)


if __name__ == "__main__":
    main()
