# The committed learned person detector (issue 9): ~15-20 minutes on 2 shared CPU cores.
# Data:  edgemesh detector data --out data/detector --frames 3000 --seed 0
# Train: nice -n 10 edgemesh detector train export/configs/detector_default.yaml --out runs/detector_default
data_dir: data/detector
seed: 0
threads: 2
epochs: 2  # ~330 steps: what 19 minutes of a niced process got on the shared 2 cores (about 3.5 s a step)
batch_size: 16
lr: 3.0e-3
weight_decay: 1.0e-4
warmup_steps: 60
modality_dropout_p: 0.4  # as the mesh model (export/configs/tiny.yaml)
flip_prob: 0.5
rgb_gain_range: [0.6, 1.4]
max_minutes: 19.0  # hard stop (checkpoint written); resume with --resume
eval_every: 1
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
