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
    deltas: (N, 4) centre shift x, y over the window side; log width and height change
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
  sha256: dab2821908333d4dcfc74ed4668a8121b1f0542feb8d872b5dd08d7e52561ffa
  parity:
    max_abs_outputs: 2.2351741790771484e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 6.194
    batch_4_min: 1.493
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
  sha256: ccdee90137772cdf63553fea11a200b74695fbfabadaa8066dad0af3e701a9ea
  parity:
    max_abs_outputs: 2.980232238769531e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 10.146
    batch_4_min: 1.46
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
  sha256: c11ccd2fb499dff6cc8862097450fefecbe474b550f081eb57ba4e721b883d17
  parity:
    max_abs_outputs: 3.5762786865234375e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 11.025
    batch_4_min: 2.411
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
  sha256: 40db392d904d168065e504027540e1ada66356b23bacd837318f9bcceb6b82bc
  parity:
    max_abs_outputs: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 7.082
    batch_4_min: 2.103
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
  sha256: 91b16a2e491fdcff5fb06895d161dfc75c01566e35918525b3d6f40d091c51bb
  parity:
    max_abs_outputs: 2.384185791015625e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 7.912
    batch_4_min: 3.42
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
  sha256: e6ed2fb82237770c456daa32a8ad8c1da12879902d953c2eb325dc76b6f39903
  parity:
    max_abs_outputs: 2.2351741790771484e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 10.54
    batch_4_min: 1.988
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
  sha256: e45246c20be0ece88c843f07ec3aa2b996d72be7a69631da2f100e797c926f77
  parity:
    max_abs_outputs: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 7.956
    batch_4_min: 2.299
    threads: 2
    cpu: AMD EPYC
