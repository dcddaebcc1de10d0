"""One check for thermal images from any source: a single channel, or channels that are all the same."""

from __future__ import annotations

import numpy as np

from edgemesh.errors import InputError


def single_channel_ir(img: np.ndarray, what: str) -> np.ndarray:
    """(H, W) of an IR image given as (H, W) or (H, W, C); C channels that differ raise InputError naming ``what``
    (a false-colour palette cannot be read back as temperatures)."""
    if img.ndim == 3 and img.shape[2] > 1:
        if not all(np.array_equal(img[:, :, 0], img[:, :, k]) for k in range(1, img.shape[2])):
            raise InputError(f"{what}: expected a single-channel IR image, got {img.shape[2]} differing channels "
                             "(a false-colour palette cannot be read back as temperatures)")
    return np.ascontiguousarray(img.reshape(img.shape[0], img.shape[1], -1)[:, :, 0])
