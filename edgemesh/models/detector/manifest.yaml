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
  file: export/checkpoints/detector_onehour/ckpt.pt
  sha256: ba9f356b300f8168fb27baf6bd56a0224c4ba238e5977a9cabce418505313374
weights:
  files:
  - file: weights.bin
    sha256: 30eecfc03084c0a743d4cdbbc9a50e3a45c78b54de29afcce6bf4d7222531c0e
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
    lidar_height: false
  seed: 28
  train_command: edgemesh detector train export/configs/detector_onehour.yaml --out
    runs/detector_onehour
  data:
    dir: data/scratch_fullres
    counts:
      train: 8730
      val: 270
      test: 0
    seed: 28
check_inputs:
  data: data/scratch_fullres
  split: val
  frames: 64
created_by:
  tool: edgemesh detector export
  command: edgemesh detector export export/checkpoints/detector_onehour/ckpt.pt --out
    edgemesh/models/detector --calibration data/scratch_fullres --calibration-split
    val --calibration-frames 64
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
  sha256: 320df51357380700a92b0daef244a70f5e32aeb89574fac954b871b5f1b79e34
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001068115234375
    max_abs_scores: 5.364418029785156e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 3.445
    batch_1_min: 2.819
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
  sha256: 08e09ecdfc50524f4e5c05e86195249d4232bc3ce570194782d905a770fb08e3
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 82
    recall_of_fp32: 0.9634146341463414
    mean_iou: 0.9319928977732774
    max_score_gap: 0.04685214161872864
    extra_int8_boxes: 5
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s7_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 11.233
    batch_1_min: 4.365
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
  sha256: c37c97f9de43c769c1e6a62e5632d049ea9f0dbc505e1db9c24d8f3e9de52f99
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001068115234375
    max_abs_scores: 4.172325134277344e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 6.851
    batch_1_min: 3.192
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
  sha256: 3395d2c6f775e961c1e1dc39891481800380808a4e07b736243118e0a5256f96
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 88
    recall_of_fp32: 0.9886363636363636
    mean_iou: 0.9437415889560125
    max_score_gap: 0.0787765383720398
    extra_int8_boxes: 2
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s7_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 7.618
    batch_1_min: 4.135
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
  sha256: 2205d4494f405eeaa3fc613829f3735823cb43175398b2c98c49e758206a4413
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 4.172325134277344e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 7.042
    batch_1_min: 2.451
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
  sha256: 4a8b95c3aaef44d29b656061b00edff910f2eb96c04d8d2a601cc3ded8637e77
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 77
    recall_of_fp32: 0.987012987012987
    mean_iou: 0.9264750861880525
    max_score_gap: 0.1532275378704071
    extra_int8_boxes: 3
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s7_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 7.08
    batch_1_min: 2.931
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
  sha256: 212626c902a5eee473d26a4fb0e60d420bb896b2e6aa42d00d5f2015c091c3da
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 5.364418029785156e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 8.774
    batch_1_min: 3.395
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
  sha256: 3bd6eb2af7071d09f9f8dd0770fd9fb900199a9941dee455cf617b6b407ef661
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 90
    recall_of_fp32: 0.9888888888888889
    mean_iou: 0.9509131376589464
    max_score_gap: 0.045848548412323
    extra_int8_boxes: 1
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s7_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 13.108
    batch_1_min: 5.405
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
  sha256: 7c8108feefbe886dc3eccd98943ae0577b9b864d25baaba5cc07e97d6afbcbed
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001068115234375
    max_abs_scores: 5.960464477539062e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 9.07
    batch_1_min: 4.644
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
  sha256: 063451ca560dcb731253da96f35963eb69d2ed517f614e2f4d938b19ebc192aa
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 90
    recall_of_fp32: 0.9777777777777777
    mean_iou: 0.9395214133441502
    max_score_gap: 0.043334633111953735
    extra_int8_boxes: 2
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s7_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 15.48
    batch_1_min: 9.181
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
  sha256: d430422e9fca771d238c8fbec32269812f3f5055d2e62c0e12f3327362d8f2fb
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001373291015625
    max_abs_scores: 4.76837158203125e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 7.538
    batch_1_min: 3.002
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
  sha256: 791f59260058e49ad26bc71c52baaab2d38ebf98eea68bfdd451aa50e112d9df
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 92
    recall_of_fp32: 0.967391304347826
    mean_iou: 0.9417700652015144
    max_score_gap: 0.04871481657028198
    extra_int8_boxes: 1
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s7_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 14.542
    batch_1_min: 9.338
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
  sha256: b41bde07edbb156415449526e9505bd77ac4d3fdbb3abcedfccc6d0b78a4777a
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 6.556510925292969e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 7.318
    batch_1_min: 3.863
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
  sha256: 6b679b224bc165e2909cbe4b7982b0c54eb97c90d472995303a546d15bb5dd2c
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 91
    recall_of_fp32: 1.0
    mean_iou: 0.953377520604651
    max_score_gap: 0.05155986547470093
    extra_int8_boxes: 3
  quantisation:
    op_types:
    - Conv
    excluded:
    - /head/head.5/Conv
    weights: s7_per_channel
    activations: u8
    format: qdq
    calibration_method: minmax
    calibration_frames: 64
    preprocess: symbolic_shape
  latency_ms:
    batch_1: 13.802
    batch_1_min: 6.659
    threads: 2
    cpu: AMD EPYC
