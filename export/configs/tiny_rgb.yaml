# RGB-only baseline (the HMR 2.0 stand-in): the tiny model trained on RGB alone, everything
# trainable from the start (no frozen phase: there is no pretrained head to protect).
# Train: edgemesh train export/configs/tiny_rgb.yaml --out runs/tiny_rgb
data_dir: data/samples_tiny  # `edgemesh world samples --out data/samples_tiny ...`; override with --data
model: {size: tiny}
seed: 0
threads: 2
batch_size: 32
phase1_epochs: 0
phase2_epochs: 6  # ~4.5 min per epoch of 18k samples at batch 32 on 2 idle cores (0.48 s per step)
lr: 2.0e-4  # 5e-4 oscillated on a 16-sample overfit, 2e-4 fell steadily
lr_phase2: 2.0e-4
weight_decay: 1.0e-4
warmup_steps: 200
modality_dropout_p: 0.4  # no effect with one modality: it is never dropped
modalities: [rgb]
# HMR 2.0's loss weights (its ratios). Per-sample sums averaged over the batch; scale 1.
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.001, body_pose: 0.001, betas: 0.0005,
       adversarial: 0.0005, scale: 1.0}
