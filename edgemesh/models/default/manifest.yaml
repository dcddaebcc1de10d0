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
    sha256: b471bfc6dfdd753565acd574070c6a8c0fd38a123e9dc890cc07a166c1e3ed73
    bytes: 16695808
  - file: weights_1.bin
    sha256: 7768566b39b12f92fbee2ae4e4ad89649ac3c24ebf2f706878621643dd1417d1
    bytes: 8732608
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
  folder: data/samples_64
  split: test
  accuracy_reference: ground_truth
  per_subset:
    rgb:
      calibration: 256
      accuracy: 744
    lidar:
      calibration: 256
      accuracy: 744
    ir:
      calibration: 256
      accuracy: 582
    rgb+lidar:
      calibration: 256
      accuracy: 744
    rgb+ir:
      calibration: 256
      accuracy: 582
    lidar+ir:
      calibration: 256
      accuracy: 582
    rgb+lidar+ir:
      calibration: 256
      accuracy: 582
  int8_mode: dynamic
  method: minmax
  activations: s8
limits:
  parity_max_abs: 0.0001
  min_calibration_samples: 32
  default_calibration_samples: 128
  min_accuracy_samples: 16
  max_accuracy_samples: 1024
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
  command: edgemesh export export/checkpoints/default/ckpt.pt -o edgemesh/models/default
    --int8 --calibration 256 --int8-mode dynamic --overwrite
  torch: 2.13.0+cpu
  onnx: 1.24.0
  onnxruntime: 1.32.0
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
  sha256: b39a54a41bfa57b1c466dc74eae8d5876bb87d1b9e31823cfd40235d5a52267c
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 5.066394805908203e-07
    max_abs_betas: 2.086162567138672e-07
    max_abs_cam: 1.7881393432617188e-07
    max_abs_confidences: 1.043081283569336e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 2.891
    batch_1_min: 2.432
    batch_4: 10.136
    batch_4_min: 5.911
    cpu_1thread_batch_1: 2.707
    cpu_1thread_batch_1_min: 2.482
    cpu_1thread_batch_4: 6.615
    cpu_1thread_batch_4_min: 6.308
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.85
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
  sha256: d988240b78e950df5408409460b2c93a06948c87b65913e90ffa48c526fe6e92
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.3856674134731293
    pa_mpjpe_vs_fp32_mm: 0.25593215227127075
    max_abs_rotmat_vs_fp32: 0.004979729652404785
    max_abs_betas_vs_fp32: 0.004527568817138672
    max_abs_cam_vs_fp32: 0.0019824057817459106
    max_abs_confidences_vs_fp32: 0.00035831332206726074
  accuracy:
    samples: 744
    joints: 24
    mpjpe_vs_fp32_mm: 0.9589394330978394
    pa_mpjpe_vs_fp32_mm: 0.28535470366477966
    max_abs_rotmat_vs_fp32: 1.8431332111358643
    max_abs_betas_vs_fp32: 0.004964768886566162
    max_abs_cam_vs_fp32: 0.004087675362825394
    max_abs_confidences_vs_fp32: 0.003930956125259399
    mpjpe_gt_fp32_mm: 369.02972412109375
    pa_mpjpe_gt_fp32_mm: 128.2783660888672
    mpjpe_gt_int8_mm: 369.2919921875
    pa_mpjpe_gt_int8_mm: 128.28297424316406
    mpjpe_delta_mm: 0.26226806640625
    pa_mpjpe_delta_mm: 0.004608154296875
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: dynamic
    quantised_nodes: 31
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: null
    scopes:
    - /model/blocks.
    - /model/head/
    op_types:
    - MatMul
    calibration_samples: 0
  latency_ms:
    batch_1: 2.272
    batch_1_min: 1.864
    batch_4: 8.742
    batch_4_min: 4.034
    cpu_1thread_batch_1: 1.993
    cpu_1thread_batch_1_min: 1.908
    cpu_1thread_batch_4: 4.748
    cpu_1thread_batch_4_min: 4.592
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.85
    speedup_vs_fp32:
      batch_1: 1.272
      batch_1_min: 1.305
      cpu_1thread_batch_1: 1.358
      batch_4: 1.159
      batch_4_min: 1.465
      cpu_1thread_batch_4: 1.393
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
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: c1c7b03d24b381407faa180c35bce418b8466526be3a5a5660e5b0dc373d05cf
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.948807716369629e-07
    max_abs_betas: 2.384185791015625e-07
    max_abs_cam: 1.1920928955078125e-07
    max_abs_confidences: 6.705522537231445e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 6.12
    batch_1_min: 1.813
    batch_4: 8.361
    batch_4_min: 4.612
    cpu_1thread_batch_1: 2.703
    cpu_1thread_batch_1_min: 2.366
    cpu_1thread_batch_4: 6.196
    cpu_1thread_batch_4_min: 6.07
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.95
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
  sha256: 0ddc6e46ee9a09f4297a45e239de4bb78c8bcca658ab9c8ee2117ca371c33a37
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.3357371687889099
    pa_mpjpe_vs_fp32_mm: 0.2257481813430786
    max_abs_rotmat_vs_fp32: 0.005798637866973877
    max_abs_betas_vs_fp32: 0.0027243494987487793
    max_abs_cam_vs_fp32: 0.001602858304977417
    max_abs_confidences_vs_fp32: 6.961822509765625e-05
  accuracy:
    samples: 744
    joints: 24
    mpjpe_vs_fp32_mm: 1.0581914186477661
    pa_mpjpe_vs_fp32_mm: 0.2782790958881378
    max_abs_rotmat_vs_fp32: 0.5796594023704529
    max_abs_betas_vs_fp32: 0.005099505186080933
    max_abs_cam_vs_fp32: 0.004233270883560181
    max_abs_confidences_vs_fp32: 0.004206597805023193
    mpjpe_gt_fp32_mm: 354.6744384765625
    pa_mpjpe_gt_fp32_mm: 125.84051513671875
    mpjpe_gt_int8_mm: 354.5362854003906
    pa_mpjpe_gt_int8_mm: 125.84353637695312
    mpjpe_delta_mm: -0.138153076171875
    pa_mpjpe_delta_mm: 0.003021240234375
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: dynamic
    quantised_nodes: 31
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: null
    scopes:
    - /model/blocks.
    - /model/head/
    op_types:
    - MatMul
    calibration_samples: 0
  latency_ms:
    batch_1: 3.938
    batch_1_min: 1.7
    batch_4: 6.52
    batch_4_min: 3.248
    cpu_1thread_batch_1: 1.918
    cpu_1thread_batch_1_min: 1.737
    cpu_1thread_batch_4: 4.423
    cpu_1thread_batch_4_min: 4.28
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.95
    speedup_vs_fp32:
      batch_1: 1.554
      batch_1_min: 1.066
      cpu_1thread_batch_1: 1.409
      batch_4: 1.282
      batch_4_min: 1.42
      cpu_1thread_batch_4: 1.401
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
    - 64
    - 48
    dtype: float32
  outputs:
  - pred_rotmat
  - pred_betas
  - pred_cam
  - confidences
  sha256: 2d788bdf3c6e8f9f9d329556fa8932366780437387da9578ff37cd977e8790cd
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 2.1867454051971436e-06
    max_abs_betas: 1.4901161193847656e-07
    max_abs_cam: 2.384185791015625e-07
    max_abs_confidences: 2.086162567138672e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 6.322
    batch_1_min: 1.611
    batch_4: 5.612
    batch_4_min: 4.473
    cpu_1thread_batch_1: 2.39
    cpu_1thread_batch_1_min: 2.31
    cpu_1thread_batch_4: 6.015
    cpu_1thread_batch_4_min: 5.846
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.11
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
  sha256: e0ab0cb4457f210c7521a7a6f546b567b732932227656808b012d5cca1730458
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.1784553825855255
    pa_mpjpe_vs_fp32_mm: 0.16237914562225342
    max_abs_rotmat_vs_fp32: 0.0032512247562408447
    max_abs_betas_vs_fp32: 0.0021533817052841187
    max_abs_cam_vs_fp32: 0.0019871294498443604
    max_abs_confidences_vs_fp32: 8.26418399810791e-05
  accuracy:
    samples: 582
    joints: 24
    mpjpe_vs_fp32_mm: 1.3792109489440918
    pa_mpjpe_vs_fp32_mm: 0.3491516709327698
    max_abs_rotmat_vs_fp32: 1.1401021480560303
    max_abs_betas_vs_fp32: 0.00510936975479126
    max_abs_cam_vs_fp32: 0.0038301683962345123
    max_abs_confidences_vs_fp32: 0.00310710072517395
    mpjpe_gt_fp32_mm: 318.0489501953125
    pa_mpjpe_gt_fp32_mm: 120.07296752929688
    mpjpe_gt_int8_mm: 317.98114013671875
    pa_mpjpe_gt_int8_mm: 120.08448791503906
    mpjpe_delta_mm: -0.06781005859375
    pa_mpjpe_delta_mm: 0.0115203857421875
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: dynamic
    quantised_nodes: 31
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: null
    scopes:
    - /model/blocks.
    - /model/head/
    op_types:
    - MatMul
    calibration_samples: 0
  latency_ms:
    batch_1: 1.844
    batch_1_min: 1.362
    batch_4: 4.072
    batch_4_min: 3.205
    cpu_1thread_batch_1: 1.761
    cpu_1thread_batch_1_min: 1.673
    cpu_1thread_batch_4: 4.274
    cpu_1thread_batch_4_min: 4.114
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.11
    speedup_vs_fp32:
      batch_1: 3.428
      batch_1_min: 1.183
      cpu_1thread_batch_1: 1.357
      batch_4: 1.378
      batch_4_min: 1.396
      cpu_1thread_batch_4: 1.407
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
  sha256: f597462fe3155a5e9c61cb5a7e885e5f5d746d894afeb7c1fc7de9b71270834d
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.8743019104003906e-07
    max_abs_betas: 4.172325134277344e-07
    max_abs_cam: 1.341104507446289e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 7.56
    batch_1_min: 3.229
    batch_4: 17.784
    batch_4_min: 9.812
    cpu_1thread_batch_1: 3.411
    cpu_1thread_batch_1_min: 3.195
    cpu_1thread_batch_4: 10.543
    cpu_1thread_batch_4_min: 10.173
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.18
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
  sha256: a6f1d3e84fdbf1481bf8623d7f03f937730a7fab23c27c8f4d964507ab597378
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.28281140327453613
    pa_mpjpe_vs_fp32_mm: 0.18020279705524445
    max_abs_rotmat_vs_fp32: 0.0031871497631073
    max_abs_betas_vs_fp32: 0.0018017590045928955
    max_abs_cam_vs_fp32: 0.0012248978018760681
    max_abs_confidences_vs_fp32: 0.00014221668243408203
  accuracy:
    samples: 744
    joints: 24
    mpjpe_vs_fp32_mm: 3.1936821937561035
    pa_mpjpe_vs_fp32_mm: 0.3058563470840454
    max_abs_rotmat_vs_fp32: 1.9897382259368896
    max_abs_betas_vs_fp32: 0.005396485328674316
    max_abs_cam_vs_fp32: 0.004484280943870544
    max_abs_confidences_vs_fp32: 0.004165470600128174
    mpjpe_gt_fp32_mm: 349.6000061035156
    pa_mpjpe_gt_fp32_mm: 123.93241882324219
    mpjpe_gt_int8_mm: 349.8086242675781
    pa_mpjpe_gt_int8_mm: 123.93074035644531
    mpjpe_delta_mm: 0.2086181640625
    pa_mpjpe_delta_mm: -0.001678466796875
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: dynamic
    quantised_nodes: 31
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: null
    scopes:
    - /model/blocks.
    - /model/head/
    op_types:
    - MatMul
    calibration_samples: 0
  latency_ms:
    batch_1: 6.927
    batch_1_min: 2.835
    batch_4: 15.075
    batch_4_min: 10.998
    cpu_1thread_batch_1: 2.497
    cpu_1thread_batch_1_min: 2.354
    cpu_1thread_batch_4: 7.598
    cpu_1thread_batch_4_min: 7.207
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.18
    speedup_vs_fp32:
      batch_1: 1.091
      batch_1_min: 1.139
      cpu_1thread_batch_1: 1.366
      batch_4: 1.18
      batch_4_min: 0.892
      cpu_1thread_batch_4: 1.388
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
  sha256: c9ec2d4865dbdfe1222760fc0a1fa357fde7cc753875bd1c187dc3d74796bc25
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 2.3245811462402344e-06
    max_abs_betas: 1.6391277313232422e-07
    max_abs_cam: 2.086162567138672e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 7.903
    batch_1_min: 3.273
    batch_4: 18.699
    batch_4_min: 10.471
    cpu_1thread_batch_1: 3.595
    cpu_1thread_batch_1_min: 3.454
    cpu_1thread_batch_4: 10.47
    cpu_1thread_batch_4_min: 10.045
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.25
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
  sha256: 97dfd2122234fd3544c435de4faf497e40d1339beb1fa8551117f5bc7a4ae67f
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.24613474309444427
    pa_mpjpe_vs_fp32_mm: 0.18406274914741516
    max_abs_rotmat_vs_fp32: 0.005299657583236694
    max_abs_betas_vs_fp32: 0.001425415277481079
    max_abs_cam_vs_fp32: 0.001942809671163559
    max_abs_confidences_vs_fp32: 0.0001691579818725586
  accuracy:
    samples: 582
    joints: 24
    mpjpe_vs_fp32_mm: 3.1256020069122314
    pa_mpjpe_vs_fp32_mm: 0.36841920018196106
    max_abs_rotmat_vs_fp32: 1.8374087810516357
    max_abs_betas_vs_fp32: 0.007218033075332642
    max_abs_cam_vs_fp32: 0.004543595016002655
    max_abs_confidences_vs_fp32: 0.006262600421905518
    mpjpe_gt_fp32_mm: 312.8668518066406
    pa_mpjpe_gt_fp32_mm: 119.36418151855469
    mpjpe_gt_int8_mm: 314.3583068847656
    pa_mpjpe_gt_int8_mm: 119.34675598144531
    mpjpe_delta_mm: 1.491455078125
    pa_mpjpe_delta_mm: -0.017425537109375
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: dynamic
    quantised_nodes: 31
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: null
    scopes:
    - /model/blocks.
    - /model/head/
    op_types:
    - MatMul
    calibration_samples: 0
  latency_ms:
    batch_1: 2.827
    batch_1_min: 2.096
    batch_4: 9.078
    batch_4_min: 5.616
    cpu_1thread_batch_1: 2.706
    cpu_1thread_batch_1_min: 2.567
    cpu_1thread_batch_4: 7.566
    cpu_1thread_batch_4_min: 7.185
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.25
    speedup_vs_fp32:
      batch_1: 2.796
      batch_1_min: 1.562
      cpu_1thread_batch_1: 1.329
      batch_4: 2.06
      batch_4_min: 1.864
      cpu_1thread_batch_4: 1.384
    goal_speedup: 1.8
    meets_goal: true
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
  sha256: ed3dea151ca0f08154e5551a1e15930d9fbc8514f32d38ab2f9489a7bade90ae
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 6.854534149169922e-07
    max_abs_betas: 2.384185791015625e-07
    max_abs_cam: 1.4901161193847656e-07
    max_abs_confidences: 6.705522537231445e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 7.884
    batch_1_min: 7.682
    batch_4: 10.357
    batch_4_min: 6.953
    cpu_1thread_batch_1: 3.234
    cpu_1thread_batch_1_min: 3.098
    cpu_1thread_batch_4: 10.2
    cpu_1thread_batch_4_min: 9.904
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.39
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
  sha256: c99b775b3a7c5352869f44421c89f20633ae7f537589fc55cbf1babb39f350e3
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.14958776533603668
    pa_mpjpe_vs_fp32_mm: 0.12827914953231812
    max_abs_rotmat_vs_fp32: 0.002214759588241577
    max_abs_betas_vs_fp32: 0.0020159482955932617
    max_abs_cam_vs_fp32: 0.0012955144047737122
    max_abs_confidences_vs_fp32: 0.0001144111156463623
  accuracy:
    samples: 582
    joints: 24
    mpjpe_vs_fp32_mm: 5.191923141479492
    pa_mpjpe_vs_fp32_mm: 0.3498656153678894
    max_abs_rotmat_vs_fp32: 1.9596645832061768
    max_abs_betas_vs_fp32: 0.005898118019104004
    max_abs_cam_vs_fp32: 0.004071161150932312
    max_abs_confidences_vs_fp32: 0.0038963258266448975
    mpjpe_gt_fp32_mm: 307.7891540527344
    pa_mpjpe_gt_fp32_mm: 117.58940124511719
    mpjpe_gt_int8_mm: 308.8804626464844
    pa_mpjpe_gt_int8_mm: 117.59781646728516
    mpjpe_delta_mm: 1.09130859375
    pa_mpjpe_delta_mm: 0.00841522216796875
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: dynamic
    quantised_nodes: 31
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: null
    scopes:
    - /model/blocks.
    - /model/head/
    op_types:
    - MatMul
    calibration_samples: 0
  latency_ms:
    batch_1: 5.999
    batch_1_min: 1.923
    batch_4: 8.577
    batch_4_min: 5.475
    cpu_1thread_batch_1: 2.429
    cpu_1thread_batch_1_min: 2.302
    cpu_1thread_batch_4: 7.35
    cpu_1thread_batch_4_min: 7.15
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.39
    speedup_vs_fp32:
      batch_1: 1.314
      batch_1_min: 3.995
      cpu_1thread_batch_1: 1.331
      batch_4: 1.208
      batch_4_min: 1.27
      cpu_1thread_batch_4: 1.388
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
  sha256: edfc161a09ccf01438cce5f4efcb5c6799fa66957a99f26a943d6b86457a7100
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.1473894119262695e-06
    max_abs_betas: 3.8743019104003906e-07
    max_abs_cam: 2.682209014892578e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 4.384
    batch_1_min: 3.08
    batch_4: 16.877
    batch_4_min: 11.015
    cpu_1thread_batch_1: 4.58
    cpu_1thread_batch_1_min: 4.429
    cpu_1thread_batch_4: 15.134
    cpu_1thread_batch_4_min: 14.89
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.44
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
  sha256: 0dfd3fc4cadfea4f455b5369dc37e09bc9fe99756f4a393a809ca3df94cb9d92
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.2882232069969177
    pa_mpjpe_vs_fp32_mm: 0.2086695432662964
    max_abs_rotmat_vs_fp32: 0.00435560941696167
    max_abs_betas_vs_fp32: 0.00135725736618042
    max_abs_cam_vs_fp32: 0.0013879910111427307
    max_abs_confidences_vs_fp32: 0.0001990199089050293
  accuracy:
    samples: 582
    joints: 24
    mpjpe_vs_fp32_mm: 0.5070371031761169
    pa_mpjpe_vs_fp32_mm: 0.3721480369567871
    max_abs_rotmat_vs_fp32: 0.32820382714271545
    max_abs_betas_vs_fp32: 0.006961703300476074
    max_abs_cam_vs_fp32: 0.004419401288032532
    max_abs_confidences_vs_fp32: 0.006090939044952393
    mpjpe_gt_fp32_mm: 309.7882080078125
    pa_mpjpe_gt_fp32_mm: 117.59130859375
    mpjpe_gt_int8_mm: 309.8686218261719
    pa_mpjpe_gt_int8_mm: 117.59640502929688
    mpjpe_delta_mm: 0.080413818359375
    pa_mpjpe_delta_mm: 0.005096435546875
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: dynamic
    quantised_nodes: 31
    preprocess: symbolic_shape
    activations: u8_dynamic
    weights: s8_per_channel
    format: dynamic_quantize_matmul
    calibration_method: null
    scopes:
    - /model/blocks.
    - /model/head/
    op_types:
    - MatMul
    calibration_samples: 0
  latency_ms:
    batch_1: 3.616
    batch_1_min: 3.321
    batch_4: 13.817
    batch_4_min: 7.963
    cpu_1thread_batch_1: 3.375
    cpu_1thread_batch_1_min: 3.268
    cpu_1thread_batch_4: 11.01
    cpu_1thread_batch_4_min: 10.813
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.44
    speedup_vs_fp32:
      batch_1: 1.212
      batch_1_min: 0.927
      cpu_1thread_batch_1: 1.357
      batch_4: 1.221
      batch_4_min: 1.383
      cpu_1thread_batch_4: 1.375
    goal_speedup: 1.8
    meets_goal: false
