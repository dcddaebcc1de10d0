# Session 24: the control of detector_height.yaml, the same fine-tune on the same frames without the LiDAR
# height channel (frames: that file's data command).
# Train:   edgemesh detector train export/configs/detector_height_control.yaml --out runs/detector_height_control
data_dir: data/height_train
seed: 24
threads: 1  # the control runs beside it on the other core
epochs: 8  # 182 steps an epoch (2,910 frames)
batch_size: 16
lr: 1.0e-3
weight_decay: 1.0e-4
warmup_steps: 100
modality_dropout_p: 0.4
flip_prob: 0.5
rgb_gain_range: [0.6, 1.4]
size_loss_weight: 1.0
offset_loss_weight: 1.0
giou_loss_weight: 2.0
freeze_batchnorm: true
max_minutes: 60.0
eval_every: 4
init_checkpoint: export/checkpoints/detector/ckpt.pt
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
