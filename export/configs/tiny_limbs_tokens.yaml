# Experiment (session 8): do token-level 2D joint targets teach the default model its limbs?
# As tiny_limbs_local.yaml plus the token read-out: each fused token predicts which joints its patch
# holds (`aux_token_joints`, KL divergence over the 48 patches). Runs beside tiny_limbs_local.yaml.
# Train: edgemesh train export/configs/tiny_limbs_tokens.yaml --out runs/tiny_limbs_tokens
data_dir: data/samples_tiny
model: {size: tiny, stem: conv, patch_embed: shared, aux_joints: true, aux_token_joints: true}
seed: 0
threads: 1
batch_size: 32
phase1_epochs: 0
phase2_epochs: 3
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
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, local_keypoints_3d: 0.1, aux_token_joints: 0.01,
       scale: 1.0}
