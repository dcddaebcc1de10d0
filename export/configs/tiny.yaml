# The default multimodal model (thesis 4.3): starts from the RGB-only baseline, which stands in
# for pretrained HMR 2.0; phase 1 trains patch embeddings, fusion blocks, MAA/MAF tokens and
# ScoreNet with the head frozen, phase 2 trains everything. Modality dropout p = 0.4.
# Train after tiny_rgb: edgemesh train export/configs/tiny.yaml --out runs/tiny
data_dir: data/samples_tiny
model: {size: tiny, patch_embed: shared}
seed: 0
threads: 2
batch_size: 32
phase1_epochs: 4  # thesis 60 (head frozen); ~4.5 min per epoch of 18k samples on 2 idle cores
phase2_epochs: 2  # thesis 30 (everything)
lr: 2.0e-4  # 5e-4 oscillated on a 16-sample overfit, 2e-4 fell steadily
lr_phase2: 1.0e-4
weight_decay: 1.0e-4
warmup_steps: 200
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
init_checkpoint: runs/tiny_rgb/ckpt.pt
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.001, body_pose: 0.001, betas: 0.0005,
       adversarial: 0.0005, scale: 1.0}
