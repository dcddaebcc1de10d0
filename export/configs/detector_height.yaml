# Session 24: does a third LiDAR channel, each return's height above the local ground, help the detector find
# people lying at night? The committed detector (its recovered checkpoint, batch norms frozen) grows the channel
# with zero input weights (so it starts with the committed outputs) and is fine-tuned on 3,000 new frames that
# store the heights, with session 7's GIoU recipe; the control (detector_height_control.yaml) is the same run
# without the channel, on the same frames, so that the channel is told from the fine-tuning.
# Data:    edgemesh detector data --out data/height_train --frames 3000 --seed 25 --val-fraction 0.03 --test-fraction 0 --workers 2 --lidar-height --baseline-splits none
# Test:    edgemesh detector data --out data/height_test --frames 800 --val-fraction 0 --test-fraction 1.0 --workers 2 --lidar-height --baseline-splits none
# Train:   edgemesh detector train export/configs/detector_height.yaml --out runs/detector_height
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
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32, lidar_height: true}
