"""Body-model tools of the training side.

The open SMPL-layout bake from Anny: `bake_anny` builds `edgemesh/body/assets/anny_smpl.npz`
from `anny_rig` (Anny rig, T-pose, posing), `mesh_transfer` (decimation, barycentric
transfer), `shape_space` (PCA, joint regressor), `bake_check` (error against Anny) and
`asset_docs` (licence, credit, report). `lbs_torch` and `rotations_torch` are the torch twin
of the runtime's body maths. Nothing is imported here so that the package stays cheap.
"""
