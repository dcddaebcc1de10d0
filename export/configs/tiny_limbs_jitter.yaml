# Experiment (session 8): crops framed like the detector's boxes. tiny_limbs_local plus one phase-2 epoch
# with online crop jitter (train/crop_jitter.py) on top of the world's 0.08 / 0.05, so that the
# crops vary as much as the learned detector's boxes do (demo walker: log width sd 0.16, shift sd 0.09).
# Train: edgemesh train export/configs/tiny_limbs_jitter.yaml --out runs/tiny_limbs_jitter
data_dir: data/samples_tiny
model: {size: tiny, stem: conv, patch_embed: shared, aux_joints: true}
seed: 0
threads: 2
batch_size: 32
phase1_epochs: 0
phase2_epochs: 1
max_train_samples: null
lr: 5.0e-4
lr_phase2: 2.0e-4
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4
crop_jitter_scale: 0.15
crop_jitter_shift: 0.08
modalities: [rgb, lidar, ir]
normalisation: {lidar_fill_px: 7}
init_checkpoint: runs/tiny_limbs_local/ckpt.pt
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, local_keypoints_3d: 0.1,
       scale: 1.0}
