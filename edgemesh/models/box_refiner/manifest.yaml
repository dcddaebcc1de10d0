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
  file: ../../../export/checkpoints/box_refiner/ckpt.pt
  sha256: e11a98df4fff9818737e7c378ea5fc831ed9e8954354c9706bc138c5b9364c78
weights:
  files:
  - file: weights.bin
    sha256: a6fd906c752e86dafd5cf4ad6914376d58e9ecb1e192d05bacea469abf12bc85
    bytes: 3254016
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
  outputs:
    deltas: (N, 4) centre shift x, y over the window side; log width and height change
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
  seed: 1
  train_command: edgemesh detector refiner-train export/configs/box_refiner_fine.yaml
    --out runs/box_refiner_fine
  data:
    dir: data/refiner_480x640
    counts:
      train: 2850
      val: 150
      test: 0
    seed: 14
  metrics:
    epoch: 20
    steps: 56
    lr: 1.0000999194807707e-05
    train_loss: 0.2529275550373963
    val_iou50_before: 0.7873417721518987
    val_iou50_all: 0.9493670886075949
    val_iou50_rgb: 0.9113924050632911
    val_mean_iou_before: 0.6685075530797854
    val_mean_iou_all: 0.7481788328256963
    val_mean_iou_rgb: 0.7211562564376822
    elapsed_s: 635.9
created_by:
  tool: edgemesh detector refiner-export
  command: edgemesh detector refiner-export export/checkpoints/box_refiner/ckpt.pt
    --out edgemesh/models/box_refiner --data data/refiner_480x640
  torch: 2.13.0+cpu
  onnx: 1.24.0
  onnxruntime: 1.32.0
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
  sha256: bbb93896826f4e8ff22f99e420d57ac8111dc673c47e8cc9bae8bbf49445b72d
  parity:
    max_abs_deltas: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.631
    batch_4_min: 1.566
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
  sha256: 6aa83dbc2e60af8a41e9b96e45cf56f20d551a8f481241ff8f94ad0f27031299
  parity:
    max_abs_deltas: 8.940696716308594e-08
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.668
    batch_4_min: 1.567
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
  sha256: cee6595dc20afb47addf67579892482075d018db554c9c532e05d0c44591c0cc
  parity:
    max_abs_deltas: 8.940696716308594e-08
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.567
    batch_4_min: 1.479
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
  sha256: ba09776046adca0bc95d7b7dc79ad324d46ca78bc2caad8602375180d0508fe2
  parity:
    max_abs_deltas: 1.1920928955078125e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 2.013
    batch_4_min: 1.921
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
  sha256: 28a6cc78c8558ee958ad0c2bb98f5da15ae2cd3de39a7f540604eadf6c5c3f2a
  parity:
    max_abs_deltas: 2.384185791015625e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 2.003
    batch_4_min: 1.06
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
  sha256: 522ba630eb6b7163d2de7b669ea522bac1be96ca7295cf7c0a20e8d7d13adfbe
  parity:
    max_abs_deltas: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.067
    batch_4_min: 1.004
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
  sha256: b052c24993ed468cd92faf1388d371890ae5a076602aa763f87a17f080a72fee
  parity:
    max_abs_deltas: 2.384185791015625e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.27
    batch_4_min: 1.224
    threads: 2
    cpu: AMD EPYC
