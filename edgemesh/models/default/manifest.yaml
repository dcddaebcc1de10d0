format: edgemesh-manifest/1
crop:
  height: 64
  width: 48
  box_scale: 1.2
  focal_px: 1250.0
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
  lidar_fill_px: 3
body_model:
  name: edgemesh-anny-smpl-v1
  identity: 1ef6a99074b58334
opset: 17
source_checkpoint:
  file: ../../../export/checkpoints/default/ckpt.pt
  sha256: a3638b82eace4d0fd96e5d68568084804ee6886c5cb0d450dd455d91d041d3d5
weights:
  files:
  - file: weights.bin
    sha256: b20f616f6deba2829b242a460c47d569fe891f572ff514d511988a67f86da1d1
    bytes: 16615488
  - file: weights_1.bin
    sha256: e572eef403c23c64e47219b48f1ead45c6e7260cb2c5e62bd8ae44e6d3e12b50
    bytes: 10607680
model:
  size: tiny
  config:
    size: tiny
    crop_hw:
    - 64
    - 48
    patch: 16
    patch_padding: 0
    patch_embed: separate
    embed_channels: 3
    stem: cnn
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
    aux_token_joints: false
    aux_heading: true
    root_bins: 48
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
  folder: data/samples_64_heldout
  split: val
  accuracy_reference: ground_truth
  per_subset:
    rgb:
      calibration: 256
      accuracy: 4000
    lidar:
      calibration: 256
      accuracy: 4000
    ir:
      calibration: 256
      accuracy: 3266
    rgb+lidar:
      calibration: 256
      accuracy: 4000
    rgb+ir:
      calibration: 256
      accuracy: 3266
    lidar+ir:
      calibration: 256
      accuracy: 3266
    rgb+lidar+ir:
      calibration: 256
      accuracy: 3266
  int8_mode: static_full
  method: minmax
  activations: s8
