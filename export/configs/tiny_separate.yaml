# Separate patch embeddings per modality: ablation of tiny.yaml's shared default, otherwise the
# same. Starts from the RGB-only baseline (each separate conv = the baseline's adapter + shared
# conv composed, so both variants start from the same function); phase 1 trains patch embeddings,
# fusion blocks, MAA/MAF tokens and
# ScoreNet with the head frozen, phase 2 trains everything. Modality dropout p = 0.4.
# Train after tiny_rgb: edgemesh train export/configs/tiny_separate.yaml --out runs/tiny_separate
data_dir: data/samples_tiny
model: {size: tiny, stem: conv, patch_embed: separate, aux_joints: true}
seed: 0
threads: 1  # 1 thread per run: tiny and tiny_separate train side by side on the 2 cores
batch_size: 32
phase1_epochs: 1  # thesis 60 (head frozen); ~560 steps of 18k samples, ~1.4 s a step on one core
phase2_epochs: 1  # thesis 30 (everything)
max_train_samples: null  # the whole train split (18k): 1 + 1 epochs is what one session's CPU time allows
lr: 5.0e-4  # as the RGB baseline
lr_phase2: 3.0e-4
weight_decay: 1.0e-4
warmup_steps: 50  # per phase: each phase is ~560 steps
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
init_checkpoint: runs/tiny_rgb/ckpt.pt
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, scale: 1.0}  # as export/configs/tiny_rgb.yaml
