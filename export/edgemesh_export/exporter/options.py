"""Export options and limits: validated once on construction, never silently changed later.

No torch here: the CLI parser builds and validates these before anything heavy is imported.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from edgemesh.modality import MODALITIES, Modality, all_subsets, parse_subset, subset_name

from edgemesh_export.model.config import ROOT_READOUTS

from .errors import ExportError

# The TorchScript exporter (torch.onnx.export(dynamo=False)) writes opsets 14..20 here: 14 is the
# first with scaled_dot_product_attention's symbolic, 20 the exporter's maximum.
SUPPORTED_OPSETS = (14, 20)
DEFAULT_OPSET = 17  # LayerNormalization is one op from 17 on (ORT runs it fused)
ACTIVATION_TYPES = ("s8", "u8")
CALIBRATION_METHODS = ("minmax", "entropy", "percentile")
INT8_MODES = ("static", "dynamic", "mixed", "static_full")
DEFAULT_OUT_NAME = "onnx"  # -o default: CHECKPOINT_DIR/onnx


@dataclass(frozen=True)
class ExportLimits:
    """Thresholds of the export, each with its trade-off."""

    # FP32 graph vs PyTorch, max abs difference of rotation matrices and betas: float reorderings
    # stay ~1e-6; anything near 1e-4 means an op exported wrongly.
    parity_max_abs: float = 1e-4
    # Fewest held-out samples to calibrate INT8 on: fewer give min/max ranges set by a few outliers.
    min_calibration_samples: int = 32
    default_calibration_samples: int = 128  # used when --calibration names a folder or recording
    # Fewest held-out samples (disjoint from calibration) to score INT8 against FP32 on.
    min_accuracy_samples: int = 16
    # Scored at most (the rest of the split after calibration). 256 left the INT8-FP32 MPJPE delta a
    # noise of about 2 mm for a model with root bins, where a sample whose bin flips moves by hundreds
    # of mm (session 13), and 582-744 still +-3 mm (session 15); more only costs export time (seconds
    # at 64 x 48).
    max_accuracy_samples: int = 4000
    # Median per-sample INT8 vs FP32 MPJPE on the hold-out above which the INT8 graph is refused (export
    # fails): beyond this the quantised graph is broken, not merely less precise. The median, not the
    # mean: with root bins the 2-4 % of crops whose heading is ambiguous flip bins under any small
    # perturbation (one grey level of camera noise flips about as many in FP32; docs/int8_findings.md,
    # session 15) and set the mean (15-24 mm in mixed mode), while every other sample stays within 1-2 mm.
    int8_max_median_mpjpe_vs_fp32_mm: float = 10.0
    # Goal of issue 5: INT8 at most this much worse than FP32 against ground truth (warned, stored).
    int8_goal_mpjpe_delta_mm: float = 2.0
    int8_goal_speedup: float = 1.8  # goal of issue 5: INT8 latency at least this many times lower
    parity_samples: int = 8  # generated crops for parity runs (export and --check); first one also at batch 1
    parity_seed: int = 20240  # seed of those crops, recorded so --check rebuilds the same inputs
    calibration_batch: int = 8  # samples per calibration run of the augmented graph
    latency_batches: tuple[int, ...] = (1, 4)  # batch sizes timed (people per frame)
    latency_threads: int = 2  # onnxruntime intra-op threads when timing (this machine: 2 cores)
    latency_warmup: int = 3  # untimed runs first (allocations, caches)
    latency_repeats: int = 20  # timed runs per graph and batch; the median is stored


@dataclass(frozen=True)
class ExportOptions:
    """What ``edgemesh export`` was asked to do. Built by the CLI or by code; validated here."""

    checkpoint: Path
    out_dir: Path | None = None  # None: CHECKPOINT_DIR/onnx
    # None: every non-empty subset of the modalities the checkpoint was trained on (seven for a full model).
    subsets: tuple[tuple[Modality, ...], ...] | None = None
    int8: bool = False
    # N (samples from the checkpoint's data_dir), a samples folder, or a recording (docs/recording_format.md)
    calibration: str | None = None
    calibration_count: int | None = None  # with a folder or recording: how many samples calibrate
    calibration_split: str = "test"  # of a samples folder: held out from training (train uses train and val)
    # runtime profile whose input checks, crop validity rules and cheap detectors cut a recording's crops
    calibration_profile: str = "cpu-2core"
    calibration_method: str = "minmax"
    int8_activation: str = "s8"  # QDQ activation type; s8 measured >= u8 here (int8.py docstring)
    # static: QDQ unifier calibrated on held-out crops (issue 5); dynamic: blocks' + head's MatMuls quantised
    # per run, no calibration: 1.1-1.3x faster than static for rgb here, on a par for 3 modalities (int8_findings.md)
    # static_full (default): the stem's convs and the blocks' and head's MatMuls in one calibrated QDQ pass,
    # as fast as mixed (convs QDQ + MatMuls dynamic) and as accurate (int8_findings.md, session 15)
    int8_mode: str = "static_full"  # INT8_MODES; exporter/int8.py and docs/int8_findings.md say why
    # quant_pre_process (shape inference + basic optimisation) before quantising, as onnxruntime advises;
    # False measured 8-20 % faster INT8 here with the same kernels, cause not found (docs/int8_findings.md)
    int8_pre_process: bool = True
    # onnxslim over every graph written (exporter/simplify.py): shape-op chains folded, 5-10 % faster INT8
    simplify: bool = True
    opset: int = DEFAULT_OPSET
    body_model: Path | None = None  # None: the bundled open model (edgemesh.body.load_body_model())
    # root-bin models: the root bin the graphs pick (model/root_readout.py); auto = min_risk for them
    root_readout: str = "auto"
    overwrite: bool = False  # replace an existing output folder
    measure_latency: bool = True
    share_weights: bool = True  # one deduplicated weights.bin for all graphs (pack.py); False: self-contained files
    limits: ExportLimits = field(default_factory=ExportLimits)

    def __post_init__(self) -> None:
        object.__setattr__(self, "checkpoint", Path(self.checkpoint))
        if self.out_dir is not None:
            object.__setattr__(self, "out_dir", Path(self.out_dir))
        if self.body_model is not None:
            object.__setattr__(self, "body_model", Path(self.body_model))
        lo, hi = SUPPORTED_OPSETS
        if not isinstance(self.opset, int) or not lo <= self.opset <= hi:
            raise ExportError(f"--opset: expected an integer in {lo}..{hi} (the TorchScript exporter's range "
                              f"with attention), got {self.opset!r}")
        if self.subsets is not None and not self.subsets:
            raise ExportError("--subsets: expected at least one modality subset, got none")
        if self.int8_activation not in ACTIVATION_TYPES:
            raise ExportError(f"int8 activation type: expected one of {ACTIVATION_TYPES}, got {self.int8_activation!r}")
        if self.root_readout not in ROOT_READOUTS:
            raise ExportError(f"--root-readout: expected one of {ROOT_READOUTS}, got {self.root_readout!r}")
        if self.int8_mode not in INT8_MODES:
            raise ExportError(f"int8 mode: expected one of {INT8_MODES}, got {self.int8_mode!r}")
        if self.calibration_method not in CALIBRATION_METHODS:
            raise ExportError(f"--calibration-method: expected one of {CALIBRATION_METHODS}, "
                              f"got {self.calibration_method!r}")
        if self.int8 and self.calibration is None:
            raise ExportError("--int8: expected --calibration N|SAMPLES_DIR|RECORDING (held-out crops to "
                              "calibrate on), got none")
        if not self.int8 and (self.calibration is not None or self.calibration_count is not None):
            raise ExportError("--calibration: only used with --int8; add --int8 or drop --calibration")
        if self.calibration_count is not None and self.calibration_count < 1:
            raise ExportError(f"--calibration-count: expected a positive integer, got {self.calibration_count}")
        if self.calibration is not None and self.calibration.isdigit() and self.calibration_count is not None:
            raise ExportError("--calibration-count: expected only with --calibration SAMPLES_DIR|RECORDING; "
                              f"--calibration {self.calibration} already gives the count")

    @property
    def output_dir(self) -> Path:
        return self.out_dir if self.out_dir is not None else self.checkpoint.parent / DEFAULT_OUT_NAME

    @property
    def precisions(self) -> tuple[str, ...]:
        return ("fp32", "int8") if self.int8 else ("fp32",)


def parse_subsets(text: str) -> tuple[tuple[Modality, ...], ...]:
    """``all`` or a comma list like ``rgb,rgb+lidar`` -> canonical subsets, deduplicated, canonical order."""
    text = text.strip()
    if text.lower() == "all":
        return tuple(all_subsets())
    wanted: set[tuple[Modality, ...]] = set()
    for part in (p.strip() for p in text.split(",")):
        if not part:
            continue
        try:
            wanted.add(parse_subset(part))
        except ValueError as exc:
            allowed = ", ".join(m.value for m in MODALITIES)
            raise ExportError(f"--subsets {text!r}: {exc} (subsets join {allowed} with '+', "
                              "e.g. 'rgb,rgb+lidar', or 'all')") from None
    if not wanted:
        raise ExportError(f"--subsets: expected 'all' or e.g. 'rgb,rgb+lidar', got {text!r}")
    return tuple(s for s in all_subsets() if s in wanted)


def subset_names(subsets: tuple[tuple[Modality, ...], ...]) -> list[str]:
    return [subset_name(s) for s in subsets]
