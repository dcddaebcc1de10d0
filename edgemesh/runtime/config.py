"""Runtime configuration: one frozen tree of typed sections, loaded from YAML and validated.

``load_runtime_config("cpu-2core")`` loads a bundled profile by name, or any YAML file by
path. Unknown keys, wrong types and out-of-range values raise ``ConfigError`` naming the key
path, what was expected and what came. Sizes of the network inputs (crop, detector input) are
not configured here: they are read from the export manifest.

Bundled profiles are looked up as package data in ``edgemesh.configs`` first (an installed
wheel maps ``runtime_configs/`` there), then in the repository's ``runtime_configs/``.
"""

from __future__ import annotations

import importlib.resources
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, Sequence

import yaml

from edgemesh.alertness.motor import MotorAlertnessConfig
from edgemesh.detect.associate import AssociationParams
from edgemesh.detect.hog import HogParams, hog_available
from edgemesh.detect.ir_warm import IrWarmParams
from edgemesh.detect.learned import LearnedDetectorParams
from edgemesh.detect.lidar_cluster import LidarClusterParams
from edgemesh.detect.onnx_detector import OnnxDetectorParams
from edgemesh.detect.zoom import ZoomParams
from edgemesh.errors import ConfigError
from edgemesh.runtime.budget import BudgetParams
from edgemesh.runtime.schema import from_mapping, param, to_mapping
from edgemesh.runtime.stages.params import MeshParams
from edgemesh.track.tracker import TrackerParams
from edgemesh.safe_yaml import safe_load

KNOWN_PROVIDERS = ("TensorrtExecutionProvider", "CUDAExecutionProvider", "CPUExecutionProvider")
DETECTOR_KINDS = ("onnx", "lidar_cluster", "ir_warm", "hog", "caller")
FALLBACK_KINDS = ("lidar_cluster", "ir_warm", "hog")
REPO_PROFILES_DIR = Path(__file__).resolve().parents[2] / "runtime_configs"
PACKAGE_PROFILES = "edgemesh.configs"


@dataclass(frozen=True)
class InferenceConfig:
    precision: Literal["auto", "fp32", "int8"] = param(
        "auto", "graph precision. auto: int8 where the CPU has an integer dot product (x86 VNNI / AMX, ARM "
                "dotprod: about twice as fast, a little less accurate), fp32 elsewhere (AVX2 alone: INT8 no "
                "faster and off by saturation; edgemesh/runtime/cpu_features.py)")
    execution_providers: tuple[str, ...] = param(
        ("CPUExecutionProvider",),
        "onnxruntime providers, most preferred first; unavailable ones are skipped, CPU is always the last resort")
    intra_op_threads: int = param(
        2, "threads inside one operator (0: onnxruntime decides): match the cores left free for the "
           "robot", lo=0, hi=256)
    inter_op_threads: int = param(
        1, "threads across independent operators (0: onnxruntime decides): >1 helps only wide graphs", lo=0, hi=256)
    blas_threads: int = param(
        1, "threads of numpy's BLAS (process-wide, via threadpoolctl when installed; 0 leaves them): more contend "
           "with onnxruntime on few cores (4-body LBS with vertices: 13 ms at 2 threads, 1-4 ms at 1)", lo=0, hi=256)
    allow_spinning: bool = param(
        False, "onnxruntime's worker threads busy-wait between runs: a little lower latency on idle cores, but on "
               "a shared 2-core CPU they starve the loop's numpy stages (measured 2-5x slower frames)")
    overlap_frames: bool = param(
        False, "`edgemesh run` runs a frame's mesh, decode and alertness on a second thread while the next frame "
               "is detected and cropped (Pipeline.stream): more frames a second on 2+ cores, each result a frame "
               "later, budget actions a frame late; the Python API's process() never overlaps")
    tensorrt_fp16: bool = param(True, "let TensorRT run fp32 layers in fp16: faster on Jetson, tiny accuracy cost")
    tensorrt_cache_dir: str | None = param(
        None, "where TensorRT keeps built engines (null: no cache, minutes of build at every start)")

    def __post_init__(self) -> None:
        for i, name in enumerate(self.execution_providers):
            if name not in KNOWN_PROVIDERS:
                raise ConfigError(f"execution_providers[{i}]: expected one of {', '.join(KNOWN_PROVIDERS)}, got {name!r}")
        if len(set(self.execution_providers)) != len(self.execution_providers):
            raise ConfigError(f"execution_providers: expected no repeats, got {list(self.execution_providers)}")


