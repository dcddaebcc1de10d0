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
    sha256: 12ba70d2aa599ee74dc7f4d44a4adb93265a65c8f44dc1461f7fd0de1ac40e9d
    bytes: 10898624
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
  int8_mode: mixed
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
    256 --int8-mode mixed --overwrite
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
  sha256: 1e173051b9a0d9726e92ddbbd50c32419e683fdb453c7244d51d3d39341303ca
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
    batch_1: 1.947
    batch_1_min: 1.584
    batch_4: 9.039
    batch_4_min: 5.376
    cpu_1thread_batch_1: 2.019
    cpu_1thread_batch_1_min: 1.601
    cpu_1thread_batch_4: 5.672
    cpu_1thread_batch_4_min: 5.478
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.99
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
  sha256: 089c73cdbe604293930c51d3abc8e056fe2fae1ad1b1996cd20588941974d323
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.3008062839508057
    median_mpjpe_vs_fp32_mm: 1.2426409721374512
    pa_mpjpe_vs_fp32_mm: 1.1974873542785645
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.02255842089653015
    max_abs_betas_vs_fp32: 0.00448983907699585
    max_abs_cam_vs_fp32: 0.009600400924682617
    max_abs_confidences_vs_fp32: 0.001883476972579956
  accuracy:
    samples: 4000
    joints: 24
    mpjpe_vs_fp32_mm: 23.984603881835938
    median_mpjpe_vs_fp32_mm: 0.9353517293930054
    pa_mpjpe_vs_fp32_mm: 1.6050066947937012
    root_flip_share_vs_fp32: 0.03875
    max_abs_rotmat_vs_fp32: 1.9895776510238647
    max_abs_betas_vs_fp32: 0.029573112726211548
    max_abs_cam_vs_fp32: 0.060082778334617615
    max_abs_confidences_vs_fp32: 0.04117017984390259
    mpjpe_gt_fp32_mm: 367.6266174316406
    pa_mpjpe_gt_fp32_mm: 130.66574096679688
    mpjpe_gt_int8_mm: 367.1475524902344
    pa_mpjpe_gt_int8_mm: 130.67355346679688
    mpjpe_delta_mm: -0.47906494140625
    pa_mpjpe_delta_mm: 0.0078125
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 649
    nodes_after: 596
  quantisation:
    mode: mixed
    quantised_nodes: 40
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
    quantised_convs: 9
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 1.235
    batch_1_min: 0.895
    batch_4: 3.357
    batch_4_min: 2.741
    cpu_1thread_batch_1: 1.02
    cpu_1thread_batch_1_min: 0.843
    cpu_1thread_batch_4: 2.602
    cpu_1thread_batch_4_min: 2.489
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.99
    speedup_vs_fp32:
      batch_1: 1.577
      batch_1_min: 1.77
      cpu_1thread_batch_1: 1.979
      batch_4: 2.693
      batch_4_min: 1.961
      cpu_1thread_batch_4: 2.18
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
  sha256: df14f23e961e0a0116f3da1c41da268f64ca1b36d8d6ece0ac7ed4a57211fd33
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
    batch_1: 1.458
    batch_1_min: 1.093
    batch_4: 4.843
    batch_4_min: 4.279
    cpu_1thread_batch_1: 1.821
    cpu_1thread_batch_1_min: 1.692
    cpu_1thread_batch_4: 5.471
    cpu_1thread_batch_4_min: 5.301
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.07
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
  sha256: 6d6e309c544ed4f0bb82db02079e0cc73360cc4bcdd6e6477cd4fc76471f9280
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 77.380859375
    median_mpjpe_vs_fp32_mm: 1.570868730545044
    pa_mpjpe_vs_fp32_mm: 1.3404388427734375
    root_flip_share_vs_fp32: 0.125
    max_abs_rotmat_vs_fp32: 1.2117557525634766
    max_abs_betas_vs_fp32: 0.0039016008377075195
    max_abs_cam_vs_fp32: 0.010517418384552002
    max_abs_confidences_vs_fp32: 0.0002073049545288086
  accuracy:
    samples: 4000
    joints: 24
    mpjpe_vs_fp32_mm: 15.284847259521484
    median_mpjpe_vs_fp32_mm: 0.761360764503479
    pa_mpjpe_vs_fp32_mm: 1.198970079421997
    root_flip_share_vs_fp32: 0.0255
    max_abs_rotmat_vs_fp32: 1.9894707202911377
    max_abs_betas_vs_fp32: 0.02230164408683777
    max_abs_cam_vs_fp32: 0.03386884927749634
    max_abs_confidences_vs_fp32: 0.043579041957855225
    mpjpe_gt_fp32_mm: 353.1955261230469
    pa_mpjpe_gt_fp32_mm: 125.42414093017578
    mpjpe_gt_int8_mm: 353.9253845214844
    pa_mpjpe_gt_int8_mm: 125.44708251953125
    mpjpe_delta_mm: 0.7298583984375
    pa_mpjpe_delta_mm: 0.02294158935546875
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 649
    nodes_after: 596
  quantisation:
    mode: mixed
    quantised_nodes: 40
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
    quantised_convs: 9
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 0.871
    batch_1_min: 0.753
    batch_4: 2.297
    batch_4_min: 2.075
    cpu_1thread_batch_1: 0.96
    cpu_1thread_batch_1_min: 0.837
    cpu_1thread_batch_4: 2.43
    cpu_1thread_batch_4_min: 2.341
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.07
    speedup_vs_fp32:
      batch_1: 1.674
      batch_1_min: 1.452
      cpu_1thread_batch_1: 1.897
      batch_4: 2.108
      batch_4_min: 2.062
      cpu_1thread_batch_4: 2.251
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
  sha256: 74246903bef2c99d7dbea530f6689fcd5589488b209be9e18004cc43f4d25d39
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
    batch_1: 1.598
    batch_1_min: 1.096
    batch_4: 6.397
    batch_4_min: 4.402
    cpu_1thread_batch_1: 2.009
    cpu_1thread_batch_1_min: 1.808
    cpu_1thread_batch_4: 5.647
    cpu_1thread_batch_4_min: 5.439
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.21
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
  sha256: 6bfa36c80cd527ced4e53bd6ea80b93aee938c90ee267e567baea5b1f17405b9
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 70.7347640991211
    median_mpjpe_vs_fp32_mm: 1.594214677810669
    pa_mpjpe_vs_fp32_mm: 1.9290943145751953
    root_flip_share_vs_fp32: 0.25
    max_abs_rotmat_vs_fp32: 1.84664785861969
    max_abs_betas_vs_fp32: 0.016615156084299088
    max_abs_cam_vs_fp32: 0.014538627117872238
    max_abs_confidences_vs_fp32: 0.0013952255249023438
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 17.97353172302246
    median_mpjpe_vs_fp32_mm: 1.0646240711212158
    pa_mpjpe_vs_fp32_mm: 1.6903356313705444
    root_flip_share_vs_fp32: 0.029087568891610533
    max_abs_rotmat_vs_fp32: 1.9895586967468262
    max_abs_betas_vs_fp32: 0.027151167392730713
    max_abs_cam_vs_fp32: 0.03826332092285156
    max_abs_confidences_vs_fp32: 0.073468416929245
    mpjpe_gt_fp32_mm: 318.31396484375
    pa_mpjpe_gt_fp32_mm: 121.18219757080078
    mpjpe_gt_int8_mm: 318.1276550292969
    pa_mpjpe_gt_int8_mm: 121.19194030761719
    mpjpe_delta_mm: -0.186309814453125
    pa_mpjpe_delta_mm: 0.00974273681640625
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 649
    nodes_after: 596
  quantisation:
    mode: mixed
    quantised_nodes: 40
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
    quantised_convs: 9
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 0.923
    batch_1_min: 0.809
    batch_4: 2.849
    batch_4_min: 2.118
    cpu_1thread_batch_1: 1.009
    cpu_1thread_batch_1_min: 0.922
    cpu_1thread_batch_4: 2.55
    cpu_1thread_batch_4_min: 2.441
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.21
    speedup_vs_fp32:
      batch_1: 1.731
      batch_1_min: 1.355
      cpu_1thread_batch_1: 1.991
      batch_4: 2.245
      batch_4_min: 2.078
      cpu_1thread_batch_4: 2.215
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
  sha256: 8f889cd5f22cbab243e12a7ae668511785fd4424b40484685e6a1eca469834ef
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
    batch_1: 2.591
    batch_1_min: 1.833
    batch_4: 9.729
    batch_4_min: 6.853
    cpu_1thread_batch_1: 2.887
    cpu_1thread_batch_1_min: 2.721
    cpu_1thread_batch_4: 9.338
    cpu_1thread_batch_4_min: 9.121
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.26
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
  sha256: d5f39bd489059561579bc90e846f3f4e7a2ebb5d63d4541224eb5bacfb18b096
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.6986547708511353
    median_mpjpe_vs_fp32_mm: 1.3115098476409912
    pa_mpjpe_vs_fp32_mm: 1.3752599954605103
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.02355349063873291
    max_abs_betas_vs_fp32: 0.004563719034194946
    max_abs_cam_vs_fp32: 0.007287740707397461
    max_abs_confidences_vs_fp32: 0.0010065734386444092
  accuracy:
    samples: 4000
    joints: 24
    mpjpe_vs_fp32_mm: 16.607166290283203
    median_mpjpe_vs_fp32_mm: 0.8115670680999756
    pa_mpjpe_vs_fp32_mm: 1.2487423419952393
    root_flip_share_vs_fp32: 0.0265
    max_abs_rotmat_vs_fp32: 1.9897310733795166
    max_abs_betas_vs_fp32: 0.019481316208839417
    max_abs_cam_vs_fp32: 0.03694777935743332
    max_abs_confidences_vs_fp32: 0.04152941703796387
    mpjpe_gt_fp32_mm: 347.30963134765625
    pa_mpjpe_gt_fp32_mm: 124.72276306152344
    mpjpe_gt_int8_mm: 346.378173828125
    pa_mpjpe_gt_int8_mm: 124.72577667236328
    mpjpe_delta_mm: -0.93145751953125
    pa_mpjpe_delta_mm: 0.00301361083984375
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 724
    nodes_after: 671
  quantisation:
    mode: mixed
    quantised_nodes: 49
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
    quantised_convs: 18
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 1.405
    batch_1_min: 1.091
    batch_4: 8.115
    batch_4_min: 2.944
    cpu_1thread_batch_1: 1.354
    cpu_1thread_batch_1_min: 1.246
    cpu_1thread_batch_4: 3.958
    cpu_1thread_batch_4_min: 3.834
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.26
    speedup_vs_fp32:
      batch_1: 1.844
      batch_1_min: 1.68
      cpu_1thread_batch_1: 2.132
      batch_4: 1.199
      batch_4_min: 2.328
      cpu_1thread_batch_4: 2.359
    goal_speedup: 1.8
    meets_goal: false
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
  sha256: 0a6d9c06f8bbd5835f7f9e58fe00a6efaa45c048deb21130257b7a4eb06ab3eb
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
    batch_1: 2.485
    batch_1_min: 1.791
    batch_4: 11.459
    batch_4_min: 7.204
    cpu_1thread_batch_1: 3.256
    cpu_1thread_batch_1_min: 2.764
    cpu_1thread_batch_4: 9.277
    cpu_1thread_batch_4_min: 9.159
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.57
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
  sha256: ca3f18ae5a5d404f006d26ae9fc1192e3908e92362dc7bbf504daa630864b55b
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 43.817291259765625
    median_mpjpe_vs_fp32_mm: 2.466158390045166
    pa_mpjpe_vs_fp32_mm: 1.4649560451507568
    root_flip_share_vs_fp32: 0.125
    max_abs_rotmat_vs_fp32: 1.8467262983322144
    max_abs_betas_vs_fp32: 0.012983769178390503
    max_abs_cam_vs_fp32: 0.0138435959815979
    max_abs_confidences_vs_fp32: 0.003606051206588745
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 19.1485595703125
    median_mpjpe_vs_fp32_mm: 1.0164003372192383
    pa_mpjpe_vs_fp32_mm: 1.5680606365203857
    root_flip_share_vs_fp32: 0.031537048377219844
    max_abs_rotmat_vs_fp32: 1.98927640914917
    max_abs_betas_vs_fp32: 0.019578665494918823
    max_abs_cam_vs_fp32: 0.032704055309295654
    max_abs_confidences_vs_fp32: 0.08930322527885437
    mpjpe_gt_fp32_mm: 314.5166931152344
    pa_mpjpe_gt_fp32_mm: 120.3743667602539
    mpjpe_gt_int8_mm: 314.6258239746094
    pa_mpjpe_gt_int8_mm: 120.36563873291016
    mpjpe_delta_mm: 0.109130859375
    pa_mpjpe_delta_mm: -0.00872802734375
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 724
    nodes_after: 671
  quantisation:
    mode: mixed
    quantised_nodes: 49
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
    quantised_convs: 18
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 1.404
    batch_1_min: 1.129
    batch_4: 8.218
    batch_4_min: 3.01
    cpu_1thread_batch_1: 1.512
    cpu_1thread_batch_1_min: 1.293
    cpu_1thread_batch_4: 3.997
    cpu_1thread_batch_4_min: 3.899
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.57
    speedup_vs_fp32:
      batch_1: 1.77
      batch_1_min: 1.586
      cpu_1thread_batch_1: 2.153
      batch_4: 1.394
      batch_4_min: 2.393
      cpu_1thread_batch_4: 2.321
    goal_speedup: 1.8
    meets_goal: false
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
  sha256: 1bc0548efeedb076046cc49bfab32bd3bd43960e9464feb6ea51007c5730ea7d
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
    batch_1: 2.921
    batch_1_min: 1.887
    batch_4: 10.31
    batch_4_min: 6.829
    cpu_1thread_batch_1: 2.873
    cpu_1thread_batch_1_min: 2.745
    cpu_1thread_batch_4: 9.402
    cpu_1thread_batch_4_min: 9.293
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.63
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
  sha256: 5aeb295a25ee3a1df18a567cafc51a9edcf46eeb47f1ad71c963cfc276c0a52b
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.6580950021743774
    median_mpjpe_vs_fp32_mm: 1.1344833374023438
    pa_mpjpe_vs_fp32_mm: 1.2371419668197632
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.03300982713699341
    max_abs_betas_vs_fp32: 0.010107208043336868
    max_abs_cam_vs_fp32: 0.012580856680870056
    max_abs_confidences_vs_fp32: 0.003773599863052368
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 14.73177719116211
    median_mpjpe_vs_fp32_mm: 0.9017462730407715
    pa_mpjpe_vs_fp32_mm: 1.3585478067398071
    root_flip_share_vs_fp32: 0.022351500306184935
    max_abs_rotmat_vs_fp32: 1.989566445350647
    max_abs_betas_vs_fp32: 0.022166937589645386
    max_abs_cam_vs_fp32: 0.02280275709927082
    max_abs_confidences_vs_fp32: 0.06919008493423462
    mpjpe_gt_fp32_mm: 314.87591552734375
    pa_mpjpe_gt_fp32_mm: 118.98048400878906
    mpjpe_gt_int8_mm: 313.4371337890625
    pa_mpjpe_gt_int8_mm: 118.99569702148438
    mpjpe_delta_mm: -1.43878173828125
    pa_mpjpe_delta_mm: 0.0152130126953125
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 724
    nodes_after: 671
  quantisation:
    mode: mixed
    quantised_nodes: 49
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
    quantised_convs: 18
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 1.484
    batch_1_min: 1.257
    batch_4: 4.192
    batch_4_min: 2.988
    cpu_1thread_batch_1: 1.342
    cpu_1thread_batch_1_min: 1.283
    cpu_1thread_batch_4: 4.03
    cpu_1thread_batch_4_min: 3.934
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.63
    speedup_vs_fp32:
      batch_1: 1.968
      batch_1_min: 1.501
      cpu_1thread_batch_1: 2.141
      batch_4: 2.459
      batch_4_min: 2.285
      cpu_1thread_batch_4: 2.333
    goal_speedup: 1.8
    meets_goal: true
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
  sha256: 2a2c313b6ba87727f12acd6d3961eab99b26d90e2dba7aaa24f62da16b72d376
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
    batch_1: 6.94
    batch_1_min: 2.96
    batch_4: 16.738
    batch_4_min: 10.853
    cpu_1thread_batch_1: 4.548
    cpu_1thread_batch_1_min: 4.421
    cpu_1thread_batch_4: 13.471
    cpu_1thread_batch_4_min: 13.188
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.61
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
  sha256: 1f95a5f8a76a20ae5ff0e023497edda38f311f9f8b0140e7a1efa3b702bd4787
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 2.0469799041748047
    median_mpjpe_vs_fp32_mm: 2.075939655303955
    pa_mpjpe_vs_fp32_mm: 1.4712162017822266
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.02267172932624817
    max_abs_betas_vs_fp32: 0.008714675903320312
    max_abs_cam_vs_fp32: 0.009887516498565674
    max_abs_confidences_vs_fp32: 0.003895878791809082
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 15.36785888671875
    median_mpjpe_vs_fp32_mm: 0.903881311416626
    pa_mpjpe_vs_fp32_mm: 1.3239398002624512
    root_flip_share_vs_fp32: 0.02449479485609308
    max_abs_rotmat_vs_fp32: 1.989288568496704
    max_abs_betas_vs_fp32: 0.020285800099372864
    max_abs_cam_vs_fp32: 0.029476940631866455
    max_abs_confidences_vs_fp32: 0.05350130796432495
    mpjpe_gt_fp32_mm: 313.59759521484375
    pa_mpjpe_gt_fp32_mm: 119.09130096435547
    mpjpe_gt_int8_mm: 313.7311706542969
    pa_mpjpe_gt_int8_mm: 119.0966796875
    mpjpe_delta_mm: 0.133575439453125
    pa_mpjpe_delta_mm: 0.00537872314453125
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 799
    nodes_after: 746
  quantisation:
    mode: mixed
    quantised_nodes: 58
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
    quantised_convs: 27
    conv_activations: u8
    conv_format: qdq
    calibration_samples: 256
  latency_ms:
    batch_1: 2.201
    batch_1_min: 1.892
    batch_4: 10.334
    batch_4_min: 4.701
    cpu_1thread_batch_1: 2.069
    cpu_1thread_batch_1_min: 1.996
    cpu_1thread_batch_4: 5.684
    cpu_1thread_batch_4_min: 5.553
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.61
    speedup_vs_fp32:
      batch_1: 3.153
      batch_1_min: 1.564
      cpu_1thread_batch_1: 2.198
      batch_4: 1.62
      batch_4_min: 2.309
      cpu_1thread_batch_4: 2.37
    goal_speedup: 1.8
    meets_goal: false
    meets_goal_cpu_1thread: true
