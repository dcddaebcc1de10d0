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
  sha256: 46cd20b5712e245eed6b485ba6952b99b78a083753a8d1a1e5287afa6a106910
weights:
  file: weights.bin
  sha256: a56063b8f7836658e2af514055644e5d318671a92affe00920f39ab914fbc595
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
  command: edgemesh export export/checkpoints/default/ckpt.pt -o /tmp/probe/models_default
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
  sha256: 8e2eb3e861eb804c576c13471c025c0e021e78cf618f71f273a90d55d0598fd8
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.248453140258789e-06
    max_abs_betas: 1.5497207641601562e-06
    max_abs_cam: 4.991888999938965e-07
    max_abs_confidences: 8.940696716308594e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 9.294
    batch_1_min: 4.221
    batch_4: 20.334
    batch_4_min: 14.727
    cpu_1thread_batch_1: 5.153
    cpu_1thread_batch_1_min: 4.776
    cpu_1thread_batch_4: 14.922
    cpu_1thread_batch_4_min: 12.862
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.99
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
  sha256: e9d6cc35c9a478443ebb3d9f4e01eaf3fecca4c57e1a7071f300561d5c3412e0
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 4.962584972381592
    pa_mpjpe_vs_fp32_mm: 3.4445853233337402
    max_abs_rotmat_vs_fp32: 0.06754058599472046
    max_abs_betas_vs_fp32: 0.07622230052947998
    max_abs_cam_vs_fp32: 0.033704519271850586
    max_abs_confidences_vs_fp32: 0.003957569599151611
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 8.437091827392578
    pa_mpjpe_vs_fp32_mm: 2.9107213020324707
    max_abs_rotmat_vs_fp32: 0.5146572589874268
    max_abs_betas_vs_fp32: 0.1853073239326477
    max_abs_cam_vs_fp32: 0.08755528926849365
    max_abs_confidences_vs_fp32: 0.008865714073181152
    mpjpe_gt_fp32_mm: 382.34735107421875
    pa_mpjpe_gt_fp32_mm: 188.2086639404297
    mpjpe_gt_int8_mm: 381.50982666015625
    pa_mpjpe_gt_int8_mm: 188.31240844726562
    mpjpe_delta_mm: -0.8375244140625
    pa_mpjpe_delta_mm: 0.1037445068359375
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
    batch_1: 7.701
    batch_1_min: 3.057
    batch_4: 15.227
    batch_4_min: 8.42
    cpu_1thread_batch_1: 3.117
    cpu_1thread_batch_1_min: 2.803
    cpu_1thread_batch_4: 9.64
    cpu_1thread_batch_4_min: 8.068
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.99
    speedup_vs_fp32:
      batch_1: 1.207
      batch_1_min: 1.381
      cpu_1thread_batch_1: 1.653
      batch_4: 1.335
      batch_4_min: 1.749
      cpu_1thread_batch_4: 1.548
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
  sha256: 1b1e659b1539458b02262cf6d1c0be499b622e0309bf8c9f771b4c90be55447d
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 9.47713851928711e-06
    max_abs_betas: 1.2516975402832031e-05
    max_abs_cam: 9.059906005859375e-06
    max_abs_confidences: 6.332993507385254e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 4.745
    batch_1_min: 3.403
    batch_4: 16.955
    batch_4_min: 10.375
    cpu_1thread_batch_1: 5.805
    cpu_1thread_batch_1_min: 5.28
    cpu_1thread_batch_4: 12.929
    cpu_1thread_batch_4_min: 12.631
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.84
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
  sha256: caac6dbe3008fb096aba5c425dd8b7b54e37b08498bbfd0cf02ce57c716cf5f8
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 6.824522495269775
    pa_mpjpe_vs_fp32_mm: 3.3324644565582275
    max_abs_rotmat_vs_fp32: 0.07449564337730408
    max_abs_betas_vs_fp32: 0.06822633743286133
    max_abs_cam_vs_fp32: 0.028173863887786865
    max_abs_confidences_vs_fp32: 0.0003441274166107178
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 14.560822486877441
    pa_mpjpe_vs_fp32_mm: 3.407869815826416
    max_abs_rotmat_vs_fp32: 0.7866817712783813
    max_abs_betas_vs_fp32: 0.1541813611984253
    max_abs_cam_vs_fp32: 0.11190778017044067
    max_abs_confidences_vs_fp32: 0.004070192575454712
    mpjpe_gt_fp32_mm: 384.18035888671875
    pa_mpjpe_gt_fp32_mm: 187.3824462890625
    mpjpe_gt_int8_mm: 386.0169372558594
    pa_mpjpe_gt_int8_mm: 187.3573760986328
    mpjpe_delta_mm: 1.836578369140625
    pa_mpjpe_delta_mm: -0.0250701904296875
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
    batch_1: 3.244
    batch_1_min: 2.813
    batch_4: 13.874
    batch_4_min: 8.008
    cpu_1thread_batch_1: 3.469
    cpu_1thread_batch_1_min: 3.161
    cpu_1thread_batch_4: 8.23
    cpu_1thread_batch_4_min: 7.75
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.84
    speedup_vs_fp32:
      batch_1: 1.463
      batch_1_min: 1.21
      cpu_1thread_batch_1: 1.673
      batch_4: 1.222
      batch_4_min: 1.296
      cpu_1thread_batch_4: 1.571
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
  sha256: a86f60423632e55952fddd868a1d708b6c02e86ea391a14e089dedfc9e6faf27
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.7136335372924805e-06
    max_abs_betas: 5.960464477539062e-07
    max_abs_cam: 4.76837158203125e-07
    max_abs_confidences: 9.313225746154785e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 4.847
    batch_1_min: 4.07
    batch_4: 20.753
    batch_4_min: 10.272
    cpu_1thread_batch_1: 4.46
    cpu_1thread_batch_1_min: 4.151
    cpu_1thread_batch_4: 12.905
    cpu_1thread_batch_4_min: 12.258
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.93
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
  sha256: 33743c6b8f1eabb5fa6861d0cbcc8dfb3502ac2067cec7b5535fb9d8d1b791f8
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 6.951107025146484
    pa_mpjpe_vs_fp32_mm: 4.359006881713867
    max_abs_rotmat_vs_fp32: 0.09659826755523682
    max_abs_betas_vs_fp32: 0.20047259330749512
    max_abs_cam_vs_fp32: 0.093464195728302
    max_abs_confidences_vs_fp32: 0.00033843517303466797
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 9.75124740600586
    pa_mpjpe_vs_fp32_mm: 3.4006292819976807
    max_abs_rotmat_vs_fp32: 0.7156413197517395
    max_abs_betas_vs_fp32: 0.08923506736755371
    max_abs_cam_vs_fp32: 0.09523886442184448
    max_abs_confidences_vs_fp32: 0.0028303563594818115
    mpjpe_gt_fp32_mm: 371.0001220703125
    pa_mpjpe_gt_fp32_mm: 189.08102416992188
    mpjpe_gt_int8_mm: 370.7198486328125
    pa_mpjpe_gt_int8_mm: 189.0582275390625
    mpjpe_delta_mm: -0.2802734375
    pa_mpjpe_delta_mm: -0.022796630859375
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
    batch_1: 3.494
    batch_1_min: 2.779
    batch_4: 16.349
    batch_4_min: 7.7
    cpu_1thread_batch_1: 2.579
    cpu_1thread_batch_1_min: 2.354
    cpu_1thread_batch_4: 8.73
    cpu_1thread_batch_4_min: 7.791
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.93
    speedup_vs_fp32:
      batch_1: 1.387
      batch_1_min: 1.465
      cpu_1thread_batch_1: 1.729
      batch_4: 1.269
      batch_4_min: 1.334
      cpu_1thread_batch_4: 1.478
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
  sha256: 25caa7e0d3da4dfb56517c8b2c1c298071fab139c2f32352ceb6cd4b80460626
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 6.079673767089844e-06
    max_abs_betas: 1.7285346984863281e-06
    max_abs_cam: 9.834766387939453e-07
    max_abs_confidences: 1.1548399925231934e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 19.129
    batch_1_min: 10.481
    batch_4: 45.135
    batch_4_min: 29.281
    cpu_1thread_batch_1: 7.954
    cpu_1thread_batch_1_min: 7.498
    cpu_1thread_batch_4: 29.516
    cpu_1thread_batch_4_min: 25.356
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.95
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
  sha256: 1816ba5d529336691eaaa636ef71109d3b6b50d3d7e2e9649bb7264d2229ba93
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 7.403723239898682
    pa_mpjpe_vs_fp32_mm: 4.903287887573242
    max_abs_rotmat_vs_fp32: 0.07337695360183716
    max_abs_betas_vs_fp32: 0.14947378635406494
    max_abs_cam_vs_fp32: 0.06456777453422546
    max_abs_confidences_vs_fp32: 0.005207479000091553
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 8.441061019897461
    pa_mpjpe_vs_fp32_mm: 2.997499465942383
    max_abs_rotmat_vs_fp32: 0.36125892400741577
    max_abs_betas_vs_fp32: 0.13449931144714355
    max_abs_cam_vs_fp32: 0.053682923316955566
    max_abs_confidences_vs_fp32: 0.009667366743087769
    mpjpe_gt_fp32_mm: 376.3922424316406
    pa_mpjpe_gt_fp32_mm: 189.75645446777344
    mpjpe_gt_int8_mm: 376.32855224609375
    pa_mpjpe_gt_int8_mm: 189.81597900390625
    mpjpe_delta_mm: -0.063690185546875
    pa_mpjpe_delta_mm: 0.0595245361328125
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
    batch_1: 13.894
    batch_1_min: 7.732
    batch_4: 29.846
    batch_4_min: 16.702
    cpu_1thread_batch_1: 5.531
    cpu_1thread_batch_1_min: 5.191
    cpu_1thread_batch_4: 20.062
    cpu_1thread_batch_4_min: 18.325
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.95
    speedup_vs_fp32:
      batch_1: 1.377
      batch_1_min: 1.356
      cpu_1thread_batch_1: 1.438
      batch_4: 1.512
      batch_4_min: 1.753
      cpu_1thread_batch_4: 1.471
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
  sha256: fcb921cf91823cb1470afeae9a5de0750e2462b162959cca2d9067976050288d
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 2.86102294921875e-06
    max_abs_betas: 1.0728836059570312e-06
    max_abs_cam: 3.5762786865234375e-07
    max_abs_confidences: 6.705522537231445e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 14.966
    batch_1_min: 8.209
    batch_4: 40.066
    batch_4_min: 24.717
    cpu_1thread_batch_1: 8.67
    cpu_1thread_batch_1_min: 8.199
    cpu_1thread_batch_4: 30.7
    cpu_1thread_batch_4_min: 24.919
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.96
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
  sha256: 9f4035a897d0a77b29898c6389e870f76df2fc07f8b2c932eb60130c4fa6838e
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 2.6398351192474365
    pa_mpjpe_vs_fp32_mm: 1.7533940076828003
    max_abs_rotmat_vs_fp32: 0.0316864550113678
    max_abs_betas_vs_fp32: 0.041100144386291504
    max_abs_cam_vs_fp32: 0.02088165283203125
    max_abs_confidences_vs_fp32: 0.0030139386653900146
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 6.224236011505127
    pa_mpjpe_vs_fp32_mm: 2.668344736099243
    max_abs_rotmat_vs_fp32: 0.26190897822380066
    max_abs_betas_vs_fp32: 0.1159524917602539
    max_abs_cam_vs_fp32: 0.05881702899932861
    max_abs_confidences_vs_fp32: 0.006743878126144409
    mpjpe_gt_fp32_mm: 364.326171875
    pa_mpjpe_gt_fp32_mm: 188.36912536621094
    mpjpe_gt_int8_mm: 364.44427490234375
    pa_mpjpe_gt_int8_mm: 188.29794311523438
    mpjpe_delta_mm: 0.11810302734375
    pa_mpjpe_delta_mm: -0.0711822509765625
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
    batch_1: 10.115
    batch_1_min: 5.932
    batch_4: 29.586
    batch_4_min: 17.49
    cpu_1thread_batch_1: 5.893
    cpu_1thread_batch_1_min: 5.292
    cpu_1thread_batch_4: 20.885
    cpu_1thread_batch_4_min: 18.034
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.96
    speedup_vs_fp32:
      batch_1: 1.48
      batch_1_min: 1.384
      cpu_1thread_batch_1: 1.471
      batch_4: 1.354
      batch_4_min: 1.413
      cpu_1thread_batch_4: 1.47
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
  sha256: fccbda2b0c603cfbd8efb28ae7a8b67dd7acce0694489dc76869629539c4822e
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 6.884336471557617e-06
    max_abs_betas: 2.175569534301758e-06
    max_abs_cam: 2.6226043701171875e-06
    max_abs_confidences: 1.3783574104309082e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 13.282
    batch_1_min: 7.157
    batch_4: 36.137
    batch_4_min: 25.345
    cpu_1thread_batch_1: 7.873
    cpu_1thread_batch_1_min: 7.433
    cpu_1thread_batch_4: 25.331
    cpu_1thread_batch_4_min: 23.996
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.04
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
  sha256: 7aee1eb3996412d9e45caa487f0ae6fe4808f7a1930916d637c14dbc348af79a
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 5.528707981109619
    pa_mpjpe_vs_fp32_mm: 3.075674295425415
    max_abs_rotmat_vs_fp32: 0.05085727572441101
    max_abs_betas_vs_fp32: 0.08329552412033081
    max_abs_cam_vs_fp32: 0.04236710071563721
    max_abs_confidences_vs_fp32: 0.0004692375659942627
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 7.727130889892578
    pa_mpjpe_vs_fp32_mm: 2.83095645904541
    max_abs_rotmat_vs_fp32: 0.4836477041244507
    max_abs_betas_vs_fp32: 0.11108386516571045
    max_abs_cam_vs_fp32: 0.07602974772453308
    max_abs_confidences_vs_fp32: 0.003494054079055786
    mpjpe_gt_fp32_mm: 370.43194580078125
    pa_mpjpe_gt_fp32_mm: 189.34429931640625
    mpjpe_gt_int8_mm: 370.1336669921875
    pa_mpjpe_gt_int8_mm: 189.26455688476562
    mpjpe_delta_mm: -0.29827880859375
    pa_mpjpe_delta_mm: -0.079742431640625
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
    batch_1: 9.819
    batch_1_min: 5.428
    batch_4: 32.329
    batch_4_min: 17.897
    cpu_1thread_batch_1: 5.244
    cpu_1thread_batch_1_min: 4.96
    cpu_1thread_batch_4: 17.932
    cpu_1thread_batch_4_min: 17.134
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.04
    speedup_vs_fp32:
      batch_1: 1.353
      batch_1_min: 1.319
      cpu_1thread_batch_1: 1.501
      batch_4: 1.118
      batch_4_min: 1.416
      cpu_1thread_batch_4: 1.413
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
  sha256: a09e4a90535bb13d4cbc24b4673d36849af4b1abab38e65399d7f4c73f01ee46
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.0579824447631836e-05
    max_abs_betas: 9.5367431640625e-07
    max_abs_cam: 8.344650268554688e-07
    max_abs_confidences: 1.7508864402770996e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 21.19
    batch_1_min: 12.605
    batch_4: 54.866
    batch_4_min: 40.625
    cpu_1thread_batch_1: 11.032
    cpu_1thread_batch_1_min: 10.377
    cpu_1thread_batch_4: 42.383
    cpu_1thread_batch_4_min: 37.526
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.05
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
  sha256: 1efc9a495a4edd39375b86dfe3e63a3f113c605fea2e2792e7667ec071c1e8ef
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 3.6114909648895264
    pa_mpjpe_vs_fp32_mm: 2.4551501274108887
    max_abs_rotmat_vs_fp32: 0.039720386266708374
    max_abs_betas_vs_fp32: 0.04898369312286377
    max_abs_cam_vs_fp32: 0.02913200855255127
    max_abs_confidences_vs_fp32: 0.00423121452331543
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 5.740848541259766
    pa_mpjpe_vs_fp32_mm: 2.3827266693115234
    max_abs_rotmat_vs_fp32: 0.30805495381355286
    max_abs_betas_vs_fp32: 0.07585769891738892
    max_abs_cam_vs_fp32: 0.039346933364868164
    max_abs_confidences_vs_fp32: 0.0067268311977386475
    mpjpe_gt_fp32_mm: 361.32537841796875
    pa_mpjpe_gt_fp32_mm: 188.9674530029297
    mpjpe_gt_int8_mm: 361.5977783203125
    pa_mpjpe_gt_int8_mm: 189.06578063964844
    mpjpe_delta_mm: 0.27239990234375
    pa_mpjpe_delta_mm: 0.09832763671875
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
    batch_1: 15.596
    batch_1_min: 9.767
    batch_4: 39.684
    batch_4_min: 25.614
    cpu_1thread_batch_1: 7.614
    cpu_1thread_batch_1_min: 7.131
    cpu_1thread_batch_4: 29.929
    cpu_1thread_batch_4_min: 26.4
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.05
    speedup_vs_fp32:
      batch_1: 1.359
      batch_1_min: 1.291
      cpu_1thread_batch_1: 1.449
      batch_4: 1.383
      batch_4_min: 1.586
      cpu_1thread_batch_4: 1.416
    goal_speedup: 1.8
    meets_goal: false
