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
  sha256: 6bee90423e5e3d6daa174ee292813879daae0db89d1be29257705506281b181f
weights:
  files:
  - file: weights.bin
    sha256: 1a9d9cee8103dbab72138b099354c12c9fdc76f6c6737b44395adfce4a1088fd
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
    --out runs/s25/refiner_q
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
    train_loss: 0.8230212205598334
    val_iou50_before: 0.8
    val_iou50_all: 0.9443037974683545
    val_iou50_rgb: 0.9139240506329114
    val_mean_iou_before: 0.6726187513592803
    val_mean_iou_all: 0.7505535250523568
    val_mean_iou_rgb: 0.7179903794165169
    val_det_iou50_before: 0.8167539267015707
    val_det_iou50_all: 0.8664921465968587
    val_det_iou50_rgb: 0.8403141361256544
    val_det_mean_iou_before: 0.6566874066641994
    val_det_mean_iou_all: 0.7000218716784868
    val_det_mean_iou_rgb: 0.6732882279484973
    val_quality_auc: 0.9686910869824603
    val_quality_mae: 0.13075998425483704
    val_boxes_iou50: 0.40816326530612246
    elapsed_s: 188.0
created_by:
  tool: edgemesh detector refiner-export
  command: edgemesh detector refiner-export export/checkpoints/box_refiner/ckpt.pt
    --out runs/s25/refiner_final --data data/refiner_480x640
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
  sha256: 17e2368cc37ea7ec2b3af5e6327c63df3df410789a110967ba9d8625115f532b
  parity:
    max_abs_outputs: 3.2782554626464844e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.09
    batch_4_min: 1.078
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
  sha256: 234d8755d77075a1ee09a2b851ffca58a707179ce818dd6e2919156a04c7d51f
  parity:
    max_abs_outputs: 1.4901161193847656e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.078
    batch_4_min: 1.068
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
  sha256: 91f6ac621e2562c4a8ee3f2dc55302d044dec3c6dfa2f407311a63d8d37a3304
  parity:
    max_abs_outputs: 3.8743019104003906e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.065
    batch_4_min: 1.053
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
  sha256: 4e2d0e22590e356b2e6fdc07eea4269623a7301a858ecd2493d29672b125fd1c
  parity:
    max_abs_outputs: 2.384185791015625e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.314
    batch_4_min: 1.298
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
  sha256: 2fc09afec8adb2c64c0bf5fd6b56e36e2e4b2704e423afea903d808540c602e4
  parity:
    max_abs_outputs: 1.1920928955078125e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.297
    batch_4_min: 1.282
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
  sha256: a7438b46de5a3fbddb7fe9eb952c54dcd3610c3840c1ea2779028a87d72b80a9
  parity:
    max_abs_outputs: 4.76837158203125e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.278
    batch_4_min: 1.264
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
  sha256: 37411effdfdc92069cba0fde31343aa95b9816dd0107d3f1b8a51491990a4a88
  parity:
    max_abs_outputs: 2.980232238769531e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.52
    batch_4_min: 1.499
    threads: 2
    cpu: AMD EPYC
