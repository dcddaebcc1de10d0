"""Results of the frame loop: ``PersonResult`` per tracked person, ``FrameResult`` per frame, JSON Lines.

``to_dict`` gives plain JSON types (arrays as nested lists, modalities as their names) and
``from_dict`` reads them back: ``FrameResult.from_dict(r.to_dict()).to_dict() == r.to_dict()``.
Float32 arrays survive exactly (float32 -> float64 -> JSON repr -> float32 is lossless).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any, Iterator

import numpy as np

from edgemesh.detect.associate import PersonProposals
from edgemesh.errors import InputError
from edgemesh.modality import MODALITIES, Modality, parse_modality
from edgemesh.runtime.budget import BudgetAction
from edgemesh.runtime.inputs import SkipRecord

MESH_FIELDS = {"pose_rotmat": (24, 3, 3), "betas": (10,), "cam_t": (3,), "joints_cam": (24, 3)}
DEPTH_SOURCES = ("lidar", "ground", "carried", "size", "image")


def _array(name: str, value: Any, shape: tuple[int, ...] | None) -> np.ndarray:
    arr = np.asarray(value, dtype=np.float32)
    if shape is not None and arr.shape != shape:
        raise InputError(f"PersonResult.{name}: expected {shape}, got {arr.shape}")
    if not np.isfinite(arr).all():
        raise InputError(f"PersonResult.{name}: expected finite values, got NaN or inf")
    return arr


def _as_modality(x: Modality | str) -> Modality:
    return x if isinstance(x, Modality) else parse_modality(str(x))


def _modality_keys(d: dict) -> dict[Modality, Any]:
    """``d`` keyed by Modality (names accepted), in canonical order."""
    out = {_as_modality(key): value for key, value in d.items()}
    return {m: out[m] for m in MODALITIES if m in out}


@dataclass(frozen=True)
class PersonResult:
    """One tracked person in one frame.

    - ``boxes_xyxy``: box (4,) per modality that found the person (pixels of ``box_space``);
      ``fused_box_xyxy`` (4,); ``confidences``: score per modality in [0, 1].
    - ``modalities_used``: inputs of the mesh graph for this person (canonical order).
    - Mesh fields, all or none (None when the mesh stage did not run for this person):
      ``pose_rotmat`` (24,3,3) local rotations, ``betas`` (10,), ``cam_t`` (3,) body translation
      in the RGB camera frame (m), ``joints_cam`` (24,3) (m); ``vertices_cam`` (V,3) on request.
    - ``alertness``: the motor alertness result's ``to_dict()`` (or an object that has one).
    - ``depth_source``: with the mesh, where ``cam_t``'s depth came from: ``lidar`` (this frame's
      returns), ``ground`` (no returns on the person: where its box's bottom meets the ground the
      LiDAR sees beside it, ``edgemesh.runtime.stages.ground_contact``), ``carried`` (the track's last
      LiDAR depth, scaled by its box size: a LiDAR gap),
      ``size`` (no LiDAR, and the image estimate was implausible: the depth at which the body's
      size spans its box) or ``image`` (the graph's weak-perspective camera alone).
    - ``occluded``: a nearer person's box covers this one's (``alertness.occluded_fraction``): the
      frame's mesh is reported but left out of the alertness evidence.
    - ``root_held``: with the mesh, the graph's root (heading) had flipped against the track's and the
      track's last accepted root was reported instead (``edgemesh.track.root_guard``).
    - ``root_from_lidar``: with the mesh, the body lay and its root was turned onto the direction over
      the ground of its LiDAR returns (``mesh.lidar_root``, ``edgemesh.runtime.stages.lidar_root``).
    """

    track_id: int
    boxes_xyxy: dict[Modality, np.ndarray]
    fused_box_xyxy: np.ndarray
    modalities_used: tuple[Modality, ...]
    confidences: dict[Modality, float]
    pose_rotmat: np.ndarray | None = None
    betas: np.ndarray | None = None
    cam_t: np.ndarray | None = None
    joints_cam: np.ndarray | None = None
    vertices_cam: np.ndarray | None = None
    alertness: Any = None
    box_space: Modality = Modality.RGB
    depth_source: str | None = None
    occluded: bool = False
    root_held: bool = False
    root_from_lidar: bool = False

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "boxes_xyxy", {m: _array(f"boxes_xyxy[{m.value}]", b, (4,))
                                  for m, b in _modality_keys(self.boxes_xyxy).items()})
        set_(self, "fused_box_xyxy", _array("fused_box_xyxy", self.fused_box_xyxy, (4,)))
        used = {_as_modality(x) for x in self.modalities_used}
        set_(self, "modalities_used", tuple(m for m in MODALITIES if m in used))
        conf = {m: float(c) for m, c in _modality_keys(self.confidences).items()}
        if any(not 0.0 <= c <= 1.0 for c in conf.values()):
            raise InputError(f"PersonResult.confidences: expected values in [0, 1], got {conf}")
        set_(self, "confidences", conf)
        present = [name for name in MESH_FIELDS if getattr(self, name) is not None]
        if present and len(present) != len(MESH_FIELDS):
            raise InputError(f"PersonResult: expected all or none of {sorted(MESH_FIELDS)}, got only {present}")
        for name, shape in MESH_FIELDS.items():
            if getattr(self, name) is not None:
                set_(self, name, _array(name, getattr(self, name), shape))
        if self.vertices_cam is not None:
            v = _array("vertices_cam", self.vertices_cam, None)
            if v.ndim != 2 or v.shape[1] != 3:
                raise InputError(f"PersonResult.vertices_cam: expected (V, 3), got {v.shape}")
            set_(self, "vertices_cam", v)
        if self.depth_source is not None and self.depth_source not in DEPTH_SOURCES:
            raise InputError(f"PersonResult.depth_source: expected one of {DEPTH_SOURCES} or None, "
                             f"got {self.depth_source!r}")
        if self.alertness is not None and hasattr(self.alertness, "to_dict"):
            set_(self, "alertness", self.alertness.to_dict())

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "track_id": int(self.track_id),
            "box_space": self.box_space.value,
            "boxes_xyxy": {m.value: b.tolist() for m, b in self.boxes_xyxy.items()},
            "fused_box_xyxy": self.fused_box_xyxy.tolist(),
            "modalities_used": [m.value for m in self.modalities_used],
            "confidences": {m.value: c for m, c in self.confidences.items()},
        }
        for name in (*MESH_FIELDS, "vertices_cam"):
            value = getattr(self, name)
            out[name] = None if value is None else value.tolist()
        out["depth_source"] = self.depth_source
        out["occluded"] = bool(self.occluded)
        out["root_held"] = bool(self.root_held)
        out["root_from_lidar"] = bool(self.root_from_lidar)
        out["alertness"] = self.alertness
        return out

    @classmethod
    def from_proposal(cls, track_id: int, proposals: PersonProposals, i: int, **mesh: Any) -> "PersonResult":
        """The person of row ``i`` of an association result; ``mesh`` takes the mesh fields and alertness."""
        found = [(k, m) for k, m in enumerate(MODALITIES) if proposals.source_index[i, k] >= 0]
        return cls(
            track_id=int(track_id), boxes_xyxy={m: proposals.modality_box_xyxy[i, k] for k, m in found},
            fused_box_xyxy=proposals.box_xyxy[i], modalities_used=mesh.pop("modalities_used", tuple(m for _, m in found)),
            confidences={m: float(proposals.confidence[i, k]) for k, m in found}, **mesh,
        )

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "PersonResult":
        arrays = {name: (None if d.get(name) is None else np.asarray(d[name], np.float32))
                  for name in (*MESH_FIELDS, "vertices_cam")}
        return cls(
            track_id=int(d["track_id"]), boxes_xyxy=dict(d["boxes_xyxy"]),
            fused_box_xyxy=np.asarray(d["fused_box_xyxy"], np.float32),
            modalities_used=tuple(d["modalities_used"]), confidences=dict(d["confidences"]),
            alertness=d.get("alertness"), box_space=parse_modality(d.get("box_space", "rgb")),
            depth_source=d.get("depth_source"), occluded=bool(d.get("occluded", False)),
            root_held=bool(d.get("root_held", False)), root_from_lidar=bool(d.get("root_from_lidar", False)), **arrays,
        )


@dataclass(frozen=True)
class FrameResult:
    """One frame: its persons, time per stage (ms), skip records, budget actions and the detectors
    that ran (``detectors``; empty: the tracker predicted the people)."""

    frame_index: int
    timestamp_s: float | None
    persons: tuple[PersonResult, ...] = ()
    stage_times_ms: dict[str, float] = field(default_factory=dict)
    skipped: bool = False
    skip_records: tuple[SkipRecord, ...] = ()
    budget_actions: tuple[BudgetAction, ...] = ()
    modalities_present: tuple[Modality, ...] = ()
    detectors: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "persons", tuple(self.persons))
        object.__setattr__(self, "detectors", tuple(str(d) for d in self.detectors))
        object.__setattr__(self, "skip_records", tuple(self.skip_records))
        object.__setattr__(self, "budget_actions", tuple(self.budget_actions))
        object.__setattr__(self, "stage_times_ms", {str(k): float(v) for k, v in self.stage_times_ms.items()})
        if self.skipped and self.persons:
            raise InputError(f"FrameResult {self.frame_index}: a skipped frame has no persons, got {len(self.persons)}")

    def to_dict(self) -> dict[str, Any]:
        return {
            "frame_index": int(self.frame_index),
            "timestamp_s": None if self.timestamp_s is None else float(self.timestamp_s),
            "skipped": bool(self.skipped),
            "modalities_present": [m.value for m in self.modalities_present],
            "detectors": list(self.detectors),
            "stage_times_ms": dict(self.stage_times_ms),
            "skip_records": [s.to_dict() for s in self.skip_records],
            "budget_actions": [a.to_dict() for a in self.budget_actions],
            "persons": [p.to_dict() for p in self.persons],
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "FrameResult":
        return cls(
            frame_index=int(d["frame_index"]), timestamp_s=d.get("timestamp_s"),
            persons=tuple(PersonResult.from_dict(p) for p in d.get("persons", ())),
            stage_times_ms=dict(d.get("stage_times_ms", {})), skipped=bool(d.get("skipped", False)),
            skip_records=tuple(SkipRecord.from_dict(s) for s in d.get("skip_records", ())),
            budget_actions=tuple(BudgetAction.from_dict(a) for a in d.get("budget_actions", ())),
            modalities_present=tuple(parse_modality(m) for m in d.get("modalities_present", ())),
            detectors=tuple(d.get("detectors", ())),
        )


class JsonlWriter:
    """Appends one FrameResult per line and flushes it, so a crash loses at most the current frame."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fh: IO[str] | None = open(self.path, "w", encoding="utf-8")

    def write(self, result: FrameResult) -> None:
        if self._fh is None:
            raise ValueError(f"JsonlWriter({self.path}): expected an open writer, got a closed one")
        self._fh.write(json.dumps(result.to_dict(), allow_nan=False) + "\n")
        self._fh.flush()

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None

    def __enter__(self) -> "JsonlWriter":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def read_jsonl(path: str | Path) -> Iterator[FrameResult]:
    """FrameResults from a JSON Lines file written by :class:`JsonlWriter`."""
    with open(path, encoding="utf-8") as fh:
        for lineno, line in enumerate(fh, 1):
            if line.strip():
                try:
                    yield FrameResult.from_dict(json.loads(line))
                except (ValueError, KeyError, TypeError) as exc:
                    raise InputError(f"{path}:{lineno}: not a FrameResult line: {exc}") from None
