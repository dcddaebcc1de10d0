"""``metrics.json`` and ``metrics.md`` of a detector evaluation (``evaluate.evaluate_export``'s dict)."""

from __future__ import annotations

import json
import math
from dataclasses import asdict
from pathlib import Path
from typing import Any

from .metrics import GOAL_CONFIG

POSTURE_GROUPS = ("standing", "sitting", "lying")
LIGHTS = ("all", "day", "night")


def _f(x: Any) -> str:
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.3f}"


def _cell(fig: dict) -> str:
    return f"{_f(fig['ap50'])} / {_f(fig['recall'])} ({fig['people']})"


def _rows(results: dict, group: str) -> list[str]:
    lines = ["| detector | " + " | ".join(LIGHTS) + " |", "|---|" + "---|" * len(LIGHTS)]
    for name, tab in results["learned"].items():
        lines.append(f"| learned {name} | " + " | ".join(_cell(tab[group][li]) for li in LIGHTS) + " |")
    for name, tab in results["baselines"].items():
        lines.append(f"| {name} | " + " | ".join(_cell(tab[group][li]) for li in LIGHTS) + " |")
    return lines


def _stages(r: dict) -> list[str]:
    """Lines naming the box refiner and the zoom windows where the run used them."""
    out = []
    if r.get("zoom"):
        z = r["zoom"]
        cap = z.get("max_grid_height_px")
        kept = "every peak" if cap is None else f"peaks under {cap:g} grid px"
        score = "scores the two's mean" if z.get("fused_score") == "mean" else "the main peak's score"
        how = (f"fused with the main peaks they overlap by IoU >= {z['fuse_iou']:g} (boxes averaged by score, "
               f"{score}), the others added ({kept})" if z.get("merge", "add") == "fuse" else f"{kept} added")
        out.append(f"Zoom windows: {z['model_dir']} on {z['full_res_data']}, {z['windows']} windows from "
                   f"{z['band_top']:g} of the image height, {how}, scores x{z['score_factor']:g}.")
    if r.get("box_refiner"):
        b = r["box_refiner"]
        line = (f"Box refiner: {b['model_dir']} on {b['full_res_data']}, peaks scoring >= {b['min_score']} "
                f"refined, refiner score weight {b['score_weight']}")
        if b["score_weight"] > 0 and "keep_min_score" in b:  # reports before session 31 lack it
            line += (f"; as the runtime, only peaks scoring >= {b['keep_min_score']} can pass the operating threshold "
                     "(the fainter ones, rescored, rank under it)")
        out.append(line + ".")
        s = b.get("rescorer")
        if s:
            out.append(f"Box rescorer: {s['model_dir']} scores the refined boxes of {', '.join(s['subsets'])}; there peaks "
                       f"scoring >= {s['floor']:g} are refined and rescored and the operating threshold is "
                       f"{s['threshold']:.3f} (the recall columns' too).")
    return out


def markdown(results: dict) -> str:
    r = results
    iou = r["eval_config"]["iou_threshold"]
    ap = f"AP{round(iou * 100)}"  # the cells' "ap50" key holds the AP at the run's match IoU
    out = [f"# Learned person detector: held-out metrics ({r['precision'].upper()})", "",
           f"{r['frames']} {r['split']} frames ({r['night_frames']} at night), rendered at sensor resolution and "
           f"preprocessed by the runtime's code. Cells: {ap} (a hit overlaps its person by IoU >= {iou:g}) / recall "
           "at the operating threshold (people counted).",
           f"Operating threshold {r['operating_threshold']} (LearnedDetectorParams.score_threshold), NMS IoU "
           f"{r['nms_iou_threshold']}, box voting radius {r.get('box_vote_radius', 0)} cells; the cheap detectors keep "
           f"every box (threshold {r['baseline_threshold']}).",
           *_stages(r),
           f"People counted: {r['eval_config']}; everyone else in the frame is an ignore region.",
           f"HOG: {r['hog']}.", "", "## Everyone", "", *_rows(r, "all")]
    for g in POSTURE_GROUPS:
        out += ["", f"## {g.capitalize()}", "", *_rows(r, g)]
    bands = [k for k in next(iter(r["learned"].values())) if k.startswith("distance:")] if r["learned"] else []
    for b in bands:
        out += ["", f"## {b}", "", *_rows(r, b)]
    out += ["", "## Goals (issue 9)", ""]
    if r["eval_config"] != asdict(GOAL_CONFIG):
        out += [f"The goals are AP50s of the people {asdict(GOAL_CONFIG)} counts; this run matches at IoU {iou:g} "
                f"and counts {r['eval_config']}, so they are not judged here.", ""]
    out += [f"| group | subset | light | {ap} | goal (AP50) | met |", "|---|---|---|---|---|---|"]
    out += [f"| {g['group']} | {g['subset']} | {g['light']} | {_f(g['ap50'])} | {g['goal_ap50']} | {'-' if g['met'] is None else g['met']} |"
            for g in r["goals"]]
    out += ["", "## Latency at export (ms, batch 1, 2 threads, shared CPU: median / min)", "",
            "| graph | median | min |", "|---|---|---|"]
    out += [f"| {k} | {_f(v.get('batch_1'))} | {_f(v.get('batch_1_min'))} |" for k, v in r["latency_ms"].items() if v]
    out += ["", "## Commands", "", f"- data: `{r['data_command']}`", f"- train: `{r['train_command']}`",
            f"- export: `{r['export_command']}`", f"- eval: `{r.get('command', '')}`", ""]
    return "\n".join(out)


def write_report(results: dict, out_dir: str | Path) -> tuple[Path, Path]:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    json_path, md_path = out / "metrics.json", out / "metrics.md"
    json_path.write_text(json.dumps(results, indent=1, sort_keys=False, default=float, allow_nan=True) + "\n")
    md_path.write_text(markdown(results))
    return json_path, md_path
