"""``edgemesh world --out DIR``: a recording, with its casualties at the distances asked for."""

from __future__ import annotations

import json

from edgemesh.cli.main import main


def test_casualties_stand_in_the_distance_range(tmp_path):
    out = tmp_path / "far"
    code = main(["world", "--out", str(out), "--frames", "2", "--people", "2", "--seed", "3", "--beams", "16",
                 "--azimuth-steps", "128", "--distance-range", "18", "20"])
    assert code == 0
    frames = [json.loads(line) for line in (out / "gt.jsonl").read_text().splitlines()]
    distances = [p["distance_m"] for f in frames for p in f["people"]]
    assert len(distances) == 4 and all(16.5 < d < 21.5 for d in distances), distances  # centres, not pelvis depth


def test_a_distance_range_the_wrong_way_round_is_refused(tmp_path, capsys):
    assert main(["world", "--out", str(tmp_path / "x"), "--distance-range", "20", "5"]) == 2
    assert "0 < NEAR < FAR" in capsys.readouterr().err and not (tmp_path / "x").exists()
