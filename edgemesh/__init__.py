"""edgemesh: edge runtime for multimodal human mesh recovery (RGB, LiDAR, infrared).

The runtime package depends only on numpy, onnxruntime, opencv-python-headless and pyyaml;
it never imports torch. The training side lives in ``edgemesh_export``. ``edgemesh.EdgeMesh``
(the embeddable API, ``edgemesh.api``) is imported on first use, so ``import edgemesh`` stays light.
"""

from __future__ import annotations

from typing import Any

__version__ = "0.1.0"
__all__ = ["EdgeMesh", "__version__"]


def __getattr__(name: str) -> Any:
    if name == "EdgeMesh":
        from edgemesh.api import EdgeMesh

        return EdgeMesh
    raise AttributeError(f"module 'edgemesh' has no attribute {name!r}")
