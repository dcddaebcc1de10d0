"""A small anchor-free multimodal person detector (CenterNet-style) trained on the synthetic world.

Modules: ``config`` (model and training configs), ``network`` (per-modality stems, fusion,
backbone, heads, in-graph decoding), ``targets`` and ``losses`` (heatmap training), ``data``
(full-frame shards from the world), ``dataset`` (torch side, modality dropout), ``train``,
``export`` (ONNX FP32/INT8 + manifest), ``evaluate`` (AP50, recall, baselines), ``report``.
The runtime half (input grid, preprocessing, postprocess) is ``edgemesh.detect.learned``.
"""
