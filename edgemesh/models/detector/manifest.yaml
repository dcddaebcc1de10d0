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
  file: /tmp/detector/run/ckpt.pt
  sha256: 9aaf4454355db38745cbb54354e999b828e3c1d4e7b29057c42a99dd3fc46342
weights:
  file: weights.bin
  sha256: 57aad15759f1d62f9944bf3a7bd1f7243905f8366ae30970963be2cc039ac8d2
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
  train_command: edgemesh detector train export/configs/detector_default.yaml --data
    /tmp/detector/data --out /tmp/detector/run
  data:
    dir: /tmp/detector/data
    counts:
      train: 2610
      val: 90
      test: 300
    seed: 0
check_inputs:
  data: /tmp/detector/data
  split: val
  frames: 64
created_by:
  tool: edgemesh detector export
  command: edgemesh detector export /tmp/detector/run/ckpt.pt --out edgemesh/models/detector
    --calibration /tmp/detector/data --calibration-split val --calibration-frames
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
  sha256: b10daf1c26de3333ba8ec9160a8a228f37725ecf157955db645c0638b9d98b45
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001373291015625
    max_abs_scores: 2.980232238769531e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 26.883
    batch_1_min: 1.719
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
  sha256: 826183fbdfbcb81e87f75d59fb993278284a4afdc331f07ffcded477383c0ffb
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 39
    recall_of_fp32: 0.8717948717948718
    mean_iou: 0.969984979494398
    max_score_gap: 0.010042846202850342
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
    batch_1: 27.719
    batch_1_min: 3.175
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
  sha256: 170e2dfbabc605c33de52095f46075f145b45d56f849495b93709db90bf32e8f
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0002288818359375
    max_abs_scores: 3.5762786865234375e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 27.883
    batch_1_min: 2.233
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
  sha256: 7ee6ab87f1d171422cb0c96264f695285dd9d3cedc815153511645e93b764f50
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 89
    recall_of_fp32: 1.0
    mean_iou: 0.9714839545698926
    max_score_gap: 0.020019710063934326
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
    batch_1: 31.855
    batch_1_min: 3.47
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
  sha256: 8c82b0664f7fd10b74ceff9d581972620654b768a4aab6a426c1fcb0fca76b11
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.00042724609375
    max_abs_scores: 4.172325134277344e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 23.755
    batch_1_min: 2.094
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
  sha256: ab70161e6784debb01ae0b32c8c16559240fe86e42e6090c37943b8e518bf5d1
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 58
    recall_of_fp32: 0.896551724137931
    mean_iou: 0.9417468263189708
    max_score_gap: 0.016424715518951416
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
    batch_1: 23.33
    batch_1_min: 3.032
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
  sha256: 1eec48515ddc7584838c3711432b3b9ec4d66a8622a0eb4858f37f955245d498
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 9.1552734375e-05
    max_abs_scores: 2.980232238769531e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 28.254
    batch_1_min: 2.625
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
  sha256: d864290ca2afc6e5690bc01f649d9a0d0069c09f3533941bed27089f4e0d3d40
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 55
    recall_of_fp32: 1.0
    mean_iou: 0.973545837663278
    max_score_gap: 0.012004166841506958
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
    batch_1: 35.304
    batch_1_min: 24.512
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
  sha256: 0692858a43f0df4b0350f6fe59b8bd9f2ce2020805b02f250ff63b5f42571d5d
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.000335693359375
    max_abs_scores: 3.2782554626464844e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 33.216
    batch_1_min: 24.662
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
  sha256: 5ca7dd9e6d657ad4d2b8662f8010b127586b0d9f7c328d64d4dce5ca729c861a
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 53
    recall_of_fp32: 0.9433962264150944
    mean_iou: 0.9579087185106414
    max_score_gap: 0.017332732677459717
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
    batch_1: 51.737
    batch_1_min: 29.119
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
  sha256: 4436c3569c65eda6c6ffee0902316e2662176683a4defb6dc379410332bb269f
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 2.682209014892578e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 30.884
    batch_1_min: 3.425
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
  sha256: ea009fd244b56b0b76e89104ac5f75b2a2325f6f39bd4d27c80280ad083976fb
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 63
    recall_of_fp32: 0.9841269841269841
    mean_iou: 0.9664512317529245
    max_score_gap: 0.012271732091903687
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
    batch_1: 32.556
    batch_1_min: 20.94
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
  sha256: 9052d182aecaf843e0d3472f19c6758fea91b12552e331bf4b5c6783e8f980b1
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 2.384185791015625e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 44.758
    batch_1_min: 20.585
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
  sha256: 33ac82f4f31f6000b6c6f17a885f64ecfce750f5e4467a1da8be2a782d2f2c4d
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 55
    recall_of_fp32: 0.9818181818181818
    mean_iou: 0.967455563740913
    max_score_gap: 0.012239664793014526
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
    batch_1: 54.447
    batch_1_min: 22.764
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
