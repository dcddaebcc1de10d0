"""Input normalisation: values, shapes, the LiDAR reference depth and the manifest round trip."""

from __future__ import annotations

import numpy as np
import pytest

from edgemesh.errors import ConfigError, InputError
from edgemesh.vision.normalise import (
    DEFAULT_NORMALISATION,
    Normalisation,
    normalise_ir,
    normalise_lidar,
    normalise_rgb,
)


def test_rgb_is_imagenet_normalised_channels_first():
    rgb = np.zeros((2, 4, 5, 3), np.uint8)
    rgb[1, ..., 0] = 255
    out = normalise_rgb(rgb)
    assert out.shape == (2, 3, 4, 5) and out.dtype == np.float32
    np.testing.assert_allclose(out[0, :, 0, 0], -np.array([0.485, 0.456, 0.406]) / [0.229, 0.224, 0.225], rtol=1e-5)
    np.testing.assert_allclose(out[1, 0, 0, 0], (1 - 0.485) / 0.229, rtol=1e-5)
    assert normalise_rgb(rgb[0]).shape == (1, 3, 4, 5)


def test_ir_maps_mid_grey_to_zero():
    out = normalise_ir(np.array([[0, 255], [128, 64]], np.uint8))
    assert out.shape == (1, 1, 2, 2)
    np.testing.assert_allclose(out[0, 0, 0], [-2.0, 2.0], rtol=1e-6)


def test_lidar_relative_depth_mask_and_reference():
    depth = np.zeros((2, 3, 3), np.float32)
    depth[0, 0, :3] = [5.0, 6.0, 20.0]
    x, ref = normalise_lidar(depth)
    assert x.shape == (2, 2, 3, 3)
    assert ref[0] == pytest.approx(6.0) and ref[1] == 0.0
    np.testing.assert_allclose(x[0, 0, 0], [-0.5, 0.0, 1.0])  # (5 - 6) / 2, 0, clipped
    assert x[0, 1].sum() == 3 and x[1].sum() == 0


def test_constants_round_trip_through_a_manifest_dict():
    data = DEFAULT_NORMALISATION.to_dict()
    assert Normalisation.from_dict(data) == DEFAULT_NORMALISATION
    with pytest.raises(ConfigError, match="missing"):
        Normalisation.from_dict({k: v for k, v in data.items() if k != "ir_std"})


def test_bad_shapes_raise():
    with pytest.raises(InputError, match=r"expected \(H, W, 3\)"):
        normalise_rgb(np.zeros((4, 4), np.uint8))


def test_uint8_tables_match_the_arithmetic_for_every_level():
    """The uint8 look-up path and the float path give the same values, for a non-default normalisation too."""
    norm = Normalisation(rgb_mean=(0.1, 0.5, 0.9), rgb_std=(0.3, 0.2, 0.1), ir_mean=0.3, ir_std=0.5)
    levels = np.arange(256, dtype=np.uint8)
    rgb = np.stack([levels, levels[::-1], np.roll(levels, 7)], axis=-1).reshape(2, 8, 16, 3)
    for n in (DEFAULT_NORMALISATION, norm):
        np.testing.assert_allclose(normalise_rgb(rgb, n), normalise_rgb(rgb.astype(np.float32), n), atol=1e-6)
        ir = levels.reshape(16, 16)
        np.testing.assert_allclose(normalise_ir(ir, n), normalise_ir(ir.astype(np.float32), n), atol=1e-6)
    assert not np.allclose(normalise_rgb(rgb, norm), normalise_rgb(rgb))


def test_lidar_fill_spreads_the_nearest_return_and_keeps_the_reference():
    """lidar_fill_px: each empty pixel within the window takes the nearest return's depth; pixels
    out of reach stay empty; ref_m is the median of the returns themselves, not of the filled crop."""
    depth = np.zeros((1, 9, 9), np.float32)
    depth[0, 2, 2], depth[0, 2, 4], depth[0, 8, 8] = 6.0, 4.0, 8.0
    norm = Normalisation(lidar_fill_px=3)
    x, ref = normalise_lidar(depth, norm)
    assert ref[0] == pytest.approx(6.0)
    mask = x[0, 1]
    assert mask[1:4, 1:6].all() and mask[7:9, 7:9].all()
    assert mask.sum() == 15 + 4 and not mask[5, 5] and not mask[0, 0]
    rel = x[0, 0] * 2.0 + 6.0  # back to metres
    assert rel[2, 3] == pytest.approx(4.0)  # between the 6 m and the 4 m return: the nearer wins
    assert rel[2, 1] == pytest.approx(6.0) and rel[8, 7] == pytest.approx(8.0)
    unfilled, _ = normalise_lidar(depth)
    assert unfilled[0, 1].sum() == 3


def test_lidar_fill_is_validated_and_defaults_to_off_for_older_manifests():
    data = DEFAULT_NORMALISATION.to_dict()
    assert data["lidar_fill_px"] == 0
    older = {k: v for k, v in data.items() if k != "lidar_fill_px"}
    assert Normalisation.from_dict(older).lidar_fill_px == 0
    assert Normalisation.from_dict({**data, "lidar_fill_px": 7}).lidar_fill_px == 7
    for bad in (4, -1, 2.5, True):
        with pytest.raises(ConfigError, match="lidar_fill_px"):
            Normalisation.from_dict({**data, "lidar_fill_px": bad})
