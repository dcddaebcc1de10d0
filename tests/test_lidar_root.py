"""The lying root from LiDAR (edgemesh.runtime.stages.lidar_root): the body's direction over the ground
from its returns, and the root turned onto it; on hand-made clouds and on the committed demo recording."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from edgemesh.body.rotations import axis_angle_to_matrix, geodesic_angle
from edgemesh.runtime.config import load_runtime_config
from edgemesh.runtime.mesh_score import ground_direction_deg, true_up_in_camera as truth_up
from edgemesh.runtime.pipeline import Pipeline
from edgemesh.runtime.sources import RecordingSource
from edgemesh.runtime.stages.depth import lidar_depths
from edgemesh.runtime.stages.ground_contact import up_in_camera
from edgemesh.runtime.stages.lidar_root import apply_axes, body_axes, ground_basis, principal_ground_axis
from edgemesh.runtime.stages.params import MeshParams
from pipeline_fixtures import match_ground_truth
from test_demo_triage import DEMO_DIR

PARAMS = MeshParams(lidar_root=True)
UP = np.array([0.0, -np.cos(0.2), np.sin(0.2)])  # a camera pitched down: the ground's normal is not -Y


def _cloud(length_m: float, width_m: float, direction_deg: float, n: int = 60, seed: int = 0) -> np.ndarray:
    """A flat box of returns (n,3) 8 m ahead of the camera, ``length_m`` along ``direction_deg`` over the ground."""
    rng = np.random.default_rng(seed)
    e1, e2 = ground_basis(UP)
    a = np.radians(direction_deg)
    along, across = np.cos(a) * e1 + np.sin(a) * e2, -np.sin(a) * e1 + np.cos(a) * e2
    u = rng.uniform(-0.5, 0.5, (n, 3)) * [length_m, width_m, 0.25]
    return np.array([0.0, 0.5, 8.0]) + u[:, :1] * along + u[:, 1:2] * across + u[:, 2:] * UP


def test_the_returns_give_a_lying_bodys_direction_and_nothing_for_upright_ones():
    for direction in (0.0, 35.0, 100.0):
        axis = principal_ground_axis(_cloud(1.7, 0.4, direction), UP, PARAMS)
        e1, e2 = ground_basis(UP)
        want = np.cos(np.radians(direction)) * e1 + np.sin(np.radians(direction)) * e2
        assert abs(axis @ UP) < 1e-9
        assert np.degrees(np.arccos(min(1.0, abs(axis @ want)))) < 5.0, direction
    assert principal_ground_axis(_cloud(0.5, 0.35, 30.0), UP, PARAMS) is None  # an upright body's footprint
    assert principal_ground_axis(_cloud(1.7, 1.5, 30.0), UP, PARAMS) is None  # round: no direction
    assert principal_ground_axis(_cloud(1.7, 0.4, 30.0, n=PARAMS.lidar_root_min_returns - 1), UP, PARAMS) is None


def _lying_root(heading_deg: float) -> np.ndarray:
    """A root whose +Y (pelvis to head) lies on the ground at ``heading_deg`` in its basis."""
    e1, e2 = ground_basis(UP)
    a = np.radians(heading_deg)
    y = np.cos(a) * e1 + np.sin(a) * e2
    return np.stack([np.cross(y, UP), y, UP], axis=1)  # columns x, y, z: a rotation (det +1)


def test_a_lying_root_turns_onto_the_axis_by_the_smaller_turn_and_nothing_else_moves():
    e1, e2 = ground_basis(UP)
    rotmat = np.tile(np.eye(3, dtype=np.float32), (3, 24, 1, 1))
    rotmat[0, 0] = _lying_root(20.0)
    rotmat[1, 0] = _lying_root(170.0)
    rotmat[2, 0] = np.stack([e1, UP, np.cross(e1, UP)], axis=1)  # upright: +Y along the ground's normal
    rotmat[:, 5] = axis_angle_to_matrix(np.array([0.3, 0.0, 0.0]))
    limbs = rotmat[:, 1:].copy()
    axes = np.tile(np.cos(np.radians(50.0)) * e1 + np.sin(np.radians(50.0)) * e2, (3, 1))
    turned = apply_axes(rotmat, axes, UP, np.ones(3, bool), PARAMS.lidar_root_max_tilt_deg)
    assert turned.tolist() == [True, True, False]
    assert ground_direction_deg(rotmat[0, 0][:, 1], axes[0], UP) < 1e-3  # 20 -> 50: +30
    assert ground_direction_deg(rotmat[1, 0][:, 1], -axes[1], UP) < 1e-3  # 170 -> 230, not to 50 (180 - 120)
    assert np.allclose(rotmat[:, 0] @ np.swapaxes(rotmat[:, 0], 1, 2), np.eye(3), atol=1e-5)
    assert np.degrees(geodesic_angle(rotmat[0, 0], _lying_root(20.0).astype(np.float32))) == pytest.approx(30.0, abs=0.01)
    assert np.array_equal(rotmat[:, 1:], limbs)
    nan = np.full((3, 3), np.nan)
    assert not apply_axes(rotmat, nan, UP, np.ones(3, bool), 30.0).any()


def test_the_demo_casualtys_returns_give_its_true_direction():
    """The committed demo (a 128-beam, 384-step LiDAR; the lying casualty 7.7 m away, ~25 returns): with
    the true box, the returns above the ground give its direction within 15 deg in every frame with one.
    (A walker's stride can give a direction too: the graph's upright root keeps it out, next test.)"""
    source = RecordingSource(DEMO_DIR)
    config = load_runtime_config("cpu-2core")
    pipeline = Pipeline(config, source.calibration)
    found, errors = 0, []
    for i in range(0, len(source), 10):
        frame, truth = source[i], source.ground_truth(i)
        if frame.lidar_points is None:  # the demo drops its sensors in some frames
            continue
        view = pipeline.views(frame.T_lidar_to_cam)[pipeline.box_space]
        assert np.allclose(up_in_camera(view), truth_up(truth["people"][0]), atol=1e-4)  # the rig's LiDAR is level
        points = lidar_depths(frame.lidar_points, {pipeline.box_space: view})[pipeline.box_space].points_cam
        people = [p for p in truth["people"] if p["rgb"]["box_xyxy"] is not None]
        axes = body_axes(points, view, np.array([p["rgb"]["box_xyxy"] for p in people]), np.full(len(people), np.nan),
                         PARAMS, config.detector.lidar_cluster)
        for p, axis in zip(people, axes):
            if p["posture"] != "walking" and np.isfinite(axis).all():
                found += 1
                long = axis_angle_to_matrix(np.asarray(p["pose_aa"][0]))[:, 1]
                errors.append(min(ground_direction_deg(axis, long, view_up := up_in_camera(view)),
                                  ground_direction_deg(-axis, long, view_up)))
    assert found >= 7, found
    assert max(errors) < 15.0, errors


def test_the_runtime_puts_the_lidar_direction_into_the_demo_casualtys_root():
    """The demo with the true boxes, mesh.lidar_root off and on in one run: on, the lying casualty's root
    comes from LiDAR in most frames and its direction over the ground is nearer the truth; the walker's
    root is the graph's either way."""
    source = RecordingSource(DEMO_DIR)
    base = load_runtime_config("cpu-2core")
    base = dataclasses.replace(base, budget=dataclasses.replace(base.budget, frame_budget_ms=1e9),
                               detector=dataclasses.replace(base.detector, kind="caller", fallbacks=()))
    errors, walker_roots = {}, {}
    for on in (False, True):
        pipeline = Pipeline(dataclasses.replace(base, mesh=dataclasses.replace(base.mesh, lidar_root=on)),
                            source.calibration)
        # The committed graphs give their root bins' posterior: the decision is taken again given the axis.
        assert pipeline.mesh.root_bins and pipeline.root_posterior is not None
        errors[on], walker_roots[on], lidar = [], [], []
        for i, frame in enumerate(source):
            people = [p for p in source.ground_truth(i)["people"] if p["rgb"]["box_xyxy"] is not None]
            result = pipeline.process(frame, boxes=[p["rgb"]["box_xyxy"] for p in people])
            for gt_id, person in match_ground_truth(result.persons, people).items():
                gt = next(p for p in people if p["id"] == gt_id)
                if gt["posture"] == "walking":
                    assert not person.root_from_lidar
                    walker_roots[on].append(person.pose_rotmat[0])
                    continue
                lidar.append(person.root_from_lidar)
                long = axis_angle_to_matrix(np.asarray(gt["pose_aa"][0]))[:, 1]
                errors[on].append(ground_direction_deg(person.pose_rotmat[0][:, 1], long, truth_up(gt)))
        assert np.mean(lidar) > (0.5 if on else -1.0) and (on or not any(lidar))
    assert np.median(errors[True]) < 10.0 < np.median(errors[False]), (np.median(errors[True]), np.median(errors[False]))
    assert np.array_equal(np.stack(walker_roots[True]), np.stack(walker_roots[False]))


