"""Box voting over hand-made CenterNet head maps: the decode, the window, the weights."""

from __future__ import annotations

import numpy as np

from edgemesh.detect.box_vote import dense_boxes, peaks, vote_boxes

STRIDE, MAX_LOG = 4, 5.0


def maps_with_one_person(h: int = 12, w: int = 16) -> np.ndarray:
    """Heat peaked at cell (5, 7) with two neighbours; every cell predicts a 2 x 4-cell box, no offset."""
    maps = np.zeros((1, 5, h, w), np.float32)
    maps[0, 0] = -8.0  # heat ~ 0
    maps[0, 0, 5, 7], maps[0, 0, 5, 8], maps[0, 0, 4, 7] = 3.0, 1.0, -3.0
    maps[0, 1], maps[0, 2] = np.log(2.0), np.log(4.0)
    return maps


def test_dense_decode_and_peaks_follow_the_network_conventions():
    heat, boxes = dense_boxes(maps_with_one_person(), STRIDE, MAX_LOG)
    cx, cy = (7 + 0.5) * STRIDE - 0.5, (5 + 0.5) * STRIDE - 0.5  # cell centre in input px
    np.testing.assert_allclose(boxes[5, 7], [cx - 4, cy - 8, cx + 4, cy + 8], atol=1e-5)
    assert peaks(heat, 3)[0] == 5 * 16 + 7 and heat[5, 7] > 0.95


def test_a_vote_is_the_heat_weighted_mean_of_the_window_boxes_above_the_relative_floor():
    maps = maps_with_one_person()
    maps[0, 1, 5, 8] = np.log(6.0)  # the right neighbour predicts a wider box
    heat, boxes = dense_boxes(maps, STRIDE, MAX_LOG)
    voted, scores = vote_boxes(maps, STRIDE, MAX_LOG, top_k=1, radius=1, min_rel=0.3, power=2.0)
    # (4, 7) has heat 0.047 < 0.3 x 0.953: it does not vote; (5, 7) and (5, 8) do, by heat squared
    w = np.array([heat[5, 7], heat[5, 8]]) ** 2
    want = (boxes[5, 7] * w[0] + boxes[5, 8] * w[1]) / w.sum()
    np.testing.assert_allclose(voted[0], want, rtol=1e-5)
    assert scores[0] == heat[5, 7]
    alone, _ = vote_boxes(maps, STRIDE, MAX_LOG, top_k=1, radius=0)
    np.testing.assert_allclose(alone[0], boxes[5, 7])


def test_a_peak_at_the_border_votes_with_the_cells_inside_only():
    maps = np.full((1, 5, 6, 6), 0.0, np.float32)
    maps[0, 0] = -8.0
    maps[0, 0, 0, 0] = 4.0
    voted, scores = vote_boxes(maps, STRIDE, MAX_LOG, top_k=2, radius=1)
    assert np.isfinite(voted).all() and scores[0] > 0.98
    np.testing.assert_allclose(voted[0], dense_boxes(maps, STRIDE, MAX_LOG)[1][0, 0], atol=1e-4)
