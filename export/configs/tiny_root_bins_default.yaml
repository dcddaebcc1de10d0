# Experiment (session 9): the root as a class over 48 rotation bins plus a residual (heading was never learnt).
# The committed default plus 2 phase-2 epochs with root bins only (its own loss weights); runs beside
# tiny_root_bins_local.yaml, 1 thread each.
# Train: edgemesh train export/configs/tiny_root_bins_default.yaml --out runs/tiny_root_bins_default
data_dir: data/samples_tiny
model: {size: tiny, stem: conv, patch_embed: shared, aux_joints: true, root_bins: 48}
seed: 0
threads: 1
batch_size: 32
phase1_epochs: 0
phase2_epochs: 2
max_train_samples: null
lr: 5.0e-4
lr_phase2: 3.0e-4
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
normalisation: {lidar_fill_px: 7}
init_checkpoint: export/checkpoints/conv128/ckpt.pt  # the default until session 13
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, root_bin: 0.1,
       scale: 1.0}
