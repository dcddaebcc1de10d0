"""SMPL-layout body model for the runtime: arrays and loaders, numpy LBS, rotations, drawing.

    from edgemesh.body import load_body_model, lbs
    model = load_body_model()            # bundled open model (assets/anny_smpl.npz)
    out = lbs(model, betas, pose)        # out.joints (B, 24, 3)
"""

from edgemesh.body.lbs import BodyOutput, lbs
from edgemesh.body.model import BodyModel, load_body_model

__all__ = ["BodyModel", "BodyOutput", "lbs", "load_body_model"]
