#!/usr/bin/env python3
"""Per-unit difference of two function profiles (roverpil emu --profile-functions): what the extra
work of the second run cost, per unit (docs/ace-cost.md: per ACE evaluation).

  profile_diff.py LO.tsv HI.tsv DIVISOR [ROWS]"""
import sys


def load(path):
    rows = {}
    for line in open(path):
        if line.startswith(("#", "instructions\t")):
            continue
        f = line.rstrip("\n").split("\t")
        rows[f[7]] = (int(f[0]), int(f[2]), int(f[5]))  # instructions, cycles, calls
    return rows


def main():
    lo, hi, n = load(sys.argv[1]), load(sys.argv[2]), float(sys.argv[3])
    limit = int(sys.argv[4]) if len(sys.argv) > 4 else 20
    zero = (0, 0, 0)
    diff = {k: tuple(hi.get(k, zero)[i] - lo.get(k, zero)[i] for i in range(3))
            for k in set(lo) | set(hi)}
    insn = sum(v[0] for v in diff.values())
    cyc = sum(v[1] for v in diff.values())
    print("per unit: %.1f instructions, %.1f cycles, CPI %.3f" % (insn / n, cyc / n, cyc / insn))
    print("| function | instructions | % | cycles | % | CPI | calls |")
    print("|---|---|---|---|---|---|---|")
    for name, v in sorted(diff.items(), key=lambda kv: (-kv[1][0], kv[0]))[:limit]:
        print("| %s | %.1f | %.1f | %.1f | %.1f | %.3f | %.2f |" % (
            name, v[0] / n, 100.0 * v[0] / insn, v[1] / n, 100.0 * v[1] / cyc,
            v[1] / v[0] if v[0] else 0.0, v[2] / n))


if __name__ == "__main__":
    main()
