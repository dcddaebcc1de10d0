# NVIDIA Jetson Orin NX (16 GB): TensorRT first, CUDA, then CPU.
# Fields left out take the defaults listed in runtime_configs/README.md.
name: jetson-orin-nx
description: Jetson Orin NX, INT8 graphs on TensorRT, 10 FPS budget (thesis goal 5-10 FPS), sheds IR first

inference:
  precision: int8                  # the NX's GPU is small: INT8 doubles throughput over FP16
  execution_providers: [TensorrtExecutionProvider, CUDAExecutionProvider, CPUExecutionProvider]  # fastest first; CPU last resort
  intra_op_threads: 4              # CPU work left to ONNX Runtime; the other cores serve the robot stack
  inter_op_threads: 1
  tensorrt_fp16: true              # layers left in float run in FP16
  tensorrt_cache_dir: ~/.cache/edgemesh/trt  # engines build once (minutes), then load in seconds

detector:
  kind: onnx
  learned:
    # Each peak's box is the heat-weighted mean of its 3x3 neighbourhood's boxes: +2-6 AP50 points on the
    # 800 held-out frames (edgemesh/models/detector/README.md). On since session 13, when the 64 x 48 mesh
    # model kept the demo's labels with it (they had flipped with session 5's model).
    box_vote_radius: 1
  fallbacks: [lidar_cluster, ir_warm]
  detect_every_n_frames: 2         # learned detector every other frame, LiDAR clusters and tracking between

budget:
  frame_budget_ms: 100.0           # 10 FPS, the top of the thesis' 5-10 FPS deployment goal
  over_budget_policy: drop_modality  # on an overloaded NX give up IR, then LiDAR, before frames
  drop_order: [ir, lidar]

inputs:
  timestamp_tolerance_ms: 50.0     # half a 10 Hz LiDAR sweep (LiDAR on the body, camera on the arm)
  max_points: 600000
  max_people_per_frame: 4

tracker:
  max_age_s: 2.0
  max_age_frames: 40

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
