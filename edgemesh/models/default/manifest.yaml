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
  sha256: ab70bcccf468d8187eae09a173fbadeb09a3ac8da6476c1b05ff619084f3da9e
weights:
  file: weights.bin
  sha256: b69fe32695983d503230b7c6b6145cf3499db4defd28b4a04606840c6e37563f
  bytes: 16103616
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
  int8_mode: static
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
  command: edgemesh export export/checkpoints/default/ckpt.pt -o /tmp/export_new --int8
    --calibration 256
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
  sha256: c7e1b04fff54a0ddce79bd2059d329f8d45d4b91c6d7cad4b9d185c1f88becbf
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.0728836059570312e-06
    max_abs_betas: 7.152557373046875e-07
    max_abs_cam: 5.960464477539062e-07
    max_abs_confidences: 2.384185791015625e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 13.059
    batch_1_min: 7.385
    batch_4: 35.225
    batch_4_min: 26.116
    cpu_1thread_batch_1: 4.862
    cpu_1thread_batch_1_min: 4.649
    cpu_1thread_batch_4: 14.191
    cpu_1thread_batch_4_min: 13.101
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.73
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
  sha256: ebeac281360037a9eb7fb75f962a157adf87769de99eafe46cc4f161498ca5dc
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.49400389194488525
    pa_mpjpe_vs_fp32_mm: 0.1124359667301178
    max_abs_rotmat_vs_fp32: 0.005172759294509888
    max_abs_betas_vs_fp32: 0.0014642775058746338
    max_abs_cam_vs_fp32: 0.0028690695762634277
    max_abs_confidences_vs_fp32: 0.0007542967796325684
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.3373568058013916
    pa_mpjpe_vs_fp32_mm: 0.12298522889614105
    max_abs_rotmat_vs_fp32: 0.028373807668685913
    max_abs_betas_vs_fp32: 0.009110033512115479
    max_abs_cam_vs_fp32: 0.009166240692138672
    max_abs_confidences_vs_fp32: 0.004039406776428223
    mpjpe_gt_fp32_mm: 376.697021484375
    pa_mpjpe_gt_fp32_mm: 185.52903747558594
    mpjpe_gt_int8_mm: 376.6895751953125
    pa_mpjpe_gt_int8_mm: 185.5397491455078
    mpjpe_delta_mm: -0.0074462890625
    pa_mpjpe_delta_mm: 0.010711669921875
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: static
    quantised_nodes: 16
    preprocess: symbolic_shape
    activations: s8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/blocks.
    op_types:
    - MatMul
    - Gemm
    calibration_samples: 256
  latency_ms:
    batch_1: 8.305
    batch_1_min: 3.286
    batch_4: 29.276
    batch_4_min: 18.003
    cpu_1thread_batch_1: 3.703
    cpu_1thread_batch_1_min: 3.309
    cpu_1thread_batch_4: 11.007
    cpu_1thread_batch_4_min: 10.021
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.73
    speedup_vs_fp32:
      batch_1: 1.572
      batch_1_min: 2.247
      cpu_1thread_batch_1: 1.313
      batch_4: 1.203
      batch_4_min: 1.451
      cpu_1thread_batch_4: 1.289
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
  sha256: 013c3f9127e986e5e523de01da156c28699cc3f3aefbf49d1010799cf0a5702b
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.159046173095703e-06
    max_abs_betas: 4.0531158447265625e-06
    max_abs_cam: 1.7285346984863281e-06
    max_abs_confidences: 1.5795230865478516e-06
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 19.722
    batch_1_min: 9.403
    batch_4: 38.462
    batch_4_min: 29.69
    cpu_1thread_batch_1: 5.089
    cpu_1thread_batch_1_min: 4.663
    cpu_1thread_batch_4: 14.999
    cpu_1thread_batch_4_min: 13.299
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.02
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
  sha256: 2fe4e5c27d433337c1b4c8e122dd7fcd18509263c648c06fdc23ed9aa7af475d
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.6038033962249756
    pa_mpjpe_vs_fp32_mm: 0.16702547669410706
    max_abs_rotmat_vs_fp32: 0.0035761594772338867
    max_abs_betas_vs_fp32: 0.003646373748779297
    max_abs_cam_vs_fp32: 0.002490103244781494
    max_abs_confidences_vs_fp32: 0.0010461807250976562
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.22467173635959625
    pa_mpjpe_vs_fp32_mm: 0.09243518114089966
    max_abs_rotmat_vs_fp32: 0.01155167818069458
    max_abs_betas_vs_fp32: 0.010985732078552246
    max_abs_cam_vs_fp32: 0.00785219669342041
    max_abs_confidences_vs_fp32: 0.004053086042404175
    mpjpe_gt_fp32_mm: 388.25909423828125
    pa_mpjpe_gt_fp32_mm: 184.5686798095703
    mpjpe_gt_int8_mm: 388.2730407714844
    pa_mpjpe_gt_int8_mm: 184.5704345703125
    mpjpe_delta_mm: 0.013946533203125
    pa_mpjpe_delta_mm: 0.0017547607421875
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: static
    quantised_nodes: 16
    preprocess: symbolic_shape
    activations: s8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/blocks.
    op_types:
    - MatMul
    - Gemm
    calibration_samples: 256
  latency_ms:
    batch_1: 12.331
    batch_1_min: 8.004
    batch_4: 32.846
    batch_4_min: 18.299
    cpu_1thread_batch_1: 3.9
    cpu_1thread_batch_1_min: 3.409
    cpu_1thread_batch_4: 11.993
    cpu_1thread_batch_4_min: 10.318
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.02
    speedup_vs_fp32:
      batch_1: 1.599
      batch_1_min: 1.175
      cpu_1thread_batch_1: 1.305
      batch_4: 1.171
      batch_4_min: 1.622
      cpu_1thread_batch_4: 1.251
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
  sha256: 7cf6a0e9e9754723ceddeb57eda57d10c3b592508844fec3352518d1f602c1c1
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 5.5283308029174805e-06
    max_abs_betas: 5.841255187988281e-06
    max_abs_cam: 2.6226043701171875e-06
    max_abs_confidences: 1.9669532775878906e-06
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 12.814
    batch_1_min: 8.284
    batch_4: 34.306
    batch_4_min: 25.572
    cpu_1thread_batch_1: 5.04
    cpu_1thread_batch_1_min: 4.657
    cpu_1thread_batch_4: 13.521
    cpu_1thread_batch_4_min: 12.597
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.25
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
  sha256: cb01598cf3498c1ad65cac6dc4abb58c4d5d956ab08c2423d1f6c75e88a7e565
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.5492554903030396
    pa_mpjpe_vs_fp32_mm: 0.197721928358078
    max_abs_rotmat_vs_fp32: 0.005777716636657715
    max_abs_betas_vs_fp32: 0.005376338958740234
    max_abs_cam_vs_fp32: 0.0030831098556518555
    max_abs_confidences_vs_fp32: 0.0025487542152404785
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.36010655760765076
    pa_mpjpe_vs_fp32_mm: 0.12144513428211212
    max_abs_rotmat_vs_fp32: 0.017121732234954834
    max_abs_betas_vs_fp32: 0.01656043529510498
    max_abs_cam_vs_fp32: 0.006209313869476318
    max_abs_confidences_vs_fp32: 0.007073521614074707
    mpjpe_gt_fp32_mm: 365.059814453125
    pa_mpjpe_gt_fp32_mm: 190.06292724609375
    mpjpe_gt_int8_mm: 365.0563659667969
    pa_mpjpe_gt_int8_mm: 190.053955078125
    mpjpe_delta_mm: -0.003448486328125
    pa_mpjpe_delta_mm: -0.00897216796875
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: static
    quantised_nodes: 16
    preprocess: symbolic_shape
    activations: s8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/blocks.
    op_types:
    - MatMul
    - Gemm
    calibration_samples: 256
  latency_ms:
    batch_1: 8.477
    batch_1_min: 4.125
    batch_4: 30.645
    batch_4_min: 21.364
    cpu_1thread_batch_1: 3.804
    cpu_1thread_batch_1_min: 3.438
    cpu_1thread_batch_4: 10.145
    cpu_1thread_batch_4_min: 9.675
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.25
    speedup_vs_fp32:
      batch_1: 1.512
      batch_1_min: 2.008
      cpu_1thread_batch_1: 1.325
      batch_4: 1.119
      batch_4_min: 1.197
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
  sha256: 6b59366c40a3f69dc01fca32c7244e9b43f7fb9f2c30b2978a71ff1068370841
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.3262033462524414e-06
    max_abs_betas: 5.066394805908203e-07
    max_abs_cam: 4.76837158203125e-07
    max_abs_confidences: 7.152557373046875e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 20.897
    batch_1_min: 10.919
    batch_4: 59.563
    batch_4_min: 41.019
    cpu_1thread_batch_1: 7.659
    cpu_1thread_batch_1_min: 7.3
    cpu_1thread_batch_4: 24.913
    cpu_1thread_batch_4_min: 23.954
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.45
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
  sha256: c13cfef674733a96684179e2332d0ddcd8505c894f48b9deac79cf95d3eb88e7
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.6354807019233704
    pa_mpjpe_vs_fp32_mm: 0.15513069927692413
    max_abs_rotmat_vs_fp32: 0.009192496538162231
    max_abs_betas_vs_fp32: 0.0026695728302001953
    max_abs_cam_vs_fp32: 0.004583597183227539
    max_abs_confidences_vs_fp32: 0.0010402798652648926
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.3441975712776184
    pa_mpjpe_vs_fp32_mm: 0.11490457504987717
    max_abs_rotmat_vs_fp32: 0.013277411460876465
    max_abs_betas_vs_fp32: 0.005821108818054199
    max_abs_cam_vs_fp32: 0.008231163024902344
    max_abs_confidences_vs_fp32: 0.006469786167144775
    mpjpe_gt_fp32_mm: 373.34808349609375
    pa_mpjpe_gt_fp32_mm: 184.8795928955078
    mpjpe_gt_int8_mm: 373.36968994140625
    pa_mpjpe_gt_int8_mm: 184.87615966796875
    mpjpe_delta_mm: 0.0216064453125
    pa_mpjpe_delta_mm: -0.0034332275390625
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: static
    quantised_nodes: 16
    preprocess: symbolic_shape
    activations: s8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/blocks.
    op_types:
    - MatMul
    - Gemm
    calibration_samples: 256
  latency_ms:
    batch_1: 16.881
    batch_1_min: 10.676
    batch_4: 58.255
    batch_4_min: 38.643
    cpu_1thread_batch_1: 6.075
    cpu_1thread_batch_1_min: 5.628
    cpu_1thread_batch_4: 20.457
    cpu_1thread_batch_4_min: 19.534
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.45
    speedup_vs_fp32:
      batch_1: 1.238
      batch_1_min: 1.023
      cpu_1thread_batch_1: 1.261
      batch_4: 1.022
      batch_4_min: 1.061
      cpu_1thread_batch_4: 1.218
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
  sha256: 73debf55a85bd106ef70ee203b1dd419a052cd12c046685ad9f451cf4cc34c3d
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.5762786865234375e-07
    max_abs_betas: 5.960464477539062e-07
    max_abs_cam: 2.980232238769531e-07
    max_abs_confidences: 1.1324882507324219e-06
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 20.159
    batch_1_min: 10.269
    batch_4: 61.77
    batch_4_min: 41.789
    cpu_1thread_batch_1: 8.205
    cpu_1thread_batch_1_min: 7.385
    cpu_1thread_batch_4: 24.691
    cpu_1thread_batch_4_min: 23.648
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.52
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
  sha256: 185960207fe04ac9e7a8f7bfc74cf361532d2e389e4c47c5cf7833faf8bc4cac
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.17485743761062622
    pa_mpjpe_vs_fp32_mm: 0.11252739280462265
    max_abs_rotmat_vs_fp32: 0.004804074764251709
    max_abs_betas_vs_fp32: 0.006032466888427734
    max_abs_cam_vs_fp32: 0.0023820996284484863
    max_abs_confidences_vs_fp32: 0.001608431339263916
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.34033986926078796
    pa_mpjpe_vs_fp32_mm: 0.129997119307518
    max_abs_rotmat_vs_fp32: 0.019098222255706787
    max_abs_betas_vs_fp32: 0.010718345642089844
    max_abs_cam_vs_fp32: 0.006106853485107422
    max_abs_confidences_vs_fp32: 0.010171234607696533
    mpjpe_gt_fp32_mm: 363.6039123535156
    pa_mpjpe_gt_fp32_mm: 187.94390869140625
    mpjpe_gt_int8_mm: 363.6203918457031
    pa_mpjpe_gt_int8_mm: 187.93980407714844
    mpjpe_delta_mm: 0.0164794921875
    pa_mpjpe_delta_mm: -0.0041046142578125
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: static
    quantised_nodes: 16
    preprocess: symbolic_shape
    activations: s8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/blocks.
    op_types:
    - MatMul
    - Gemm
    calibration_samples: 256
  latency_ms:
    batch_1: 14.79
    batch_1_min: 10.547
    batch_4: 56.464
    batch_4_min: 37.32
    cpu_1thread_batch_1: 6.773
    cpu_1thread_batch_1_min: 6.042
    cpu_1thread_batch_4: 21.085
    cpu_1thread_batch_4_min: 19.143
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.52
    speedup_vs_fp32:
      batch_1: 1.363
      batch_1_min: 0.974
      cpu_1thread_batch_1: 1.211
      batch_4: 1.094
      batch_4_min: 1.12
      cpu_1thread_batch_4: 1.171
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
  sha256: 68a6e44e27a44694808af1ed0867cee01b0c12307340879e48b40ce523841835
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 2.205371856689453e-06
    max_abs_betas: 1.6689300537109375e-06
    max_abs_cam: 1.1026859283447266e-06
    max_abs_confidences: 2.086162567138672e-06
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 23.55
    batch_1_min: 10.534
    batch_4: 66.793
    batch_4_min: 42.449
    cpu_1thread_batch_1: 7.973
    cpu_1thread_batch_1_min: 7.076
    cpu_1thread_batch_4: 24.121
    cpu_1thread_batch_4_min: 23.1
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.61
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
  sha256: 72eb466b8503984ea22b658700e85246b7be55b35e43f774f939cc67505f5676
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.1837209463119507
    pa_mpjpe_vs_fp32_mm: 0.4174363315105438
    max_abs_rotmat_vs_fp32: 0.005817413330078125
    max_abs_betas_vs_fp32: 0.007029414176940918
    max_abs_cam_vs_fp32: 0.005320310592651367
    max_abs_confidences_vs_fp32: 0.002442300319671631
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.3019506633281708
    pa_mpjpe_vs_fp32_mm: 0.10536693036556244
    max_abs_rotmat_vs_fp32: 0.016579508781433105
    max_abs_betas_vs_fp32: 0.009792625904083252
    max_abs_cam_vs_fp32: 0.007405221462249756
    max_abs_confidences_vs_fp32: 0.004295229911804199
    mpjpe_gt_fp32_mm: 360.3663635253906
    pa_mpjpe_gt_fp32_mm: 188.9226837158203
    mpjpe_gt_int8_mm: 360.3667297363281
    pa_mpjpe_gt_int8_mm: 188.9154052734375
    mpjpe_delta_mm: 0.0003662109375
    pa_mpjpe_delta_mm: -0.0072784423828125
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: static
    quantised_nodes: 16
    preprocess: symbolic_shape
    activations: s8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/blocks.
    op_types:
    - MatMul
    - Gemm
    calibration_samples: 256
  latency_ms:
    batch_1: 18.57
    batch_1_min: 13.298
    batch_4: 59.374
    batch_4_min: 34.347
    cpu_1thread_batch_1: 6.484
    cpu_1thread_batch_1_min: 5.67
    cpu_1thread_batch_4: 20.836
    cpu_1thread_batch_4_min: 19.318
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.61
    speedup_vs_fp32:
      batch_1: 1.268
      batch_1_min: 0.792
      cpu_1thread_batch_1: 1.23
      batch_4: 1.125
      batch_4_min: 1.236
      cpu_1thread_batch_4: 1.158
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
  sha256: bab4aa47e697de19e19af4390f508f31e92f10cb1bbf4fc1020f4728c7b7acfe
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 5.960464477539062e-07
    max_abs_betas: 9.5367431640625e-07
    max_abs_cam: 5.662441253662109e-07
    max_abs_confidences: 8.046627044677734e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 25.864
    batch_1_min: 17.261
    batch_4: 87.836
    batch_4_min: 69.482
    cpu_1thread_batch_1: 10.488
    cpu_1thread_batch_1_min: 10.159
    cpu_1thread_batch_4: 36.829
    cpu_1thread_batch_4_min: 35.696
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.76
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
  sha256: 7732fc8e5aef74753695b465b05055235434bde79503489468a68eec4abaa959
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.2362283319234848
    pa_mpjpe_vs_fp32_mm: 0.13254249095916748
    max_abs_rotmat_vs_fp32: 0.0029153823852539062
    max_abs_betas_vs_fp32: 0.00415569543838501
    max_abs_cam_vs_fp32: 0.001200348138809204
    max_abs_confidences_vs_fp32: 0.0019779205322265625
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.3229202628135681
    pa_mpjpe_vs_fp32_mm: 0.11985184252262115
    max_abs_rotmat_vs_fp32: 0.027828961610794067
    max_abs_betas_vs_fp32: 0.009006261825561523
    max_abs_cam_vs_fp32: 0.010371983051300049
    max_abs_confidences_vs_fp32: 0.005330204963684082
    mpjpe_gt_fp32_mm: 361.81414794921875
    pa_mpjpe_gt_fp32_mm: 187.80938720703125
    mpjpe_gt_int8_mm: 361.86541748046875
    pa_mpjpe_gt_int8_mm: 187.79702758789062
    mpjpe_delta_mm: 0.05126953125
    pa_mpjpe_delta_mm: -0.012359619140625
    max_mpjpe_vs_fp32_mm: 25.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
    mode: static
    quantised_nodes: 16
    preprocess: symbolic_shape
    activations: s8
    weights: s8_per_channel
    format: qdq
    calibration_method: minmax
    scopes:
    - /model/blocks.
    op_types:
    - MatMul
    - Gemm
    calibration_samples: 256
  latency_ms:
    batch_1: 23.149
    batch_1_min: 16.376
    batch_4: 71.319
    batch_4_min: 47.38
    cpu_1thread_batch_1: 8.594
    cpu_1thread_batch_1_min: 7.985
    cpu_1thread_batch_4: 31.346
    cpu_1thread_batch_4_min: 28.284
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.76
    speedup_vs_fp32:
      batch_1: 1.117
      batch_1_min: 1.054
      cpu_1thread_batch_1: 1.22
      batch_4: 1.232
      batch_4_min: 1.466
      cpu_1thread_batch_4: 1.175
    goal_speedup: 1.8
    meets_goal: false
