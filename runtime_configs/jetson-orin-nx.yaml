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
  # The box refiner looks again at each kept box in a crop at the camera's full resolution (two passes):
  # +3-17 AP50 points on the 800 held-out frames (edgemesh/models/box_refiner/README.md); on since
  # session 16, when with the thresholds below it raised the triage score (+17 against +14).
  box_refiner: true
  learned:
    # Each peak's box is the heat-weighted mean of its 3x3 neighbourhood's boxes: +2-6 AP50 points on the
    # 800 held-out frames (edgemesh/models/detector/README.md). On since session 13, when the 64 x 48 mesh
    # model kept the demo's labels with it (they had flipped with session 5's model).
    box_vote_radius: 1
    # The refiner's quality read-out (its refined box's expected IoU with a person) mixed into each refined box's
    # score, sqrt(detector score x quality): on the 800 held-out frames +1-7 AP50 points in every subset
    # (RGB+LiDAR at night: standing 0.845 -> 0.868, lying 0.598 -> 0.644). Only peaks the detector alone keeps
    # (>= 0.35) are rescored, and the mixed score must reach 0.40: on the refiner's 150 val frames the same recall
    # with a fifth fewer false alarms (every sensor 24 against 30), the triage score on 37 recordings unchanged
    # (+17). Rescoring fainter peaks (rescore_min_score 0.2) finds more people but let a debris pile on the demo
    # through as a casualty (edgemesh/models/box_refiner/README.md, session 18).
    refiner_score_weight: 0.5
    rescore_min_score: 0.35
    score_threshold: 0.40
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

mesh:
  # A lying body's root turned onto the direction over the ground of its LiDAR returns, head at the end that
  # holds more of the graph's root-bin posterior weighed by each bin's fit to it (stages/lidar_root.py,
  # lidar_root_decision: end). On 45 rendered recordings (`edgemesh mesh-score REC...`, 48 lying casualties,
  # detector boxes) the lying people-frames' MPJPE fell from 474 to 313 mm (median; mean 484 -> 369), their
  # direction over the ground from 49.9 to 9.8 deg off, and 20 % are still read head-to-feet (25 % before);
  # upright and sitting bodies unchanged, triage unchanged. export/checkpoints/default/TRAINING.md, session 17.
  lidar_root: true

alertness:
  # Algorithm 2's thresholds for the committed 64 x 48 mesh model (edgemesh/models/default), which damps
  # limb motion, with the box refiner on (detector.box_refiner). On 37 rendered recordings (110 casualties,
  # `edgemesh triage-score REC... --calibrate`, export/checkpoints/default/TRAINING.md session 16): 8 deg
  # +17 triage points (46 right, 29 wrong), against +14 for the profiles before (no refiner, 10 deg), and
  # at least as many in each half and in the odd and even recordings (+10 / +7, +16 / +1 against +8 / +6,
  # +15 / -1). 7 deg scores +21 here, but there the demo's still casualty reads abnormal with the true
  # boxes handed in (tests/test_demo_triage.py): 7 deg is within the mesh model's own noise on a still
  # body, and reading an unresponsive casualty as moving is the costlier mistake. Recalibrate for another
  # mesh model or detector.
  strong_deg: 8.0
  mild_low_deg: 5.333
  mild_high_deg: 8.0
