#!/usr/bin/python3
"""roverpil report: the paper's experiment figure for a campaign folder.

    report.py CAMPAIGN_DIR OUT_DIR [--paper]

Reads CAMPAIGN_DIR/campaign.json and trials.csv (tools/campaign/results.cpp writes both) and
writes OUT_DIR/CLASS.png, one figure per terrain class, and OUT_DIR/report.md with the tables.
Per class and variant: success rate, path inefficiency, ACE evaluations per cycle, overthink by
ACE count (> 275 evaluations) and by time (the rover stopped waiting for the plan), and the
planning time per cycle, each with its 95 % interval:
  - success: the Wilson score interval (campaign.json, unweighted);
  - path inefficiency: mean over the successful trials +- t(0.975, n-1) s / sqrt(n);
  - per-cycle quantities (ACE evaluations, overthink rates, planning time): pooled over cycles
    as the paper's rates are (sum over trials / sum of cycles), with the ratio estimator's
    standard error clustered by trial (cycles of one trial are not independent), times
    t(0.975, n-1) for n trials.
With --paper the paper's numbers (FACTS.md section 1: complex terrain, n = 780, weighted over
the class) are drawn beside ours for the variants that match one of its experiments.
Exit 0 written, 2 bad input (no campaign there), 3 matplotlib missing.
"""
import csv
import json
import math
import os
import sys

# The paper's Figure "ExperimentsFig" as its text gives it (FACTS.md section 1). Keys: (heuristic,
# tree, first feasible). Values per class; None where the paper gives no number. Success MOEs are
# the paper's n = 780 binomial margins; the paper states 2.8 points for inefficiency and 2.5 for
# overthink (gradient vs baseline) and 3.1 for exp. 3's success.
PAPER = {
    ("none", "baseline", False): {
        "label": "baseline",
        "complex": {"success": 0.699, "inefficiency": 0.254, "overthink_ace": 0.200, "ace": 377},
        "benign": {"ace": 275},
    },
    ("gradient", "baseline", False): {
        "label": "exp. 1 gradient",
        "complex": {"success": 0.671, "inefficiency": 0.199, "overthink_ace": 0.142},
    },
    ("learned", "baseline", False): {
        "label": "exp. 1 learned",
        "complex": {"success": 0.725, "inefficiency": 0.204, "overthink_ace": 0.071},
    },
    ("gradient", "baseline", True): {
        "label": "exp. 2 gradient",
        "complex": {"success": 0.631, "ace": 156},
    },
    ("learned", "baseline", True): {
        "label": "exp. 2 learned",
        "complex": {"success": 0.693, "ace": 90},
        "benign": {"ace": 39},
    },
    # Experiments 3 and 4 ran the learned heuristic; a gradient variant is shown beside them
    # with a note, since the paper has no gradient run of either tree.
    ("learned", "broad", True): {
        "label": "exp. 3 learned, broad",
        "complex": {"success": 0.739, "inefficiency": 0.176},
    },
    ("learned", "deep", True): {
        "label": "exp. 4 learned, deep",
        "complex": {"success": 0.599},
    },
}
PAPER_N = 780

# t quantiles at 0.975 for small samples (above 30 the normal 1.96 is within 4 %).
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
        2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
        2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


class BadInput(Exception):
    pass


def t975(df):
    return T975[df - 1] if 1 <= df <= len(T975) else 1.96


def paper_entry(settings):
    """The paper's numbers for a variant, and a note when they are a near match only."""
    first = bool(settings.get("first_feasible")) or settings.get("min_evaluations", 250) == 0
    key = (settings.get("heuristic"), settings.get("tree"), first)
    if key in PAPER:
        return PAPER[key], ""
    if key[1] in ("broad", "deep"):
        near = ("learned", key[1], True)
        return PAPER[near], "the paper ran this tree with the learned heuristic"
    return None, ""


def mean_ci(values):
    n = len(values)
    if n == 0:
        return None, None
    m = sum(values) / n
    if n == 1:
        return m, None
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    return m, t975(n - 1) * sd / math.sqrt(n)


