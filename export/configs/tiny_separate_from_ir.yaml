# Separate patch embeddings per modality: ablation of tiny_from_ir.yaml's shared default, otherwise
# the same (each separate conv starts as the IR baseline's adapter + shared conv composed, so both
# variants start from the same function).
# Train after tiny_ir: edgemesh train export/configs/tiny_separate_from_ir.yaml --out runs/tiny_separate_from_ir
data_dir: data/samples_tiny
model: {size: tiny, stem: conv, patch_embed: separate, aux_joints: true}
seed: 0
threads: 1  # 1 thread: it trains beside tiny_from_ir or the exports on the other core
batch_size: 32
phase1_epochs: 1  # ~560 steps of 18k samples, ~1.3-1.5 s a step on one core
phase2_epochs: 2
max_train_samples: null
lr: 5.0e-4  # as the baselines
lr_phase2: 3.0e-4  # as tiny.yaml
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
init_checkpoint: runs/tiny_ir/ckpt.pt
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, scale: 1.0}  # as export/configs/tiny.yaml
