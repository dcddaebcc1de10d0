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
  lidar_fill_px: 7
body_model:
  name: edgemesh-anny-smpl-v1
  identity: 1ef6a99074b58334
opset: 17
source_checkpoint:
  file: /work/main/export/checkpoints/default/ckpt.pt
  sha256: 5cba03cb70f60407d931ec7123423b285c0e336fd5afd7666d892c23f426e650
weights:
  file: weights.bin
  sha256: c5286bbf3e5237a6b56cecd7e63882d43c0a70c0db56bb48291cbcd91cfb6c2f
  bytes: 17870144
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
  int8_mode: dynamic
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
  command: edgemesh export export/checkpoints/default/ckpt.pt -o edgemesh/models/default
    --int8 --calibration 256 --int8-mode dynamic --overwrite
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
  sha256: be355db03e8fc7ea4939fd4f065ceefe4cad733f2f3651ebc982321fc6e83625
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.1920928955078125e-06
    max_abs_betas: 3.5762786865234375e-07
    max_abs_cam: 1.6391277313232422e-07
    max_abs_confidences: 5.029141902923584e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 4.576
    batch_1_min: 3.635
    batch_4: 21.868
    batch_4_min: 11.327
    cpu_1thread_batch_1: 4.253
    cpu_1thread_batch_1_min: 4.114
    cpu_1thread_batch_4: 12.435
    cpu_1thread_batch_4_min: 12.13
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.32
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
  sha256: 68db5b0cd48f4b89d46245f1fbbbe856a4cd317e3046077e776582132539fb9d
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.9732884168624878
    pa_mpjpe_vs_fp32_mm: 0.6648086309432983
    max_abs_rotmat_vs_fp32: 0.011307716369628906
    max_abs_betas_vs_fp32: 0.007680058479309082
    max_abs_cam_vs_fp32: 0.002178749069571495
    max_abs_confidences_vs_fp32: 9.742379188537598e-05
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 1.8088364601135254
    pa_mpjpe_vs_fp32_mm: 0.5597360134124756
    max_abs_rotmat_vs_fp32: 0.08083748817443848
    max_abs_betas_vs_fp32: 0.026371359825134277
    max_abs_cam_vs_fp32: 0.008907675743103027
    max_abs_confidences_vs_fp32: 0.0014459192752838135
    mpjpe_gt_fp32_mm: 380.3785400390625
    pa_mpjpe_gt_fp32_mm: 182.91354370117188
    mpjpe_gt_int8_mm: 380.19256591796875
    pa_mpjpe_gt_int8_mm: 182.95611572265625
    mpjpe_delta_mm: -0.18597412109375
    pa_mpjpe_delta_mm: 0.042572021484375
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
    batch_1: 3.085
    batch_1_min: 2.676
    batch_4: 14.118
    batch_4_min: 8.015
    cpu_1thread_batch_1: 2.644
    cpu_1thread_batch_1_min: 2.418
    cpu_1thread_batch_4: 8.3
    cpu_1thread_batch_4_min: 8.028
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.32
    speedup_vs_fp32:
      batch_1: 1.483
      batch_1_min: 1.358
      cpu_1thread_batch_1: 1.609
      batch_4: 1.549
      batch_4_min: 1.413
      cpu_1thread_batch_4: 1.498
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
  sha256: 6d2906a66d3d5804c37376cbc7fe261e250b8c370c49cfa508e3f34ce1ab01b7
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 6.5267086029052734e-06
    max_abs_betas: 2.0191073417663574e-06
    max_abs_cam: 3.039836883544922e-06
    max_abs_confidences: 4.6566128730773926e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 9.041
    batch_1_min: 5.199
    batch_4: 17.201
    batch_4_min: 9.87
    cpu_1thread_batch_1: 4.477
    cpu_1thread_batch_1_min: 4.166
    cpu_1thread_batch_4: 12.476
    cpu_1thread_batch_4_min: 12.187
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.29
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
  sha256: 2a559851de738b42590e16eb8876c7eb4db4dcedb9a75319a810d662ac3478b1
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 2.1947295665740967
    pa_mpjpe_vs_fp32_mm: 0.557365894317627
    max_abs_rotmat_vs_fp32: 0.011835157871246338
    max_abs_betas_vs_fp32: 0.003957271575927734
    max_abs_cam_vs_fp32: 0.0035763978958129883
    max_abs_confidences_vs_fp32: 3.325939178466797e-05
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 1.8076156377792358
    pa_mpjpe_vs_fp32_mm: 0.6130291223526001
    max_abs_rotmat_vs_fp32: 0.16457709670066833
    max_abs_betas_vs_fp32: 0.015750527381896973
    max_abs_cam_vs_fp32: 0.008642196655273438
    max_abs_confidences_vs_fp32: 0.00018966197967529297
    mpjpe_gt_fp32_mm: 367.23590087890625
    pa_mpjpe_gt_fp32_mm: 171.46612548828125
    mpjpe_gt_int8_mm: 367.47802734375
    pa_mpjpe_gt_int8_mm: 171.4608612060547
    mpjpe_delta_mm: 0.24212646484375
    pa_mpjpe_delta_mm: -0.0052642822265625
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
    batch_1: 8.172
    batch_1_min: 3.413
    batch_4: 13.259
    batch_4_min: 6.968
    cpu_1thread_batch_1: 2.654
    cpu_1thread_batch_1_min: 2.499
    cpu_1thread_batch_4: 8.289
    cpu_1thread_batch_4_min: 8.052
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.29
    speedup_vs_fp32:
      batch_1: 1.106
      batch_1_min: 1.523
      cpu_1thread_batch_1: 1.687
      batch_4: 1.297
      batch_4_min: 1.416
      cpu_1thread_batch_4: 1.505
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
  sha256: 4622feb110b20b87b49a1bb26c435a7941a33e14e3ad7a45c2572bb6b6f73990
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 2.8014183044433594e-06
    max_abs_betas: 1.0728836059570312e-06
    max_abs_cam: 9.94652509689331e-07
    max_abs_confidences: 7.450580596923828e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 4.767
    batch_1_min: 4.358
    batch_4: 17.122
    batch_4_min: 12.741
    cpu_1thread_batch_1: 4.788
    cpu_1thread_batch_1_min: 4.287
    cpu_1thread_batch_4: 13.407
    cpu_1thread_batch_4_min: 12.153
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.27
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
  sha256: de32d9bc7c736b669e0c6c70c6527fac192cf46e1109ad10a934340862bcf9dc
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.0672357082366943
    pa_mpjpe_vs_fp32_mm: 0.6407442688941956
    max_abs_rotmat_vs_fp32: 0.006636828184127808
    max_abs_betas_vs_fp32: 0.005808472633361816
    max_abs_cam_vs_fp32: 0.0031793713569641113
    max_abs_confidences_vs_fp32: 4.06801700592041e-05
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 1.8136636018753052
    pa_mpjpe_vs_fp32_mm: 0.5789762735366821
    max_abs_rotmat_vs_fp32: 0.12784025073051453
    max_abs_betas_vs_fp32: 0.01412874460220337
    max_abs_cam_vs_fp32: 0.0076220035552978516
    max_abs_confidences_vs_fp32: 0.0010709166526794434
    mpjpe_gt_fp32_mm: 338.38922119140625
    pa_mpjpe_gt_fp32_mm: 167.146484375
    mpjpe_gt_int8_mm: 338.55767822265625
    pa_mpjpe_gt_int8_mm: 167.1302032470703
    mpjpe_delta_mm: 0.16845703125
    pa_mpjpe_delta_mm: -0.0162811279296875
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
    batch_1: 3.668
    batch_1_min: 2.967
    batch_4: 16.103
    batch_4_min: 7.975
    cpu_1thread_batch_1: 2.999
    cpu_1thread_batch_1_min: 2.634
    cpu_1thread_batch_4: 8.699
    cpu_1thread_batch_4_min: 8.022
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.27
    speedup_vs_fp32:
      batch_1: 1.3
      batch_1_min: 1.469
      cpu_1thread_batch_1: 1.597
      batch_4: 1.063
      batch_4_min: 1.598
      cpu_1thread_batch_4: 1.541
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
  sha256: eaf8a1d137f1e42020616dc31deb860f33719c38792d78361996a2a7323f1666
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.7881393432617188e-06
    max_abs_betas: 2.1457672119140625e-06
    max_abs_cam: 8.381903171539307e-07
    max_abs_confidences: 1.0058283805847168e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 9.748
    batch_1_min: 5.722
    batch_4: 29.799
    batch_4_min: 20.606
    cpu_1thread_batch_1: 9.215
    cpu_1thread_batch_1_min: 6.951
    cpu_1thread_batch_4: 25.306
    cpu_1thread_batch_4_min: 22.764
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.41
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
  sha256: 4b5ae1282ef0fbc112b81fa4de4fe381b9696a8a5e744ad3bf2d6d2709282b50
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.8960729837417603
    pa_mpjpe_vs_fp32_mm: 0.39952677488327026
    max_abs_rotmat_vs_fp32: 0.007252037525177002
    max_abs_betas_vs_fp32: 0.006054997444152832
    max_abs_cam_vs_fp32: 0.002036958932876587
    max_abs_confidences_vs_fp32: 0.00010722875595092773
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 1.6225461959838867
    pa_mpjpe_vs_fp32_mm: 0.5284563899040222
    max_abs_rotmat_vs_fp32: 0.04368308186531067
    max_abs_betas_vs_fp32: 0.016530394554138184
    max_abs_cam_vs_fp32: 0.008460849523544312
    max_abs_confidences_vs_fp32: 0.0011833608150482178
    mpjpe_gt_fp32_mm: 362.40985107421875
    pa_mpjpe_gt_fp32_mm: 172.0184783935547
    mpjpe_gt_int8_mm: 362.50640869140625
    pa_mpjpe_gt_int8_mm: 172.0494842529297
    mpjpe_delta_mm: 0.0965576171875
    pa_mpjpe_delta_mm: 0.031005859375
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
    batch_1: 5.291
    batch_1_min: 4.207
    batch_4: 23.83
    batch_4_min: 14.427
    cpu_1thread_batch_1: 6.263
    cpu_1thread_batch_1_min: 4.956
    cpu_1thread_batch_4: 19.397
    cpu_1thread_batch_4_min: 16.332
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.41
    speedup_vs_fp32:
      batch_1: 1.842
      batch_1_min: 1.36
      cpu_1thread_batch_1: 1.471
      batch_4: 1.25
      batch_4_min: 1.428
      cpu_1thread_batch_4: 1.305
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
  sha256: ded30a256250ed160d7083d4aaef57f82fd2457038fd420a31fa281e3e63ee44
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.7881393432617188e-06
    max_abs_betas: 4.76837158203125e-07
    max_abs_cam: 6.407499313354492e-07
    max_abs_confidences: 7.450580596923828e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 14.733
    batch_1_min: 9.632
    batch_4: 34.42
    batch_4_min: 20.937
    cpu_1thread_batch_1: 9.816
    cpu_1thread_batch_1_min: 9.343
    cpu_1thread_batch_4: 22.849
    cpu_1thread_batch_4_min: 22.331
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.53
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
  sha256: 711aa4c3e9635c31193ddce9cca9d322f1d430470ec7d2f801e1569ca4803348
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.9677616953849792
    pa_mpjpe_vs_fp32_mm: 0.5173592567443848
    max_abs_rotmat_vs_fp32: 0.010257422924041748
    max_abs_betas_vs_fp32: 0.003834247589111328
    max_abs_cam_vs_fp32: 0.001929938793182373
    max_abs_confidences_vs_fp32: 0.00011458992958068848
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 1.3588721752166748
    pa_mpjpe_vs_fp32_mm: 0.5571855902671814
    max_abs_rotmat_vs_fp32: 0.047439008951187134
    max_abs_betas_vs_fp32: 0.014423489570617676
    max_abs_cam_vs_fp32: 0.007387280464172363
    max_abs_confidences_vs_fp32: 0.002847999334335327
    mpjpe_gt_fp32_mm: 332.72161865234375
    pa_mpjpe_gt_fp32_mm: 168.67269897460938
    mpjpe_gt_int8_mm: 332.824951171875
    pa_mpjpe_gt_int8_mm: 168.69662475585938
    mpjpe_delta_mm: 0.10333251953125
    pa_mpjpe_delta_mm: 0.02392578125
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
    batch_1: 10.771
    batch_1_min: 9.275
    batch_4: 31.35
    batch_4_min: 21.656
    cpu_1thread_batch_1: 6.315
    cpu_1thread_batch_1_min: 5.829
    cpu_1thread_batch_4: 16.576
    cpu_1thread_batch_4_min: 16.026
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.53
    speedup_vs_fp32:
      batch_1: 1.368
      batch_1_min: 1.038
      cpu_1thread_batch_1: 1.554
      batch_4: 1.098
      batch_4_min: 0.967
      cpu_1thread_batch_4: 1.378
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
  sha256: a6e38e345fced32777fb8ecc4c240822ac4d4ab211226e7888cda6d0c61f1a35
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 4.9173831939697266e-06
    max_abs_betas: 3.6954879760742188e-06
    max_abs_cam: 1.1026859283447266e-06
    max_abs_confidences: 5.587935447692871e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 15.467
    batch_1_min: 5.59
    batch_4: 28.771
    batch_4_min: 20.644
    cpu_1thread_batch_1: 7.292
    cpu_1thread_batch_1_min: 6.86
    cpu_1thread_batch_4: 23.651
    cpu_1thread_batch_4_min: 22.711
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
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
  sha256: f82320d7b753f47bc05a68fda640259e867d9494008cbeda71bf13113dabf297
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.9095442891120911
    pa_mpjpe_vs_fp32_mm: 0.5751693248748779
    max_abs_rotmat_vs_fp32: 0.008820712566375732
    max_abs_betas_vs_fp32: 0.007299184799194336
    max_abs_cam_vs_fp32: 0.0027025938034057617
    max_abs_confidences_vs_fp32: 3.445148468017578e-05
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 1.4192686080932617
    pa_mpjpe_vs_fp32_mm: 0.6018857359886169
    max_abs_rotmat_vs_fp32: 0.04050755500793457
    max_abs_betas_vs_fp32: 0.01739102602005005
    max_abs_cam_vs_fp32: 0.009209871292114258
    max_abs_confidences_vs_fp32: 0.0007274448871612549
    mpjpe_gt_fp32_mm: 327.9004211425781
    pa_mpjpe_gt_fp32_mm: 167.05715942382812
    mpjpe_gt_int8_mm: 327.9033203125
    pa_mpjpe_gt_int8_mm: 167.07589721679688
    mpjpe_delta_mm: 0.002899169921875
    pa_mpjpe_delta_mm: 0.01873779296875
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
    batch_1: 8.698
    batch_1_min: 4.197
    batch_4: 25.6
    batch_4_min: 14.213
    cpu_1thread_batch_1: 5.018
    cpu_1thread_batch_1_min: 4.674
    cpu_1thread_batch_4: 17.153
    cpu_1thread_batch_4_min: 16.698
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.61
    speedup_vs_fp32:
      batch_1: 1.778
      batch_1_min: 1.332
      cpu_1thread_batch_1: 1.453
      batch_4: 1.124
      batch_4_min: 1.452
      cpu_1thread_batch_4: 1.379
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
  sha256: 78f7590fcfd29d7da66fd2f71e78638d6169f2bef0f444974453ccc4031470ff
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.1888484954833984e-06
    max_abs_betas: 2.6226043701171875e-06
    max_abs_cam: 6.556510925292969e-07
    max_abs_confidences: 8.940696716308594e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 15.902
    batch_1_min: 8.085
    batch_4: 61.396
    batch_4_min: 54.283
    cpu_1thread_batch_1: 10.153
    cpu_1thread_batch_1_min: 9.677
    cpu_1thread_batch_4: 33.958
    cpu_1thread_batch_4_min: 33.209
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.59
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
  sha256: ce518a7c85bee1018449c7729a3a894a46f14efdce0dcc24eef03e65fb4ec1aa
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.6607497930526733
    pa_mpjpe_vs_fp32_mm: 0.34248828887939453
    max_abs_rotmat_vs_fp32: 0.006172388792037964
    max_abs_betas_vs_fp32: 0.005913496017456055
    max_abs_cam_vs_fp32: 0.0016878247261047363
    max_abs_confidences_vs_fp32: 9.98377799987793e-05
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 1.7001501321792603
    pa_mpjpe_vs_fp32_mm: 0.5425831079483032
    max_abs_rotmat_vs_fp32: 0.11292588710784912
    max_abs_betas_vs_fp32: 0.01957911252975464
    max_abs_cam_vs_fp32: 0.00926351547241211
    max_abs_confidences_vs_fp32: 0.0016714930534362793
    mpjpe_gt_fp32_mm: 325.8565673828125
    pa_mpjpe_gt_fp32_mm: 167.22280883789062
    mpjpe_gt_int8_mm: 325.96734619140625
    pa_mpjpe_gt_int8_mm: 167.24249267578125
    mpjpe_delta_mm: 0.11077880859375
    pa_mpjpe_delta_mm: 0.019683837890625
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
    batch_1: 15.378
    batch_1_min: 6.373
    batch_4: 49.51
    batch_4_min: 31.098
    cpu_1thread_batch_1: 7.09
    cpu_1thread_batch_1_min: 6.763
    cpu_1thread_batch_4: 24.682
    cpu_1thread_batch_4_min: 23.262
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.59
    speedup_vs_fp32:
      batch_1: 1.034
      batch_1_min: 1.269
      cpu_1thread_batch_1: 1.432
      batch_4: 1.24
      batch_4_min: 1.746
      cpu_1thread_batch_4: 1.376
    goal_speedup: 1.8
    meets_goal: false
