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
  file: export/checkpoints/detector_onehour_mix/ckpt.pt
  sha256: 9b0509fdb8a299e0edc8bc7fc0648d436fd0ceb3d83ac28e1c697e3ad942e141
weights:
  files:
  - file: weights.bin
    sha256: f83b73eecc98f2133fb7b8f2a71e01bb5401b7c426429abc16214710d9a410ad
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
  seed: 29
  train_command: edgemesh detector train export/configs/detector_onehour_mix.yaml
    --out runs/detector_onehour_mix
  data:
    dir: data/scratch_fullres
    counts:
      train: 8730
      val: 270
      test: 0
    seed: 28
    extra:
      data/round3_train:
        counts:
          train: 5820
          val: 180
          test: 0
        seed: 27
      data/height_train2:
        counts:
          train: 5820
          val: 180
          test: 0
        seed: 26
check_inputs:
  data: data/scratch_fullres
  split: val
  frames: 64
created_by:
  tool: edgemesh detector export
  command: edgemesh detector export export/checkpoints/detector_onehour_mix/ckpt.pt
    --out edgemesh/models/detector --calibration data/scratch_fullres --calibration-split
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
  sha256: ea3d31d7650571e7f0e6885c9dba924be7cfc5968cbbde28983c5aac8f12b515
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 7.152557373046875e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 8.105
    batch_1_min: 3.375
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
  sha256: 5a5d1e14dbb138ff2d857fed2408f4187e2d13fd457525387d9ca9166cd1aa95
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 82
    recall_of_fp32: 0.975609756097561
    mean_iou: 0.8995330944118605
    max_score_gap: 0.06181618571281433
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
    batch_1: 7.797
    batch_1_min: 4.324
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
  sha256: 6530b9e8c7716cd7091c1701b6112ae6c7aa7880c9383cdace92f0ad8ee595fb
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 5.364418029785156e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 7.032
    batch_1_min: 3.387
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
  sha256: 3ba0cd8f17d56a105493fb38d116884f21a102a6eb1925a244ff0d70e56d0122
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 91
    recall_of_fp32: 0.967032967032967
    mean_iou: 0.9421799566096
    max_score_gap: 0.08288821578025818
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
    batch_1: 7.754
    batch_1_min: 4.187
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
  sha256: d9077fa24876f06f6d6e2ba9aabf8ad62b3adf80001d26b0c3dcd6d70aa2b698
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.00011444091796875
    max_abs_scores: 5.960464477539062e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 8.022
    batch_1_min: 2.557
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
  sha256: bb8c27aec52b4e6e8866fcf1cdd1f7502f78c6caec196afc8ca820d46ca2d966
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 73
    recall_of_fp32: 0.9041095890410958
    mean_iou: 0.9108132062104611
    max_score_gap: 0.06863638758659363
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
    batch_1: 7.62
    batch_1_min: 3.682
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
  sha256: 29eede8f2ba3d787934c329fde6671bf3c11512d377c8995b0629379d78f807a
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001068115234375
    max_abs_scores: 8.642673492431641e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 7.883
    batch_1_min: 3.353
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
  sha256: c3734bc713e57dbbbd3b57689255851109905c273f161537e7efce893c238092
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 94
    recall_of_fp32: 1.0
    mean_iou: 0.9389708521097083
    max_score_gap: 0.06685855984687805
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
    batch_1: 11.848
    batch_1_min: 5.665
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
  sha256: 80ce870769c54bd18c72611370c92af961c51eb04d833de26a67a6e306e695f4
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 7.62939453125e-05
    max_abs_scores: 8.344650268554688e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 3.435
    batch_1_min: 3.171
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
  sha256: a5624b07239b4d43fe8385ad3c9b326d6df53d72a76be71adbd71adc4c32dc5b
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 87
    recall_of_fp32: 0.9540229885057471
    mean_iou: 0.9342112951356101
    max_score_gap: 0.07732129096984863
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
    batch_1: 5.442
    batch_1_min: 4.332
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
  sha256: 93e9fc35d78ef030ed4463515089ef34ba5f0c61e96a0b884da09baab8b8348b
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.00018310546875
    max_abs_scores: 5.364418029785156e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 8.135
    batch_1_min: 3.169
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
  sha256: 5f263a529c7534ca93401e719d2c6ab4038ecf9d7a77b867fbcda61438bff115
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 94
    recall_of_fp32: 0.9787234042553191
    mean_iou: 0.9332998195490501
    max_score_gap: 0.06857439875602722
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
    batch_1: 4.78
    batch_1_min: 3.905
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
  sha256: 7dc0c4383388a6c2f8b02f36842e040db96801d493e73517a5c998d9e26b102b
  parity:
    vs: torch
    inputs: 8 held-out + 2 random
    max_abs_boxes_px: 0.0001220703125
    max_abs_scores: 5.066394805908203e-07
    peaks_compared: 310
    peaks_skipped_near_ties: 10
  latency_ms:
    batch_1: 5.894
    batch_1_min: 3.98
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
  sha256: 7a57222bb28ef112f8f217f4d5f5d72cb12598b4776aea62781228a26c65aae9
  parity:
    vs: fp32
    threshold: 0.3
    frames: 32
    fp32_boxes: 93
    recall_of_fp32: 0.978494623655914
    mean_iou: 0.9364281558999883
    max_score_gap: 0.07176825404167175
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
    batch_1: 10.656
    batch_1_min: 6.999
    threads: 2
    cpu: AMD EPYC
