"""Crop boxes, affine crops and crop intrinsics agree with each other and with projection."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from edgemesh.errors import InputError
from edgemesh.vision.crop import (
    crop_affine,
    crop_box_from_xyxy,
    crop_image,
    crop_images,
    crop_intrinsics,
    normalise_crop_points,
    transform_points,
)


def test_box_is_centred_scaled_and_extended_to_the_aspect():
    center, size = crop_box_from_xyxy(np.array([100.0, 50.0, 140.0, 250.0]), aspect_hw=(128, 96), scale=1.2)
    np.testing.assert_allclose(center, [120.0, 150.0])
    # tall box: the height (200 * 1.2) rules, width follows the 96/128 aspect
    np.testing.assert_allclose(size, [240.0 * 96 / 128, 240.0], rtol=1e-6)
    _, wide = crop_box_from_xyxy(np.array([[0.0, 0.0, 300.0, 10.0]]), aspect_hw=(128, 96), scale=1.0)
    np.testing.assert_allclose(wide[0], [300.0, 400.0], rtol=1e-6)


def test_affine_maps_box_centre_and_edges_to_crop_centre_and_edges():
    center, size, out_hw = np.array([200.0, 120.0]), np.array([96.0, 128.0]), (64, 48)
    A = crop_affine(center, size, out_hw)
    pts = transform_points(np.array([[200.0, 120.0], [200.0 - 48.0, 120.0 - 64.0]]), A)
    np.testing.assert_allclose(pts[0], [(48 - 1) / 2, (64 - 1) / 2])
    np.testing.assert_allclose(pts[1], [-0.5, -0.5])  # box corner = outer edge of pixel 0
    np.testing.assert_allclose(normalise_crop_points(np.array([0.0, 32.0]), out_hw), [-0.5, 0.0])


def test_crop_intrinsics_project_like_cropping_the_projection():
    K = np.array([[500.0, 0, 320], [0, 510.0, 240], [0, 0, 1]])
    rng = np.random.default_rng(0)
    points = rng.uniform([-1, -1, 3], [1, 1, 6], size=(20, 3))
    center, size = crop_box_from_xyxy(np.array([250.0, 150.0, 390.0, 400.0]), (128, 96))
    Kc = crop_intrinsics(K, center, size, (128, 96))
    full = points @ K.T
    crop = points @ Kc.T
    expected = transform_points(full[:, :2] / full[:, 2:], crop_affine(center, size, (128, 96)))
    np.testing.assert_allclose(crop[:, :2] / crop[:, 2:], expected, atol=1e-9)


def test_crop_image_moves_a_marked_pixel_where_the_affine_says():
    image = np.zeros((100, 120, 3), dtype=np.uint8)
    image[40, 70] = (255, 128, 7)
    # odd sizes at scale 1: every crop pixel centre lands on an image pixel centre
    center, size, out_hw = np.array([72.0, 37.0]), np.array([31.0, 41.0]), (41, 31)
    crop = crop_image(image, center, size, out_hw, interpolation=cv2.INTER_NEAREST)
    assert crop.shape == (41, 31, 3) and crop.dtype == np.uint8
    u, v = transform_points(np.array([70.0, 40.0]), crop_affine(center, size, out_hw))
    assert (u, v) == (13.0, 23.0)
    assert tuple(crop[23, 13]) == (255, 128, 7)
    assert crop.reshape(-1, 3).any(axis=1).sum() == 1
    depth = crop_image(np.ones((100, 120, 1), np.float32), center, size, out_hw)
    assert depth.shape == (41, 31, 1)


def test_crop_images_batch_matches_single_crops_and_pads_outside():
    image = np.arange(50 * 60, dtype=np.float32).reshape(50, 60)
    centers = np.array([[10.0, 10.0], [59.0, 49.0]])
    sizes = np.array([[12.0, 16.0], [12.0, 16.0]])
    crops = crop_images(image, centers, sizes, (16, 12), border_value=-1.0)
    assert crops.shape == (2, 16, 12)
    np.testing.assert_array_equal(crops[1], crop_image(image, centers[1], sizes[1], (16, 12), border_value=-1.0))
    assert (crops[1] == -1.0).any()  # the second box hangs over the corner


def test_bad_inputs_name_what_was_expected():
    with pytest.raises(InputError, match=r"expected \(\.\.\., 4\)"):
        crop_box_from_xyxy(np.zeros(3))
    with pytest.raises(InputError, match="positive"):
        crop_affine(np.zeros(2), np.array([0.0, 4.0]), (4, 4))
    with pytest.raises(InputError, match=r"K: expected \(3, 3\)"):
        crop_intrinsics(np.eye(4), np.zeros(2), np.ones(2), (4, 4))
