format: edgemesh-manifest/1
crop:
  height: 128
  width: 96
  box_scale: 1.2
  focal_px: 2500.0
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
body_model:
  name: edgemesh-anny-smpl-v1
  identity: 1ef6a99074b58334
opset: 17
source_checkpoint:
  file: /work/main/export/checkpoints/default/ckpt.pt
  sha256: 32803d5143c32bb0def230056338813a4241d717aec2a0fce30105d6058a98db
weights:
  file: weights.bin
  sha256: 04e1b149fe24c836db2a4da1a5c8444275e6263341075600e037a59c286792af
  bytes: 18087872
model:
  size: tiny
  config:
    size: tiny
    crop_hw:
    - 128
    - 96
    patch: 16
    patch_padding: 0
    patch_embed: shared
    embed_channels: 3
    stem: conv
    stem_channels:
    - 24
    - 48
    - 96
    dim: 192
    depth: 4
    heads: 3
    mlp_ratio: 4.0
    qkv_bias: true
    head_dim: 256
    head_depth: 2
    head_heads: 4
    head_dim_head: 64
    head_mlp_dim: 512
    num_joints: 24
    num_betas: 10
    aux_joints: true
    readout_init_gain: 0.01
    mean_cam:
    - 0.9
    - 0.0
    - 0.0
    focal_px_per_crop_h: 19.53125
    modalities:
    - rgb
    - lidar
    - ir
  trained_modalities:
  - rgb
  - lidar
  - ir
check_inputs:
  kind: generated
  seed: 20240
  samples: 8
calibration:
  kind: samples
  folder: data/samples_tiny
  split: test
  accuracy_reference: ground_truth
  per_subset:
    rgb:
      calibration: 256
      accuracy: 256
    lidar:
      calibration: 256
      accuracy: 256
    ir:
      calibration: 256
      accuracy: 256
    rgb+lidar:
      calibration: 256
      accuracy: 256
    rgb+ir:
      calibration: 256
      accuracy: 256
    lidar+ir:
      calibration: 256
      accuracy: 256
    rgb+lidar+ir:
      calibration: 256
      accuracy: 256
  int8_mode: mixed
  method: minmax
  activations: s8
limits:
  parity_max_abs: 0.0001
  min_calibration_samples: 32
  default_calibration_samples: 128
  min_accuracy_samples: 16
  max_accuracy_samples: 256
  int8_max_mpjpe_vs_fp32_mm: 25.0
  int8_goal_mpjpe_delta_mm: 2.0
  int8_goal_speedup: 1.8
  parity_samples: 8
  parity_seed: 20240
  calibration_batch: 8
  latency_batches:
  - 1
  - 4
  latency_threads: 2
  latency_warmup: 3
  latency_repeats: 20
created_by:
  tool: edgemesh export
  command: edgemesh export export/checkpoints/default/ckpt.pt -o /tmp/mesh_ir_export
    --int8 --calibration 256
  torch: 2.13.0+cpu
  onnx: 1.23.2
  onnxruntime: 1.32.0
  body_model_file: null
  box_scale_from: data/samples_tiny/meta.yaml
