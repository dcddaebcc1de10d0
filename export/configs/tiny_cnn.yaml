# Session 10: the tiny model with the BatchNorm CNN stem (ModelConfig stem "cnn"), from scratch, every
# sensor with modality dropout, everything trained from the first step (no frozen-head phase: there is
# no pretrained head to keep). With the GroupNorm conv stem no part of the network learnt which way a
# body faces (TRAINING.md, "Session 10"); with this stem it does.
# Train: edgemesh train export/configs/tiny_cnn.yaml --out runs/tiny_cnn
data_dir: data/samples_tiny
model: {size: tiny, stem: cnn, patch_embed: separate, aux_joints: true}
seed: 0
threads: 2
batch_size: 32
phase1_epochs: 0
phase2_epochs: 2
max_train_samples: null
lr: 3.0e-4
lr_phase2: 3.0e-4  # 1e-3 was too high for the fusion blocks on the heading probe's target (session 10)
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
normalisation: {lidar_fill_px: 7}
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, scale: 1.0}  # as export/configs/tiny.yaml
