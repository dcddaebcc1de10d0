# NVIDIA Jetson AGX Orin (32/64 GB), as on the thesis' robots: TensorRT first, CUDA, then CPU.
# Fields left out take the defaults listed in runtime_configs/README.md.
name: jetson-agx-orin
description: Jetson AGX Orin, FP32 graphs run as FP16 on TensorRT, 15 FPS budget, detector every frame

inference:
  precision: fp32                  # the AGX has the headroom: FP32 graphs, TensorRT runs them in FP16
  execution_providers: [TensorrtExecutionProvider, CUDAExecutionProvider, CPUExecutionProvider]  # fastest first; CPU last resort
  intra_op_threads: 4
  inter_op_threads: 1
  tensorrt_fp16: true
  tensorrt_cache_dir: ~/.cache/edgemesh/trt

detector:
  kind: onnx
  learned:
    # Each peak's box is the heat-weighted mean of its 3x3 neighbourhood's boxes: +2-6 AP50 points on the
    # 800 held-out frames (edgemesh/models/detector/README.md). On since session 13, when the 64 x 48 mesh
    # model kept the demo's labels with it (they had flipped with session 5's model).
    box_vote_radius: 1
  fallbacks: [lidar_cluster, ir_warm]
  detect_every_n_frames: 1         # learned detector on every frame: newcomers found at once

budget:
  frame_budget_ms: 66.0            # 15 FPS, above the thesis' 5-10 FPS goal
  over_budget_policy: detect_less_often
  max_detect_every_n_frames: 8

inputs:
  timestamp_tolerance_ms: 40.0
  max_points: 600000
  max_people_per_frame: 6          # up to six casualties in view

tracker:
  max_age_s: 2.0
  max_age_frames: 60

alertness:
  # Algorithm 2's thresholds for the committed 64 x 48 mesh model (edgemesh/models/default), which damps
  # limb motion: the thesis's 15 deg scores -6 triage points on 37 rendered recordings (110 casualties),
  # 10 deg +12 (best 9 deg: +14; thresholds chosen on one half of the recordings and scored on the
  # other: +8 and +12 in all). `edgemesh triage-score REC... --calibrate` (export/checkpoints/default/
  # TRAINING.md, session 14; session 15's INT8 graphs and root flip guard: +14 at 10 deg, best +16 at 9 and 11).
  # Recalibrate for another mesh model.
  strong_deg: 10.0
  mild_low_deg: 6.667
  mild_high_deg: 10.0