graphs:
- name: mesh-rgb-fp32
  task: mesh
  subset: rgb
  precision: fp32
  file: mesh_rgb_fp32.onnx
  inputs:
  - name: rgb
    shape:
    - batch
    - 3
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 45b3e21f96c7bfeab0bf717af28c10d20442d322fec2064a2389c7deffe00b37
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.4603137969970703e-06
    max_abs_betas: 4.76837158203125e-07
    max_abs_cam: 2.384185791015625e-07
    max_abs_confidences: 5.21540641784668e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 8.968
    batch_1_min: 4.689
    batch_4: 23.394
    batch_4_min: 14.903
    cpu_1thread_batch_1: 6.41
    cpu_1thread_batch_1_min: 5.909
    cpu_1thread_batch_4: 13.285
    cpu_1thread_batch_4_min: 12.638
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.58
- name: mesh-rgb-int8
  task: mesh
  subset: rgb
  precision: int8
  file: mesh_rgb_int8.onnx
  inputs:
  - name: rgb
    shape:
    - batch
    - 3
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 5ba31f5883080c75acdd265064506d9ab92d9c4e525d03be9961b6b41589637e
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 4.526350021362305
    pa_mpjpe_vs_fp32_mm: 2.245954751968384
    max_abs_rotmat_vs_fp32: 0.08633899688720703
    max_abs_betas_vs_fp32: 0.12666690349578857
    max_abs_cam_vs_fp32: 0.04478335380554199
    max_abs_confidences_vs_fp32: 0.0006091892719268799
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 13.628524780273438
    pa_mpjpe_vs_fp32_mm: 3.150698661804199
    max_abs_rotmat_vs_fp32: 0.616614580154419
    max_abs_betas_vs_fp32: 0.24435150623321533
    max_abs_cam_vs_fp32: 0.11769223213195801
    max_abs_confidences_vs_fp32: 0.003384828567504883
    mpjpe_gt_fp32_mm: 379.60009765625
    pa_mpjpe_gt_fp32_mm: 179.4270782470703
    mpjpe_gt_int8_mm: 377.884033203125
    pa_mpjpe_gt_int8_mm: 179.4581298828125
    mpjpe_delta_mm: -1.716064453125
    pa_mpjpe_delta_mm: 0.0310516357421875
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: mixed
    quantised_nodes: 36
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    quantised_convs: 5
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 7.134
    batch_1_min: 2.935
    batch_4: 18.167
    batch_4_min: 15.314
    cpu_1thread_batch_1: 3.862
    cpu_1thread_batch_1_min: 3.338
    cpu_1thread_batch_4: 8.486
    cpu_1thread_batch_4_min: 8.092
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.58
    speedup_vs_fp32:
      batch_1: 1.257
      batch_1_min: 1.598
      cpu_1thread_batch_1: 1.66
      batch_4: 1.288
      batch_4_min: 0.973
      cpu_1thread_batch_4: 1.566
    goal_speedup: 1.8
    meets_goal: false
- name: mesh-lidar-fp32
  task: mesh
  subset: lidar
  precision: fp32
  file: mesh_lidar_fp32.onnx
  inputs:
  - name: lidar
    shape:
    - batch
    - 2
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 75868f579ebe8761fe8ea8d0018b5c3a2e1d8f99acf7482e1072e7bacecedadf
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.8894672393798828e-05
    max_abs_betas: 7.68899917602539e-06
    max_abs_cam: 2.4437904357910156e-06
    max_abs_confidences: 1.4901161193847656e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 9.344
    batch_1_min: 7.809
    batch_4: 26.842
    batch_4_min: 16.854
    cpu_1thread_batch_1: 5.906
    cpu_1thread_batch_1_min: 5.638
    cpu_1thread_batch_4: 13.12
    cpu_1thread_batch_4_min: 12.491
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.72
- name: mesh-lidar-int8
  task: mesh
  subset: lidar
  precision: int8
  file: mesh_lidar_int8.onnx
  inputs:
  - name: lidar
    shape:
    - batch
    - 2
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 68aaabbf6136bcbc6887200eda8350b815ecdd45f6a1794b9ebe82a5f7984129
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 2.3607332706451416
    pa_mpjpe_vs_fp32_mm: 1.092678427696228
    max_abs_rotmat_vs_fp32: 0.026848256587982178
    max_abs_betas_vs_fp32: 0.048408687114715576
    max_abs_cam_vs_fp32: 0.018391132354736328
    max_abs_confidences_vs_fp32: 0.00044482946395874023
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 8.241994857788086
    pa_mpjpe_vs_fp32_mm: 2.122687816619873
    max_abs_rotmat_vs_fp32: 0.6077985763549805
    max_abs_betas_vs_fp32: 0.35325706005096436
    max_abs_cam_vs_fp32: 0.14729154109954834
    max_abs_confidences_vs_fp32: 0.003600180149078369
    mpjpe_gt_fp32_mm: 391.37744140625
    pa_mpjpe_gt_fp32_mm: 174.59764099121094
    mpjpe_gt_int8_mm: 390.8311767578125
    pa_mpjpe_gt_int8_mm: 174.5035858154297
    mpjpe_delta_mm: -0.5462646484375
    pa_mpjpe_delta_mm: -0.09405517578125
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: mixed
    quantised_nodes: 36
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    quantised_convs: 5
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 7.337
    batch_1_min: 2.974
    batch_4: 18.399
    batch_4_min: 12.731
    cpu_1thread_batch_1: 3.729
    cpu_1thread_batch_1_min: 3.534
    cpu_1thread_batch_4: 8.281
    cpu_1thread_batch_4_min: 7.673
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.72
    speedup_vs_fp32:
      batch_1: 1.274
      batch_1_min: 2.626
      cpu_1thread_batch_1: 1.584
      batch_4: 1.459
      batch_4_min: 1.324
      cpu_1thread_batch_4: 1.584
    goal_speedup: 1.8
    meets_goal: false
