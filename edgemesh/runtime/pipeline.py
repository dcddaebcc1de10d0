"""The frame loop: ``Pipeline.process(frame) -> FrameResult``, ``Pipeline.finish() -> TriageReport``.

Stages, each timed into ``FrameResult.stage_times_ms``: ``validate`` (inputs, sensor choice,
budget drops, frame order), ``depth`` (LiDAR into each camera), ``detect`` (every N frames the
primary detector, else the cheap fallbacks; nothing to run: tracker prediction), ``track``
(ids; people to reconstruct = confirmed tracks), ``crop``, ``mesh`` (graph per person by its
valid modalities, one batch per subset), ``decode`` (SMPL joints, vertices on request,
translation with LiDAR refinement), ``alertness``; ``total`` is the whole frame.

Nothing raised by one frame escapes ``process``: bad sensor input is dropped with a skip
record by ``validate_frame``; a failing detector, graph batch or alertness update leaves a
record and the rest of the frame goes on; a failure of a whole-frame stage makes the frame
skipped with the stage and the reason. The frame budget (``BudgetGovernor``) may skip frames,
drop modalities or detect less often; each action is reported in ``budget_actions``.
"""

from __future__ import annotations

import dataclasses
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator, Sequence

import numpy as np

from edgemesh.body.model import BodyModel, load_body_model
from edgemesh.errors import ManifestError
from edgemesh.modality import Modality, parse_modality
from edgemesh.runtime.budget import BudgetGovernor
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.config import RuntimeConfig, load_runtime_config
from edgemesh.runtime.inputs import SensorFrame, SkipRecord, validate_frame
from edgemesh.runtime.manifest import Manifest, load_manifest
from edgemesh.runtime.results import FrameResult, PersonResult
from edgemesh.runtime.session import limit_blas_threads
from edgemesh.runtime.stages.alertness import AlertnessBook, occluded_by_nearer
from edgemesh.runtime.stages.crops import CropSpec, CropStage, People, longest_side
from edgemesh.runtime.stages.decode import Decoded, Decoder
from edgemesh.runtime.stages.depth import lidar_depths
from edgemesh.track.depth_memory import DepthMemory
from edgemesh.runtime.stages.detection import DetectionStage, FrameDetections
from edgemesh.runtime.stages.mesh import MeshStage
from edgemesh.runtime.triage import TriageBook, TriageReport
from edgemesh.track.tracker import Tracker

DEFAULT_MODELS_DIR = Path(__file__).resolve().parents[1] / "models" / "default"
DEFAULT_DETECTOR_DIR = Path(__file__).resolve().parents[1] / "models" / "detector"
SENSOR_FIELDS = {Modality.RGB: "rgb", Modality.LIDAR: "lidar_points", Modality.IR: "ir"}


def resolve_models_dir(models_dir: str | Path | None) -> Manifest:
    """The export manifest of ``models_dir`` (None: the bundled ``edgemesh/models/default``)."""
    root = Path(models_dir) if models_dir is not None else DEFAULT_MODELS_DIR
    if models_dir is None and not (root / "manifest.yaml").is_file():
        raise ManifestError(
            f"no bundled graphs: expected manifest.yaml and graphs in {root}. Produce them with "
            f"`edgemesh train` then `edgemesh export CKPT --int8 --calibration N -o {root}`, "
            "or pass models_dir (--models) pointing at an export folder")
    return load_manifest(root)


def check_body_model(body: BodyModel, manifest: Manifest) -> None:
    """Raise ManifestError unless ``body`` is the body model the graphs were trained with."""
    want = manifest.body_model.get("identity")
    if want is not None and want != body.identity:
        raise ManifestError(f"body model {body.name!r} (identity {body.identity}) differs from the one the graphs "
                            f"were trained with ({manifest.body_model.get('name')!r}, identity {want}): pass that "
                            "body model (body_model=... / --body-model)")