@dataclass(frozen=True)
class DetectorConfig:
    kind: Literal["onnx", "lidar_cluster", "ir_warm", "hog", "caller"] = param(
        "onnx", "primary person detector: the learned ONNX one, LiDAR clusters, IR warm regions, OpenCV HOG "
                "(4.x only) or boxes given by the caller")
    fallbacks: tuple[str, ...] = param(
        ("lidar_cluster", "ir_warm"),
        "cheap detectors run when the primary's modality is missing and on frames between primary runs")
    fallbacks_between_primary: bool = param(
        True, "also run the fallbacks as cheap proposals on frames between primary runs: finds newcomers sooner, "
              "but their looser boxes can start tracks of their own; false leaves those frames to the tracker")
    detect_every_n_frames: int = param(
        1, "run the primary detector every n-th frame, tracking in between: higher is faster, finds newcomers "
           "later", lo=1, hi=1000)
    onnx: OnnxDetectorParams = param(OnnxDetectorParams, "a generic single-image ONNX detector (onnx.model_path)")
    learned_models_dir: str | None = param(
        None, "export folder of the learned multimodal detector (`edgemesh detector export`); null: the mesh "
              "export's detector graphs if it lists any, else edgemesh/models/detector if it exists")
    learned: LearnedDetectorParams = param(LearnedDetectorParams, "the learned multimodal detector's thresholds")
    learned_precision: Literal["fp32", "int8"] | None = param(
        None, "the learned detector's graph precision; null: inference.precision (auto resolved the same way). "
              "Its small convolutional graphs can run faster in FP32 than in INT8 (perf/README.md)")
    learned_intra_op_threads: int | None = param(
        None, "threads inside each of the learned detector's operators; null: inference.intra_op_threads",
        lo=1, hi=256)
    box_refiner: bool = param(
        False, "look at each learned-detector box again at the camera's full resolution and correct it "
               "(edgemesh.detect.box_refine): tighter boxes on far and lying people, about 1.5 ms per box and "
               "pass (learned.refine_passes)")
    box_refiner_dir: str | None = param(
        None, "export folder of the box refiner (`edgemesh detector refiner-export`); null: edgemesh/models/box_refiner")
    box_rescorer: bool = param(
        False, "with the box refiner rescoring (learned.refiner_score_weight > 0): score each refined box of the "
               "subsets the rescorer was trained for (RGB+LiDAR) by a small MLP on the box's detector score, quality, "
               "size, place and LiDAR returns (edgemesh.detect.box_rescore); its manifest's operating_threshold "
               "replaces learned.score_threshold there (edgemesh/models/box_rescorer/README.md)")
    box_rescorer_dir: str | None = param(
        None, "export folder of the box rescorer (`edgemesh detector rescorer-train`); null: edgemesh/models/box_rescorer")
    zoom: ZoomParams = param(ZoomParams, "the learned detector's zoom windows: far people at full resolution")
    lidar_cluster: LidarClusterParams = param(LidarClusterParams, "LiDAR ground removal, clustering and person gates")
    ir_warm: IrWarmParams = param(IrWarmParams, "IR warm-region segmentation")
    hog: HogParams = param(HogParams, "OpenCV HOG people detector (OpenCV 4.x only)")
    association: AssociationParams = param(AssociationParams, "merging boxes across modalities")

    def __post_init__(self) -> None:
        if self.kind == "hog" and not hog_available():
            raise ConfigError("kind: 'hog' needs cv2.HOGDescriptor, which this OpenCV (5.x) lacks; "
                              "expected one of onnx, lidar_cluster, ir_warm, caller")
        for i, name in enumerate(self.fallbacks):
            if name not in FALLBACK_KINDS:
                raise ConfigError(f"fallbacks[{i}]: expected one of {', '.join(FALLBACK_KINDS)}, got {name!r}")
            if name == "hog" and not hog_available():
                raise ConfigError(f"fallbacks[{i}]: 'hog' needs cv2.HOGDescriptor, which this OpenCV lacks")
        if self.box_rescorer and not (self.box_refiner and self.learned.refiner_score_weight > 0):
            raise ConfigError("box_rescorer: expected box_refiner true and learned.refiner_score_weight > 0 (the "
                              f"rescorer reads the refiner's quality), got box_refiner {self.box_refiner} and "
                              f"refiner_score_weight {self.learned.refiner_score_weight}")
        if len(set(self.fallbacks)) != len(self.fallbacks):
            raise ConfigError(f"fallbacks: expected no repeats, got {list(self.fallbacks)}")

    def learned_threads(self, inference: "InferenceConfig") -> int:
        """Intra-op threads of the learned detector and its box refiner: ``learned_intra_op_threads``, else
        ``inference.intra_op_threads``."""
        return inference.intra_op_threads if self.learned_intra_op_threads is None else self.learned_intra_op_threads


