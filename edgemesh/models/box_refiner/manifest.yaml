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
  file: ../../../export/checkpoints/box_refiner_wide_more/ckpt.pt
  sha256: 7e76eca36782d1134735ba57177268c3a14950b43407e3f235dfe769e28a923a
weights:
  files:
  - file: weights.bin
    sha256: 9a0e27a4ee81fb608e27dd575a118c5b7449bce4145352ee0b06e6528ef35aad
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
  seed: 31
  train_command: edgemesh detector refiner-train export/configs/box_refiner_wide_more.yaml
    --out runs/box_refiner_wide_more
  data:
    dir: data/refiner_480x640
    counts:
      train: 2850
      val: 150
      test: 0
    seed: 14
    extra:
      data/refiner2_480x640:
        counts:
          train: 4850
          val: 150
          test: 0
        seed: 3102
  metrics:
    epoch: 8
    steps: 217
    lr: 6.0002463499033065e-06
    train_loss: 0.8004010674041537
    val_iou50_before: 0.8329113924050633
    val_iou50_all: 0.9696202531645569
    val_iou50_rgb: 0.9417721518987342
    val_mean_iou_before: 0.6763012274354578
    val_mean_iou_all: 0.7722382304606513
    val_mean_iou_rgb: 0.7352847190033416
    val_det_iou50_before: 0.8057742782152231
    val_det_iou50_all: 0.9002624671916011
    val_det_iou50_rgb: 0.8530183727034121
    val_det_mean_iou_before: 0.6582430200780371
    val_det_mean_iou_all: 0.7435798236048484
    val_det_mean_iou_rgb: 0.704544006250578
    val_quality_auc: 0.9801260593769625
    val_quality_mae: 0.12059985101222992
    val_boxes_iou50: 0.4011764705882353
    elapsed_s: 768.0
created_by:
  tool: edgemesh detector refiner-export
  command: edgemesh detector refiner-export export/checkpoints/box_refiner_wide_more/ckpt.pt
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
  sha256: 07847154aed529d645c39f6cb333c580fad101fc95637991ac97e759f9b0b5ba
  parity:
    max_abs_outputs: 2.384185791015625e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.32
    batch_4_min: 1.031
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
  sha256: 8525e6c5f2758775414b7ae450e1f9616b6c3dc1fd41d3244a9e5e5769c7bdab
  parity:
    max_abs_outputs: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.567
    batch_4_min: 1.035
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
  sha256: f37d7375b94a2acebd0e8c6b81083d31fdef0a529dc99cdc7bc83dad70e1b2f7
  parity:
    max_abs_outputs: 2.384185791015625e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.454
    batch_4_min: 1.003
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
  sha256: 915861557bdea2534adb312e8449f72f3f73c30e0ed738b5973cf46276f161e6
  parity:
    max_abs_outputs: 1.7881393432617188e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.606
    batch_4_min: 1.23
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
  sha256: 0f193ce9c23a4a552f963bda82a9d87a1a78092df6a3e3fc5748bf7743f77f67
  parity:
    max_abs_outputs: 2.086162567138672e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.865
    batch_4_min: 1.239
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
  sha256: 7f69bfd618fb046caac216ca2158203f97250fbff13702ccf50555f3a4ba7238
  parity:
    max_abs_outputs: 2.384185791015625e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.785
    batch_4_min: 1.271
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
  sha256: bc6c16bcf2c98968a1b853155014a394b2ab26f8e3468979a8f58ae4e8144a9a
  parity:
    max_abs_outputs: 1.9371509552001953e-07
    crops: 32
    inputs: val crops
  latency_ms:
    batch_4: 1.926
    batch_4_min: 1.473
    threads: 2
    cpu: AMD EPYC
