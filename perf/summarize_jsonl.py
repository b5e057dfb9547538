#!/usr/bin/python3
"""Medians of granmix_bench_scene JSON lines (one run per line), grouped by the given keys, and
for `threads` the speed-up of 2 threads over 1 within each round (consecutive 1- and 2-thread
runs of the same group are a pair: perf/speed_at_scale.sh runs them back to back).

  perf/summarize_jsonl.py FILE.jsonl --by particles,law,order        (medians per group)
  perf/summarize_jsonl.py FILE.jsonl --by particles,law --pairs threads
  perf/summarize_jsonl.py FILE.jsonl --by particles,law,threads,step --control threads=1 --same particles,law
     (and each run's speed-up over the control run last before it with the same `--same` keys)
"""
import argparse
import json
import statistics


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("--by", default="particles,law")
    ap.add_argument("--pairs", help="a key with values 1 and 2 whose consecutive runs form a pair")
    ap.add_argument("--control", help="KEY=VALUE: the runs the others are compared with")
    ap.add_argument("--same", help="keys a run shares with its control")
    a = ap.parse_args()
    keys = a.by.split(",")
    rows = [json.loads(line) for line in open(a.file) if line.strip()]
    if a.control:
        control_key, control_value = a.control.split("=")
        same = a.same.split(",")
        last = {}
        for r in rows:
            tag = tuple(r[k] for k in same)
            if str(r[control_key]) == control_value:
                last[tag] = r
            elif tag in last:
                r["speed_up"] = last[tag]["median_us_per_particle_step"] / r["median_us_per_particle_step"]
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in keys), []).append(r)
    head = keys + ([a.pairs] if a.pairs else []) + ["median us/particle-step", "runs", "load at start"]
    if a.pairs:
        head.append("speed-up 2 vs 1 (median of pairs, min-max)")
    if a.control:
        head.append("speed-up over the control run before it (median, min-max)")
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for g, rs in groups.items():
        subsets = {v: [r for r in rs if r[a.pairs] == v] for v in sorted({r[a.pairs] for r in rs})} if a.pairs else {None: rs}
        ones, twos = subsets.get(1, []), subsets.get(2, [])
        for v, sub in subsets.items():
            cells = [str(x) for x in g] + ([str(v)] if a.pairs else [])
            cells += ["%.4f" % statistics.median(r["median_us_per_particle_step"] for r in sub), str(len(sub)),
                      "%s-%s" % (min(r["loadavg_start"].split()[0] for r in sub), max(r["loadavg_start"].split()[0] for r in sub))]
            if a.pairs:
                speed = [o["median_us_per_particle_step"] / t["median_us_per_particle_step"] for o, t in zip(ones, twos)]
                cells.append("%.2f (%.2f-%.2f)" % (statistics.median(speed), min(speed), max(speed)) if v == 2 and speed else "")
            if a.control:
                speed = [r["speed_up"] for r in sub if "speed_up" in r]
                cells.append("%.2f (%.2f-%.2f)" % (statistics.median(speed), min(speed), max(speed)) if speed else "")
            print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
