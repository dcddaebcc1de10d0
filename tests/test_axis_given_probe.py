"""The probe of the root decision given a lying body's axis (edgemesh_export.evaluate.axis_given_probe)."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from edgemesh.body.root_bins import risk_matrix
from edgemesh_export.evaluate.axis_given_probe import decide, onto_axis, turn_onto

JOINTS = np.array([[0.0, 0.0, 0.0], [0.0, 0.6, 0.0], [0.2, -0.8, 0.1], [-0.2, -0.8, 0.1]])


def test_turn_onto_and_onto_axis_take_the_nearer_end():
    u, v = np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.6, 0.8])
    R = turn_onto(u, v)
    np.testing.assert_allclose(R @ u, v, atol=1e-12)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    root = Rotation.from_euler("z", 30, degrees=True).as_matrix()  # +Y turned 30 deg towards -x
    turned, end = onto_axis(root, np.array([0.0, -1.0, 0.0]))
    np.testing.assert_allclose(end, [0.0, 1.0, 0.0])  # the nearer end of a sign-free axis
    np.testing.assert_allclose(turned[:, 1], end, atol=1e-12)


def test_the_posterior_given_the_axis_gets_the_head_end_the_graphs_root_missed():
    # Bins: head along +x, head along -x, head along +z. The graph answered the +z bin (the likeliest
    # alone); the truth lies along x with its head at -x, and the posterior holds -x above +x.
    centres = np.stack([Rotation.from_euler("z", a, degrees=True).as_matrix() for a in (-90, 90)]
                       + [Rotation.from_euler("x", 90, degrees=True).as_matrix()])
    cost = risk_matrix(centres, JOINTS)
    n = 3
    pred = {"pred_rotmat": np.tile(centres[2], (n, 24, 1, 1)),  # +Y along +z
            "root_logits": np.tile(np.log([0.15, 0.3, 0.55]), (n, 1)), "root_residual": np.tile(np.eye(3), (n, 1, 1))}
    pred["pred_rotmat"][:, 0] = Rotation.from_euler("y", 80, degrees=True).as_matrix() @ centres[2]  # +Y tipped to +x
    truth = np.tile([-1.0, 0.0, 0.0], (n, 1))
    assert np.allclose(centres[1][:, 1], truth[0])
    got = decide(pred, truth, centres, cost, noise_deg=0.0, sigma_deg=30.0)
    assert not got["turned_right"].any() and got["bin_right"].all() and got["end_right"].all()
    np.testing.assert_allclose(got["bin"][:, :, 1], truth, atol=1e-9)
    np.testing.assert_allclose(got["end"][:, :, 1], truth, atol=1e-9)
    np.testing.assert_allclose(got["turned"][:, :, 1], -truth, atol=1e-9)
