# Session 24, second round of detector_height.yaml: from its checkpoint, 8 epochs more on 6,000 new frames
# (height and control side by side, one core each), to see whether the channel's gain holds with more training.
# Data:    edgemesh detector data --out data/height_train2 --frames 6000 --seed 26 --val-fraction 0.03 --test-fraction 0 --workers 2 --lidar-height --baseline-splits none
# Train:   edgemesh detector train export/configs/detector_height_more.yaml --out runs/detector_height_more
data_dir: data/height_train2
seed: 24
threads: 1  # the control runs beside it on the other core
epochs: 8  # 364 steps an epoch (5,820 frames), about 28 min on one core
batch_size: 16
lr: 5.0e-4  # half the first round's: a second round
weight_decay: 1.0e-4
warmup_steps: 100
modality_dropout_p: 0.4
flip_prob: 0.5
rgb_gain_range: [0.6, 1.4]
size_loss_weight: 1.0
offset_loss_weight: 1.0
giou_loss_weight: 2.0
freeze_batchnorm: true
max_minutes: 40.0
eval_every: 4
init_checkpoint: runs/detector_height/ckpt.pt  # this config's first round (detector_height.yaml)
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32, lidar_height: true}
