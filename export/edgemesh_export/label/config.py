"""The labelling run's settings: one frozen defaults object, the thesis's filters as named fields."""

from __future__ import annotations

from dataclasses import dataclass, field

from edgemesh_export.label.image_boxes import BoxOriginConfig
from edgemesh_export.label.lidar_filter import FilterConfig
from edgemesh_export.label.refine import RefineConfig
from edgemesh_export.label.store import SplitConfig
from edgemesh_export.world.sample_crops import CropConfig


@dataclass(frozen=True)
class LabelConfig:
    crop: CropConfig = field(default_factory=CropConfig)  # crop_hw and box_scale of the written samples
    split: SplitConfig = field(default_factory=SplitConfig)
    filter: FilterConfig = field(default_factory=FilterConfig)
    refine: RefineConfig = field(default_factory=RefineConfig)
    box_origin: BoxOriginConfig = field(default_factory=BoxOriginConfig)
    given_box_origin: str | None = None  # "center" / "top_left" skips the corner test (None: decide from corners)
    allowed_occlusion: tuple[int, ...] = (0, 1)  # thesis: low to moderate occlusion only (STCrowd levels 0/1/2)
    min_points: int = 70  # thesis: keep people with MORE than this many filtered LiDAR returns
    min_box_side_px: float = 16.0  # people whose image box is smaller on its longest side give no usable crop
    refine_batch: int = 8  # people refined together (memory grows with batch x vertices x points)
    overlays: int = 4  # frames drawn as overlay PNGs (the first ones with kept people)
    night_max_mean_luma: float = 60.0  # a frame whose mean RGB luma (0-255) is below this is marked night
    llvip_focal_px: float | None = None  # LLVIP ships no intrinsics; None: HMR 2.0's 5000 / 256 * longest side
    limit_frames: int | None = None  # stop after this many new frames (a trial run)
    progress: bool = True