- name: mesh-ir-fp32
  task: mesh
  subset: ir
  precision: fp32
  file: mesh_ir_fp32.onnx
  inputs:
  - name: ir
    shape:
    - batch
    - 1
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 62484284757f9d7f5e3191e142368f34d326e239a0b56e2b8f228b61ecfc1e44
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 4.649162292480469e-06
    max_abs_betas: 5.364418029785156e-07
    max_abs_cam: 4.470348358154297e-07
    max_abs_confidences: 8.568167686462402e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 14.573
    batch_1_min: 10.486
    batch_4: 38.589
    batch_4_min: 24.801
    cpu_1thread_batch_1: 6.331
    cpu_1thread_batch_1_min: 5.928
    cpu_1thread_batch_4: 14.378
    cpu_1thread_batch_4_min: 12.654
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.77
- name: mesh-ir-int8
  task: mesh
  subset: ir
  precision: int8
  file: mesh_ir_int8.onnx
  inputs:
  - name: ir
    shape:
    - batch
    - 1
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 201f744f58d25f9982a55a0401486a5cff002ec68d132cb0e1c6e6922cf75cf8
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 7.371237277984619
    pa_mpjpe_vs_fp32_mm: 4.288288116455078
    max_abs_rotmat_vs_fp32: 0.13352859020233154
    max_abs_betas_vs_fp32: 0.2544761896133423
    max_abs_cam_vs_fp32: 0.09278935194015503
    max_abs_confidences_vs_fp32: 0.001590639352798462
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 8.260820388793945
    pa_mpjpe_vs_fp32_mm: 3.4238014221191406
    max_abs_rotmat_vs_fp32: 0.41309523582458496
    max_abs_betas_vs_fp32: 0.245796799659729
    max_abs_cam_vs_fp32: 0.14796024560928345
    max_abs_confidences_vs_fp32: 0.01780521869659424
    mpjpe_gt_fp32_mm: 314.38409423828125
    pa_mpjpe_gt_fp32_mm: 164.72076416015625
    mpjpe_gt_int8_mm: 313.8455810546875
    pa_mpjpe_gt_int8_mm: 164.37588500976562
    mpjpe_delta_mm: -0.53851318359375
    pa_mpjpe_delta_mm: -0.344879150390625
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: mixed
    quantised_nodes: 36
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    quantised_convs: 5
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 7.952
    batch_1_min: 3.548
    batch_4: 23.289
    batch_4_min: 16.834
    cpu_1thread_batch_1: 3.835
    cpu_1thread_batch_1_min: 3.548
    cpu_1thread_batch_4: 8.806
    cpu_1thread_batch_4_min: 7.717
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.77
    speedup_vs_fp32:
      batch_1: 1.833
      batch_1_min: 2.955
      cpu_1thread_batch_1: 1.651
      batch_4: 1.657
      batch_4_min: 1.473
      cpu_1thread_batch_4: 1.633
    goal_speedup: 1.8
    meets_goal: false
