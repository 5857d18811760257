#!/usr/bin/python3
"""Trains the learned heuristic's U-Net on a `roverpil dataset` folder (docs/learned.md).

  train.py DATASET --out MODEL.rplh [--epochs N] [--seed S] ...

Writes MODEL.rplh (the flight's weight file), MODEL.json (metadata: validation figures, the
per-epoch curve, wall time, the command) and MODEL.golden (a validation heightmap and PyTorch's
logits for it: the flight's ctest golden check). Seeded: the same dataset, seed and thread count
give the same weights.

Resumable: after every epoch it writes MODEL.ckpt (weights, optimiser, schedule and random
states); a rerun with the same dataset and settings continues from it, and its weights are the
bytes an uninterrupted run writes. The checkpoint is removed once the model is written.
Exit 0 trained, 2 bad input (no data, mixed ACE hashes, a damaged file, a checkpoint of other
settings), 3 not finished: stopped by --stop-after with the checkpoint kept (rerun to go
on), as a campaign whose trials did not all run.
"""
import argparse
import glob
import gzip
import hashlib
import json
import os
import sys
import time

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rpformats  # noqa: E402
from unet import UNet3, tensors_for_export  # noqa: E402

AUC_BINS = 4096
EXIT_STOPPED = 3  # incomplete, as a campaign with trials not run: rerun to go on


def terrain_files(dataset, max_terrains):
    files = sorted(glob.glob(os.path.join(dataset, "terrains", "*.rpds")) +
                   glob.glob(os.path.join(dataset, "terrains", "*.rpds.gz")))
    if not files:
        raise rpformats.FormatError(f"{dataset}: no terrains/*.rpds")
    return files[:max_terrains] if max_terrains else files


def load(files, scale):
    split = {False: {"x": [], "v": [], "heights": [], "terrains": 0, "classes": {}},
             True: {"x": [], "v": [], "heights": [], "terrains": 0, "classes": {}}}
    header = None
    for path in files:
        t = read_any(path)
        key = (t["ace_hash"], t["map_cells"], t["cell_m"], t["grid"])
        if header is None:
            header = key
        elif key != header:
            raise rpformats.FormatError(
                f"{path}: ACE hash / map {key} differs from the other terrains' {header}")
        s = split[t["validation"]]
        s["terrains"] += 1
        s["classes"][t["class"]] = s["classes"].get(t["class"], 0) + len(t["samples"])
        for sample in t["samples"]:
            s["x"].append(rpformats.prepare_input(sample["heights"], scale, t["cell_m"]))
            s["v"].append(sample["verdicts"])
            if not s["heights"]:  # the golden file's heightmap; 1 GB for all 12000 maps
                s["heights"].append(sample["heights"])
    for s in split.values():
        s["x"] = np.stack(s["x"]) if s["x"] else np.zeros((0, 8, 1, 1), np.float32)
        s["v"] = np.stack(s["v"]) if s["v"] else np.zeros((0, 8, 1, 1), np.uint8)
    return split[False], split[True], header


def ace_revision_of(dataset, given):
    """The revision of the ACE whose verdicts are the labels: dataset.json's, or --ace-revision
    for a dataset made before revisions were recorded. The flight refuses a model of another."""
    path = os.path.join(dataset, "dataset.json")
    try:
        with open(path) as f:
            have = json.load(f).get("ace_revision")
    except (OSError, ValueError) as e:
        raise rpformats.FormatError(f"{path}: {e}")
    if have is None:
        if given is None:
            raise rpformats.FormatError(
                f"{path}: no ace_revision (made before ACE revisions were recorded); give "
                "--ace-revision R, the kAceRevision (flight/ace/ace.hpp) of the build that made it")
        return given
    if given is not None and given != have:
        raise rpformats.FormatError(f"{path}: ace_revision {have}, but --ace-revision {given}")
    return have


def read_any(path):
    if path.endswith(".gz"):
        import tempfile
        with gzip.open(path, "rb") as f, tempfile.NamedTemporaryFile(suffix=".rpds") as tmp:
            tmp.write(f.read())
            tmp.flush()
            t = rpformats.read_terrain(tmp.name)
            t["path"] = path
            return t
    return rpformats.read_terrain(path)


