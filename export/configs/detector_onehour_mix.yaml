# Session 29: session 27's one-hour recipe (the committed network from random weights, one cosine schedule,
# GIoU loss) on every frame rendered for the detector so far, 20,370 train frames instead of 8,730, and
# channels-last training (11 % fewer seconds a step). Session 27's run saw its 8,730 frames 11 times and
# lost partly hidden lying people by day that the chain of four (about 25,000 frames in all) keeps.
# Data (three folders; the first is session 27's, rendered at 640x480 as the robot sees it, the other two at
# the grid's 320x240 as the recipes before; each folder's meta.yaml holds its command):
#   edgemesh detector data --out data/scratch_fullres --frames 9000 --seed 28 --val-fraction 0.03 --test-fraction 0 --workers 2 --full-res-splits train,val --baseline-splits none
#   edgemesh detector data --out data/round3_train --frames 6000 --seed 27 --val-fraction 0.03 --test-fraction 0 --workers 2 --baseline-splits none
#   edgemesh detector data --out data/height_train2 --frames 6000 --seed 26 --val-fraction 0.03 --test-fraction 0 --workers 2 --lidar-height --baseline-splits none
# Train: edgemesh detector train export/configs/detector_onehour_mix.yaml --out runs/detector_onehour_mix
data_dir: data/scratch_fullres
extra_data_dirs: [data/round3_train, data/height_train2]
seed: 29
threads: 2
channels_last: true
epochs: 6  # 1,273 steps an epoch (20,370 frames): 7,638 steps
batch_size: 16
lr: 3.0e-3
weight_decay: 1.0e-4
warmup_steps: 200
modality_dropout_p: 0.4
flip_prob: 0.5
rgb_gain_range: [0.6, 1.4]
size_loss_weight: 1.0
offset_loss_weight: 1.0
giou_loss_weight: 2.0
max_minutes: 59.5  # hard stop (checkpoint written); resume with --resume
eval_every: 6
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
