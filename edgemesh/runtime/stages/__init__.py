"""The frame loop's stages, each a small class or function testable on its own.

``depth`` (2: LiDAR into each camera), ``detection`` (3: detectors, association; the ONNX
ones in ``onnx_detectors``),
``crops`` (4: person crops and normalisation from the manifest), ``mesh`` (5: one graph per
modality subset, batched), ``decode`` (6: SMPL joints/vertices and the camera translation),
``alertness`` (8: Algorithm 2 per track). Input checks (1) are ``edgemesh.runtime.inputs``,
tracking (7) is ``edgemesh.track``; ``edgemesh.runtime.pipeline`` composes them.
"""
