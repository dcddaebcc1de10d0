"""LiDAR-guided SMPL refinement, thesis Algorithm 1 (eqs. 3.3-3.7), batched across people.

    V_trans = s * (SMPL(theta, beta) - c_mesh) + c_lidar + delta          (eq. 3.7)
    L = chamfer(V_trans, P) + l_shape |beta|^2 + l_pose |theta_body|^2     (eqs. 3.3-3.5)

``s`` is eq. 3.6's robust scale, computed once from the initial mesh and the points (and
clamped, see ``RefineConfig``); ``c_mesh`` is the initial mesh's box centre and ``c_lidar``
the points' box centre. The points are given in the camera frame, so eq. 3.7's rotation
``phi`` (camera to LiDAR) is the identity here: the caller moved the points instead of the
mesh. Two choices go beyond the thesis and are switchable: ``delta`` (a translation offset,
starting ``init_depth_offset_m`` behind c_lidar along the viewing ray) is optimised, because
a scanner sees only the near side and the points' centre lies in front of the body's; and
the mesh-to-points half of the chamfer uses only camera-facing vertices, because the back
of the body has no returns to match and would be pulled onto the front surface.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from edgemesh.body import load_body_model
from edgemesh.body.model import NUM_JOINTS, BodyModel
from edgemesh.body.rotations import matrix_to_axis_angle
from edgemesh.errors import InputError
from edgemesh_export.body.lbs_torch import TorchBodyModel
from edgemesh_export.body.rotations_torch import axis_angle_to_matrix
from edgemesh_export.label.chamfer import chamfer, extents, front_facing, pad_points, robust_scale


@dataclass(frozen=True)
class RefineConfig:
    steps: int = 150  # Adam iterations (T): more fit tighter and cost linearly
    lr_pose: float = 0.01  # Adam step on axis-angle (rad): higher moves faster, can jump to a wrong limb fit
    lr_shape: float = 0.02  # Adam step on betas
    lr_transl: float = 0.005  # Adam step on the translation offset delta (m)
    lambda_shape: float = 1e-5  # eq. 3.5 weight on |beta|^2 (chamfer is in m^2): higher keeps the mean shape
    lambda_pose: float = 1e-5  # eq. 3.5 weight on |theta_body|^2: higher pulls unseen limbs towards the T-pose
    scale_eps: float = 1e-6  # eq. 3.6 epsilon (m)
    min_scale: float = 0.95  # eq. 3.6 clamp: a one-sided scan of a lying body reads 0.85 (its MPJPE 97 -> 121 mm, 56 at s = 1)
    max_scale: float = 1.05  # eq. 3.6 clamp, upper: wider lets a clipped or cluttered scan resize the body
    init_depth_offset_m: float = 0.1  # delta's start: the body centre lies this far behind the returns' centre
    optimise_translation: bool = True  # False: delta stays at its start (the thesis optimises theta, beta only)
    visible_vertices_only: bool = True  # False: the thesis's chamfer over all vertices
    max_points: int = 1500  # per person, a seeded subsample above this (cost is V x M per step)
    device: str = "auto"  # "auto": CUDA when present, else CPU


@dataclass(frozen=True)
class RefineResult:
    """B people, camera frame. ``rotmat`` (B,24,3,3), ``betas`` (B,10), ``transl`` (B,3) body-model
    translation of the unit-scale body whose pelvis sits where the fitted (scaled) one does,
    ``scale`` (B,) eq. 3.6, ``joints`` (B,24,3) and ``vertices`` (B,V,3) of that body,
    ``init_vertices`` (B,V,3) the start placed by eq. 3.7, ``chamfer_history`` (T+1, B) m^2."""

    rotmat: np.ndarray
    betas: np.ndarray
    transl: np.ndarray
    scale: np.ndarray
    joints: np.ndarray
    vertices: np.ndarray
    init_vertices: np.ndarray
    chamfer_history: np.ndarray


def pick_device(name: str) -> torch.device:
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    return torch.device(name)


def _check(init_rotmat: np.ndarray, init_betas: np.ndarray, points: list[np.ndarray]) -> None:
    b = len(points)
    if init_rotmat.shape != (b, NUM_JOINTS, 3, 3):
        raise InputError(f"init_rotmat: expected ({b}, {NUM_JOINTS}, 3, 3) for {b} point sets, got {init_rotmat.shape}")
    if init_betas.ndim != 2 or init_betas.shape[0] != b:
        raise InputError(f"init_betas: expected ({b}, n), got {init_betas.shape}")


def _subsample(points: list[np.ndarray], max_points: int, seed: int) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    return [p if len(p) <= max_points else p[np.sort(rng.choice(len(p), max_points, replace=False))] for p in points]


class _Fit(torch.nn.Module):
    """The optimised variables and eq. 3.7's transform."""

    def __init__(self, body: TorchBodyModel, pose_aa: torch.Tensor, betas: torch.Tensor, points: torch.Tensor,
                 mask: torch.Tensor, config: RefineConfig) -> None:
        super().__init__()
        self.body = body
        self.pose = torch.nn.Parameter(pose_aa.clone())
        self.betas = torch.nn.Parameter(betas.clone())
        with torch.no_grad():
            verts = body(self.betas, self.pose, return_vertices=True).vertices
            self.c_mesh, mesh_size = extents(verts, torch.ones(verts.shape[:2], dtype=torch.bool, device=verts.device))
            self.c_lidar, lidar_size = extents(points, mask)
            self.scale = robust_scale(lidar_size, mesh_size, config.scale_eps).clamp(config.min_scale, config.max_scale)
            ray = self.c_lidar / self.c_lidar.norm(dim=1, keepdim=True).clamp(min=1e-6)
        self.delta = torch.nn.Parameter(config.init_depth_offset_m * ray, requires_grad=config.optimise_translation)

    def transform(self, x: torch.Tensor) -> torch.Tensor:
        """Body-frame points (B, K, 3) -> camera frame by eq. 3.7."""
        return self.scale[:, None, None] * (x - self.c_mesh[:, None]) + (self.c_lidar + self.delta)[:, None]

    def forward(self):
        out = self.body(self.betas, self.pose, return_vertices=True)
        return self.transform(out.vertices), out


