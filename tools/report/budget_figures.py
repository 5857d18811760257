#!/usr/bin/python3
"""Draws one run's timing figure for `roverpil budget` (tools/budget/report.cpp).

Three panels from the TIMING.csv that roverpil budget writes (the cycles as the budgets see them:
seconds on the run's clock, phases stretched by the CPU share):
  1. planning time per cycle against the cycle's budget (the time until the maneuver being driven
     ends), cycles where the rover stopped in red, and the planning limits as lines;
  2. the planning time of each cycle stacked by phase (map, terrain analysis, ranking, ACE, and
     the rest of the cycle: taking in the frame, selection, the costmap snapshot, the report);
  3. the histogram of slack (budget - planning) over the cycles the rover drove through, with the
     slack limits and zero marked.
Usage: budget_figures.py TIMING.csv OUT.png [--title T] [--limit QUANTITY:STAT:VALUE]...
       [--ace-count-clock]
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PHASE_COLOURS = ["#4c72b0", "#55a868", "#c44e52", "#8172b2", "#ccb974", "#64b5cd"]


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no cycles")
    phases = [c[:-2] for c in rows[0].keys() if c.endswith("_s") and c not in
              ("planning_s", "budget_s", "stopped_s")]
    return rows, phases


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("timing_csv")
    ap.add_argument("out_png")
    ap.add_argument("--title", default="")
    ap.add_argument("--limit", action="append", default=[])
    ap.add_argument("--ace-count-clock", action="store_true")
    a = ap.parse_args()
    rows, phases = read(a.timing_csv)
    limits = []
    for spec in a.limit:
        quantity, stat, value = spec.split(":")
        limits.append((quantity, stat, float(value)))

    cycle = [int(r["cycle"]) for r in rows]
    planning = [float(r["planning_s"]) for r in rows]
    budget = [float(r["budget_s"]) for r in rows]
    counted = [r["counted"] == "1" for r in rows]
    stopped = [float(r["stopped_s"]) > 0 for r in rows]

    fig, (ax1, ax2, ax3) = plt.subplots(3, 1, figsize=(13, 11), dpi=110,
                                        gridspec_kw={"height_ratios": [3, 3, 2]})
    fig.suptitle(a.title or a.timing_csv)

    # 1. Planning time against the cycle's budget.
    bc = [c for c, k in zip(cycle, counted) if k]
    bb = [b for b, k in zip(budget, counted) if k]
    ax1.step(bc, bb, where="mid", color="0.35", lw=1.5, label="budget of the cycle\n(maneuver end − t_ready)")
    ok = [(c, p) for c, p, s, k in zip(cycle, planning, stopped, counted) if k and not s]
    late = [(c, p) for c, p, s, k in zip(cycle, planning, stopped, counted) if k and s]
    first = [(c, p) for c, p, k in zip(cycle, planning, counted) if not k]
    if ok:
        ax1.plot(*zip(*ok), "o", color="#4c72b0", ms=5, label="planning time")
    if late:
        ax1.plot(*zip(*late), "o", color="#d62728", ms=6, label="planning time, rover stopped")
    if first:
        ax1.plot(*zip(*first), "o", mfc="none", color="#4c72b0", ms=6,
                 label="planning time, first cycle of a\nsegment (rover standing: no budget)")
    for quantity, stat, value in limits:
        if quantity == "planning":
            ax1.axhline(value, ls="--", lw=1, color="#d62728" if stat == "max" else "#ff7f0e",
                        label=f"limit: planning {stat} ≤ {value:g} s")
    ax1.set_xlabel("cycle")
    ax1.set_ylabel("time [s]")
    ax1.set_title("Planning time per cycle against its budget")
    ax1.grid(alpha=0.3)
    ax1.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1))

    # 2. Per-phase stacked bars.
    bottom = [0.0] * len(rows)
    for i, ph in enumerate(phases):
        v = [float(r[ph + "_s"]) for r in rows]
        if not any(v):
            continue
        ax2.bar(cycle, v, bottom=bottom, color=PHASE_COLOURS[i % len(PHASE_COLOURS)],
                label=ph.replace("_", " "))
        bottom = [b + x for b, x in zip(bottom, v)]
    rest = [max(0.0, p - b) for p, b in zip(planning, bottom)]
    ax2.bar(cycle, rest, bottom=bottom, color="0.8",
            label="rest of the cycle (ACE-count model overhead)" if a.ace_count_clock
            else "rest of the cycle\n(frame intake, selection,\ncostmap snapshot, report)")
    ax2.set_xlabel("cycle")
    ax2.set_ylabel("planning time [s]")
    ax2.set_title("Planning time by phase" + (" (ACE-count clock: only ACE is modelled)"
                                             if a.ace_count_clock else ""))
    ax2.grid(alpha=0.3, axis="y")
    ax2.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1))

    # 3. Slack histogram over the cycles the rover drove through.
    slack = [b - p for b, p, k in zip(budget, planning, counted) if k]
    if slack:
        ax3.hist(slack, bins=min(30, max(5, len(slack) // 2)), color="#4c72b0",
                 edgecolor="white", label=f"{len(slack)} cycles")
    ax3.axvline(0, color="#d62728", lw=1.2, label="zero slack: the rover stops")
    for quantity, stat, value in limits:
        if quantity == "slack":
            ax3.axvline(value, ls="--", color="#ff7f0e", lw=1,
                        label=f"limit: slack {stat} ≥ {value:g} s")
    ax3.set_xlabel("slack = budget − planning time [s]")
    ax3.set_ylabel("cycles")
    ax3.set_title("Slack")
    ax3.grid(alpha=0.3)
    ax3.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1))

    fig.tight_layout()
    fig.savefig(a.out_png)


if __name__ == "__main__":
    main()
