"""PNG of how well the box refiner's quality read-out predicts the IoU of its refined boxes.

    python -m edgemesh_export.detector.refiner_quality_figure export/checkpoints/box_refiner/ckpt.pt \\
        --data data/refiner_480x640 --out edgemesh/models/box_refiner/quality_val.png

On the val frames' detector boxes (``refiner_proposals``' ``detector_boxes_val.npz``): left, the predicted
quality against the refined box's IoU with its person (0 on nobody) as a 2D histogram with the mean IoU per
quality bin; right, the quality of the boxes that reach IoU 0.5 and of the rest, with their AUC.
``refiner-train`` writes the same figure as ``OUT/quality_val.png`` after training a quality read-out.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

BINS = 10


def quality_figure(quality: np.ndarray, iou: np.ndarray, path: str | Path, title: str = "") -> Path:
    """Write the figure for predicted ``quality`` (N,) and refined ``iou`` (N,) to ``path``; returns it."""
    from .refiner_train import auc

    q, iou = np.asarray(quality, np.float64), np.asarray(iou, np.float64)
    fig = Figure(figsize=(9.5, 4.0), dpi=110)
    left, right = fig.subplots(1, 2)
    left.hist2d(q, iou, bins=20, range=[[0, 1], [0, 1]], cmap="Blues", cmin=1)
    edges = np.linspace(0, 1, BINS + 1)
    which = np.clip(np.digitize(q, edges) - 1, 0, BINS - 1)
    centres = (edges[:-1] + edges[1:]) / 2
    means = [iou[which == k].mean() if (which == k).any() else np.nan for k in range(BINS)]
    left.plot(centres, means, "o-", color="tab:orange", label="mean refined IoU per quality bin")
    left.plot([0, 1], [0, 1], "--", color="grey", lw=1, label="quality = IoU")
    left.set(xlabel="predicted quality", ylabel="refined box's IoU with its person", xlim=(0, 1), ylim=(0, 1))
    left.legend(loc="upper left", fontsize=8)
    good = iou >= 0.5
    right.hist([q[good], q[~good]], bins=20, range=(0, 1), label=[f"IoU >= 0.5 ({good.sum()})",
                                                                 f"the rest ({(~good).sum()})"],
               color=["tab:green", "tab:red"], alpha=0.8)
    right.set(xlabel="predicted quality", ylabel="detector boxes",
              title=f"AUC {auc(q, good):.3f}, mean |quality - IoU| {np.abs(q - iou).mean():.3f}")
    right.legend(fontsize=8)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("checkpoint", type=Path, help="a refiner checkpoint with a quality read-out")
    parser.add_argument("--data", type=Path, required=True, help="its full-resolution frames, with detector_boxes_val.npz")
    parser.add_argument("--out", type=Path, required=True, help="PNG path")
    args = parser.parse_args(argv)
    from edgemesh.detect.box_refine_input import RefinerSpec

    from .refiner_data import DetectorBoxSamples, RefinerSamples, detector_boxes_path
    from .refiner_train import load_refiner, quality_pairs

    model, ckpt = load_refiner(args.checkpoint)
    if model.quality is None:
        raise SystemExit(f"{args.checkpoint}: expected a refiner with a quality read-out (model.quality_head)")
    val = RefinerSamples(args.data, "val", RefinerSpec.from_dict(ckpt["spec"]), augment=False)
    boxes = DetectorBoxSamples(val, detector_boxes_path(args.data, "val"))
    q, iou = quality_pairs(model, boxes)
    print(f"wrote {quality_figure(q, iou, args.out, f'{args.checkpoint}: {len(q)} val detector boxes')}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
