#!/usr/bin/env python3
"""Instruction mix of the executed code between two block profiles (roverpil emu --profile-blocks),
per unit of work: e.g. per ACE evaluation from the M = 250 and M = 2250 runs (docs/ace-cost.md).

  instruction_mix.py PROGRAM LO.blocks.tsv HI.blocks.tsv DIVISOR [OBJDUMP]

Mnemonics come from the cross objdump of PROGRAM (default powerpc-linux-gnu-objdump)."""
import collections
import subprocess
import sys

CLASSES = [  # first match wins
    ("FPSCR move (mffs, mtfsf, mtfsfi, mtfsb)", ("mffs", "mtfsf", "mtfsb")),
    ("FP divide (fdiv, fdivs)", ("fdiv",)),
    ("FP multiply-add family", ("fmadd", "fmsub", "fnmadd", "fnmsub")),
    ("FP add / subtract / multiply", ("fadd", "fsub", "fmul")),
    ("FP compare / select / move / abs / round / convert",
     ("fcmp", "fsel", "fmr", "fabs", "fneg", "fnabs", "frsp", "fcti", "fres", "frsqrte")),
    ("FP load / store", ("lfd", "lfs", "stfd", "stfs", "stfiwx")),
    ("integer load", ("lbz", "lhz", "lha", "lwz", "lwbrx", "lhbrx", "lmw")),
    ("integer store", ("stb", "sth", "stw", "stmw")),
    ("branch", ("b", "bl", "blr", "bctr", "bctrl", "bdnz", "bdz", "beq", "bne", "blt", "bgt",
                "ble", "bge", "bso", "bns", "bcl", "bc", "blrl", "beqlr", "bnelr", "bltlr",
                "bgtlr", "blelr", "bgelr")),
    ("integer multiply / divide", ("mullw", "mulli", "mulhw", "divw")),
    ("SPR / CR moves", ("mflr", "mtlr", "mfctr", "mtctr", "mfcr", "mtcrf", "mfspr", "mtspr",
                        "cror", "crxor", "crnot", "creqv", "crand", "crorc", "crnor")),
]


def classify(mnemonic):
    m = mnemonic.rstrip(".+-")
    for name, prefixes in CLASSES:
        if name == "branch":
            if m in prefixes:
                return name
        elif any(m.startswith(p) for p in prefixes):
            return name
    return "integer arithmetic / logic / compare"


def mnemonics(program, objdump):
    out = subprocess.run([objdump, "-d", "--no-show-raw-insn", program], check=True,
                         capture_output=True, text=True).stdout
    table = {}
    for line in out.splitlines():
        parts = line.split("\t")
        if len(parts) >= 2 and parts[0].strip().endswith(":"):
            try:
                table[int(parts[0].strip()[:-1], 16)] = parts[1].split()[0]
            except (ValueError, IndexError):
                pass
    return table


def blocks(path):
    rows = {}
    for line in open(path):
        if line.startswith(("#", "address")):
            continue
        f = line.split("\t")
        rows[int(f[0], 16)] = (int(f[1]), int(f[2]))
    return rows


def main():
    program, lo, hi, divisor = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    objdump = sys.argv[5] if len(sys.argv) > 5 else "powerpc-linux-gnu-objdump"
    names = mnemonics(program, objdump)
    a, b = blocks(lo), blocks(hi)
    counts = collections.Counter()
    for start, (size, runs) in b.items():
        n = runs - a.get(start, (0, 0))[1]
        for i in range(size):
            counts[classify(names.get(start + 4 * i, "?"))] += n
    total = sum(counts.values())
    print("| class | per unit | share |")
    print("|---|---|---|")
    for name, n in counts.most_common():
        print("| %s | %.0f | %.1f %% |" % (name, n / divisor, 100.0 * n / total))
    print("| total | %.0f | |" % (total / divisor))


if __name__ == "__main__":
    main()
