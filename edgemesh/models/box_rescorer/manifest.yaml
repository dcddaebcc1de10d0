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
  operating_threshold: 0.46867042779922485
  outputs:
    probability: (N,) probability that each box is on a person at IoU >= 0.5
model:
  command: edgemesh detector rescorer-train --data data/rstrain_240x320 --full-res-data
    data/rstrain_480x640 --split val --out edgemesh/models/box_rescorer
  seed: 0
  config:
    hidden: 64
    epochs: 40
    batch: 512
    lr: 0.003
    weight_decay: 0.0001
    val_fraction: 0.2
    seed: 0
  data:
    grid: data/rstrain_240x320
    full_res: data/rstrain_480x640
    split: val
    profile: cpu-2core
    subsets:
    - rgb+lidar
    detector: /work/main/edgemesh/models/detector
    refiner: /work/main/edgemesh/models/box_refiner
    zoom: /work/main/edgemesh/models/detector_zoom
  metrics:
    train_candidates: 13531
    train_hits: 5691
    val_candidates: 3310
    val_hits: 1369
    val_auc: 0.9916567220965901
    val_auc_pipeline_score: 0.9882375587501114
    val_best_f1: 0.953073845034558
    operating_threshold: 0.46867042779922485
created_by:
  tool: edgemesh detector rescorer-train
  command: edgemesh detector rescorer-train --data data/rstrain_240x320 --full-res-data
    data/rstrain_480x640 --split val --out edgemesh/models/box_rescorer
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
  sha256: d2f7fdbb3b17d1fdcddbc26c7d9a75cc3e2c22c41bfe087e844231da584637ee
  parity:
    max_abs_probability: 1.1920928955078125e-07
    rows: 256
