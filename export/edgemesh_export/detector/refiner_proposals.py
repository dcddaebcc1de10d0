"""The learned detector's own boxes as box-refiner training proposals.

    python -m edgemesh_export.detector.refiner_proposals --model edgemesh/models/detector \\
        --grid-data data/refiner_240x320 --full-res-data data/refiner_480x640 --split train

The refiner learnt from boxes jittered around the truth (``refiner_data.ProposalJitter``); at run time
it sees the detector's boxes, whose errors are not Gaussian (lying people's boxes too tall, peaks off
a thin strip). This runs the committed detector as the runtime does (box voting as ``params``) on the
grid frames of the refiner's training scenes (the same split rendered at the detector's input size:
``edgemesh detector data --seed S`` without ``--input-hw``), each frame with a subset of its
modalities drawn at random (seeded), and gives every person the refiner counts the best-overlapping
box scoring at least ``REFINE_MIN_SCORE`` (IoU >= ``MIN_MATCH_IOU``; NaN where none), in image pixels.
Writes ``FULL_RES/detector_proposals_SPLIT.npz``: ``people`` (M, 2) frame and person as
``refiner_data.counted_people`` orders them, ``box`` (M, 4), ``score``, ``iou`` (M,), ``subset`` (M,);
and ``FULL_RES/detector_boxes_SPLIT.npz``: every box of those frames scoring at least
``REFINE_MIN_SCORE``, on a person or not (``frame``, ``box`` (K, 4), ``score``, ``subset`` (K,)): what the
refiner's quality read-out learns to score (``refiner_data.DetectorBoxSamples``).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from tqdm import tqdm

from edgemesh.detect.learned import TASK, LearnedDetectorParams, detector_spec
from edgemesh.detect.learned_input import DetectorInputSpec, InputGrid
from edgemesh.detect.types import iou_matrix, nms
from edgemesh.modality import Modality, all_subsets, presence_vector, subset_name
from edgemesh.runtime.graphs import GraphPool
from edgemesh.runtime.manifest import load_manifest
from edgemesh.vision.normalise import Normalisation

from .dataset import load_split, read_meta
from .evaluate import frame_peaks
from .refiner_data import counted_people, detector_boxes_path, proposals_path
from .refiner_eval import REFINE_MIN_SCORE, same_scenes

MIN_MATCH_IOU = 0.1  # the looser match the detector README's tables use: the detector found the person


def _subset(available: np.ndarray, rng: np.random.Generator) -> tuple[Modality, ...] | None:
    """A subset of the available modalities, uniformly among the non-empty ones (None: none available)."""
    have = [s for s in all_subsets() if not (np.array(presence_vector(s)) & ~np.asarray(available, bool)).any()]
    return have[int(rng.integers(len(have)))] if have else None


def detector_proposals(model_dir: str | Path, grid_dir: str | Path, full_res_dir: str | Path, split: str,
                       params: LearnedDetectorParams, seed: int = 0, precision: str = "fp32",
                       progress: bool = True) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """The two files' arrays the module docstring names: per person, and every box."""
    manifest = load_manifest(model_dir)
    spec = detector_spec(manifest)
    if DetectorInputSpec.from_dict(read_meta(grid_dir)["spec"]) != spec:
        raise ValueError(f"{grid_dir}: frames were not made at the detector's input spec {spec.to_dict()}")
    grid_data = load_split(grid_dir, split)
    full = load_split(full_res_dir, split, ("gt_box", "gt_valid", "gt_visible", "gt_in_image"))
    grid = InputGrid.fit(tuple(read_meta(full_res_dir)["spec"]["input_hw"]), spec.input_hw)
    if not same_scenes(full, grid_data, grid):
        raise ValueError(f"{grid_dir} and {full_res_dir}: the {split} frames hold other people or boxes; render "
                         "both with the same --seed, --frames and fractions")
    pool = GraphPool(manifest, intra_op_threads=2, task=TASK)
    norm = Normalisation.from_dict(manifest.normalisation)
    people = counted_people(full)
    rng = np.random.default_rng(seed)
    out = {"people": people, "box": np.full((len(people), 4), np.nan, np.float32),
           "score": np.zeros(len(people), np.float32), "iou": np.zeros(len(people), np.float32),
           "subset": np.full(len(people), "", dtype="<U16")}
    every: dict[str, list] = {"frame": [], "box": [], "score": [], "subset": []}
    by_frame: dict[int, list[int]] = {}
    for row, (f, _) in enumerate(people):
        by_frame.setdefault(int(f), []).append(row)
    for f, rows in tqdm(sorted(by_frame.items()), desc=f"detector proposals {split}", unit="frame", disable=not progress):
        subset = _subset(grid_data["available"][f], rng)
        if subset is None or subset not in manifest.subsets(TASK, precision):
            continue
        boxes, scores = frame_peaks(pool, subset, precision, grid_data, f, spec, norm, params)
        keep = scores >= REFINE_MIN_SCORE
        if not keep.any():
            continue
        boxes, scores = grid.boxes_to_image(boxes[keep]), scores[keep]
        kept = nms(boxes, scores, 0.0, params.nms_iou_threshold)  # the boxes the runtime would refine
        every["frame"] += [f] * len(kept)
        every["box"].append(boxes[kept])
        every["score"].append(scores[kept])
        every["subset"] += [subset_name(subset)] * len(kept)
        truth = full["gt_box"][f, [int(people[r][1]) for r in rows]]
        iou = iou_matrix(truth.astype(np.float64), boxes.astype(np.float64))  # (people, boxes)
        best = np.argmax(iou, axis=1)
        for j, r in enumerate(rows):
            if iou[j, best[j]] >= MIN_MATCH_IOU:
                out["box"][r], out["score"][r], out["iou"][r] = boxes[best[j]], scores[best[j]], iou[j, best[j]]
            out["subset"][r] = subset_name(subset)
    boxes_out = {"frame": np.asarray(every["frame"], np.int64),
                 "box": np.concatenate(every["box"]).astype(np.float32) if every["box"] else np.zeros((0, 4), np.float32),
                 "score": np.concatenate(every["score"]).astype(np.float32) if every["score"] else np.zeros(0, np.float32),
                 "subset": np.asarray(every["subset"], dtype="<U16")}
    return out, boxes_out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", type=Path, default=Path("edgemesh/models/detector"))
    parser.add_argument("--grid-data", type=Path, required=True, help="the scenes at the detector's input size")
    parser.add_argument("--full-res-data", type=Path, required=True, help="the refiner's frames (same scenes)")
    parser.add_argument("--split", default="train")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--box-vote-radius", type=int, default=1, help="as the shipped profiles (1)")
    args = parser.parse_args(argv)
    params = LearnedDetectorParams(box_vote_radius=args.box_vote_radius)
    arrays, every = detector_proposals(args.model, args.grid_data, args.full_res_data, args.split, params, args.seed)
    path = proposals_path(args.full_res_data, args.split)
    np.savez_compressed(path, **arrays)
    np.savez_compressed(detector_boxes_path(args.full_res_data, args.split), **every)
    found = np.isfinite(arrays["box"][:, 0])
    print(f"wrote {path}: {found.sum()} of {len(found)} people with a detector box, IoU >= 0.5 for "
          f"{(arrays['iou'] >= 0.5).mean():.2f}, median IoU of the found {np.median(arrays['iou'][found]):.2f}; "
          f"{len(every['frame'])} boxes in all")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
