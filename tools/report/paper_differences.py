#!/usr/bin/python3
"""Where a campaign's numbers differ from the paper's: the measurements behind the differences.

    paper_differences.py CAMPAIGN_DIR [--class CLASS] [--figure OUT.png]

Reads CAMPAIGN_DIR/trials.csv (`roverpil campaign FILE --collect` writes it) and each trial's
CAMPAIGN_DIR/trials/CLASS_INDEX_VARIANT/{summary.json, cycles.csv, trajectory.csv}, and prints
Markdown tables for one terrain class (default complex), over the trials that ran:
  1. path inefficiency two ways, over the successful trials: ours (summary.json
     `path_inefficiency`: driven length over the straight line from the start to where the rover
     stopped inside the goal circle, minus one) and `goal-line inefficiency`, the paper's wording
     (driven length over the start-to-goal distance, minus one); what the excess length is made of;
  2. ACE evaluations per cycle by how many a cycle needed (share of cycles and of evaluations),
     and the pooled mean per terrain slope and CFA bin;
     how many paths ACE tried in a cycle and how often the first-ranked one passed;
  3. the trials that timed out: cycles, turns in place, and where their time went.
docs/experiments.md, "Differences from the paper, measured", shows and reads these tables.
--figure draws the per-trial ACE evaluations per cycle against slope and the cumulative share of
evaluations over cycles (matplotlib). Exit 0 written, 2 bad input, 3 matplotlib missing.
"""
import csv
import json
import math
import os
import statistics
import sys

M = 250  # the stop rule's M in the shipped planner (flight/planner/planner.hpp)
TAIL = 1000  # a cycle that needed this many evaluations is counted in the tail
PAPER_ACE = {"baseline": 377, "gradient_no_min": 156}  # FACTS.md section 1, complex, weighted
CHORD_M = 5.0  # m: excess length below this scale counts as weaving, above it as the route
DRIVE_SPEED = 0.01  # m/s: above it a trajectory interval counts as driving, below as turning
ACE_BINS = [(0, M), (M, 300), (300, TAIL), (TAIL, 2000), (2000, None)]
SLOPE_BINS = [(None, 15), (15, 20), (20, None)]
CFA_BINS = [(None, 0.07), (0.07, 0.14), (0.14, None)]


class BadInput(Exception):
    pass


