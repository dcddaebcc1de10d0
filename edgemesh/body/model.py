"""The SMPL-layout body model: arrays validated on construction, and its loaders.

``BodyModel`` holds the arrays of SMPL's layout (24 joints, 207 pose-blend coefficients)
under the names of the SMPL files. ``load_body_model`` reads the bundled open model, an
``.npz`` with SMPL key names, or an official SMPL ``.pkl`` through a restricted unpickler.
"""

from __future__ import annotations

import hashlib
import importlib.resources
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from edgemesh.body.validation import (
    check_joint_names,
    check_parents,
    kinematic_levels,
    to_faces,
    to_float_array,
    to_posedirs,
    to_weights,
)
from edgemesh.errors import BodyModelError

NUM_JOINTS = 24
NUM_POSE_BASIS = 9 * (NUM_JOINTS - 1)  # 207: (R - I) of the 23 non-root joints
SMPL_PARENTS: tuple[int, ...] = (
    -1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19, 20, 21,
)
SMPL_JOINT_NAMES: tuple[str, ...] = (
    "pelvis", "left_hip", "right_hip", "spine1", "left_knee", "right_knee", "spine2",
    "left_ankle", "right_ankle", "spine3", "left_foot", "right_foot", "neck",
    "left_collar", "right_collar", "head", "left_shoulder", "right_shoulder",
    "left_elbow", "right_elbow", "left_wrist", "right_wrist", "left_hand", "right_hand",
)
BUNDLED_ASSET = "anny_smpl.npz"
IDENTITY_HEX_CHARS = 16  # 64 bits of sha256: enough to tell body models apart in manifests
_UINT32_ROOT = 2**32 - 1  # SMPL's kintree_table stores the root's parent as uint32 -1


@dataclass(frozen=True, eq=False)
class BodyModel:
    """SMPL-layout body model; arrays are converted, validated and made read-only.

    v_template (V, 3) f32, shapedirs (V, 3, L) f32, posedirs (V*3, 207) f32 or None
    (also accepted as (V, 3, 207)), J_regressor (24, V) f32, weights (V, 24) f32,
    parents (24,) int64 with parents[0] = -1 and parents[i] < i, faces (F, 3) int64.
    """

    v_template: np.ndarray
    shapedirs: np.ndarray
    posedirs: np.ndarray | None
    J_regressor: np.ndarray
    weights: np.ndarray
    parents: np.ndarray
    faces: np.ndarray
    name: str = "unnamed"
    source: str = ""
    licence: str = ""
    joint_names: tuple[str, ...] = SMPL_JOINT_NAMES
    bake_metrics_mm: Mapping[str, float] = field(default_factory=dict)
    # Derived on construction for the joints-only LBS path (no loop over vertices).
    J_template: np.ndarray = field(init=False, repr=False)  # (24, 3) = J_regressor @ v_template
    J_shapedirs: np.ndarray = field(init=False, repr=False)  # (24, 3, L)
    levels: tuple[np.ndarray, ...] = field(init=False, repr=False)  # joints by tree depth >= 1
    posedirs_active: bool = field(init=False, repr=False)  # False when posedirs is None or zero

    def __post_init__(self) -> None:
        v_template = to_float_array("v_template", self.v_template, "(V, 3)", 2)
        if v_template.shape[1] != 3 or v_template.shape[0] < 1:
            raise BodyModelError(f"v_template: expected (V, 3), got {v_template.shape}")
        num_v = v_template.shape[0]
        shapedirs = to_float_array("shapedirs", self.shapedirs, f"({num_v}, 3, L)", 3)
        if shapedirs.shape[:2] != (num_v, 3) or shapedirs.shape[2] < 1:
            raise BodyModelError(f"shapedirs: expected ({num_v}, 3, L >= 1), got {shapedirs.shape}")
        posedirs = to_posedirs(self.posedirs, num_v, NUM_POSE_BASIS)
        j_regressor = to_float_array("J_regressor", self.J_regressor, f"({NUM_JOINTS}, {num_v})", 2)
        if j_regressor.shape != (NUM_JOINTS, num_v):
            raise BodyModelError(f"J_regressor: expected ({NUM_JOINTS}, {num_v}), got {j_regressor.shape}")
        values = {
            "v_template": v_template,
            "shapedirs": shapedirs,
            "posedirs": posedirs,
            "J_regressor": j_regressor,
            "weights": to_weights(self.weights, num_v, NUM_JOINTS),
            "parents": check_parents(self.parents, NUM_JOINTS),
            "faces": to_faces(self.faces, num_v),
        }
        for key, value in values.items():
            if value is not None:
                value.setflags(write=False)
            object.__setattr__(self, key, value)
        object.__setattr__(self, "joint_names", check_joint_names(self.joint_names, NUM_JOINTS))
        for key in ("name", "source", "licence"):
            object.__setattr__(self, key, str(getattr(self, key)))
        object.__setattr__(self, "bake_metrics_mm", {str(k): float(v) for k, v in self.bake_metrics_mm.items()})
        self._derive()

    def _derive(self) -> None:
        j_template = self.J_regressor @ self.v_template  # (24, V) @ (V, 3) -> (24, 3)
        # J_shapedirs[j, k, l] = sum_v J_regressor[j, v] * shapedirs[v, k, l]
        j_shapedirs = np.einsum("jv,vkl->jkl", self.J_regressor, self.shapedirs)
        for key, value in (("J_template", j_template), ("J_shapedirs", j_shapedirs)):
            value = np.ascontiguousarray(value, dtype=np.float32)
            value.setflags(write=False)
            object.__setattr__(self, key, value)
        object.__setattr__(self, "levels", kinematic_levels(self.parents))
        active = self.posedirs is not None and bool(np.any(self.posedirs))
        object.__setattr__(self, "posedirs_active", active)

    @property
    def num_vertices(self) -> int:
        return int(self.v_template.shape[0])

    @property
    def num_faces(self) -> int:
        return int(self.faces.shape[0])

    @property
    def num_betas(self) -> int:
        return int(self.shapedirs.shape[2])

    @property
    def num_joints(self) -> int:
        return NUM_JOINTS

    @cached_property
    def identity(self) -> str:
        """Short sha256 of the arrays (not the names): checkpoints and manifests compare it."""
        digest = hashlib.sha256()
        for key in ("v_template", "shapedirs", "posedirs", "J_regressor", "weights", "parents", "faces"):
            value = getattr(self, key)
            digest.update(key.encode())
            if value is None:
                digest.update(b"none")
                continue
            digest.update(f"{value.dtype.str}{value.shape}".encode())
            digest.update(np.ascontiguousarray(value).tobytes())
        return digest.hexdigest()[:IDENTITY_HEX_CHARS]


