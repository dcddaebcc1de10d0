"""Two triage scores of the same recordings compared recording by recording.

A triage score over a few dozen recordings moves by several points when nothing that matters changes:
a box a pixel off gives the mesh model another crop, and a casualty whose limb motion sits near Algorithm
2's threshold flips between two labels (+1 / -1, a 2-point swing). Whether a change of the detector or
the mesh model moved the score is therefore a paired question: on each recording, the new run's points
minus the baseline's, and how likely a total that far from 0 would be if the two runs were exchangeable
on every recording (an exact sign-flip permutation test; the sum's null distribution is built by
convolution, so it is exact for any number of changed recordings).

scipy.stats.permutation_test computes the same p-value (``tests/test_triage_compare.py`` holds the two
equal); it is written out here because scipy is not one of the runtime's dependencies.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

import numpy as np

from edgemesh.errors import EdgemeshError

NOISE_P = 0.05  # a paired difference with a larger p-value is reported as within the score's noise


def sign_flip_p(differences: Sequence[int]) -> float:
    """Two-sided exact p-value of the paired sign-flip test on integer per-recording differences (R,):
    the share of the 2^R sign patterns whose total is at least as far from 0 as the observed one."""
    d = np.asarray(differences)
    if d.ndim != 1 or not np.all(np.equal(np.mod(d, 1), 0)):
        raise ValueError(f"expected a 1-D list of integer point differences, got {d.tolist()!r}")
    d = np.abs(d.astype(np.int64))
    d = d[d != 0]
    total = int(d.sum())
    dist = np.zeros(2 * total + 1)  # index = sum + total; a partial sum never leaves [-total, total], so no wrap
    dist[total] = 1.0
    for v in d:
        dist = 0.5 * (np.roll(dist, int(v)) + np.roll(dist, -int(v)))
    observed = abs(int(np.sum(np.asarray(differences, dtype=np.int64))))
    return float(min(1.0, dist[np.abs(np.arange(-total, total + 1)) >= observed].sum()))


def _rows(doc: dict[str, Any], what: str) -> list[tuple[str, int]]:
    try:
        return [(str(r["recording"]), int(r["points"])) for r in doc["recordings"]]
    except (KeyError, TypeError, ValueError) as exc:
        raise EdgemeshError(f"{what}: expected a triage_score.json (a 'recordings' list of rows with 'recording' "
                            f"and 'points'), got {type(doc).__name__} without them ({exc})") from exc


def _keys(paths: Sequence[str]) -> list[str]:
    """Recordings keyed by folder name where the names are unique (runs from another directory still
    pair), else by the path as given."""
    names = [Path(p).name for p in paths]
    return names if len(set(names)) == len(names) else [Path(p).as_posix() for p in paths]


def _keyed(rows: Sequence[tuple[str, int]]) -> dict[str, int]:
    return dict(zip(_keys([r for r, _ in rows]), (p for _, p in rows)))


def _require_same(mine: set[str], theirs: set[str], baseline_name: str) -> None:
    if mine != theirs:
        only_new, only_base = sorted(mine - theirs), sorted(theirs - mine)
        raise EdgemeshError(f"{baseline_name}: expected the same recordings as this run, got {len(only_new)} only here "
                            f"({', '.join(only_new[:3])}{' ...' if len(only_new) > 3 else ''}) and {len(only_base)} only "
                            f"there ({', '.join(only_base[:3])}{' ...' if len(only_base) > 3 else ''})")


def check_same_recordings(paths: Sequence[str], baseline: dict[str, Any], baseline_name: str = "the baseline") -> None:
    """Raise unless ``baseline`` scored exactly the recordings ``paths`` (before a long run, so it fails early)."""
    _require_same(set(_keys([str(p) for p in paths])), set(_keyed(_rows(baseline, baseline_name))), baseline_name)


def compare_scores(doc: dict[str, Any], baseline: dict[str, Any], baseline_name: str = "the baseline") -> dict[str, Any]:
    """``doc`` against ``baseline`` (both ``triage_score.json`` documents of the same recordings): totals, the
    paired difference, how many recordings changed, the sign-flip p-value and whether that is noise."""
    new, base = _keyed(_rows(doc, "this run")), _keyed(_rows(baseline, baseline_name))
    _require_same(set(new), set(base), baseline_name)
    names = sorted(new)
    diff = [new[n] - base[n] for n in names]
    p = sign_flip_p(diff)
    return {"baseline": baseline_name, "recordings_n": len(names), "points": sum(new.values()),
            "baseline_points": sum(base.values()), "difference": int(sum(diff)),
            "recordings_changed": int(sum(1 for d in diff if d)), "p_value": round(p, 4),
            "within_noise": bool(p > NOISE_P), "changed": {n: d for n, d in zip(names, diff) if d}}


def comparison_line(c: dict[str, Any]) -> str:
    verdict = (f"within the score's noise (p > {NOISE_P:g})" if c["within_noise"]
               else f"unlikely to be noise (p <= {NOISE_P:g})")
    return (f"{c['points']:+d} against {c['baseline_points']:+d} for {c['baseline']} on the same {c['recordings_n']} "
            f"recordings: {c['difference']:+d}, from {c['recordings_changed']} that changed; paired sign-flip "
            f"p = {c['p_value']:.3f}, {verdict}")
