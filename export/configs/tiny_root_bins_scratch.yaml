# Session-9 diagnostic: the mesh network from scratch with the root's bin as its only loss (RGB
# only, no modality dropout, 600 steps, 2 threads): does a fresh encoder learn the heading as fast
# as the CNN heading probe (python -m edgemesh_export.evaluate.heading_probe) does in as many steps?
# Train: edgemesh train export/configs/tiny_root_bins_scratch.yaml --out runs/tiny_root_bins_scratch
data_dir: data/samples_tiny
model: {size: tiny, stem: conv, patch_embed: shared, aux_joints: true, root_bins: 48}
seed: 0
threads: 2
batch_size: 32
phase1_epochs: 0
phase2_epochs: 1
max_train_samples: 19200
lr: 5.0e-4
lr_phase2: 1.0e-3
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.0
modalities: [rgb]
normalisation: {lidar_fill_px: 7}
loss: {keypoints_3d: 0.0, keypoints_2d: 0.0, global_orient: 0.0, body_pose: 0.0, betas: 0.0,
       adversarial: 0.0, aux_keypoints_3d: 0.0, aux_keypoints_2d: 0.0, root_bin: 1.0, scale: 1.0}
