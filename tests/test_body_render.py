"""Named poses and pose files, OpenCV mesh drawing, and the ``edgemesh body`` CLI."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from edgemesh.body.lbs import lbs
from edgemesh.body.poses import NAMED_POSES, load_pose
from edgemesh.body.render import RenderStyle, overlay_mesh, paint_faces, render_mesh
from edgemesh.body.synthetic import synthetic_body_model
from edgemesh.cli.main import main


@pytest.fixture(scope="module")
def model():
    return synthetic_body_model(num_vertices=1200, seed=2)


def test_named_poses_mean_what_they_say(model) -> None:
    assert set(NAMED_POSES) == {"tpose", "apose", "walking", "sitting", "arms_raised", "lying"}
    zero = np.zeros((1, 10))
    joints = {name: lbs(model, zero, pose[None]).joints[0] for name, pose in NAMED_POSES.items()}
    assert not NAMED_POSES["tpose"].any()
    wrist, shoulder, knee, hip, head = 20, 16, 4, 1, 15
    assert joints["apose"][wrist, 1] < joints["apose"][shoulder, 1] - 0.2  # arms down
    assert joints["arms_raised"][wrist, 1] > joints["arms_raised"][head, 1]  # hands above head
    assert joints["sitting"][knee, 2] > joints["sitting"][hip, 2] + 0.3  # thighs forward (+Z)
    assert np.ptp(joints["lying"][:, 1]) < 0.3 < np.ptp(joints["lying"][:, 2])  # long axis horizontal
    assert joints["walking"][7, 2] > joints["walking"][8, 2]  # left ankle ahead of the right


def test_pose_files(tmp_path: Path) -> None:
    pose = np.random.default_rng(0).uniform(-1, 1, (24, 3)).astype(np.float32)
    np.save(tmp_path / "p.npy", pose.reshape(72))
    np.savez(tmp_path / "p.npz", pose=pose, betas=np.zeros(10))
    (tmp_path / "list.json").write_text(json.dumps(pose.tolist()))
    (tmp_path / "obj.json").write_text(json.dumps({"pose_aa": pose.reshape(-1).tolist()}))
    for name in ("p.npy", "p.npz", "list.json", "obj.json"):
        np.testing.assert_allclose(load_pose(tmp_path / name), pose, atol=1e-7)
    np.save(tmp_path / "bad.npy", np.zeros(70))
    with pytest.raises(ValueError, match=r"expected 72 numbers or 24 x 3 axis-angle, got shape \(70,\)"):
        load_pose(tmp_path / "bad.npy")
    np.savez(tmp_path / "two.npz", a=np.zeros(72), b=np.zeros(72))
    with pytest.raises(ValueError, match=r"expected one array or a key in .*got keys \['a', 'b'\]"):
        load_pose(tmp_path / "two.npz")
    with pytest.raises(ValueError, match="expected one of .*'tpose'.* or a .npy/.npz/.json file, got 'dancing'"):
        load_pose("dancing")


def test_painter_draws_near_faces_last() -> None:
    canvas = np.zeros((20, 20, 3), np.uint8)
    pixels = np.array([[2, 2], [17, 2], [2, 17], [3, 3], [18, 3], [3, 18]], float)
    depth = np.array([1.0, 1.0, 1.0, 5.0, 5.0, 5.0])  # first triangle is nearer
    faces = np.array([[0, 1, 2], [3, 4, 5]])
    colours = np.array([[0, 0, 255], [255, 0, 0]], np.uint8)
    for order in ([0, 1], [1, 0]):  # the input order does not matter, depth does
        canvas[:] = 0
        paint_faces(canvas, pixels, depth, faces[order], colours[order])
        assert canvas[6, 6].tolist() == [0, 0, 255]  # near red over far blue
        assert canvas[11, 9].tolist() == [255, 0, 0]  # x + y = 20: inside the far face only
        assert canvas[19, 19].tolist() == [0, 0, 0]


def test_overlay_projects_through_K_and_keeps_the_rest(model) -> None:
    ir = np.full((120, 160), 40, np.uint8)
    K = np.array([[100.0, 0, 80], [0, 100.0, 60], [0, 0, 1]])
    # A quad 0.4 m wide at 2 m, centred on the optical axis: 20 px across, centred at (80, 60).
    vertices = np.array([[-0.2, -0.2, 2.0], [0.2, -0.2, 2.0], [0.2, 0.2, 2.0], [-0.2, 0.2, 2.0]])
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    out = overlay_mesh(ir, vertices, faces, K, RenderStyle(alpha=1.0))
    assert out.shape == (120, 160, 3)
    assert (out[60, 80] != 40).any() and (out[52, 72] != 40).any()
    assert (out[60, 95] == 40).all() and (out[10, 10] == 40).all()
    behind = overlay_mesh(ir, vertices * [1, 1, -1], faces, K)
    assert (behind == 40).all()
    with pytest.raises(ValueError, match=r"image: expected \(H, W, 3\) or \(H, W\) uint8, got \(4, 4, 2\) uint8"):
        overlay_mesh(np.zeros((4, 4, 2), np.uint8), vertices, faces, K)


def test_render_front_view_puts_left_on_image_right(model) -> None:
    pose = NAMED_POSES["tpose"].copy()
    pose[18] = (0.0, 0.0, 1.5)  # bend only the left elbow up
    verts = lbs(model, np.zeros((1, 10)), pose[None], return_vertices=True).vertices[0]
    image = render_mesh(verts, model.faces, size_px=128)
    drawn = (image != 250).any(axis=2)
    top_rows = np.argwhere(drawn[: drawn.shape[0] // 4])
    assert len(top_rows) and top_rows[:, 1].mean() > 64  # the raised forearm is on the image right


def test_cli_info_and_render(model, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "m.npz"
    np.savez(path, v_template=model.v_template, shapedirs=model.shapedirs, J_regressor=model.J_regressor,
             weights=model.weights, parents=model.parents, f=model.faces, name=np.array("cli body"),
             bake_joint_mean_mm=np.array(1.3))
    assert main(["body", "info", "--model", str(path)]) == 0
    printed = capsys.readouterr().out
    assert "cli body" in printed and model.identity in printed and "bake_joint_mean_mm: 1.300" in printed
    out = tmp_path / "body.png"
    assert main(["body", "render", "--pose", "walking", "--betas", "0.5", "--model", str(path),
                 "--out", str(out), "--size", "96"]) == 0
    assert cv2.imread(str(out)).shape == (96, 96, 3)
    assert main(["body", "render", "--pose", "x.npy", "--model", str(path), "--out", str(out)]) == 2
    assert "expected one of" in capsys.readouterr().err
