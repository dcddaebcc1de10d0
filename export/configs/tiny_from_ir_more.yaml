# tiny_from_ir.yaml's model trained two more phase-2 epochs (the session-4 continuation).
# Train after tiny_from_ir: edgemesh train export/configs/tiny_from_ir_more.yaml --out runs/tiny_from_ir_more
data_dir: data/samples_tiny
model: {size: tiny, stem: conv, patch_embed: shared, aux_joints: true}
seed: 1  # another data order than the run it continues
threads: 2  # alone on the machine
batch_size: 32
phase1_epochs: 0
phase2_epochs: 2  # two more epochs of everything: the val curve fell 3 mm an epoch
max_train_samples: null
lr: 2.0e-4
lr_phase2: 2.0e-4  # a lower peak than tiny_from_ir.yaml's phase 2 (3e-4): it starts trained
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
init_checkpoint: runs/tiny_from_ir/ckpt.pt
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, scale: 1.0}  # as export/configs/tiny.yaml