- name: mesh-rgb+lidar-fp32
  task: mesh
  subset: rgb+lidar
  precision: fp32
  file: mesh_rgb+lidar_fp32.onnx
  inputs:
  - name: rgb
    shape:
    - batch
    - 3
    - 128
    - 96
    dtype: float32
  - name: lidar
    shape:
    - batch
    - 2
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 61a4f57a5623466b2102b354cfda05713a2ce98ddb5a924255331092ad72c497
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.7583370208740234e-06
    max_abs_betas: 9.5367431640625e-07
    max_abs_cam: 2.980232238769531e-07
    max_abs_confidences: 8.940696716308594e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 18.242
    batch_1_min: 16.496
    batch_4: 54.243
    batch_4_min: 49.348
    cpu_1thread_batch_1: 7.836
    cpu_1thread_batch_1_min: 7.288
    cpu_1thread_batch_4: 25.267
    cpu_1thread_batch_4_min: 24.657
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.98
- name: mesh-rgb+lidar-int8
  task: mesh
  subset: rgb+lidar
  precision: int8
  file: mesh_rgb+lidar_int8.onnx
  inputs:
  - name: rgb
    shape:
    - batch
    - 3
    - 128
    - 96
    dtype: float32
  - name: lidar
    shape:
    - batch
    - 2
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: b423feb2a3503a99b5b1eadcb5b058bdb8e30c290e03741c9fa056454cdaa24e
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 3.456637382507324
    pa_mpjpe_vs_fp32_mm: 1.8061717748641968
    max_abs_rotmat_vs_fp32: 0.04521912336349487
    max_abs_betas_vs_fp32: 0.07716208696365356
    max_abs_cam_vs_fp32: 0.026543796062469482
    max_abs_confidences_vs_fp32: 0.001784294843673706
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 12.760717391967773
    pa_mpjpe_vs_fp32_mm: 3.0328304767608643
    max_abs_rotmat_vs_fp32: 0.5973501205444336
    max_abs_betas_vs_fp32: 0.5384536385536194
    max_abs_cam_vs_fp32: 0.20811516046524048
    max_abs_confidences_vs_fp32: 0.004509091377258301
    mpjpe_gt_fp32_mm: 377.9125061035156
    pa_mpjpe_gt_fp32_mm: 178.54556274414062
    mpjpe_gt_int8_mm: 376.99371337890625
    pa_mpjpe_gt_int8_mm: 178.3355712890625
    mpjpe_delta_mm: -0.918792724609375
    pa_mpjpe_delta_mm: -0.209991455078125
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: mixed
    quantised_nodes: 41
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    quantised_convs: 10
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 14.787
    batch_1_min: 10.477
    batch_4: 39.958
    batch_4_min: 35.141
    cpu_1thread_batch_1: 5.23
    cpu_1thread_batch_1_min: 4.785
    cpu_1thread_batch_4: 17.725
    cpu_1thread_batch_4_min: 16.628
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.98
    speedup_vs_fp32:
      batch_1: 1.234
      batch_1_min: 1.574
      cpu_1thread_batch_1: 1.498
      batch_4: 1.358
      batch_4_min: 1.404
      cpu_1thread_batch_4: 1.426
    goal_speedup: 1.8
    meets_goal: false
