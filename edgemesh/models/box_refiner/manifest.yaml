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
  sha256: cf9eff58927973884466b2ee59757e3676b5b950e69199516a123ce3ed955c16
weights:
  files:
  - file: weights.bin
    sha256: cb29e7e1f8ae181a42a8fb469387a9525ba30789ded0e10b680841bf16af1c6f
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
  seed: 2
  train_command: edgemesh detector refiner-train export/configs/box_refiner_proposals.yaml
    --out runs/box_refiner_proposals
  data:
    dir: data/refiner_480x640
    counts:
      train: 2850
      val: 150
      test: 0
    seed: 14
  metrics:
    epoch: 10
    steps: 56
    lr: 6.002487701911598e-06
    train_loss: 0.3281569816172123
    val_iou50_before: 0.7772151898734178
    val_iou50_all: 0.9367088607594937
    val_iou50_rgb: 0.9139240506329114
    val_mean_iou_before: 0.6602738619817526
    val_mean_iou_all: 0.7422520420548055
    val_mean_iou_rgb: 0.7103155003399455
    val_det_iou50_before: 0.8125
    val_det_iou50_all: 0.8645833333333334
    val_det_iou50_rgb: 0.8333333333333334
    val_det_mean_iou_before: 0.6370215545784835
    val_det_mean_iou_all: 0.6867728907684508
    val_det_mean_iou_rgb: 0.6620091390077439
    elapsed_s: 240.9
created_by:
  tool: edgemesh detector refiner-export
  command: edgemesh detector refiner-export export/checkpoints/box_refiner/ckpt.pt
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
  sha256: 26124052cc434f96ad2c68387ce7ac4227c8f988c19a75b8c773470b89bad30d
  parity:
    max_abs_deltas: 2.682209014892578e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.06
    batch_4_min: 0.984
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
  sha256: 85508157352b6e5ebd0d46ad5aa479ea7aacec99c128496d1e3e3ad3c33e085f
  parity:
    max_abs_deltas: 1.1920928955078125e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.204
    batch_4_min: 1.118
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
  sha256: 37dd8da0a84d98a83a8a28c4d4f3b4c22a4726e67f23cdfb3f39b2f49f611e58
  parity:
    max_abs_deltas: 1.862645149230957e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.152
    batch_4_min: 1.096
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
  sha256: 5d4eb06f5b6c2eec37167d97b3cedbf36d3458b3cc8f931b20db3e2edea2b41e
  parity:
    max_abs_deltas: 2.980232238769531e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.509
    batch_4_min: 1.341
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
  sha256: 16b2e13a35aec87841700c905f55b85e9dbf4720b00470de1968602ec2b96bc1
  parity:
    max_abs_deltas: 1.6391277313232422e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.457
    batch_4_min: 1.321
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
  sha256: 5db2db63ce2f3ac5c7f888e490c6740f2ea79233ed5568ef591716598cce5bad
  parity:
    max_abs_deltas: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.869
    batch_4_min: 1.491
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
  sha256: 5a94a16eedc2c6f6ac4bf526e94f112a1440f2357392d34aba6f0add17988d31
  parity:
    max_abs_deltas: 2.384185791015625e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 2.18
    batch_4_min: 1.755
    threads: 2
    cpu: AMD EPYC
