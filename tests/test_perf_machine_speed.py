"""perf/'s machine speed factor: time limits scale with a slower machine, never below 1x, memory never."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from edgemesh.errors import ConfigError
from edgemesh.runtime.config import load_runtime_config

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "perf"))

import machine_speed  # noqa: E402
import perf_helpers  # noqa: E402


def test_the_factor_is_the_calibration_time_over_the_reference_and_never_below_one(monkeypatch):
    monkeypatch.delenv("EDGEMESH_PERF_SCALE", raising=False)
    here = machine_speed.calibration_ms()
    assert here > 0
    assert machine_speed.speed_factor(here / 3.0) == pytest.approx(3.0)
    assert machine_speed.speed_factor(here * 10.0) == 1.0  # a faster machine keeps the budgets unscaled
    assert machine_speed.speed_factor(None) == 1.0
    monkeypatch.setenv("EDGEMESH_PERF_SCALE", "0")
    assert machine_speed.speed_factor(here / 3.0) == 1.0


def test_time_limits_scale_and_memory_limits_do_not(monkeypatch):
    monkeypatch.setattr(perf_helpers, "machine_factor", lambda: 2.5)
    config = perf_helpers.perf_config()
    crop = perf_helpers.stage_budget(config, "crop_ms_per_person", people=2)
    rss = perf_helpers.stage_budget(config, "max_rss_mb")
    margin = perf_helpers.NOISE_MARGIN
    assert crop.limit == pytest.approx(config.budget.stages.crop_ms_per_person * 2 * margin * 2.5)
    assert "x2.50 machine" in crop.how
    assert rss.limit == pytest.approx(config.budget.stages.max_rss_mb * margin)
    assert "machine" not in rss.how


def test_the_profile_names_its_reference_and_the_schema_checks_it(tmp_path):
    assert load_runtime_config("cpu-2core").budget.stages.machine_calibration_ms > 0
    bad = tmp_path / "bad.yaml"
    bad.write_text("budget:\n  stages:\n    machine_calibration_ms: -1\n")
    with pytest.raises(ConfigError, match="machine_calibration_ms"):
        load_runtime_config(bad)
