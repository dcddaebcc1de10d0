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
body_model: {}
opset: 17
source_checkpoint:
  file: runs/detector_8k/ckpt.pt
  sha256: 422a07780f32cae0fb2e28783cfcf322b7f23cba5e5582f3f66b101febad8f9d
weights:
  file: weights.bin
  sha256: 3bb23863a72c97daf5a83e46f116d31fea99acde7490abfef89d2960dde0246e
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
  outputs:
    boxes: (1, K, 4) x1 y1 x2 y2 grid px
    scores: (1, K) sigmoid peak, best first
    head_maps: '(1, 5, h, w) raw head: heatmap logit, log w and log h in cells, centre
      offset x, y in cells (for box voting, edgemesh.detect.box_vote)'
  max_log_size: 5.0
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
    output_stride: 4
    top_k: 32
    prior_prob: 0.01
    max_log_size: 5.0
  seed: 1
  train_command: edgemesh detector train export/configs/detector_8k.yaml --out runs/detector_8k
  data:
    dir: data/detector_full
    counts:
      train: 6960
      val: 240
      test: 800
    seed: 0
check_inputs:
  data: data/detector_full
  split: val
  frames: 64
created_by:
  tool: edgemesh detector export
  command: edgemesh detector export runs/detector_8k/ckpt.pt --out /tmp/det8k_export
    --calibration data/detector_full --calibration-split val --calibration-frames
    64
  torch: 2.13.0+cpu
  onnx: 1.23.2
  onnxruntime: 1.32.0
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
  sha256: af5aa7e958a1e56d8502dd49a8deebee949d4b67cd7f70d919d1d56e20b96541
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 6.866455078125e-05
    max_abs_scores: 3.5762786865234375e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 5.966
    batch_1_min: 1.635
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: d12da83bf327a3db5bdf950a7a3e2c98caf47d2c2e4f0e1456b37b4fe3734a75
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 76
    recall_of_fp32: 1.0
    mean_iou: 0.9500627247720989
    max_score_gap: 0.038410961627960205
    extra_int8_boxes: 2
  quantisation:
    op_types:
    - Conv
    excluded:
    - /model/head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 10.163
    batch_1_min: 2.238
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: 7c4536620be2195522f728f0ead4143a006a5e0d903346ab24ae319a67dddc6d
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 4.172325134277344e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 6.345
    batch_1_min: 2.169
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: bb47932adfaed74b1885fa1766cdb32d3019dfc9e9452b270b358ae6cac50d86
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 77
    recall_of_fp32: 1.0
    mean_iou: 0.9506930545382934
    max_score_gap: 0.03197968006134033
    extra_int8_boxes: 1
  quantisation:
    op_types:
    - Conv
    excluded:
    - /model/head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 6.78
    batch_1_min: 2.153
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: e666753178e8eb34824bf727cdd1b9a57cd2deabc0b8834862d215209cea4416
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 7.62939453125e-05
    max_abs_scores: 3.8743019104003906e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 6.349
    batch_1_min: 1.404
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: f14c8a2e8a4a93475d0871f361119da2166062ccfb716740a1bf808b829b2dcf
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 70
    recall_of_fp32: 0.9285714285714286
    mean_iou: 0.9444576464374299
    max_score_gap: 0.06745970249176025
    extra_int8_boxes: 1
  quantisation:
    op_types:
    - Conv
    excluded:
    - /model/head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 6.894
    batch_1_min: 1.963
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: 7c2a9cb432f2c9d112edb15068e247e303fc0907d68dbf6df4eeed9c54853f2b
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 6.103515625e-05
    max_abs_scores: 3.5762786865234375e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 10.318
    batch_1_min: 7.354
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: c506a0fdd3a5622103e97fe9ec4fed0d7a0c0872252921dbca614885085c5882
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 73
    recall_of_fp32: 0.9726027397260274
    mean_iou: 0.9592963847351341
    max_score_gap: 0.024219751358032227
    extra_int8_boxes: 2
  quantisation:
    op_types:
    - Conv
    excluded:
    - /model/head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 14.112
    batch_1_min: 8.761
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: 4e86bb7aa82e1afa9d04d9164af7aaab121738ec8de850b453a2e174b86c9516
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 4.57763671875e-05
    max_abs_scores: 2.980232238769531e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 11.606
    batch_1_min: 7.537
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: eefa06b3ed0ade234c1b83a828bbadc2fb4ab06fccc801891f811a23ffc1741d
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 75
    recall_of_fp32: 0.9733333333333334
    mean_iou: 0.9462580651014498
    max_score_gap: 0.04052707552909851
    extra_int8_boxes: 0
  quantisation:
    op_types:
    - Conv
    excluded:
    - /model/head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 12.928
    batch_1_min: 7.715
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: b4fa092a32f9de47a98f5cdf14d32f4b6e93017c6769dad16e82d37abfbc25c5
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 6.103515625e-05
    max_abs_scores: 2.980232238769531e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 11.799
    batch_1_min: 3.313
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: 0c48a81c02c944ed8d4cbee43d1def9d9b7bf156c3c7096d09ecc923843a319e
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 73
    recall_of_fp32: 0.9863013698630136
    mean_iou: 0.9573144701562204
    max_score_gap: 0.04140359163284302
    extra_int8_boxes: 0
  quantisation:
    op_types:
    - Conv
    excluded:
    - /model/head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 12.529
    batch_1_min: 8.519
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: d22de4f6e45e90592bcd3cebe2c68e23e5b15d183cbeaf4ce479fafa4b778c4c
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 6.103515625e-05
    max_abs_scores: 2.980232238769531e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 12.086
    batch_1_min: 2.708
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: 37b87feceb1922db16b90abc1fb8770e0f0fa454428539bc6f4f3b1a59e052b7
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 77
    recall_of_fp32: 0.961038961038961
    mean_iou: 0.9469728973233439
    max_score_gap: 0.04039984941482544
    extra_int8_boxes: 0
  quantisation:
    op_types:
    - Conv
    excluded:
    - /model/head/head.5/Conv
    weights: s8_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 14.914
    batch_1_min: 9.529
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
upgrades:
- head_maps output added by edgemesh_export.detector.add_head_maps (weights and decode
  unchanged)
