#!/usr/bin/python3
"""The learned heuristic's cost on the emulated RAD750 (docs/validation.md, "Learned heuristic"):
reads closed-loop runs of scenarios/learned/CLASS_{none,learned}.yaml (roverpil run, flight
emulated) and prints a Markdown table of each run's phase times in emulated seconds, then per
class what the network costs (its phase), what it saves (ACE phase), and the net effect on
planning time and on overthink by emulated time.

  learned_emulated_table.py RUN_DIR...   (each holding summary.json; named CLASS_HEURISTIC)

A campaign's trial folders work too (CLASS_N_VARIANT, the variant `baseline` read as `none`):
each terrain is then its own class, and a last row pools the pairs, weighting by cycles.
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
    return cls, "none" if heuristic == "baseline" else heuristic, s


def pooled(pairs, key):
    """Cycle-weighted mean over runs of a per-cycle quantity key(summary)."""
    return sum(key(s) * s["cycles"] for s in pairs) / sum(s["cycles"] for s in pairs)


def row(name, s):
    p, t = s["phase_time_s"], s["planning_time_s"]
    per_eval = p["ace"] / s["ace_evaluations_mean"] if s["ace_evaluations_mean"] else 0.0
    ineff = s["path_inefficiency"]  # None where the goal was not reached
    inefficiency = "-" if ineff is None else f"{100 * ineff:.1f} %"
    return (f"| {name} | {s['outcome']} | {s['cycles']} | {s['ace_evaluations_mean']:.1f} | "
            f"{p['heuristic']:.3f} s | {p['ace']:.3f} s ({1e3 * per_eval:.2f} ms each) | "
            f"{p['ranking']:.3f} s | {t['mean']:.2f} / {t['p50']:.2f} / {t['p95']:.2f} / "
            f"{t['max']:.2f} s | {100 * s['overthink_rate_ace']:.0f} % / "
            f"{100 * s['overthink_rate_time']:.0f} % | {inefficiency} |")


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
    pairs = [(h["none"], h["learned"]) for _, h in sorted(by.items())
             if "none" in h and "learned" in h]
    for cls, h in sorted(by.items()):
        if "none" in h and "learned" in h:
            print(comparison(cls, [h["none"]], [h["learned"]]))
    if len(pairs) > 1:
        print(comparison(f"all ({len(pairs)} pairs, by cycles)", [n for n, _ in pairs],
                         [l for _, l in pairs]))
    return 0


def comparison(name, nones, learneds):
    inference = pooled(learneds, lambda s: s["phase_time_s"]["heuristic"])
    saved = (pooled(nones, lambda s: s["ace_evaluations_mean"]) -
             pooled(learneds, lambda s: s["ace_evaluations_mean"]))
    ace_saved = (pooled(nones, lambda s: s["phase_time_s"]["ace"]) -
                 pooled(learneds, lambda s: s["phase_time_s"]["ace"]))
    ranking = (pooled(learneds, lambda s: s["phase_time_s"]["ranking"]) -
               pooled(nones, lambda s: s["phase_time_s"]["ranking"]))
    net = (pooled(learneds, lambda s: s["planning_time_s"]["mean"]) -
           pooled(nones, lambda s: s["planning_time_s"]["mean"]))
    over_n = pooled(nones, lambda s: s["overthink_rate_time"])
    over_l = pooled(learneds, lambda s: s["overthink_rate_time"])
    return (f"| {name} | {inference:.3f} s | {saved:+.1f} | {ace_saved:+.3f} s | {ranking:+.3f} s | "
            f"{net:+.3f} s | {100 * over_n:.0f} % -> {100 * over_l:.0f} % |")


if __name__ == "__main__":
    sys.exit(main())
