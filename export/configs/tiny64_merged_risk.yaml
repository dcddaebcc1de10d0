# Session 16: tiny64_merged_more.yaml (the default, 2 more epochs, every sensor, half the learning rate) with the
# root bin's expected joint distance (loss root_risk, model/root_readout.py) beside its cross-entropy.
# Train: edgemesh train export/configs/tiny64_merged_risk.yaml --out runs/tiny64_merged_risk
data_dir: data/samples_64
model: {size: tiny, crop_hw: [64, 48], stem: cnn, patch_embed: separate, aux_joints: true, aux_heading: true,
        root_bins: 48}
seed: 0
threads: 2
batch_size: 32
phase1_epochs: 0
phase2_epochs: 2
lr: 1.5e-4
lr_phase2: 1.5e-4
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
normalisation: {lidar_fill_px: 3}  # the default fills 7 px at 128x96: 3 covers about the same gap at half the size
init_checkpoint: export/checkpoints/default/ckpt.pt
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, aux_heading: 1.0, root_bin: 1.0,
       root_risk: 2.0,
       scale: 1.0}
