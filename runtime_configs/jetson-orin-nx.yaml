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
