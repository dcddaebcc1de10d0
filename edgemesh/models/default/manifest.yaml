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
  file: weights.bin
  sha256: 8d24e5a1a34b6a9dac00219f67fd608e88e31c0f649f3822a864afbc4d393815
  bytes: 25428416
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
  sha256: 93687203853d6d97892d61d59be8ca58d9821701c208a18e0989af891ae8f763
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
    batch_1: 4.256
    batch_1_min: 3.928
    batch_4: 16.301
    batch_4_min: 7.781
    cpu_1thread_batch_1: 3.866
    cpu_1thread_batch_1_min: 2.964
    cpu_1thread_batch_4: 8.864
    cpu_1thread_batch_4_min: 8.599
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.13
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
  sha256: 2351310d05057bf2418af146b66a7dcfc724478fd611a24b0fb2830829792612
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
    batch_1: 3.547
    batch_1_min: 2.939
    batch_4: 14.034
    batch_4_min: 6.461
    cpu_1thread_batch_1: 3.065
    cpu_1thread_batch_1_min: 2.258
    cpu_1thread_batch_4: 6.544
    cpu_1thread_batch_4_min: 6.294
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.13
    speedup_vs_fp32:
      batch_1: 1.2
      batch_1_min: 1.337
      cpu_1thread_batch_1: 1.261
      batch_4: 1.162
      batch_4_min: 1.204
      cpu_1thread_batch_4: 1.355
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
  sha256: 5083dfc230ae38f1f9004ce77a0726b860d12118f42889387f87885f3ebcf481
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
    batch_1: 8.752
    batch_1_min: 8.09
    batch_4: 21.201
    batch_4_min: 16.898
    cpu_1thread_batch_1: 3.937
    cpu_1thread_batch_1_min: 3.684
    cpu_1thread_batch_4: 9.147
    cpu_1thread_batch_4_min: 8.291
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.43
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
  sha256: bbc7e2d1273dec62a00a1798b1d13cb30a3ff7207f6484cf8a95e70571204c22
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
    batch_1: 7.902
    batch_1_min: 7.328
    batch_4: 15.426
    batch_4_min: 10.551
    cpu_1thread_batch_1: 3.128
    cpu_1thread_batch_1_min: 2.717
    cpu_1thread_batch_4: 6.803
    cpu_1thread_batch_4_min: 6.282
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.43
    speedup_vs_fp32:
      batch_1: 1.108
      batch_1_min: 1.104
      cpu_1thread_batch_1: 1.259
      batch_4: 1.374
      batch_4_min: 1.602
      cpu_1thread_batch_4: 1.345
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
  sha256: c2449557fbcbffba853949892ee45160b9c1d1645c77784132a4c436eccbcc27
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
    batch_1: 8.308
    batch_1_min: 7.916
    batch_4: 16.907
    batch_4_min: 16.114
    cpu_1thread_batch_1: 3.714
    cpu_1thread_batch_1_min: 3.442
    cpu_1thread_batch_4: 7.905
    cpu_1thread_batch_4_min: 7.281
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.6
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
  sha256: 3d79a2389558d8c875069d4dd851d60c3a3dfc269a265183d0729fdd560b0be4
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
    batch_1: 7.798
    batch_1_min: 3.921
    batch_4: 14.129
    batch_4_min: 9.582
    cpu_1thread_batch_1: 2.87
    cpu_1thread_batch_1_min: 2.649
    cpu_1thread_batch_4: 5.931
    cpu_1thread_batch_4_min: 5.295
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.6
    speedup_vs_fp32:
      batch_1: 1.065
      batch_1_min: 2.019
      cpu_1thread_batch_1: 1.294
      batch_4: 1.197
      batch_4_min: 1.682
      cpu_1thread_batch_4: 1.333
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
  sha256: 0148f50b10b7eb0c42c67bb08459b473722ab304684e78fc0164ff2f6d840395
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
    batch_1: 9.222
    batch_1_min: 4.281
    batch_4: 17.832
    batch_4_min: 10.406
    cpu_1thread_batch_1: 6.035
    cpu_1thread_batch_1_min: 5.868
    cpu_1thread_batch_4: 15.806
    cpu_1thread_batch_4_min: 15.217
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.66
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
  sha256: a18201ca3280888cb211525c5f93312911fc317ccf1129e85eb58119600e1455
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
    batch_1: 7.774
    batch_1_min: 3.35
    batch_4: 13.806
    batch_4_min: 7.812
    cpu_1thread_batch_1: 4.762
    cpu_1thread_batch_1_min: 4.495
    cpu_1thread_batch_4: 11.796
    cpu_1thread_batch_4_min: 11.364
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.66
    speedup_vs_fp32:
      batch_1: 1.186
      batch_1_min: 1.278
      cpu_1thread_batch_1: 1.267
      batch_4: 1.292
      batch_4_min: 1.332
      cpu_1thread_batch_4: 1.34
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
  sha256: 8792860ebf668a18888609e18bc4fab8fef52ea1790ebd1151463fbbd07bcfb9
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
    batch_1: 10.121
    batch_1_min: 8.265
    batch_4: 25.375
    batch_4_min: 13.928
    cpu_1thread_batch_1: 5.915
    cpu_1thread_batch_1_min: 5.251
    cpu_1thread_batch_4: 22.748
    cpu_1thread_batch_4_min: 15.464
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.72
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
  sha256: c9fbd800d2e59d94eb0442806b3dc916f6995a718320995f748969047a77937f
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
    batch_1: 9.177
    batch_1_min: 6.769
    batch_4: 21.44
    batch_4_min: 9.651
    cpu_1thread_batch_1: 4.572
    cpu_1thread_batch_1_min: 4.305
    cpu_1thread_batch_4: 16.163
    cpu_1thread_batch_4_min: 11.847
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.72
    speedup_vs_fp32:
      batch_1: 1.103
      batch_1_min: 1.221
      cpu_1thread_batch_1: 1.294
      batch_4: 1.184
      batch_4_min: 1.443
      cpu_1thread_batch_4: 1.407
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
  sha256: 85c35a7572f33a72f49b92f79c49bd5c5a58640559859400e73455c8e91a7781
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
    batch_1: 4.989
    batch_1_min: 4.091
    batch_4: 18.524
    batch_4_min: 13.172
    cpu_1thread_batch_1: 5.153
    cpu_1thread_batch_1_min: 4.704
    cpu_1thread_batch_4: 14.534
    cpu_1thread_batch_4_min: 13.148
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.61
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
  sha256: dfeb097797f149293e0ea0ed0a9aba97f25ed6abb38f3231fc019bddd5d46da3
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
    batch_1: 4.316
    batch_1_min: 3.297
    batch_4: 10.789
    batch_4_min: 7.327
    cpu_1thread_batch_1: 4.07
    cpu_1thread_batch_1_min: 3.587
    cpu_1thread_batch_4: 10.7
    cpu_1thread_batch_4_min: 9.369
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.61
    speedup_vs_fp32:
      batch_1: 1.156
      batch_1_min: 1.241
      cpu_1thread_batch_1: 1.266
      batch_4: 1.717
      batch_4_min: 1.798
      cpu_1thread_batch_4: 1.358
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
  sha256: 322d4e5fa50d1bd1203173317725fd1815dfc8fc8f5b67c2903e4a3527378929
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
    batch_1: 4.618
    batch_1_min: 4.273
    batch_4: 25.911
    batch_4_min: 14.901
    cpu_1thread_batch_1: 7.002
    cpu_1thread_batch_1_min: 5.958
    cpu_1thread_batch_4: 19.873
    cpu_1thread_batch_4_min: 17.958
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.64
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
  sha256: e8c0aa535b6456cd80db64f8e38743aa1d4ee7731650bb2d35efb0534da79bfd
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
    batch_1: 3.525
    batch_1_min: 3.215
    batch_4: 19.642
    batch_4_min: 12.09
    cpu_1thread_batch_1: 5.277
    cpu_1thread_batch_1_min: 4.618
    cpu_1thread_batch_4: 14.734
    cpu_1thread_batch_4_min: 13.567
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.64
    speedup_vs_fp32:
      batch_1: 1.31
      batch_1_min: 1.329
      cpu_1thread_batch_1: 1.327
      batch_4: 1.319
      batch_4_min: 1.233
      cpu_1thread_batch_4: 1.349
    goal_speedup: 1.8
    meets_goal: false
