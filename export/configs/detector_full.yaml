# The full recipe: the same network trained about an hour on 2 free CPU cores (or minutes on a GPU box).
# Data:  edgemesh detector data --out data/detector_full --frames 8000 --seed 0
# Train: edgemesh detector train export/configs/detector_full.yaml --out runs/detector_full
data_dir: data/detector_full
seed: 0
threads: 2
epochs: 12
batch_size: 16
lr: 3.0e-3
weight_decay: 1.0e-4
warmup_steps: 200
modality_dropout_p: 0.4
flip_prob: 0.5
rgb_gain_range: [0.6, 1.4]
max_minutes: 60.0
eval_every: 2
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
