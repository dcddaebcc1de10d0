# Session 23: tiny64_rgb_heading_bins.yaml at 128 x 96 crops (8 x 6 tokens a modality), the same recipe, epochs and seed: does
# the RGB-only model gain from four times the pixels? Samples: edgemesh world samples --out data/samples_128
# --count 20000 --crop 128x96 --seed 0 --workers 2 (the scenes of data/samples_64).
# Train after tiny128_rgb_heading1 (--stop-after 2, its ckpt copied to ckpt_e2.pt).
data_dir: data/samples_128
model: {size: tiny, crop_hw: [128, 96], stem: cnn, patch_embed: separate, aux_joints: true, aux_heading: true,
        root_bins: 48}
seed: 0
threads: 2
batch_size: 32
phase1_epochs: 0
phase2_epochs: 2
lr: 3.0e-4
lr_phase2: 3.0e-4
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4  # no effect with one modality
modalities: [rgb]
init_checkpoint: runs/tiny128_rgb_heading1/ckpt_e2.pt
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, aux_heading: 1.0, root_bin: 1.0,
       scale: 1.0}
