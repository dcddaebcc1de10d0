# Two x86 cores (AVX-512 VNNI), no accelerator: the project's reference machine.
# Fields left out take the defaults listed in runtime_configs/README.md.
name: cpu-2core
description: 2-core x86 CPU, INT8 graphs where the CPU has VNNI (else FP32), learned detector every 2nd frame with tracking between

inference:
  precision: auto                  # int8 on VNNI / AMX / ARM-dotprod cores (~2x FP32, a little less accurate), fp32 on AVX2 alone
  execution_providers: [CPUExecutionProvider]  # nothing else exists here
  # The mesh graphs on one core: at 12-48 tokens a node is too small to split, and while a frame's mesh runs
  # the next frame is detected on the other core (overlap_frames). On this 2-core EPYC (session 18, the demo
  # loop overlapped, chunks interleaved in one process) one thread against two: 75.9 / 51.4 FPS against
  # 71.2 / 49.6 (1 / 4 people, fallback detection, fast machine state), 44.1 / 33.5 against 44.0 / 32.0 (slow
  # state); with the learned detector 50.0 / 42.0 against 49.7 / 39.0 and 45.7 / 28.1 against 47.8 / 27.2:
  # throughput level within 5 %, the mesh stage's median 4-26 % lower in all eight. The INT8 graphs alone run as
  # fast or faster on one thread, FP32 at batch 4 slower (perf/README.md). The detector keeps both cores.
  intra_op_threads: 1
  inter_op_threads: 1              # the graphs are sequential; more threads only contend
  # edgemesh run: a frame's mesh, decode and alertness on a second thread while the next frame is
  # detected and cropped (Pipeline.stream). Same results; on this 2-core Xeon 1.3-1.5x the frames a
  # second for one person, 1.2x for four (perf/test_perf_frame_overlap.py, same run).
  overlap_frames: true

