#!/usr/bin/env python3
"""The ACE cost measurements of docs/ace-cost.md: per-evaluation emulated cost of ACE under machine
model and ACE parameter variants, by the difference method of docs/validation.md (one recorded
cycle planned with search.min_evaluations LO and HI; the difference isolates ACE).

  measure.py --cli roverpil-cli --flight ppc/flight/app/flight-cycle --out DIR [--only NAME]...

Writes DIR/results.json and prints a Markdown table; the runs are deterministic, so rerunning
gives the same figures. Profiles for the machine variants are written to DIR/profiles/ (every
number in them is an assumption, named in VARIANTS below)."""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = "random:cfa=0.05,slope=3,seed=4"  # docs/validation.md's benign cycle, goal (20, 0)

# name: (record edits, densify, profile overrides of rad750-200 or a profile name, timing, lo, hi)
# Overrides are assumptions for sensitivity runs, not claims about the RAD750.
VARIANTS = [
    ("baseline", [], 1, "rad750-200", "rad750", 250, 2250),
    ("timing-off (1 cycle/insn)", [], 1, "rad750-200", "off", 250, 2250),
    ("rad750-133", [], 1, "rad750-133", "rad750", 250, 2250),
    ("clock 110 MHz", [], 1, {"clock_hz": 110e6}, "rad750", 250, 2250),
    ("memory 4x (48 bus = 96 core cycles)", [], 1, {"memory_latency_bus_cycles": 48}, "rad750",
     250, 2250),
    ("memory 10x (120 bus = 240 core cycles)", [], 1, {"memory_latency_bus_cycles": 120},
     "rad750", 250, 2250),
    ("caches flushed every 1 ms (200k cycles)", [], 1, {"cache_flush_interval_cycles": 200000},
     "rad750", 250, 2250),
    ("caches flushed every 50k cycles", [], 1, {"cache_flush_interval_cycles": 50000}, "rad750",
     250, 2250),
    ("caches flushed every 10k cycles", [], 1, {"cache_flush_interval_cycles": 10000}, "rad750",
     250, 2250),
    ("L1 I+D 1 KB", [], 1, {"l1i": {"size_bytes": 1024}, "l1d": {"size_bytes": 1024}}, "rad750",
     250, 2250),
    ("L1 I+D 256 B + memory 10x", [], 1,
     {"l1i": {"size_bytes": 256}, "l1d": {"size_bytes": 256}, "memory_latency_bus_cycles": 120},
     "rad750", 250, 2250),
    ("L1 I+D 256 B (one set: nearly no cache)", [], 1,
     {"l1i": {"size_bytes": 256}, "l1d": {"size_bytes": 256}}, "rad750", 250, 2250),
    ("mispredict 8 cycles", [], 1, {"mispredict_refetch_cycles": 8}, "rad750", 250, 2250),
    ("pessimistic machine: 133 MHz, memory 4x, flush every 1 ms", [], 1,
     {"clock_hz": 133e6, "memory_latency_bus_cycles": 48, "cache_flush_interval_cycles": 133000},
     "rad750", 250, 2250),
    ("pessimistic machine + map 0.05 m", ["map.cell_m=0.05", "map.size_cells=320"], 1,
     {"clock_hz": 133e6, "memory_latency_bus_cycles": 48, "cache_flush_interval_cycles": 133000},
     "rad750", 250, 1250),
    ("map 0.05 m (320 cells)", ["map.cell_m=0.05", "map.size_cells=320"], 1, "rad750-200",
     "rad750", 250, 1250),
    ("map 0.025 m (640 cells)", ["map.cell_m=0.025", "map.size_cells=640"], 2, "rad750-200",
     "rad750", 250, 750),
    ("belly patches 0.125 m (192)", ["ace.belly_patch_m=0.125"], 1, "rad750-200", "rad750", 250,
     2250),
]


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, **kw)


