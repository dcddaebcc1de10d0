# The committed detector's recipe: detector_full.yaml's network on the 3,000-frame set, 24 epochs
# on 2 idle cores (~25 min); detector_full.yaml is the 8,000-frame, longer recipe.
# Data:  edgemesh detector data --out data/detector --frames 3000 --seed 0 --workers 2
# Train: edgemesh detector train export/configs/detector_3k.yaml --out runs/detector_3k
data_dir: data/detector
seed: 0
threads: 2
epochs: 24
batch_size: 16
lr: 3.0e-3
weight_decay: 1.0e-4
warmup_steps: 200
modality_dropout_p: 0.4
flip_prob: 0.5
rgb_gain_range: [0.6, 1.4]
max_minutes: 28.0  # hard stop (checkpoint written); resume with --resume
eval_every: 2
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
