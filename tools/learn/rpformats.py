"""Readers and writers of the learned heuristic's files (docs/learned.md).

Dataset terrain files (.rpds, written by `roverpil dataset`), model files (.rplh, read by the
flight at boot) and golden files (.rpgl, read by the flight's ctest golden check). Every format is
big-endian with a trailing CRC-32 (IEEE, zlib.crc32) over everything before it.
"""
import struct
import zlib

import numpy as np

DATASET_MAGIC = b"RPDS"
DATASET_VERSION = 1
MODEL_MAGIC = b"RPLH"
MODEL_VERSION = 2  # 2: the ACE revision after the ACE hash
MODEL_ARCHITECTURE = "unet3"
GOLDEN_MAGIC = b"RPGL"
GOLDEN_VERSION = 1
HEADINGS = 8
VERDICT_SAFE = 0
VERDICT_UNKNOWN = 1  # too little of a wheel box or of the belly is mapped: masked in training


class FormatError(Exception):
    pass


class _Reader:
    def __init__(self, data, path):
        self.data, self.pos, self.path = data, 0, path

    def take(self, n):
        if self.pos + n > len(self.data):
            raise FormatError(f"{self.path}: truncated at byte {self.pos}")
        b = self.data[self.pos:self.pos + n]
        self.pos += n
        return b

    def unpack(self, fmt):
        return struct.unpack(">" + fmt, self.take(struct.calcsize(">" + fmt)))

    def string(self):
        (n,) = self.unpack("B")
        return self.take(n).decode("ascii")

    def array(self, dtype, count):
        return np.frombuffer(self.take(np.dtype(dtype).itemsize * count), dtype=dtype, count=count)


def _check_crc(data, path):
    if len(data) < 8:
        raise FormatError(f"{path}: too short")
    (stored,) = struct.unpack(">I", data[-4:])
    if zlib.crc32(data[:-4]) & 0xFFFFFFFF != stored:
        raise FormatError(f"{path}: CRC mismatch (damaged or truncated)")


def read_terrain(path):
    """One terrain's samples: dict with its header and lists of heights / verdicts arrays."""
    with open(path, "rb") as f:
        data = f.read()
    _check_crc(data, path)
    r = _Reader(data[:-4], path)
    if r.take(4) != DATASET_MAGIC:
        raise FormatError(f"{path}: not a dataset terrain file (bad magic)")
    (version,) = r.unpack("H")
    if version != DATASET_VERSION:
        raise FormatError(f"{path}: version {version}, this reader reads {DATASET_VERSION}")
    t = {"path": path}
    (t["ace_hash"],) = r.unpack("I")
    t["name"], t["class"], t["terrain"] = r.string(), r.string(), r.string()
    t["seed"], t["cfa"], t["slope_deg"], split = r.unpack("QddB")
    t["validation"] = split == 1
    t["map_cells"], t["cell_m"], t["grid"], headings, t["run_cycles"], count = r.unpack("HdHBIH")
    if headings != HEADINGS or t["map_cells"] != 2 * t["grid"]:
        raise FormatError(f"{path}: {headings} headings, map {t['map_cells']}, grid {t['grid']}")
    n, g = t["map_cells"], t["grid"]
    t["samples"] = []
    for _ in range(count):
        s = {}
        s["cycle"], x, y, h, s["map_min_x"], s["map_min_y"] = r.unpack("Iddddd")
        s["plan_from"] = (x, y, h)
        s["heights"] = r.array(">f4", n * n).astype(np.float32).reshape(n, n)
        s["verdicts"] = r.array("u1", HEADINGS * g * g).reshape(HEADINGS, g, g).copy()
        t["samples"].append(s)
    if r.pos != len(r.data):
        raise FormatError(f"{path}: {len(r.data) - r.pos} unexpected bytes after the samples")
    return t


def fit_map_plane(heights, cell_m):
    """The heightmap's least-squares plane (z0, slope_x, slope_y) over its known cells, as
    flight/learned/learned.cpp fit_map_plane: coordinates in metres from the map's centre; level
    through the mean height when fewer than 3 cells are known or they lie in a line."""
    n = heights.shape[0]
    known = ~np.isnan(heights)
    if not known.any():
        return 0.0, 0.0, 0.0
    iy, ix = np.nonzero(known)
    c = 0.5 * (n - 1)
    a = np.stack([np.ones(ix.size), (ix - c) * cell_m, (iy - c) * cell_m], axis=1)
    z = heights[known].astype(np.float64)
    ata, atz = a.T @ a, a.T @ z
    if ix.size < 3 or np.linalg.matrix_rank(ata) < 3:
        return float(z.sum() / z.size), 0.0, 0.0
    z0, sx, sy = np.linalg.solve(ata, atz)
    return float(z0), float(sx), float(sy)


