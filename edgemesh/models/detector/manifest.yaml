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
  file: export/checkpoints/detector_round2/ckpt.pt
  sha256: 5be806795bba6fe0838c339b3252ce7727b6084267905547e702f4368c6a96e8
weights:
  files:
  - file: weights.bin
    sha256: 9da8d60d0625aad1cddae45a751fd693fdc1989eff8d43bb80e4069c1d084800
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
  seed: 24
  train_command: edgemesh detector train export/configs/detector_height_control_more.yaml
    --out runs/detector_height_control_more
  data:
    dir: data/height_train2
    counts:
      train: 5820
      val: 180
      test: 0
    seed: 26
check_inputs:
  data: data/height_train2
  split: val
  frames: 64
created_by:
  tool: edgemesh detector export
  command: edgemesh detector export export/checkpoints/detector_round2/ckpt.pt --out
    runs/s25/round2_export --calibration data/height_train2 --calibration-split val
    --calibration-frames 64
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
  sha256: 82018b120d0464373dc3985eedffc5341056ebe0a2466167a70ec43dbc02763b
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 6.103515625e-05
    max_abs_scores: 2.980232238769531e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 8.872
    batch_1_min: 8.313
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
  sha256: c465ee9609e1e20191a294cdc5ce2d72555a1bedad626130df2f886ead694b1c
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 68
    recall_of_fp32: 0.8970588235294118
    mean_iou: 0.9396253208359234
    max_score_gap: 0.043869465589523315
    extra_int8_boxes: 0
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
    batch_1: 8.921
    batch_1_min: 3.705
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
  sha256: b7441845d30213ac82002bb111a0a028242b820179148b2feeea5b06c3ac465b
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 2.980232238769531e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 8.558
    batch_1_min: 4.89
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
  sha256: 9038d94e01a20389956da56883facfc1fd8af22c4617d936f3dc13f696e61357
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 89
    recall_of_fp32: 1.0
    mean_iou: 0.955675681476426
    max_score_gap: 0.0383983850479126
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
    batch_1: 7.714
    batch_1_min: 3.421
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
  sha256: 49e7ca5a41925835676f8c1081f37b76a1d116fa2d1ac18dce435be4854a1951
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 3.5762786865234375e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 8.372
    batch_1_min: 7.033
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
  sha256: 8a16af2e06a5560de5242bf6261650268e95a001dd13ff48fbb97763f83fab25
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 78
    recall_of_fp32: 0.9615384615384616
    mean_iou: 0.9327412325000052
    max_score_gap: 0.058049678802490234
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
    batch_1: 8.827
    batch_1_min: 3.259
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
  sha256: c3639a8ccdb53a9c440ae3c50c110436a1d5976e6d89fad1ae70ed9b49c94057
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001068115234375
    max_abs_scores: 3.5762786865234375e-07
    peaks_compared: 308
    peaks_skipped_near_ties: 12
  latency_ms:
    batch_1: 10.219
    batch_1_min: 7.907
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
  sha256: 26e00e2bd5b96cf77e4b6534b2d36ad438ed0c18098259943804aafc2815af14
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 91
    recall_of_fp32: 0.989010989010989
    mean_iou: 0.9539571244722115
    max_score_gap: 0.04510778188705444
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
    batch_1: 9.351
    batch_1_min: 8.993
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
  sha256: 3214d5f28dad2e34b613a623403106b9219727c7de0c253f1656e2f8a4fd429d
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 8.392333984375e-05
    max_abs_scores: 3.2782554626464844e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 10.171
    batch_1_min: 5.731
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
  sha256: 545234c76ed038895d3aa3badb078ffa3993a8cb5bb85f7df400dd171d607e07
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 82
    recall_of_fp32: 0.9878048780487805
    mean_iou: 0.9283994002323822
    max_score_gap: 0.06080901622772217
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
    batch_1: 10.582
    batch_1_min: 8.561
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
  sha256: c7d0f189cb0004c05a48f53840d12eae12a185896f8878b099489c8a59829667
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 2.980232238769531e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 9.6
    batch_1_min: 8.323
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
  sha256: e6d9e7b4ed990d559c12a4cd84d29f8e42c0a490220cf263ebafa795caa98fe6
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 88
    recall_of_fp32: 0.9886363636363636
    mean_iou: 0.9503323666701644
    max_score_gap: 0.05731901526451111
    extra_int8_boxes: 0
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
    batch_1: 12.682
    batch_1_min: 8.24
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
  sha256: 99ded72a5588e55d3baad387c6f55bb7a1badba42ffebf19279acb255f516eee
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 6.4849853515625e-05
    max_abs_scores: 4.172325134277344e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 14.324
    batch_1_min: 9.934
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
  sha256: d5653177aa8e60be08ce1fe02f67cb73a724237c8cda07c7c610fae0aa49e275
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 89
    recall_of_fp32: 1.0
    mean_iou: 0.936439733559
    max_score_gap: 0.03895673155784607
    extra_int8_boxes: 0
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
    batch_1: 16.076
    batch_1_min: 9.969
    threads: 2
    cpu: AMD EPYC
