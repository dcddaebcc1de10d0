"""``edgemesh export --check DIR``: re-verify an export folder.

Per graph: sha256 and embedded metadata against the manifest (the runtime's own
``verify_graph``) and the ONNX checker. Then parity runs on the generated crops recorded in the
manifest: FP32 vs PyTorch when the source checkpoint is still at its recorded path with its
recorded hash, and INT8 vs FP32 always. Thresholds come from this code's ExportLimits, not
from the manifest, so editing the manifest cannot loosen them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from edgemesh.body import BodyModel, load_body_model
from edgemesh.errors import BodyModelError, ManifestError
from edgemesh.runtime.cpu_features import int8_scoring_caveat
from edgemesh.runtime.manifest import (Manifest, check_sha256, load_manifest, read_embedded, sha256_file,
                                       verify_graph)
from edgemesh.vision.normalise import Normalisation

from .crops import generated_crops, subset_feed
from .errors import ExportError
from .measure import int8_accuracy, open_session, ort_runner, parity
from .onnx_meta import check_onnx
from .options import ExportLimits


@dataclass
class CheckReport:
    folder: Path
    lines: list[str] = field(default_factory=list)  # what passed or was skipped
    failures: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.failures


def _body_file(manifest: Manifest, body_model: Path | None) -> Path | None:
    """--body-model, else the file recorded at export, else None (the bundled model)."""
    recorded = (manifest.raw.get("created_by") or {}).get("body_model_file")
    return body_model if body_model is not None else (Path(recorded) if recorded else None)


def _body(path: Path | None, manifest: Manifest) -> BodyModel:
    try:
        body = load_body_model(path)
    except BodyModelError as exc:
        raise ExportError(f"--check: the body model is needed to score INT8 joints: {exc}; pass --body-model") from None
    want = manifest.body_model.get("identity")
    if body.identity != want:
        raise ExportError(f"--check: body model {path or 'bundled'} is {body.identity!r}, the manifest's is "
                          f"{want!r}; pass the export's body model with --body-model")
    return body


def _torch_parity(manifest: Manifest, crops: dict, body_file: Path | None, limits: ExportLimits,
                  threads: int, report: CheckReport) -> None:
    ckpt = manifest.root / manifest.source_checkpoint.get("file", "")  # relative to the export (or absolute: older exports)
    if not ckpt.is_file():
        report.lines.append(f"skipped FP32 vs PyTorch: source checkpoint {ckpt} is not there")
        return
    if sha256_file(ckpt) != manifest.source_checkpoint.get("sha256"):
        report.lines.append(f"skipped FP32 vs PyTorch: {ckpt} changed since the export (sha256 differs)")
        return
    from .source import load_source  # torch from here on
    from .wrapper import torch_runner

    # Graphs exported before the read-out was recorded picked the likeliest bin.
    source = load_source(ckpt, body_file, str(manifest.raw.get("model", {}).get("root_readout", "argmax")))
    for entry in (g for g in manifest.graphs if g.precision == "fp32"):
        sess = open_session(manifest.root / entry.file, threads)
        fig = parity(torch_runner(source.model, entry.subset), ort_runner(sess), subset_feed(crops, entry.subset))
        worst = max(fig["max_abs_rotmat"], fig["max_abs_betas"])
        line = f"{entry.name} vs PyTorch: max abs rotmat {fig['max_abs_rotmat']:.1e}, betas {fig['max_abs_betas']:.1e}"
        if worst > limits.parity_max_abs:
            report.failures.append(f"{line}; expected <= {limits.parity_max_abs:.0e}")
        else:
            report.lines.append(line)


def _int8_parity(manifest: Manifest, crops: dict, body: BodyModel, limits: ExportLimits, threads: int,
                 report: CheckReport) -> None:
    for entry in (g for g in manifest.graphs if g.precision == "int8"):
        try:
            fp32 = manifest.find(entry.task, entry.subset, "fp32")
        except ManifestError as exc:
            report.failures.append(f"{entry.name}: no FP32 graph to compare with ({exc})")
            continue
        run_q = ort_runner(open_session(manifest.root / entry.file, threads))
        run_f = ort_runner(open_session(manifest.root / fp32.file, threads))
        acc = int8_accuracy(run_f, run_q, subset_feed(crops, entry.subset), body, None, limits.calibration_batch)
        recorded = (entry.extra.get("parity") or {}).get("mpjpe_vs_fp32_mm")
        line = (f"{entry.name} vs FP32: MPJPE {acc['mpjpe_vs_fp32_mm']:.3f} mm, median "
                f"{acc['median_mpjpe_vs_fp32_mm']:.3f} mm (export recorded "
                f"{recorded if recorded is None else round(recorded, 3)})")
        if acc["median_mpjpe_vs_fp32_mm"] > limits.int8_max_median_mpjpe_vs_fp32_mm:
            report.failures.append(f"{line}; expected a median <= {limits.int8_max_median_mpjpe_vs_fp32_mm} mm"
                                   f"{int8_scoring_caveat()}")
        else:
            report.lines.append(line)


def check_export_dir(folder: str | Path, body_model: Path | None = None, threads: int = 2) -> CheckReport:
    """Re-verify ``folder``; every problem lands in ``report.failures`` (nothing raises for a bad graph)."""
    report = CheckReport(Path(folder))
    limits = ExportLimits()
    try:
        manifest = load_manifest(folder)
    except ManifestError as exc:
        report.failures.append(str(exc))
        return report
    for entry in manifest.graphs:
        try:
            path = manifest.root / entry.file
            if path.is_file():  # hash first: a corrupted file is named as changed, not as unloadable
                check_sha256(entry, sha256_file(path))
            path = verify_graph(manifest, entry, read_embedded(path) if path.is_file() else None)
            check_onnx(path)
            report.lines.append(f"{entry.name}: sha256, embedded metadata and ONNX checker ok")
        except (ManifestError, ExportError) as exc:
            report.failures.append(str(exc))
        except Exception as exc:  # onnxruntime refusing a corrupted file (its own error types)
            report.failures.append(f"graph {entry.name}: {entry.file} does not load: {exc}")
    if not report.ok:
        return report
    check = manifest.raw.get("check_inputs") or {}
    crop_hw = (int(manifest.crop["height"]), int(manifest.crop["width"]))
    crops = generated_crops(int(check.get("samples", limits.parity_samples)), crop_hw,
                            Normalisation.from_dict(manifest.normalisation), int(check.get("seed", limits.parity_seed)))
    try:
        body_file = _body_file(manifest, body_model)
        body = _body(body_file, manifest)
        _torch_parity(manifest, crops, body_file, limits, threads, report)
        _int8_parity(manifest, crops, body, limits, threads, report)
    except ExportError as exc:
        report.failures.append(str(exc))
    return report
