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
    sha256: 6b57727773966f7988d0553f312a862249a8f405cde78aac997810be6a4bd125
    bytes: 16624704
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
  root_readout: min_risk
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
  sha256: 63a9386659883dae2ea30646eff682766a79617ac4dd6e31dc97edce743fa1cc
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
    nodes_before: 1108
    nodes_after: 589
  latency_ms:
    batch_1: 3.175
    batch_1_min: 2.207
    batch_4: 9.791
    batch_4_min: 6.344
    cpu_1thread_batch_1: 3.027
    cpu_1thread_batch_1_min: 2.914
    cpu_1thread_batch_4: 8.019
    cpu_1thread_batch_4_min: 7.602
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.65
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
  sha256: f1b6155f9203b34708cd404ffc691d5833fb9694f5a5e181021b92783667d76f
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.4458110332489014
    median_mpjpe_vs_fp32_mm: 1.254056692123413
    pa_mpjpe_vs_fp32_mm: 1.2873826026916504
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.02441936731338501
    max_abs_betas_vs_fp32: 0.006195187568664551
    max_abs_cam_vs_fp32: 0.010359227657318115
    max_abs_confidences_vs_fp32: 0.0018877983093261719
  accuracy:
    samples: 4000
    joints: 24
    mpjpe_vs_fp32_mm: 16.289798736572266
    median_mpjpe_vs_fp32_mm: 0.9491648077964783
    pa_mpjpe_vs_fp32_mm: 1.6175998449325562
    root_flip_share_vs_fp32: 0.01525
    max_abs_rotmat_vs_fp32: 1.9895336627960205
    max_abs_betas_vs_fp32: 0.031033694744110107
    max_abs_cam_vs_fp32: 0.05926994979381561
    max_abs_confidences_vs_fp32: 0.040444761514663696
    mpjpe_gt_fp32_mm: 361.086181640625
    pa_mpjpe_gt_fp32_mm: 130.66561889648438
    mpjpe_gt_int8_mm: 362.67138671875
    pa_mpjpe_gt_int8_mm: 130.67222595214844
    mpjpe_delta_mm: 1.585205078125
    pa_mpjpe_delta_mm: 0.0066070556640625
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 613
    nodes_after: 560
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
    batch_1: 1.929
    batch_1_min: 1.587
    batch_4: 4.789
    batch_4_min: 3.349
    cpu_1thread_batch_1: 1.715
    cpu_1thread_batch_1_min: 1.589
    cpu_1thread_batch_4: 3.964
    cpu_1thread_batch_4_min: 3.74
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.65
    speedup_vs_fp32:
      batch_1: 1.646
      batch_1_min: 1.391
      cpu_1thread_batch_1: 1.765
      batch_4: 2.044
      batch_4_min: 1.894
      cpu_1thread_batch_4: 2.023
    goal_speedup: 1.8
    meets_goal: false
    meets_goal_cpu_1thread: false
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
  sha256: 4062d88b2ea3a94d2e0fa163af97f375e6df64e17b45cbeed165fa787bace99c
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
    nodes_before: 1108
    nodes_after: 589
  latency_ms:
    batch_1: 4.777
    batch_1_min: 3.121
    batch_4: 12.6
    batch_4_min: 6.58
    cpu_1thread_batch_1: 3.218
    cpu_1thread_batch_1_min: 3.03
    cpu_1thread_batch_4: 9.872
    cpu_1thread_batch_4_min: 8.188
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.04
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
  sha256: 8bdbf00e0aa94a38c88ad5c5ebd7fb0729b97ef120f50f465425906d0825d2fc
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 36.59429931640625
    median_mpjpe_vs_fp32_mm: 1.471785068511963
    pa_mpjpe_vs_fp32_mm: 1.5865899324417114
    root_flip_share_vs_fp32: 0.125
    max_abs_rotmat_vs_fp32: 1.684471845626831
    max_abs_betas_vs_fp32: 0.0036378279328346252
    max_abs_cam_vs_fp32: 0.011532843112945557
    max_abs_confidences_vs_fp32: 0.00018364191055297852
  accuracy:
    samples: 4000
    joints: 24
    mpjpe_vs_fp32_mm: 9.536882400512695
    median_mpjpe_vs_fp32_mm: 0.7715493440628052
    pa_mpjpe_vs_fp32_mm: 1.2224243879318237
    root_flip_share_vs_fp32: 0.01125
    max_abs_rotmat_vs_fp32: 1.990330457687378
    max_abs_betas_vs_fp32: 0.022064387798309326
    max_abs_cam_vs_fp32: 0.03415374457836151
    max_abs_confidences_vs_fp32: 0.043876051902770996
    mpjpe_gt_fp32_mm: 348.1302490234375
    pa_mpjpe_gt_fp32_mm: 125.42420196533203
    mpjpe_gt_int8_mm: 347.64727783203125
    pa_mpjpe_gt_int8_mm: 125.43887329101562
    mpjpe_delta_mm: -0.48297119140625
    pa_mpjpe_delta_mm: 0.01467132568359375
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 613
    nodes_after: 560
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
    batch_1: 3.379
    batch_1_min: 2.634
    batch_4: 7.556
    batch_4_min: 3.267
    cpu_1thread_batch_1: 1.873
    cpu_1thread_batch_1_min: 1.736
    cpu_1thread_batch_4: 5.468
    cpu_1thread_batch_4_min: 4.03
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.04
    speedup_vs_fp32:
      batch_1: 1.414
      batch_1_min: 1.185
      cpu_1thread_batch_1: 1.718
      batch_4: 1.668
      batch_4_min: 2.014
      cpu_1thread_batch_4: 1.805
    goal_speedup: 1.8
    meets_goal: false
    meets_goal_cpu_1thread: false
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
  sha256: a2e2f91fce93fdceba95b7b87a3cbf259f74f34f98f0348d848e4586349ffcb1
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
    nodes_before: 1108
    nodes_after: 589
  latency_ms:
    batch_1: 3.279
    batch_1_min: 2.747
    batch_4: 15.291
    batch_4_min: 8.543
    cpu_1thread_batch_1: 4.71
    cpu_1thread_batch_1_min: 4.341
    cpu_1thread_batch_4: 12.551
    cpu_1thread_batch_4_min: 9.661
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.26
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
  sha256: 08205d04a8d4c5e649946fc3f641fdba6d85017d307c271ab22387548b238d70
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 21.668249130249023
    median_mpjpe_vs_fp32_mm: 3.261841058731079
    pa_mpjpe_vs_fp32_mm: 1.892723560333252
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.3581717312335968
    max_abs_betas_vs_fp32: 0.016720835119485855
    max_abs_cam_vs_fp32: 0.013298168778419495
    max_abs_confidences_vs_fp32: 0.001536935567855835
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 14.124593734741211
    median_mpjpe_vs_fp32_mm: 1.0973236560821533
    pa_mpjpe_vs_fp32_mm: 1.6922926902770996
    root_flip_share_vs_fp32: 0.01837109614206981
    max_abs_rotmat_vs_fp32: 1.9894700050354004
    max_abs_betas_vs_fp32: 0.027262777090072632
    max_abs_cam_vs_fp32: 0.03710579872131348
    max_abs_confidences_vs_fp32: 0.07483094930648804
    mpjpe_gt_fp32_mm: 311.0320129394531
    pa_mpjpe_gt_fp32_mm: 121.18229675292969
    mpjpe_gt_int8_mm: 311.6334533691406
    pa_mpjpe_gt_int8_mm: 121.19316101074219
    mpjpe_delta_mm: 0.6014404296875
    pa_mpjpe_delta_mm: 0.0108642578125
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 613
    nodes_after: 560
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
    batch_1: 1.997
    batch_1_min: 1.612
    batch_4: 8.547
    batch_4_min: 4.388
    cpu_1thread_batch_1: 2.7
    cpu_1thread_batch_1_min: 2.503
    cpu_1thread_batch_4: 6.095
    cpu_1thread_batch_4_min: 5.186
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.26
    speedup_vs_fp32:
      batch_1: 1.642
      batch_1_min: 1.704
      cpu_1thread_batch_1: 1.744
      batch_4: 1.789
      batch_4_min: 1.947
      cpu_1thread_batch_4: 2.059
    goal_speedup: 1.8
    meets_goal: false
    meets_goal_cpu_1thread: false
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
  sha256: 72438eb27822acf90ca1760f94b4ab2c0455c38dcd12b579272f12210e67f850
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
    nodes_before: 1136
    nodes_after: 610
  latency_ms:
    batch_1: 9.428
    batch_1_min: 5.38
    batch_4: 25.283
    batch_4_min: 14.646
    cpu_1thread_batch_1: 4.623
    cpu_1thread_batch_1_min: 4.441
    cpu_1thread_batch_4: 13.235
    cpu_1thread_batch_4_min: 12.962
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.44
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
  sha256: 43629f85daa6886e17a1b30fb044892df1479c077fd743d9ca31bdc3838ac123
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 1.8171167373657227
    median_mpjpe_vs_fp32_mm: 1.3757151365280151
    pa_mpjpe_vs_fp32_mm: 1.466810703277588
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.02548271417617798
    max_abs_betas_vs_fp32: 0.004980921745300293
    max_abs_cam_vs_fp32: 0.007166087627410889
    max_abs_confidences_vs_fp32: 0.0009228289127349854
  accuracy:
    samples: 4000
    joints: 24
    mpjpe_vs_fp32_mm: 12.706457138061523
    median_mpjpe_vs_fp32_mm: 0.8607262372970581
    pa_mpjpe_vs_fp32_mm: 1.27048659324646
    root_flip_share_vs_fp32: 0.01575
    max_abs_rotmat_vs_fp32: 1.9894942045211792
    max_abs_betas_vs_fp32: 0.020075440406799316
    max_abs_cam_vs_fp32: 0.03432565927505493
    max_abs_confidences_vs_fp32: 0.04047369956970215
    mpjpe_gt_fp32_mm: 340.9413146972656
    pa_mpjpe_gt_fp32_mm: 124.72264099121094
    mpjpe_gt_int8_mm: 341.3283996582031
    pa_mpjpe_gt_int8_mm: 124.72826385498047
    mpjpe_delta_mm: 0.3870849609375
    pa_mpjpe_delta_mm: 0.00562286376953125
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 688
    nodes_after: 635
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
    batch_1: 8.229
    batch_1_min: 3.917
    batch_4: 16.267
    batch_4_min: 8.613
    cpu_1thread_batch_1: 2.436
    cpu_1thread_batch_1_min: 2.292
    cpu_1thread_batch_4: 6.047
    cpu_1thread_batch_4_min: 5.86
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.44
    speedup_vs_fp32:
      batch_1: 1.146
      batch_1_min: 1.374
      cpu_1thread_batch_1: 1.898
      batch_4: 1.554
      batch_4_min: 1.7
      cpu_1thread_batch_4: 2.189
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
  sha256: 44d1aea746e76cbce9c1d310581386344f1d7176c5f055c077e8bdc6995711a2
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
    nodes_before: 1136
    nodes_after: 610
  latency_ms:
    batch_1: 7.259
    batch_1_min: 3.698
    batch_4: 16.432
    batch_4_min: 10.659
    cpu_1thread_batch_1: 4.989
    cpu_1thread_batch_1_min: 4.66
    cpu_1thread_batch_4: 13.111
    cpu_1thread_batch_4_min: 12.622
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.5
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
  sha256: e905148dc530406d1e1c94a2e9501f2ae4cd2827a751370af98410107cdd2ff1
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 8.562999725341797
    median_mpjpe_vs_fp32_mm: 1.9923210144042969
    pa_mpjpe_vs_fp32_mm: 1.5030698776245117
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.3577170670032501
    max_abs_betas_vs_fp32: 0.011268705129623413
    max_abs_cam_vs_fp32: 0.016092538833618164
    max_abs_confidences_vs_fp32: 0.0036955177783966064
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 13.386731147766113
    median_mpjpe_vs_fp32_mm: 1.0591583251953125
    pa_mpjpe_vs_fp32_mm: 1.571638584136963
    root_flip_share_vs_fp32: 0.015615431720759338
    max_abs_rotmat_vs_fp32: 1.9892761707305908
    max_abs_betas_vs_fp32: 0.02075609564781189
    max_abs_cam_vs_fp32: 0.03511357307434082
    max_abs_confidences_vs_fp32: 0.08864060044288635
    mpjpe_gt_fp32_mm: 306.5318603515625
    pa_mpjpe_gt_fp32_mm: 120.37445831298828
    mpjpe_gt_int8_mm: 308.0293273925781
    pa_mpjpe_gt_int8_mm: 120.37245178222656
    mpjpe_delta_mm: 1.497467041015625
    pa_mpjpe_delta_mm: -0.00200653076171875
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 688
    nodes_after: 635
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
    batch_1: 3.03
    batch_1_min: 2.372
    batch_4: 5.876
    batch_4_min: 4.541
    cpu_1thread_batch_1: 2.704
    cpu_1thread_batch_1_min: 2.49
    cpu_1thread_batch_4: 6.024
    cpu_1thread_batch_4_min: 5.81
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.5
    speedup_vs_fp32:
      batch_1: 2.396
      batch_1_min: 1.559
      cpu_1thread_batch_1: 1.845
      batch_4: 2.796
      batch_4_min: 2.347
      cpu_1thread_batch_4: 2.176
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
  sha256: 8522164daa7d4e66fa1730a04ffe95bc9f752188b829fa48397d0c65c318d2dd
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
    nodes_before: 1136
    nodes_after: 610
  latency_ms:
    batch_1: 7.376
    batch_1_min: 3.157
    batch_4: 16.466
    batch_4_min: 9.97
    cpu_1thread_batch_1: 4.897
    cpu_1thread_batch_1_min: 4.594
    cpu_1thread_batch_4: 13.703
    cpu_1thread_batch_4_min: 12.811
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.54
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
  sha256: a0939bd0bae8a531184d62d7da153f09209bb75177344c9d789bf13941419c51
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 8.71407413482666
    median_mpjpe_vs_fp32_mm: 1.5144140720367432
    pa_mpjpe_vs_fp32_mm: 1.2531638145446777
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.357329785823822
    max_abs_betas_vs_fp32: 0.010107431560754776
    max_abs_cam_vs_fp32: 0.013467639684677124
    max_abs_confidences_vs_fp32: 0.00377538800239563
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 11.98619556427002
    median_mpjpe_vs_fp32_mm: 0.9299302101135254
    pa_mpjpe_vs_fp32_mm: 1.3805371522903442
    root_flip_share_vs_fp32: 0.01653398652786283
    max_abs_rotmat_vs_fp32: 1.9895654916763306
    max_abs_betas_vs_fp32: 0.021512284874916077
    max_abs_cam_vs_fp32: 0.02181696891784668
    max_abs_confidences_vs_fp32: 0.06556084752082825
    mpjpe_gt_fp32_mm: 305.93603515625
    pa_mpjpe_gt_fp32_mm: 118.98046875
    mpjpe_gt_int8_mm: 305.4508972167969
    pa_mpjpe_gt_int8_mm: 118.9965591430664
    mpjpe_delta_mm: -0.485137939453125
    pa_mpjpe_delta_mm: 0.01609039306640625
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 688
    nodes_after: 635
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
    batch_1: 2.861
    batch_1_min: 2.408
    batch_4: 12.335
    batch_4_min: 4.9
    cpu_1thread_batch_1: 2.658
    cpu_1thread_batch_1_min: 2.283
    cpu_1thread_batch_4: 6.027
    cpu_1thread_batch_4_min: 5.699
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.54
    speedup_vs_fp32:
      batch_1: 2.578
      batch_1_min: 1.311
      cpu_1thread_batch_1: 1.842
      batch_4: 1.335
      batch_4_min: 2.035
      cpu_1thread_batch_4: 2.274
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
  sha256: 16d44e0842da9d4c96eab1132df3d05f9e08cbacb67e02989d9f3a0e9641659b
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
    nodes_before: 1164
    nodes_after: 631
  latency_ms:
    batch_1: 9.132
    batch_1_min: 5.216
    batch_4: 27.548
    batch_4_min: 18.967
    cpu_1thread_batch_1: 5.86
    cpu_1thread_batch_1_min: 5.549
    cpu_1thread_batch_4: 17.326
    cpu_1thread_batch_4_min: 16.909
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.69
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
  sha256: e2ebd9a2370b6656207849f908b4cff4d47854ce43cd372a4415dc2421b9ef65
  parity:
    vs: fp32
    inputs: generated
    samples: 8
    joints: 24
    mpjpe_vs_fp32_mm: 8.77575969696045
    median_mpjpe_vs_fp32_mm: 2.178770065307617
    pa_mpjpe_vs_fp32_mm: 1.5462570190429688
    root_flip_share_vs_fp32: 0.0
    max_abs_rotmat_vs_fp32: 0.3567018210887909
    max_abs_betas_vs_fp32: 0.012196928262710571
    max_abs_cam_vs_fp32: 0.01271522045135498
    max_abs_confidences_vs_fp32: 0.0037048757076263428
  accuracy:
    samples: 3266
    joints: 24
    mpjpe_vs_fp32_mm: 12.10146713256836
    median_mpjpe_vs_fp32_mm: 0.9286936521530151
    pa_mpjpe_vs_fp32_mm: 1.3389219045639038
    root_flip_share_vs_fp32: 0.015309246785058175
    max_abs_rotmat_vs_fp32: 1.9893581867218018
    max_abs_betas_vs_fp32: 0.021360725164413452
    max_abs_cam_vs_fp32: 0.027560770511627197
    max_abs_confidences_vs_fp32: 0.050956666469573975
    mpjpe_gt_fp32_mm: 306.1591796875
    pa_mpjpe_gt_fp32_mm: 119.09123229980469
    mpjpe_gt_int8_mm: 305.8309326171875
    pa_mpjpe_gt_int8_mm: 119.09375
    mpjpe_delta_mm: -0.3282470703125
    pa_mpjpe_delta_mm: 0.0025177001953125
    max_median_mpjpe_vs_fp32_mm: 10.0
    reference: ground_truth
    goal_basis: mpjpe_delta_mm
    goal_mpjpe_delta_mm: 2.0
    meets_goal: true
  simplified:
    tool: onnxslim
    version: 0.1.98
    nodes_before: 763
    nodes_after: 710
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
    batch_1: 5.422
    batch_1_min: 3.049
    batch_4: 15.806
    batch_4_min: 9.181
    cpu_1thread_batch_1: 2.963
    cpu_1thread_batch_1_min: 2.754
    cpu_1thread_batch_4: 7.665
    cpu_1thread_batch_4_min: 7.234
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.69
    speedup_vs_fp32:
      batch_1: 1.684
      batch_1_min: 1.711
      cpu_1thread_batch_1: 1.978
      batch_4: 1.743
      batch_4_min: 2.066
      cpu_1thread_batch_4: 2.26
    goal_speedup: 1.8
    meets_goal: false
    meets_goal_cpu_1thread: true
