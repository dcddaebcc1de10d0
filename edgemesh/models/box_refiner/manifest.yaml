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
  file: ../../../export/checkpoints/box_refiner_wide/ckpt.pt
  sha256: 153dd1fa560d578d8d8b9017bf8e1d0f252853406edf8c7c47ea1141ef9b308b
weights:
  files:
  - file: weights.bin
    sha256: f54667b486b4c81d664bf8c68ffc7cdb7f6b22f3a3f253dc0d68f79d3390fd85
    bytes: 5353216
box_refiner:
  spec:
    crop_px: 64
    context: 2.0
    min_side_px: 32
    delta_scale:
    - 0.1
    - 0.1
    - 0.2
    - 0.2
    max_log_size_change: 1.0
    lidar:
      input_hw:
      - 480
      - 640
      lidar_log_ref_m: 8.0
      lidar_log_scale: 2.0794415416798357
      ir_plane_depth_m: 6.0
      ir_fill: 128
      rgb_pad: 0
    max_window_aspect: 2.0
  outputs:
    deltas: (N, 4) centre shift x, y over the window's side along each; log width
      and height change
    quality: (N,) the refined box's expected IoU with the person it is on, 0 on nobody
model:
  config:
    crop_px: 64
    stem_channels:
    - 24
    - 48
    trunk_channels:
    - 96
    - 128
    hidden: 256
    delta_scale:
    - 0.1
    - 0.1
    - 0.2
    - 0.2
    quality_head: true
    quality_hidden: 256
  seed: 30
  train_command: edgemesh detector refiner-train export/configs/box_refiner_wide.yaml
    --out runs/box_refiner_wide
  data:
    dir: data/refiner_480x640
    counts:
      train: 2850
      val: 150
      test: 0
    seed: 14
  metrics:
    epoch: 10
    steps: 119
    lr: 6.000529925843844e-06
    train_loss: 0.7879793789206433
    val_iou50_before: 0.7848101265822784
    val_iou50_all: 0.959493670886076
    val_iou50_rgb: 0.9392405063291139
    val_mean_iou_before: 0.6579963112989754
    val_mean_iou_all: 0.7571939621873983
    val_mean_iou_rgb: 0.7211972962845982
    val_det_iou50_before: 0.8057742782152231
    val_det_iou50_all: 0.8871391076115486
    val_det_iou50_rgb: 0.847769028871391
    val_det_mean_iou_before: 0.6582430200780371
    val_det_mean_iou_all: 0.7224147446140171
    val_det_mean_iou_rgb: 0.6909933027054771
    val_quality_auc: 0.9826372989421823
    val_quality_mae: 0.11069067567586899
    val_boxes_iou50: 0.3941176470588235
    elapsed_s: 858.2
created_by:
  tool: edgemesh detector refiner-export
  command: edgemesh detector refiner-export export/checkpoints/box_refiner_wide/ckpt.pt
    --out edgemesh/models/box_refiner --data data/refiner_480x640
  torch: 2.13.0+cpu
  onnx: 1.24.0
  onnxruntime: 1.32.0
  onnxslim: 0.1.98
graphs:
- name: box_refiner-rgb-fp32
  task: box_refiner
  subset: rgb
  precision: fp32
  file: box_refiner_rgb_fp32.onnx
  inputs:
  - name: rgb
    shape:
    - n
    - 3
    - 64
    - 64
    dtype: float32
  outputs:
  - deltas
  - quality
  sha256: 8bebfe61104c9ece2aae2d62a1bc7ed640e84975f7ab7eb2d9ba8094c4578195
  parity:
    max_abs_outputs: 2.2351741790771484e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 6.831
    batch_4_min: 1.542
    threads: 2
    cpu: AMD EPYC
