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
  sha256: 68f409b2ad8d7501a35e1f0ed111f46b46a986326820c6b8728acf76d7d088e3
weights:
  file: weights.bin
  sha256: 4c69ffbb69148cf0df62b07171a6ed292d36ceecfb8f9fedc0e0aeb5d9b9d34c
  bytes: 16999552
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
  folder: data/samples_tiny
  split: test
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
  sha256: cb3c956d8ee747836810bcf903240b13fd986a0cc6e0c9a644b8449d6a66bc31
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 4.880130290985107e-07
    max_abs_betas: 3.5762786865234375e-07
    max_abs_cam: 1.1920928955078125e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 9.621
    batch_1_min: 3.705
    batch_4: 34.095
    batch_4_min: 25.839
    cpu_1thread_batch_1: 4.81
    cpu_1thread_batch_1_min: 4.233
    cpu_1thread_batch_4: 12.038
    cpu_1thread_batch_4_min: 10.92
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.71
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
  sha256: 1fdf2c02ecd3b290823d6b4354731ed755508172b667f3e121cfab5037aefd17
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.044203102588653564
    pa_mpjpe_vs_fp32_mm: 0.033456116914749146
    max_abs_rotmat_vs_fp32: 0.0005475282669067383
    max_abs_betas_vs_fp32: 0.0012891292572021484
    max_abs_cam_vs_fp32: 0.0006682276725769043
    max_abs_confidences_vs_fp32: 0.0008833706378936768
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.11933082342147827
    pa_mpjpe_vs_fp32_mm: 0.09877434372901917
    max_abs_rotmat_vs_fp32: 0.006823450326919556
    max_abs_betas_vs_fp32: 0.016686320304870605
    max_abs_cam_vs_fp32: 0.009706199169158936
    max_abs_confidences_vs_fp32: 0.0012159943580627441
    mpjpe_gt_fp32_mm: 385.6145935058594
    pa_mpjpe_gt_fp32_mm: 189.927978515625
    mpjpe_gt_int8_mm: 385.60791015625
    pa_mpjpe_gt_int8_mm: 189.9313201904297
    mpjpe_delta_mm: -0.006683349609375
    pa_mpjpe_delta_mm: 0.0033416748046875
    max_mpjpe_vs_fp32_mm: 25.0
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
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
    batch_1: 8.117
    batch_1_min: 3.631
    batch_4: 21.364
    batch_4_min: 16.279
    cpu_1thread_batch_1: 3.526
    cpu_1thread_batch_1_min: 3.054
    cpu_1thread_batch_4: 8.899
    cpu_1thread_batch_4_min: 8.091
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.71
    speedup_vs_fp32:
      batch_1: 1.185
      batch_1_min: 1.02
      cpu_1thread_batch_1: 1.364
      batch_4: 1.596
      batch_4_min: 1.587
      cpu_1thread_batch_4: 1.353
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
  sha256: 18733355413577a6921321f3773e9ae100744ce2573e7b4957d742d4060ec6e3
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.5762786865234375e-07
    max_abs_betas: 7.152557373046875e-07
    max_abs_cam: 2.384185791015625e-07
    max_abs_confidences: 8.940696716308594e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 11.911
    batch_1_min: 5.103
    batch_4: 28.824
    batch_4_min: 17.246
    cpu_1thread_batch_1: 4.338
    cpu_1thread_batch_1_min: 3.994
    cpu_1thread_batch_4: 11.412
    cpu_1thread_batch_4_min: 10.279
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.99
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
  sha256: ee85e0eeebcb3ce12eb402b948452a549da41da8cda55b967af64b10bb95ea4d
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.3139346241950989
    pa_mpjpe_vs_fp32_mm: 0.2532368004322052
    max_abs_rotmat_vs_fp32: 0.005060553550720215
    max_abs_betas_vs_fp32: 0.012112259864807129
    max_abs_cam_vs_fp32: 0.006780266761779785
    max_abs_confidences_vs_fp32: 0.0007583498954772949
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.06582148373126984
    pa_mpjpe_vs_fp32_mm: 0.0528961680829525
    max_abs_rotmat_vs_fp32: 0.0032772421836853027
    max_abs_betas_vs_fp32: 0.00812840461730957
    max_abs_cam_vs_fp32: 0.004410862922668457
    max_abs_confidences_vs_fp32: 0.007433116436004639
    mpjpe_gt_fp32_mm: 390.91180419921875
    pa_mpjpe_gt_fp32_mm: 186.57928466796875
    mpjpe_gt_int8_mm: 390.9085693359375
    pa_mpjpe_gt_int8_mm: 186.57269287109375
    mpjpe_delta_mm: -0.00323486328125
    pa_mpjpe_delta_mm: -0.006591796875
    max_mpjpe_vs_fp32_mm: 25.0
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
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
    batch_1: 9.74
    batch_1_min: 7.311
    batch_4: 25.102
    batch_4_min: 11.593
    cpu_1thread_batch_1: 3.135
    cpu_1thread_batch_1_min: 2.933
    cpu_1thread_batch_4: 8.59
    cpu_1thread_batch_4_min: 7.678
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 1.99
    speedup_vs_fp32:
      batch_1: 1.223
      batch_1_min: 0.698
      cpu_1thread_batch_1: 1.384
      batch_4: 1.148
      batch_4_min: 1.488
      cpu_1thread_batch_4: 1.329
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
  sha256: b862574433ff067fa8da6579fb043ac61e4a7d3fdadc042a42ff16c22b9dfc30
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 4.172325134277344e-07
    max_abs_betas: 9.5367431640625e-07
    max_abs_cam: 3.5762786865234375e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 12.726
    batch_1_min: 5.465
    batch_4: 31.39
    batch_4_min: 21.614
    cpu_1thread_batch_1: 4.795
    cpu_1thread_batch_1_min: 4.182
    cpu_1thread_batch_4: 14.683
    cpu_1thread_batch_4_min: 10.785
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.38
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
  sha256: 5181ca5cf64057e8ac5845d706dbb360b611e542c3d173c37af16630b3bfd21a
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.16681638360023499
    pa_mpjpe_vs_fp32_mm: 0.13978566229343414
    max_abs_rotmat_vs_fp32: 0.0030783414840698242
    max_abs_betas_vs_fp32: 0.007263779640197754
    max_abs_cam_vs_fp32: 0.004169940948486328
    max_abs_confidences_vs_fp32: 0.0022369325160980225
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.09682799875736237
    pa_mpjpe_vs_fp32_mm: 0.07920324802398682
    max_abs_rotmat_vs_fp32: 0.007166504859924316
    max_abs_betas_vs_fp32: 0.016502976417541504
    max_abs_cam_vs_fp32: 0.00931692123413086
    max_abs_confidences_vs_fp32: 0.0012966394424438477
    mpjpe_gt_fp32_mm: 377.1790771484375
    pa_mpjpe_gt_fp32_mm: 193.26443481445312
    mpjpe_gt_int8_mm: 377.1811218261719
    pa_mpjpe_gt_int8_mm: 193.27029418945312
    mpjpe_delta_mm: 0.002044677734375
    pa_mpjpe_delta_mm: 0.005859375
    max_mpjpe_vs_fp32_mm: 25.0
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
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
    batch_1: 7.904
    batch_1_min: 3.381
    batch_4: 24.795
    batch_4_min: 17.283
    cpu_1thread_batch_1: 3.634
    cpu_1thread_batch_1_min: 2.835
    cpu_1thread_batch_4: 10.31
    cpu_1thread_batch_4_min: 8.092
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.38
    speedup_vs_fp32:
      batch_1: 1.61
      batch_1_min: 1.616
      cpu_1thread_batch_1: 1.319
      batch_4: 1.266
      batch_4_min: 1.251
      cpu_1thread_batch_4: 1.424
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
  sha256: 836ff739587b86d8ac0623242bdd1ea8b34f38e0ade6efc1bf45f9eeb86376ee
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.203749656677246e-07
    max_abs_betas: 5.364418029785156e-07
    max_abs_cam: 1.4901161193847656e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 21.402
    batch_1_min: 6.192
    batch_4: 54.17
    batch_4_min: 37.868
    cpu_1thread_batch_1: 6.228
    cpu_1thread_batch_1_min: 5.861
    cpu_1thread_batch_4: 21.416
    cpu_1thread_batch_4_min: 19.44
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.92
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
  sha256: 9bef08833c38199b6e793cd47825bdda54ba8feaaa9b383863d4dc8b82b48522
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.03920004144310951
    pa_mpjpe_vs_fp32_mm: 0.030319761484861374
    max_abs_rotmat_vs_fp32: 0.0004087388515472412
    max_abs_betas_vs_fp32: 0.0008812844753265381
    max_abs_cam_vs_fp32: 0.0004712343215942383
    max_abs_confidences_vs_fp32: 0.0027611851692199707
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.10264149308204651
    pa_mpjpe_vs_fp32_mm: 0.0839357003569603
    max_abs_rotmat_vs_fp32: 0.01190754771232605
    max_abs_betas_vs_fp32: 0.027274250984191895
    max_abs_cam_vs_fp32: 0.015603244304656982
    max_abs_confidences_vs_fp32: 0.004357457160949707
    mpjpe_gt_fp32_mm: 386.1951904296875
    pa_mpjpe_gt_fp32_mm: 187.33041381835938
    mpjpe_gt_int8_mm: 386.19110107421875
    pa_mpjpe_gt_int8_mm: 187.33859252929688
    mpjpe_delta_mm: -0.00408935546875
    pa_mpjpe_delta_mm: 0.0081787109375
    max_mpjpe_vs_fp32_mm: 25.0
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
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
    batch_1: 13.557
    batch_1_min: 9.175
    batch_4: 49.992
    batch_4_min: 30.746
    cpu_1thread_batch_1: 4.616
    cpu_1thread_batch_1_min: 4.045
    cpu_1thread_batch_4: 17.015
    cpu_1thread_batch_4_min: 14.02
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 2.92
    speedup_vs_fp32:
      batch_1: 1.579
      batch_1_min: 0.675
      cpu_1thread_batch_1: 1.349
      batch_4: 1.084
      batch_4_min: 1.232
      cpu_1thread_batch_4: 1.259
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
  sha256: 1489953c4fd9894ea61dc267d8c92752648d3c799cf31afe50ead2c63bf35c20
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.5762786865234375e-07
    max_abs_betas: 7.152557373046875e-07
    max_abs_cam: 2.980232238769531e-07
    max_abs_confidences: 8.940696716308594e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 13.664
    batch_1_min: 8.84
    batch_4: 46.085
    batch_4_min: 36.086
    cpu_1thread_batch_1: 5.974
    cpu_1thread_batch_1_min: 5.565
    cpu_1thread_batch_4: 22.95
    cpu_1thread_batch_4_min: 18.193
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.08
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
  sha256: c6e9c3d242745fcd7d6a230aefe234146b60961ae01a8654ee46d8a721bb7b1e
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.047210756689310074
    pa_mpjpe_vs_fp32_mm: 0.036633167415857315
    max_abs_rotmat_vs_fp32: 0.00046706199645996094
    max_abs_betas_vs_fp32: 0.001086205244064331
    max_abs_cam_vs_fp32: 0.0005907416343688965
    max_abs_confidences_vs_fp32: 0.0013796091079711914
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.10114365816116333
    pa_mpjpe_vs_fp32_mm: 0.08451509475708008
    max_abs_rotmat_vs_fp32: 0.0034811198711395264
    max_abs_betas_vs_fp32: 0.00847470760345459
    max_abs_cam_vs_fp32: 0.004904747009277344
    max_abs_confidences_vs_fp32: 0.0019342005252838135
    mpjpe_gt_fp32_mm: 375.66754150390625
    pa_mpjpe_gt_fp32_mm: 193.04185485839844
    mpjpe_gt_int8_mm: 375.65802001953125
    pa_mpjpe_gt_int8_mm: 193.04698181152344
    mpjpe_delta_mm: -0.009521484375
    pa_mpjpe_delta_mm: 0.005126953125
    max_mpjpe_vs_fp32_mm: 25.0
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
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
    batch_1: 12.971
    batch_1_min: 8.502
    batch_4: 41.954
    batch_4_min: 13.48
    cpu_1thread_batch_1: 4.071
    cpu_1thread_batch_1_min: 3.805
    cpu_1thread_batch_4: 17.799
    cpu_1thread_batch_4_min: 13.886
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.08
    speedup_vs_fp32:
      batch_1: 1.053
      batch_1_min: 1.04
      cpu_1thread_batch_1: 1.467
      batch_4: 1.098
      batch_4_min: 2.677
      cpu_1thread_batch_4: 1.289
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
  sha256: 162a16e1a475fefe8487e5aa1d9945c60e2060e3d98310961aed35449c39f2df
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.5762786865234375e-07
    max_abs_betas: 8.344650268554688e-07
    max_abs_cam: 4.76837158203125e-07
    max_abs_confidences: 1.4901161193847656e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 16.587
    batch_1_min: 7.567
    batch_4: 66.53
    batch_4_min: 33.379
    cpu_1thread_batch_1: 11.523
    cpu_1thread_batch_1_min: 6.375
    cpu_1thread_batch_4: 19.684
    cpu_1thread_batch_4_min: 18.806
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.41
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
  sha256: a6e128d2202e3a5c6d8eb5681363c1a441a77747112c598ad49eb00c4a1844fa
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.20707029104232788
    pa_mpjpe_vs_fp32_mm: 0.16682147979736328
    max_abs_rotmat_vs_fp32: 0.003389120101928711
    max_abs_betas_vs_fp32: 0.008603692054748535
    max_abs_cam_vs_fp32: 0.0047796666622161865
    max_abs_confidences_vs_fp32: 0.007624715566635132
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.0796496719121933
    pa_mpjpe_vs_fp32_mm: 0.06417818367481232
    max_abs_rotmat_vs_fp32: 0.005783796310424805
    max_abs_betas_vs_fp32: 0.014604330062866211
    max_abs_cam_vs_fp32: 0.0079670250415802
    max_abs_confidences_vs_fp32: 0.0017524659633636475
    mpjpe_gt_fp32_mm: 378.02178955078125
    pa_mpjpe_gt_fp32_mm: 190.79022216796875
    mpjpe_gt_int8_mm: 378.02496337890625
    pa_mpjpe_gt_int8_mm: 190.7892303466797
    mpjpe_delta_mm: 0.003173828125
    pa_mpjpe_delta_mm: -0.0009918212890625
    max_mpjpe_vs_fp32_mm: 25.0
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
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
    batch_1: 15.217
    batch_1_min: 9.138
    batch_4: 57.412
    batch_4_min: 32.317
    cpu_1thread_batch_1: 8.083
    cpu_1thread_batch_1_min: 4.93
    cpu_1thread_batch_4: 15.46
    cpu_1thread_batch_4_min: 13.97
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.41
    speedup_vs_fp32:
      batch_1: 1.09
      batch_1_min: 0.828
      cpu_1thread_batch_1: 1.426
      batch_4: 1.159
      batch_4_min: 1.033
      cpu_1thread_batch_4: 1.273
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
  sha256: 44c0f6f4bbf1419e8657342c6ca435fa85e8869c6f8901bc025607c4cc19a833
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.825407475233078e-07
    max_abs_betas: 8.344650268554688e-07
    max_abs_cam: 1.1920928955078125e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 22.974
    batch_1_min: 11.458
    batch_4: 73.034
    batch_4_min: 52.843
    cpu_1thread_batch_1: 9.765
    cpu_1thread_batch_1_min: 8.593
    cpu_1thread_batch_4: 34.849
    cpu_1thread_batch_4_min: 27.947
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.62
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
  sha256: 212f172ee8cfcbee1b04d92f94d96251f7e6dbddb31d5f7290b33efabcc97fce
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 0.07251890003681183
    pa_mpjpe_vs_fp32_mm: 0.055939678102731705
    max_abs_rotmat_vs_fp32: 0.0010090172290802002
    max_abs_betas_vs_fp32: 0.0021678507328033447
    max_abs_cam_vs_fp32: 0.0011729001998901367
    max_abs_confidences_vs_fp32: 0.003752589225769043
  accuracy:
    samples: 256
    joints: 24
    mpjpe_vs_fp32_mm: 0.09039643406867981
    pa_mpjpe_vs_fp32_mm: 0.07386429607868195
    max_abs_rotmat_vs_fp32: 0.003322005271911621
    max_abs_betas_vs_fp32: 0.007568836212158203
    max_abs_cam_vs_fp32: 0.004303455352783203
    max_abs_confidences_vs_fp32: 0.0023229122161865234
    mpjpe_gt_fp32_mm: 376.8368835449219
    pa_mpjpe_gt_fp32_mm: 190.75357055664062
    mpjpe_gt_int8_mm: 376.8367614746094
    pa_mpjpe_gt_int8_mm: 190.75204467773438
    mpjpe_delta_mm: -0.0001220703125
    pa_mpjpe_delta_mm: -0.00152587890625
    max_mpjpe_vs_fp32_mm: 25.0
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  quantisation:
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
    batch_1: 15.788
    batch_1_min: 7.182
    batch_4: 64.129
    batch_4_min: 36.982
    cpu_1thread_batch_1: 8.278
    cpu_1thread_batch_1_min: 6.309
    cpu_1thread_batch_4: 28.699
    cpu_1thread_batch_4_min: 22.195
    threads: 2
    cpu: Intel(R) Xeon(R) Processor
    cpu_count: 2
    load_average_1min: 3.62
    speedup_vs_fp32:
      batch_1: 1.455
      batch_1_min: 1.595
      cpu_1thread_batch_1: 1.18
      batch_4: 1.139
      batch_4_min: 1.429
      cpu_1thread_batch_4: 1.214
    goal_speedup: 1.8
    meets_goal: false
