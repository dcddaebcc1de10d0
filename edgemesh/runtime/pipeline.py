"""The frame loop: ``Pipeline.process(frame) -> FrameResult``, ``Pipeline.finish() -> TriageReport``.

Stages, each timed into ``FrameResult.stage_times_ms``: ``validate`` (inputs, sensor choice,
budget drops, frame order), ``depth`` (LiDAR into each camera), ``detect`` (every N frames the
primary detector, else the cheap fallbacks; nothing to run: tracker prediction), ``track``
(ids; people to reconstruct = confirmed tracks), ``crop``, ``mesh`` (graph per person by its
valid modalities, one batch per subset), ``decode`` (SMPL joints, vertices on request,
translation with LiDAR refinement), ``alertness``; ``total`` is the whole frame. With ``mesh.lidar_root``,
``lidar_root`` (after ``crop``) reads lying bodies' directions over the ground from their LiDAR returns.

Nothing raised by one frame escapes ``process``: bad sensor input is dropped with a skip
record by ``validate_frame``; a failing detector, graph batch or alertness update leaves a
record and the rest of the frame goes on; a failure of a whole-frame stage makes the frame
skipped with the stage and the reason. The frame budget (``BudgetGovernor``) may skip frames,
drop modalities or detect less often; each action is reported in ``budget_actions``.

``Pipeline.stream(frames)``, and its push-style form ``submit(frame)`` (which returns the
previous frame's result) with ``flush()``, give the same results with the work split in two
halves (``_front``: validate to crop; ``_back``: mesh to alertness) and a frame's back half run
on a second thread while the next frame's front half runs: the loop's throughput is then about
its slower half's. The tracker, detectors and crops belong to the front; the mesh graphs,
decoder, alertness and depth memory to the back; only the budget governor is shared (under a
lock), and it sees each frame's time one frame later than ``process`` would.
"""

from __future__ import annotations

import dataclasses
import threading
import time
from concurrent.futures import Future, ThreadPoolExecutor, wait
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Iterator, Sequence

import numpy as np

from edgemesh.body.model import BodyModel, load_body_model
from edgemesh.errors import ManifestError
from edgemesh.modality import Modality, parse_modality
from edgemesh.runtime.budget import BudgetGovernor, FramePlan
from edgemesh.runtime.calibration import Calibration
from edgemesh.runtime.config import RuntimeConfig, load_runtime_config
from edgemesh.runtime.inputs import SensorFrame, SkipRecord, validate_frame
from edgemesh.runtime.manifest import Manifest, load_manifest
from edgemesh.runtime.results import FrameResult, PersonResult
from edgemesh.runtime.session import limit_blas_threads
from edgemesh.runtime.stages.alertness import AlertnessBook, occluded_by_nearer
from edgemesh.runtime.stages.crops import CropSpec, CropStage, People, PersonCrops, longest_side
from edgemesh.runtime.stages.decode import Decoded, Decoder
from edgemesh.runtime.stages.depth import lidar_depths
from edgemesh.runtime.stages.ground_contact import up_in_camera
from edgemesh.runtime.stages.lidar_root import BinPosterior, apply_axes, body_axes
from edgemesh.track.depth_memory import DepthMemory
from edgemesh.track.root_guard import RootFlipGuard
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


@dataclass
class _Work:
    """A frame's people between tracking and the mesh: what ``_reconstruct`` needs."""

    timestamp: float | None
    views: dict
    det: FrameDetections | None
    people: People
    alive: list[int]  # every live track's id (alertness and depth memory forget the others)
    crops: PersonCrops | None = None  # None when nobody is to be reconstructed
    ground_axes: np.ndarray | None = None  # (P,3) lying bodies' directions from LiDAR (mesh.lidar_root), NaN: none


