"""Training samples of the box refiner: each counted person of full-resolution detector frames, with a
proposal box drawn around its true box, cut by the runtime's own crop code.

Frames come from ``edgemesh detector data --input-hw H W`` with the grid at the RGB camera's own
resolution (480 x 640 for the world's camera), so grid pixels are image pixels. A person counts as
``EvalConfig`` counts them at that scale (visible >= 0.25, in the image >= 0.5, longer side >= 12 px).
Proposals imitate the detector's misses (edgemesh/models/detector/README.md: log height ratio of
lying people +0.13 +- 0.43): centre shifted by N(0, ``centre_sigma``) of the box size per axis, log
width and height each changed by N(0, ``log_size_sigma``), both clipped at 2.5 sigma; a share
``fine_fraction`` of proposals has both sigmas times ``fine_scale`` (near misses). Every draw is
seeded by (seed, epoch, sample); a sample is flipped left-right with probability 0.5.
With ``detector_boxes`` (the detector's own box for each person, ``refiner_proposals``) a share
``detector_fraction`` of the people that have one are proposed that box instead of a jittered one.
With ``frames_on_disk`` the images are read memory-mapped from plain .npy copies of the shards
(``dataset.mapped_split``) instead of held in memory, so more folders than the memory holds can train at once.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from edgemesh.detect.box_refine_input import FullResGrids, RefinerSpec, box_deltas, refine_windows, refiner_crops
from edgemesh.detect.learned_input import DetectorInputSpec
from edgemesh.detect.types import iou_matrix
from edgemesh.modality import parse_subset, presence_vector

from .dataset import load_split, mapped_split, read_meta

SAMPLE_KEYS = ("rgb", "ir", "lidar_depth_m", "available", "gt_valid", "gt_box", "gt_visible", "gt_in_image",
               "gt_posture", "night")
IMAGE_KEYS = ("rgb", "ir", "lidar_depth_m")  # 1.8 MB a frame at 480 x 640: memory-mapped with frames_on_disk
MIN_SIDE_PX = 12.0  # the detector's 6 grid px at 320 x 240, at full resolution
CLIP_SIGMAS = 2.5


@dataclass(frozen=True)
class ProposalJitter:
    centre_sigma: float = 0.15  # of the box's width (x) and height (y)
    log_size_sigma: float = 0.3
    fine_fraction: float = 0.0  # share of proposals drawn with both sigmas times fine_scale: teaches small corrections
    fine_scale: float = 0.35


def counted_people(data: dict[str, np.ndarray]) -> np.ndarray:
    """(M, 2) int64 (frame, person) of every person the metrics count at full resolution."""
    box = data["gt_box"]
    side = np.maximum(box[..., 2] - box[..., 0], box[..., 3] - box[..., 1])
    ok = data["gt_valid"] & (data["gt_visible"] >= 0.25) & (data["gt_in_image"] >= 0.5) & (side >= MIN_SIDE_PX)
    return np.argwhere(ok)


def jitter_boxes(box: np.ndarray, rng: np.random.Generator, jitter: ProposalJitter) -> np.ndarray:
    """Proposals (N, 4) around true boxes (N, 4)."""
    b = np.asarray(box, np.float64).reshape(-1, 4)
    w, h = np.maximum(b[:, 2] - b[:, 0], 1.0), np.maximum(b[:, 3] - b[:, 1], 1.0)
    c = np.clip(rng.normal(0.0, 1.0, (len(b), 4)), -CLIP_SIGMAS, CLIP_SIGMAS)
    c *= np.where(rng.random((len(b), 1)) < jitter.fine_fraction, jitter.fine_scale, 1.0)
    cx = (b[:, 0] + b[:, 2]) / 2 + c[:, 0] * jitter.centre_sigma * w
    cy = (b[:, 1] + b[:, 3]) / 2 + c[:, 1] * jitter.centre_sigma * h
    w, h = w * np.exp(c[:, 2] * jitter.log_size_sigma), h * np.exp(c[:, 3] * jitter.log_size_sigma)
    return np.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], axis=1).astype(np.float32)


class RefinerSamples(torch.utils.data.Dataset):
    """One sample per counted person and epoch: crops by modality, deltas (4,), available (3,)."""

    def __init__(self, data_dir: str | Path, split: str, spec: RefinerSpec, augment: bool, seed: int = 0,
                 jitter: ProposalJitter = ProposalJitter(), detector_boxes: np.ndarray | None = None,
                 detector_fraction: float = 0.0, frames_on_disk: bool = False) -> None:
        meta = read_meta(data_dir)
        if DetectorInputSpec.from_dict(meta["spec"]) != spec.lidar:
            raise ValueError(f"{data_dir}: frames were made with input spec {meta['spec']}, the refiner's is "
                             f"{spec.lidar.to_dict()}")
        if frames_on_disk:  # the images memory-mapped (dataset.mapped_split), the rest in memory
            small = tuple(k for k in SAMPLE_KEYS if k not in IMAGE_KEYS)
            self.arrays = load_split(data_dir, split, small) | mapped_split(data_dir, split, IMAGE_KEYS)
        else:
            self.arrays = load_split(data_dir, split, SAMPLE_KEYS)
        self.people = counted_people(self.arrays)
        if len(self.people) == 0:
            raise ValueError(f"{data_dir}/{split}: no person the metrics count; expected full-resolution frames "
                             "(`edgemesh detector data --input-hw 480 640`)")
        self.spec, self.augment, self.seed, self.jitter = spec, augment, seed, jitter
        self.epoch = 0
        self.detector_boxes, self.detector_fraction = None, 0.0
        if detector_boxes is not None:
            self.use_detector_boxes(detector_boxes, detector_fraction)

    def use_detector_boxes(self, boxes: np.ndarray, fraction: float) -> None:
        """Propose ``boxes`` (M, 4), the detector's for each counted person (NaN: none), to a share ``fraction``."""
        if np.shape(boxes) != (len(self.people), 4):
            raise ValueError(f"detector boxes: expected ({len(self.people)}, 4), one per counted person, "
                             f"got {np.shape(boxes)}")
        if not 0.0 <= fraction <= 1.0:
            raise ValueError(f"detector_fraction: expected 0..1, got {fraction}")
        self.detector_boxes, self.detector_fraction = boxes, fraction

    def set_epoch(self, epoch: int) -> None:
        self.epoch = epoch

    def __len__(self) -> int:
        return len(self.people)

    def proposal(self, i: int) -> tuple[np.ndarray, np.ndarray, np.random.Generator]:
        """(proposal (1, 4), true box (1, 4), the sample's generator): the same every call for a given epoch."""
        f, p = self.people[i]
        rng = np.random.default_rng([self.seed, self.epoch if self.augment else 0, i])
        truth = self.arrays["gt_box"][f, p][None].astype(np.float32)
        if self.detector_boxes is not None and np.isfinite(self.detector_boxes[i]).all() and \
                rng.random() < self.detector_fraction:
            return self.detector_boxes[i][None].astype(np.float32), truth, rng
        return jitter_boxes(truth, rng, self.jitter), truth, rng

    def __getitem__(self, i: int) -> dict[str, torch.Tensor]:
        f = int(self.people[i][0])
        prop, truth, rng = self.proposal(i)
        flip = self.augment and rng.random() < 0.5
        return crop_sample(self.arrays, f, prop, truth, self.spec, self.arrays["available"][f].copy(), flip, i,
                           person=True)