def read_csv(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        raise BadInput(f"{path}: {e.strerror}")


class Trial:
    """One trial that ran: its trials.csv row, summary, cycles and trajectory."""

    def __init__(self, campaign_dir, row):
        self.variant, self.index = row["variant"], int(row["trial"])
        self.cfa, self.slope, self.weight = (float(row[k]) for k in ("cfa", "slope_deg", "weight"))
        name = f"{row['class']}_{row['trial']}_{self.variant}"
        folder = os.path.join(campaign_dir, "trials", name)
        try:
            with open(os.path.join(folder, "summary.json")) as f:
                self.summary = json.load(f)
        except (OSError, ValueError) as e:
            raise BadInput(f"{folder}/summary.json: {e}")
        self.cycles = read_csv(os.path.join(folder, "cycles.csv"))
        self.trajectory = [
            (float(t["t_s"]), float(t["x_m"]), float(t["y_m"]), float(t["heading_deg"]))
            for t in read_csv(os.path.join(folder, "trajectory.csv"))]
        self.ace = [int(c["ace_evaluations"]) for c in self.cycles]
        self.outcome = self.summary["outcome"]
        self.success = self.summary["success"]

    def goal_line_inefficiency(self, goal_m):
        return self.summary["path_length_m"] / goal_m - 1.0

    def turn_cycles(self):
        return [c for c in self.cycles if c["outcome"] == "path_found" and c["maneuver"] == "turn"]

    def reversing_turns(self):
        """Consecutive turn-in-place cycles that turn the other way, and all consecutive pairs."""
        found = [c for c in self.cycles if c["outcome"] == "path_found"]
        pairs = [(a, b) for a, b in zip(found, found[1:])
                 if a["maneuver"] == "turn" and b["maneuver"] == "turn"]
        return sum(float(a["turn_deg"]) * float(b["turn_deg"]) < 0 for a, b in pairs), len(pairs)

    def motion(self):
        """Seconds driving and turning in place (from the trajectory), metres driven backwards
        (away from the goal at +x), and the largest distance off the start-goal line."""
        drive = turn = back = 0.0
        for (t0, x0, y0, h0), (t1, x1, y1, h1) in zip(self.trajectory, self.trajectory[1:]):
            dt, d = t1 - t0, math.hypot(x1 - x0, y1 - y0)
            if x1 < x0:
                back += d
            if dt <= 0 or dt > 1.5:  # a gap: the rover stood (no samples while it waits)
                continue
            if d / dt > DRIVE_SPEED:
                drive += dt
            elif abs((h1 - h0 + 180) % 360 - 180) > 0:
                turn += dt
        off = max(abs(p[2]) for p in self.trajectory) if self.trajectory else 0.0
        return drive, turn, back, off

    def below_chord_m(self, chord_m=CHORD_M):
        """Driven length the path loses when drawn as chords of chord_m of driven length: the
        excess below that scale (weaving, turns, back-ups) as against the route's detours."""
        pts, run, driven, chords = self.trajectory, 0.0, 0.0, 0.0
        anchor = pts[0]
        for a, b in zip(pts, pts[1:]):
            step = math.hypot(b[1] - a[1], b[2] - a[2])
            driven += step
            run += step
            if run >= chord_m or b is pts[-1]:
                chords += math.hypot(b[1] - anchor[1], b[2] - anchor[2])
                anchor, run = b, 0.0
        return driven - chords


def load(campaign_dir, cls):
    rows = read_csv(os.path.join(campaign_dir, "trials.csv"))
    if rows and "variant" not in rows[0]:
        raise BadInput(f"{campaign_dir}/trials.csv: no 'variant' column "
                       "(not a campaign's trials.csv)")
    variants = list(dict.fromkeys(r["variant"] for r in rows if r["class"] == cls))
    trials = [Trial(campaign_dir, r) for r in rows
              if r["class"] == cls and r["outcome"] != "not_run"]
    if not trials:
        raise BadInput(f"{campaign_dir}/trials.csv: no trial of class '{cls}' has run")
    with open(os.path.join(campaign_dir, "campaign.json")) as f:
        goal_m = json.load(f)["goal_m"]
    return [v for v in variants if any(t.variant == v for t in trials)], trials, goal_m


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def wmean(pairs):
    """Weighted mean of (weight, value) pairs."""
    w = sum(p[0] for p in pairs)
    return sum(p[0] * p[1] for p in pairs) / w if w else float("nan")


def pooled_ace(trials, weighted=False):
    """ACE evaluations per cycle pooled over cycles (as campaign.json), optionally weighted."""
    w = [(t.weight if weighted else 1.0) for t in trials]
    cycles = sum(wi * len(t.ace) for wi, t in zip(w, trials))
    return sum(wi * sum(t.ace) for wi, t in zip(w, trials)) / cycles if cycles else float("nan")


def in_bin(x, lo, hi):
    return (lo is None or x > lo) and (hi is None or x <= hi)


def bin_name(lo, hi, unit, scale=1.0):
    f = lambda v: f"{v * scale:g}"
    return f"≤ {f(hi)}{unit}" if lo is None else (f"> {f(lo)}{unit}" if hi is None
                                                   else f"{f(lo)}–{f(hi)}{unit}")


def pct(x):
    return "—" if x != x else f"{100 * x:.1f} %"


def inefficiency_table(variants, trials, goal_m):
    out = ["| variant | reached | ours (to where it stopped) | goal line (paper's wording) | "
           "weighted: ours / goal line | median | > 10 % / > 25 % | of ours, below 5 m chords | "
           "off the line, max (mean) | "
           "driven away from the goal (mean) | turn-in-place cycles |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for v in variants:
        vt = [t for t in trials if t.variant == v]
        ok = [t for t in vt if t.success]
        if not ok:
            continue
        ours = [t.summary["path_inefficiency"] for t in ok]
        line = [t.goal_line_inefficiency(goal_m) for t in ok]
        w_ours = wmean([(t.weight, x) for t, x in zip(ok, ours)])
        w_line = wmean([(t.weight, x) for t, x in zip(ok, line)])
        motion = [t.motion() for t in ok]
        weaving = [t.below_chord_m() / t.summary["straight_line_reached_m"] for t in ok]
        turns = sum(len(t.turn_cycles()) for t in ok) / sum(len(t.cycles) for t in ok)
        out.append(f"| {v} | {len(ok)} of {len(vt)} | {pct(mean(ours))} | {pct(mean(line))} | "
                   f"{pct(w_ours)} / {pct(w_line)} | {pct(statistics.median(ours))} | "
                   f"{sum(x > 0.10 for x in ours)} / {sum(x > 0.25 for x in ours)} | "
                   f"{pct(mean(weaving))} | "
                   f"{mean([m[3] for m in motion]):.1f} m | {mean([m[2] for m in motion]):.2f} m | "
                   f"{pct(turns)} |")
    return out


def ace_distribution_table(variants, trials):
    def label(lo, hi):
        return f"≥ {lo}" if hi is None else (f"< {hi}" if lo == 0 else f"{lo}–{hi - 1}")

    head = " | ".join(f"{label(lo, hi)}: cycles / evaluations" for lo, hi in ACE_BINS)
    out = [f"| variant | cycles | mean | p50 | p90 | p99 | {head} | "
           f"tail (≥ {TAIL}): paths tried, turns in place |",
           "|---|---|---|---|---|---|" + "---|" * len(ACE_BINS) + "---|"]
    for v in variants:
        vt = [t for t in trials if t.variant == v]
        ace = sorted(a for t in vt for a in t.ace)
        total, n = sum(ace), len(ace)
        q = lambda p: ace[int(p * (n - 1))]
        cells = []
        for lo, hi in ACE_BINS:
            b = [a for a in ace if a >= lo and (hi is None or a < hi)]
            cells.append(f"{100 * len(b) / n:.1f} / {100 * sum(b) / total:.1f} %")
        tail = [c for t in vt for c in t.cycles if int(c["ace_evaluations"]) >= TAIL]
        tail_txt = "—" if not tail else (
            f"{mean([int(c['paths_evaluated']) for c in tail]):.0f}, "
            f"{pct(mean([c['maneuver'] == 'turn' for c in tail if c['outcome'] == 'path_found']))}")
        out.append(f"| {v} | {n} | {total / n:.0f} | {q(0.5)} | {q(0.9)} | {q(0.99)} | "
                   + " | ".join(cells) + f" | {tail_txt} |")
    return out


def paths_tried_table(variants, trials):
    out = ["| variant | cycles that found a path | paths ACE tried, p50 / p90 | only the "
           "first-ranked path tried | ≤ 10 paths tried | ended in a turn in place |",
           "|---|---|---|---|---|---|"]
    for v in variants:
        found = [c for t in trials if t.variant == v
                 for c in t.cycles if c["outcome"] == "path_found"]
        tried = sorted(int(c["paths_evaluated"]) for c in found)
        q = lambda p: tried[int(p * (len(tried) - 1))]
        share = lambda f: pct(sum(map(f, found)) / len(found))
        out.append(f"| {v} | {len(found)} | {q(0.5)} / {q(0.9)} | "
                   f"{share(lambda c: int(c['paths_evaluated']) == 1)} | "
                   f"{share(lambda c: int(c['paths_evaluated']) <= 10)} | "
                   f"{share(lambda c: c['maneuver'] == 'turn')} |")
    return out


def terrain_bin_table(variants, trials):
    base = variants[0]  # the campaign file's first variant (experiments.yaml: baseline)
    out = [f"| terrain | trials | {base} reached | "
           + " | ".join(f"{v} ACE / cycle" for v in variants)
           + f" | {base} cycles ≥ {TAIL} | {base} inefficiency (ours) | mean weight |",
           "|---|---|---|" + "---|" * len(variants) + "---|---|---|"]
    bins = [("slope", lo, hi, "°", 1.0) for lo, hi in SLOPE_BINS] + \
           [("cfa", lo, hi, " %", 100.0) for lo, hi in CFA_BINS]
    for key, lo, hi, unit, scale in bins:
        sel = [t for t in trials if in_bin(t.slope if key == "slope" else t.cfa, lo, hi)]
        b = [t for t in sel if t.variant == base]
        if not b:
            continue
        cyc = [a for t in b for a in t.ace]
        cells = " | ".join(f"{pooled_ace([t for t in sel if t.variant == v]):.0f}"
                           for v in variants)
        ok = [t.summary["path_inefficiency"] for t in b if t.success]
        out.append(f"| {key} {bin_name(lo, hi, unit, scale)} | {len(b)} | "
                   f"{sum(t.success for t in b)} | {cells} | "
                   f"{pct(sum(a >= TAIL for a in cyc) / len(cyc))} | {pct(mean(ok))} | "
                   f"{mean([t.weight for t in b]):.2f} |")
    return out


def slope_cap_table(variants, trials):
    out = ["| trials with slope | " + " | ".join(f"{v}: unweighted / weighted" for v in variants)
           + " |", "|---|" + "---|" * len(variants)]
    for cap in (15, 20, None):
        sel = [t for t in trials if cap is None or t.slope <= cap]
        cells = []
        for v in variants:
            vt = [t for t in sel if t.variant == v]
            cells.append(f"{pooled_ace(vt):.0f} / {pooled_ace(vt, True):.0f} ({len(vt)})")
        out.append(f"| {'all' if cap is None else f'≤ {cap}°'} | " + " | ".join(cells) + " |")
    return out


def timeout_table(variants, trials):
    by = {(t.index, t.variant): t for t in trials}
    timed_out = [t for t in trials if t.outcome == "timeout"]
    out = ["| trial | variant | CFA, slope | cycles | ACE / cycle | turn-in-place cycles | "
           "reversing / consecutive turns | turned | driven, end x | driving / turning / waiting "
           "for the plan [s] | same terrain, other variants |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for t in sorted(timed_out, key=lambda t: (variants.index(t.variant), t.index)):
        turns = t.turn_cycles()
        rev, pairs = t.reversing_turns()
        drive, turn, _, _ = t.motion()
        others = ", ".join(f"{v} {by[(t.index, v)].outcome}" for v in variants
                           if v != t.variant and (t.index, v) in by)
        out.append(f"| {t.index} | {t.variant} | {100 * t.cfa:.1f} %, {t.slope:.1f}° | "
                   f"{len(t.cycles)} | {mean(t.ace):.0f} | {len(turns)} | {rev} / {pairs} | "
                   f"{sum(abs(float(c['turn_deg'])) for c in turns):.0f}° | "
                   f"{t.summary['path_length_m']:.1f} m, {t.trajectory[-1][1]:.1f} m | "
                   f"{drive:.0f} / {turn:.0f} / {t.summary['stopped_time_s']:.0f} | {others} |")
    return out


def figure(variants, trials, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("paper_differences: needs python3-matplotlib for --figure", file=sys.stderr)
        sys.exit(3)
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 4.8))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, v in enumerate(variants):
        vt = [t for t in trials if t.variant == v]
        c = colours[k % len(colours)]
        if v in PAPER_ACE:
            for ok, marker in ((True, "o"), (False, "x")):
                s = [t for t in vt if t.success == ok]
                left.scatter([t.slope for t in s], [mean(t.ace) for t in s], color=c, marker=marker,
                             label=f"{v}, {'reached' if ok else 'failed'}")
            left.axhline(PAPER_ACE[v], color=c, ls="--", lw=1, label=f"paper, {v} ({PAPER_ACE[v]})")
        ace = sorted(a for t in vt for a in t.ace)
        total, acc, xs, ys = sum(ace), 0, [], []
        for a in ace:
            acc += a
            xs.append(a)
            ys.append(100 * acc / total)
        right.plot(xs, ys, color=c, label=v)
    left.set_yscale("log")
    left.set_xlabel("terrain slope [deg]")
    left.set_ylabel("ACE evaluations per cycle, trial mean")
    left.set_title("per trial: ACE evaluations per cycle against slope")
    left.grid(True, which="both", alpha=0.3)
    left.legend(fontsize=7)
    right.set_xscale("log")
    right.set_xlim(10, None)
    right.axvline(M, color="grey", ls=":", lw=1, label=f"M = {M}")
    right.axvline(TAIL, color="grey", ls="--", lw=1, label=f"tail ≥ {TAIL}")
    right.set_xlabel("ACE evaluations in a cycle")
    right.set_ylabel("share of all evaluations in cycles up to x [%]")
    right.set_title("where the evaluations are: cumulative share over cycles")
    right.grid(True, which="both", alpha=0.3)
    right.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main(argv):
    args, cls, fig_path = [], "complex", None
    it = iter(argv)
    for a in it:
        if a == "--class":
            cls = next(it, "")
        elif a == "--figure":
            fig_path = next(it, "")
        else:
            args.append(a)
    if len(args) != 1 or not cls or fig_path == "":
        print(__doc__.strip().split("\n\n")[1], file=sys.stderr)
        return 2
    try:
        variants, trials, goal_m = load(args[0], cls)
    except (BadInput, OSError, KeyError, ValueError) as e:
        print(f"paper_differences: {e}", file=sys.stderr)
        return 2
    n = len(trials)
    print(f"# {args[0]}: class {cls}, {n} trials that ran, {len(set(t.index for t in trials))} "
          f"terrains, goal {goal_m:g} m\n")
    sections = [("Path inefficiency, successful trials",
                 inefficiency_table(variants, trials, goal_m)),
                ("ACE evaluations per cycle, by how many a cycle needed",
                 ace_distribution_table(variants, trials)),
                ("Paths ACE tried per cycle", paths_tried_table(variants, trials)),
                ("By terrain (pooled over cycles; CFA and slope bins overlap)",
                 terrain_bin_table(variants, trials)),
                ("ACE evaluations per cycle by the steepest slope admitted (trials in brackets)",
                 slope_cap_table(variants, trials)),
                ("Trials that timed out", timeout_table(variants, trials))]
    for title, table in sections:
        print(f"## {title}\n")
        print("\n".join(table) + "\n")
    if fig_path:
        figure(variants, trials, fig_path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
