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
  file: runs/detector_3k/ckpt.pt
  sha256: 129a7946e0f198c6bd2c5409c319bd5d1ddfca03d77444b6b24454d61ef764ab
weights:
  file: weights.bin
  sha256: d325970c91788a971e8ff40bd552c6a318e35f6e9305696dd9c5188cd55cad96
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
  seed: 0
  train_command: edgemesh detector train export/configs/detector_3k.yaml --out runs/detector_3k
  data:
    dir: data/detector
    counts:
      train: 2610
      val: 90
      test: 300
    seed: 0
check_inputs:
  data: data/detector
  split: val
  frames: 64
created_by:
  tool: edgemesh detector export
  command: edgemesh detector export runs/detector_3k/ckpt.pt --out /tmp/det_new --calibration
    data/detector --calibration-split val --calibration-frames 64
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
  sha256: cc2b6a61f4b908afb9ccd8b831c648bc4a8fb1d71111232f687e9e09bc84e3a5
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 4.57763671875e-05
    max_abs_scores: 2.384185791015625e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 5.689
    batch_1_min: 1.607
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
  sha256: 8d442b16314d010e6b37f738ba7f03ae1c606699c94809890a1ac5551b7f45df
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 66
    recall_of_fp32: 0.9696969696969697
    mean_iou: 0.9594390610793788
    max_score_gap: 0.034866899251937866
    extra_int8_boxes: 3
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
    batch_1: 2.854
    batch_1_min: 2.289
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
  sha256: 3a8ccc536199e1779fbe7192255cefa7c7d41796583c801ca6279675aaaea89e
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 5.340576171875e-05
    max_abs_scores: 3.2782554626464844e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 2.785
    batch_1_min: 1.919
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
  sha256: 0153480df508b9fee3f3ba7deea03580c11e0b5261ca6f4828d7c46b88a1a23a
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 72
    recall_of_fp32: 0.9583333333333334
    mean_iou: 0.9568469973226719
    max_score_gap: 0.023137807846069336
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
    batch_1: 6.581
    batch_1_min: 2.295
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
  sha256: ca76cc3788c94f69d2c85db3ee7c36a0daa55f38aef6da52964beff9b5bceefe
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 5.340576171875e-05
    max_abs_scores: 2.384185791015625e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 2.441
    batch_1_min: 1.594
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
  sha256: 368da1c98d551780d3fa0144415983c9dbaf551f5589f4642b2c6d8ada3a97cf
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 72
    recall_of_fp32: 0.9722222222222222
    mean_iou: 0.9361267253383971
    max_score_gap: 0.035945504903793335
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
    batch_1: 4.93
    batch_1_min: 2.255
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
  sha256: dfbc45f20989597c4443fc65c6cf3f5aeabaa80647bc42e8b97be5d5ee9e7ceb
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 4.57763671875e-05
    max_abs_scores: 3.5762786865234375e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 3.035
    batch_1_min: 2.104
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
  sha256: cc711d09e5a8da29934be2f16fcd5f35043f1dd81c0de9c3ec87fff70ad94858
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 73
    recall_of_fp32: 0.9315068493150684
    mean_iou: 0.9498091831559977
    max_score_gap: 0.03197437524795532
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
    batch_1: 7.295
    batch_1_min: 2.854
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
  sha256: 8fb99c026f24aff5a984d100963828a0378ce5b65a0f4f4acb73fb764055edf0
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 6.103515625e-05
    max_abs_scores: 2.384185791015625e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 5.207
    batch_1_min: 2.192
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
  sha256: f4a5075cd734cd023265fcfd46394ed9495823785bf52f05da301d8635b92fc4
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 73
    recall_of_fp32: 1.0
    mean_iou: 0.958845969460241
    max_score_gap: 0.02780735492706299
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
    batch_1: 7.199
    batch_1_min: 2.976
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
  sha256: fbdfb85f3020fd2c53b86b581aeb8f6c4f3fad0c1136385ea27edf1e0082819a
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 7.62939453125e-05
    max_abs_scores: 2.682209014892578e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 5.909
    batch_1_min: 1.72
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
  sha256: dae5e402f710553ca5ddb97cc75d0c32f22cafab76a04637eb1604e6bba7bcee
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 77
    recall_of_fp32: 1.0
    mean_iou: 0.9481223796669537
    max_score_gap: 0.029667407274246216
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
    batch_1: 4.119
    batch_1_min: 2.76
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
  sha256: 11612cb164deeef2873f251438d8d87628945257ad55d44988fc7892ecf71252
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 4.57763671875e-05
    max_abs_scores: 2.384185791015625e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 8.27
    batch_1_min: 3.21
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
  sha256: f4b1b4359d74f94641bd9dc41f9f58ad9cad1ea81b58686ba0f03eadf45ba215
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 74
    recall_of_fp32: 0.972972972972973
    mean_iou: 0.9428797274164629
    max_score_gap: 0.024943411350250244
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
    batch_1: 11.622
    batch_1_min: 5.124
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
