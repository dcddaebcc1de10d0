format: edgemesh-manifest/1
crop: {}
normalisation:
  rgb_mean:
  - 0.485
  - 0.456
  - 0.406
  rgb_std:
  - 0.229
  - 0.224
  - 0.225
  ir_mean: 0.5
  ir_std: 0.25
  lidar_depth_scale_m: 2.0
  lidar_clip: 1.0
  lidar_fill_px: 0
body_model: {}
opset: 17
source_checkpoint:
  file: runs/detector_zoom/ckpt.pt
  sha256: 9d104183364d3c01fc0201ed97e8567c1415dda27264389a32577d52db617c32
weights:
  files:
  - file: weights.bin
    sha256: 3007f0ea5edc88ea769d4c696d1e3f5ee93884483811fab01a941e2ea5925354
    bytes: 709184
detector:
  input_spec:
    input_hw:
    - 240
    - 320
    lidar_log_ref_m: 8.0
    lidar_log_scale: 2.0794415416798357
    ir_plane_depth_m: 6.0
    ir_fill: 128
    rgb_pad: 0
  output_stride: 4
  top_k: 32
  max_log_size: 5.0
  outputs:
    boxes: (1, K, 4) x1 y1 x2 y2 grid px
    scores: (1, K) sigmoid peak, best first
    head_maps: '(1, 5, h, w) raw head: heatmap logit, log w and log h in cells, centre
      offset x, y in cells (for box voting, edgemesh.detect.box_vote)'
model:
  config:
    input_hw:
    - 240
    - 320
    stem_channels:
    - 16
    - 24
    stage_channels:
    - 32
    - 48
    - 64
    stage_blocks:
    - 1
    - 1
    - 1
    neck_channels: 32
    head_channels: 32
    refine_blocks: 0
    output_stride: 4
    top_k: 32
    prior_prob: 0.01
    max_log_size: 5.0
  seed: 5
  train_command: edgemesh detector train runs/s20/detector_zoom.yaml --out runs/detector_zoom
  data:
    dir: data/zoom_windows
    counts:
      train: 0
      val: 450
      test: 0
    seed: 6
check_inputs:
  data: data/zoom_windows
  split: val
  frames: 64
created_by:
  tool: edgemesh detector export
  command: edgemesh detector export runs/detector_zoom/ckpt.pt --out runs/zoom_model
    --calibration data/zoom_windows --calibration-split val --calibration-frames 64
  torch: 2.13.0+cpu
  onnx: 1.24.0
  onnxruntime: 1.32.0
  onnxslim: 0.1.98
graphs:
- name: detector-rgb-fp32
  task: detector
  subset: rgb
  precision: fp32
  file: detector_rgb_fp32.onnx
  inputs:
  - name: rgb
    shape:
    - 1
    - 3
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: c6671c1cd3492ca38906e073155ba7022bbd180c7a4db229019abe7d3eae1c43
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 6.103515625e-05
    max_abs_scores: 2.1606683731079102e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 5.104
    batch_1_min: 2.253
    threads: 2
    cpu: AMD EPYC
- name: detector-rgb-int8
  task: detector
  subset: rgb
  precision: int8
  file: detector_rgb_int8.onnx
  inputs:
  - name: rgb
    shape:
    - 1
    - 3
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 27e074d0910f4e1f817f577f2c3b601096a3a9a9e8e22b2694e7f4d93330d93b
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 26
    recall_of_fp32: 0.8461538461538461
    mean_iou: 0.8447159217803784
    max_score_gap: 0.08777227997779846
    extra_int8_boxes: 4
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 7.201
    batch_1_min: 3.023
    threads: 2
    cpu: AMD EPYC
- name: detector-lidar-fp32
  task: detector
  subset: lidar
  precision: fp32
  file: detector_lidar_fp32.onnx
  inputs:
  - name: lidar
    shape:
    - 1
    - 2
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 7c4878816deb6a9b97987317c37b1148ea5f4d4068e24ec8adffe7b17b2edf59
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.000213623046875
    max_abs_scores: 5.364418029785156e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 6.825
    batch_1_min: 2.301
    threads: 2
    cpu: AMD EPYC
- name: detector-lidar-int8
  task: detector
  subset: lidar
  precision: int8
  file: detector_lidar_int8.onnx
  inputs:
  - name: lidar
    shape:
    - 1
    - 2
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: cf4c3cd147ffd74918d5e360eacc2efdcdc4c6a4367d477a73eb15c6233b6387
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 28
    recall_of_fp32: 1.0
    mean_iou: 0.8463703740197234
    max_score_gap: 0.11030709743499756
    extra_int8_boxes: 6
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 8.953
    batch_1_min: 2.965
    threads: 2
    cpu: AMD EPYC
- name: detector-ir-fp32
  task: detector
  subset: ir
  precision: fp32
  file: detector_ir_fp32.onnx
  inputs:
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: c7db68bcbff111afd7dcfbfe2e54922273a52fbe0cb8ddb522ffacf02f129e52
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 8.7738037109375e-05
    max_abs_scores: 2.5331974029541016e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 7.575
    batch_1_min: 2.669
    threads: 2
    cpu: AMD EPYC
- name: detector-ir-int8
  task: detector
  subset: ir
  precision: int8
  file: detector_ir_int8.onnx
  inputs:
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: d7559c5d6cb59a14fa258368c05ca9bb926cc58ca381b0d05a89bfa4838a08b9
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 25
    recall_of_fp32: 0.92
    mean_iou: 0.8686076184370408
    max_score_gap: 0.06996601819992065
    extra_int8_boxes: 7
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 8.97
    batch_1_min: 5.796
    threads: 2
    cpu: AMD EPYC
