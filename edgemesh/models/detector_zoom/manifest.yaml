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
  file: export/checkpoints/detector_zoom/ckpt.pt
  sha256: 9d104183364d3c01fc0201ed97e8567c1415dda27264389a32577d52db617c32
weights:
  files:
  - file: weights.bin
    sha256: 3007f0ea5edc88ea769d4c696d1e3f5ee93884483811fab01a941e2ea5925354
    bytes: 709184
detector:
  input_spec:
    input_hw: &id001
    - 240
    - 640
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
    input_hw: *id001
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
  data: data/zoom_windows_wide
  split: val
  frames: 64
created_by:
  tool: edgemesh detector export
  command: edgemesh detector export export/checkpoints/detector_zoom/ckpt.pt --out
    runs/zoom_wide --calibration data/zoom_windows_wide --calibration-split val --calibration-frames
    64 --input-hw 240 640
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
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 90fabd8e6e520d4eb2903ecbae51f14c99a5a6e36920866671a00a6e46ffa1ff
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 7.62939453125e-05
    max_abs_scores: 2.086162567138672e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 9.462
    batch_1_min: 5.042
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
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: ed14734cb6b97cb85725d154b9e1861a8d03d2036eab88d243e46f437878135c
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 63
    recall_of_fp32: 0.9365079365079365
    mean_iou: 0.8417371562809852
    max_score_gap: 0.1524469256401062
    extra_int8_boxes: 16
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
    batch_1: 15.126
    batch_1_min: 8.691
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
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: b6aed851f9516c1f31ac8bd78c76187075dc056bce03bdca2a2456068f71cff5
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 5.662441253662109e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 10.677
    batch_1_min: 6.61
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
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 12c7571e60751cadb80cc023b43c5050fe1c5573055cc9a2c5ca52ca91533577
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 68
    recall_of_fp32: 1.0
    mean_iou: 0.7673456040251283
    max_score_gap: 0.17517054080963135
    extra_int8_boxes: 15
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
    batch_1: 16.587
    batch_1_min: 8.797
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
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 0c697269488a7952b6ff492ab68a323c83025ba0a9288ef5cce2fbbcc0662d7f
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 4.76837158203125e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 12.958
    batch_1_min: 4.899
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
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: e2340be249624670a21b24b1737360d09bfe5a34e0668a0778d6bc1fc28975dc
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 51
    recall_of_fp32: 0.9411764705882353
    mean_iou: 0.8887534224693404
    max_score_gap: 0.18671762943267822
    extra_int8_boxes: 11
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
    batch_1: 14.757
    batch_1_min: 7.899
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
    - 640
    dtype: float32
  - name: lidar
    shape:
    - 1
    - 2
    - 240
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: f1a8c5f17ffc3f92249dc3981fd60f95a3b48b800403b1298058f00539b22f32
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 5.960464477539062e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 15.536
    batch_1_min: 7.686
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
    - 640
    dtype: float32
  - name: lidar
    shape:
    - 1
    - 2
    - 240
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 67a92298cd0f4bb4a2217e8b82277cf02a41336741f8f29507308fe0840c8c0d
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 68
    recall_of_fp32: 1.0
    mean_iou: 0.7624931940033098
    max_score_gap: 0.2024092674255371
    extra_int8_boxes: 25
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
    batch_1: 23.696
    batch_1_min: 11.654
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
    - 640
    dtype: float32
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: b6d088fd3ff65c44958d7ea670bfa67bef70b0d26c7184c1d0aec799b0e96889
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 2.384185791015625e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 16.064
    batch_1_min: 10.214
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
    - 640
    dtype: float32
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 202df512341c2fa5ef57ba98f684fbc3b5ae6d15f95f5ea531ace593ef6fc3ff
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 68
    recall_of_fp32: 0.9705882352941176
    mean_iou: 0.824849734112058
    max_score_gap: 0.24585744738578796
    extra_int8_boxes: 10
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
    batch_1: 24.245
    batch_1_min: 12.543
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
    - 640
    dtype: float32
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: cc9182ccfa588f27f1ad27bdd5cdc195d9a4fa585fc84992765a2756b8b688f1
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001373291015625
    max_abs_scores: 5.364418029785156e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 14.064
    batch_1_min: 7.298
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
    - 640
    dtype: float32
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 4dd030106a34e9c58cb7f8e4ad4e91239e2d92a4451471f555bd62be9c99f522
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 66
    recall_of_fp32: 0.9696969696969697
    mean_iou: 0.8102973931932851
    max_score_gap: 0.1789957582950592
    extra_int8_boxes: 14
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
    batch_1: 16.324
    batch_1_min: 10.167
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
    - 640
    dtype: float32
  - name: lidar
    shape:
    - 1
    - 2
    - 240
    - 640
    dtype: float32
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: e9871a11c05b387f1e70db59c016334f7390dddda4551119355fe038217e2b49
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 3.5762786865234375e-07
    peaks_compared: 309
    peaks_skipped_near_ties: 11
  latency_ms:
    batch_1: 17.499
    batch_1_min: 9.545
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
    - 640
    dtype: float32
  - name: lidar
    shape:
    - 1
    - 2
    - 240
    - 640
    dtype: float32
  - name: ir
    shape:
    - 1
    - 1
    - 240
    - 640
    dtype: float32
  outputs:
  - boxes
  - scores
  - head_maps
  sha256: 24d746b4b7c563a8da50eaed430fd5afe360d252b3a68d5249ec7de05975bed4
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 72
    recall_of_fp32: 0.9583333333333334
    mean_iou: 0.7907039298311929
    max_score_gap: 0.2203262746334076
    extra_int8_boxes: 10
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
    batch_1: 24.696
    batch_1_min: 15.008
    threads: 2
    cpu: AMD EPYC
