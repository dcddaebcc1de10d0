"""Helpers shared by the perf/ benchmarks: the runtime config they run under, its budgets, demo inputs.

Budgets come from the runtime config (``EDGEMESH_PERF_PROFILE``, default ``cpu-2core``), the one
source of the numbers. The schema has a frame budget (``budget.frame_budget_ms``) but no per-stage
budgets yet: ``stage_budget`` reads ``budget.stages.<field>`` when the schema has it and otherwise
falls back to the frame budget (no stage may take a whole frame), naming the fallback in its figure.

Every benchmark records its figures in ``benchmark.extra_info`` (``value`` and ``unit``, ``budget``,
``limit``, ``budget_source``, ratios), which ``perf/report.py`` reads back from the JSON.
"""

from __future__ import annotations

import dataclasses
import functools
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from edgemesh.modality import Modality
from edgemesh.runtime.config import RuntimeConfig, load_runtime_config

REPO = Path(__file__).resolve().parents[1]
DEMO = REPO / "edgemesh" / "data" / "demo"
MODELS = REPO / "edgemesh" / "models" / "default"  # the committed export (FP32 + INT8 mesh graphs)
PROFILE = os.environ.get("EDGEMESH_PERF_PROFILE", "cpu-2core")  # the runtime config every benchmark runs under
# Asserted limit = budget x this x the machine's speed factor (perf/machine_speed.py): absorbs a busy
# shared 2-core machine, still catches a 2x regression.
NOISE_MARGIN = float(os.environ.get("EDGEMESH_PERF_MARGIN", "1.5"))
UNSCALED_FIELDS = ("max_rss_mb",)  # budgets that are not times: a slower machine needs no more memory
SHORT_MAX_TIME_S = 0.5  # --benchmark-max-time below this is CI's short mode: heavy cases run fewer rounds
DEMO_FRAME = 5  # demo frame used for single-frame stages (every sensor present, both casualties in view)


def perf_config(**inference: Any) -> RuntimeConfig:
    """The profile benchmarks run under, with ``inference`` fields overridden (e.g. precision="fp32")."""
    config = load_runtime_config(PROFILE)
    if inference:
        config = dataclasses.replace(config, inference=dataclasses.replace(config.inference, **inference))
    return config


@functools.lru_cache(maxsize=1)
def machine_factor() -> float:
    """This machine's speed factor against the perf profile's reference machine (>= 1; perf/machine_speed.py)."""
    from machine_speed import speed_factor

    return speed_factor(perf_config().budget.stages.machine_calibration_ms)


@dataclass(frozen=True)
class Budget:
    """A budget, where it came from, and the asserted limit: budget x NOISE_MARGIN, and for a time
    (``scaled``) x the machine's speed factor too."""

    value: float  # ms, or the unit of the figure it bounds (MB, s)
    source: str
    scaled: bool = True  # a time: scaled by how much slower this machine is than the profile's reference

    @property
    def factor(self) -> float:
        return machine_factor() if self.scaled else 1.0

    @property
    def limit(self) -> float:
        return self.value * NOISE_MARGIN * self.factor

    @property
    def how(self) -> str:
        """How the limit follows from the budget, for messages: ``x1.5 margin x2.10 machine``."""
        return f"x{NOISE_MARGIN:g} margin" + (f" x{self.factor:.2f} machine" if self.scaled else "")


def stage_budget(config: RuntimeConfig, field: str, people: int = 1, fallback: Budget | None = None) -> Budget:
    """``budget.stages.<field>`` (x ``people`` for a ``*_per_person`` field), else ``fallback``, else the
    frame budget (no stage may take a whole frame)."""
    stages = getattr(config.budget, "stages", None)
    if stages is not None and hasattr(stages, field):
        scale = people if field.endswith("_per_person") else 1
        return Budget(float(getattr(stages, field)) * scale, f"{config.name}: budget.stages.{field}"
                      + (f" x {people}" if scale > 1 else ""), scaled=field not in UNSCALED_FIELDS)
    missing = f"schema has no budget.stages.{field} yet"
    if fallback is not None:
        return Budget(fallback.value, f"{fallback.source} ({missing})", fallback.scaled)
    return Budget(config.budget.frame_budget_ms, f"{config.name}: budget.frame_budget_ms ({missing})")


def persons(count: int) -> str:
    return f"{count} person" if count == 1 else f"{count} people"


def is_short_mode(request) -> bool:
    """True under CI's ``--benchmark-max-time=0.05`` (heavy cases then time fewer rounds)."""
    max_time = request.config.getoption("benchmark_max_time", None)
    return max_time is not None and float(max_time) < SHORT_MAX_TIME_S


