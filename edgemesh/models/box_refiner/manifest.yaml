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
  file: ../../../export/checkpoints/box_refiner_far_lying/ckpt.pt
  sha256: 7553abcbb776be64fed9fe22c8d63f9a58116611b2c46f872d584089c078aa48
weights:
  files:
  - file: weights.bin
    sha256: 1a8e11d9ea83d4fe89734be12ee13b11eec94ccc15777814b1b73e81091299f2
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
  seed: 32
  train_command: edgemesh detector refiner-train export/configs/box_refiner_far_lying.yaml
    --out runs/box_refiner_far_lying
  data:
    dir: data/refiner_480x640
    counts:
      train: 2850
      val: 150
      test: 0
    seed: 14
    extra:
      data/refiner3_480x640:
        counts:
          train: 4850
          val: 150
          test: 0
        seed: 3201
  metrics:
    epoch: 6
    steps: 212
    lr: 6.000462783854359e-06
    train_loss: 0.8427171923641888
    val_iou50_before: 0.7772151898734178
    val_iou50_all: 0.959493670886076
    val_iou50_rgb: 0.9392405063291139
    val_mean_iou_before: 0.6592601360038934
    val_mean_iou_all: 0.7666253962051364
    val_mean_iou_rgb: 0.7288599224170411
    val_det_iou50_before: 0.8057742782152231
    val_det_iou50_all: 0.89501312335958
    val_det_iou50_rgb: 0.8661417322834646
    val_det_mean_iou_before: 0.6582430200780371
    val_det_mean_iou_all: 0.7466926664477995
    val_det_mean_iou_rgb: 0.7033345898775317
    val_quality_auc: 0.9808726718047527
    val_quality_mae: 0.12019358575344086
    val_boxes_iou50: 0.40705882352941175
    elapsed_s: 580.1
created_by:
  tool: edgemesh detector refiner-export
  command: edgemesh detector refiner-export export/checkpoints/box_refiner_far_lying/ckpt.pt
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
  sha256: 7a99f45c4bc827c7d061eb7b411307c08b666bf6de225299459fa9e25a3b6537
  parity:
    max_abs_outputs: 1.862645149230957e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.664
    batch_4_min: 1.574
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
  sha256: eb4fab32e266b28476c382608898ef5acb0aa18a4cb2dccb43e474d9249f3a7a
  parity:
    max_abs_outputs: 1.4901161193847656e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.654
    batch_4_min: 1.334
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
  sha256: 51f51fc3213eac3209cb56494e80b9fca649f98e27a86010c87f290b9e980a26
  parity:
    max_abs_outputs: 2.980232238769531e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.595
    batch_4_min: 1.528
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
  sha256: f3aa4e8ebfec54b2ece8c10f642fa663588d92d2ef6ed6ae4de35012394aa5c4
  parity:
    max_abs_outputs: 1.9371509552001953e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 2.008
    batch_4_min: 1.789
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
  sha256: 413d109c1e1d47da1a307bd4718315703541c76eadb9c6bae7ad0962a6d25666
  parity:
    max_abs_outputs: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 2.037
    batch_4_min: 1.908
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
  sha256: 9257bbc5966e2a67dedb7ebe468629e0ecbc912d28818b46b702e3290fc4658b
  parity:
    max_abs_outputs: 2.1606683731079102e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.587
    batch_4_min: 1.52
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
  sha256: a0c990c365f7a2a5f555748aa8667ef7a4238fc7b10a16b2e391a65f763b48d2
  parity:
    max_abs_outputs: 2.384185791015625e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 2.565
    batch_4_min: 2.455
    threads: 2
    cpu: AMD EPYC
