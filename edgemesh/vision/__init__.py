"""Image-side geometry shared by the runtime and the training data.

``crop``: person crop boxes, affine crops and the intrinsics of a crop.
``lidar_projection``: LiDAR points to a sparse depth image (nearest return per pixel).
``normalise``: per-modality input normalisation and its constants (written to the manifest).

numpy and OpenCV only: the runtime and the synthetic world crop with this same code.
"""