def prepare_input(heights, height_scale_m, cell_m):
    """The network input, exactly as flight/learned/learned.cpp prepare_input builds it.

    heights: (n, n) float32, row-major from the south-west (rows +y), NaN unknown.
    Returns (10, n/2, n/2) float32: 4 sub-cell heights off the map's plane, (z - plane) / scale,
    0 unknown; then 4 known masks; then the plane's slopes dz/dx, dz/dy (constant planes);
    sub-cell s = 2 * (row parity) + (column parity).
    """
    n = heights.shape[0]
    g = n // 2
    known = ~np.isnan(heights)
    z0, sx, sy = fit_map_plane(heights, cell_m)
    c = 0.5 * (n - 1)
    iy, ix = np.mgrid[0:n, 0:n]
    plane = z0 + sx * ((ix - c) * cell_m) + sy * ((iy - c) * cell_m)
    z = np.where(known, (heights.astype(np.float64) - plane) / height_scale_m, 0.0)
    z = z.astype(np.float32)
    blocks = z.reshape(g, 2, g, 2).transpose(1, 3, 0, 2).reshape(4, g, g)
    masks = known.reshape(g, 2, g, 2).transpose(1, 3, 0, 2).reshape(4, g, g).astype(np.float32)
    slopes = np.stack([np.full((g, g), sx, np.float32), np.full((g, g), sy, np.float32)])
    return np.concatenate([blocks, masks, slopes], axis=0)


def labels_of(verdicts):
    """(target, mask): target 1 where ACE found the pose infeasible; unknown terrain masked."""
    target = ((verdicts != VERDICT_SAFE) & (verdicts != VERDICT_UNKNOWN)).astype(np.float32)
    mask = (verdicts != VERDICT_UNKNOWN).astype(np.float32)
    return target, mask


def _put_string(out, s):
    b = s.encode("ascii")
    out += struct.pack(">B", len(b)) + b


def write_model(path, tensors, grid, widths, height_scale_m, cell_m, map_cells, ace_hash,
                ace_revision):
    """tensors: list of (name, float32 array) in the flight's order (unet.py TENSOR_ORDER)."""
    out = bytearray(MODEL_MAGIC)
    out += struct.pack(">H", MODEL_VERSION)
    _put_string(out, MODEL_ARCHITECTURE)
    out += struct.pack(">HHHHfdHIHI", grid, *widths, height_scale_m, cell_m, map_cells, ace_hash,
                       ace_revision, len(tensors))
    for name, a in tensors:
        _put_string(out, name)
        flat = np.ascontiguousarray(a, dtype=np.float32).reshape(-1)
        out += struct.pack(">I", flat.size) + flat.astype(">f4").tobytes()
    out += struct.pack(">I", zlib.crc32(bytes(out)) & 0xFFFFFFFF)
    _write_atomically(path, bytes(out))


def write_golden(path, heights, logits):
    """A raw heightmap and PyTorch's logits for it: flight/learned's ctest golden check."""
    n = heights.shape[0]
    out = bytearray(GOLDEN_MAGIC)
    out += struct.pack(">HHH", GOLDEN_VERSION, n, logits.shape[-1])
    out += np.ascontiguousarray(heights, dtype=">f4").tobytes()
    out += np.ascontiguousarray(logits, dtype=">f4").tobytes()
    out += struct.pack(">I", zlib.crc32(bytes(out)) & 0xFFFFFFFF)
    _write_atomically(path, bytes(out))


def _write_atomically(path, data):
    tmp = path + ".partial"
    with open(tmp, "wb") as f:
        f.write(data)
    import os

    os.replace(tmp, path)


def read_model(path):
    """The weight file back: (header dict, list of (name, float32 array))."""
    with open(path, "rb") as f:
        data = f.read()
    _check_crc(data, path)
    r = _Reader(data[:-4], path)
    if r.take(4) != MODEL_MAGIC:
        raise FormatError(f"{path}: not a model file (bad magic)")
    (version,) = r.unpack("H")
    if version != MODEL_VERSION:
        raise FormatError(f"{path}: version {version}, this reader reads {MODEL_VERSION}")
    h = {"architecture": r.string()}
    (grid, w0, w1, w2, h["height_scale_m"], h["cell_m"], h["map_cells"], h["ace_hash"],
     h["ace_revision"], count) = r.unpack("HHHHfdHIHI")
    h["grid"], h["widths"] = grid, (w0, w1, w2)
    tensors = []
    for _ in range(count):
        name = r.string()
        (n,) = r.unpack("I")
        tensors.append((name, r.array(">f4", n).astype(np.float32)))
    return h, tensors
