# Session 13: a LiDAR start for the 64x48 recipe, step 2 of 3: the root as 48 bins on top of step 1.
# Train after tiny64_lidar_heading1: edgemesh train export/configs/tiny64_lidar_heading_bins.yaml --out runs/tiny64_lidar_heading_bins
data_dir: data/samples_64
model: {size: tiny, crop_hw: [64, 48], stem: cnn, patch_embed: separate, aux_joints: true, aux_heading: true,
        root_bins: 48}
seed: 0
threads: 2
batch_size: 32
phase1_epochs: 0
phase2_epochs: 2
lr: 3.0e-4
lr_phase2: 3.0e-4
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4  # no effect with one modality
modalities: [lidar]
normalisation: {lidar_fill_px: 3}  # as tiny64.yaml
init_checkpoint: runs/tiny64_lidar_heading1/ckpt_e2.pt
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, aux_heading: 1.0, root_bin: 1.0,
       scale: 1.0}