@dataclass(frozen=True)
class InputLimits:
    timestamp_tolerance_ms: float = param(
        50.0, "a sensor further from the frame time is stale and dropped: larger fuses more, misaligns movers", lo=0.0)
    reference_sensor: Literal["rgb", "lidar", "ir"] = param(
        "rgb", "whose timestamp is the frame time when the frame gives none (else the first present of rgb, lidar, ir)")
    max_image_side_px: int = param(4096, "longest image side accepted: bounds memory and time per frame", lo=16)
    max_image_pixels: int = param(16_777_216, "most pixels per image accepted", lo=256)
    max_points: int = param(
        600_000, "most LiDAR points per frame (a 128-beam sweep is ~260k): bounds clustering time", lo=1)
    max_abs_coordinate_m: float = param(1000.0, "points with a coordinate beyond this are garbage and dropped", lo=1.0)
    max_nonfinite_fraction: float = param(
        0.5, "a cloud with more NaN/inf points than this fraction is dropped; fewer are removed and "
             "reported", lo=0.0, hi=1.0)
    rotation_tolerance: float = param(
        1e-3, "how far a transform's rotation may be from orthonormal (max |R^T R - I|)", lo=0.0, lo_open=True)
    max_people_per_frame: int = param(
        6, "most people reconstructed per frame, best first: bounds the mesh stage's time", lo=1, hi=256)


@dataclass(frozen=True)
class RuntimeConfig:
    name: str = param("custom", "profile name, reported with the results")
    description: str = param("", "what the profile is for")
    inference: InferenceConfig = param(InferenceConfig, "onnxruntime settings")
    detector: DetectorConfig = param(DetectorConfig, "person detection")
    budget: BudgetParams = param(BudgetParams, "frame budget and what gives way")
    inputs: InputLimits = param(InputLimits, "input checks and sensor sync")
    tracker: TrackerParams = param(TrackerParams, "multi-person tracking")
    mesh: MeshParams = param(MeshParams, "person crops, choice of graph per person, LiDAR depth refinement")
    alertness: MotorAlertnessConfig = param(
        MotorAlertnessConfig, "motor alertness, thesis Algorithm 2 (fields in edgemesh/alertness/motor.py)")

    def to_dict(self) -> dict[str, Any]:
        return to_mapping(self)


def runtime_config_from_dict(data: Any, source: str = "<dict>") -> RuntimeConfig:
    """Validate a mapping (as from ``yaml.safe_load``) into a RuntimeConfig; errors name ``source``."""
    try:
        return from_mapping(RuntimeConfig, data)
    except ConfigError as exc:
        raise ConfigError(f"{source}: {exc}") from None


def bundled_profiles() -> dict[str, Path | Any]:
    """Profile name -> file, package data (``edgemesh.configs``) first, then ``runtime_configs/``."""
    found: dict[str, Any] = {}
    try:
        for entry in importlib.resources.files(PACKAGE_PROFILES).iterdir():
            if entry.name.endswith(".yaml"):
                found.setdefault(entry.name[: -len(".yaml")], entry)
    except (ModuleNotFoundError, FileNotFoundError, NotADirectoryError):
        pass
    if REPO_PROFILES_DIR.is_dir():
        for path in sorted(REPO_PROFILES_DIR.glob("*.yaml")):
            found.setdefault(path.stem, path)
    return found


def load_runtime_config(path_or_name: str | Path) -> RuntimeConfig:
    """Load a runtime config from a YAML path, or a bundled profile by name (e.g. ``"cpu-2core"``)."""
    text_source = str(path_or_name)
    path = Path(text_source).expanduser()
    if path.suffix in (".yaml", ".yml") or path.exists():
        if not path.is_file():
            raise ConfigError(f"runtime config {text_source!r}: expected a YAML file, none exists there")
        text = path.read_text(encoding="utf-8")
    else:
        profiles = bundled_profiles()
        if text_source not in profiles:
            raise ConfigError(f"runtime config {text_source!r}: expected a YAML path or a bundled profile "
                              f"({', '.join(sorted(profiles)) or 'none found'})")
        text = profiles[text_source].read_text(encoding="utf-8")
    try:
        data = safe_load(text)
    except yaml.YAMLError as exc:
        raise ConfigError(f"{text_source}: not valid YAML: {exc}") from None
    return runtime_config_from_dict(data, text_source)


def resolve_providers(preferred: Sequence[str], available: Sequence[str] | None = None) -> list[str]:
    """``preferred`` providers that onnxruntime offers here, in order, with CPU always last resort."""
    if available is None:
        import onnxruntime

        available = onnxruntime.get_available_providers()
    chosen = [p for p in preferred if p in available and p != "CPUExecutionProvider"]
    return chosen + ["CPUExecutionProvider"]


def fields_markdown() -> str:
    """The table of every config key, its default and trade-off, as in runtime_configs/README.md."""
    from edgemesh.runtime.schema import describe

    rows = ["| key | default | trade-off |", "|---|---|---|"]
    for key, default, doc in describe(RuntimeConfig):
        if not key.startswith("alertness."):
            rows.append(f"| `{key}` | `{default}` | {doc} |")
    rows.append("| `alertness.*` | see `edgemesh/alertness/motor.py` | `MotorAlertnessConfig`, thesis Algorithm 2 thresholds |")
    return "\n".join(rows)


if __name__ == "__main__":
    print(fields_markdown())
