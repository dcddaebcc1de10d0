"""Person detectors per modality, one ``Detections`` type, and cross-modality association.

``types`` (Detections, NMS, IoU), ``camera`` (views and projections), ``lidar_cluster``
(with ``lidar_segment``: ground, voxels, clusters), ``ir_warm``, ``onnx_detector``,
``hog`` (OpenCV 4.x only), ``associate``.
"""
