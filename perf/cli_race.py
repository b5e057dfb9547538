#!/usr/bin/python3
"""granmix against LAMMPS as a user runs them: whole `granmix run` processes on a scene against
whole `lmp` processes on an input script, on the same settled bed (builds nothing).

  perf/cli_race.py [--build build] [--runs 5] [--short 2000] [--long 12000] [--replicas 1]
                   [--laws hooke] [--threads 1] [--json out.json]

The bed and the LAMMPS input are perf/race.py's (the benchmark's settled paper bed, replicated
--replicas times along z, written as CSV and as LAMMPS data). granmix runs the built-in paper
scene on that bed (`--set particles.file=BED`, the domain as deep as the replicas, no settling),
writing what a user's run writes (the paper scene's time series every 0.01 s with its analysis,
snapshots and checkpoint); LAMMPS runs in.LAW with no warm-up. Each code runs a short and a long
run, --runs times, interleaved and alternating which code goes first, one core each; the wall
time of the whole process is measured here. Start-up (reading the bed, the first list build,
the file set-up) cancels in the difference: the time per particle-step is
(T_long - T_short) / ((long - short) N), taken per run and reported as the median.
/proc/loadavg is recorded with every run.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import race  # noqa: E402  (the bed, the LAMMPS input, loadavg)

DT = 1e-5  # the paper scene's time step (apps/scenes/paper.toml), which make_lammps.py maps too
BOX_Z = 0.2  # the paper box's depth [m]: the bench's replicas stand side by side along z


def run_timed(cmd, cwd=None, env=None):
    load = race.loadavg()
    t0 = time.perf_counter()
    done = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        raise RuntimeError("%s failed (exit %d):\n%s" % (" ".join(cmd), done.returncode, done.stderr[-3000:]))
    return wall, load


def granmix_command(exe, bed, law, replicas, threads, steps, out):
    return [exe, "run", "-q", "--threads", str(threads), "--set", "particles.file=" + bed,
            "--set", "domain.max=[0.2, 0.4, %r]" % (BOX_Z * replicas), "--set", "time.settle=0",
            "--set", "time.duration=%r" % (steps * DT), "--set", "contact.normal=" + law, "-o", out]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(race.ROOT, "build"))
    ap.add_argument("--lmp", default="/usr/bin/lmp")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--short", type=int, default=2000, help="steps of the short run")
    ap.add_argument("--long", type=int, default=12000, help="steps of the long run")
    ap.add_argument("--replicas", type=int, default=1)
    ap.add_argument("--laws", default="hooke")
    ap.add_argument("--threads", type=int, default=1, help="granmix's OpenMP threads")
    ap.add_argument("--json", help="write every run's record here")
    a = ap.parse_args()
    if a.long <= a.short:
        sys.exit("--long must be more steps than --short")
    exe = os.path.join(a.build, "apps", "granmix")
    for p in (exe, os.path.join(a.build, "perf", "granmix_bench_scene"), a.lmp):
        if not os.access(p, os.X_OK):
            sys.exit("missing executable %s (this script builds nothing)" % p)
    laws = a.laws.split(",")
    folders = {law: race.prepare(a.build, law, a.replicas)[0] for law in laws}
    particles = {}
    for law in laws:
        with open(os.path.join(folders[law], "bed.csv")) as f:
            particles[law] = sum(1 for _ in f) - 1
    scratch = tempfile.mkdtemp(prefix="granmix-cli-race-")
    lmp_env = dict(os.environ, OMP_NUM_THREADS="1")
    granmix_env = dict(os.environ, OMP_PROC_BIND="false")

    started = time.strftime("%Y-%m-%d %H:%M:%S %Z")
    records = []
    for r, law, code in race.interleaved(a.runs, laws):
        walls = {}
        for steps in (a.short, a.long):
            if code == "granmix":
                out = os.path.join(scratch, "run_%s_%d.h5" % (law, steps))
                cmd = granmix_command(exe, os.path.join(folders[law], "bed.csv"), law, a.replicas, a.threads,
                                      steps, out)
                walls[steps] = run_timed(cmd, env=granmix_env)
            else:
                cmd = [a.lmp, "-in", "in." + law, "-var", "warmup", "0", "-var", "steps", str(steps), "-log",
                       "none", "-nocite", "-screen", "none"]
                walls[steps] = run_timed(cmd, cwd=folders[law], env=lmp_env)
        n = particles[law]
        per = 1e9 * (walls[a.long][0] - walls[a.short][0]) / ((a.long - a.short) * n)
        rec = {"run": r, "code": code, "law": law, "particles": n, "short_steps": a.short,
               "long_steps": a.long, "short_wall_s": walls[a.short][0], "long_wall_s": walls[a.long][0],
               "ns_per_particle_step": per, "load_before": walls[a.short][1], "cmd_long": " ".join(cmd)}
        records.append(rec)
        print("run %d %-7s %-5s N=%d  short %.2f s, long %.2f s: %.1f ns/particle-step  (load %s)" %
              (r, code, law, n, rec["short_wall_s"], rec["long_wall_s"], per, rec["load_before"]), flush=True)

    print("\ncli_race: %s, %d runs, %d and %d steps, %d replica(s), granmix %d thread(s), LAMMPS 1 core, whole processes"
          % (started, a.runs, a.short, a.long, a.replicas, a.threads))
    print("| law | N | granmix ns/particle-step | LAMMPS ns/particle-step | ratio | granmix start-up s | LAMMPS start-up s | load (1-min) |")
    print("|---|---|---|---|---|---|---|---|")
    summary = {}
    for law in laws:
        g = [x for x in records if x["law"] == law and x["code"] == "granmix"]
        l = [x for x in records if x["law"] == law and x["code"] == "lammps"]
        gm = statistics.median(x["ns_per_particle_step"] for x in g)
        lm = statistics.median(x["ns_per_particle_step"] for x in l)

        def start_up(rows):  # the short run less its share of stepping
            return statistics.median(x["short_wall_s"] - x["ns_per_particle_step"] * 1e-9 * x["particles"] * a.short
                                     for x in rows)

        loads = [float(x["load_before"].split()[0]) for x in g + l]
        summary[law] = {"granmix_ns": gm, "lammps_ns": lm, "ratio": gm / lm, "granmix_start_up_s": start_up(g),
                        "lammps_start_up_s": start_up(l)}
        print("| %s | %d | %.1f | %.1f | %.2f | %.2f | %.2f | %.2f-%.2f |" %
              (law, particles[law], gm, lm, gm / lm, start_up(g), start_up(l), min(loads), max(loads)))
    print("(medians over %d interleaved runs of (T_long - T_short) / ((long - short) N), whole-process wall times)"
          % a.runs)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"started": started, "args": vars(a), "records": records, "summary": summary}, f, indent=2)


if __name__ == "__main__":
    main()
