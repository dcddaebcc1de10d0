# The committed box refiner: box_refiner.yaml's run (12 epochs of wide jitter) fine-tuned for 20 more
# epochs with half its proposals near misses (both jitter sigmas x 0.35).
#   edgemesh detector refiner-train export/configs/box_refiner.yaml --out runs/box_refiner
#   edgemesh detector refiner-train export/configs/box_refiner_fine.yaml --out runs/box_refiner_fine
data_dir: data/refiner_480x640
init_checkpoint: runs/box_refiner/ckpt.pt
seed: 1
epochs: 20
batch_size: 128
lr: 5.0e-4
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
