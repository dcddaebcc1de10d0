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
    sha256: e7a8c663793414d6273f0bdf16e096d9cbb3005b305a5624642c451b725fe262
    bytes: 16578624
  - file: weights_1.bin
    sha256: f0d79d42c62e21615abeb105018ec8901aa31d90a74f337935f6f91d10ac6c47
    bytes: 10935488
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
  sha256: 97a93fd5cb541a9152cfa5550fc01de64fe07e9dd702c696ecaed5fe45e95657
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 2.980232238769531e-07
    max_abs_betas: 3.2782554626464844e-07
    max_abs_cam: 1.7881393432617188e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 3.419
    batch_1_min: 2.49
    batch_4: 9.653
    batch_4_min: 5.825
    cpu_1thread_batch_1: 3.463
    cpu_1thread_batch_1_min: 3.289
    cpu_1thread_batch_4: 7.767
    cpu_1thread_batch_4_min: 7.369
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.33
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
  sha256: 36dde5cb7beea88c33df77683294f043687797c5c0d541331e48b9d89ebd3190
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.3008065223693848
    median_mpjpe_vs_fp32_mm: 1.2426462173461914
    pa_mpjpe_vs_fp32_mm: 1.197487235069275
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.02255842089653015
    max_abs_betas_vs_fp32: 0.00448983907699585
    max_abs_cam_vs_fp32: 0.009600400924682617
    max_abs_confidences_vs_fp32: 0.0018835365772247314
  accuracy:
    samples: 4000
    joints: 24
    mpjpe_vs_fp32_mm: 23.984603881835938
    median_mpjpe_vs_fp32_mm: 0.9353464841842651
    pa_mpjpe_vs_fp32_mm: 1.6050069332122803
    root_flip_share_vs_fp32: 0.03875
    max_abs_rotmat_vs_fp32: 1.9895775318145752
    max_abs_betas_vs_fp32: 0.029573053121566772
    max_abs_cam_vs_fp32: 0.06008280813694
    max_abs_confidences_vs_fp32: 0.0411701500415802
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
    batch_1: 2.175
    batch_1_min: 1.74
    batch_4: 8.371
    batch_4_min: 3.37
    cpu_1thread_batch_1: 2.286
    cpu_1thread_batch_1_min: 2.163
    cpu_1thread_batch_4: 4.116
    cpu_1thread_batch_4_min: 3.875
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.33
    speedup_vs_fp32:
      batch_1: 1.572
      batch_1_min: 1.431
      cpu_1thread_batch_1: 1.515
      batch_4: 1.153
      batch_4_min: 1.728
      cpu_1thread_batch_4: 1.887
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
  sha256: fb2198e1e3a9319411eb9b12c2c3525e359acce7538767d3b01d9432e87ee0bd
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.1175870895385742e-06
    max_abs_betas: 2.384185791015625e-07
    max_abs_cam: 1.1920928955078125e-07
    max_abs_confidences: 8.940696716308594e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 2.324
    batch_1_min: 1.953
    batch_4: 8.707
    batch_4_min: 5.248
    cpu_1thread_batch_1: 3.225
    cpu_1thread_batch_1_min: 3.009
    cpu_1thread_batch_4: 7.189
    cpu_1thread_batch_4_min: 6.938
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.41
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
  sha256: 332f60cb5b34628318082193e609e73b1e7e3addc7496fcaf76c323befaf8d58
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 77.380859375
    median_mpjpe_vs_fp32_mm: 1.5708677768707275
    pa_mpjpe_vs_fp32_mm: 1.3404432535171509
    root_flip_share_vs_fp32: 0.125
    max_abs_rotmat_vs_fp32: 1.2117557525634766
    max_abs_betas_vs_fp32: 0.0039016008377075195
    max_abs_cam_vs_fp32: 0.010517418384552002
    max_abs_confidences_vs_fp32: 0.0002072751522064209
  accuracy:
    samples: 4000
    joints: 24
    mpjpe_vs_fp32_mm: 15.284847259521484
    median_mpjpe_vs_fp32_mm: 0.7613598108291626
    pa_mpjpe_vs_fp32_mm: 1.1989699602127075
    root_flip_share_vs_fp32: 0.0255
    max_abs_rotmat_vs_fp32: 1.9894707202911377
    max_abs_betas_vs_fp32: 0.02230164408683777
    max_abs_cam_vs_fp32: 0.033868804574012756
    max_abs_confidences_vs_fp32: 0.043579041957855225
    mpjpe_gt_fp32_mm: 353.195556640625
    pa_mpjpe_gt_fp32_mm: 125.42414093017578
    mpjpe_gt_int8_mm: 353.9253845214844
    pa_mpjpe_gt_int8_mm: 125.44708251953125
    mpjpe_delta_mm: 0.729827880859375
    pa_mpjpe_delta_mm: 0.02294158935546875
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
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
    batch_1: 1.529
    batch_1_min: 1.309
    batch_4: 7.282
    batch_4_min: 2.757
    cpu_1thread_batch_1: 2.079
    cpu_1thread_batch_1_min: 1.88
    cpu_1thread_batch_4: 3.781
    cpu_1thread_batch_4_min: 3.254
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.41
    speedup_vs_fp32:
      batch_1: 1.52
      batch_1_min: 1.492
      cpu_1thread_batch_1: 1.551
      batch_4: 1.196
      batch_4_min: 1.904
      cpu_1thread_batch_4: 1.901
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
  sha256: 9d964db9329e8be382be8e62bd9c5d5e7d6a445a16cea85681183fc73b41e339
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 7.82310962677002e-07
    max_abs_betas: 2.384185791015625e-07
    max_abs_cam: 1.1920928955078125e-07
    max_abs_confidences: 5.960464477539063e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 7.239
    batch_1_min: 2.679
    batch_4: 9.328
    batch_4_min: 4.933
    cpu_1thread_batch_1: 3.071
    cpu_1thread_batch_1_min: 2.659
    cpu_1thread_batch_4: 7.289
    cpu_1thread_batch_4_min: 7.117
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.5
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
  sha256: 3c979f20f7ea4d53d2fa60482560a2c3fc219f9914a90ebf6d05a7c97cfc003a
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 70.73477172851562
    median_mpjpe_vs_fp32_mm: 1.5942142009735107
    pa_mpjpe_vs_fp32_mm: 1.9290919303894043
    root_flip_share_vs_fp32: 0.25
    max_abs_rotmat_vs_fp32: 1.84664785861969
    max_abs_betas_vs_fp32: 0.01661515235900879
    max_abs_cam_vs_fp32: 0.014538612216711044
    max_abs_confidences_vs_fp32: 0.0013952255249023438
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 17.973533630371094
    median_mpjpe_vs_fp32_mm: 1.0646235942840576
    pa_mpjpe_vs_fp32_mm: 1.690335750579834
    root_flip_share_vs_fp32: 0.029087568891610533
    max_abs_rotmat_vs_fp32: 1.9895586967468262
    max_abs_betas_vs_fp32: 0.027151107788085938
    max_abs_cam_vs_fp32: 0.03826332092285156
    max_abs_confidences_vs_fp32: 0.07346844673156738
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
    batch_1: 4.826
    batch_1_min: 1.553
    batch_4: 3.623
    batch_4_min: 2.798
    cpu_1thread_batch_1: 1.934
    cpu_1thread_batch_1_min: 1.554
    cpu_1thread_batch_4: 3.845
    cpu_1thread_batch_4_min: 3.679
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.5
    speedup_vs_fp32:
      batch_1: 1.5
      batch_1_min: 1.725
      cpu_1thread_batch_1: 1.588
      batch_4: 2.575
      batch_4_min: 1.763
      cpu_1thread_batch_4: 1.896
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
  sha256: a120672a18620035f80cbd8d5236a20070ac7be2f4cd9354ef3dc007a14b56e0
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 7.748603820800781e-07
    max_abs_betas: 2.086162567138672e-07
    max_abs_cam: 1.341104507446289e-07
    max_abs_confidences: 6.705522537231445e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 6.263
    batch_1_min: 3.571
    batch_4: 16.091
    batch_4_min: 8.814
    cpu_1thread_batch_1: 4.617
    cpu_1thread_batch_1_min: 4.433
    cpu_1thread_batch_4: 10.771
    cpu_1thread_batch_4_min: 10.586
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.55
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
  sha256: 001491f4c9dc575401ccf64464019308cc3fdd46d724c8e03781bdbf9feb78d5
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.6986627578735352
    median_mpjpe_vs_fp32_mm: 1.3115227222442627
    pa_mpjpe_vs_fp32_mm: 1.3752639293670654
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.023553580045700073
    max_abs_betas_vs_fp32: 0.004563719034194946
    max_abs_cam_vs_fp32: 0.007287740707397461
    max_abs_confidences_vs_fp32: 0.0010065436363220215
  accuracy:
    samples: 4000
    joints: 24
    mpjpe_vs_fp32_mm: 16.607166290283203
    median_mpjpe_vs_fp32_mm: 0.811561107635498
    pa_mpjpe_vs_fp32_mm: 1.2487425804138184
    root_flip_share_vs_fp32: 0.0265
    max_abs_rotmat_vs_fp32: 1.9897310733795166
    max_abs_betas_vs_fp32: 0.019481301307678223
    max_abs_cam_vs_fp32: 0.03694780915975571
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
    batch_1: 3.066
    batch_1_min: 2.728
    batch_4: 9.451
    batch_4_min: 4.524
    cpu_1thread_batch_1: 2.635
    cpu_1thread_batch_1_min: 2.468
    cpu_1thread_batch_4: 4.889
    cpu_1thread_batch_4_min: 4.673
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.55
    speedup_vs_fp32:
      batch_1: 2.043
      batch_1_min: 1.309
      cpu_1thread_batch_1: 1.752
      batch_4: 1.703
      batch_4_min: 1.948
      cpu_1thread_batch_4: 2.203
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
  sha256: 87f0924deacf5b446795b3da7c516276badb0821a4bcaf15c9468218faf8185d
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 5.103647708892822e-07
    max_abs_betas: 2.384185791015625e-07
    max_abs_cam: 1.564621925354004e-07
    max_abs_confidences: 1.1920928955078125e-07
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 4.654
    batch_1_min: 3.806
    batch_4: 16.916
    batch_4_min: 9.308
    cpu_1thread_batch_1: 5.134
    cpu_1thread_batch_1_min: 4.963
    cpu_1thread_batch_4: 12.868
    cpu_1thread_batch_4_min: 12.139
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.69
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
  sha256: f099012caef63ef11937343944b1b9416b2980dfd91de38e9123dca3f26840eb
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 43.81728744506836
    median_mpjpe_vs_fp32_mm: 2.4661622047424316
    pa_mpjpe_vs_fp32_mm: 1.4649568796157837
    root_flip_share_vs_fp32: 0.125
    max_abs_rotmat_vs_fp32: 1.8467261791229248
    max_abs_betas_vs_fp32: 0.01298379898071289
    max_abs_cam_vs_fp32: 0.013843536376953125
    max_abs_confidences_vs_fp32: 0.003606081008911133
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 19.1485595703125
    median_mpjpe_vs_fp32_mm: 1.01639986038208
    pa_mpjpe_vs_fp32_mm: 1.5680605173110962
    root_flip_share_vs_fp32: 0.031537048377219844
    max_abs_rotmat_vs_fp32: 1.98927640914917
    max_abs_betas_vs_fp32: 0.01957862079143524
    max_abs_cam_vs_fp32: 0.032704174518585205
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
    batch_1: 2.882
    batch_1_min: 2.584
    batch_4: 14.579
    batch_4_min: 5.497
    cpu_1thread_batch_1: 3.097
    cpu_1thread_batch_1_min: 2.953
    cpu_1thread_batch_4: 6.401
    cpu_1thread_batch_4_min: 5.406
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.69
    speedup_vs_fp32:
      batch_1: 1.615
      batch_1_min: 1.473
      cpu_1thread_batch_1: 1.658
      batch_4: 1.16
      batch_4_min: 1.693
      cpu_1thread_batch_4: 2.01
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
  sha256: cf19d81b90c7175667ec9e3d04d9ccce046de761664049f8f251c7898d71231d
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 7.82310962677002e-07
    max_abs_betas: 2.086162567138672e-07
    max_abs_cam: 1.6391277313232422e-07
    max_abs_confidences: 6.705522537231445e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 3.765
    batch_1_min: 2.899
    batch_4: 15.842
    batch_4_min: 8.869
    cpu_1thread_batch_1: 3.654
    cpu_1thread_batch_1_min: 3.367
    cpu_1thread_batch_4: 10.243
    cpu_1thread_batch_4_min: 10.009
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.69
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
  sha256: 2e10253812e6253f7ed610d61603e8d0fefe299a35c2bec72b467a0fae8741e1
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.6580967903137207
    median_mpjpe_vs_fp32_mm: 1.1344821453094482
    pa_mpjpe_vs_fp32_mm: 1.2371447086334229
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.033009886741638184
    max_abs_betas_vs_fp32: 0.01010720431804657
    max_abs_cam_vs_fp32: 0.012580886483192444
    max_abs_confidences_vs_fp32: 0.0037735402584075928
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 14.73177719116211
    median_mpjpe_vs_fp32_mm: 0.9017365574836731
    pa_mpjpe_vs_fp32_mm: 1.3585470914840698
    root_flip_share_vs_fp32: 0.022351500306184935
    max_abs_rotmat_vs_fp32: 1.989566445350647
    max_abs_betas_vs_fp32: 0.022166892886161804
    max_abs_cam_vs_fp32: 0.022802697494626045
    max_abs_confidences_vs_fp32: 0.069190114736557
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
    batch_1: 2.064
    batch_1_min: 1.704
    batch_4: 8.825
    batch_4_min: 4.853
    cpu_1thread_batch_1: 1.9
    cpu_1thread_batch_1_min: 1.692
    cpu_1thread_batch_4: 4.63
    cpu_1thread_batch_4_min: 4.525
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.69
    speedup_vs_fp32:
      batch_1: 1.824
      batch_1_min: 1.701
      cpu_1thread_batch_1: 1.923
      batch_4: 1.795
      batch_4_min: 1.828
      cpu_1thread_batch_4: 2.212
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
  sha256: 536bea6f0b002346ad649bdac21fa495fce80c5f2942d140161e3ab0d9099828
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 5.587935447692871e-07
    max_abs_betas: 5.364418029785156e-07
    max_abs_cam: 1.4901161193847656e-07
    max_abs_confidences: 7.078051567077637e-08
    batches:
    - 1
    - 8
    max_allowed: 0.0001
  latency_ms:
    batch_1: 6.687
    batch_1_min: 4.353
    batch_4: 24.4
    batch_4_min: 12.576
    cpu_1thread_batch_1: 4.987
    cpu_1thread_batch_1_min: 4.814
    cpu_1thread_batch_4: 15.796
    cpu_1thread_batch_4_min: 14.177
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.8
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
  sha256: 626437a20e587f81106fd9a7133fdfb21265e6adeeb6369f578e5103626f3807
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 2.046982765197754
    median_mpjpe_vs_fp32_mm: 2.075941801071167
    pa_mpjpe_vs_fp32_mm: 1.4712187051773071
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.022671818733215332
    max_abs_betas_vs_fp32: 0.008714675903320312
    max_abs_cam_vs_fp32: 0.009887516498565674
    max_abs_confidences_vs_fp32: 0.003895998001098633
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 15.36785888671875
    median_mpjpe_vs_fp32_mm: 0.9038664102554321
    pa_mpjpe_vs_fp32_mm: 1.3239398002624512
    root_flip_share_vs_fp32: 0.02449479485609308
    max_abs_rotmat_vs_fp32: 1.989288568496704
    max_abs_betas_vs_fp32: 0.020285874605178833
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
    batch_1: 3.144
    batch_1_min: 2.486
    batch_4: 13.841
    batch_4_min: 7.299
    cpu_1thread_batch_1: 2.53
    cpu_1thread_batch_1_min: 2.443
    cpu_1thread_batch_4: 6.88
    cpu_1thread_batch_4_min: 6.113
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.8
    speedup_vs_fp32:
      batch_1: 2.127
      batch_1_min: 1.751
      cpu_1thread_batch_1: 1.971
      batch_4: 1.763
      batch_4_min: 1.723
      cpu_1thread_batch_4: 2.296
    goal_speedup: 1.8
    meets_goal: false