def record_and_check(benchmark, label: str, budget: Budget, value: float | None = None, unit: str = "ms",
                     **extra: Any) -> float:
    """Record and print ``value`` (default: the benchmark's median, ms) against ``budget`` (same unit);
    assert it is within the limit. -> the value."""
    if value is None:
        if benchmark.stats is None:  # --benchmark-disable: ran once, nothing timed
            return float("nan")
        value = benchmark.stats.stats.median * 1e3
        extra["min_ms"] = benchmark.stats.stats.min * 1e3
    benchmark.extra_info.update(label=label, value=value, unit=unit, budget=budget.value, limit=budget.limit,
                                budget_source=budget.source, machine_factor=budget.factor, **extra)
    print(f"\n{label}: {value:.3f} {unit} (budget {budget.value:g} {unit} from {budget.source}, "
          f"limit {budget.how} = {budget.limit:.4g} {unit})")
    assert value <= budget.limit, (f"{label}: expected <= {budget.limit:.4g} {unit} "
                                   f"({budget.source} {budget.how}), got {value:.2f} {unit}")
    return value


def median_ms_without(obj: Any, attr: str, call, rounds: int = 20) -> float:
    """Median wall time (ms) of ``call()`` over ``rounds`` with ``obj.attr`` set to None (a stage taken out for
    comparison, e.g. a detector's refiner or zoom windows), restored afterwards."""
    kept, times = getattr(obj, attr), []
    setattr(obj, attr, None)
    try:
        for _ in range(rounds):
            t0 = time.perf_counter()
            call()
            times.append(time.perf_counter() - t0)
    finally:
        setattr(obj, attr, kept)
    return float(np.median(times)) * 1e3


def sweep_128_beams(rng: np.random.Generator, beams: int = 128, azimuth_steps: int = 1024) -> np.ndarray:
    """(beams * azimuth_steps, 4) float32: a spinning 128-beam scan (x forward, y left, z up) of a
    flat ground 0.6 m below the sensor, walls at 25 m and people-sized boxes; every beam returns."""
    elevation = np.deg2rad(np.linspace(-25.0, 15.0, beams))[:, None]  # (beams, 1)
    azimuth = np.linspace(-np.pi, np.pi, azimuth_steps, endpoint=False)[None]  # (1, steps)
    down = np.sin(elevation) < -1e-3
    with np.errstate(divide="ignore"):
        ground_r = np.where(down, 0.6 / -np.sin(elevation), np.inf)
    r = np.minimum(ground_r, 25.0 / np.maximum(np.cos(elevation), 1e-3)) * np.ones_like(azimuth)
    people = (np.abs(np.angle(np.exp(1j * (azimuth - np.deg2rad([[-20], [-5], [10], [25]]))))) < 0.04).any(axis=0)
    r = np.where(people[None] & (elevation > -0.12), np.minimum(r, 6.0), r)  # (beams, steps)
    r = r + rng.normal(0.0, 0.02, r.shape)
    xyz = np.stack([r * np.cos(elevation) * np.cos(azimuth), r * np.cos(elevation) * np.sin(azimuth),
                    r * np.sin(elevation)], axis=-1).reshape(-1, 3)
    return np.concatenate([xyz, rng.uniform(0, 1, (xyz.shape[0], 1))], axis=1).astype(np.float32)


def demo_source():
    from edgemesh.runtime.sources import RecordingSource

    return RecordingSource(DEMO)


def demo_views(source, frame) -> dict:
    """The demo rig's camera views by modality (RGB, IR) with the frame's LiDAR transform."""
    calib = source.calibration
    views = {Modality.RGB: calib.rgb_view(frame.T_lidar_to_cam), Modality.IR: calib.ir_view(frame.T_lidar_to_cam)}
    return {m: v for m, v in views.items() if v is not None}


@functools.lru_cache(maxsize=None)
def mesh_stage(precision: str):
    """The runtime's MeshStage over the committed graphs at ``precision``, the perf profile's other settings."""
    from edgemesh.runtime.manifest import load_manifest
    from edgemesh.runtime.stages.mesh import MeshStage

    return MeshStage(load_manifest(MODELS), perf_config(precision=precision).inference)


def graph_feed(manifest, subset: tuple[Modality, ...], batch: int, seed: int = 0) -> dict[str, np.ndarray]:
    """Normalised-crop-like inputs name -> (batch, C, H, W) float32 for ``subset`` (time does not depend on values)."""
    from edgemesh.runtime.stages.crops import CHANNELS

    rng = np.random.default_rng(seed)
    h, w = int(manifest.crop["height"]), int(manifest.crop["width"])
    return {m.value: rng.standard_normal((batch, CHANNELS[m], h, w)).astype(np.float32) for m in subset}


def rendered_scene(people: int, night: bool, seed: int = 4):
    """(RenderedFrame, Rig): a full frame of a random world scene with ``people`` people on the default rig."""
    from edgemesh.body import load_body_model
    from edgemesh_export.world.frame_render import render_frame
    from edgemesh_export.world.rig import default_rig
    from edgemesh_export.world.scene_sampler import SceneConfig, sample_scene

    rng = np.random.default_rng(seed)
    rig, model = default_rig(), load_body_model()
    scene = sample_scene(model, rng, rig, SceneConfig(people_range=(people, people)), night=night)
    return render_frame(model, scene, rig, rng), rig
