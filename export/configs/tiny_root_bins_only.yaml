# Session-9 diagnostic: can the mesh network's own encoder learn the heading when the root's bin is
# its only loss? RGB only, no modality dropout, 300 steps from tiny_root_bins_default (its centres
# come along), 2 threads. Compare its bin cross-entropy with the 3.26 of the runs with every loss.
# Train: edgemesh train export/configs/tiny_root_bins_only.yaml --out runs/tiny_root_bins_only
data_dir: data/samples_tiny
model: {size: tiny, stem: conv, patch_embed: shared, aux_joints: true, root_bins: 48}
seed: 0
threads: 2
batch_size: 32
phase1_epochs: 0
phase2_epochs: 1
max_train_samples: 9600
lr: 5.0e-4
lr_phase2: 3.0e-4
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.0
modalities: [rgb]
normalisation: {lidar_fill_px: 7}
init_checkpoint: runs/tiny_root_bins_default/ckpt.pt
loss: {keypoints_3d: 0.0, keypoints_2d: 0.0, global_orient: 0.0, body_pose: 0.0, betas: 0.0,
       adversarial: 0.0, aux_keypoints_3d: 0.0, aux_keypoints_2d: 0.0, root_bin: 1.0, scale: 1.0}
