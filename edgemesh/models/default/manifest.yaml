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
  file: /work/main/export/checkpoints/default/ckpt.pt
  sha256: 06906925a5be06fb6d205bf8af83fc80e6a098d4131a3489ef7115252a4a8ab7
weights:
  file: weights.bin
  sha256: e54fb65ecdef8d69ff9a1f9762eb80e12c8f37a238eafc49dde6c437f8158af6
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
  sha256: 78d76eb027c0cf92ca7136f6369d81bbf215398a51b626b9d4e9fa99a8433966
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 4.76837158203125e-07
    max_abs_betas: 2.086162567138672e-07
    max_abs_cam: 1.564621925354004e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 2.342
    batch_1_min: 2.126
    batch_4: 9.47
    batch_4_min: 5.258
    cpu_1thread_batch_1: 2.211
    cpu_1thread_batch_1_min: 2.123
    cpu_1thread_batch_4: 5.801
    cpu_1thread_batch_4_min: 5.674
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.3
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
  sha256: 721beaff741a09e94d6256358d13a54eb8a51e6b37f5c53d81278378ae2f3cca
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.19848738610744476
    pa_mpjpe_vs_fp32_mm: 0.14972232282161713
    max_abs_rotmat_vs_fp32: 0.002759605646133423
    max_abs_betas_vs_fp32: 0.002644568681716919
    max_abs_cam_vs_fp32: 0.0017948523163795471
    max_abs_confidences_vs_fp32: 0.00036853551864624023
  accuracy:
    samples: 744
    joints: 24
    mpjpe_vs_fp32_mm: 1.7153027057647705
    pa_mpjpe_vs_fp32_mm: 0.31636539101600647
    max_abs_rotmat_vs_fp32: 1.9880478382110596
    max_abs_betas_vs_fp32: 0.006506890058517456
    max_abs_cam_vs_fp32: 0.0042226193472743034
    max_abs_confidences_vs_fp32: 0.0031476616859436035
    mpjpe_gt_fp32_mm: 348.6867370605469
    pa_mpjpe_gt_fp32_mm: 126.90385437011719
    mpjpe_gt_int8_mm: 348.18743896484375
    pa_mpjpe_gt_int8_mm: 126.92033386230469
    mpjpe_delta_mm: -0.499298095703125
    pa_mpjpe_delta_mm: 0.0164794921875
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
    batch_1: 1.909
    batch_1_min: 1.653
    batch_4: 8.301
    batch_4_min: 4.035
    cpu_1thread_batch_1: 1.603
    cpu_1thread_batch_1_min: 1.564
    cpu_1thread_batch_4: 4.153
    cpu_1thread_batch_4_min: 4.049
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.3
    speedup_vs_fp32:
      batch_1: 1.227
      batch_1_min: 1.286
      cpu_1thread_batch_1: 1.379
      batch_4: 1.141
      batch_4_min: 1.303
      cpu_1thread_batch_4: 1.397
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
  sha256: 0512251dd08457dbd806c42cc466b5a3fe64c22f47aa527bc4f8e0b23aeeabbd
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 4.470348358154297e-07
    max_abs_betas: 2.086162567138672e-07
    max_abs_cam: 1.0617077350616455e-07
    max_abs_confidences: 8.195638656616211e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 2.47
    batch_1_min: 2.229
    batch_4: 11.292
    batch_4_min: 6.667
    cpu_1thread_batch_1: 2.713
    cpu_1thread_batch_1_min: 2.333
    cpu_1thread_batch_4: 5.722
    cpu_1thread_batch_4_min: 5.602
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
  sha256: b0708e1e346ad6ed1676a572b09eaaeadf80b99a413bcad10eca7a783e9e08f1
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.17954513430595398
    pa_mpjpe_vs_fp32_mm: 0.14683613181114197
    max_abs_rotmat_vs_fp32: 0.001804053783416748
    max_abs_betas_vs_fp32: 0.002062886953353882
    max_abs_cam_vs_fp32: 0.001999984495341778
    max_abs_confidences_vs_fp32: 0.00012630224227905273
  accuracy:
    samples: 744
    joints: 24
    mpjpe_vs_fp32_mm: 3.718703508377075
    pa_mpjpe_vs_fp32_mm: 0.27632391452789307
    max_abs_rotmat_vs_fp32: 1.9731045961380005
    max_abs_betas_vs_fp32: 0.005391359329223633
    max_abs_cam_vs_fp32: 0.003647133708000183
    max_abs_confidences_vs_fp32: 0.0034067630767822266
    mpjpe_gt_fp32_mm: 386.5618591308594
    pa_mpjpe_gt_fp32_mm: 131.56399536132812
    mpjpe_gt_int8_mm: 387.7850646972656
    pa_mpjpe_gt_int8_mm: 131.56729125976562
    mpjpe_delta_mm: 1.22320556640625
    pa_mpjpe_delta_mm: 0.0032958984375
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
    batch_1: 2.086
    batch_1_min: 1.64
    batch_4: 8.37
    batch_4_min: 4.259
    cpu_1thread_batch_1: 1.964
    cpu_1thread_batch_1_min: 1.626
    cpu_1thread_batch_4: 4.088
    cpu_1thread_batch_4_min: 3.986
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.43
    speedup_vs_fp32:
      batch_1: 1.184
      batch_1_min: 1.359
      cpu_1thread_batch_1: 1.381
      batch_4: 1.349
      batch_4_min: 1.565
      cpu_1thread_batch_4: 1.4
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
  sha256: 763213d5f73d2b7ac2c8b85ec6cd6d0b6f9fb170491ec29d6ca41e8010ae4c1d
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 6.854534149169922e-07
    max_abs_betas: 2.384185791015625e-07
    max_abs_cam: 1.3364478945732117e-07
    max_abs_confidences: 8.940696716308594e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 1.997
    batch_1_min: 1.421
    batch_4: 7.299
    batch_4_min: 4.397
    cpu_1thread_batch_1: 2.06
    cpu_1thread_batch_1_min: 1.909
    cpu_1thread_batch_4: 5.753
    cpu_1thread_batch_4_min: 5.492
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.43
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
  sha256: 0266b34306f380a4beb5be16974883f2c4f7f153de813bd3b57ad12ddc0d800f
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.14388984441757202
    pa_mpjpe_vs_fp32_mm: 0.11578841507434845
    max_abs_rotmat_vs_fp32: 0.002363234758377075
    max_abs_betas_vs_fp32: 0.0022317320108413696
    max_abs_cam_vs_fp32: 0.0021506398916244507
    max_abs_confidences_vs_fp32: 0.00015047192573547363
  accuracy:
    samples: 582
    joints: 24
    mpjpe_vs_fp32_mm: 4.041889667510986
    pa_mpjpe_vs_fp32_mm: 0.3407171666622162
    max_abs_rotmat_vs_fp32: 1.941997766494751
    max_abs_betas_vs_fp32: 0.0065920352935791016
    max_abs_cam_vs_fp32: 0.004153462592512369
    max_abs_confidences_vs_fp32: 0.0031234920024871826
    mpjpe_gt_fp32_mm: 339.3440856933594
    pa_mpjpe_gt_fp32_mm: 123.84210968017578
    mpjpe_gt_int8_mm: 340.675537109375
    pa_mpjpe_gt_int8_mm: 123.8534927368164
    mpjpe_delta_mm: 1.331451416015625
    pa_mpjpe_delta_mm: 0.011383056640625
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
    batch_1: 1.432
    batch_1_min: 1.109
    batch_4: 7.348
    batch_4_min: 2.797
    cpu_1thread_batch_1: 1.515
    cpu_1thread_batch_1_min: 1.42
    cpu_1thread_batch_4: 4.083
    cpu_1thread_batch_4_min: 3.925
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.43
    speedup_vs_fp32:
      batch_1: 1.395
      batch_1_min: 1.281
      cpu_1thread_batch_1: 1.36
      batch_4: 0.993
      batch_4_min: 1.572
      cpu_1thread_batch_4: 1.409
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
  sha256: d516174b4d6bd782496a22a0a764b777c2ddd97f5fbcbe63bbf6b7eb42365b1e
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.5762786865234375e-07
    max_abs_betas: 2.384185791015625e-07
    max_abs_cam: 1.6391277313232422e-07
    max_abs_confidences: 9.685754776000977e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 6.634
    batch_1_min: 2.029
    batch_4: 11.484
    batch_4_min: 6.591
    cpu_1thread_batch_1: 3.372
    cpu_1thread_batch_1_min: 3.279
    cpu_1thread_batch_4: 10.056
    cpu_1thread_batch_4_min: 9.687
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.4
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
  sha256: ca2992bb852fa0c1815b71cb095a31785576ac6f70f131e00a83d61b18548b68
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.33384156227111816
    pa_mpjpe_vs_fp32_mm: 0.2561047673225403
    max_abs_rotmat_vs_fp32: 0.004314213991165161
    max_abs_betas_vs_fp32: 0.0022400319576263428
    max_abs_cam_vs_fp32: 0.004044809378683567
    max_abs_confidences_vs_fp32: 0.00031685829162597656
  accuracy:
    samples: 744
    joints: 24
    mpjpe_vs_fp32_mm: 1.9911351203918457
    pa_mpjpe_vs_fp32_mm: 0.3151991665363312
    max_abs_rotmat_vs_fp32: 1.9885128736495972
    max_abs_betas_vs_fp32: 0.006327718496322632
    max_abs_cam_vs_fp32: 0.00487450510263443
    max_abs_confidences_vs_fp32: 0.004823952913284302
    mpjpe_gt_fp32_mm: 348.13067626953125
    pa_mpjpe_gt_fp32_mm: 126.34779357910156
    mpjpe_gt_int8_mm: 348.027587890625
    pa_mpjpe_gt_int8_mm: 126.34648895263672
    mpjpe_delta_mm: -0.10308837890625
    pa_mpjpe_delta_mm: -0.00130462646484375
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
    batch_1: 2.338
    batch_1_min: 1.647
    batch_4: 8.702
    batch_4_min: 5.319
    cpu_1thread_batch_1: 2.543
    cpu_1thread_batch_1_min: 2.468
    cpu_1thread_batch_4: 7.329
    cpu_1thread_batch_4_min: 7.105
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.4
    speedup_vs_fp32:
      batch_1: 2.837
      batch_1_min: 1.232
      cpu_1thread_batch_1: 1.326
      batch_4: 1.32
      batch_4_min: 1.239
      cpu_1thread_batch_4: 1.372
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
  sha256: a19cc05ba0f7579b54fcde94e9a75cba6c7ef7273c82bee5cb993dc37e432ff7
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.6398262232542038e-06
    max_abs_betas: 2.980232238769531e-07
    max_abs_cam: 2.682209014892578e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 3.384
    batch_1_min: 2.288
    batch_4: 10.92
    batch_4_min: 6.898
    cpu_1thread_batch_1: 3.27
    cpu_1thread_batch_1_min: 3.133
    cpu_1thread_batch_4: 9.873
    cpu_1thread_batch_4_min: 9.643
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.37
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
  sha256: 715357c980a3b78910e25fb9ce4f0ec5579cc348e500c1f1de466e18e7f913be
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.25260090827941895
    pa_mpjpe_vs_fp32_mm: 0.2035028338432312
    max_abs_rotmat_vs_fp32: 0.00422242283821106
    max_abs_betas_vs_fp32: 0.003113389015197754
    max_abs_cam_vs_fp32: 0.0025627780705690384
    max_abs_confidences_vs_fp32: 0.00032317638397216797
  accuracy:
    samples: 582
    joints: 24
    mpjpe_vs_fp32_mm: 4.9384026527404785
    pa_mpjpe_vs_fp32_mm: 0.3628159761428833
    max_abs_rotmat_vs_fp32: 1.9788649082183838
    max_abs_betas_vs_fp32: 0.0059840381145477295
    max_abs_cam_vs_fp32: 0.004398703575134277
    max_abs_confidences_vs_fp32: 0.0030416548252105713
    mpjpe_gt_fp32_mm: 326.2337951660156
    pa_mpjpe_gt_fp32_mm: 121.52982330322266
    mpjpe_gt_int8_mm: 324.6154479980469
    pa_mpjpe_gt_int8_mm: 121.52534484863281
    mpjpe_delta_mm: -1.61834716796875
    pa_mpjpe_delta_mm: -0.00447845458984375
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
    batch_1: 6.278
    batch_1_min: 2.064
    batch_4: 8.63
    batch_4_min: 5.588
    cpu_1thread_batch_1: 2.435
    cpu_1thread_batch_1_min: 2.356
    cpu_1thread_batch_4: 7.196
    cpu_1thread_batch_4_min: 6.94
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.37
    speedup_vs_fp32:
      batch_1: 0.539
      batch_1_min: 1.109
      cpu_1thread_batch_1: 1.343
      batch_4: 1.265
      batch_4_min: 1.234
      cpu_1thread_batch_4: 1.372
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
  sha256: b58a42af92278e317f3c732fdbaf7800fbf696a90655453ec662d52569106354
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 5.662441253662109e-07
    max_abs_betas: 3.5762786865234375e-07
    max_abs_cam: 2.980232238769531e-07
    max_abs_confidences: 8.940696716308594e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 6.972
    batch_1_min: 2.588
    batch_4: 10.358
    batch_4_min: 8.179
    cpu_1thread_batch_1: 3.442
    cpu_1thread_batch_1_min: 3.377
    cpu_1thread_batch_4: 9.801
    cpu_1thread_batch_4_min: 9.531
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.42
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
  sha256: 9ad9146b6b857c39be912d0e33261c5fa1dcb58e82ec845c8ab7b7cc396d5689
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.17375050485134125
    pa_mpjpe_vs_fp32_mm: 0.13905447721481323
    max_abs_rotmat_vs_fp32: 0.002588510513305664
    max_abs_betas_vs_fp32: 0.0025628209114074707
    max_abs_cam_vs_fp32: 0.001849844353273511
    max_abs_confidences_vs_fp32: 7.18533992767334e-05
  accuracy:
    samples: 582
    joints: 24
    mpjpe_vs_fp32_mm: 2.230550527572632
    pa_mpjpe_vs_fp32_mm: 0.3480478525161743
    max_abs_rotmat_vs_fp32: 1.8422129154205322
    max_abs_betas_vs_fp32: 0.00595739483833313
    max_abs_cam_vs_fp32: 0.004264995455741882
    max_abs_confidences_vs_fp32: 0.004258543252944946
    mpjpe_gt_fp32_mm: 341.2264099121094
    pa_mpjpe_gt_fp32_mm: 122.90225219726562
    mpjpe_gt_int8_mm: 340.7734069824219
    pa_mpjpe_gt_int8_mm: 122.9172134399414
    mpjpe_delta_mm: -0.4530029296875
    pa_mpjpe_delta_mm: 0.01496124267578125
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
    batch_1: 2.876
    batch_1_min: 1.992
    batch_4: 12.682
    batch_4_min: 5.509
    cpu_1thread_batch_1: 2.584
    cpu_1thread_batch_1_min: 2.469
    cpu_1thread_batch_4: 7.149
    cpu_1thread_batch_4_min: 6.866
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.42
    speedup_vs_fp32:
      batch_1: 2.424
      batch_1_min: 1.299
      cpu_1thread_batch_1: 1.332
      batch_4: 0.817
      batch_4_min: 1.485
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
  sha256: a592c8234a057e3ac98821e79db49120e04d1c699204952e3a999205bc94f223
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 9.5367431640625e-07
    max_abs_betas: 1.4901161193847656e-07
    max_abs_cam: 1.4901161193847656e-07
    max_abs_confidences: 1.0803341865539551e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 7.124
    batch_1_min: 3.028
    batch_4: 16.612
    batch_4_min: 13.376
    cpu_1thread_batch_1: 4.49
    cpu_1thread_batch_1_min: 4.363
    cpu_1thread_batch_4: 13.613
    cpu_1thread_batch_4_min: 13.489
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.46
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
  sha256: 4700b1f4886f875e360c5c81770b2f06ff35868ae4b3536cdb148e823e613364
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.199078768491745
    pa_mpjpe_vs_fp32_mm: 0.16651979088783264
    max_abs_rotmat_vs_fp32: 0.0030412226915359497
    max_abs_betas_vs_fp32: 0.002252519130706787
    max_abs_cam_vs_fp32: 0.002115342766046524
    max_abs_confidences_vs_fp32: 0.0003031790256500244
  accuracy:
    samples: 582
    joints: 24
    mpjpe_vs_fp32_mm: 2.5248019695281982
    pa_mpjpe_vs_fp32_mm: 0.36266329884529114
    max_abs_rotmat_vs_fp32: 1.9909114837646484
    max_abs_betas_vs_fp32: 0.006803885102272034
    max_abs_cam_vs_fp32: 0.004248097538948059
    max_abs_confidences_vs_fp32: 0.004812359809875488
    mpjpe_gt_fp32_mm: 328.56060791015625
    pa_mpjpe_gt_fp32_mm: 121.1306381225586
    mpjpe_gt_int8_mm: 328.3324279785156
    pa_mpjpe_gt_int8_mm: 121.13949584960938
    mpjpe_delta_mm: -0.228179931640625
    pa_mpjpe_delta_mm: 0.00885772705078125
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
    batch_1: 7.682
    batch_1_min: 2.556
    batch_4: 12.009
    batch_4_min: 7.342
    cpu_1thread_batch_1: 3.374
    cpu_1thread_batch_1_min: 3.188
    cpu_1thread_batch_4: 10.042
    cpu_1thread_batch_4_min: 9.826
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.46
    speedup_vs_fp32:
      batch_1: 0.927
      batch_1_min: 1.185
      cpu_1thread_batch_1: 1.331
      batch_4: 1.383
      batch_4_min: 1.822
      cpu_1thread_batch_4: 1.356
    goal_speedup: 1.8
    meets_goal: false