def crop_sample(arrays: dict[str, np.ndarray], frame: int, proposal: np.ndarray, truth: np.ndarray | None,
                spec: RefinerSpec, available: np.ndarray, flip: bool, index: int, person: bool) -> dict[str, torch.Tensor]:
    """One training sample: the crops of ``proposal`` (1, 4) in ``frame``, the deltas to ``truth`` (1, 4; None:
    nobody, zero deltas and ``has_truth`` False), mirrored left-right with ``flip`` (the centre shift too)."""
    windows = refine_windows(proposal, spec)
    crops = refiner_crops(FullResGrids(arrays["rgb"][frame], arrays["lidar_depth_m"][frame], arrays["ir"][frame]),
                          windows, spec, ("rgb", "lidar", "ir"))
    deltas = np.zeros(4, np.float32) if truth is None else box_deltas(proposal, truth, windows)[0]
    if flip:
        crops = {k: np.ascontiguousarray(v[..., ::-1]) for k, v in crops.items()}
        if truth is not None:
            deltas[0] = -deltas[0] - _flip_shift(windows[0], proposal[0])
    sample = {k: torch.from_numpy(v[0]) for k, v in crops.items()}
    sample |= {"deltas": torch.from_numpy(deltas.astype(np.float32)), "available": torch.from_numpy(available),
               "proposal": torch.from_numpy(proposal[0]),
               "truth": torch.from_numpy(np.zeros(4, np.float32) if truth is None else truth[0]),
               "window": torch.from_numpy(windows[0]), "index": torch.tensor(index),
               "person": torch.tensor(person), "has_truth": torch.tensor(truth is not None)}
    return sample


