# Session 25, third round of fine-tuning on fresh frames (round 1: detector_height_control.yaml, round 2:
# detector_height_control_more.yaml): from round 2's checkpoint, 8 epochs on 6,000 new frames, same recipe.
# Data:    edgemesh detector data --out data/round3_train --frames 6000 --seed 27 --val-fraction 0.03 --test-fraction 0 --workers 2 --baseline-splits none
# Train:   edgemesh detector train export/configs/detector_round3.yaml --out runs/detector_round3
data_dir: data/round3_train
seed: 24
threads: 1  # evaluation runs beside it on the other core
epochs: 8  # 364 steps an epoch (5,820 frames), about 28 min on one core
batch_size: 16
lr: 5.0e-4  # as round 2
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
init_checkpoint: runs/detector_height_control_more/ckpt.pt  # round 2 (detector_height_control_more.yaml)
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
