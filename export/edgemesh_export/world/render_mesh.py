"""A lighter render topology of the body model for the training-sample renders.

Embree itself builds a scene fast, but embreex copies every vertex and index into Embree
through Python-level indexing (about 1 microsecond per triangle: 20-30 ms per full body, more
than rendering that body's crop). The samples therefore cast rays against a decimated body
(fast-simplification, quadric error) whose vertices are snapped onto original vertices, so a
posed render mesh is just ``posed_vertices[vertex_index]``: no interpolation, no drift.
Ground truth (pose, joints, vertices) stays on the full model; ``surface_error_mm`` measures
how far the render surface sits from the full one (rest pose), written to the samples' meta.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import fast_simplification
import numpy as np
import trimesh
from scipy.spatial import cKDTree

from edgemesh.body.model import BodyModel


@dataclass(frozen=True)
class RenderTopology:
    vertex_index: np.ndarray  # (Vd,) indices into the model's vertices
    faces: np.ndarray  # (Fd, 3) int32 indices into vertex_index
    surface_error_mm: dict  # mean and max distance of the full rest surface to this one

    @property
    def faces_in_model(self) -> np.ndarray:
        """(Fd, 3) the same faces indexed into the full model's vertices."""
        return self.vertex_index[self.faces]


@lru_cache(maxsize=4)
def render_topology(model: BodyModel, target_faces: int) -> RenderTopology:
    """Decimate the rest template to about ``target_faces`` faces, snapped to model vertices."""
    points, faces = fast_simplification.simplify(
        np.array(model.v_template, np.float64), np.array(model.faces, np.int64), target_count=int(target_faces)
    )
    _, nearest = cKDTree(model.v_template).query(points)
    snapped = nearest[faces]  # (Fd, 3) into the model's vertices
    keep = (snapped[:, 0] != snapped[:, 1]) & (snapped[:, 1] != snapped[:, 2]) & (snapped[:, 0] != snapped[:, 2])
    snapped = snapped[keep]
    vertex_index, local = np.unique(snapped, return_inverse=True)
    local_faces = local.reshape(-1, 3).astype(np.int32)
    coarse = trimesh.Trimesh(model.v_template[vertex_index], local_faces, process=False)
    _, distance, _ = trimesh.proximity.closest_point(coarse, np.asarray(model.v_template[::7], np.float64))
    error = {"mean": round(float(distance.mean() * 1e3), 2), "max": round(float(distance.max() * 1e3), 2)}
    return RenderTopology(vertex_index.astype(np.int64), local_faces, error)