def test_the_bin_posterior_comes_from_the_manifest_and_refuses_a_bad_one():
    from edgemesh.errors import ManifestError
    from edgemesh.runtime.stages.lidar_root import BinPosterior

    joints = np.array([[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])
    centres = np.stack([np.eye(3), np.diag([1.0, -1.0, -1.0])])
    got = BinPosterior.from_manifest({"root_centres": centres.tolist()}, joints, 30.0)
    assert got.cost.shape == (2, 2) and got.cost[0, 1] > 0 and got.sigma_deg == 30.0
    assert BinPosterior.from_manifest({}, joints, 30.0) is None  # graphs without bins
    assert BinPosterior.from_manifest({"root_centres": centres.tolist()}, joints, 0.0) is None  # turned off
    with pytest.raises(ManifestError, match=r"expected \(K, 3, 3\) rotations, got shape \(2, 9\)"):
        BinPosterior.from_manifest({"root_centres": centres.reshape(2, 9).tolist()}, joints, 30.0)


def test_the_posterior_puts_the_head_at_the_end_it_holds_keeping_the_graphs_roll():
    """The graph's root points its head 20 deg off +axis; its bins' posterior holds the -axis end. "end"
    turns the graph's root (roll kept: its front stays up) half round onto -axis; "bin" answers that bin."""
    from edgemesh.body.root_bins import risk_matrix
    from edgemesh.runtime.stages.lidar_root import BinPosterior

    e1, _ = ground_basis(UP)
    centres = np.stack([_lying_root(0.0), _lying_root(180.0), _lying_root(90.0)])  # heads along +e1, -e1, e2
    joints = np.array([[0.0, 0.0, 0.0], [0.0, 0.6, 0.0], [0.2, -0.8, 0.1], [-0.2, -0.8, 0.1]])
    logits = np.log(np.array([[0.3, 0.4, 0.3]]))
    axes = e1[None]
    for decision in ("end", "bin"):
        posterior = BinPosterior(centres, risk_matrix(centres, joints), 30.0, decision)
        rotmat = np.tile(np.eye(3, dtype=np.float32), (1, 24, 1, 1))
        rotmat[0, 0] = _lying_root(20.0)
        assert apply_axes(rotmat, axes, UP, np.ones(1, bool), 30.0, posterior, logits, np.eye(3)[None]).all()
        np.testing.assert_allclose(rotmat[0, 0][:, 1], -e1, atol=1e-5)
        np.testing.assert_allclose(rotmat[0, 0][:, 2], UP, atol=1e-5)  # front up: the roll kept
        if decision == "bin":
            np.testing.assert_allclose(rotmat[0, 0], centres[1], atol=1e-5)
    plain = np.tile(np.eye(3, dtype=np.float32), (1, 24, 1, 1))
    plain[0, 0] = _lying_root(20.0)
    apply_axes(plain, axes, UP, np.ones(1, bool), 30.0)  # no posterior: the nearer end
    np.testing.assert_allclose(plain[0, 0][:, 1], e1, atol=1e-5)


def test_a_sitting_body_with_its_legs_out_is_too_tall_to_give_a_direction():
    """body_axes on a hand-made sweep: a LiDAR 1.5 m above flat ground, a camera on it looking along x; a
    lying body (1.7 m x 0.4 m, up to 0.3 m high) and a sitting one (legs out 1 m along the ground, torso up
    to 0.9 m). The lying one gives its direction; the sitting one only once the height cap is lifted."""
    from edgemesh.detect.camera import CameraView
    from edgemesh.modality import Modality

    rng = np.random.default_rng(1)
    gx, gy = np.meshgrid(np.arange(4.0, 14.0, 0.1), np.arange(-4.0, 4.0, 0.1))
    ground = np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, -1.5)], axis=1)
    lying = np.stack([8.0 + rng.uniform(-0.85, 0.85, 150), -1.0 + rng.uniform(-0.2, 0.2, 150),
                      -1.5 + rng.uniform(0.06, 0.3, 150)], axis=1)  # long along x
    legs = np.stack([8.0 + rng.uniform(-0.5, 0.5, 80), 1.0 + rng.uniform(-0.15, 0.15, 80),
                     -1.5 + rng.uniform(0.06, 0.2, 80)], axis=1)
    torso = np.stack([8.5 + rng.uniform(-0.12, 0.12, 50), 1.0 + rng.uniform(-0.2, 0.2, 50),
                      -1.5 + rng.uniform(0.2, 0.9, 50)], axis=1)
    points = np.concatenate([ground, lying, legs, torso])
    T = np.array([[0.0, -1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
    K = np.array([[500.0, 0.0, 320.0], [0.0, 500.0, 240.0], [0.0, 0.0, 1.0]])
    view = CameraView(Modality.RGB, K, 640, 480, T)
    cam = points @ T[:3, :3].T

    def box(part):
        p = part @ T[:3, :3].T
        q = p[:, :2] / p[:, 2:] * 500.0 + [320.0, 240.0]
        return [*(q.min(axis=0) - 3), *(q.max(axis=0) + 3)]
    boxes = np.array([box(lying), box(np.concatenate([legs, torso]))])
    ground_params = load_runtime_config("cpu-2core").detector.lidar_cluster
    axes = body_axes(cam.astype(np.float32), view, boxes, np.array([8.0, 8.0]), PARAMS, ground_params)
    along_x = T[:3, :3] @ np.array([1.0, 0.0, 0.0])
    assert abs(abs(axes[0] @ along_x) - 1.0) < 0.02
    assert np.isnan(axes[1]).all()
    lifted = dataclasses.replace(PARAMS, lidar_root_max_height_m=2.0)
    assert np.isfinite(body_axes(cam.astype(np.float32), view, boxes, np.array([8.0, 8.0]), lifted, ground_params)[1]).all()


def test_a_failing_direction_or_turn_leaves_the_graphs_roots_and_keeps_the_frame(monkeypatch):
    """mesh.lidar_root is a refinement: when reading the directions or turning the roots raises, the frame
    goes on with the graphs' roots and a skip record names the stage."""
    import edgemesh.runtime.pipeline as pipeline_module

    source = RecordingSource(DEMO_DIR)
    base = load_runtime_config("cpu-2core")
    base = dataclasses.replace(base, budget=dataclasses.replace(base.budget, frame_budget_ms=1e9),
                               detector=dataclasses.replace(base.detector, kind="caller", fallbacks=()))

    def run(pipeline):  # six frames: the tracks are confirmed by the last
        results = []
        for i in range(6):
            boxes = [p["rgb"]["box_xyxy"] for p in source.ground_truth(i)["people"] if p["rgb"]["box_xyxy"] is not None]
            results.append(pipeline.process(source[i], boxes=boxes))
        return results

    plain = run(Pipeline(dataclasses.replace(base, mesh=dataclasses.replace(base.mesh, lidar_root=False)),
                         source.calibration))[-1]
    for name in ("body_axes", "apply_axes"):
        def broken(*args, **kwargs):
            raise ValueError("no")
        with monkeypatch.context() as m:
            m.setattr(pipeline_module, name, broken)
            results = run(Pipeline(base, source.calibration))
        result = results[-1]
        assert not any(r.skipped for r in results)
        assert len(result.persons) == len(plain.persons) == 2
        assert {s.stage for s in result.skip_records if s.reason.endswith("ValueError: no")} == {"lidar_root"}, result.skip_records
        for a, b in zip(result.persons, plain.persons):
            np.testing.assert_allclose(a.pose_rotmat, b.pose_rotmat, atol=1e-6)
            assert not a.root_from_lidar
