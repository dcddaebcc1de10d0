# The default multimodal model, continued: four more phase-2 epochs (everything trains) from the
# 1 + 1-epoch run of export/configs/tiny.yaml, which left validation error still falling.
# Session 4: stopped after 2 of its 4 epochs (val MPJPE 348.0, then 351.1 mm: no gain); the default
# now starts from the IR baseline instead (tiny_from_ir.yaml, export/checkpoints/default/TRAINING.md).
# Train after tiny: edgemesh train export/configs/tiny_continue.yaml --out runs/tiny_continue
data_dir: data/samples_tiny
model: {size: tiny, stem: conv, patch_embed: shared, aux_joints: true}
seed: 1  # a different data order from the run it continues
threads: 1  # 1 thread: the detector trains beside it on the other core
batch_size: 32
phase1_epochs: 0
phase2_epochs: 4  # ~560 steps per epoch of 18k samples, ~1.5-1.8 s a step on one core
max_train_samples: null
lr: 3.0e-4
lr_phase2: 3.0e-4  # tiny.yaml's phase-2 rate
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
init_checkpoint: runs/tiny/ckpt.pt
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, scale: 1.0}  # as export/configs/tiny.yaml
