#!/usr/bin/python3
"""Figures of the learned heuristic (docs/learned.md), matplotlib:

  figures.py curve MODEL.json OUT.png
      the per-epoch training curve: losses, and validation accuracy / recall / precision / AUC
  figures.py channels MODEL.rplh TERRAIN.rpds OUT.png [--sample K]
      one dataset heightmap, the 8 predicted heading channels and ACE's own verdicts beside them
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import torch  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rpformats  # noqa: E402
from unet import UNet3  # noqa: E402


def curve(meta_path, out):
    m = json.load(open(meta_path))
    c = m["curve"]
    ep = [r["epoch"] for r in c]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    a.plot(ep, [r["train_loss"] for r in c], "o-", label="training (masked BCE, crops)")
    if "val_loss" in c[0]:
        a.plot(ep, [r["val_loss"] for r in c], "s-", label="validation (whole maps)")
    a.set_xlabel("epoch")
    a.set_ylabel("loss (binary cross-entropy per labelled cell)")
    a.set_title("loss")
    a.grid(alpha=0.3)
    a.legend()
    if "val_accuracy" in c[0]:
        for key, label in (("val_accuracy", "accuracy"), ("val_recall", "recall (infeasible)"),
                           ("val_precision", "precision (infeasible)"), ("val_auc", "AUC")):
            b.plot(ep, [100 * (r[key] or 0) for r in c], "o-", label=label)
        majority = 100 * (1 - m["validation"]["infeasible_fraction"])
        b.axhline(majority, color="grey", ls="--", label=f"all-safe predictor ({majority:.1f} %)")
        b.axhline(95.3, color="k", ls=":", label="paper's validation accuracy (95.3 %)")
    b.set_xlabel("epoch")
    b.set_ylabel("validation [%]")
    b.set_ylim(0, 100)
    b.set_title(f"validation, {m['dataset']['terrains_validation']} terrains "
                f"({m['dataset']['samples_validation']} maps)")
    b.grid(alpha=0.3)
    b.legend(fontsize=8, loc="lower right")
    fig.suptitle(f"learned heuristic training: {m['dataset']['samples_train']} maps from "
                 f"{m['dataset']['terrains_train']} terrains, {m['training_wall_s']:.0f} s wall")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def channels(model_path, terrain_path, out, k):
    h, tensors = rpformats.read_model(model_path)
    net = UNet3(h["widths"])
    net.load_state_dict({n: torch.from_numpy(a.reshape(p.shape))
                         for (n, a), p in zip(tensors, net.state_dict().values())})
    net.eval()
    t = rpformats.read_terrain(terrain_path)
    s = t["samples"][k]
    x = rpformats.prepare_input(s["heights"], h["height_scale_m"], t["cell_m"])
    with torch.no_grad():
        p = torch.sigmoid(net(torch.from_numpy(x[None])))[0].numpy()
    target, mask = rpformats.labels_of(s["verdicts"])
    n, cell = t["map_cells"], t["cell_m"]
    ext = [s["map_min_x"], s["map_min_x"] + n * cell, s["map_min_y"], s["map_min_y"] + n * cell]
    fig, axes = plt.subplots(2, 9, figsize=(24, 6.2), constrained_layout=True)
    ticks_x = np.round(np.linspace(ext[0], ext[1], 3))
    ticks_y = np.round(np.linspace(ext[2], ext[3], 3))
    for ax in axes.ravel():
        ax.set_xticks(ticks_x)
        ax.set_yticks(ticks_y)
        ax.tick_params(labelsize=7)
    ax = axes[0, 0]
    im = ax.imshow(s["heights"], origin="lower", extent=ext, cmap="viridis")
    ax.set_title("heightmap (white: unknown)", fontsize=9)
    ax.set_xlabel("x [m]", fontsize=8)
    ax.set_ylabel("y [m]", fontsize=8)
    fig.colorbar(im, ax=ax, fraction=0.046, label="height [m]")
    cmap = plt.get_cmap("inferno").copy()
    cmap.set_bad((0.55, 0.55, 0.55))
    for j in range(8):
        ax = axes[0, j + 1]
        ax.imshow(np.where(mask[j] > 0, target[j], np.nan), origin="lower", extent=ext,
                  cmap=cmap, vmin=0, vmax=1)
        ax.set_title(f"ACE infeasible, heading {45 * j}°", fontsize=9)
        ax = axes[1, j + 1]
        ax.imshow(np.where(mask[j] > 0, p[j], np.nan), origin="lower", extent=ext, cmap=cmap,
                  vmin=0, vmax=1)
        ax.set_title(f"predicted P, heading {45 * j}°", fontsize=9)
        ax.set_xlabel("x [m]", fontsize=8)
    axes[1, 0].axis("off")
    axes[1, 0].text(0.0, 0.5, "top: ACE's verdicts\n(1 infeasible, 0 safe)\nbottom: the network's\n"
                    "P(infeasible)\ngrey: unknown terrain\n(masked)", fontsize=9, va="center")
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, 1))
    fig.colorbar(sm, ax=axes[:, 8], fraction=0.05, label="label / probability")
    fig.suptitle(f"{t['name']} ({t['terrain']}), cycle {s['cycle']}: "
                 "8 heading channels against ACE", fontsize=11)
    fig.savefig(out, dpi=90)


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="what", required=True)
    a = sub.add_parser("curve")
    a.add_argument("meta")
    a.add_argument("out")
    b = sub.add_parser("channels")
    b.add_argument("model")
    b.add_argument("terrain")
    b.add_argument("out")
    b.add_argument("--sample", type=int, default=0)
    args = ap.parse_args()
    if args.what == "curve":
        curve(args.meta, args.out)
    else:
        channels(args.model, args.terrain, args.out, args.sample)
    return 0


if __name__ == "__main__":
    sys.exit(main())