def pooled_ci(rows, column):
    """Per-cycle mean pooled over trials, and its 95 % half-width (ratio estimator, trials as
    clusters)."""
    pairs = [(float(r[column]) * int(r["cycles"]), int(r["cycles"])) for r in rows
             if int(r["cycles"]) > 0]
    c = sum(p[1] for p in pairs)
    if c == 0:
        return None, None
    ratio = sum(p[0] for p in pairs) / c
    n = len(pairs)
    if n < 2:
        return ratio, None
    var = n / (n - 1) * sum((y - ratio * x) ** 2 for y, x in pairs) / c ** 2
    return ratio, t975(n - 1) * math.sqrt(var)


def load(campaign_dir):
    jpath = os.path.join(campaign_dir, "campaign.json")
    cpath = os.path.join(campaign_dir, "trials.csv")
    for p in (jpath, cpath):
        if not os.path.isfile(p):
            raise BadInput(f"{p}: no such file (is {campaign_dir} a campaign folder? "
                           "roverpil campaign FILE --collect writes it)")
    try:
        with open(jpath) as f:
            campaign = json.load(f)
        with open(cpath, newline="") as f:
            rows = list(csv.DictReader(f))
    except (ValueError, csv.Error) as e:
        raise BadInput(f"{campaign_dir}: unreadable campaign results: {e}")
    for key in ("campaign", "results", "flight"):
        if key not in campaign:
            raise BadInput(f"{jpath}: key '{key}' missing")
    return campaign, rows


def metrics(campaign, rows, cls, variant):
    """Ours for one class and variant: {metric: (value, half-width or None)}."""
    agg = campaign["results"][cls][variant]
    ran = [r for r in rows if r["class"] == cls and r["variant"] == variant
           and r["outcome"] != "not_run"]
    if not ran:  # nothing to show: no bar, rather than a 0 % with a [0, 100] interval
        return {key: (None, None) for key, _, _ in PANELS}, agg
    un = agg["unweighted"]
    lo, hi = un["success_ci95"]
    m = {"success": (un["success_rate"], (un["success_rate"] - lo, hi - un["success_rate"]))}
    ineff = [float(r["path_inefficiency"]) for r in ran if r["outcome"] == "reached_goal"
             and r["path_inefficiency"] != ""]
    m["inefficiency"] = mean_ci(ineff)
    m["ace"] = pooled_ci(ran, "ace_evaluations_mean")
    m["overthink_ace"] = pooled_ci(ran, "overthink_rate_ace")
    m["overthink_time"] = pooled_ci(ran, "overthink_rate_time")
    m["planning"] = pooled_ci(ran, "planning_mean_s") if ran and "planning_mean_s" in ran[0] \
        else (None, None)
    return m, agg


PANELS = [
    ("success", "success rate [%]", 100),
    ("inefficiency", "path inefficiency [%]", 100),
    ("ace", "ACE evaluations per cycle", 1),
    ("overthink_ace", "overthink by ACE count (> 275) [%]", 100),
    ("overthink_time", "overthink by time [%]", 100),
    ("planning", "planning time per cycle [s]", 1),
]


