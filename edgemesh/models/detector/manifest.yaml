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
  file: runs/detector_3k24/ckpt.pt
  sha256: 1a0dc3255f429d857581ff0a28cc64eb694215527fb583e763004530ac275f87
weights:
  file: weights.bin
  sha256: e0eeb7d18341af7c52799109c2c6637ead4cf346109c3b9d01fc9fb630943de1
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
  train_command: edgemesh detector train /tmp/detector_3k24.yaml --data data/detector
    --out runs/detector_3k24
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
  command: edgemesh detector export runs/detector_3k24/ckpt.pt --out /tmp/det24 --calibration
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
  sha256: 3fabc35898ee4f53d3cc7168f8738943ebae647130354b5371e3cdffddf04d1e
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 9.1552734375e-05
    max_abs_scores: 2.980232238769531e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 2.508
    batch_1_min: 1.39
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
  sha256: d0c53616d4d5c0409e7002060b9f1134fe7cae525f906a7dd50f2668ae21f1e8
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 71
    recall_of_fp32: 0.971830985915493
    mean_iou: 0.9542658939844137
    max_score_gap: 0.05010858178138733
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
    batch_1: 4.215
    batch_1_min: 1.903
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
  sha256: 4e93eca89a729809aeff5afa3727c1f4c3c31c4e574e4506387cd29c0d04499f
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 8.392333984375e-05
    max_abs_scores: 2.980232238769531e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 2.071
    batch_1_min: 1.568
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
  sha256: e89c4e55e71d83b21b2f00738a27083daab45b132975dc12e092202a42ad459d
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 76
    recall_of_fp32: 1.0
    mean_iou: 0.9660825223227041
    max_score_gap: 0.03049933910369873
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
    batch_1: 2.565
    batch_1_min: 1.962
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
  sha256: 24d6c33533a540c459ac0b1ebb065b4a12a69a09a627fb9036a616488aa04b8e
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 6.103515625e-05
    max_abs_scores: 3.5762786865234375e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 1.757
    batch_1_min: 1.338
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
  sha256: bfb8fdb5d314680fe824dfeb40deb69ea5a3f5e16d4fa63137386d4d6d6b3f66
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 70
    recall_of_fp32: 1.0
    mean_iou: 0.9341458294941357
    max_score_gap: 0.04933440685272217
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
    batch_1: 6.131
    batch_1_min: 2.075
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
  sha256: e81d865211f4195acea846f8f19c5d61a6d39cc7f7875c568807e7bed811f9a8
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 7.2479248046875e-05
    max_abs_scores: 2.384185791015625e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 2.782
    batch_1_min: 2.125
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
  sha256: 1e6fdddc113a18a3223b3176bc0e2c12f663511f88a505e479b9ebdcca578924
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 72
    recall_of_fp32: 0.9861111111111112
    mean_iou: 0.9532724230572003
    max_score_gap: 0.029887884855270386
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
    batch_1: 6.939
    batch_1_min: 2.812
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
  sha256: 7df9b56d54606fedfdb9b5be86163e4d0e24f60f08ec0f36c5aecfbfadd594f8
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 6.103515625e-05
    max_abs_scores: 2.5331974029541016e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 2.877
    batch_1_min: 1.723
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
  sha256: d7f4a32e13512b648e8ea1f5f31f387fc46642e64307d3eeb7221f64eadce6f2
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 75
    recall_of_fp32: 0.9733333333333334
    mean_iou: 0.9526222577431166
    max_score_gap: 0.050307780504226685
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
    batch_1: 6.961
    batch_1_min: 2.613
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
  sha256: 12595c2ef3795cb7699c2648893f0123f65f4563d516ab519f32162cfe8c35cd
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 6.103515625e-05
    max_abs_scores: 3.5762786865234375e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 3.704
    batch_1_min: 2.274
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
  sha256: 79d9ddd657c141830d2f134e1e6fff94379fbcfca7aad710f70268df76846415
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 75
    recall_of_fp32: 1.0
    mean_iou: 0.9522489488281404
    max_score_gap: 0.040214210748672485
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
    batch_1: 3.951
    batch_1_min: 2.887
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
  sha256: 0d8570f742cb062e68b389298a7316632569a72fb823563709d431c87995a8bb
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 4.57763671875e-05
    max_abs_scores: 4.172325134277344e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 3.153
    batch_1_min: 2.337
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
  sha256: 4e456a170165246dcfe91696147b8d5b38e65913b4c196c21a747d6aca09ff91
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 74
    recall_of_fp32: 1.0
    mean_iou: 0.9555191612352159
    max_score_gap: 0.0336533784866333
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
    batch_1: 7.229
    batch_1_min: 4.08
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
