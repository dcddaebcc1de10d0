format: edgemesh-manifest/1
crop: {}
normalisation: {}
body_model: {}
opset: 17
source_checkpoint: {}
weights: null
box_rescorer:
  feature_names:
  - score
  - quality
  - mixed
  - log_w
  - log_h
  - log_aspect
  - cx
  - cy
  - bottom
  - log_returns
  - return_fraction
  - log_depth
  - depth_spread
  - log_metric_h
  - log_metric_w
  - ground
  - move
  - frame_lum
  - box_lum
  operating_threshold: 0.4152103662490845
  rescore_min_score: 0.2
  outputs:
    probability: (N,) probability that each box is on a person at IoU >= 0.5
model:
  command: edgemesh detector rescorer-train --data data/rstrain_240x320 data/rstrain2_240x320
    --full-res-data data/rstrain_480x640 data/rstrain2_480x640 --split val --rescore-min-score
    0.2 --out edgemesh/models/box_rescorer --reuse-candidates
  seed: 0
  config:
    hidden: 64
    epochs: 40
    batch: 512
    lr: 0.003
    weight_decay: 0.0001
    val_fraction: 0.2
    seed: 0
    threshold_rule: false_alarms
  data:
    grid:
    - data/rstrain_240x320
    - data/rstrain2_240x320
    full_res:
    - data/rstrain_480x640
    - data/rstrain2_480x640
    split: val
    profile: cpu-2core
    subsets:
    - rgb+lidar
    detector: /work/main/edgemesh/models/detector
    refiner: /work/main/edgemesh/models/box_refiner
    zoom: /work/main/edgemesh/models/detector_zoom
  metrics:
    train_candidates: 27360
    train_hits: 11320
    val_candidates: 6670
    val_hits: 2757
    val_auc: 0.992151706211478
    val_auc_pipeline_score: 0.9885438093551058
    val_best_f1: 0.9503753891228712
    val_best_f1_threshold: 0.7341874241828918
    operating_threshold: 0.4152103662490845
    rescore_min_score: 0.2
    val_hits_kept: 2656
    val_false_alarms_kept: 191
    val_hits_kept_by_pipeline: 2549
    val_false_alarms_kept_by_pipeline: 191
created_by:
  tool: edgemesh detector rescorer-train
  command: edgemesh detector rescorer-train --data data/rstrain_240x320 data/rstrain2_240x320
    --full-res-data data/rstrain_480x640 data/rstrain2_480x640 --split val --rescore-min-score
    0.2 --out edgemesh/models/box_rescorer --reuse-candidates
  torch: 2.13.0+cpu
  onnx: 1.24.0
  onnxruntime: 1.32.0
  onnxslim: 0.1.98
graphs:
- name: box_rescorer-rgb+lidar-fp32
  task: box_rescorer
  subset: rgb+lidar
  precision: fp32
  file: box_rescorer_rgb_lidar_fp32.onnx
  inputs:
  - name: features
    shape:
    - n
    - 19
    dtype: float32
  outputs:
  - probability
  sha256: 662aa4e2383fdb2d2a78d8b6422bfd273b077cd8dd0edc330a68251db0b038e5
  parity:
    max_abs_probability: 1.7881393432617188e-07
    rows: 256