@dataclass
class _Front:
    """One frame after ``Pipeline._front``: its plan, stage times and skips so far, and the work left."""

    times: dict[str, float]
    skips: list[SkipRecord]
    state: dict[str, str]  # the stage running, for a failure's record
    plan: FramePlan
    index: int = -1
    timestamp: Any = None
    present: tuple[Modality, ...] = ()
    ran: list[str] = field(default_factory=list)  # the detectors that ran
    skipped: bool = False
    work: _Work | None = None
    front_ms: float = 0.0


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
        self.crops = CropStage(spec, self.calib, cfg.mesh, self.box_space, cfg.detector.ir_warm.depth_guess_m,
                               cfg.detector.lidar_cluster)
        self.decoder = Decoder(self.body, spec.focal_px, spec.crop_hw, cfg.mesh, return_vertices)
        self.tracker = Tracker(cfg.tracker)
        self.alertness = AlertnessBook(cfg.alertness)
        self.depth_memory = DepthMemory(cfg.mesh.lidar_depth_carry_s)
        self.root_posterior = (BinPosterior.from_manifest(self.manifest.raw.get("model") or {}, self.body.J_template,
                                                          cfg.mesh.lidar_root_sigma_deg, cfg.mesh.lidar_root_decision)
                               if self.mesh.root_bins else None)
        self.root_guard = RootFlipGuard(cfg.mesh.root_flip_max_turn_deg, cfg.mesh.root_flip_confirm_frames)
        self.governor = BudgetGovernor(cfg.budget, cfg.detector.detect_every_n_frames)
        self.book = TriageBook()
        self.notes = list(self.detection.notes) + ([blas_note] if blas_note else []) + \
            ([f"mesh graphs: {self.mesh.precision_note}"] if self.mesh.precision_warning else [])
        self._since_primary: int | None = None  # frames since the primary detector last ran (None: never)
        self._last_t: float | None = None
        self._governor_lock = threading.Lock()  # submit(): plan() and record() run on two threads
        self._worker: ThreadPoolExecutor | None = None  # submit()'s thread for the back half, made on first use
        self._pending: Future | None = None  # the submitted frame whose back half runs there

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
        if self._pending is not None:
            raise RuntimeError("process(): a frame submitted with submit() is still pending; call flush() first")
        return self._back(self._front(frame, boxes))

    def submit(self, frame: SensorFrame, boxes: Any = None) -> FrameResult | None:
        """Push-style overlap: runs ``frame``'s stages up to the crops now, starts its mesh, decode and
        alertness on a second thread, and returns the previous submitted frame's result (None for the
        first). ``flush()`` returns the last one. The results equal ``process``'s, one frame later,
        except that the budget governor sees each frame's time one frame later too."""
        front = self._front(frame, boxes)  # runs while the previous frame's back half does
        previous = self.flush()
        if self._worker is None:
            self._worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="edgemesh-mesh")
        self._pending = self._worker.submit(self._back, front)
        return previous

    def flush(self) -> FrameResult | None:
        """The result of the frame ``submit`` left running (None when there is none)."""
        pending, self._pending = self._pending, None
        return None if pending is None else pending.result()

    def stream(self, frames: Iterable[SensorFrame]) -> Iterator[FrameResult]:
        """``submit`` over ``frames``: their results in order, each frame's mesh, decode and alertness
        overlapping the next frame's validate, depth, detect, track and crop. On two or more cores the
        loop's throughput approaches its slower half instead of the sum of both."""
        for frame in frames:
            result = self.submit(frame)
            if result is not None:
                yield result
        result = self.flush()
        if result is not None:
            yield result

    def _front(self, frame: SensorFrame, boxes: Any) -> _Front:
        """The stages up to the crops (validate, depth, detect, track, crop) of one frame."""
        start = time.perf_counter()
        with self._governor_lock:
            plan = self.governor.plan()
        out = _Front(times={}, skips=[], state={"stage": "validate"}, plan=plan)
        out.index = int(frame.frame_index) if isinstance(getattr(frame, "frame_index", None), (int, np.integer)) else -1
        out.timestamp = getattr(frame, "timestamp_s", None)
        try:
            if not isinstance(frame, SensorFrame):
                raise TypeError(f"expected a SensorFrame, got {type(frame).__name__}")
            if out.plan.skip:
                out.skips.append(SkipRecord(None, "frame dropped to catch up with the sensors (over budget)",
                                            stage="budget"))
                out.skipped = True
            else:
                with self._clock("validate", out.times, out.state):
                    clean = self._validate(frame, out.plan.dropped, out.skips)
                out.timestamp, out.present = clean.timestamp_s, clean.present()
                if not out.present:
                    out.skipped = True
                else:
                    out.work = self._people(clean, boxes, out)
        except Exception as exc:  # a whole-frame stage failed: the frame is skipped, the loop goes on
            out.skips.append(SkipRecord(None, f"{type(exc).__name__}: {exc}", stage=out.state["stage"]))
            out.skipped, out.work = True, None
        out.front_ms = (time.perf_counter() - start) * 1000.0
        return out

    def _back(self, front: _Front) -> FrameResult:
        """The stages from the mesh on (mesh, decode, alertness) of a frame ``_front`` prepared, and its result."""
        start = time.perf_counter()
        persons: list[PersonResult] = []
        if front.work is not None:
            try:
                persons = self._reconstruct(front.work, front)
            except Exception as exc:  # a whole-frame stage failed: the frame is skipped, the loop goes on
                front.skips.append(SkipRecord(None, f"{type(exc).__name__}: {exc}", stage=front.state["stage"]))
                front.skipped, persons = True, []
        times = front.times
        times["total"] = front.front_ms + (time.perf_counter() - start) * 1000.0
        with self._governor_lock:
            actions = () if front.plan.skip else tuple(self.governor.record(front.index, times["total"]))
        timestamp = front.timestamp
        number = isinstance(timestamp, (int, float, np.integer, np.floating)) and not isinstance(timestamp, bool)
        ts = float(timestamp) if number and np.isfinite(timestamp) else None
        result = FrameResult(front.index, ts, tuple(persons), times, front.skipped, tuple(front.skips), actions,
                             front.present, tuple(front.ran))
        self.book.add(result)
        return result

    def finish(self) -> TriageReport:
        """The per-casualty triage report of every frame processed or submitted so far, with the run's
        statistics (a submitted frame still running is waited for; ``flush()`` still returns it)."""
        if self._pending is not None:
            wait([self._pending])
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

    def _people(self, clean: SensorFrame, boxes: Any, front: _Front) -> _Work:
        times, skips, state = front.times, front.skips, front.state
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
            due = self._since_primary is None or self._since_primary >= front.plan.detect_every_n - 1
            det = self.detection.run(clean, views, depths, boxes, due, skips)
            front.ran.extend(det.ran if det is not None else ())
            if det is not None and det.primary:
                self._since_primary = 0
            elif self._since_primary is not None:
                self._since_primary += 1
        with self._clock("track", times, state):
            people, alive = self._track(det, clean.timestamp_s)
        work = _Work(clean.timestamp_s, views, det, people, alive)
        if len(people):
            with self._clock("crop", times, state):
                work.crops = self.crops(clean, people, views, depths)
            lidar = depths.get(self.box_space)
            if self.config.mesh.lidar_root and lidar is not None:
                with self._clock("lidar_root", times, state):
                    try:  # a refinement: its failure leaves the graphs' roots, never the frame
                        work.ground_axes = body_axes(lidar.points_cam, views[self.box_space], people.box_xyxy,
                                                     work.crops.person_depth_m, self.config.mesh,
                                                     self.config.detector.lidar_cluster, work.crops.lidar_heights_m)
                    except Exception as exc:
                        skips.append(SkipRecord(Modality.LIDAR, f"lying root directions: {type(exc).__name__}: {exc}",
                                                dropped=False, stage="lidar_root"))
        return work

    def _reconstruct(self, work: _Work, front: _Front) -> list[PersonResult]:
        """Mesh, decode and alertness of the people ``_people`` tracked and cropped."""
        times, skips, state = front.times, front.skips, front.state
        self.alertness.forget(work.alive)  # here, not at tracking: the previous frame's updates are done
        self.depth_memory.forget(work.alive)
        self.root_guard.forget(work.alive)
        people, det, crops = work.people, work.det, work.crops
        if crops is None:
            return []
        with self._clock("mesh", times, state):
            mesh = self.mesh(crops.inputs, crops.valid, skips)
        ran = mesh.ran()
        from_lidar = np.zeros(len(people), bool)
        if work.ground_axes is not None:  # lying roots onto their LiDAR direction, in place, before the guard
            try:
                from_lidar = apply_axes(mesh.rotmat, work.ground_axes, up_in_camera(work.views[self.box_space]), ran,
                                        self.config.mesh.lidar_root_max_tilt_deg, self.root_posterior,
                                        mesh.root_logits, mesh.root_residual)
            except Exception as exc:  # the roots turned before the failure keep their turn (each one whole)
                skips.append(SkipRecord(None, f"lying roots from LiDAR: {type(exc).__name__}: {exc}", dropped=False,
                                        stage="lidar_root"))
        held = self.root_guard(people.track_id, mesh.rotmat, ran)  # flipped heading bins held back, in place
        decoded, source = None, np.array([None] * len(people), object)
        with self._clock("decode", times, state):
            if ran.any():
                decoded, source[ran] = self._decode(people, det, mesh, crops, work.views, ran, work.timestamp)
        with self._clock("alertness", times, state):
            return self._results(people, det, mesh, decoded, source, held, from_lidar, work.timestamp, skips)

    def _decode(self, people: People, det: FrameDetections | None, mesh, crops, views: dict, ran: np.ndarray,
                t: float | None) -> tuple[Decoded, np.ndarray]:
        """SMPL decoding of the meshed people ``ran``, with depth from LiDAR, the track's carried
        LiDAR depth or the body's size; returns it and each one's ``depth_source`` (Q,)."""
        ids, box, measured = people.track_id[ran], people.box_xyxy[ran], crops.person_depth_m[ran]
        found_by = self._box_sources(det, people.proposal_index[ran])
        depth, carried = self.depth_memory.fill(ids, box, measured, t, found_by)
        view = views.get(self.box_space)
        contact = crops.ground_contact[ran] & ~carried
        decoded = self.decoder(mesh.rotmat[ran], mesh.betas[ran], mesh.cam[ran], crops.crop_K[ran], depth,
                               trusted=carried, box_long_px=longest_side(box),
                               fx_px=None if view is None else float(view.K[0, 0]), near_side=contact)
        self.depth_memory.store(ids, box, measured, decoded.lidar_refined & ~carried, t, found_by)
        measured_by = np.where(carried, "carried", np.where(contact, "ground", "lidar"))
        source = np.where(decoded.lidar_refined, measured_by, np.where(decoded.size_placed, "size", "image"))
        return decoded, source

    @staticmethod
    def _box_sources(det: FrameDetections | None, proposal_index: np.ndarray) -> list[tuple[int, ...]]:
        """Per person, the modality columns whose detectors found its box (() for a tracker prediction)."""
        if det is None:
            return [()] * len(proposal_index)
        found = det.proposals.source_index >= 0
        return [tuple(np.flatnonzero(found[j]).tolist()) if j >= 0 else () for j in proposal_index.tolist()]

    def _track(self, det: FrameDetections | None, t: float) -> tuple[People, list[int]]:
        """The people to reconstruct (confirmed tracks), and the ids of every live track."""
        if det is not None:
            snap = self.tracker.update(det.proposals.box_xyxy, t, det.proposals.centroid_cam)
        else:
            snap = self.tracker.predict(t)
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
        return People(snap.track_id[rows], box, ir_box, depth, index), snap.track_id.tolist()

    def _results(self, people: People, det: FrameDetections | None, mesh, decoded, depth_source: np.ndarray,
                 root_held: np.ndarray, from_lidar: np.ndarray, t: float, skips: list[SkipRecord]) -> list[PersonResult]:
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
                              depth_source=str(depth_source[i]), root_held=bool(root_held[i]),
                              root_from_lidar=bool(from_lidar[i]),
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
