# Experiment (not the default): three further phase-2 epochs of the committed default
# (tiny_from_lidar_fill_more) at a lower peak rate, to see whether its val curve keeps falling.
# Train: edgemesh train export/configs/tiny_from_lidar_fill_more2.yaml --out runs/tiny_from_lidar_fill_more2
data_dir: data/samples_tiny
model: {size: tiny, stem: conv, patch_embed: shared, aux_joints: true}
seed: 0
threads: 2  # alone on the machine
batch_size: 32
phase1_epochs: 0
phase2_epochs: 3  # ~0.8 s a step on two threads
max_train_samples: null
lr: 5.0e-4  # as the baselines
lr_phase2: 2.0e-4
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
normalisation: {lidar_fill_px: 7}
init_checkpoint: runs/tiny_from_lidar_fill_more/ckpt.pt
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, scale: 1.0}  # as export/configs/tiny.yaml
