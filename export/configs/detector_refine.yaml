# Session 12: detector_giou.yaml's fine-tune (same frames, seed, epochs and GIoU term) with one
# residual 3x3 block added on the stride-4 features before the head (refine_blocks: 1). The block's
# last conv starts at zero, so the run starts from the committed detector's outputs; the only
# difference from runs/detector_giou is that block. Lying people's boxes miss mostly in height
# (edgemesh/models/detector/README.md), which the head's depthwise 3x3 alone cannot mix.
# Data:  edgemesh detector data --out data/detector_s3 --frames 3000 --seed 3 --workers 2 --val-fraction 0.03 --test-fraction 0
# Train: edgemesh detector train export/configs/detector_refine.yaml --out runs/detector_refine
data_dir: data/detector_s3
seed: 3
threads: 2
epochs: 10  # 181 steps an epoch (2,910 frames)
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
max_minutes: 75.0
eval_every: 2
init_checkpoint: export/checkpoints/detector/ckpt.pt
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32, refine_blocks: 1}