def refine(init_rotmat: np.ndarray, init_betas: np.ndarray, points: list[np.ndarray], model: BodyModel | None = None,
           config: RefineConfig = RefineConfig(), seed: int = 0) -> RefineResult:
    """Algorithm 1 for B people at once. init_rotmat (B,24,3,3) and init_betas (B,10) with the global
    orientation in the camera frame; points: B arrays (N_i, 3) of each person's filtered returns in
    the camera frame (``lidar_filter.person_points``)."""
    init_rotmat = np.asarray(init_rotmat, np.float32)
    init_betas = np.asarray(init_betas, np.float32)
    _check(init_rotmat, init_betas, points)
    device = pick_device(config.device)
    body = TorchBodyModel(model if model is not None else load_body_model()).to(device)
    pts, mask = pad_points(_subsample([np.asarray(p, np.float64) for p in points], config.max_points, seed), device)
    pose0 = torch.from_numpy(matrix_to_axis_angle(init_rotmat).astype(np.float32)).to(device)
    fit = _Fit(body, pose0, torch.from_numpy(init_betas).to(device), pts, mask, config)
    optimiser = torch.optim.Adam([
        {"params": [fit.pose], "lr": config.lr_pose},
        {"params": [fit.betas], "lr": config.lr_shape},
        {"params": [fit.delta], "lr": config.lr_transl},
    ])
    history = []
    init_vertices = None
    for step in range(config.steps + 1):
        vertices, _ = fit()
        if init_vertices is None:
            init_vertices = vertices.detach()
        visible = front_facing(vertices, body.faces) if config.visible_vertices_only else \
            torch.ones(vertices.shape[:2], dtype=torch.bool, device=device)
        loss_chamfer = chamfer(vertices, visible, pts, mask)  # (B,)
        history.append(loss_chamfer.detach().cpu().numpy())
        if step == config.steps:
            break
        prior = config.lambda_shape * (fit.betas ** 2).sum(1) + config.lambda_pose * (fit.pose[:, 1:] ** 2).sum((1, 2))
        optimiser.zero_grad()
        (loss_chamfer + prior).sum().backward()  # people are independent: Adam is element-wise
        optimiser.step()
    return _result(fit, init_vertices, np.stack(history))


def _result(fit: _Fit, init_vertices: torch.Tensor, history: np.ndarray) -> RefineResult:
    with torch.no_grad():
        out = fit.body(fit.betas, fit.pose, return_vertices=True)
        pelvis = out.joints[:, :1]  # (B, 1, 3)
        transl = (fit.transform(pelvis) - pelvis)[:, 0]  # the unit-scale body's pelvis where the fitted one is
        rotmat = axis_angle_to_matrix(fit.pose)

    def host(t: torch.Tensor) -> np.ndarray:
        return t.detach().cpu().numpy().astype(np.float32)

    return RefineResult(
        rotmat=host(rotmat), betas=host(fit.betas), transl=host(transl), scale=host(fit.scale),
        joints=host(out.joints + transl[:, None]), vertices=host(out.vertices + transl[:, None]),
        init_vertices=host(init_vertices), chamfer_history=history.astype(np.float32),
    )
