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
  file: ../../../export/checkpoints/box_refiner_far_lying2/ckpt.pt
  sha256: 0b99c27f1a07d772ebf88a7bf46c1321249ce2c269f798d1581c0865fb78a225
weights:
  files:
  - file: weights.bin
    sha256: 616c0e5e12758dee38abbdc55b4d7075cf90eb8e3b6d237e3dd40c494ec08eb5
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
  seed: 321
  train_command: edgemesh detector refiner-train export/configs/box_refiner_far_lying2.yaml
    --out runs/box_refiner_far_lying2
  data:
    dir: data/refiner_480x640
    counts:
      train: 2850
      val: 150
      test: 0
    seed: 14
    extra:
      data/refiner4_480x640:
        counts:
          train: 4850
          val: 150
          test: 0
        seed: 3202
  metrics:
    epoch: 6
    steps: 211
    lr: 6.0004672515704744e-06
    train_loss: 0.8252536727918833
    val_iou50_before: 0.8075949367088607
    val_iou50_all: 0.9670886075949368
    val_iou50_rgb: 0.9392405063291139
    val_mean_iou_before: 0.6750274276107477
    val_mean_iou_all: 0.7845088089327117
    val_mean_iou_rgb: 0.7420983840448869
    val_det_iou50_before: 0.8057742782152231
    val_det_iou50_all: 0.8976377952755905
    val_det_iou50_rgb: 0.8661417322834646
    val_det_mean_iou_before: 0.6582430200780371
    val_det_mean_iou_all: 0.75350850875228
    val_det_mean_iou_rgb: 0.7059202498548174
    val_quality_auc: 0.9811249820634237
    val_quality_mae: 0.11676374822854996
    val_boxes_iou50: 0.40588235294117647
    elapsed_s: 928.0
created_by:
  tool: edgemesh detector refiner-export
  command: edgemesh detector refiner-export export/checkpoints/box_refiner_far_lying2/ckpt.pt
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
  sha256: 4e19d4505b1bab6e5b8c9cc4c167dca9441d425b0c7ccd12bb1773e6a07f6551
  parity:
    max_abs_outputs: 3.427267074584961e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.779
    batch_4_min: 1.294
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
  sha256: a404a23e1192db260f89178c827f4cb56d71fb914eec5ce1554c2bfdaf324ace
  parity:
    max_abs_outputs: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.742
    batch_4_min: 1.291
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
  sha256: 3423d9ebdad4ebb6f438dad781c8353e55c3bc85de7220175258db7d936344b0
  parity:
    max_abs_outputs: 2.5331974029541016e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.688
    batch_4_min: 1.192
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
  sha256: bee920e2ee4b642ee24065e331707887a9184124e11a904bf0421223bf78f8c3
  parity:
    max_abs_outputs: 1.4901161193847656e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 2.566
    batch_4_min: 2.273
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
  sha256: 6003673af95aa885ef19b30700c2376b4456d0551f3ce8030d2f232e47aff339
  parity:
    max_abs_outputs: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 2.671
    batch_4_min: 2.319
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
  sha256: 395ca82de1424577598e533adcf2b4e5978fd6caef625ebaed498ad702de9d8e
  parity:
    max_abs_outputs: 4.76837158203125e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 2.323
    batch_4_min: 2.163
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
  sha256: d8d0f187991f6b24a477be4eb4fd556b0d5a9d460111148d1fedf061fa0ae348
  parity:
    max_abs_outputs: 2.384185791015625e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.991
    batch_4_min: 1.815
    threads: 2
    cpu: AMD EPYC
