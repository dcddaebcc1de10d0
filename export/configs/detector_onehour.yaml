# Session 27: the committed detector's network trained from random weights in one command within an hour
# (issue 9's criterion), on frames whose RGB is rendered at the camera's 640x480 and put on the grid by the
# runtime's code, as the test split and the robot see it (the recipes before rendered training RGB straight at
# 320x240: sharper edges and twice the night noise per grid pixel). Session 7's GIoU loss; one cosine schedule.
# Data:  edgemesh detector data --out data/scratch_fullres --frames 9000 --seed 28 --val-fraction 0.03 --test-fraction 0 --workers 2 --full-res-splits train,val --baseline-splits none
# Train: edgemesh detector train export/configs/detector_onehour.yaml --out runs/detector_onehour
data_dir: data/scratch_fullres
seed: 28
threads: 2
epochs: 11  # 545 steps an epoch (8,730 frames): 5,995 steps, 51.4 min at 110-130 a minute on this EPYC (session 27)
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
