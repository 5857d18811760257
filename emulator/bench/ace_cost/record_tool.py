#!/usr/bin/env python3
"""Edit a recorded planning cycle (.rpcy, docs/record-format.md) for the ACE cost measurements
(docs/ace-cost.md): set parameters, or resample the point cloud onto a finer grid.

  record_tool.py IN OUT [--set SECTION.FIELD=VALUE]... [--densify K]

--set changes one parameter (f64, i32 or bool field), keeping the layout.
--densify K adds, between the recorded points of the 0.05 m truth scan, bilinearly interpolated
points on a K times finer grid, so that a finer heightmap (map.cell_m < 0.05) is fully known.
"""
import argparse
import struct
import sys

SECTIONS = ["map", "terrain", "gradient", "tree", "ranking", "ace", "search", "rover", "learned"]


class Reader:
    def __init__(self, data):
        self.d, self.o = data, 0

    def take(self, fmt):
        v = struct.unpack_from(">" + fmt, self.d, self.o)
        self.o += struct.calcsize(">" + fmt)
        return v[0] if len(v) == 1 else v

    def string(self):
        n = self.d[self.o]
        s = self.d[self.o + 1:self.o + 1 + n].decode("ascii")
        self.o += 1 + n
        return s


def parse(data):
    """Returns (fields, input_offset): fields maps 'section.name' to (type, offset of value)."""
    r = Reader(data)
    assert data[:4] == b"RPCY", "not a cycle record"
    r.o = 6
    fields = {}
    for i, section in enumerate(SECTIONS):
        assert r.string() == section, "expected section " + section
        following = SECTIONS[i + 1] if i + 1 < len(SECTIONS) else "input"
        while True:
            mark = r.o
            name = r.string()
            if name == following:  # a section name where a field name would be: next section
                r.o = mark
                break
            kind = r.take("B")
            fields[section + "." + name] = (kind, r.o)
            r.o += {0: 8, 1: 4, 2: 1}.get(kind, 0)
            if kind == 3:
                r.o += 4 + 8 * struct.unpack_from(">i", data, r.o)[0]
    return fields, r.o


def set_param(data, fields, assignment):
    key, value = assignment.split("=", 1)
    if key not in fields:
        sys.exit("no parameter " + key)
    kind, off = fields[key]
    fmt = {0: ">d", 1: ">i", 2: ">B"}[kind]
    v = float(value) if kind == 0 else int(value)
    struct.pack_into(fmt, data, off, v)


def densify(data, input_off, k):
    """Points on the scan's regular grid (x, y multiples of the spacing) → a k-times finer grid."""
    r = Reader(data)
    r.o = input_off
    assert r.string() == "input"
    r.o += 7 * 8  # pose, goal, curvature
    for _ in range(r.take("I")):  # keep-out zones
        r.o += 16 * r.take("I")
    r.o += 16 * r.take("I")  # keep-in polygon
    count_off = r.o
    n = r.take("I")
    pts = [struct.unpack_from(">fff", data, r.o + 12 * i) for i in range(n)]
    xs = sorted({p[0] for p in pts})
    step = min(b - a for a, b in zip(xs, xs[1:]) if b - a > 1e-4)
    grid = {(round(p[0] / step), round(p[1] / step)): p[2] for p in pts}
    out = []
    for (i, j), z00 in grid.items():
        z10, z01, z11 = grid.get((i + 1, j)), grid.get((i, j + 1)), grid.get((i + 1, j + 1))
        for a in range(k):
            for b in range(k):
                if a == 0 and b == 0:
                    out.append((i * step, j * step, z00))
                elif None not in (z10, z01, z11):
                    u, v = a / k, b / k
                    z = (z00 * (1 - u) * (1 - v) + z10 * u * (1 - v) + z01 * (1 - u) * v +
                         z11 * u * v)
                    out.append(((i + u) * step, (j + v) * step, z))
    out.sort()
    tail = struct.pack(">I", len(out)) + b"".join(struct.pack(">fff", *p) for p in out)
    return data[:count_off] + tail


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("inp")
    ap.add_argument("out")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--densify", type=int, default=1)
    a = ap.parse_args()
    data = bytearray(open(a.inp, "rb").read())
    fields, input_off = parse(data)
    for s in a.set:
        set_param(data, fields, s)
    if a.densify > 1:
        data = densify(data, input_off, a.densify)
    open(a.out, "wb").write(data)


if __name__ == "__main__":
    main()