def body_model_from_smpl_arrays(arrays: Mapping[str, Any], **meta: Any) -> BodyModel:
    """Build a BodyModel from a mapping with SMPL key names.

    Keys: v_template, shapedirs, J_regressor, weights, f, parents or kintree_table,
    optional posedirs; ``meta`` (name, source, licence, joint_names, bake_metrics_mm) is
    passed through.
    """
    required = ("v_template", "shapedirs", "J_regressor", "weights", "f")
    missing = [k for k in required if k not in arrays]
    if "parents" not in arrays and "kintree_table" not in arrays:
        missing.append("parents or kintree_table")
    if missing:
        raise BodyModelError(f"body model arrays: expected keys {list(required)} and parents or kintree_table, missing {missing}")
    if "parents" in arrays:
        parents = np.asarray(arrays["parents"]).astype(np.int64).copy()
    else:
        kintree = np.asarray(arrays["kintree_table"])
        if kintree.ndim != 2 or kintree.shape[0] != 2:
            raise BodyModelError(f"kintree_table: expected (2, {NUM_JOINTS}), got {kintree.shape}")
        parents = kintree[0].astype(np.int64).copy()
    if parents.size and parents[0] == _UINT32_ROOT:
        parents[0] = -1
    return BodyModel(
        v_template=arrays["v_template"],
        shapedirs=arrays["shapedirs"],
        posedirs=arrays.get("posedirs"),
        J_regressor=arrays["J_regressor"],
        weights=arrays["weights"],
        parents=parents,
        faces=arrays["f"],
        **meta,
    )


def _string(value: np.ndarray) -> str:
    return str(np.asarray(value).reshape(-1)[0]) if np.asarray(value).size else ""


def load_npz_body_model(path: Path) -> BodyModel:
    """Read an ``.npz`` with SMPL key names plus optional string/float metadata arrays."""
    try:
        with np.load(path, allow_pickle=False) as data:
            arrays = {key: data[key] for key in data.files}
    except ValueError as exc:  # object arrays need pickle: refused
        raise BodyModelError(f"{path}: expected plain numeric/string arrays, got {exc}") from exc
    meta: dict[str, Any] = {"name": path.stem, "source": str(path)}
    for key in ("name", "source", "licence"):
        if key in arrays:
            meta[key] = _string(arrays[key])
    if "joint_names" in arrays:
        meta["joint_names"] = tuple(str(n) for n in np.asarray(arrays["joint_names"]).reshape(-1))
    meta["bake_metrics_mm"] = {  # scalar bake error figures in millimetres, e.g. bake_joint_err_mean_mm
        k: float(v) for k, v in arrays.items() if k.startswith("bake_") and "_mm" in k and v.size == 1 and v.dtype.kind == "f"
    }
    return body_model_from_smpl_arrays(arrays, **meta)


def load_pkl_body_model(path: Path) -> BodyModel:
    """Read an official SMPL ``.pkl`` (chumpy arrays, sparse J_regressor) without running code."""
    from edgemesh.body.smpl_pickle import load_smpl_pickle

    arrays = load_smpl_pickle(path)
    meta = {
        "name": path.stem,
        "source": f"SMPL pickle {path}",
        "licence": "SMPL Model License (see https://smpl.is.tue.mpg.de); not redistributable",
    }
    return body_model_from_smpl_arrays(arrays, **meta)


def bundled_model_path() -> Path:
    """Where the bundled open body model lives inside the installed package."""
    return Path(str(importlib.resources.files("edgemesh.body").joinpath("assets", BUNDLED_ASSET)))


def load_body_model(path: str | Path | None = None) -> BodyModel:
    """Load a body model: None -> the bundled open model; else an ``.npz`` or SMPL ``.pkl``."""
    if path is None:
        resource = importlib.resources.files("edgemesh.body").joinpath("assets", BUNDLED_ASSET)
        if not resource.is_file():
            raise BodyModelError(
                f"bundled body model missing: expected {bundled_model_path()} "
                "(bake it with: python -m edgemesh_export.body.bake_anny --out edgemesh/body/assets/anny_smpl.npz; "
                "or pass a model path)"
            )
        with importlib.resources.as_file(resource) as real_path:
            return load_npz_body_model(Path(real_path))
    path = Path(path)
    if not path.is_file():
        raise BodyModelError(f"body model file: expected an existing .npz or .pkl file, got {path}")
    loaders = {".npz": load_npz_body_model, ".pkl": load_pkl_body_model}
    loader = loaders.get(path.suffix.lower())
    if loader is None:
        raise BodyModelError(f"body model file: expected suffix .npz or .pkl, got {path.suffix!r} ({path})")
    return loader(path)