detector:
  # The learned detector leads: on 800 held-out frames it scores AP50 0.81 with every sensor against
  # LiDAR clustering's 0.39, and beats it in every posture (edgemesh/models/detector/metrics.md).
  kind: onnx                       # the committed learned detector, on the sensors present
  # The box refiner looks again at each kept box in a crop at the camera's full resolution (two passes):
  # +3-17 AP50 points on the 800 held-out frames (edgemesh/models/box_refiner/README.md); on since
  # session 16, when with the thresholds below it raised the triage score (+17 against +14). Since session 30
  # its windows are up to 2:1 (RGB+LiDAR at night, standing 0.889 -> 0.911, lying 0.715 -> 0.760); since
  # session 31 it has trained on 2.6x the frames (0.923, lying 0.774; triage plain run +16 against +11).
  # Since session 32 also on frames aimed at far and lying people (lying 0.791 on the 800 test frames, 0.746 on 600 fresh ones).
  box_refiner: true
  # The box rescorer (session 34, edgemesh/models/box_rescorer/README.md) scores each refined RGB+LiDAR box by a
  # small MLP on its detector score, quality, size, place, LiDAR returns and brightness, refines peaks down to
  # 0.2 there and keeps those scoring >= 0.415 (its manifest's floor and threshold: the false alarms of the
  # settings below, 4 % more people, on its held-out frames). RGB+LiDAR at night, lying AP50 / recall 0.813 / 0.725
  # -> 0.835 / 0.810 on the 800 test frames, 0.758 / 0.711 -> 0.794 / 0.782 and 0.762 / 0.689 -> 0.794 / 0.772 on
  # 600 and 1,400 fresh ones (pooled AP50 0.778 -> 0.807; standing 0.913 -> 0.918). RGB+LiDAR triage finds 6 more
  # casualties a run but scores +5 / +7 -> +2 / -4 (plain, jitter seed 1): the labels of the added ones read wrong.
  # Other subsets (every sensor: triage +17 unchanged) keep the refiner's mixed score below.
  box_rescorer: true
  # The box rescorer (session 34, edgemesh/models/box_rescorer/README.md) scores each refined RGB+LiDAR box by a
  # small MLP on its detector score, quality, size, place, LiDAR returns and brightness, refines peaks down to
  # 0.2 there and keeps those scoring >= 0.415 (its manifest's floor and threshold: the false alarms of the
  # settings below, 4 % more people, on its held-out frames). RGB+LiDAR at night, lying AP50 / recall 0.813 / 0.725
  # -> 0.835 / 0.810 on the 800 test frames, 0.758 / 0.711 -> 0.794 / 0.782 and 0.762 / 0.689 -> 0.794 / 0.772 on
  # 600 and 1,400 fresh ones (pooled AP50 0.778 -> 0.807; standing 0.913 -> 0.918). RGB+LiDAR triage finds 6 more
  # casualties a run but scores +5 / +7 -> +2 / -4 (plain, jitter seed 1): the labels of the added ones read wrong.
  # Other subsets (every sensor: triage +17 unchanged) keep the refiner's mixed score below.
  box_rescorer: true
  # The zoom detector looks again at the horizon band, where far people are a few pixels tall, in windows cut at
  # the camera's full resolution, and its peaks join the main graph's (edgemesh/models/detector_zoom/): with the
  # session-32 refiner RGB+LiDAR lying at night 0.791 -> 0.813 on the 800 held-out frames, 0.746 -> 0.758 and
  # 0.749 -> 0.762 on 600 and 1,400 fresh ones (standing 0.921 / 0.903 / 0.913, level or up), triage on 43
  # recordings +17 / +21 / +9 against +15 / +5 / +14 (plain, box jitter seeds 1 and 2). On since session 33; it
  # costs one wider detector pass, 12-19 ms a detection frame here (perf/test_perf_detector_zoom.py,
  # budget.stages.detect_zoom_ms).
  zoom: {enabled: true}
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
    # through as a casualty (edgemesh/models/box_refiner/README.md, session 18); session 32's floor 0.25 (lying
    # +1-2 points) gave 7 more phantoms over 43 triage recordings for one fewer miss.
    refiner_score_weight: 0.5
    rescore_min_score: 0.35
    score_threshold: 0.40
  fallbacks: [lidar_cluster, ir_warm]  # when the learned detector cannot run or fails
  fallbacks_between_primary: false # IR-warm proposals between detector frames started phantom tracks on the demo
  detect_every_n_frames: 2         # learned detector every 2nd frame (~9 ms), tracking in between
  learned_precision: fp32          # its small conv graphs: FP32 8.7 ms vs INT8 9.7 ms a stage here (median, 2 threads)
  learned_intra_op_threads: 2      # the detector and box refiner on both cores (the mesh graphs on one)

budget:
  frame_budget_ms: 100.0           # 10 FPS for up to four people (issue 6); one person fits ~33 ms
  over_budget_policy: detect_less_often  # keeps every modality; the tracker covers the longer gaps
  max_detect_every_n_frames: 12    # at most 1.2 s between learned detections at 10 FPS
  stages:
    # The learned detector's stage (resize, normalise, FP32 graph, decode) measures 5.8-6.1 ms at 2
    # threads idle (perf/README.md), within issue 9's 8 ms. The budget keeps 10 ms: CI measured the
    # old stage (INT8, arithmetic normalisation; 9 ms here) at 16 ms, so CI's machine can be ~1.8x slower.
    detect_onnx_ms: 10.0
    # The budgets were set on a 2-core Sapphire Rapids Xeon (perf/README.md). Machines of this kind
    # differ: a 2-core 2.0 GHz Skylake-class Xeon (no VNNI) ran the stage benchmarks 2.1-6.9x slower
    # (median 3.2x) and perf/machine_speed.py's workload in 28-34 ms. This reference is an estimate,
    # not a measurement on the reference machine (none was at hand): 29 ms over the lower-quartile
    # slowdown, 2.6x. perf/ scales its time limits by (calibration here / this), never below 1x.
    # Re-measure with `python perf/machine_speed.py` on the machine that sets the budgets.
    machine_calibration_ms: 11.0

inputs:
  timestamp_tolerance_ms: 50.0     # half a 10 Hz LiDAR sweep
  max_points: 600000               # two 128-beam sweeps' worth
  max_people_per_frame: 4          # the mesh stage's cost grows per person

tracker:
  max_age_s: 2.0                   # bridges occlusions and sensor dropouts of up to 2 s
  max_age_frames: 60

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
