"""Frame budget governor: each policy acts after sustained overruns, recovers, and reports."""

from __future__ import annotations

import pytest

from edgemesh.errors import ConfigError
from edgemesh.modality import Modality
from edgemesh.runtime.budget import BudgetGovernor, BudgetParams


def run(governor: BudgetGovernor, times_ms: list[float]):
    plans, actions = [], []
    for k, ms in enumerate(times_ms):
        plan = governor.plan()
        plans.append(plan)
        if not plan.skip:
            actions += governor.record(k, ms)
    return plans, actions


def test_detect_less_often_doubles_then_recovers():
    g = BudgetGovernor(BudgetParams(frame_budget_ms=100, over_budget_policy="detect_less_often", overrun_frames=2,
                                    recover_frames=3, max_detect_every_n_frames=8), detect_every_n_frames=2)
    plans, actions = run(g, [150] * 8 + [50] * 9)
    over = [a for a in actions if a.action == "over_budget"]
    changes = [(a.frame_index, a.value) for a in actions if a.action == "detect_every_n"]
    assert len(over) == 8  # every slow frame is reported
    assert changes[:2] == [(1, "4"), (3, "8")]  # 2 -> 4 -> 8, capped there
    assert g.detect_every_n == 2 and changes[-1][1] == "2"  # recovered step by step
    assert all(not p.skip and p.dropped == () for p in plans)


def test_drop_modality_sheds_ir_then_lidar_and_restores():
    g = BudgetGovernor(BudgetParams(frame_budget_ms=50, over_budget_policy="drop_modality", overrun_frames=1,
                                    recover_frames=2, drop_order=("ir", "lidar")), detect_every_n_frames=1)
    plans, actions = run(g, [80, 80, 80, 10, 10, 10, 10, 10])
    steps = [(a.action, a.value) for a in actions if a.action != "over_budget"]
    assert steps == [("drop_modality", "ir"), ("drop_modality", "lidar"),
                     ("restore_modality", "lidar"), ("restore_modality", "ir")]
    assert plans[2].dropped == (Modality.IR, Modality.LIDAR)
    assert g.dropped == ()


def test_drop_frames_skips_what_the_overrun_covers():
    g = BudgetGovernor(BudgetParams(frame_budget_ms=100, over_budget_policy="drop_frames"), detect_every_n_frames=1)
    plans, actions = run(g, [350, 1, 1, 1, 90])
    assert [p.skip for p in plans] == [False, True, True, True, False]
    assert ("skip_frames", "3") in [(a.action, a.value) for a in actions]


def test_single_spike_ignored_until_overrun_frames():
    g = BudgetGovernor(BudgetParams(overrun_frames=3, over_budget_policy="detect_less_often"), detect_every_n_frames=1)
    _, actions = run(g, [200, 50, 200, 50])
    assert [a.action for a in actions] == ["over_budget", "over_budget"]
    assert g.detect_every_n == 1


def test_bad_drop_order_refused():
    with pytest.raises(ConfigError, match="drop_order"):
        BudgetParams(drop_order=("ir", "ir"))
