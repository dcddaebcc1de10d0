"""Tracker: stable ids through gaps, no swaps when tracks cross, state changes; exact assignment."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.errors import InputError
from edgemesh.track.assignment import linear_assignment
from edgemesh.track.tracker import CONFIRMED, LOST, TENTATIVE, Tracker, TrackerParams

RATE_HZ = 10.0


def box(cx: float, cy: float, w: float = 40.0, h: float = 100.0) -> list[float]:
    return [cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2]


def test_assignment_matches_scipy_and_respects_gates():
    optimize = pytest.importorskip("scipy.optimize")
    rng = np.random.default_rng(0)
    for _ in range(200):
        n, m = rng.integers(1, 9, 2)
        cost = rng.random((n, m))
        rows, cols = optimize.linear_sum_assignment(cost)
        pairs = linear_assignment(cost)
        assert cost[pairs[:, 0], pairs[:, 1]].sum() == pytest.approx(cost[rows, cols].sum())
    cost = np.array([[0.1, np.inf], [np.inf, np.inf], [0.5, 0.2]])
    assert linear_assignment(cost).tolist() == [[0, 0], [2, 1]]
    assert linear_assignment(cost, max_cost=0.15).tolist() == [[0, 0]]
    assert linear_assignment(np.zeros((0, 3))).shape == (0, 2)


def test_ids_survive_a_five_frame_gap():
    tracker = Tracker(TrackerParams(min_hits=2, max_age_frames=10, max_age_s=2.0))
    ids = []
    for k in range(20):
        t = k / RATE_HZ
        people = [box(100 + 5 * k, 200), box(400 - 3 * k, 220)]
        if 8 <= k < 13:  # both occluded (or the sensor dropped out) for 5 frames
            people = []
        snap = tracker.update(np.array(people).reshape(-1, 4), t)
        if people:
            ids.append(tuple(snap.track_of_detection))
        else:
            assert set(snap.state) == {LOST} and len(snap) == 2
    assert len(set(ids[1:])) == 1, ids  # the same two ids before and after the gap
    assert ids[-1] == (1, 2)
    assert set(tracker.predict(2.0).state) == {CONFIRMED}


def test_crossing_tracks_do_not_swap():
    tracker = Tracker(TrackerParams(min_hits=2))
    rng = np.random.default_rng(1)
    first = None
    for k in range(30):
        t = k / RATE_HZ
        a = np.array(box(100 + 10 * k, 200)) + rng.normal(0, 1.0, 4)  # moving right
        b = np.array(box(390 - 10 * k, 210)) + rng.normal(0, 1.0, 4)  # moving left, they meet at k = 14.5
        order = rng.permutation(2)  # detector order means nothing
        snap = tracker.update(np.stack([a, b])[order], t)
        ids = snap.track_of_detection[np.argsort(order)]  # ids of (a, b)
        if first is None:
            first = tuple(ids)
        assert tuple(ids) == first, f"swap at frame {k}: {ids} vs {first}"
    assert len(tracker.tracks) == 2


def test_lidar_centroids_keep_people_apart_in_depth():
    tracker = Tracker(TrackerParams(min_hits=1, max_distance_3d_m=1.0))
    tracker.update(np.array([box(200, 200)]), 0.0, centroid_cam=np.array([[0.0, 0.0, 5.0]]))
    # Next frame the same image box, but 4 m farther away: someone else behind.
    snap = tracker.update(np.array([box(201, 200)]), 0.1, centroid_cam=np.array([[0.0, 0.0, 9.0]]))
    assert snap.track_of_detection[0] == 2
    snap = tracker.update(np.array([box(202, 200)]), 0.2)  # no LiDAR this frame: image cues alone
    assert snap.track_of_detection[0] in (1, 2)


def test_states_tentative_confirmed_lost_deleted():
    tracker = Tracker(TrackerParams(min_hits=3, max_age_s=0.35, max_age_frames=100))
    states = []
    for k in range(3):
        snap = tracker.update(np.array([box(100, 100)]), k / RATE_HZ)
        states.append(snap.state[0])
    assert states == [TENTATIVE, TENTATIVE, CONFIRMED]
    assert list(tracker.update(np.zeros((0, 4)), 0.3).state) == [LOST]
    assert len(tracker.update(np.zeros((0, 4)), 0.7)) == 0  # unseen 0.5 s > max_age_s
    tracker.update(np.array([box(300, 100)]), 0.8)
    assert len(tracker.update(np.zeros((0, 4)), 0.9)) == 0  # a tentative track dies on its first miss


def test_predict_extrapolates_without_ageing():
    tracker = Tracker(TrackerParams(min_hits=1, velocity_gain=1.0, position_gain=1.0))
    for k in range(3):
        tracker.update(np.array([box(100 + 10 * k, 100)]), k / RATE_HZ)
    snap = tracker.predict(0.5)  # 3 frames ahead at 100 px/s
    assert (snap.box_xyxy[0, 0] + snap.box_xyxy[0, 2]) / 2 == pytest.approx(150.0, abs=0.5)
    assert tracker.tracks[0].misses == 0


def test_bad_updates_raise():
    tracker = Tracker()
    tracker.update(np.array([box(1, 1)]), 1.0)
    with pytest.raises(InputError, match="must not go back"):
        tracker.update(np.array([box(1, 1)]), 0.5)
    with pytest.raises(InputError, match="finite"):
        tracker.update(np.array([[0, 0, np.nan, 1]]), 2.0)


def test_confirmed_tracks_match_before_tentative_ones():
    """A second box on a person starts a tentative track; next frame the person's one box goes to the
    person's confirmed track even though the tentative track sits closer to it."""
    tracker = Tracker(TrackerParams(min_hits=2))
    for k in range(3):
        tracker.update(np.array([box(100, 100)]), k / RATE_HZ)
    snap = tracker.update(np.array([box(100, 100), box(112, 100)]), 0.3)  # a duplicate box beside it
    assert list(snap.state) == [CONFIRMED, TENTATIVE]
    first, dup = (int(i) for i in snap.track_id)
    snap = tracker.update(np.array([box(112, 100)]), 0.4)  # the one box now lies on the duplicate's spot
    assert snap.track_of_detection.tolist() == [first]
    assert dup not in snap.track_id.tolist()  # the tentative duplicate died on its first miss


def test_a_track_never_matches_a_box_of_another_size():
    """A lost track on a large box (a pile of debris) does not take a small box nearby."""
    params = TrackerParams(min_hits=1)
    tracker = Tracker(params)
    tracker.update(np.array([box(300, 300, 220, 180)]), 0.0)
    tracker.update(np.zeros((0, 4)), 0.1)
    snap = tracker.update(np.array([box(280, 250, 70, 24)]), 0.2)  # centre 0.2 diagonals away, 3x narrower
    assert snap.track_of_detection.tolist() != [1]
    within = box(280, 250, 220 / params.max_size_ratio * 1.05, 180 / params.max_size_ratio * 1.05)
    tracker = Tracker(params)
    tracker.update(np.array([box(300, 300, 220, 180)]), 0.0)
    assert tracker.update(np.array([within]), 0.1).track_of_detection.tolist() == [1]
