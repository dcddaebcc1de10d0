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
  sha256: c59bfbccda0d12fe1d361ed59b2be49d966905e3362608cc6ca69e1fb93d9057
weights:
  files:
  - file: weights.bin
    sha256: 8a24e25aca3389846d9a898a4b0b33ef493098c8368ff984063b4e35abbb754f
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
  seed: 3
  train_command: edgemesh detector refiner-train export/configs/box_refiner_quality_head.yaml
    --out runs/box_refiner_quality_head
  data:
    dir: data/refiner_480x640
    counts:
      train: 2850
      val: 150
      test: 0
    seed: 14
  metrics:
    epoch: 6
    steps: 119
    lr: 2.0005020490472196e-05
    train_loss: 0.8372501255083484
    val_iou50_before: 0.8
    val_iou50_all: 0.9443037974683545
    val_iou50_rgb: 0.9139240506329114
    val_mean_iou_before: 0.6726187493132861
    val_mean_iou_all: 0.7505536134462905
    val_mean_iou_rgb: 0.7179861737290276
    val_det_iou50_before: 0.8125
    val_det_iou50_all: 0.8645833333333334
    val_det_iou50_rgb: 0.8333333333333334
    val_det_mean_iou_before: 0.6370215545784835
    val_det_mean_iou_all: 0.6867728907684508
    val_det_mean_iou_rgb: 0.6620091390077439
    val_quality_auc: 0.9668861811718955
    val_quality_mae: 0.14143697917461395
    val_boxes_iou50: 0.38188073394495414
    elapsed_s: 297.9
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
  - quality
  sha256: 20f4450371d322ebcb0b042fd94326efaf565fe6dcb2b8d0dced25b86009efba
  parity:
    max_abs_outputs: 2.682209014892578e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 7.315
    batch_4_min: 1.434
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
  sha256: a9b3f9a912802d2e2231ddcf88632a9387f3e313d209f0793bce9fa60b66621a
  parity:
    max_abs_outputs: 1.1920928955078125e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 5.778
    batch_4_min: 1.207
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
  sha256: 0fa3071800c66651ed210bf5bc5fdd7b5d622b355594bcbab5b781efe9fbf5b6
  parity:
    max_abs_outputs: 2.086162567138672e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 6.549
    batch_4_min: 1.055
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
  sha256: 87f105233e06183f8cf3e95733e63141bf13aeacdbcc02e93e44497e4cc12ba0
  parity:
    max_abs_outputs: 2.980232238769531e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 6.54
    batch_4_min: 1.536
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
  sha256: 43be3a26b9976349aa9a78c49197dea0a0198e7af806c47b4dbb098249888ba7
  parity:
    max_abs_outputs: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 5.903
    batch_4_min: 1.546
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
  sha256: 4b9feddc41f88fa6447f98a50f0c9286a477c5de5a8a83751c127cc4a75c4eb5
  parity:
    max_abs_outputs: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 6.735
    batch_4_min: 1.552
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
  sha256: f4745299bf01fe7ab0b5d87d0f97e2cedfa77fdef26b8c0dc04ae79832c71168
  parity:
    max_abs_outputs: 2.384185791015625e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 8.957
    batch_4_min: 1.836
    threads: 2
    cpu: AMD EPYC