class Pipeline:
    """The runtime over one calibrated rig. ``sensors`` limits the modalities used."""

    def __init__(self, config: RuntimeConfig | str | Path, calibration: Calibration | str | Path,
                 models_dir: str | Path | None = None, body_model: BodyModel | str | Path | None = None,
                 sensors: Sequence[str | Modality] = ("rgb", "lidar", "ir"), return_vertices: bool = False) -> None:
        self.config = config if isinstance(config, RuntimeConfig) else load_runtime_config(config)
        self.calib = calibration if isinstance(calibration, Calibration) else Calibration.load(calibration)
        self.sensors = tuple(m if isinstance(m, Modality) else parse_modality(m) for m in sensors)
        self.manifest = resolve_models_dir(models_dir)
        self.body = body_model if isinstance(body_model, BodyModel) else load_body_model(body_model)
        check_body_model(self.body, self.manifest)
        cfg = self.config
        blas_note = limit_blas_threads(cfg.inference.blas_threads)
        self.mesh = MeshStage(self.manifest, cfg.inference)
        self.detection = DetectionStage(cfg.detector, self.calib, cfg.mesh, cfg.inputs.max_people_per_frame,
                                        cfg.inference, self._detector_manifest())
        self.box_space = self.detection.box_space
        spec = CropSpec.from_manifest(self.manifest)
        self.crops = CropStage(spec, self.calib, cfg.mesh, self.box_space, cfg.detector.ir_warm.depth_guess_m)
        self.decoder = Decoder(self.body, spec.focal_px, spec.crop_hw, cfg.mesh, return_vertices)
        self.tracker = Tracker(cfg.tracker)
        self.alertness = AlertnessBook(cfg.alertness)
        self.depth_memory = DepthMemory(cfg.mesh.lidar_depth_carry_s)
        self.governor = BudgetGovernor(cfg.budget, cfg.detector.detect_every_n_frames)
        self.book = TriageBook()
        self.notes = list(self.detection.notes) + ([blas_note] if blas_note else [])
        self._since_primary: int | None = None  # frames since the primary detector last ran (None: never)
        self._last_t: float | None = None

    def _detector_manifest(self) -> Manifest | None:
        """The learned detector's export: ``detector.learned_models_dir``, else the mesh export when it
        lists detector graphs, else the bundled ``edgemesh/models/detector``; None when there is none."""
        if self.config.detector.kind != "onnx" or self.config.detector.onnx.model_path is not None:
            return None
        if self.config.detector.learned_models_dir is not None:
            return load_manifest(Path(self.config.detector.learned_models_dir).expanduser())
        if any(g.task == "detector" for g in self.manifest.graphs):
            return self.manifest
        return load_manifest(DEFAULT_DETECTOR_DIR) if (DEFAULT_DETECTOR_DIR / "manifest.yaml").is_file() else None

    def views(self, T_lidar_to_cam: np.ndarray | None) -> dict:
        views = {Modality.RGB: self.calib.rgb_view(T_lidar_to_cam), Modality.IR: self.calib.ir_view(T_lidar_to_cam)}
        return {m: v for m, v in views.items() if v is not None}

    def process(self, frame: SensorFrame, boxes: Any = None) -> FrameResult:
        """One frame in, its FrameResult out (also added to the triage report). Never raises on bad input."""
        times: dict[str, float] = {}
        skips: list[SkipRecord] = []
        state = {"stage": "validate"}
        start = time.perf_counter()
        plan = self.governor.plan()
        present: tuple[Modality, ...] = ()
        index, timestamp = getattr(frame, "frame_index", -1), getattr(frame, "timestamp_s", None)
        index = int(index) if isinstance(index, (int, np.integer)) else -1
        persons: list[PersonResult] = []
        ran: list[str] = []
        skipped = False
        try:
            if not isinstance(frame, SensorFrame):
                raise TypeError(f"expected a SensorFrame, got {type(frame).__name__}")
            if plan.skip:
                skips.append(SkipRecord(None, "frame dropped to catch up with the sensors (over budget)",
                                        stage="budget"))
                skipped = True
            else:
                with self._clock("validate", times, state):
                    clean = self._validate(frame, plan.dropped, skips)
                timestamp, present = clean.timestamp_s, clean.present()
                if not present:
                    skipped = True
                else:
                    persons = self._people(clean, boxes, plan.detect_every_n, times, skips, state, ran)
        except Exception as exc:  # a whole-frame stage failed: the frame is skipped, the loop goes on
            skips.append(SkipRecord(None, f"{type(exc).__name__}: {exc}", stage=state["stage"]))
            skipped, persons = True, []
        times["total"] = (time.perf_counter() - start) * 1000.0
        actions = () if plan.skip else tuple(self.governor.record(index, times["total"]))
        number = isinstance(timestamp, (int, float, np.integer, np.floating)) and not isinstance(timestamp, bool)
        ts = float(timestamp) if number and np.isfinite(timestamp) else None
        result = FrameResult(index, ts, tuple(persons), times, skipped, tuple(skips), actions, present, tuple(ran))
        self.book.add(result)
        return result

    def finish(self) -> TriageReport:
        """The per-casualty triage report of every frame processed so far, with the run's statistics."""
        return self.book.report(self.notes)

    @contextmanager
    def _clock(self, name: str, times: dict[str, float], state: dict[str, str]) -> Iterator[None]:
        state["stage"] = name
        t0 = time.perf_counter()
        try:
            yield
        finally:
            times[name] = times.get(name, 0.0) + (time.perf_counter() - t0) * 1000.0

    def _validate(self, frame: SensorFrame, dropped: tuple[Modality, ...], skips: list[SkipRecord]) -> SensorFrame:
        unused = {SENSOR_FIELDS[m]: None for m in SENSOR_FIELDS if m not in self.sensors}
        clean, records = validate_frame(dataclasses.replace(frame, **unused), self.calib, self.config.inputs)
        skips.extend(records)
        if any(s.sensor is None for s in records):
            return clean
        for m in dropped:
            if clean.data(m) is not None and len(clean.present()) > 1:  # never the last sensor left
                skips.append(SkipRecord(m, "modality dropped by the budget policy "
                                           f"{self.config.budget.over_budget_policy}", stage="budget"))
                clean = dataclasses.replace(clean, **{SENSOR_FIELDS[m]: None})
        t = clean.timestamp_s
        if self._last_t is not None and t is not None and t <= self._last_t:
            skips.append(SkipRecord(None, f"frame time {t:.6f} s is not after the previous frame's "
                                          f"{self._last_t:.6f} s (stale or reordered)"))
            return dataclasses.replace(clean, rgb=None, lidar_points=None, ir=None)
        self._last_t = t
        return clean

    def _people(self, clean: SensorFrame, boxes: Any, detect_every_n: int, times: dict[str, float],
                skips: list[SkipRecord], state: dict[str, str], ran: list[str]) -> list[PersonResult]:
        views = self.views(clean.T_lidar_to_cam)
        depths = {}
        if clean.lidar_points is not None:
            with self._clock("depth", times, state):
                try:
                    depths = lidar_depths(clean.lidar_points, views)
                except Exception as exc:
                    skips.append(SkipRecord(Modality.LIDAR, f"{type(exc).__name__}: {exc}", stage="depth"))
                    clean = dataclasses.replace(clean, lidar_points=None)
        with self._clock("detect", times, state):
            due = self._since_primary is None or self._since_primary >= detect_every_n - 1
            det = self.detection.run(clean, views, depths, boxes, due, skips)
            ran.extend(det.ran if det is not None else ())
            if det is not None and det.primary:
                self._since_primary = 0
            elif self._since_primary is not None:
                self._since_primary += 1
        with self._clock("track", times, state):
            people = self._track(det, clean.timestamp_s)
        if not len(people):
            return []
        with self._clock("crop", times, state):
            crops = self.crops(clean, people, views, depths)
        with self._clock("mesh", times, state):
            mesh = self.mesh(crops.inputs, crops.valid, skips)
        ran = mesh.ran()
        decoded, source = None, np.array([None] * len(people), object)
        with self._clock("decode", times, state):
            if ran.any():
                decoded, source[ran] = self._decode(people, det, mesh, crops, views, ran, clean.timestamp_s)
        with self._clock("alertness", times, state):
            return self._results(people, det, mesh, decoded, source, clean.timestamp_s, skips)

    def _decode(self, people: People, det: FrameDetections | None, mesh, crops, views: dict, ran: np.ndarray,
                t: float | None) -> tuple[Decoded, np.ndarray]:
        """SMPL decoding of the meshed people ``ran``, with depth from LiDAR, the track's carried
        LiDAR depth or the body's size; returns it and each one's ``depth_source`` (Q,)."""
        ids, box, measured = people.track_id[ran], people.box_xyxy[ran], crops.person_depth_m[ran]
        found_by = self._box_sources(det, people.proposal_index[ran])
        depth, carried = self.depth_memory.fill(ids, box, measured, t, found_by)
        view = views.get(self.box_space)
        decoded = self.decoder(mesh.rotmat[ran], mesh.betas[ran], mesh.cam[ran], crops.crop_K[ran], depth,
                               trusted=carried, box_long_px=longest_side(box),
                               fx_px=None if view is None else float(view.K[0, 0]))
        self.depth_memory.store(ids, box, measured, decoded.lidar_refined & ~carried, t, found_by)
        source = np.where(decoded.lidar_refined, np.where(carried, "carried", "lidar"),
                          np.where(decoded.size_placed, "size", "image"))
        return decoded, source

    @staticmethod
    def _box_sources(det: FrameDetections | None, proposal_index: np.ndarray) -> list[tuple[int, ...]]:
        """Per person, the modality columns whose detectors found its box (() for a tracker prediction)."""
        if det is None:
            return [()] * len(proposal_index)
        found = det.proposals.source_index >= 0
        return [tuple(np.flatnonzero(found[j]).tolist()) if j >= 0 else () for j in proposal_index.tolist()]

    def _track(self, det: FrameDetections | None, t: float) -> People:
        if det is not None:
            snap = self.tracker.update(det.proposals.box_xyxy, t, det.proposals.centroid_cam)
        else:
            snap = self.tracker.predict(t)
        self.alertness.forget(snap.track_id.tolist())
        self.depth_memory.forget(snap.track_id.tolist())
        rows = snap.confirmed()[: self.config.inputs.max_people_per_frame]
        index = snap.detection_index[rows] if det is not None else np.full(len(rows), -1, np.int64)
        box = snap.box_xyxy[rows].copy()
        ir_box = np.full((len(rows), 4), np.nan, np.float32)
        depth = np.full(len(rows), np.nan, np.float32)
        hit = index >= 0
        if det is not None and hit.any():
            box[hit] = det.proposals.box_xyxy[index[hit]]
            ir_box[hit] = det.ir_box_xyxy[index[hit]]
            depth[hit] = det.proposals.depth_m[index[hit]]
        return People(snap.track_id[rows], box, ir_box, depth, index)

    def _results(self, people: People, det: FrameDetections | None, mesh, decoded, depth_source: np.ndarray,
                 t: float, skips: list[SkipRecord]) -> list[PersonResult]:
        out, q = [], 0
        depth = np.full(len(people), np.nan)
        if decoded is not None:
            depth[mesh.ran()] = decoded.cam_t[:, 2]
        occluded = occluded_by_nearer(people.box_xyxy, depth, self.config.alertness.occluded_fraction)
        for i in range(len(people)):
            tid = int(people.track_id[i])
            fields: dict[str, Any] = {"modalities_used": mesh.subset[i] or (), "occluded": bool(occluded[i])}
            if mesh.subset[i] is not None:
                fields.update(pose_rotmat=mesh.rotmat[i], betas=mesh.betas[i], cam_t=decoded.cam_t[q],
                              depth_source=str(depth_source[i]),
                              joints_cam=decoded.joints_cam[q],
                              vertices_cam=None if decoded.vertices_cam is None else decoded.vertices_cam[q])
                q += 1
            if mesh.subset[i] is not None and not occluded[i]:
                try:
                    fields["alertness"] = self.alertness.update(tid, t, mesh.rotmat[i])
                except Exception as exc:
                    skips.append(SkipRecord(None, f"track {tid}: {type(exc).__name__}: {exc}", dropped=False,
                                            stage="alertness"))
            fields.setdefault("alertness", self.alertness.current(tid))
            if people.proposal_index[i] >= 0:
                person = PersonResult.from_proposal(tid, det.proposals, int(people.proposal_index[i]),
                                                    box_space=self.box_space, **fields)
            else:
                person = PersonResult(tid, {}, people.box_xyxy[i], confidences={}, box_space=self.box_space, **fields)
            out.append(person)
        return out