- name: detector-rgb+lidar-fp32
  task: detector
  subset: rgb+lidar
  precision: fp32
  file: detector_rgb+lidar_fp32.onnx
  inputs:
  - name: rgb
    shape:
    - 1
    - 3
    - 240
    - 320
    dtype: float32
  - name: lidar
    shape:
    - 1
    - 2
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 913d4455dc704082d208f8cff6f9ee5ad797073e9c534a8086c5c4380da21d62
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001373291015625
    max_abs_scores: 4.470348358154297e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 8.806
    batch_1_min: 3.155
    threads: 2
    cpu: AMD EPYC
- name: detector-rgb+lidar-int8
  task: detector
  subset: rgb+lidar
  precision: int8
  file: detector_rgb+lidar_int8.onnx
  inputs:
  - name: rgb
    shape:
    - 1
    - 3
    - 240
    - 320
    dtype: float32
  - name: lidar
    shape:
    - 1
    - 2
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 262e089a948854559ae4a47960f294ae3d2fc39fc33e872ed8cf93792c6ff406
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 28
    recall_of_fp32: 1.0
    mean_iou: 0.8730637985764326
    max_score_gap: 0.08232539892196655
    extra_int8_boxes: 2
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 11.059
    batch_1_min: 5.286
    threads: 2
    cpu: AMD EPYC
- name: detector-rgb+ir-fp32
  task: detector
  subset: rgb+ir
  precision: fp32
  file: detector_rgb+ir_fp32.onnx
  inputs:
  - name: rgb
    shape:
    - 1
    - 3
    - 240
    - 320
    dtype: float32
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 465fb31023bd89431fd9112d64527cd78dc37dd792c8ae9722a23ef433979c7d
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 7.62939453125e-05
    max_abs_scores: 2.086162567138672e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 10.236
    batch_1_min: 4.981
    threads: 2
    cpu: AMD EPYC
- name: detector-rgb+ir-int8
  task: detector
  subset: rgb+ir
  precision: int8
  file: detector_rgb+ir_int8.onnx
  inputs:
  - name: rgb
    shape:
    - 1
    - 3
    - 240
    - 320
    dtype: float32
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 79e28a416293f2cf64a43ec4f3497fbb1a9ae334d7c1aed3bffe1004f42c5ee5
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 26
    recall_of_fp32: 0.9230769230769231
    mean_iou: 0.8552504935502278
    max_score_gap: 0.12249892950057983
    extra_int8_boxes: 4
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 15.265
    batch_1_min: 8.519
    threads: 2
    cpu: AMD EPYC
- name: detector-lidar+ir-fp32
  task: detector
  subset: lidar+ir
  precision: fp32
  file: detector_lidar+ir_fp32.onnx
  inputs:
  - name: lidar
    shape:
    - 1
    - 2
    - 240
    - 320
    dtype: float32
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 3e5b5624a81f79796ae9f04fc6a53092b5a69e50ac37eebbb5d9c4af3948b5b1
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.000152587890625
    max_abs_scores: 2.980232238769531e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 7.861
    batch_1_min: 3.612
    threads: 2
    cpu: AMD EPYC
- name: detector-lidar+ir-int8
  task: detector
  subset: lidar+ir
  precision: int8
  file: detector_lidar+ir_int8.onnx
  inputs:
  - name: lidar
    shape:
    - 1
    - 2
    - 240
    - 320
    dtype: float32
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 44e0a09df2276f81fbb14fe24b16867583a4531a61c3f3a20f8ae700f4715eae
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 26
    recall_of_fp32: 0.9615384615384616
    mean_iou: 0.8983071415140532
    max_score_gap: 0.08675336837768555
    extra_int8_boxes: 4
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 10.612
    batch_1_min: 6.179
    threads: 2
    cpu: AMD EPYC
- name: detector-rgb+lidar+ir-fp32
  task: detector
  subset: rgb+lidar+ir
  precision: fp32
  file: detector_rgb+lidar+ir_fp32.onnx
  inputs:
  - name: rgb
    shape:
    - 1
    - 3
    - 240
    - 320
    dtype: float32
  - name: lidar
    shape:
    - 1
    - 2
    - 240
    - 320
    dtype: float32
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 626ae5165868c3ba8f738f2f2f4adcebea5c2786b13019595e055bd7a2844da0
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001373291015625
    max_abs_scores: 2.980232238769531e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 9.899
    batch_1_min: 5.993
    threads: 2
    cpu: AMD EPYC
- name: detector-rgb+lidar+ir-int8
  task: detector
  subset: rgb+lidar+ir
  precision: int8
  file: detector_rgb+lidar+ir_int8.onnx
  inputs:
  - name: rgb
    shape:
    - 1
    - 3
    - 240
    - 320
    dtype: float32
  - name: lidar
    shape:
    - 1
    - 2
    - 240
    - 320
    dtype: float32
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 320
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 1cd30c45479d25702e3ebf4e2cb91d4ca0b89fe403656aee446d7a3bb698c6cc
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 27
    recall_of_fp32: 1.0
    mean_iou: 0.8931985048598617
    max_score_gap: 0.06332355737686157
    extra_int8_boxes: 1
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 18.622
    batch_1_min: 8.903
    threads: 2
    cpu: AMD EPYC
