#!/usr/bin/python3
"""The ACE evaluations per cycle of each heuristic on the same recorded cycles (docs/validation.md,
"Learned heuristic"): reads roverpil replay CSVs named DIR/RUN_HEURISTIC.csv and prints a
Markdown table (mean, median, p95, max, share over 275, cycles with no feasible path), and the
per-cycle mean difference against `none` with a 95 % interval (paired, normal approximation);
then each run's mean, so that one terrain's weight in the total shows.

  learned_replay_table.py DIR [--ace-ms 1.93]
"""
import argparse
import csv
import glob
import math
import os
import statistics


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--ace-ms", type=float, default=1.93,
                    help="emulated RAD750 time of one ACE pose [ms] (docs/performance.md)")
    a = ap.parse_args()
    runs = {}
    for path in sorted(glob.glob(os.path.join(a.dir, "*_*.csv"))):
        run, heuristic = os.path.basename(path)[:-4].rsplit("_", 1)
        rows = list(csv.DictReader(open(path)))
        runs.setdefault(run, {})[heuristic] = rows
    heuristics = ["none", "gradient", "learned"]
    per = {h: [] for h in heuristics}
    nofeas = {h: 0 for h in heuristics}
    by_run = {}
    for run, by in sorted(runs.items()):
        if not all(h in by for h in heuristics):
            continue
        n = min(len(by[h]) for h in heuristics)
        by_run[run] = {}
        for h in heuristics:
            evaluations = [int(r["ace_evaluations"]) for r in by[h][:n]]
            per[h] += evaluations
            by_run[run][h] = evaluations
            nofeas[h] += sum(r["outcome"] == "1" for r in by[h][:n])
    cycles = len(per["none"])
    print(f"{cycles} recorded cycles from {len(runs)} runs\n")
    print("| heuristic | ACE / cycle mean | median | p95 | max | cycles > 275 | no feasible path "
          "| Δ vs none, mean [95 %] | ACE time saved / cycle (RAD750) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for h in heuristics:
        v = sorted(per[h])
        d = [x - y for x, y in zip(per[h], per["none"])]
        md = statistics.mean(d)
        half = 1.96 * statistics.stdev(d) / math.sqrt(len(d)) if len(d) > 1 else 0.0
        print(f"| {h} | {statistics.mean(v):.1f} | {statistics.median(v):.0f} | "
              f"{v[int(0.95 * (len(v) - 1))]} | {v[-1]} | "
              f"{100 * sum(x > 275 for x in v) / len(v):.1f} % | {nofeas[h]} | "
              f"{md:+.1f} [{md - half:+.1f}, {md + half:+.1f}] | {-md * a.ace_ms / 1000:+.3f} s |")
    print("\nACE evaluations a cycle, by run:\n")
    print("| run | cycles | " + " | ".join(heuristics) + " |")
    print("|---|---|" + "---|" * len(heuristics))
    for run, by in by_run.items():
        means = " | ".join(f"{statistics.mean(by[h]):.1f}" for h in heuristics)
        print(f"| {run} | {len(by[heuristics[0]])} | {means} |")


if __name__ == "__main__":
    main()
