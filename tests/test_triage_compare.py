"""Two triage scores of the same recordings compared: the exact sign-flip p-value against scipy's
permutation test, the pairing of recordings, and the refusal of a baseline of other recordings."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from edgemesh.errors import EdgemeshError
from edgemesh.runtime.triage_compare import comparison_line, compare_scores, sign_flip_p


def _doc(points: dict[str, int]) -> dict:
    return {"recordings": [{"recording": name, "points": p} for name, p in points.items()]}


@pytest.mark.parametrize("diff", [[2, -1, -2, 1, 2, 2, -1, -1, -2, 3, 2], [0, 0, 3], [1, 1, 1, 1, 1, 1], [0, 0], [5, -3]])
def test_sign_flip_p_is_scipys_exact_paired_permutation_test(diff):
    stats = pytest.importorskip("scipy.stats")
    if not any(diff):
        assert sign_flip_p(diff) == 1.0
        return
    d = np.array(diff, dtype=float)
    ref = stats.permutation_test((d, np.zeros_like(d)), lambda x, y, axis: np.sum(x - y, axis=axis),
                                 permutation_type="samples", alternative="two-sided", n_resamples=np.inf,
                                 vectorized=True)
    assert sign_flip_p(diff) == pytest.approx(ref.pvalue, abs=1e-9)


def test_sign_flip_p_by_enumeration_and_its_extremes():
    diff = [3, -1, 2, 2]
    sums = [sum(s * d for s, d in zip(signs, diff)) for signs in itertools.product((-1, 1), repeat=4)]
    assert sign_flip_p(diff) == pytest.approx(np.mean(np.abs(sums) >= abs(sum(diff))))
    assert sign_flip_p([1] * 10) == pytest.approx(2 / 2 ** 10)  # every recording moved the same way
    with pytest.raises(ValueError, match="integer"):
        sign_flip_p([0.5, 1])


def test_compare_pairs_recordings_by_name_and_reports_noise():
    base = _doc({"data/a/rec_1": 1, "data/a/rec_2": -1, "data/a/rec_3": 2, "data/a/rec_4": 0})
    new = _doc({"/elsewhere/rec_4": 0, "/elsewhere/rec_1": 3, "/elsewhere/rec_2": -2, "/elsewhere/rec_3": 2})
    c = compare_scores(new, base, "base.json")
    assert (c["points"], c["baseline_points"], c["difference"], c["recordings_changed"]) == (3, 2, 1, 2)
    assert c["changed"] == {"rec_1": 2, "rec_2": -1} and c["p_value"] == pytest.approx(1.0)
    assert c["within_noise"] and "within the score's noise" in comparison_line(c)
    strong = compare_scores(_doc({f"r{i}": 2 for i in range(8)}), _doc({f"r{i}": 0 for i in range(8)}))
    assert strong["p_value"] == pytest.approx(2 / 256, abs=1e-4) and not strong["within_noise"]
    assert "unlikely to be noise" in comparison_line(strong)


def test_compare_refuses_other_recordings_and_other_documents():
    with pytest.raises(EdgemeshError, match=r"1 only here \(rec_9\) and 1 only there \(rec_2\)"):
        compare_scores(_doc({"rec_1": 1, "rec_9": 0}), _doc({"rec_1": 1, "rec_2": 0}), "base.json")
    with pytest.raises(EdgemeshError, match="expected a triage_score.json"):
        compare_scores(_doc({"rec_1": 1}), {"totals": {}}, "base.json")