- name: box_refiner-lidar-fp32
  task: box_refiner
  subset: lidar
  precision: fp32
  file: box_refiner_lidar_fp32.onnx
  inputs:
  - name: lidar
    shape:
    - n
    - 2
    - 64
    - 64
    dtype: float32
  outputs:
  - deltas
  - quality
  sha256: 4f4f2e25e02bf808f4ec1af3e06d3cfc7f3b1491f64660fea0306a4abdb3a934
  parity:
    max_abs_outputs: 2.980232238769531e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 7.032
    batch_4_min: 3.279
    threads: 2
    cpu: AMD EPYC
- name: box_refiner-ir-fp32
  task: box_refiner
  subset: ir
  precision: fp32
  file: box_refiner_ir_fp32.onnx
  inputs:
  - name: ir
    shape:
    - n
    - 1
    - 64
    - 64
    dtype: float32
  outputs:
  - deltas
  - quality
  sha256: 5888717ec9cb7465ee0f30e33a76ff9d162dcfd1e24a1e40b053a58d6c96a394
  parity:
    max_abs_outputs: 3.5762786865234375e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 6.413
    batch_4_min: 1.931
    threads: 2
    cpu: AMD EPYC
- name: box_refiner-rgb+lidar-fp32
  task: box_refiner
  subset: rgb+lidar
  precision: fp32
  file: box_refiner_rgb+lidar_fp32.onnx
  inputs:
  - name: rgb
    shape:
    - n
    - 3
    - 64
    - 64
    dtype: float32
  - name: lidar
    shape:
    - n
    - 2
    - 64
    - 64
    dtype: float32
  outputs:
  - deltas
  - quality
  sha256: f2df164ba2572c5315723898849a71cfcb1eca480dd06d4891941aa15cbed0af
  parity:
    max_abs_outputs: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 6.845
    batch_4_min: 2.475
    threads: 2
    cpu: AMD EPYC
- name: box_refiner-rgb+ir-fp32
  task: box_refiner
  subset: rgb+ir
  precision: fp32
  file: box_refiner_rgb+ir_fp32.onnx
  inputs:
  - name: rgb
    shape:
    - n
    - 3
    - 64
    - 64
    dtype: float32
  - name: ir
    shape:
    - n
    - 1
    - 64
    - 64
    dtype: float32
  outputs:
  - deltas
  - quality
  sha256: 8c7663c16936bd298febb4815b35dfc2252ea1920b11238d4206cc25f823f366
  parity:
    max_abs_outputs: 2.384185791015625e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 6.35
    batch_4_min: 2.115
    threads: 2
    cpu: AMD EPYC
- name: box_refiner-lidar+ir-fp32
  task: box_refiner
  subset: lidar+ir
  precision: fp32
  file: box_refiner_lidar+ir_fp32.onnx
  inputs:
  - name: lidar
    shape:
    - n
    - 2
    - 64
    - 64
    dtype: float32
  - name: ir
    shape:
    - n
    - 1
    - 64
    - 64
    dtype: float32
  outputs:
  - deltas
  - quality
  sha256: 46a1b30362f0b9a03afaa10c46a8f5d8331d9926361893bbc3841f9be7ed2e93
  parity:
    max_abs_outputs: 2.2351741790771484e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 3.368
    batch_4_min: 1.903
    threads: 2
    cpu: AMD EPYC
- name: box_refiner-rgb+lidar+ir-fp32
  task: box_refiner
  subset: rgb+lidar+ir
  precision: fp32
  file: box_refiner_rgb+lidar+ir_fp32.onnx
  inputs:
  - name: rgb
    shape:
    - n
    - 3
    - 64
    - 64
    dtype: float32
  - name: lidar
    shape:
    - n
    - 2
    - 64
    - 64
    dtype: float32
  - name: ir
    shape:
    - n
    - 1
    - 64
    - 64
    dtype: float32
  outputs:
  - deltas
  - quality
  sha256: a71829a53f0de765694a06c29fcd5e3d61a58ff6d685ad902252a9d70954ea4f
  parity:
    max_abs_outputs: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 6.751
    batch_4_min: 2.461
    threads: 2
    cpu: AMD EPYC
