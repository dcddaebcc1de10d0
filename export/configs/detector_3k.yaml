# The committed detector's recipe this session: detector_full.yaml on the 3,000-frame set, one thread
# beside other jobs, stopped at max_minutes (the full set and 2 free cores are detector_full.yaml).
# Data:  edgemesh detector data --out data/detector --frames 3000 --seed 0 --workers 2
# Train: edgemesh detector train export/configs/detector_3k.yaml --out runs/detector_3k
data_dir: data/detector
seed: 0
threads: 1
epochs: 12
batch_size: 16
lr: 3.0e-3
weight_decay: 1.0e-4
warmup_steps: 200
modality_dropout_p: 0.4
flip_prob: 0.5
rgb_gain_range: [0.6, 1.4]
max_minutes: 35.0  # hard stop (checkpoint written); resume with --resume
eval_every: 2
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