class DetectorBoxSamples(torch.utils.data.Dataset):
    """Every detector box of a split (``refiner_proposals``' ``detector_boxes_SPLIT.npz``), on a person or not,
    for the quality read-out: the same keys as ``RefinerSamples``, ``deltas`` towards the valid person the box
    overlaps most (``has_truth``; IoU >= ``min_iou``) or zeros, ``person`` False (no delta loss), ``available``
    the modalities the detector ran on. Shares ``samples``' frames."""

    def __init__(self, samples: RefinerSamples, path: str | Path, min_iou: float = 0.1) -> None:
        if not Path(path).is_file():
            raise FileNotFoundError(f"detector boxes: expected {path}; write it with `python -m "
                                    "edgemesh_export.detector.refiner_proposals`")
        with np.load(path, allow_pickle=False) as z:
            self.frame, self.box, self.subset = z["frame"], z["box"].astype(np.float32), z["subset"]
        a = samples.arrays
        if len(self.frame) and int(self.frame.max()) >= len(a["gt_box"]):
            raise ValueError(f"{path}: frame {int(self.frame.max())} is past the {len(a['gt_box'])} frames of the split")
        self.samples, self.truth = samples, np.zeros((len(self.frame), 4), np.float32)
        self.has_truth = np.zeros(len(self.frame), bool)
        for k, f in enumerate(self.frame.tolist()):
            valid = a["gt_valid"][f]
            if valid.any():
                iou = iou_matrix(self.box[k][None].astype(np.float64), a["gt_box"][f][valid].astype(np.float64))[0]
                j = int(np.argmax(iou))
                if iou[j] >= min_iou:
                    self.truth[k], self.has_truth[k] = a["gt_box"][f][valid][j], True
        self.presence = np.array([presence_vector(parse_subset(str(s))) for s in self.subset], bool).reshape(-1, 3)

    def __len__(self) -> int:
        return len(self.frame)

    def __getitem__(self, k: int) -> dict[str, torch.Tensor]:
        s, f = self.samples, int(self.frame[k])
        rng = np.random.default_rng([s.seed, s.epoch if s.augment else 0, 1_000_000 + k])
        flip = s.augment and rng.random() < 0.5
        return crop_sample(s.arrays, f, self.box[k][None], self.truth[k][None] if self.has_truth[k] else None, s.spec,
                           self.presence[k] & s.arrays["available"][f], flip, k, person=False)


def _flip_shift(window: np.ndarray, proposal: np.ndarray) -> float:
    """Mirroring a window about its centre moves the proposal's centre by twice its offset from the
    window's centre; the delta that reaches the mirrored truth subtracts that (in window sides)."""
    x0, _, side, _ = (float(v) for v in window)  # x0, y0, side_x, side_y: the shift is along x
    window_cx = x0 + (side - 1) / 2
    return 2.0 * ((proposal[0] + proposal[2]) / 2 - window_cx) / side


def proposals_path(full_res_dir: str | Path, split: str) -> Path:
    """Where ``refiner_proposals`` writes the detector's boxes of a split's people."""
    return Path(full_res_dir) / f"detector_proposals_{split}.npz"


def detector_boxes_path(full_res_dir: str | Path, split: str) -> Path:
    """Where ``refiner_proposals`` writes every detector box of a split's frames."""
    return Path(full_res_dir) / f"detector_boxes_{split}.npz"


def load_detector_boxes(path: str | Path, people: np.ndarray) -> np.ndarray:
    """The detector's box (M, 4) per counted person from ``refiner_proposals``' file, checked to list the
    same people in the same order."""
    if not Path(path).is_file():
        raise FileNotFoundError(f"detector proposals: expected {path}; write it with `python -m "
                                "edgemesh_export.detector.refiner_proposals --grid-data GRID_FRAMES --full-res-data "
                                f"{Path(path).parent} --split SPLIT`")
    with np.load(path, allow_pickle=False) as z:
        listed, boxes = z["people"], z["box"]
    if not np.array_equal(listed, people):
        raise ValueError(f"{path}: lists {len(listed)} people, not the {len(people)} counted in these frames "
                         "(made from other frames?)")
    return boxes
