"""Associate person boxes from several modalities (all in one image's pixels) into one proposal each.

Greedy IoU matching, no Hungarian step: all boxes are taken best score first; each joins the
proposal it overlaps most (IoU >= ``iou_threshold``) among those still missing its modality,
else it starts a new proposal. The fused box is the mean of the members' boxes weighted by
score times a per-modality weight; the fused score is the noisy-or ``1 - prod(1 - score_m)``.
Trade-off: greedy can pair the wrong boxes when two people overlap each other by more than
the threshold in every modality; for the few well-separated people per frame it equals the
optimal matching. Proposals are then suppressed by NMS and cut to the best ``max_people``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from edgemesh.detect.types import Detections, containment_matrix, iou_matrix, nms
from edgemesh.errors import InputError
from edgemesh.modality import MODALITIES, Modality
from edgemesh.runtime.schema import param


@dataclass(frozen=True)
class AssociationParams:
    iou_threshold: float = param(
        0.3, "boxes of two modalities overlapping more are one person: lower tolerates loose LiDAR and shifted IR "
             "boxes, joins neighbours", lo=0.0, hi=1.0)
    nms_iou_threshold: float = param(
        0.6, "fused proposals overlapping more are one: lower removes duplicates, merges people in "
             "groups", lo=0.0, hi=1.0)
    min_score: float = param(
        0.3, "proposals with a lower fused score are dropped: lower keeps weak single-modality finds", lo=0.0, hi=1.0)
    box_weight_rgb: float = param(1.0, "weight of the RGB box in the fused box (RGB boxes are tight in light)", lo=0.0)
    box_weight_lidar: float = param(
        1.0, "weight of the LiDAR box (projected cluster: good extent, misses unseen parts)", lo=0.0)
    box_weight_ir: float = param(0.5, "weight of the IR box (moved into RGB at a guessed depth: parallax)", lo=0.0)
    duplicate_containment: float = param(
        0.6, "a proposal lying this fraction inside a better one at the same LiDAR depth is a second box on the "
             "same person (a detector's two peaks on a lying body) and is dropped: lower removes more, risks "
             "merging people lying side by side; 1 drops only boxes wholly inside another", lo=0.0, hi=1.0)
    duplicate_depth_m: float = param(
        0.4, "LiDAR depths of two such boxes closer than this are the same person: one lying body's boxes "
             "measured 0.27 m apart on the demo; larger merges neighbours lying side by side", lo=0.0)
    duplicate_containment_without_depth: float = param(
        0.85, "the containment that alone makes a duplicate when either box has no LiDAR depth: higher keeps "
              "more duplicates, lower merges neighbours it cannot tell apart", lo=0.0, hi=1.0)

    def weight(self, modality: Modality) -> float:
        return {Modality.RGB: self.box_weight_rgb, Modality.LIDAR: self.box_weight_lidar, Modality.IR: self.box_weight_ir}[modality]


@dataclass(frozen=True)
class PersonProposals:
    """P person proposals; modality axes in canonical order (rgb, lidar, ir).

    ``box_xyxy`` (P,4) fused; ``score`` (P,) fused; ``confidence`` (P,3), 0 where absent;
    ``modality_box_xyxy`` (P,3,4), NaN where absent; ``source_index`` (P,3) int64 row in that
    modality's Detections, -1 where absent; ``depth_m`` (P,) and ``centroid_cam`` (P,3) from
    LiDAR, NaN without it.
    """

    box_xyxy: np.ndarray
    score: np.ndarray
    confidence: np.ndarray
    modality_box_xyxy: np.ndarray
    source_index: np.ndarray
    depth_m: np.ndarray
    centroid_cam: np.ndarray

    def __post_init__(self) -> None:
        p = self.box_xyxy.shape[0]
        want = {"box_xyxy": (p, 4), "score": (p,), "confidence": (p, 3), "modality_box_xyxy": (p, 3, 4),
                "source_index": (p, 3), "depth_m": (p,), "centroid_cam": (p, 3)}
        for name, shape in want.items():
            if getattr(self, name).shape != shape:
                raise InputError(f"PersonProposals.{name}: expected {shape}, got {getattr(self, name).shape}")

    def __len__(self) -> int:
        return int(self.box_xyxy.shape[0])

    def __getitem__(self, index) -> "PersonProposals":
        return PersonProposals(*(getattr(self, f)[index] for f in self.__dataclass_fields__))

    def modalities(self, i: int) -> tuple[Modality, ...]:
        """The modalities that found proposal ``i``, canonical order."""
        return tuple(m for k, m in enumerate(MODALITIES) if self.source_index[i, k] >= 0)


def associate(detections: Sequence[Detections], params: AssociationParams, max_people: int) -> PersonProposals:
    """One proposal per person from per-modality detections that share one pixel space."""
    spaces = {d.space for d in detections if len(d)}
    if len(spaces) > 1:
        raise InputError(f"associate: expected all boxes in one image's pixels, got {sorted(s.value for s in spaces)}")
    rows = [(d.score[i], MODALITIES.index(d.modality), i, d) for d in detections for i in range(len(d))]
    rows.sort(key=lambda r: -r[0])
    members: list[dict[int, tuple[int, Detections]]] = []
    fused: list[np.ndarray] = []
    for score, m, i, det in rows:
        box = det.box_xyxy[i]
        open_ = [k for k in range(len(members)) if m not in members[k]]
        best = -1
        if open_:
            ious = iou_matrix(box[None], np.stack([fused[k] for k in open_]))[0]
            if ious.max() >= params.iou_threshold:
                best = open_[int(ious.argmax())]
        if best < 0:
            members.append({})
            fused.append(box)
            best = len(members) - 1
        members[best][m] = (i, det)
        fused[best] = _fused_box(members[best], params)
    proposals = _to_arrays(members, fused)
    keep = nms(proposals.box_xyxy, proposals.score, params.min_score, params.nms_iou_threshold)
    return proposals[keep[:max_people]]


def _fused_box(member: dict[int, tuple[int, Detections]], params: AssociationParams) -> np.ndarray:
    boxes = np.stack([det.box_xyxy[i] for i, det in member.values()])
    w = np.array([det.score[i] * params.weight(det.modality) for i, det in member.values()], np.float64)
    w = w if w.sum() > 0 else np.ones_like(w)
    return (boxes * w[:, None]).sum(axis=0) / w.sum()


def _to_arrays(members: list[dict[int, tuple[int, Detections]]], fused: list[np.ndarray]) -> PersonProposals:
    p = len(members)
    conf = np.zeros((p, 3), np.float32)
    mbox = np.full((p, 3, 4), np.nan, np.float32)
    src = np.full((p, 3), -1, np.int64)
    depth = np.full(p, np.nan, np.float32)
    centroid = np.full((p, 3), np.nan, np.float32)
    for k, member in enumerate(members):
        for m, (i, det) in member.items():
            conf[k, m], mbox[k, m], src[k, m] = det.score[i], det.box_xyxy[i], i
            if det.modality is Modality.LIDAR:
                depth[k] = det.data["depth_m"][i] if "depth_m" in det.data else np.nan
                centroid[k] = det.data["centroid_cam"][i] if "centroid_cam" in det.data else np.nan
    box = np.stack(fused).astype(np.float32) if p else np.zeros((0, 4), np.float32)
    score = (1.0 - np.prod(1.0 - conf, axis=1)).astype(np.float32)
    return PersonProposals(box, score, conf, mbox, src, depth, centroid)


def suppress_duplicates(proposals: PersonProposals, depth_m: np.ndarray, params: AssociationParams) -> PersonProposals:
    """Drop proposals lying inside a better-scoring kept one: by ``duplicate_containment`` where both
    LiDAR depths (``depth_m`` (P,), NaN unknown) are known and within ``duplicate_depth_m``, by
    ``duplicate_containment_without_depth`` where either is unknown. Order and the rest unchanged."""
    if len(proposals) < 2:
        return proposals
    depth = np.asarray(depth_m, np.float64).reshape(len(proposals))
    inside = containment_matrix(proposals.box_xyxy, proposals.box_xyxy)
    gap = np.abs(depth[:, None] - depth[None])  # NaN where either is unknown
    with np.errstate(invalid="ignore"):
        same = np.where(np.isnan(gap), inside >= params.duplicate_containment_without_depth,
                        (inside >= params.duplicate_containment) & (gap <= params.duplicate_depth_m))
    keep: list[int] = []
    for i in np.argsort(-proposals.score, kind="stable"):
        if not any(same[i, k] for k in keep):
            keep.append(int(i))
    return proposals[np.sort(keep)]

