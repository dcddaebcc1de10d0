"""Training frames of the zoom detector: the runtime's zoom windows cut from full-resolution detector frames.

    python -m edgemesh_export.detector.zoom_windows data/zoom_train_480x640 train data/zoom_windows train

Each frame of ``FULL_DIR/SPLIT`` (``edgemesh detector data --input-hw 480 640``: the grid at the camera's
own pixels) gives one frame per zoom window (``edgemesh.detect.zoom.window_origins`` with the runtime's
default ``ZoomParams``), written to ``OUT_DIR/OUT_SPLIT`` in the same layout with the window's size as
the input grid, so ``edgemesh detector train`` reads them as any frames. A person's box is moved into the
window and clipped to it; their in-image fraction is multiplied by the share of their box inside it
(under 0.5 they become an ignore region, as people cut by the image edge are), and people wholly outside
are dropped. ``OUT_DIR/meta.yaml`` is the source's with the window grid and the windows' origins.
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

import numpy as np
import yaml
from tqdm import tqdm

from edgemesh.detect.zoom import ZoomParams, window_origins

from .dataset import load_split, read_meta

WINDOW_HW = (240, 320)  # the detector network's input: at a 640 x 480 camera, twice the main grid's pixels
IMAGE_KEYS = ("rgb", "ir", "lidar_depth_m")
SHARD_SIZE = 250


def cut_window(frame: dict[str, np.ndarray], x0: int, y0: int, window_hw: tuple[int, int] = WINDOW_HW
               ) -> dict[str, np.ndarray]:
    """One frame's arrays (by key, no frame axis) -> the window's at (x0, y0)."""
    h, w = window_hw
    out = dict(frame)
    for k in IMAGE_KEYS:
        out[k] = frame[k][y0:y0 + h, x0:x0 + w]
    box = frame["gt_box"].astype(np.float32) - np.array([x0, y0, x0, y0], np.float32)
    area = np.maximum(box[:, 2] - box[:, 0], 1e-3) * np.maximum(box[:, 3] - box[:, 1], 1e-3)
    clipped = np.stack([np.clip(box[:, 0], 0, w), np.clip(box[:, 1], 0, h),
                        np.clip(box[:, 2], 0, w), np.clip(box[:, 3], 0, h)], axis=1)
    inside = np.maximum(clipped[:, 2] - clipped[:, 0], 0) * np.maximum(clipped[:, 3] - clipped[:, 1], 0) / area
    out["gt_box"] = clipped.astype(np.float32)
    out["gt_in_image"] = (frame["gt_in_image"] * inside).astype(np.float32)
    out["gt_valid"] = frame["gt_valid"] & (inside > 0)
    return out


def write_zoom_windows(full_dir: str | Path, split: str, out_dir: str | Path, out_split: str,
                       params: ZoomParams = ZoomParams(), window_hw: tuple[int, int] = WINDOW_HW) -> int:
    """Cut every frame's windows (``window_hw`` each) into ``out_dir/out_split``; returns how many."""
    meta = read_meta(full_dir)
    image_hw = tuple(meta["spec"]["input_hw"])
    window_hw = tuple(int(v) for v in window_hw)
    origins = window_origins(image_hw, window_hw, params)
    if not origins:
        raise ValueError(f"{full_dir}: expected frames at least {window_hw} (made with --input-hw at the camera's "
                         f"size), got {image_hw}")
    data = load_split(full_dir, split)
    out = Path(out_dir) / out_split
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob("shard_*.npz"):
        old.unlink()
    windows = [cut_window({k: v[i] for k, v in data.items()}, x0, y0, window_hw)
               for i in tqdm(range(len(data["rgb"])), desc=f"zoom windows {split}") for x0, y0 in origins]
    for s in range(0, len(windows), SHARD_SIZE):
        part = windows[s:s + SHARD_SIZE]
        np.savez_compressed(out / f"shard_{s // SHARD_SIZE:04d}.npz", **{k: np.stack([f[k] for f in part]) for k in part[0]})
    meta_path = Path(out_dir) / "meta.yaml"
    new = yaml.safe_load(meta_path.read_text()) if meta_path.is_file() else dict(meta)
    new["spec"] = {**meta["spec"], "input_hw": list(window_hw)}
    new["counts"] = {**new.get("counts", {}), out_split: len(windows)}
    new["zoom_windows"] = {**new.get("zoom_windows", {}), out_split: {
        "source": str(full_dir), "split": split, "origins": [list(o) for o in origins],
        "params": {k: v for k, v in dataclasses.asdict(params).items() if k != "models_dir"}}}
    meta_path.write_text(yaml.safe_dump(new, sort_keys=False))
    return len(windows)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m edgemesh_export.detector.zoom_windows", description=__doc__.split("\n")[0])
    ap.add_argument("full_dir", type=Path, help="detector frames at the camera's resolution (--input-hw 480 640)")
    ap.add_argument("split")
    ap.add_argument("out_dir", type=Path)
    ap.add_argument("out_split")
    ap.add_argument("--window-hw", type=int, nargs=2, default=WINDOW_HW, metavar=("H", "W"),
                    help="window size in image pixels (default 240 320: the zoom graphs' input)")
    args = ap.parse_args(argv)
    n = write_zoom_windows(args.full_dir, args.split, args.out_dir, args.out_split, window_hw=tuple(args.window_hw))
    print(f"zoom windows: {n} in {args.out_dir / args.out_split}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
