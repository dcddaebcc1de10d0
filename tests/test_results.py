"""PersonResult / FrameResult validation, to_dict round trip and JSON Lines."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from edgemesh.alertness import MotorAlertnessTracker
from edgemesh.errors import InputError
from edgemesh.modality import Modality
from edgemesh.runtime.budget import BudgetAction
from edgemesh.runtime.inputs import SkipRecord
from edgemesh.runtime.results import FrameResult, JsonlWriter, PersonResult, read_jsonl


def rotations(rng: np.random.Generator, scale: float) -> np.ndarray:
    """(24, 3, 3) rotation matrices near identity (Rodrigues of small random axis-angles)."""
    aa = rng.normal(0, scale, (24, 3))
    theta = np.linalg.norm(aa, axis=1, keepdims=True)[:, :, None]
    k = aa / np.maximum(np.linalg.norm(aa, axis=1, keepdims=True), 1e-12)
    K = np.zeros((24, 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -k[:, 2], k[:, 1], -k[:, 0]
    K -= K.transpose(0, 2, 1)
    return (np.eye(3) + np.sin(theta) * K + (1 - np.cos(theta)) * K @ K).astype(np.float32)


def person(rng: np.random.Generator, track_id: int = 3, with_mesh: bool = True, vertices: bool = False) -> PersonResult:
    alert = MotorAlertnessTracker()
    for k in range(5):
        alert.update(float(k), rotations(rng, 0.4))
    mesh = dict(pose_rotmat=rotations(rng, 0.3), betas=rng.normal(0, 1, 10), cam_t=[0.1, -0.2, 6.0],
                joints_cam=rng.normal(0, 0.5, (24, 3)) + [0, 0, 6]) if with_mesh else {}
    return PersonResult(
        track_id=track_id,
        boxes_xyxy={"rgb": [10.5, 20.25, 60.0, 200.0], Modality.LIDAR: np.array([12, 18, 61, 205.5])},
        fused_box_xyxy=[11.0, 19.0, 60.5, 202.0],
        modalities_used=("lidar", Modality.RGB),
        confidences={Modality.RGB: 0.91, "lidar": 0.7},
        vertices_cam=rng.normal(0, 1, (50, 3)) if vertices else None,
        alertness=alert.result() if with_mesh else None,
        **mesh,
    )


def frame(rng: np.random.Generator) -> FrameResult:
    return FrameResult(
        frame_index=12, timestamp_s=1.2, persons=(person(rng), person(rng, 4, with_mesh=False), person(rng, 5, vertices=True)),
        stage_times_ms={"validate": 0.2, "detect": 11.5, "mesh": 20.1},
        skip_records=(SkipRecord(Modality.IR, "stale: +0.120 s"), SkipRecord(Modality.LIDAR, "removed 3 of 100 points", False)),
        budget_actions=(BudgetAction(12, "detect_less_often", "detect_every_n", "6", 130.0, 100.0),),
        modalities_present=(Modality.RGB, Modality.LIDAR),
    )


def test_person_result_normalises_keys_and_order():
    p = person(np.random.default_rng(0))
    assert list(p.boxes_xyxy) == [Modality.RGB, Modality.LIDAR]
    assert p.modalities_used == (Modality.RGB, Modality.LIDAR)
    assert p.pose_rotmat.dtype == np.float32 and p.joints_cam.shape == (24, 3)
    assert p.alertness["label"] in ("normal", "abnormal", "absent", "not_testable")


def test_round_trip_through_dict_and_json():
    result = frame(np.random.default_rng(1))
    d = result.to_dict()
    assert json.loads(json.dumps(d)) == d  # plain JSON types only
    again = FrameResult.from_dict(json.loads(json.dumps(d)))
    assert again.to_dict() == d
    np.testing.assert_array_equal(again.persons[0].pose_rotmat, result.persons[0].pose_rotmat)  # float32 exact
    assert again.persons[1].pose_rotmat is None and again.persons[2].vertices_cam.shape == (50, 3)
    assert again.skip_records == result.skip_records and again.budget_actions == result.budget_actions


def test_jsonl_writer_and_reader(tmp_path: Path):
    rng = np.random.default_rng(2)
    results = [frame(rng), FrameResult(13, 1.3, skipped=True, skip_records=(SkipRecord(None, "no valid sensor input"),))]
    path = tmp_path / "out" / "frames.jsonl"
    with JsonlWriter(path) as writer:
        for r in results:
            writer.write(r)
    assert len(path.read_text().splitlines()) == 2
    back = list(read_jsonl(path))
    assert [b.to_dict() for b in back] == [r.to_dict() for r in results]
    path.write_text(path.read_text() + '{"frame_index": "x"}\n')
    with pytest.raises(InputError, match="frames.jsonl:3"):
        list(read_jsonl(path))


@pytest.mark.parametrize("change, fragment", [
    ({"fused_box_xyxy": [1, 2, 3]}, r"fused_box_xyxy: expected \(4,\)"),
    ({"pose_rotmat": np.zeros((23, 3, 3))}, r"pose_rotmat: expected \(24, 3, 3\)"),
    ({"betas": None}, "all or none"),
    ({"cam_t": [0, 0, np.nan]}, "cam_t: expected finite"),
    ({"confidences": {"rgb": 1.2}}, r"\[0, 1\]"),
    ({"modalities_used": ("sonar",)}, "unknown modality"),
    ({"vertices_cam": np.zeros((5, 2))}, r"vertices_cam: expected \(V, 3\)"),
])
def test_person_result_validates(change, fragment):
    rng = np.random.default_rng(3)
    base = person(rng)
    kwargs = {f: getattr(base, f) for f in base.__dataclass_fields__}
    kwargs.update(change)
    with pytest.raises(ValueError, match=fragment):
        PersonResult(**kwargs)


def test_skipped_frame_has_no_persons():
    with pytest.raises(InputError, match="skipped frame has no persons"):
        FrameResult(0, 0.0, persons=(person(np.random.default_rng(4)),), skipped=True)