- name: mesh-rgb+ir-fp32
  task: mesh
  subset: rgb+ir
  precision: fp32
  file: mesh_rgb+ir_fp32.onnx
  inputs:
  - name: rgb
    shape:
    - batch
    - 3
    - 128
    - 96
    dtype: float32
  - name: ir
    shape:
    - batch
    - 1
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 50fdddc23141493a11f957fe2a4986c56e6fa4f951be3f03aac551e5ec271404
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.043081283569336e-05
    max_abs_betas: 8.344650268554688e-07
    max_abs_cam: 5.960464477539062e-07
    max_abs_confidences: 7.450580596923828e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 15.377
    batch_1_min: 9.812
    batch_4: 48.581
    batch_4_min: 32.658
    cpu_1thread_batch_1: 8.205
    cpu_1thread_batch_1_min: 7.506
    cpu_1thread_batch_4: 25.308
    cpu_1thread_batch_4_min: 24.656
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.84
- name: mesh-rgb+ir-int8
  task: mesh
  subset: rgb+ir
  precision: int8
  file: mesh_rgb+ir_int8.onnx
  inputs:
  - name: rgb
    shape:
    - batch
    - 3
    - 128
    - 96
    dtype: float32
  - name: ir
    shape:
    - batch
    - 1
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: d715eaf30a38d4945fbc89779122cf82dfd88a083c049f6775302efcec9d147e
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 3.8409512042999268
    pa_mpjpe_vs_fp32_mm: 2.0815253257751465
    max_abs_rotmat_vs_fp32: 0.08585929870605469
    max_abs_betas_vs_fp32: 0.11784237623214722
    max_abs_cam_vs_fp32: 0.036078691482543945
    max_abs_confidences_vs_fp32: 0.0007741153240203857
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 8.224671363830566
    pa_mpjpe_vs_fp32_mm: 3.389854907989502
    max_abs_rotmat_vs_fp32: 0.2612917721271515
    max_abs_betas_vs_fp32: 0.35993826389312744
    max_abs_cam_vs_fp32: 0.2124301791191101
    max_abs_confidences_vs_fp32: 0.008358985185623169
    mpjpe_gt_fp32_mm: 314.21551513671875
    pa_mpjpe_gt_fp32_mm: 165.1912841796875
    mpjpe_gt_int8_mm: 313.67730712890625
    pa_mpjpe_gt_int8_mm: 164.9296875
    mpjpe_delta_mm: -0.5382080078125
    pa_mpjpe_delta_mm: -0.2615966796875
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: mixed
    quantised_nodes: 41
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    quantised_convs: 10
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 13.664
    batch_1_min: 9.016
    batch_4: 37.437
    batch_4_min: 26.422
    cpu_1thread_batch_1: 5.495
    cpu_1thread_batch_1_min: 4.824
    cpu_1thread_batch_4: 17.955
    cpu_1thread_batch_4_min: 16.712
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.84
    speedup_vs_fp32:
      batch_1: 1.125
      batch_1_min: 1.088
      cpu_1thread_batch_1: 1.493
      batch_4: 1.298
      batch_4_min: 1.236
      cpu_1thread_batch_4: 1.41
    goal_speedup: 1.8
    meets_goal: false
- name: mesh-lidar+ir-fp32
  task: mesh
  subset: lidar+ir
  precision: fp32
  file: mesh_lidar+ir_fp32.onnx
  inputs:
  - name: lidar
    shape:
    - batch
    - 2
    - 128
    - 96
    dtype: float32
  - name: ir
    shape:
    - batch
    - 1
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 8a7846b733a138629ac25ae457773fd07efcb6dc7eb26d76a3d44c72e154340e
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 8.910894393920898e-06
    max_abs_betas: 1.7881393432617188e-06
    max_abs_cam: 7.897615432739258e-07
    max_abs_confidences: 1.0617077350616455e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 16.842
    batch_1_min: 14.831
    batch_4: 46.157
    batch_4_min: 32.106
    cpu_1thread_batch_1: 7.815
    cpu_1thread_batch_1_min: 7.148
    cpu_1thread_batch_4: 25.267
    cpu_1thread_batch_4_min: 24.132
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.75
- name: mesh-lidar+ir-int8
  task: mesh
  subset: lidar+ir
  precision: int8
  file: mesh_lidar+ir_int8.onnx
  inputs:
  - name: lidar
    shape:
    - batch
    - 2
    - 128
    - 96
    dtype: float32
  - name: ir
    shape:
    - batch
    - 1
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 6561d2edf215f82a535dcd050fe6a40422c044c34bd5db5e117be383846a07b4
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 3.4435386657714844
    pa_mpjpe_vs_fp32_mm: 1.843098521232605
    max_abs_rotmat_vs_fp32: 0.04152023792266846
    max_abs_betas_vs_fp32: 0.0847930908203125
    max_abs_cam_vs_fp32: 0.032305002212524414
    max_abs_confidences_vs_fp32: 0.0010054409503936768
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 7.919085502624512
    pa_mpjpe_vs_fp32_mm: 3.0778121948242188
    max_abs_rotmat_vs_fp32: 0.4774306118488312
    max_abs_betas_vs_fp32: 0.25956833362579346
    max_abs_cam_vs_fp32: 0.15591606497764587
    max_abs_confidences_vs_fp32: 0.005688130855560303
    mpjpe_gt_fp32_mm: 314.15875244140625
    pa_mpjpe_gt_fp32_mm: 165.56231689453125
    mpjpe_gt_int8_mm: 314.6923828125
    pa_mpjpe_gt_int8_mm: 165.4517059326172
    mpjpe_delta_mm: 0.53363037109375
    pa_mpjpe_delta_mm: -0.1106109619140625
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: mixed
    quantised_nodes: 41
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    quantised_convs: 10
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 13.92
    batch_1_min: 8.919
    batch_4: 38.602
    batch_4_min: 33.461
    cpu_1thread_batch_1: 5.092
    cpu_1thread_batch_1_min: 4.811
    cpu_1thread_batch_4: 18.425
    cpu_1thread_batch_4_min: 17.473
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.75
    speedup_vs_fp32:
      batch_1: 1.21
      batch_1_min: 1.663
      cpu_1thread_batch_1: 1.535
      batch_4: 1.196
      batch_4_min: 0.96
      cpu_1thread_batch_4: 1.371
    goal_speedup: 1.8
    meets_goal: false