def figure(campaign, rows, cls, variants, with_paper, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    clock = ("emulated RAD750 time" if campaign.get("planning_clock") == "emulated"
             else "ACE-count clock, native flight")
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.8))
    xs = list(range(len(variants)))
    drawn = set()
    for ax, (key, label, scale) in zip(axes.flat, PANELS):
        for x, v in zip(xs, variants):
            m, agg = metrics(campaign, rows, cls, v)
            val, err = m[key]
            if agg["trials_run"] == 0:
                ax.annotate("none ran", (x, 0), textcoords="offset points", xytext=(0, 4),
                            ha="center", fontsize=7, color="gray", rotation=90)
            if val is not None:
                yerr = None
                if err is not None:
                    e = err if isinstance(err, tuple) else (min(err, val), err)
                    yerr = [[e[0] * scale], [e[1] * scale]]
                ax.bar(x, val * scale, width=0.6, color="tab:blue", alpha=0.8)
                ax.errorbar(x, val * scale, yerr=yerr, fmt="none", ecolor="black", capsize=4)
                # The value beside its interval's line, just above the bar.
                ax.annotate(f"{val * scale:.{0 if key == 'ace' else 1}f}", (x, val * scale),
                            textcoords="offset points", xytext=(-3, 2), ha="right",
                            fontsize=7)
                drawn.add("ours")
            if with_paper:
                entry, note = paper_entry(campaign.get("variants", {}).get(v, {}))
                pv = (entry or {}).get(cls, {}).get(key)
                if pv is not None:
                    perr = None
                    if key == "success":
                        perr = 1.96 * math.sqrt(pv * (1 - pv) / PAPER_N) * scale
                    ax.errorbar(x + 0.36, pv * scale, yerr=perr, fmt="D",
                                color="white" if note else "tab:red",
                                markeredgecolor="tab:red", ecolor="tab:red", capsize=3)
                    drawn.add("paper_near" if note else "paper")
        if key == "overthink_time":
            label = f"overthink by time [%]\n({clock})"
        if key == "planning":
            label = f"planning time per cycle [s]\n({clock})"
        ax.set_ylabel(label)
        ax.set_xticks(xs)
        ax.set_xticklabels(variants, rotation=35, ha="right", rotation_mode="anchor")
        ax.set_xlim(-0.6, len(variants) - 0.1)
        lo, hi = ax.get_ylim()
        if scale == 100:
            ax.set_ylim(0, max(5.0, min(110.0, hi * 1.08)))
        else:
            ax.set_ylim(0, hi * 1.08 if hi > 0 else 1)
        ax.grid(axis="y", alpha=0.3)
    handles = [Patch(color="tab:blue", alpha=0.8, label="ours (unweighted)"),
               Line2D([], [], color="black", marker="_", markersize=10, linestyle="-",
                      label="95 % interval")]
    if "paper" in drawn:
        handles.append(Line2D([], [], color="tab:red", marker="D", linestyle="none",
                              label=f"paper (FACTS §1; weighted, n = {PAPER_N})"))
    if "paper_near" in drawn:
        handles.append(Line2D([], [], color="white", markeredgecolor="tab:red", marker="D",
                              linestyle="none", label="paper, same tree with its learned heuristic"))
    fig.legend(handles=handles, loc="upper center", ncol=len(handles), fontsize=8,
               bbox_to_anchor=(0.5, 0.955), frameon=False)
    n_run = sum(campaign["results"][cls][v]["trials_run"] for v in variants)
    n_all = sum(campaign["results"][cls][v]["trials"] for v in variants)
    fig.suptitle(f"campaign {campaign['campaign']}: {cls} terrain, {n_run} of {n_all} trials ran "
                 f"({campaign.get('goal_m', '?'):g} m goals, {campaign['flight']} flight)",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


def pct(v, err=None):
    if v is None:
        return "—"
    if err is None:
        return f"{100 * v:.1f} %"
    if isinstance(err, tuple):
        return f"{100 * v:.1f} % [{100 * (v - err[0]):.1f}, {100 * (v + err[1]):.1f}]"
    return f"{100 * v:.1f} ± {100 * err:.1f} %"


def num(v, err=None, digits=0, unit=""):
    if v is None:
        return "—"
    return f"{v:.{digits}f}" + (f" ± {err:.{digits}f}" if err is not None else "") + unit


def markdown(campaign, rows, campaign_dir, variants_by_class, with_paper, pngs):
    clock = ("emulated RAD750 seconds" if campaign.get("planning_clock") == "emulated"
             else "the ACE-count clock (15 ms × evaluations + 0.5 s; native flight)")
    where = ("Slurm (" + ", ".join(sorted(os.listdir(os.path.join(campaign_dir, "slurm")))) + ")"
             if os.path.isdir(os.path.join(campaign_dir, "slurm")) else "this machine's pool")
    lines = [
        f"# Campaign {campaign['campaign']}",
        "",
        f"- folder: `{campaign_dir}` (trials under `trials/`, one scenario file and one run "
        "folder each)",
        f"- trials: {campaign.get('trials_run', '?')} of {campaign.get('trials', '?')} ran"
        + ("" if campaign.get("complete", True) else
           f"; **incomplete**: {campaign.get('trials_not_run')} did not run (not counted as "
           "failures; rerun the campaign into the same folder to resume)"),
        f"- ran by: {where}",
        f"- flight: {campaign['flight']}; planning time and overthink by time in {clock}",
        f"- goal {campaign.get('goal_m')} m, seed {campaign.get('seed')}",
        "",
        "Intervals are 95 %: Wilson for the success rate, t for the mean inefficiency of the "
        "successful trials, and for the per-cycle quantities (pooled over all cycles, as the "
        "paper's rates) the ratio estimator's standard error with trials as clusters. "
        "Unweighted; the weighted means (terrain weights, docs/validation.md) follow each table.",
    ]
    waiting = [c for c in campaign["results"] if c not in variants_by_class]
    if waiting:
        lines += ["", f"No trial of {', '.join(waiting)} has run yet."]
    for cls, variants in variants_by_class.items():
        lines += ["", f"## {cls}", "", f"![{cls}]({os.path.basename(pngs[cls])})", ""]
        head = ("| variant | trials run | success | inefficiency | ACE / cycle | overthink ACE > 275 "
                "| overthink by time | planning / cycle |")
        lines += [head, "|" + "---|" * 8]
        weighted = []
        for v in variants:
            m, agg = metrics(campaign, rows, cls, v)
            lines.append(
                f"| {v} | {agg['trials_run']} of {agg['trials']} | {pct(*m['success'])} | "
                f"{pct(*m['inefficiency'])} | {num(*m['ace'])} | {pct(*m['overthink_ace'])} | "
                f"{pct(*m['overthink_time'])} | {num(*m['planning'], digits=2, unit=' s')} |")
            w = agg["weighted"]
            if agg["trials_run"] == 0:
                weighted.append(f"| {v} | 0 |" + " — |" * 5)
                continue
            lo, hi = w["success_ci95"]
            weighted.append(
                f"| {v} | {w['effective_trials']:.1f} | {pct(w['success_rate'])} [{100 * lo:.1f}, "
                f"{100 * hi:.1f}] | {pct(w['path_inefficiency_mean'])} | "
                f"{num(w['ace_evaluations_mean'])} | {pct(w['overthink_rate_ace'])} | "
                f"{pct(w['overthink_rate_time'])} |")
        lines += ["", "Weighted:", "",
                  "| variant | effective trials | success | inefficiency | ACE / cycle | "
                  "overthink ACE | overthink by time |", "|" + "---|" * 7] + weighted
        if with_paper:
            paper_rows = []
            for v in variants:
                entry, note = paper_entry(campaign.get("variants", {}).get(v, {}))
                p = (entry or {}).get(cls)
                if not p:
                    continue
                paper_rows.append(
                    f"| {v} | {entry['label']}{' (' + note + ')' if note else ''} | "
                    f"{pct(p.get('success'))} | {pct(p.get('inefficiency'))} | "
                    f"{num(p.get('ace'))} | {pct(p.get('overthink_ace'))} |")
            if paper_rows:
                lines += ["", f"The paper (FACTS.md §1; {cls} terrain, weighted, n = {PAPER_N} "
                          "complex trials a simulation):", "",
                          "| ours | paper's | success | inefficiency | ACE / cycle | overthink |",
                          "|" + "---|" * 6] + paper_rows
    return "\n".join(lines) + "\n"


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    with_paper = "--paper" in argv[1:]
    if len(args) != 2:
        print("usage: report.py CAMPAIGN_DIR OUT_DIR [--paper]", file=sys.stderr)
        return 2
    campaign_dir, out_dir = args
    try:
        campaign, rows = load(campaign_dir)
    except BadInput as e:
        print(f"roverpil report: {e}", file=sys.stderr)
        return 2
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("roverpil report: python3-matplotlib is not installed (./roverpil setup)",
              file=sys.stderr)
        return 3
    os.makedirs(out_dir, exist_ok=True)
    # A class none of whose trials has run yet (an interrupted campaign) gets no figure.
    variants_by_class = {cls: list(vs.keys()) for cls, vs in campaign["results"].items()
                         if any(agg["trials_run"] > 0 for agg in vs.values())}
    if not variants_by_class:
        print(f"roverpil report: {campaign_dir}: no trial has run yet", file=sys.stderr)
        return 2
    pngs = {}
    for cls, variants in variants_by_class.items():
        pngs[cls] = os.path.join(out_dir, f"{cls}.png")
        figure(campaign, rows, cls, variants, with_paper, pngs[cls] + ".partial.png")
        os.replace(pngs[cls] + ".partial.png", pngs[cls])
    md = os.path.join(out_dir, "report.md")
    with open(md + ".partial", "w") as f:
        f.write(markdown(campaign, rows, campaign_dir, variants_by_class, with_paper, pngs))
    os.replace(md + ".partial", md)
    print(f"wrote {md} and {', '.join(pngs[c] for c in variants_by_class)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
