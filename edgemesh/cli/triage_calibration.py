"""``edgemesh triage-score REC... --calibrate``: Algorithm 2's thresholds scored over a grid on the
recordings just run (``edgemesh.alertness.calibrate``), written as a table, a plot and a runtime
config's alertness section."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, Sequence

import yaml

from edgemesh.alertness.calibrate import best_setting, held_out_points, relabel, replay_labels, threshold_grid
from edgemesh.alertness.motor import MotorAlertnessConfig
from edgemesh.runtime.triage_score import score_report

CALIBRATION_FILES = ("alertness_calibration.md", "alertness_calibration.json", "alertness_calibration.png",
                     "alertness.yaml")
SETTING_KEYS = ("strong_deg", "mild_low_deg", "mild_high_deg")


def _check_replay(updates, casualties, config: MotorAlertnessConfig) -> None:
    """Replaying at the pipeline's own thresholds must give the labels it reported."""
    verdicts = replay_labels(updates, config)
    for c in casualties:
        v = verdicts.get(int(c["track_id"]))
        if v is not None and v["label"] != c["label"]:
            raise RuntimeError(f"track {c['track_id']}: replayed label {v['label']!r} differs from the reported "
                               f"{c['label']!r}; the calibration would not be exact")


def replayed(updates, casualties) -> int:
    """How many of a recording's reported casualties have logged rotations: the labels the grid can move."""
    return sum(1 for c in casualties if updates.get(int(c["track_id"])))


def grid_rows(replays: Sequence[tuple], base: MotorAlertnessConfig, tolerance_m: float) -> list[dict[str, Any]]:
    """One row per threshold setting: its points, right and wrong labels over every recording, and its
    points on each recording."""
    for updates, casualties, _ in replays:
        _check_replay(updates, casualties, base)
    rows = []
    for cfg in threshold_grid(base):
        totals = {"points": 0, "right": 0, "wrong": 0, "abstained": 0}
        per_recording, wrong = [], []  # per recording, in the order given: for splits into calibration and test
        for updates, casualties, truth in replays:
            scored = score_report(relabel(casualties, replay_labels(updates, cfg)), truth, tolerance_m)
            for k in totals:
                totals[k] += scored[k]
            per_recording.append(scored["points"])
            wrong.append(scored["wrong"])
        rows.append({**{k: getattr(cfg, k) for k in SETTING_KEYS}, **totals, "points_per_recording": per_recording,
                     "wrong_per_recording": wrong})
    return rows


def _plot(rows: list[dict[str, Any]], base: MotorAlertnessConfig, path) -> bool:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ModuleNotFoundError:
        return False
    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=120)
    s = [r["strong_deg"] for r in rows]
    ax.plot(s, [r["points"] for r in rows], "o-", label="points (+1 right, -1 wrong)")
    ax.plot(s, [r["right"] for r in rows], "s--", label="right", alpha=0.7)
    ax.plot(s, [r["wrong"] for r in rows], "x--", label="wrong", alpha=0.7)
    ax.axvline(base.strong_deg, color="grey", lw=0.8, ls=":", label=f"running config ({base.strong_deg:g} deg)")
    ax.set_xlabel("strong threshold (deg); mild band from 2/3 of it")
    ax.set_ylabel("casualties")
    ax.set_title("Algorithm 2 thresholds on the calibration recordings")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return True


def calibrate(replays: Sequence[tuple], base: MotorAlertnessConfig, args: argparse.Namespace) -> int:
    rows = grid_rows(replays, base, args.tolerance_m)
    best = best_setting(rows)
    lines = ["| strong deg | mild band deg | points | right | wrong | not testable |", "|---|---|---|---|---|---|"]
    for r in rows:
        mark = " (best)" if r is best else (" (running)" if r["strong_deg"] == base.strong_deg else "")
        lines.append(f"| {r['strong_deg']:g}{mark} | {r['mild_low_deg']:g}-{r['mild_high_deg']:g} | {r['points']:+d} "
                     f"| {r['right']} | {r['wrong']} | {r['abstained']} |")
    held_out = held_out_points(rows) if len(replays) >= 2 else None
    if held_out is not None:
        lines += ["", f"Picked on half the recordings and scored on the other half ({held_out['repeats']} random halvings): "
                      f"{held_out['mean_points']:+.1f} +- {held_out['sd_points']:.1f} points, against {best['points']:+d} "
                      "for the best setting on all of them (the in-sample figure is optimistic)."]
    text = "\n".join(lines) + "\n"
    print(text, end="")
    section = {"alertness": {k: best[k] for k in SETTING_KEYS}}  # other fields as the running config's
    print(f"edgemesh triage-score: best thresholds strong {best['strong_deg']:g} deg, mild "
          f"{best['mild_low_deg']:g}-{best['mild_high_deg']:g} deg: {best['points']:+d} points on these recordings",
          file=sys.stderr)
    if args.out is not None:
        md, js, png, snippet = (args.out / f for f in CALIBRATION_FILES)
        md.write_text(text, encoding="utf-8")
        js.write_text(json.dumps({"base": {k: getattr(base, k) for k in SETTING_KEYS}, "rows": rows, "best": best,
                                  "held_out": held_out,
                                  "recordings": [str(p) for p in args.recordings],
                                  "replayed_per_recording": [replayed(u, c) for u, c, _ in replays]},
                                 indent=1) + "\n", encoding="utf-8")
        if not _plot(rows, base, png):
            print("edgemesh triage-score: note: matplotlib is not installed, no plot", file=sys.stderr)
        snippet.write_text("# Algorithm 2 thresholds calibrated by `edgemesh triage-score --calibrate` on\n# "
                           + " ".join(str(p) for p in args.recordings) + "\n" + yaml.safe_dump(section, sort_keys=False),
                           encoding="utf-8")
    return 0
