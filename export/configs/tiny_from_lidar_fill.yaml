# The multimodal model started from the LiDAR-only baseline on filled crops (tiny_lidar_fill.yaml,
# 361 mm test MPJPE on LiDAR) instead of the IR one: the question is whether a model that has
# learned LiDAR first keeps using it beside RGB (the thesis's RGB+LiDAR finding). Otherwise the
# recipe of tiny_from_ir_fill.yaml (phase 1 head frozen, phase 2 everything, dropout 0.4, fill 7).
# Train after tiny_lidar_fill: edgemesh train export/configs/tiny_from_lidar_fill.yaml --out runs/tiny_from_lidar_fill
data_dir: data/samples_tiny
model: {size: tiny, stem: conv, patch_embed: shared, aux_joints: true}
seed: 0
threads: 1  # 1 thread: the detector trains beside it on the other core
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
normalisation: {lidar_fill_px: 7}
init_checkpoint: runs/tiny_lidar_fill/ckpt.pt
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, scale: 1.0}  # as export/configs/tiny.yaml
