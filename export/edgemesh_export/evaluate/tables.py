"""Markdown tables like thesis Tables 5.1 (MPJPE) and 5.2 (PA-MPJPE), and the issue's checks."""

from __future__ import annotations

from typing import Any

from edgemesh.modality import all_subsets, subset_name

from .runner import CONDITIONS

TITLES = {
    "mpjpe_24": "MPJPE (mm, 24 SMPL joints, pelvis-centred)",
    "pa_mpjpe_24": "PA-MPJPE (mm, 24 SMPL joints)",
    "mpjpe_14": "MPJPE (mm, 14 LSP-like joints from SMPL joints, pelvis-centred)",
    "pa_mpjpe_14": "PA-MPJPE (mm, 14 LSP-like joints)",
    "root_error": "Pelvis position error in the camera frame (mm, weak-perspective camera through crop intrinsics)",
}
MISSING = "–"
# Thesis findings the benchmark is checked against (issue 4).
LIDAR_GAIN_THESIS = -0.143  # RGB+LiDAR vs RGB MPJPE, thesis Table 5.1 (86.9 -> 75.8 mm)
RGB_ONLY_TOLERANCE = 0.05  # dropout-trained model's RGB-only MPJPE within 5% of the RGB-only baseline


def _cell(doc: dict[str, Any], model: str, subset: str, cond: str, metric: str, fmt: str = "{:.1f}") -> str:
    value = _value(doc, model, subset, cond, metric)
    return MISSING if value is None else fmt.format(value)


def metric_table(doc: dict[str, Any], metric: str) -> str:
    """Rows model x condition, columns the seven subsets (– where a model has no such input)."""
    subsets = [subset_name(s) for s in all_subsets()]
    lines = [f"**{TITLES[metric]}** on the {doc['split']} split. Lower is better.", "",
             "| Model | Condition | " + " | ".join(subsets) + " |",
             "|---|---|" + "---|" * len(subsets)]
    for model in doc["models"]:
        for cond in CONDITIONS:
            cells = [_cell(doc, model, s, cond, metric) for s in subsets]
            lines.append(f"| {model} | {cond} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def count_table(doc: dict[str, Any]) -> str:
    """Samples scored per model, subset and condition."""
    subsets = [subset_name(s) for s in all_subsets()]
    lines = ["**Samples scored** (a subset is scored on the samples that have all its sensors).", "",
             "| Model | Condition | " + " | ".join(subsets) + " |", "|---|---|" + "---|" * len(subsets)]
    for model in doc["models"]:
        for cond in CONDITIONS:
            cells = [_cell(doc, model, s, cond, "n", "{:d}") for s in subsets]
            lines.append(f"| {model} | {cond} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _value(doc: dict[str, Any], model: str | None, subset: str, cond: str, metric: str = "mpjpe_24"):
    if model not in doc["models"]:
        return None
    return doc["models"][model]["results"].get(subset, {}).get(cond, {}).get(metric)


def findings(doc: dict[str, Any], main: str, rgb_baseline: str | None) -> list[dict[str, Any]]:
    """The issue's three checks as data: name, values, relative change, holds (None: not measurable)."""
    out = []
    rgb, rgb_lidar = _value(doc, main, "rgb", "all"), _value(doc, main, "rgb+lidar", "all")
    out.append(_check(f"RGB+LiDAR lowers MPJPE against RGB alone (thesis {LIDAR_GAIN_THESIS:+.1%})", rgb_lidar, rgb,
                      lambda rel: rel < 0))
    night_rgb, night_rgb_ir = _value(doc, main, "rgb", "night"), _value(doc, main, "rgb+ir", "night")
    out.append(_check("RGB+IR beats RGB alone at night", night_rgb_ir, night_rgb, lambda rel: rel < 0))
    base = _value(doc, rgb_baseline, "rgb", "all") if rgb_baseline else None
    out.append(_check(f"dropout-trained RGB-only MPJPE within {RGB_ONLY_TOLERANCE:.0%} of the RGB-only baseline",
                      rgb, base, lambda rel: rel <= RGB_ONLY_TOLERANCE))
    return out


def _check(name: str, value: float | None, reference: float | None, holds) -> dict[str, Any]:
    if value is None or reference is None or reference == 0:
        return {"check": name, "value_mm": value, "reference_mm": reference, "relative": None, "holds": None}
    rel = value / reference - 1.0
    return {"check": name, "value_mm": value, "reference_mm": reference, "relative": rel, "holds": bool(holds(rel))}


def findings_table(rows: list[dict[str, Any]]) -> str:
    lines = ["**Checks against the thesis findings** (MPJPE, 24 joints, all conditions unless stated).", "",
             "| Check | Value (mm) | Reference (mm) | Change | Holds |", "|---|---|---|---|---|"]
    for r in rows:
        val = MISSING if r["value_mm"] is None else f"{r['value_mm']:.1f}"
        ref = MISSING if r["reference_mm"] is None else f"{r['reference_mm']:.1f}"
        rel = MISSING if r["relative"] is None else f"{100 * r['relative']:+.1f}%"
        holds = "not measurable" if r["holds"] is None else ("yes" if r["holds"] else "no")
        lines.append(f"| {r['check']} | {val} | {ref} | {rel} | {holds} |")
    return "\n".join(lines)


def markdown_report(doc: dict[str, Any], rows: list[dict[str, Any]]) -> str:
    parts = ["# Multimodal mesh recovery: evaluation", "",
             f"Split `{doc['split']}` of `{doc['data_dir']}`, body model `{doc['body_model']}`.", ""]
    for model, entry in doc["models"].items():
        parts.append(f"- **{model}**: `{entry['checkpoint']}` (size {entry['model_size']}, patch embedding "
                     f"{entry['patch_embed']}, trained on {'+'.join(entry['modalities'])})")
    parts.append("")
    for metric in TITLES:
        parts += [metric_table(doc, metric), ""]
    parts += [count_table(doc), "", findings_table(rows), ""]
    return "\n".join(parts)