- name: mesh-rgb+lidar+ir-fp32
  task: mesh
  subset: rgb+lidar+ir
  precision: fp32
  file: mesh_rgb+lidar+ir_fp32.onnx
  inputs:
  - name: rgb
    shape:
    - batch
    - 3
    - 128
    - 96
    dtype: float32
  - name: lidar
    shape:
    - batch
    - 2
    - 128
    - 96
    dtype: float32
  - name: ir
    shape:
    - batch
    - 1
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 448f1b93862f7555280076878ffac0922bf491d575a7633791507a63550ee4b1
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.773238182067871e-05
    max_abs_betas: 1.7881393432617188e-06
    max_abs_cam: 6.705522537231445e-07
    max_abs_confidences: 7.82310962677002e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 21.668
    batch_1_min: 15.954
    batch_4: 56.256
    batch_4_min: 46.05
    cpu_1thread_batch_1: 10.295
    cpu_1thread_batch_1_min: 9.741
    cpu_1thread_batch_4: 40.23
    cpu_1thread_batch_4_min: 36.455
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.9
- name: mesh-rgb+lidar+ir-int8
  task: mesh
  subset: rgb+lidar+ir
  precision: int8
  file: mesh_rgb+lidar+ir_int8.onnx
  inputs:
  - name: rgb
    shape:
    - batch
    - 3
    - 128
    - 96
    dtype: float32
  - name: lidar
    shape:
    - batch
    - 2
    - 128
    - 96
    dtype: float32
  - name: ir
    shape:
    - batch
    - 1
    - 128
    - 96
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 50c7b6c366e2752abb4e9b5ef35db0ebbb4d87c3abd09e49c4c744b0f8776424
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 3.2609052658081055
    pa_mpjpe_vs_fp32_mm: 1.6802339553833008
    max_abs_rotmat_vs_fp32: 0.044615864753723145
    max_abs_betas_vs_fp32: 0.07186633348464966
    max_abs_cam_vs_fp32: 0.02363795042037964
    max_abs_confidences_vs_fp32: 0.0009334087371826172
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 7.820376396179199
    pa_mpjpe_vs_fp32_mm: 3.187795400619507
    max_abs_rotmat_vs_fp32: 0.24965792894363403
    max_abs_betas_vs_fp32: 0.2832205295562744
    max_abs_cam_vs_fp32: 0.18160662055015564
    max_abs_confidences_vs_fp32: 0.009762704372406006
    mpjpe_gt_fp32_mm: 314.1766662597656
    pa_mpjpe_gt_fp32_mm: 165.67813110351562
    mpjpe_gt_int8_mm: 313.9593505859375
    pa_mpjpe_gt_int8_mm: 165.56826782226562
    mpjpe_delta_mm: -0.217315673828125
    pa_mpjpe_delta_mm: -0.10986328125
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: mixed
    quantised_nodes: 46
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    quantised_convs: 15
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 16.093
    batch_1_min: 11.456
    batch_4: 56.417
    batch_4_min: 48.399
    cpu_1thread_batch_1: 7.04
    cpu_1thread_batch_1_min: 6.431
    cpu_1thread_batch_4: 28.286
    cpu_1thread_batch_4_min: 26.528
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.9
    speedup_vs_fp32:
      batch_1: 1.346
      batch_1_min: 1.393
      cpu_1thread_batch_1: 1.462
      batch_4: 0.997
      batch_4_min: 0.951
      cpu_1thread_batch_4: 1.422
    goal_speedup: 1.8
    meets_goal: false