def crop_batch(x, v, crop, rng):
    """Windows of crop x crop label cells, one a map, where most of it is labelled (of three
    random windows aligned to the U-Net's pooling, the one with the fewest masked cells): the
    network is fully convolutional, and most of a map is unknown terrain the loss ignores."""
    g = x.shape[-1]
    if not crop or crop >= g:
        return x, v
    xs, vs = [], []
    for k in range(len(x)):
        best = None
        for _ in range(3):
            oy, ox = (4 * rng.integers(0, (g - crop) // 4 + 1, size=2)).tolist()
            known = int((v[k, :, oy:oy + crop, ox:ox + crop] != rpformats.VERDICT_UNKNOWN).sum())
            if best is None or known > best[0]:
                best = (known, oy, ox)
        _, oy, ox = best
        xs.append(x[k, :, oy:oy + crop, ox:ox + crop])
        vs.append(v[k, :, oy:oy + crop, ox:ox + crop])
    return np.ascontiguousarray(np.stack(xs)), np.ascontiguousarray(np.stack(vs))


def settings_fingerprint(a, files, ace_revision):
    """What a checkpoint must match to be resumed: every setting that shapes the weights, and
    the dataset's terrain files by name and size (a dataset that grew is another dataset)."""
    h = hashlib.sha256()
    keys = ("epochs", "seed", "batch", "lr", "widths", "batch_norm", "height_scale", "threads",
            "crops_per_map", "crop")
    h.update(json.dumps({k: getattr(a, k) for k in keys}, sort_keys=True).encode())
    h.update(str(ace_revision).encode())
    for path in files:
        h.update(f"{os.path.basename(path)} {os.path.getsize(path)}\n".encode())
    return h.hexdigest()


def save_checkpoint(path, state):
    tmp = path + ".partial"
    torch.save(state, tmp)
    os.replace(tmp, path)  # a kill leaves the previous epoch's checkpoint or this one, whole


def load_checkpoint(path, fingerprint):
    """The state saved after the last finished epoch, or None when there is no checkpoint."""
    if not os.path.exists(path):
        return None
    try:
        state = torch.load(path)
    except Exception as e:  # torch raises several types for a damaged file
        raise rpformats.FormatError(f"{path}: not a readable checkpoint ({e}); remove it")
    if state.get("fingerprint") != fingerprint:
        raise rpformats.FormatError(
            f"{path}: a checkpoint of other settings or another dataset; remove it or train "
            "with its settings")
    return state


def masked_bce(logits, target, mask):
    loss = torch.nn.functional.binary_cross_entropy_with_logits(logits, target, reduction="none")
    return (loss * mask).sum() / mask.sum().clamp(min=1.0)


def evaluate(model, split, batch):
    """Accuracy, precision, recall, F1 and AUC of the infeasible class over unmasked cells."""
    tp = fp = tn = fn = 0
    loss_sum, cells = 0.0, 0.0
    hist_pos = np.zeros(AUC_BINS, np.int64)
    hist_neg = np.zeros(AUC_BINS, np.int64)
    model.eval()
    with torch.no_grad():
        for i in range(0, len(split["x"]), batch):
            x = torch.from_numpy(split["x"][i:i + batch])
            target, mask = rpformats.labels_of(split["v"][i:i + batch])
            target, mask = torch.from_numpy(target), torch.from_numpy(mask)
            logits = model(x)
            loss_sum += float((torch.nn.functional.binary_cross_entropy_with_logits(
                logits, target, reduction="none") * mask).sum())
            cells += float(mask.sum())
            p = torch.sigmoid(logits).numpy()
            t = target.numpy() > 0.5
            m = mask.numpy() > 0.5
            pred = p >= 0.5
            tp += int((pred & t & m).sum())
            fp += int((pred & ~t & m).sum())
            tn += int((~pred & ~t & m).sum())
            fn += int((~pred & t & m).sum())
            bins = np.minimum((p * AUC_BINS).astype(np.int64), AUC_BINS - 1)
            hist_pos += np.bincount(bins[t & m], minlength=AUC_BINS)
            hist_neg += np.bincount(bins[~t & m], minlength=AUC_BINS)
    model.train()
    total = tp + fp + tn + fn
    precision = tp / (tp + fp) if tp + fp else 0.0
    recall = tp / (tp + fn) if tp + fn else 0.0
    f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
    # ROC AUC from the binned scores: P(score of a positive > score of a negative), ties half.
    pos, neg = hist_pos.sum(), hist_neg.sum()
    auc = None
    if pos and neg:
        neg_below = np.cumsum(hist_neg) - hist_neg
        auc = float((hist_pos * (neg_below + 0.5 * hist_neg)).sum() / (pos * neg))
    return {"cells": total, "infeasible_fraction": (tp + fn) / total if total else 0.0,
            "loss": loss_sum / cells if cells else 0.0,
            "accuracy": (tp + tn) / total if total else 0.0, "precision": precision,
            "recall": recall, "f1": f1, "auc": auc,
            "confusion": {"tp": tp, "fp": fp, "tn": tn, "fn": fn}}


def train_epoch(model, opt, train, a, rng):
    """One pass over the training maps (CROPS_PER_MAP windows each) in a seeded order; the mean
    batch loss."""
    reps = a.crops_per_map if a.crop else 1
    order = rng.permutation(np.repeat(np.arange(len(train["x"])), reps))
    loss_sum, batches = 0.0, 0
    for i in range(0, len(order), a.batch):
        idx = order[i:i + a.batch]
        xb, vb = crop_batch(train["x"][idx], train["v"][idx], a.crop, rng)
        target, mask = rpformats.labels_of(vb)
        loss = masked_bce(model(torch.from_numpy(xb)), torch.from_numpy(target),
                          torch.from_numpy(mask))
        opt.zero_grad()
        loss.backward()
        opt.step()
        loss_sum += float(loss)
        batches += 1
    return loss_sum / batches


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dataset")
    ap.add_argument("--out", required=True, help="the model file to write (.rplh)")
    ap.add_argument("--epochs", type=int, default=30)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--batch", type=int, default=32)
    ap.add_argument("--lr", type=float, default=2e-3)
    ap.add_argument("--widths", default="8,16,32")
    ap.add_argument("--no-batch-norm", dest="batch_norm", action="store_false",
                    help="no batch normalisation after each convolution (by default there is "
                         "one, folded into the weights on export: the flight's network is the "
                         "same either way)")
    ap.add_argument("--height-scale", type=float, default=0.25, help="input normalisation [m]")
    ap.add_argument("--threads", type=int, default=1,
                    help="PyTorch threads (1: on a shared machine more threads spin and run slower)")
    ap.add_argument("--crops-per-map", type=int, default=4,
                    help="windows drawn from each training map per epoch")
    ap.add_argument("--crop", type=int, default=40,
                    help="train on CROP x CROP label-cell windows (multiple of 4; 0: whole maps)")
    ap.add_argument("--max-terrains", type=int, default=0, help="use only the first N terrains")
    ap.add_argument("--ace-revision", type=int, default=None,
                    help="ACE revision of a dataset whose dataset.json does not record it")
    ap.add_argument("--stop-after", type=int, default=0,
                    help="stop after this many epochs of this run, keeping the checkpoint "
                         "(exit 3, as an unfinished campaign; for time-limited jobs)")
    ap.add_argument("--command", default="", help="the command line recorded in the metadata")
    a = ap.parse_args()
    widths = tuple(int(w) for w in a.widths.split(","))
    if len(widths) != 3 or any(w < 4 or w % 4 for w in widths):
        print(f"train.py: --widths {a.widths}: three multiples of 4 (the flight's tiles), "
              "e.g. 8,16,32", file=sys.stderr)
        return 2
    try:
        ace_revision = ace_revision_of(a.dataset, a.ace_revision)
        files = terrain_files(a.dataset, a.max_terrains)
        checkpoint_path = (a.out[:-5] if a.out.endswith(".rplh") else a.out) + ".ckpt"
        fingerprint = settings_fingerprint(a, files, ace_revision)
        resumed = load_checkpoint(checkpoint_path, fingerprint)
        train, val, header = load(files, a.height_scale)
    except (rpformats.FormatError, OSError) as e:
        print(f"train.py: {e}", file=sys.stderr)
        return 2
    if len(train["x"]) == 0:
        print(f"train.py: {a.dataset}: no training terrains", file=sys.stderr)
        return 2
    ace_hash, map_cells, cell_m, grid = header
    torch.manual_seed(a.seed)
    torch.set_num_threads(a.threads)
    torch.use_deterministic_algorithms(True)
    model = UNet3(widths, a.batch_norm)
    # Start the head at the training split's prior, so that the first steps learn where rather
    # than how often (an all-safe start is already ~90 % accurate on this data).
    target, mask = rpformats.labels_of(train["v"])
    prior = float((target * mask).sum() / max(1.0, mask.sum()))
    prior = min(max(prior, 1e-4), 1 - 1e-4)
    with torch.no_grad():
        model.head.bias.fill_(float(np.log(prior / (1 - prior))))
    opt = torch.optim.Adam(model.parameters(), lr=a.lr)
    milestones = [max(1, int(0.6 * a.epochs)), max(1, int(0.85 * a.epochs))]
    sched = torch.optim.lr_scheduler.MultiStepLR(opt, milestones=milestones, gamma=0.3)
    rng = np.random.default_rng(a.seed)
    curve, first_epoch, wall_before = [], 1, 0.0
    if resumed:
        model.load_state_dict(resumed["model"])
        opt.load_state_dict(resumed["optimizer"])
        sched.load_state_dict(resumed["scheduler"])
        rng.bit_generator.state = resumed["numpy_rng"]
        torch.set_rng_state(resumed["torch_rng"])
        curve, first_epoch = resumed["curve"], resumed["epoch"] + 1
        wall_before = resumed["wall_s"]
        print(f"resuming {checkpoint_path} after epoch {resumed['epoch']} of {a.epochs}",
              file=sys.stderr, flush=True)
    t0 = time.time() - wall_before
    for epoch in range(first_epoch, a.epochs + 1):
        train_loss = train_epoch(model, opt, train, a, rng)
        sched.step()
        row = {"epoch": epoch, "wall_s": round(time.time() - t0, 2), "train_loss": train_loss}
        if len(val["x"]):
            m = evaluate(model, val, 32)
            row.update({"val_loss": m["loss"], "val_accuracy": m["accuracy"],
                        "val_recall": m["recall"], "val_precision": m["precision"],
                        "val_f1": m["f1"], "val_auc": m["auc"]})
        curve.append(row)
        print(json.dumps(row), file=sys.stderr, flush=True)
        save_checkpoint(checkpoint_path, {
            "fingerprint": fingerprint, "epoch": epoch, "model": model.state_dict(),
            "optimizer": opt.state_dict(), "scheduler": sched.state_dict(),
            "numpy_rng": rng.bit_generator.state, "torch_rng": torch.get_rng_state(),
            "curve": curve, "wall_s": time.time() - t0})
        if a.stop_after and epoch - first_epoch + 1 >= a.stop_after and epoch < a.epochs:
            print(f"stopped after epoch {epoch} of {a.epochs} as asked; {checkpoint_path} "
                  "kept: rerun the same command to go on", file=sys.stderr)
            return EXIT_STOPPED
    wall = time.time() - t0
    final_train = evaluate(model, train, 32)
    final_val = evaluate(model, val, 32) if len(val["x"]) else None

    out = a.out
    stem = out[:-5] if out.endswith(".rplh") else out
    rpformats.write_model(out, tensors_for_export(model), grid, widths, a.height_scale, cell_m,
                          map_cells, ace_hash, ace_revision)
    golden_from = val if len(val["x"]) else train
    with torch.no_grad():
        model.eval()
        logits = model(torch.from_numpy(golden_from["x"][:1]))[0].numpy()
    rpformats.write_golden(stem + ".golden", golden_from["heights"][0], logits)
    sides = {"enc1": grid, "enc2": grid // 2, "mid": grid // 4, "dec2": grid // 2,
             "dec1": grid, "head": grid}
    macs = sum(sides[n.split(".")[0]] ** 2 * p.numel()
               for n, p in model.named_parameters() if n.endswith("weight") and p.dim() == 4)
    meta = {
        "model": os.path.basename(out), "format_version": rpformats.MODEL_VERSION,
        "architecture": rpformats.MODEL_ARCHITECTURE, "widths": list(widths), "grid": grid,
        "height_scale_m": a.height_scale, "cell_m": cell_m, "map_cells": map_cells,
        "ace_hash": f"{ace_hash:08x}", "ace_revision": ace_revision,
        "parameters": sum(a.size for _, a in tensors_for_export(model)),  # as the flight has them
        "multiply_adds": macs,
        "seed": a.seed, "epochs": a.epochs, "batch": a.batch, "lr": a.lr, "threads": a.threads,
        "crop": a.crop, "crops_per_map": a.crops_per_map, "batch_norm": a.batch_norm,
        "torch": torch.__version__,
        "dataset": {"terrains_train": train["terrains"], "terrains_validation": val["terrains"],
                    "samples_train": len(train["x"]), "samples_validation": len(val["x"]),
                    "samples_by_class_train": train["classes"],
                    "samples_by_class_validation": val["classes"],
                    "split": "by terrain (dataset.json)"},
        "train": final_train, "validation": final_val,
        "training_wall_s": round(wall, 1), "curve": curve,
        "command": a.command or " ".join(sys.argv),
        "golden": os.path.basename(stem + ".golden"),
    }
    tmp = stem + ".json.partial"
    with open(tmp, "w") as f:
        json.dump(meta, f, indent=2)
        f.write("\n")
    os.replace(tmp, stem + ".json")
    os.remove(checkpoint_path)
    v = final_val or final_train
    print(f"trained {a.epochs} epochs in {wall:.0f} s on {len(train['x'])} maps "
          f"({train['terrains']} terrains); validation ({val['terrains']} terrains): accuracy "
          f"{100 * v['accuracy']:.2f} %, recall {100 * v['recall']:.1f} %, precision "
          f"{100 * v['precision']:.1f} %, F1 {v['f1']:.3f}, AUC {v['auc']}")
    print(f"wrote {out}, {stem}.json, {stem}.golden")
    return 0


if __name__ == "__main__":
    sys.exit(main())
