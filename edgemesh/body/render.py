"""Draw meshes with OpenCV only: Lambert-shaded faces, painter's algorithm.

``overlay_mesh`` draws camera-frame vertices over an RGB or IR image through intrinsics K
(the runtime's debug view); ``render_mesh`` draws a body-frame mesh in an orthographic view
to a square image (``edgemesh body render``). Faces are sorted far to near and filled one
by one with ``cv2.fillConvexPoly`` at sub-pixel precision; pixel centres are integers.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

SUBPIXEL_BITS = 4  # fillConvexPoly fixed-point bits: 1/16 px vertex precision

# Body frame (Y up, facing +Z) -> camera frame (x right, y down, z forward) per view.
VIEW_ROTATIONS = {
    "front": np.array([[1, 0, 0], [0, -1, 0], [0, 0, -1]], np.float64),  # camera on +Z
    "side": np.array([[0, 0, -1], [0, -1, 0], [-1, 0, 0]], np.float64),  # camera on +X (body's left)
    "top": np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]], np.float64),  # camera on +Y, looking down
}


@dataclass(frozen=True)
class RenderStyle:
    colour_bgr: tuple[int, int, int] = (200, 170, 140)
    ambient: float = 0.25  # shade of faces edge-on to the light: higher flattens, lower hides them
    light_towards_cam: tuple[float, float, float] = (0.3, -0.5, -1.0)  # camera frame, towards the light
    alpha: float = 0.7  # overlay opacity: 1 hides the image under the mesh
    near_m: float = 0.05  # pinhole: faces with a vertex nearer than this are not drawn
    cull_backfaces: bool = False  # True halves the work on consistently wound closed meshes
    background_bgr: tuple[int, int, int] = (250, 250, 250)
    margin: float = 0.08  # render_mesh: blank border as a fraction of the image size


def project_pinhole(points_cam: np.ndarray, K: np.ndarray) -> np.ndarray:
    """Camera-frame points (N, 3) -> pixels (N, 2) through intrinsics K (3, 3)."""
    K = np.asarray(K, dtype=np.float64)
    if K.shape != (3, 3):
        raise ValueError(f"K: expected (3, 3), got {K.shape}")
    z = np.where(np.abs(points_cam[:, 2]) < 1e-9, 1e-9, points_cam[:, 2])
    uvw = points_cam @ K.T  # (N, 3)
    return uvw[:, :2] / z[:, None]


def face_shades(vertices_cam: np.ndarray, faces: np.ndarray, style: RenderStyle) -> tuple[np.ndarray, np.ndarray]:
    """Two-sided Lambert shade (F,) in [ambient, 1] and the camera-facing sign (F,) of each face."""
    tri = vertices_cam[faces]  # (F, 3 corners, 3)
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-12)
    light = np.asarray(style.light_towards_cam, dtype=np.float64)
    light /= np.linalg.norm(light)
    shade = style.ambient + (1.0 - style.ambient) * np.abs(normals @ light)
    facing = -np.einsum("fk,fk->f", normals, tri.mean(axis=1))  # > 0: front face toward the camera
    return shade, facing


def paint_faces(
    canvas: np.ndarray, pixels: np.ndarray, depth: np.ndarray, faces: np.ndarray, colours: np.ndarray
) -> None:
    """Fill faces (F, 3) far to near on canvas (H, W, C) in place; pixels (V, 2), depth (V,),
    colours (F, C) uint8."""
    order = np.argsort(-depth[faces].mean(axis=1), kind="stable")
    fixed = np.round(pixels * (1 << SUBPIXEL_BITS)).astype(np.int32)
    for f in order:
        cv2.fillConvexPoly(canvas, fixed[faces[f]], colours[f].tolist(), cv2.LINE_8, SUBPIXEL_BITS)


def _visible_faces(vertices_cam: np.ndarray, pixels: np.ndarray, faces: np.ndarray, size_hw: tuple[int, int],
                   near_m: float | None) -> np.ndarray:
    """Boolean (F,): face in front of the near plane and overlapping the image."""
    keep = np.ones(len(faces), dtype=bool)
    if near_m is not None:
        keep &= (vertices_cam[faces, 2] > near_m).all(axis=1)
    xy = pixels[faces]  # (F, 3, 2)
    h, w = size_hw
    keep &= (xy[..., 0].max(1) >= 0) & (xy[..., 0].min(1) < w) & (xy[..., 1].max(1) >= 0) & (xy[..., 1].min(1) < h)
    return keep


def _draw(canvas: np.ndarray, vertices_cam: np.ndarray, pixels: np.ndarray, faces: np.ndarray,
          style: RenderStyle, near_m: float | None) -> None:
    """Paint the visible faces; a 4-channel canvas also gets 255 in its last channel where painted."""
    shade, facing = face_shades(vertices_cam, faces, style)
    keep = _visible_faces(vertices_cam, pixels, faces, canvas.shape[:2], near_m)
    if style.cull_backfaces:
        keep &= facing > 0
    colours = np.clip(shade[keep, None] * np.asarray(style.colour_bgr, np.float64), 0, 255).astype(np.uint8)
    if canvas.shape[2] == 4:
        colours = np.concatenate([colours, np.full((len(colours), 1), 255, np.uint8)], axis=1)
    paint_faces(canvas, pixels, vertices_cam[:, 2], faces[keep], colours)


def _check_mesh(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    vertices = np.asarray(vertices, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    if vertices.ndim != 2 or vertices.shape[1] != 3:
        raise ValueError(f"vertices: expected (V, 3), got {vertices.shape}")
    if faces.ndim != 2 or faces.shape[1] != 3:
        raise ValueError(f"faces: expected (F, 3), got {faces.shape}")
    return vertices, faces


def overlay_mesh(image: np.ndarray, vertices_cam: np.ndarray, faces: np.ndarray, K: np.ndarray,
                 style: RenderStyle = RenderStyle()) -> np.ndarray:
    """Mesh with camera-frame vertices (V, 3) drawn over image (H, W, 3) BGR or (H, W) IR uint8
    through K (3, 3); returns a new (H, W, 3) uint8 image."""
    image = np.asarray(image)
    if image.dtype != np.uint8 or image.ndim not in (2, 3) or (image.ndim == 3 and image.shape[2] != 3):
        raise ValueError(f"image: expected (H, W, 3) or (H, W) uint8, got {image.shape} {image.dtype}")
    base = cv2.cvtColor(image, cv2.COLOR_GRAY2BGR) if image.ndim == 2 else image.copy()
    vertices_cam, faces = _check_mesh(vertices_cam, faces)
    layer = cv2.cvtColor(base, cv2.COLOR_BGR2BGRA)
    layer[..., 3] = 0
    _draw(layer, vertices_cam, project_pinhole(vertices_cam, K), faces, style, style.near_m)
    painted = layer[..., 3] > 0
    blended = cv2.addWeighted(layer[..., :3], style.alpha, base, 1.0 - style.alpha, 0.0)
    base[painted] = blended[painted]
    return base


def render_mesh(vertices: np.ndarray, faces: np.ndarray, size_px: int = 512, view: str = "front",
                style: RenderStyle = RenderStyle()) -> np.ndarray:
    """Body-frame mesh (V, 3) in an orthographic ``view`` fitted to a (size, size, 3) uint8 image."""
    if view not in VIEW_ROTATIONS:
        raise ValueError(f"view: expected one of {sorted(VIEW_ROTATIONS)}, got {view!r}")
    if size_px < 16:
        raise ValueError(f"size_px: expected >= 16, got {size_px}")
    vertices, faces = _check_mesh(vertices, faces)
    cam = vertices @ VIEW_ROTATIONS[view].T
    cam[:, 2] -= cam[:, 2].min() - 1.0  # in front of the camera (depth only orders faces)
    lo, hi = cam[:, :2].min(axis=0), cam[:, :2].max(axis=0)
    scale = size_px * (1.0 - 2 * style.margin) / max(float((hi - lo).max()), 1e-9)
    pixels = (cam[:, :2] - (lo + hi) / 2) * scale + (size_px - 1) / 2
    canvas = np.empty((size_px, size_px, 3), dtype=np.uint8)
    canvas[:] = style.background_bgr
    _draw(canvas, cam, pixels, faces, style, near_m=None)
    return canvas


def save_png(path: str | Path, image: np.ndarray) -> Path:
    """Write image (H, W, 3) BGR uint8 to a PNG; raise if OpenCV cannot."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), image):
        raise OSError(f"PNG: expected to write {path}, OpenCV refused (suffix {path.suffix!r})")
    return path
