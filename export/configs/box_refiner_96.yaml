# Session 15: the box refiner at 96 x 96 crops instead of 64 (same windows, 2.25x the pixels: a far lying
# person's short side gets 12 px instead of 8), one run with box_refiner_fine.yaml's near-miss mix.
#   edgemesh detector refiner-train export/configs/box_refiner_96.yaml --out runs/box_refiner_96
data_dir: data/refiner_480x640
seed: 0
epochs: 16
batch_size: 128
lr: 1.0e-3
warmup_steps: 20
threads: 2
modality_dropout_p: 0.4
context: 2.0
min_side_px: 32
centre_sigma: 0.15
log_size_sigma: 0.3
fine_fraction: 0.5
fine_scale: 0.35
model:
  crop_px: 96
  stem_channels: [24, 48]
  trunk_channels: [96, 128]
  hidden: 256
