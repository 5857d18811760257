#!/usr/bin/python3
"""Draws docs/figures/wheel_drop.png: the wheel-drop definition (docs/rover-model.md).

Side view of one wheel on a 16 deg slope with a 0.12 m ledge under its footprint. The drop is the
terrain's height range under the footprint measured along the local plane's normal (0.12 m here),
not the vertical range (the ledge plus the slope across the footprint, about 0.26 m), which would
charge the slope to the 0.35 m limit (FACTS section 2.6). Usage: tools/report/wheel_drop_figure.py [OUT.png]
"""
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

R = 0.2625  # wheel radius [m], FACTS section 3
SLOPE = math.radians(16.0)
LEDGE = 0.12  # ledge height off the plane [m]


def ground(s):
    """Height off the plane at along-plane coordinate s: a ledge from s = 0.05 on."""
    return LEDGE if s >= 0.05 else 0.0


def to_world(s, w):
    """Plane coordinates (along, off) to world (x, z)."""
    return (s * math.cos(SLOPE) - w * math.sin(SLOPE), s * math.sin(SLOPE) + w * math.cos(SLOPE))


def main(out):
    fig, ax = plt.subplots(figsize=(8, 5.2), dpi=120)
    ss = [i * 0.005 for i in range(-200, 201)]
    xs, zs = zip(*[to_world(s, ground(s)) for s in ss])
    ax.fill_between(xs, [min(zs) - 0.4] * len(xs), zs, color="#c8b89a", label="terrain")
    px, pz = zip(*[to_world(s, 0.0) for s in (ss[0], ss[-1])])
    ax.plot(px, pz, "k--", lw=1, label="local plane (2 m fit), 16°")
    # The wheel resting on the plane and against the ledge's edge: axle R off the plane, the edge
    # (at s = 0.05, LEDGE high) at distance R from the axle.
    axle_w = R
    axle_s = 0.05 - math.sqrt(R * R - (R - LEDGE) ** 2)
    cx, cz = to_world(axle_s, axle_w)
    ax.add_patch(plt.Circle((cx, cz), R, fill=False, lw=2, color="#333"))
    ax.plot([cx], [cz], "ko", ms=3)
    # Footprint: +-r along the plane under the axle.
    f0, f1 = axle_s - R, axle_s + R
    fx, fz = zip(*[to_world(s, -0.02) for s in (f0, f1)])
    ax.plot(fx, fz, color="#1f77b4", lw=5, solid_capstyle="butt", label="footprint: 2r = 0.525 m")
    # Plane-normal range.
    lo = min(ground(s) for s in ss if f0 <= s <= f1)
    hi = max(ground(s) for s in ss if f0 <= s <= f1)
    a, b = to_world(f1 + 0.05, lo), to_world(f1 + 0.05, hi)
    ax.annotate("", xy=b, xytext=a, arrowprops=dict(arrowstyle="<->", color="#d62728", lw=2))
    ax.text(b[0] + 0.03, b[1] - 0.05, f"wheel drop (along the normal)\n= {hi - lo:.2f} m",
            color="#d62728", fontsize=9)
    # Vertical range for comparison.
    zvals = [to_world(s, ground(s))[1] for s in ss if f0 <= s <= f1]
    vx = to_world(f0, 0)[0] - 0.08
    ax.annotate("", xy=(vx, max(zvals)), xytext=(vx, min(zvals)),
                arrowprops=dict(arrowstyle="<->", color="#7f7f7f", lw=2))
    ax.text(vx - 0.42, 0.5 * (max(zvals) + min(zvals)),
            f"vertical range\n= {max(zvals) - min(zvals):.2f} m\n(not used)", color="#555",
            fontsize=9)
    ax.set_xlabel("x along the slope's dip direction [m]")
    ax.set_ylabel("height z [m]")
    ax.set_title("Wheel drop: height range under the footprint, along the local plane's normal\n"
                 "(limit 0.35 m, FACTS §2.6; the same definition in ACE and in the referee)")
    ax.set_aspect("equal")
    ax.set_xlim(-0.95, 0.75)
    ax.set_ylim(-0.45, 0.6)
    ax.grid(True, lw=0.3)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "docs/figures/wheel_drop.png")
