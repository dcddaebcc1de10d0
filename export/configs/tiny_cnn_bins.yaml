# Session 10: tiny_cnn (the BatchNorm CNN stem) plus the root as 48 bins (session 9's ModelConfig.root_bins)
# with the bin's cross-entropy at weight 1: a direct target for the heading, which the regressed root
# had not picked up after tiny_cnn's 2 epochs from scratch (TRAINING.md, "Session 10").
# Train after tiny_cnn: edgemesh train export/configs/tiny_cnn_bins.yaml --out runs/tiny_cnn_bins
data_dir: data/samples_tiny
model: {size: tiny, stem: cnn, patch_embed: separate, aux_joints: true, root_bins: 48}
seed: 0
threads: 2
batch_size: 32
phase1_epochs: 0
phase2_epochs: 1
max_train_samples: null
lr: 3.0e-4
lr_phase2: 3.0e-4
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
normalisation: {lidar_fill_px: 7}
init_checkpoint: runs/tiny_cnn/ckpt.pt
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, root_bin: 1.0, scale: 1.0}
