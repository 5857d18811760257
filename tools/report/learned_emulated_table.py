#!/usr/bin/python3
"""The learned heuristic's cost on the emulated RAD750 (docs/validation.md, "Learned heuristic"):
reads closed-loop runs of scenarios/learned/CLASS_{none,learned}.yaml (roverpil run, flight
emulated) and prints a Markdown table of each run's phase times in emulated seconds, then per
class what the network costs (its phase), what it saves (ACE phase), and the net effect on
planning time and on overthink by emulated time.

  learned_emulated_table.py RUN_DIR...   (each holding summary.json; named CLASS_HEURISTIC)
"""
import argparse
import json
import os
import sys


def load(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    if s.get("flight_mode") != "emulated" or s["planning_time_s"]["clock"] != "emulated":
        raise ValueError(f"{run_dir}: not an emulated run")
    name = os.path.basename(os.path.normpath(run_dir))
    cls, heuristic = name.rsplit("_", 1)
    return cls, heuristic, s


def row(name, s):
    p, t = s["phase_time_s"], s["planning_time_s"]
    per_eval = p["ace"] / s["ace_evaluations_mean"] if s["ace_evaluations_mean"] else 0.0
    return (f"| {name} | {s['outcome']} | {s['cycles']} | {s['ace_evaluations_mean']:.1f} | "
            f"{p['heuristic']:.3f} s | {p['ace']:.3f} s ({1e3 * per_eval:.2f} ms each) | "
            f"{p['ranking']:.3f} s | {t['mean']:.2f} / {t['p50']:.2f} / {t['p95']:.2f} / "
            f"{t['max']:.2f} s | {100 * s['overthink_rate_ace']:.0f} % / "
            f"{100 * s['overthink_rate_time']:.0f} % | {100 * s['path_inefficiency']:.1f} % |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    try:
        runs = [load(d) for d in a.runs]
    except (OSError, ValueError, KeyError) as e:
        print(f"learned_emulated_table.py: {e}", file=sys.stderr)
        return 2
    print("| run | outcome | cycles | ACE / cycle | inference (heuristic phase) | ACE phase | "
          "ranking | planning mean / p50 / p95 / max | overthink ACE / time | inefficiency |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    by = {}
    for cls, heuristic, s in runs:
        print(row(f"{cls}_{heuristic}", s))
        by.setdefault(cls, {})[heuristic] = s
    print("\nPer cycle, learned against none (means over each run's cycles, emulated seconds):\n")
    print("| class | inference | ACE evaluations saved | ACE time saved | ranking added | "
          "planning time, net | overthink by time |")
    print("|---|---|---|---|---|---|---|")
    for cls, h in sorted(by.items()):
        if "none" not in h or "learned" not in h:
            continue
        n, l = h["none"], h["learned"]
        pn, pl = n["phase_time_s"], l["phase_time_s"]
        print(f"| {cls} | {pl['heuristic']:.3f} s | "
              f"{n['ace_evaluations_mean'] - l['ace_evaluations_mean']:+.1f} | "
              f"{pn['ace'] - pl['ace']:+.3f} s | {pl['ranking'] - pn['ranking']:+.3f} s | "
              f"{l['planning_time_s']['mean'] - n['planning_time_s']['mean']:+.3f} s | "
              f"{100 * n['overthink_rate_time']:.0f} % -> {100 * l['overthink_rate_time']:.0f} % |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
