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
  root_centres:
  - - - 0.004467
      - -0.9023438
      - 0.4306641
    - - -0.9873047
      - 0.0639648
      - 0.1442871
    - - -0.1577148
      - -0.4260254
      - -0.8911133
  - - - -0.9833984
      - -0.1815186
      - 0.0010796
    - - -0.0276031
      - 0.1436768
      - -0.9892578
    - - 0.1794434
      - -0.9726562
      - -0.1462402
  - - - 0.3688965
      - 0.9291992
      - 0.0002687
    - - -0.1533203
      - 0.0605774
      - 0.9863281
    - - 0.9165039
      - -0.3640137
      - 0.164917
  - - - -0.9702148
      - 0.0005784
      - -0.2414551
    - - 0.0352173
      - -0.9887695
      - -0.1439209
    - - -0.2388916
      - -0.1481934
      - 0.9594727
  - - - -0.9931641
      - -0.0004108
      - 0.1160278
    - - -0.018692
      - -0.9863281
      - -0.1634521
    - - 0.114502
      - -0.1645508
      - 0.9794922
  - - - -0.2709961
      - -0.9624023
      - -0.0007544
    - - 0.1539307
      - -0.0440979
      - 0.9873047
    - - -0.9501953
      - 0.267334
      - 0.1600342
  - - - -0.21875
      - 0.9755859
      - -0.0015097
    - - 0.1523438
      - 0.0326233
      - -0.987793
    - - -0.9638672
      - -0.2163086
      - -0.1557617
  - - - 0.8110352
      - -0.0048447
      - 0.5849609
    - - -0.0898438
      - -0.9892578
      - 0.116394
    - - 0.578125
      - -0.1469727
      - -0.8027344
  - - - 0.878418
      - 0.0032463
      - -0.4782715
    - - 0.0773926
      - -0.987793
      - 0.135376
    - - -0.4719238
      - -0.1558838
      - -0.8676758
  - - - -0.5874023
      - -0.809082
      - -0.0010147
    - - -0.1334229
      - 0.0981445
      - -0.9863281
    - - 0.7978516
      - -0.5795898
      - -0.1656494
  - - - 0.002142
      - -0.025116
      - -0.9995117
    - - -0.9926758
      - -0.1213379
      - 0.0009217
    - - -0.1212769
      - 0.9921875
      - -0.0251923
  - - - -0.1397705
      - 0.0071945
      - -0.9902344
    - - 0.1525879
      - -0.987793
      - -0.028717
    - - -0.9785156
      - -0.1550293
      - 0.1369629
  - - - 0.4626465
      - 0.8867188
      - -0.0031776
    - - 0.1345215
      - -0.0737305
      - -0.9882812
    - - -0.8764648
      - 0.4567871
      - -0.1533203
  - - - 0.0023212
      - 0.9067383
      - 0.4213867
    - - 0.9873047
      - -0.0687256
      - 0.1424561
    - - 0.1580811
      - 0.4157715
      - -0.8955078
  - - - 0.0027618
      - 0.9892578
      - -0.1448975
    - - -0.9892578
      - -0.0182953
      - -0.1436768
    - - -0.1448975
      - 0.1437988
      - 0.9790039
  - - - -0.0027943
      - -0.5039062
      - -0.8637695
    - - 0.9892578
      - 0.1256104
      - -0.0764771
    - - 0.1470947
      - -0.8544922
      - 0.4980469
  - - - 0.5297852
      - -0.8481445
      - 0.0007682
    - - 0.1248779
      - 0.0789185
      - 0.9892578
    - - -0.8388672
      - -0.5239258
      - 0.1477051
  - - - 0.0033302
      - -0.9755859
      - -0.2191162
    - - -0.9892578
      - -0.0350952
      - 0.1412354
    - - -0.1455078
      - 0.2163086
      - -0.965332
  - - - -0.0001752
      - -0.364502
      - 0.9311523
    - - -0.9882812
      - 0.1430664
      - 0.0558167
    - - -0.1535645
      - -0.9204102
      - -0.3601074
  - - - -0.3654785
      - -0.0028019
      - 0.9306641
    - - -0.1459961
      - -0.9873047
      - -0.0603333
    - - 0.9194336
      - -0.157959
      - 0.3605957
  - - - 0.9941406
      - -0.0006433
      - -0.1083984
    - - 0.01651
      - -0.9873047
      - 0.1572266
    - - -0.1071777
      - -0.1580811
      - -0.9814453
  - - - 0.578125
      - -0.0038681
      - 0.815918
    - - -0.1246338
      - -0.9887695
      - 0.0836182
    - - 0.8066406
      - -0.1500244
      - -0.5717773
  - - - 0.9658203
      - -0.2590332
      - -0.0007286
    - - -0.0410767
      - -0.1503906
      - -0.987793
    - - 0.2558594
      - 0.9541016
      - -0.1558838
  - - - 0.0324097
      - -0.9995117
      - -0.0042458
    - - -0.1520996
      - -0.0007324
      - -0.9882812
    - - 0.987793
      - 0.0326538
      - -0.1520996
  - - - 0.262207
      - -0.0001457
      - -0.9648438
    - - 0.1495361
      - -0.987793
      - 0.0407715
    - - -0.953125
      - -0.1550293
      - -0.2590332
  - - - -0.8842773
      - -0.467041
      - 0.0017071
    - - 0.072937
      - -0.1343994
      - 0.9882812
    - - -0.4614258
      - 0.8740234
      - 0.1529541
  - - - 0.0086441
      - 0.6264648
      - -0.7792969
    - - 0.9892578
      - 0.1094971
      - 0.098938
    - - 0.1473389
      - -0.7719727
      - -0.6186523
  - - - -0.3742676
      - 0.9272461
      - 0.0030441
    - - -0.1450195
      - -0.0617676
      - 0.9873047
    - - 0.9160156
      - 0.3691406
      - 0.1575928
  - - - 0.0064583
      - -0.6669922
      - -0.7451172
    - - -0.984375
      - -0.1348877
      - 0.1122437
    - - -0.175415
      - 0.7329102
      - -0.6577148
  - - - 0.5844727
      - -0.8115234
      - -0.0003309
    - - -0.1312256
      - -0.0941772
      - -0.9868164
    - - 0.8007812
      - 0.5771484
      - -0.161499
  - - - -0.6674805
      - 0.0010471
      - 0.7446289
    - - -0.1141357
      - -0.9882812
      - -0.1008911
    - - 0.7358398
      - -0.1523438
      - 0.659668
  - - - -0.8056641
      - 0.0048256
      - -0.5927734
    - - 0.093811
      - -0.9863281
      - -0.135498
    - - -0.5849609
      - -0.1647949
      - 0.7939453
  - - - 0.00214
      - 0.3017578
      - 0.9536133
    - - -0.9868164
      - 0.1547852
      - -0.0467529
    - - -0.1616211
      - -0.940918
      - 0.2980957
  - - - 0.0125351
      - -0.9970703
      - 0.078125
    - - 0.9887695
      - 0.0007501
      - -0.1490479
    - - 0.1485596
      - 0.0791016
      - 0.9858398
  - - - -0.0046272
      - 0.831543
      - 0.5556641
    - - -0.987793
      - 0.0822144
      - -0.1312256
    - - -0.1547852
      - -0.5493164
      - 0.8208008
  - - - 0.9125977
      - 0.4089355
      - -0.0035973
    - - 0.0665894
      - -0.1572266
      - -0.9853516
    - - -0.4035645
      - 0.8989258
      - -0.1706543
  - - - -0.0027885
      - -0.239502
      - 0.9707031
    - - 0.987793
      - -0.1530762
      - -0.0349121
    - - 0.1569824
      - 0.9589844
      - 0.2370605
  - - - 0.2878418
      - -0.0073242
      - 0.9575195
    - - -0.145874
      - -0.9887695
      - 0.0362854
    - - 0.9462891
      - -0.1501465
      - -0.2856445
  - - - -0.8798828
      - -0.0036888
      - 0.4748535
    - - -0.0718994
      - -0.9873047
      - -0.1409912
    - - 0.4692383
      - -0.1582031
      - 0.8686523
  - - - -0.9350586
      - 0.3540039
      - 0.0008888
    - - -0.052948
      - -0.142334
      - 0.9882812
    - - 0.3500977
      - 0.9243164
      - 0.1518555
  - - - 0.965332
      - -0.0016756
      - 0.2602539
    - - -0.040741
      - -0.9887695
      - 0.1447754
    - - 0.2570801
      - -0.1503906
      - -0.9545898
  - - - 0.0068359
      - 0.6450195
      - -0.7641602
    - - -0.9887695
      - -0.1086426
      - -0.1005859
    - - -0.1479492
      - 0.7563477
      - 0.637207
  - - - -0.8300781
      - 0.5576172
      - 0.0001607
    - - 0.09021
      - 0.1345215
      - -0.9868164
    - - -0.550293
      - -0.8188477
      - -0.1619873
  - - - 0.8950195
      - 0.4465332
      - 0.0009766
    - - -0.0697632
      - 0.1376953
      - 0.987793
    - - 0.440918
      - -0.8842773
      - 0.1544189
  - - - -0.5068359
      - 0.0012808
      - -0.8618164
    - - 0.1340332
      - -0.987793
      - -0.0803223
    - - -0.8515625
      - -0.15625
      - 0.5004883
  - - - 0.9633789
      - -0.2675781
      - 0.0004585
    - - 0.0422974
      - 0.1539307
      - 0.9873047
    - - -0.2641602
      - -0.9511719
      - 0.159668
  - - - 0.6235352
      - 0.002697
      - -0.7817383
    - - 0.1252441
      - -0.9873047
      - 0.0964355
    - - -0.7719727
      - -0.157959
      - -0.6157227
  - - - -0.0371399
      - -0.0039368
      - 0.9995117
    - - -0.1525879
      - -0.9882812
      - -0.0095673
    - - 0.987793
      - -0.152832
      - 0.0361023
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
  - root_logits
  - root_residual
  sha256: 76d87376aa6a4bb830150b3df3952f3276f15e06a0fed9d25a1aa02e10e0bd56
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 3.5762786865234375e-07
    max_abs_betas: 3.2782554626464844e-07
    max_abs_cam: 1.9371509552001953e-07
    max_abs_confidences: 1.1920928955078125e-07
    max_abs_root_logits: 3.337860107421875e-06
    max_abs_root_residual: 1.1920928955078125e-07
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
    batch_1: 2.093
    batch_1_min: 1.547
    batch_4: 5.331
    batch_4_min: 4.804
    cpu_1thread_batch_1: 3.058
    cpu_1thread_batch_1_min: 2.508
    cpu_1thread_batch_4: 6.527
    cpu_1thread_batch_4_min: 6.254
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.52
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
  - root_logits
  - root_residual
  sha256: f398929b6824d4d04ac7c6c54b9955877b129945d960e23f800437ea0049185d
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
    max_abs_root_logits_vs_fp32: 0.14716178178787231
    max_abs_root_residual_vs_fp32: 0.0007145381532609463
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
    max_abs_root_logits_vs_fp32: 0.6969012022018433
    max_abs_root_residual_vs_fp32: 0.003523347433656454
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
    batch_1: 1.211
    batch_1_min: 1.09
    batch_4: 2.913
    batch_4_min: 2.537
    cpu_1thread_batch_1: 1.869
    cpu_1thread_batch_1_min: 1.352
    cpu_1thread_batch_4: 3.244
    cpu_1thread_batch_4_min: 2.938
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.52
    speedup_vs_fp32:
      batch_1: 1.728
      batch_1_min: 1.419
      cpu_1thread_batch_1: 1.636
      batch_4: 1.83
      batch_4_min: 1.894
      cpu_1thread_batch_4: 2.012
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
  - root_logits
  - root_residual
  sha256: 54d60e71f142e863a2699656505f89e0187bd06cc3453d514f81a42479e02840
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.1175870895385742e-06
    max_abs_betas: 2.086162567138672e-07
    max_abs_cam: 1.1920928955078125e-07
    max_abs_confidences: 8.195638656616211e-08
    max_abs_root_logits: 2.384185791015625e-06
    max_abs_root_residual: 1.1920928955078125e-07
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
    batch_1: 2.32
    batch_1_min: 1.682
    batch_4: 5.231
    batch_4_min: 4.663
    cpu_1thread_batch_1: 2.373
    cpu_1thread_batch_1_min: 2.287
    cpu_1thread_batch_4: 6.628
    cpu_1thread_batch_4_min: 6.431
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.67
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
  - root_logits
  - root_residual
  sha256: 2e40144445d6970dbed54aecc654859f5fa94ab4a5425e25670513fbee632f2b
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
    max_abs_root_logits_vs_fp32: 0.1548067331314087
    max_abs_root_residual_vs_fp32: 0.0009148269891738892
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
    max_abs_root_logits_vs_fp32: 0.4557908773422241
    max_abs_root_residual_vs_fp32: 0.0033034253865480423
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
    batch_1: 1.306
    batch_1_min: 1.142
    batch_4: 2.901
    batch_4_min: 2.738
    cpu_1thread_batch_1: 1.288
    cpu_1thread_batch_1_min: 1.179
    cpu_1thread_batch_4: 3.344
    cpu_1thread_batch_4_min: 3.123
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.67
    speedup_vs_fp32:
      batch_1: 1.776
      batch_1_min: 1.473
      cpu_1thread_batch_1: 1.842
      batch_4: 1.803
      batch_4_min: 1.703
      cpu_1thread_batch_4: 1.982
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
  - root_logits
  - root_residual
  sha256: 0f2c841958c6546eab0cf272eb25532f6a2b1f18f65432d06a2097fde11ddff8
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 7.972121238708496e-07
    max_abs_betas: 2.086162567138672e-07
    max_abs_cam: 1.3783574104309082e-07
    max_abs_confidences: 5.960464477539063e-08
    max_abs_root_logits: 3.814697265625e-06
    max_abs_root_residual: 1.1920928955078125e-07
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
    batch_1: 6.249
    batch_1_min: 1.991
    batch_4: 8.45
    batch_4_min: 4.671
    cpu_1thread_batch_1: 2.485
    cpu_1thread_batch_1_min: 2.334
    cpu_1thread_batch_4: 6.587
    cpu_1thread_batch_4_min: 6.439
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.88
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
  - root_logits
  - root_residual
  sha256: 36eef20913d015f43a60dde6f8afec48c2fdf5b2f2d0727031a6712687a0c634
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
    max_abs_root_logits_vs_fp32: 0.3598446846008301
    max_abs_root_residual_vs_fp32: 0.0015872674994170666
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
    max_abs_root_logits_vs_fp32: 1.0198365449905396
    max_abs_root_residual_vs_fp32: 0.007900205440819263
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
    batch_1: 1.53
    batch_1_min: 1.275
    batch_4: 7.32
    batch_4_min: 2.717
    cpu_1thread_batch_1: 1.393
    cpu_1thread_batch_1_min: 1.192
    cpu_1thread_batch_4: 3.216
    cpu_1thread_batch_4_min: 2.954
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 0.88
    speedup_vs_fp32:
      batch_1: 4.084
      batch_1_min: 1.562
      cpu_1thread_batch_1: 1.784
      batch_4: 1.154
      batch_4_min: 1.719
      cpu_1thread_batch_4: 2.048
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
  - root_logits
  - root_residual
  sha256: 7202b8a25085d549738e5ef9367916c9070f390549ca7fbd961eaacb531ea79a
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 1.1324882507324219e-06
    max_abs_betas: 2.086162567138672e-07
    max_abs_cam: 1.341104507446289e-07
    max_abs_confidences: 6.705522537231445e-08
    max_abs_root_logits: 2.6226043701171875e-06
    max_abs_root_residual: 1.1920928955078125e-07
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
    batch_1: 5.791
    batch_1_min: 2.994
    batch_4: 11.673
    batch_4_min: 8.182
    cpu_1thread_batch_1: 3.788
    cpu_1thread_batch_1_min: 3.646
    cpu_1thread_batch_4: 11.091
    cpu_1thread_batch_4_min: 10.723
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.05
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
  - root_logits
  - root_residual
  sha256: e35a94af77f22d6b27ddd59b61f29a4a558152af405136eeb2a1af311eacaac5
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
    max_abs_root_logits_vs_fp32: 0.11065149307250977
    max_abs_root_residual_vs_fp32: 0.0007863640785217285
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
    max_abs_root_logits_vs_fp32: 0.5525690317153931
    max_abs_root_residual_vs_fp32: 0.0029781966004520655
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
    batch_1: 2.642
    batch_1_min: 2.276
    batch_4: 5.112
    batch_4_min: 4.294
    cpu_1thread_batch_1: 1.902
    cpu_1thread_batch_1_min: 1.749
    cpu_1thread_batch_4: 5.152
    cpu_1thread_batch_4_min: 4.913
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.05
    speedup_vs_fp32:
      batch_1: 2.192
      batch_1_min: 1.315
      cpu_1thread_batch_1: 1.992
      batch_4: 2.283
      batch_4_min: 1.905
      cpu_1thread_batch_4: 2.153
    goal_speedup: 1.8
    meets_goal: true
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
  - root_logits
  - root_residual
  sha256: 4b9eae30bc5145c96edb7781205ac70024d205fef27c96543abb1b77961cfc9a
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 6.183981895446777e-07
    max_abs_betas: 2.682209014892578e-07
    max_abs_cam: 1.7136335372924805e-07
    max_abs_confidences: 1.1920928955078125e-07
    max_abs_root_logits: 3.337860107421875e-06
    max_abs_root_residual: 1.1920928955078125e-07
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
    batch_1: 6.687
    batch_1_min: 2.465
    batch_4: 11.587
    batch_4_min: 7.431
    cpu_1thread_batch_1: 3.421
    cpu_1thread_batch_1_min: 3.35
    cpu_1thread_batch_4: 10.204
    cpu_1thread_batch_4_min: 10.01
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.13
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
  - root_logits
  - root_residual
  sha256: 7214673a92291de3cacf8748894c9725a268b3afa2dee75abe21b8f6ab3be9ac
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
    max_abs_root_logits_vs_fp32: 0.346436470746994
    max_abs_root_residual_vs_fp32: 0.0014842781238257885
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
    max_abs_root_logits_vs_fp32: 1.0123882293701172
    max_abs_root_residual_vs_fp32: 0.0072885965928435326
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
    batch_1: 1.959
    batch_1_min: 1.514
    batch_4: 6.216
    batch_4_min: 3.337
    cpu_1thread_batch_1: 1.702
    cpu_1thread_batch_1_min: 1.647
    cpu_1thread_batch_4: 4.735
    cpu_1thread_batch_4_min: 4.581
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.13
    speedup_vs_fp32:
      batch_1: 3.413
      batch_1_min: 1.628
      cpu_1thread_batch_1: 2.01
      batch_4: 1.864
      batch_4_min: 2.227
      cpu_1thread_batch_4: 2.155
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
  - root_logits
  - root_residual
  sha256: 31e1d09709277fbadf402133ed6b9e4498ffee37659596a2e4ba8bd5e775d163
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 4.917383193969727e-07
    max_abs_betas: 1.7881393432617188e-07
    max_abs_cam: 1.601874828338623e-07
    max_abs_confidences: 6.705522537231445e-08
    max_abs_root_logits: 2.6226043701171875e-06
    max_abs_root_residual: 2.384185791015625e-07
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
    batch_1: 7.123
    batch_1_min: 3.057
    batch_4: 12.227
    batch_4_min: 8.628
    cpu_1thread_batch_1: 3.792
    cpu_1thread_batch_1_min: 3.543
    cpu_1thread_batch_4: 10.805
    cpu_1thread_batch_4_min: 10.493
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.26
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
  - root_logits
  - root_residual
  sha256: b00d88af8cdf5c71541b06c45597bbfe177b5ee9f72b4b2b612cf7f0a510d990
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
    max_abs_root_logits_vs_fp32: 0.26759088039398193
    max_abs_root_residual_vs_fp32: 0.0012373924255371094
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
    max_abs_root_logits_vs_fp32: 0.766664981842041
    max_abs_root_residual_vs_fp32: 0.005378229543566704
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
    batch_1: 2.463
    batch_1_min: 2.013
    batch_4: 8.666
    batch_4_min: 4.358
    cpu_1thread_batch_1: 1.964
    cpu_1thread_batch_1_min: 1.772
    cpu_1thread_batch_4: 4.956
    cpu_1thread_batch_4_min: 4.697
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.26
    speedup_vs_fp32:
      batch_1: 2.892
      batch_1_min: 1.519
      cpu_1thread_batch_1: 1.931
      batch_4: 1.411
      batch_4_min: 1.98
      cpu_1thread_batch_4: 2.18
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
  - root_logits
  - root_residual
  sha256: 29bfaf70b2cad685f50d2287863fea4a867ad43d74148592ae50d7aab90cb6aa
  parity:
    vs: torch
    inputs: generated+heldout
    max_abs_rotmat: 6.556510925292969e-07
    max_abs_betas: 4.470348358154297e-07
    max_abs_cam: 1.4901161193847656e-07
    max_abs_confidences: 1.1920928955078125e-07
    max_abs_root_logits: 3.337860107421875e-06
    max_abs_root_residual: 1.1920928955078125e-07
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
    batch_1: 7.451
    batch_1_min: 4.155
    batch_4: 17.524
    batch_4_min: 12.897
    cpu_1thread_batch_1: 4.863
    cpu_1thread_batch_1_min: 4.615
    cpu_1thread_batch_4: 14.641
    cpu_1thread_batch_4_min: 14.327
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.34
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
  - root_logits
  - root_residual
  sha256: ebc872c0aafde58bffe16ee73ed99a29e7003c9b15e4df52da9c0aaf68cc7cad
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
    max_abs_root_logits_vs_fp32: 0.2939763069152832
    max_abs_root_residual_vs_fp32: 0.001162547618150711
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
    max_abs_root_logits_vs_fp32: 0.7350993156433105
    max_abs_root_residual_vs_fp32: 0.005761380307376385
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
    batch_1: 2.733
    batch_1_min: 2.395
    batch_4: 11.643
    batch_4_min: 4.873
    cpu_1thread_batch_1: 2.447
    cpu_1thread_batch_1_min: 2.212
    cpu_1thread_batch_4: 6.465
    cpu_1thread_batch_4_min: 6.194
    threads: 2
    cpu: AMD EPYC
    cpu_count: 2
    load_average_1min: 1.34
    speedup_vs_fp32:
      batch_1: 2.726
      batch_1_min: 1.735
      cpu_1thread_batch_1: 1.987
      batch_4: 1.505
      batch_4_min: 2.647
      cpu_1thread_batch_4: 2.265
    goal_speedup: 1.8
    meets_goal: false
    meets_goal_cpu_1thread: true
