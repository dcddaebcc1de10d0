"""Decimation and barycentric transfer of per-vertex arrays onto the decimated mesh.

The decimated vertices are projected onto the source surface, so that every one of them is
a barycentric combination of one source triangle's corners: the (V', V) sparse matrix
`transfer` carries any per-vertex array (rest meshes, posed meshes, skinning weights) over.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse
import trimesh
from scipy.spatial import cKDTree

# Source vertices nearest to a point whose incident triangles are searched for the closest
# surface point: more is slower, too few can miss the right triangle on thin parts.
CLOSEST_POINT_NEIGHBOURS = 16


@dataclass(frozen=True)
class Correspondence:
    """Each target point as a barycentric point of a source triangle."""

    face_index: np.ndarray  # (V',) int: source triangle of each point
    barycentric: np.ndarray  # (V', 3) float: weights of that triangle's corners, sum 1
    distance_m: np.ndarray  # (V',) float: how far the point was from the source surface

    def transfer(self, source_faces: np.ndarray, n_source: int) -> scipy.sparse.csr_matrix:
        """The (V', V) matrix mapping source per-vertex arrays to the target points."""
        rows = np.repeat(np.arange(len(self.face_index)), 3)
        cols = source_faces[self.face_index].ravel()
        shape = (len(self.face_index), n_source)
        return scipy.sparse.csr_matrix((self.barycentric.ravel(), (rows, cols)), shape=shape)


def closed_mesh_face_count(vertices: np.ndarray, faces: np.ndarray, target_vertices: int) -> int:
    """Triangles of a closed mesh with the source's Euler characteristic and target_vertices
    vertices: for closed triangle meshes E = 3F/2, so chi = V - F/2 and F' = 2 (V' - chi)."""
    chi = len(vertices) - len(faces) / 2
    return int(round(2 * (target_vertices - chi)))


def decimate(vertices: np.ndarray, faces: np.ndarray,
             target_vertices: int) -> tuple[np.ndarray, np.ndarray]:
    """Quadric decimation (fast-simplification) of a closed mesh (V, 3), (F, 3) to about
    target_vertices vertices. Returns vertices (V', 3) float64 and faces (F', 3) int64."""
    import fast_simplification

    if target_vertices >= len(vertices):
        raise ValueError(f"target_vertices: expected < {len(vertices)}, got {target_vertices}")
    count = closed_mesh_face_count(vertices, faces, target_vertices)
    v, f = fast_simplification.simplify(np.asarray(vertices, np.float64),
                                        np.asarray(faces, np.int32), target_count=count)
    return np.asarray(v, np.float64), np.asarray(f, np.int64)


def closest_surface_points(vertices: np.ndarray, faces: np.ndarray,
                           points: np.ndarray) -> Correspondence:
    """Closest point of the mesh (V, 3), (F, 3) to each point (P, 3), as a Correspondence.

    trimesh's own closest_point needs the rtree package; candidate triangles come instead
    from a k-d tree over the vertices (the triangles around the nearest vertices), which is
    exact for points near the surface, as decimated vertices are.
    """
    mesh = trimesh.Trimesh(vertices, faces, process=False)
    _, near = cKDTree(vertices).query(points, k=CLOSEST_POINT_NEIGHBOURS)
    cand = mesh.vertex_faces[near].reshape(len(points), -1)  # (P, k * max valence), -1 pads
    valid = cand >= 0
    cand_safe = np.where(valid, cand, 0)
    pts = np.broadcast_to(points[:, None, :], cand.shape + (3,)).reshape(-1, 3)
    tris = mesh.triangles[cand_safe.ravel()]
    closest = trimesh.triangles.closest_point(tris, pts).reshape(cand.shape + (3,))
    dist = np.linalg.norm(closest - points[:, None, :], axis=-1)
    best = np.argmin(np.where(valid, dist, np.inf), axis=1)
    rows = np.arange(len(points))
    face_index = cand_safe[rows, best]
    bary = trimesh.triangles.points_to_barycentric(mesh.triangles[face_index],
                                                   closest[rows, best])
    bary = np.clip(bary, 0.0, None)  # round-off can give -1e-16 at edges
    bary /= bary.sum(axis=1, keepdims=True)
    return Correspondence(face_index=face_index.astype(np.int64), barycentric=bary,
                          distance_m=dist[rows, best])
