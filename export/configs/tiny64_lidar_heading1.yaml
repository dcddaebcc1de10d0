# Session 13: a LiDAR start for the 64x48 recipe (session 11's next step 2: session 5's 128x96 default
# learnt every sensor from a LiDAR start), step 1 of 3: tiny64_rgb_heading1.yaml on LiDAR, filled crops.
# Train: edgemesh train export/configs/tiny64_lidar_heading1.yaml --stop-after 2 --out runs/tiny64_lidar_heading1
#        cp runs/tiny64_lidar_heading1/ckpt.pt runs/tiny64_lidar_heading1/ckpt_e2.pt
data_dir: data/samples_64
model: {size: tiny, crop_hw: [64, 48], stem: cnn, patch_embed: separate, aux_joints: true, aux_heading: true}
seed: 0
threads: 2
batch_size: 32
phase1_epochs: 0
phase2_epochs: 4
lr: 3.0e-4
lr_phase2: 3.0e-4  # the fusion blocks need 3e-4, not 1e-3 (heading probe, session 10)
weight_decay: 1.0e-4
warmup_steps: 100
modality_dropout_p: 0.4  # no effect with one modality
modalities: [lidar]
normalisation: {lidar_fill_px: 3}  # as tiny64.yaml
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, aux_heading: 1.0,
       scale: 1.0}  # as export/configs/tiny_rgb.yaml