def write_profile(out, name, spec):
    if isinstance(spec, str):
        return spec
    base = json.load(open(os.path.join(HERE, "..", "..", "timing", "profiles", "rad750-200.json")))
    for key, value in spec.items():
        if isinstance(value, dict):
            for k, v in value.items():
                base[key][k] = {"value": v, "source": "assumption: sensitivity run"}
        else:
            base[key] = {"value": value, "source": "assumption: sensitivity run"}
    base["description"] = "docs/ace-cost.md sensitivity run: " + name
    path = os.path.join(out, "profiles", "".join(c if c.isalnum() else "_" for c in name) + ".json")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    json.dump(base, open(path, "w"), indent=1)
    return path


def one_run(a, record, profile, timing, tag):
    stats, prof = tag + ".stats.json", tag + ".functions.tsv"
    with open(tag + ".out.json", "w") as out:
        run([a.cli, "emu", "--profile", profile, "--timing", timing, "--stats", stats,
             "--profile-functions", prof, a.flight, record, "--clock", "monotonic"], stdout=out)
    s = json.load(open(stats))
    report = json.load(open(tag + ".out.json"))
    return {"instructions": s["instructions"], "cycles": s["cycles"], "clock_hz": s["clock_hz"],
            "dcache_misses": s["dcache_misses"], "icache_misses": s["icache_misses"],
            "branch_mispredicts": s["branch_mispredicts"],
            "evaluations": report["ace_evaluations"], "verdicts": report["ace_verdicts"],
            "phase_seconds": report["phase_seconds"], "functions": prof}


def variant(a, base, spec):
    name, edits, densify, profile, timing, lo, hi = spec
    slug = os.path.join(a.out, "".join(c if c.isalnum() else "_" for c in name))
    profile = write_profile(a.out, name, profile)
    runs = {}
    for m in (lo, hi):
        record = "%s.m%d.rpcy" % (slug, m)
        run([sys.executable, os.path.join(HERE, "record_tool.py"), base, record, "--set",
             "search.min_evaluations=%d" % m, "--densify", str(densify)] +
            sum([["--set", e] for e in edits], []))
        runs[m] = one_run(a, record, profile, timing, "%s.m%d" % (slug, m))
    n = runs[hi]["evaluations"] - runs[lo]["evaluations"]
    per = lambda k: (runs[hi][k] - runs[lo][k]) / n
    return {"name": name, "evaluations_lo": runs[lo]["evaluations"],
            "evaluations_hi": runs[hi]["evaluations"], "instructions": per("instructions"),
            "cycles": per("cycles"), "ms": 1e3 * per("cycles") / runs[hi]["clock_hz"],
            "dcache_misses": per("dcache_misses"), "icache_misses": per("icache_misses"),
            "mispredicts": per("branch_mispredicts"),
            "cycle_s_lo": runs[lo]["cycles"] / runs[lo]["clock_hz"],
            "phase_seconds_lo": runs[lo]["phase_seconds"], "verdicts_hi": runs[hi]["verdicts"],
            "functions": [runs[lo]["functions"], runs[hi]["functions"]]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--flight", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--only", action="append")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    base = os.path.join(a.out, "base.rpcy")
    run([a.cli, "plan", "--terrain", SCENE, "--goal", "20,0", "--record", base],
        stdout=subprocess.DEVNULL)
    results = [variant(a, base, v) for v in VARIANTS if not a.only or v[0] in a.only]
    json.dump(results, open(os.path.join(a.out, "results.json"), "w"), indent=1)
    print("| variant | evaluations (lo/hi) | instructions / eval | cycles / eval | CPI | "
          "D-miss / eval | I-miss / eval | ms / eval | cycle at M=250 |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in results:
        print("| %s | %d / %d | %.1f k | %.1f k | %.2f | %.1f | %.1f | %.2f | %.2f s |" % (
            r["name"], r["evaluations_lo"], r["evaluations_hi"], r["instructions"] / 1e3,
            r["cycles"] / 1e3, r["cycles"] / r["instructions"], r["dcache_misses"],
            r["icache_misses"], r["ms"], r["cycle_s_lo"]))


if __name__ == "__main__":
    main()
