# LiDAR-only baseline on the raw sparse depth crop (no fill): tiny_lidar_fill.yaml without its
# normalisation override, so the two runs tell what the fill does for a LiDAR-only model.
# Train: edgemesh train export/configs/tiny_lidar.yaml --out runs/tiny_lidar
data_dir: data/samples_tiny  # `edgemesh world samples --out data/samples_tiny ...`; override with --data
model: {size: tiny, stem: conv, aux_joints: true}  # conv stem: see ModelConfig.stem and TRAINING.md
seed: 0
threads: 1  # 1 thread per run: two runs share the 2 cores (OpenMP spin-waits make 2 threads slower)
batch_size: 32
phase1_epochs: 0
phase2_epochs: 3  # ~560 steps per epoch of 18k samples, ~1.2 s per step on one core
lr: 5.0e-4  # 2e-4 left a 400-step run at the mean-body plateau (see TRAINING.md)
lr_phase2: 5.0e-4
weight_decay: 1.0e-4
warmup_steps: 200
modality_dropout_p: 0.4  # no effect with one modality: it is never dropped
modalities: [lidar]
# Per-sample sums averaged over the batch; scale 1.
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, scale: 1.0}  # HMR 2.0's x10 on rotations, betas (TRAINING.md)