limits:
  parity_max_abs: 0.0001
  min_calibration_samples: 32
  default_calibration_samples: 128
  min_accuracy_samples: 16
  max_accuracy_samples: 4000
  int8_max_median_mpjpe_vs_fp32_mm: 10.0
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
  command: edgemesh export export/checkpoints/default/ckpt.pt -o edgemesh/models/default
    --int8 --calibration data/samples_64_heldout --calibration-split val --calibration-count
    256 --int8-mode static_full --overwrite
  torch: 2.13.0+cpu
  onnx: 1.24.0
  onnxruntime: 1.32.0
  onnxslim: 0.1.98
  body_model_file: null
  box_scale_from: data/samples_64/meta.yaml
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
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 70f1e45c925de608f9dd53a1c51dd65d6a2772838ddbe3ca0d072190a2373dfe
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.5762786865234375e-07
    max_abs_betas: 3.2782554626464844e-07
    max_abs_cam: 1.9371509552001953e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 1105
    nodes_after: 587
  latency_ms:
    batch_1: 1.65
    batch_1_min: 1.409
    batch_4: 7.991
    batch_4_min: 5.138
    cpu_1thread_batch_1: 1.966
    cpu_1thread_batch_1_min: 1.911
    cpu_1thread_batch_4: 6.182
    cpu_1thread_batch_4_min: 6.031
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.1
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
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 1ff242ec319e57ad3ef9fcfedb3866164ee29d0d07800222dae29e12294e3d01
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.4458162784576416
    median_mpjpe_vs_fp32_mm: 1.253908395767212
    pa_mpjpe_vs_fp32_mm: 1.2874047756195068
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.02441936731338501
    max_abs_betas_vs_fp32: 0.006195187568664551
    max_abs_cam_vs_fp32: 0.010359227657318115
    max_abs_confidences_vs_fp32: 0.0018877983093261719
  accuracy:
    samples: 4000
    joints: 24
    mpjpe_vs_fp32_mm: 23.728313446044922
    median_mpjpe_vs_fp32_mm: 0.9416927099227905
    pa_mpjpe_vs_fp32_mm: 1.6175763607025146
    root_flip_share_vs_fp32: 0.03875
    max_abs_rotmat_vs_fp32: 1.9895622730255127
    max_abs_betas_vs_fp32: 0.031033694744110107
    max_abs_cam_vs_fp32: 0.05926994979381561
    max_abs_confidences_vs_fp32: 0.040444761514663696
    mpjpe_gt_fp32_mm: 367.6266174316406
    pa_mpjpe_gt_fp32_mm: 130.66574096679688
    mpjpe_gt_int8_mm: 367.3896179199219
    pa_mpjpe_gt_int8_mm: 130.67233276367188
    mpjpe_delta_mm: -0.23699951171875
    pa_mpjpe_delta_mm: 0.006591796875
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 611
    nodes_after: 558
  quantisation:
    mode: static_full
    quantised_nodes: 40
    quantised_convs: 9
    preprocess: symbolic_shape
    activations: u8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    calibration_samples: 256
  latency_ms:
    batch_1: 1.137
    batch_1_min: 1.01
    batch_4: 7.069
    batch_4_min: 2.773
    cpu_1thread_batch_1: 1.084
    cpu_1thread_batch_1_min: 1.031
    cpu_1thread_batch_4: 2.872
    cpu_1thread_batch_4_min: 2.773
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.1
    speedup_vs_fp32:
      batch_1: 1.451
      batch_1_min: 1.395
      cpu_1thread_batch_1: 1.814
      batch_4: 1.13
      batch_4_min: 1.853
      cpu_1thread_batch_4: 2.153
    goal_speedup: 1.8
    meets_goal: false
    meets_goal_cpu_1thread: true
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
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: f2b92f6f168706f2c26a9ff546a86c52e6ceeec8eee3fae59d953662b0e59ee3
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.1175870895385742e-06
    max_abs_betas: 2.086162567138672e-07
    max_abs_cam: 1.1920928955078125e-07
    max_abs_confidences: 8.195638656616211e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 1105
    nodes_after: 587
  latency_ms:
    batch_1: 2.271
    batch_1_min: 1.563
    batch_4: 7.252
    batch_4_min: 4.688
    cpu_1thread_batch_1: 2.309
    cpu_1thread_batch_1_min: 2.066
    cpu_1thread_batch_4: 6.872
    cpu_1thread_batch_4_min: 6.473
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.16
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
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: e5c07400f9110acf9eefaecb7fff85b5ae32c7322807dd91086d38b7db004a50
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 77.5185546875
    median_mpjpe_vs_fp32_mm: 1.4718012809753418
    pa_mpjpe_vs_fp32_mm: 1.5871193408966064
    root_flip_share_vs_fp32: 0.125
    max_abs_rotmat_vs_fp32: 1.2117081880569458
    max_abs_betas_vs_fp32: 0.0036378279328346252
    max_abs_cam_vs_fp32: 0.011532843112945557
    max_abs_confidences_vs_fp32: 0.00018364191055297852
  accuracy:
    samples: 4000
    joints: 24
    mpjpe_vs_fp32_mm: 15.749794006347656
    median_mpjpe_vs_fp32_mm: 0.780881404876709
    pa_mpjpe_vs_fp32_mm: 1.2223695516586304
    root_flip_share_vs_fp32: 0.02675
    max_abs_rotmat_vs_fp32: 1.989475965499878
    max_abs_betas_vs_fp32: 0.022064387798309326
    max_abs_cam_vs_fp32: 0.03415374457836151
    max_abs_confidences_vs_fp32: 0.043876051902770996
    mpjpe_gt_fp32_mm: 353.1955261230469
    pa_mpjpe_gt_fp32_mm: 125.42414093017578
    mpjpe_gt_int8_mm: 353.69891357421875
    pa_mpjpe_gt_int8_mm: 125.43887329101562
    mpjpe_delta_mm: 0.503387451171875
    pa_mpjpe_delta_mm: 0.01473236083984375
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 611
    nodes_after: 558
  quantisation:
    mode: static_full
    quantised_nodes: 40
    quantised_convs: 9
    preprocess: symbolic_shape
    activations: u8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    calibration_samples: 256
  latency_ms:
    batch_1: 1.399
    batch_1_min: 1.138
    batch_4: 3.093
    batch_4_min: 2.548
    cpu_1thread_batch_1: 1.252
    cpu_1thread_batch_1_min: 1.126
    cpu_1thread_batch_4: 3.25
    cpu_1thread_batch_4_min: 2.978
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.16
    speedup_vs_fp32:
      batch_1: 1.623
      batch_1_min: 1.373
      cpu_1thread_batch_1: 1.844
      batch_4: 2.345
      batch_4_min: 1.84
      cpu_1thread_batch_4: 2.114
    goal_speedup: 1.8
    meets_goal: false
    meets_goal_cpu_1thread: true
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
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 96d2eacfd64713f9b80fd20e42016a349f6733f09b2ef7c2f891f7b657b8583c
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 7.972121238708496e-07
    max_abs_betas: 2.086162567138672e-07
    max_abs_cam: 1.3783574104309082e-07
    max_abs_confidences: 5.960464477539063e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 1105
    nodes_after: 587
  latency_ms:
    batch_1: 1.771
    batch_1_min: 1.605
    batch_4: 5.681
    batch_4_min: 5.04
    cpu_1thread_batch_1: 2.32
    cpu_1thread_batch_1_min: 2.212
    cpu_1thread_batch_4: 6.604
    cpu_1thread_batch_4_min: 6.38
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.22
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
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 5034f6afeb73dab5195e5199b076be8a2fc81f7ad8bc6ba1e5c2d2da2640a926
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 35.965087890625
    median_mpjpe_vs_fp32_mm: 1.4941589832305908
    pa_mpjpe_vs_fp32_mm: 1.8928890228271484
    root_flip_share_vs_fp32: 0.125
    max_abs_rotmat_vs_fp32: 1.843392014503479
    max_abs_betas_vs_fp32: 0.016720835119485855
    max_abs_cam_vs_fp32: 0.013298168778419495
    max_abs_confidences_vs_fp32: 0.001536935567855835
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 18.230810165405273
    median_mpjpe_vs_fp32_mm: 1.0842158794403076
    pa_mpjpe_vs_fp32_mm: 1.6923490762710571
    root_flip_share_vs_fp32: 0.029393753827311696
    max_abs_rotmat_vs_fp32: 1.9895570278167725
    max_abs_betas_vs_fp32: 0.027262777090072632
    max_abs_cam_vs_fp32: 0.03710579872131348
    max_abs_confidences_vs_fp32: 0.07483094930648804
    mpjpe_gt_fp32_mm: 318.31396484375
    pa_mpjpe_gt_fp32_mm: 121.18219757080078
    mpjpe_gt_int8_mm: 318.1339111328125
    pa_mpjpe_gt_int8_mm: 121.19300079345703
    mpjpe_delta_mm: -0.1800537109375
    pa_mpjpe_delta_mm: 0.01080322265625
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 611
    nodes_after: 558
  quantisation:
    mode: static_full
    quantised_nodes: 40
    quantised_convs: 9
    preprocess: symbolic_shape
    activations: u8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    calibration_samples: 256
  latency_ms:
    batch_1: 1.425
    batch_1_min: 1.327
    batch_4: 4.69
    batch_4_min: 2.555
    cpu_1thread_batch_1: 1.258
    cpu_1thread_batch_1_min: 1.166
    cpu_1thread_batch_4: 3.28
    cpu_1thread_batch_4_min: 3.027
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.22
    speedup_vs_fp32:
      batch_1: 1.243
      batch_1_min: 1.209
      cpu_1thread_batch_1: 1.844
      batch_4: 1.211
      batch_4_min: 1.973
      cpu_1thread_batch_4: 2.013
    goal_speedup: 1.8
    meets_goal: false
    meets_goal_cpu_1thread: true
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
    - 64
    - 48
    dtype: float32
  - name: lidar
    shape:
    - batch
    - 2
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 2604d14b4e7caa4fcdb2c4f74e1a3135eea5127623ff6d98c233ed5af8a87323
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.1324882507324219e-06
    max_abs_betas: 2.086162567138672e-07
    max_abs_cam: 1.341104507446289e-07
    max_abs_confidences: 6.705522537231445e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 1133
    nodes_after: 608
  latency_ms:
    batch_1: 3.787
    batch_1_min: 2.511
    batch_4: 11.615
    batch_4_min: 8.868
    cpu_1thread_batch_1: 3.748
    cpu_1thread_batch_1_min: 3.671
    cpu_1thread_batch_4: 11.899
    cpu_1thread_batch_4_min: 11.527
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.39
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
    - 64
    - 48
    dtype: float32
  - name: lidar
    shape:
    - batch
    - 2
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: d6dc668718e6d8930169c763cb17f778293a033c4df4101c8a235de179cd4ec3
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.8171039819717407
    median_mpjpe_vs_fp32_mm: 1.3757368326187134
    pa_mpjpe_vs_fp32_mm: 1.466805338859558
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.02548271417617798
    max_abs_betas_vs_fp32: 0.004980921745300293
    max_abs_cam_vs_fp32: 0.007166087627410889
    max_abs_confidences_vs_fp32: 0.0009228289127349854
  accuracy:
    samples: 4000
    joints: 24
    mpjpe_vs_fp32_mm: 16.613981246948242
    median_mpjpe_vs_fp32_mm: 0.8597239255905151
    pa_mpjpe_vs_fp32_mm: 1.270538568496704
    root_flip_share_vs_fp32: 0.02575
    max_abs_rotmat_vs_fp32: 1.989732265472412
    max_abs_betas_vs_fp32: 0.020075440406799316
    max_abs_cam_vs_fp32: 0.03432565927505493
    max_abs_confidences_vs_fp32: 0.04047369956970215
    mpjpe_gt_fp32_mm: 347.30963134765625
    pa_mpjpe_gt_fp32_mm: 124.72276306152344
    mpjpe_gt_int8_mm: 345.9956359863281
    pa_mpjpe_gt_int8_mm: 124.72846984863281
    mpjpe_delta_mm: -1.313995361328125
    pa_mpjpe_delta_mm: 0.005706787109375
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 686
    nodes_after: 633
  quantisation:
    mode: static_full
    quantised_nodes: 49
    quantised_convs: 18
    preprocess: symbolic_shape
    activations: u8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    calibration_samples: 256
  latency_ms:
    batch_1: 2.098
    batch_1_min: 1.644
    batch_4: 4.68
    batch_4_min: 4.286
    cpu_1thread_batch_1: 1.88
    cpu_1thread_batch_1_min: 1.747
    cpu_1thread_batch_4: 5.473
    cpu_1thread_batch_4_min: 5.198
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.39
    speedup_vs_fp32:
      batch_1: 1.805
      batch_1_min: 1.527
      cpu_1thread_batch_1: 1.994
      batch_4: 2.482
      batch_4_min: 2.069
      cpu_1thread_batch_4: 2.174
    goal_speedup: 1.8
    meets_goal: true
    meets_goal_cpu_1thread: true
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
    - 64
    - 48
    dtype: float32
  - name: ir
    shape:
    - batch
    - 1
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 1c286fc608cbc18256ac0e9f99ec1428653343674127bbafd132faf6842de340
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 6.183981895446777e-07
    max_abs_betas: 2.682209014892578e-07
    max_abs_cam: 1.7136335372924805e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 1133
    nodes_after: 608
  latency_ms:
    batch_1: 4.412
    batch_1_min: 2.551
    batch_4: 12.548
    batch_4_min: 8.652
    cpu_1thread_batch_1: 3.799
    cpu_1thread_batch_1_min: 3.71
    cpu_1thread_batch_4: 11.65
    cpu_1thread_batch_4_min: 11.429
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.35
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
    - 64
    - 48
    dtype: float32
  - name: ir
    shape:
    - batch
    - 1
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 8766387fcfa8cafbcacadffd2bd4f412c1959989d5e17285bc037c151fc76f66
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 43.846946716308594
    median_mpjpe_vs_fp32_mm: 2.5241031646728516
    pa_mpjpe_vs_fp32_mm: 1.5026748180389404
    root_flip_share_vs_fp32: 0.125
    max_abs_rotmat_vs_fp32: 1.8467556238174438
    max_abs_betas_vs_fp32: 0.011268705129623413
    max_abs_cam_vs_fp32: 0.016092538833618164
    max_abs_confidences_vs_fp32: 0.0036955177783966064
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 18.914716720581055
    median_mpjpe_vs_fp32_mm: 1.039426326751709
    pa_mpjpe_vs_fp32_mm: 1.5716365575790405
    root_flip_share_vs_fp32: 0.031230863441518677
    max_abs_rotmat_vs_fp32: 1.9892761707305908
    max_abs_betas_vs_fp32: 0.02075609564781189
    max_abs_cam_vs_fp32: 0.03511357307434082
    max_abs_confidences_vs_fp32: 0.08864060044288635
    mpjpe_gt_fp32_mm: 314.5166931152344
    pa_mpjpe_gt_fp32_mm: 120.3743667602539
    mpjpe_gt_int8_mm: 314.574951171875
    pa_mpjpe_gt_int8_mm: 120.3723373413086
    mpjpe_delta_mm: 0.058258056640625
    pa_mpjpe_delta_mm: -0.0020294189453125
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 686
    nodes_after: 633
  quantisation:
    mode: static_full
    quantised_nodes: 49
    quantised_convs: 18
    preprocess: symbolic_shape
    activations: u8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    calibration_samples: 256
  latency_ms:
    batch_1: 2.005
    batch_1_min: 1.644
    batch_4: 5.262
    batch_4_min: 4.237
    cpu_1thread_batch_1: 1.992
    cpu_1thread_batch_1_min: 1.848
    cpu_1thread_batch_4: 5.416
    cpu_1thread_batch_4_min: 5.159
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.35
    speedup_vs_fp32:
      batch_1: 2.2
      batch_1_min: 1.552
      cpu_1thread_batch_1: 1.907
      batch_4: 2.385
      batch_4_min: 2.042
      cpu_1thread_batch_4: 2.151
    goal_speedup: 1.8
    meets_goal: true
    meets_goal_cpu_1thread: true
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
    - 64
    - 48
    dtype: float32
  - name: ir
    shape:
    - batch
    - 1
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 6d3653c0d6bd9041fc0717eb623ad6830f918b78d5c6ab21efb20f3d46053fe7
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 4.917383193969727e-07
    max_abs_betas: 1.7881393432617188e-07
    max_abs_cam: 1.601874828338623e-07
    max_abs_confidences: 6.705522537231445e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 1133
    nodes_after: 608
  latency_ms:
    batch_1: 7.843
    batch_1_min: 3.781
    batch_4: 17.808
    batch_4_min: 9.796
    cpu_1thread_batch_1: 4.181
    cpu_1thread_batch_1_min: 4.007
    cpu_1thread_batch_4: 11.764
    cpu_1thread_batch_4_min: 11.647
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.43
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
    - 64
    - 48
    dtype: float32
  - name: ir
    shape:
    - batch
    - 1
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: e3effc3b217184ac67064430d51f1c594f37dff8a8066f50c4d351c293430eab
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.7382729053497314
    median_mpjpe_vs_fp32_mm: 1.0558243989944458
    pa_mpjpe_vs_fp32_mm: 1.2533738613128662
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.03458830714225769
    max_abs_betas_vs_fp32: 0.010107431560754776
    max_abs_cam_vs_fp32: 0.013467639684677124
    max_abs_confidences_vs_fp32: 0.00377538800239563
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 15.212920188903809
    median_mpjpe_vs_fp32_mm: 0.9348793029785156
    pa_mpjpe_vs_fp32_mm: 1.3806264400482178
    root_flip_share_vs_fp32: 0.023270055113288425
    max_abs_rotmat_vs_fp32: 1.9895654916763306
    max_abs_betas_vs_fp32: 0.021512284874916077
    max_abs_cam_vs_fp32: 0.02181696891784668
    max_abs_confidences_vs_fp32: 0.06556084752082825
    mpjpe_gt_fp32_mm: 314.87591552734375
    pa_mpjpe_gt_fp32_mm: 118.98048400878906
    mpjpe_gt_int8_mm: 313.4265441894531
    pa_mpjpe_gt_int8_mm: 118.99659729003906
    mpjpe_delta_mm: -1.449371337890625
    pa_mpjpe_delta_mm: 0.01611328125
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 686
    nodes_after: 633
  quantisation:
    mode: static_full
    quantised_nodes: 49
    quantised_convs: 18
    preprocess: symbolic_shape
    activations: u8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    calibration_samples: 256
  latency_ms:
    batch_1: 2.944
    batch_1_min: 2.43
    batch_4: 10.539
    batch_4_min: 5.964
    cpu_1thread_batch_1: 2.204
    cpu_1thread_batch_1_min: 2.033
    cpu_1thread_batch_4: 5.304
    cpu_1thread_batch_4_min: 5.202
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.43
    speedup_vs_fp32:
      batch_1: 2.664
      batch_1_min: 1.556
      cpu_1thread_batch_1: 1.897
      batch_4: 1.69
      batch_4_min: 1.643
      cpu_1thread_batch_4: 2.218
    goal_speedup: 1.8
    meets_goal: false
    meets_goal_cpu_1thread: true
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
    - 64
    - 48
    dtype: float32
  - name: lidar
    shape:
    - batch
    - 2
    - 64
    - 48
    dtype: float32
  - name: ir
    shape:
    - batch
    - 1
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: aa19309e6ba5271f818a5667fb806cd582dd1b5060524d8594648546031d95a4
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 6.556510925292969e-07
    max_abs_betas: 4.470348358154297e-07
    max_abs_cam: 1.4901161193847656e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 1161
    nodes_after: 629
  latency_ms:
    batch_1: 8.733
    batch_1_min: 4.764
    batch_4: 25.486
    batch_4_min: 13.552
    cpu_1thread_batch_1: 5.505
    cpu_1thread_batch_1_min: 5.36
    cpu_1thread_batch_4: 16.39
    cpu_1thread_batch_4_min: 16.106
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.58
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
    - 64
    - 48
    dtype: float32
  - name: lidar
    shape:
    - batch
    - 2
    - 64
    - 48
    dtype: float32
  - name: ir
    shape:
    - batch
    - 1
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: d122947711baab216333ed0e247aefce7c8ed834aebf6a933a41a26f6327d1e8
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 2.1230008602142334
    median_mpjpe_vs_fp32_mm: 2.178770065307617
    pa_mpjpe_vs_fp32_mm: 1.5460717678070068
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.026787757873535156
    max_abs_betas_vs_fp32: 0.012196928262710571
    max_abs_cam_vs_fp32: 0.01271522045135498
    max_abs_confidences_vs_fp32: 0.0037048757076263428
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 16.24606704711914
    median_mpjpe_vs_fp32_mm: 0.9138931035995483
    pa_mpjpe_vs_fp32_mm: 1.338896632194519
    root_flip_share_vs_fp32: 0.025719534598897736
    max_abs_rotmat_vs_fp32: 1.9892951250076294
    max_abs_betas_vs_fp32: 0.021360725164413452
    max_abs_cam_vs_fp32: 0.027560770511627197
    max_abs_confidences_vs_fp32: 0.050956666469573975
    mpjpe_gt_fp32_mm: 313.59759521484375
    pa_mpjpe_gt_fp32_mm: 119.09130096435547
    mpjpe_gt_int8_mm: 314.0592041015625
    pa_mpjpe_gt_int8_mm: 119.09382629394531
    mpjpe_delta_mm: 0.46160888671875
    pa_mpjpe_delta_mm: 0.00252532958984375
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 761
    nodes_after: 708
  quantisation:
    mode: static_full
    quantised_nodes: 58
    quantised_convs: 27
    preprocess: symbolic_shape
    activations: u8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/embed/
    - /model/blocks.
    - /model/head/
    op_types:
    - Conv
    - MatMul
    calibration_samples: 256
  latency_ms:
    batch_1: 6.908
    batch_1_min: 2.991
    batch_4: 14.041
    batch_4_min: 7.595
    cpu_1thread_batch_1: 2.685
    cpu_1thread_batch_1_min: 2.556
    cpu_1thread_batch_4: 7.175
    cpu_1thread_batch_4_min: 7.0
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.58
    speedup_vs_fp32:
      batch_1: 1.264
      batch_1_min: 1.593
      cpu_1thread_batch_1: 2.05
      batch_4: 1.815
      batch_4_min: 1.784
      cpu_1thread_batch_4: 2.284
    goal_speedup: 1.8
    meets_goal: false
    meets_goal_cpu_1thread: true
