# Session 14 candidate: the committed box refiner (box_refiner_fine.yaml's run) trained 12 more epochs on
# 2,850 new full-resolution frames (seed 15), half of the proposals near misses.
#   edgemesh detector data --out data/refiner2_480x640 --frames 3000 --seed 15 --val-fraction 0.05 \
#       --test-fraction 0 --input-hw 480 640 --workers 2
#   edgemesh detector refiner-train export/configs/box_refiner_more.yaml --out runs/box_refiner_more
data_dir: data/refiner2_480x640
init_checkpoint: export/checkpoints/box_refiner/ckpt.pt
seed: 2
epochs: 12
batch_size: 128
lr: 3.0e-4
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
  crop_px: 64
  stem_channels: [24, 48]
  trunk_channels: [96, 128]
  hidden: 256
