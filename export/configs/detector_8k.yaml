# The committed detector's recipe since session 4: the 3,000-frame model (detector_3k.yaml)
# fine-tuned on 8,000 frames, on one core beside a mesh-model run (~65 min).
# Data:  edgemesh detector data --out data/detector_full --frames 8000 --seed 0 --workers 1
# Train: edgemesh detector train export/configs/detector_8k.yaml --out runs/detector_8k   (after detector_3k)
data_dir: data/detector_full
seed: 1  # another data order than the run it starts from
threads: 1
epochs: 9  # 435 steps an epoch (6,960 frames)
batch_size: 16
lr: 1.5e-3  # half detector_3k's peak: it starts trained
weight_decay: 1.0e-4
warmup_steps: 100
modality_dropout_p: 0.4
flip_prob: 0.5
rgb_gain_range: [0.6, 1.4]
max_minutes: 80.0  # hard stop (checkpoint written); resume with --resume
eval_every: 3
init_checkpoint: runs/detector_3k/ckpt.pt
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
