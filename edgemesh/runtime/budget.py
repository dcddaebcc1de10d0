"""Frame budget governor: what to do when frames take longer than the budget, always reported.

Policies (``BudgetParams.over_budget_policy``):
- ``drop_modality``: after ``overrun_frames`` consecutive frames over budget, stop using the
  next modality of ``drop_order`` (IR first by default); restore it, last dropped first,
  after ``recover_frames`` consecutive frames under ``recover_fraction`` of the budget.
- ``detect_less_often``: the same steps double the detector interval, up to
  ``max_detect_every_n_frames``; tracking fills the frames in between.
- ``drop_frames``: skip as many following frames as the overrun covers
  (``ceil(frame_ms / budget_ms) - 1``), catching up with the sensor stream.
Every over-budget frame and every change yields a :class:`BudgetAction` for ``FrameResult``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Callable, Literal

from edgemesh.errors import ConfigError
from edgemesh.modality import Modality, parse_modality
from edgemesh.runtime.schema import param

Policy = Literal["drop_modality", "detect_less_often", "drop_frames"]


@dataclass(frozen=True)
class StageBudgets:
    """Per-stage budgets on this profile's machine: ``perf/`` asserts each with a noise margin;
    ``*_per_person`` figures are multiplied by the people count."""

    frame_one_person_ms: float = param(33.3, "whole frame loop with one person (30 FPS)", lo=0.0, lo_open=True)
    lidar_projection_ms: float = param(15.0, "one 128-beam sweep into the RGB and IR cameras", lo=0.0, lo_open=True)
    detect_lidar_cluster_ms: float = param(40.0, "LiDAR ground removal, clustering and gates", lo=0.0, lo_open=True)
    detect_ir_warm_ms: float = param(10.0, "IR warm-region segmentation", lo=0.0, lo_open=True)
    detect_fallbacks_ms: float = param(10.0, "the fallback detectors of a frame without the primary", lo=0.0,
                                       lo_open=True)
    detect_onnx_ms: float = param(8.0, "one learned / ONNX detector pass at its input size (issue 9: 8 ms INT8)", lo=0.0, lo_open=True)
    detect_refined_ms: float = param(
        20.0, "the learned detector with the box refiner on (detector.box_refiner, learned.refine_passes 2), a "
              "four-person frame: 15.8 ms measured on the 2-core EPYC (perf/test_perf_box_refiner.py)",
        lo=0.0, lo_open=True)
    detect_zoom_ms: float = param(
        15.0, "what the learned detector's zoom windows add to a detection frame (detector.zoom: the band in one "
              "pass, every sensor; perf/test_perf_detector_zoom.py)", lo=0.0, lo_open=True)
    crop_ms_per_person: float = param(2.0, "crops and normalisation of every modality", lo=0.0, lo_open=True)
    mesh_ms_per_person: float = param(10.0, "the mesh graph at the profile's precision", lo=0.0, lo_open=True)
    decode_ms_per_person: float = param(0.5, "SMPL decoding, joints only", lo=0.0, lo_open=True)
    decode_vertices_ms_per_person: float = param(1.5, "SMPL decoding with vertices", lo=0.0, lo_open=True)
    track_ms: float = param(1.0, "one tracker update for the frame", lo=0.0, lo_open=True)
    alertness_ms_per_person: float = param(1.0, "one Algorithm 2 update per track", lo=0.0, lo_open=True)
    max_rss_mb: float = param(400.0, "peak resident memory of `edgemesh run` on the demo", lo=0.0, lo_open=True)
    cold_start_s: float = param(2.0, "import plus loading every graph, in a fresh process", lo=0.0, lo_open=True)
    machine_calibration_ms: float | None = param(
        None, "perf/machine_speed.py's calibration workload on the machine these budgets were set for: perf/ "
              "scales its time limits by how much slower a machine runs it (never below 1x); none: unscaled",
        lo=0.0, lo_open=True)


@dataclass(frozen=True)
class BudgetParams:
    frame_budget_ms: float = param(
        100.0, "target time per frame (100 ms = 10 FPS): lower keeps up with faster streams, sheds work sooner", lo=1.0)
    over_budget_policy: Policy = param(
        "detect_less_often", "what gives way when frames run long: a modality (accuracy), the detection rate "
                             "(newcomers found later) or frames (temporal detail)")
    overrun_frames: int = param(
        2, "consecutive over-budget frames before acting: higher ignores one-off spikes, reacts later", lo=1)
    recover_frames: int = param(
        15, "consecutive fast frames before one step is undone: lower recovers sooner, oscillates", lo=1)
    recover_fraction: float = param(
        0.7, "a frame counts as fast under this fraction of the budget", lo=0.0, hi=1.0, lo_open=True)
    drop_order: tuple[str, ...] = param(
        ("ir", "lidar"), "modalities given up first to last under drop_modality (never the last present one)")
    max_detect_every_n_frames: int = param(
        16, "ceiling of the detector interval under detect_less_often: higher finds newcomers later", lo=1)
    stages: StageBudgets = param(StageBudgets, "per-stage budgets, asserted by perf/ with a noise margin")

    def __post_init__(self) -> None:
        try:
            order = [parse_modality(m) for m in self.drop_order]
        except ValueError as exc:
            raise ConfigError(f"drop_order: {exc}") from None
        if len(set(order)) != len(order):
            raise ConfigError(f"drop_order: expected distinct modalities, got {list(self.drop_order)}")


@dataclass(frozen=True)
class BudgetAction:
    """One reported budget event: ``action`` is ``over_budget``, ``drop_modality``,
    ``restore_modality``, ``detect_every_n`` or ``skip_frames``; ``value`` its argument."""

    frame_index: int
    policy: str
    action: str
    value: str
    frame_ms: float
    budget_ms: float

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "BudgetAction":
        return cls(int(d["frame_index"]), str(d["policy"]), str(d["action"]), str(d["value"]),
                   float(d["frame_ms"]), float(d["budget_ms"]))


@dataclass(frozen=True)
class FramePlan:
    """What the next frame may do: ``skip`` it, run the detector every ``detect_every_n`` frames,
    leave out ``dropped`` modalities."""

    skip: bool
    detect_every_n: int
    dropped: tuple[Modality, ...]


class BudgetGovernor:
    """Call :meth:`plan` before a frame and :meth:`record` with its measured time after it."""

    def __init__(self, params: BudgetParams, detect_every_n_frames: int) -> None:
        self.params = params
        self.base_detect_every_n = detect_every_n_frames
        self.level = 0
        self._over = 0
        self._fast = 0
        self._skip_left = 0
        self._order = tuple(parse_modality(m) for m in params.drop_order)

    def plan(self) -> FramePlan:
        skip = self._skip_left > 0
        if skip:
            self._skip_left -= 1
        return FramePlan(skip, self.detect_every_n, self.dropped)

    @property
    def detect_every_n(self) -> int:
        if self.params.over_budget_policy != "detect_less_often":
            return self.base_detect_every_n
        cap = max(self.params.max_detect_every_n_frames, self.base_detect_every_n)
        return min(self.base_detect_every_n * 2**self.level, cap)

    @property
    def dropped(self) -> tuple[Modality, ...]:
        return self._order[: self.level] if self.params.over_budget_policy == "drop_modality" else ()

    def _max_level(self) -> int:
        if self.params.over_budget_policy == "drop_modality":
            return len(self._order)
        if self.params.over_budget_policy == "detect_less_often":
            cap = max(self.params.max_detect_every_n_frames, self.base_detect_every_n)
            return max(0, math.ceil(math.log2(cap / self.base_detect_every_n)))  # the step that reaches the cap
        return 0

    def record(self, frame_index: int, frame_ms: float) -> list[BudgetAction]:
        """Account one processed frame's time; returns the actions this causes."""
        p = self.params

        def act(action: str, value: object) -> BudgetAction:
            return BudgetAction(frame_index, p.over_budget_policy, action, str(value), float(frame_ms), p.frame_budget_ms)

        actions: list[BudgetAction] = []
        if frame_ms > p.frame_budget_ms:
            actions.append(act("over_budget", f"{frame_ms:.1f}>{p.frame_budget_ms:.1f}ms"))
            self._over, self._fast = self._over + 1, 0
            if p.over_budget_policy == "drop_frames":
                self._skip_left = max(self._skip_left, math.ceil(frame_ms / p.frame_budget_ms) - 1)
                if self._skip_left:
                    actions.append(act("skip_frames", self._skip_left))
            elif self._over >= p.overrun_frames and self.level < self._max_level():
                self.level, self._over = self.level + 1, 0
                actions.append(self._change(act, tighter=True))
            return actions
        self._over = 0
        self._fast = self._fast + 1 if frame_ms < p.recover_fraction * p.frame_budget_ms else 0
        if self._fast >= p.recover_frames and self.level > 0:
            self.level, self._fast = self.level - 1, 0
            actions.append(self._change(act, tighter=False))
        return actions

    def _change(self, act: Callable[[str, object], BudgetAction], tighter: bool) -> BudgetAction:
        if self.params.over_budget_policy == "drop_modality":
            modality = self._order[self.level - 1 if tighter else self.level]
            return act("drop_modality" if tighter else "restore_modality", modality.value)
        return act("detect_every_n", self.detect_every_n)
