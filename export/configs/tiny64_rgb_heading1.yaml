# Session 11: the tiny model on 64x48 crops (the heading probe's size, TRAINING.md "Session 10")
# with the BatchNorm CNN stem, RGB alone and no dropout: does the mesh loss teach the heading
# at the size where the probe's target was learnt? 4 x 3 tokens per modality (patch 16).
# This run adds the probe's target as a read-out of the head token (aux_heading, weight 1: at 0.1 it stayed at chance for 2 epochs).
# Samples: edgemesh world samples --out data/samples_64 --count 20000 --crop 64x48
# Train: edgemesh train export/configs/tiny64_rgb_heading1.yaml --out runs/tiny64_rgb_heading1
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
modalities: [rgb]
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, aux_heading: 1.0,
       scale: 1.0}  # as export/configs/tiny_rgb.yaml
