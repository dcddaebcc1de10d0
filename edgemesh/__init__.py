"""edgemesh: edge runtime for multimodal human mesh recovery (RGB, LiDAR, infrared).

The runtime package depends only on numpy, onnxruntime, opencv-python-headless and pyyaml;
it never imports torch. The training side lives in ``edgemesh_export``.
"""

__version__ = "0.1.0"
