# The box refiner (edgemesh.detect.box_refine): trained on full-resolution frames,
#   edgemesh detector data --out data/refiner_480x640 --frames 3000 --seed 14 --val-fraction 0.05 \
#       --test-fraction 0 --input-hw 480 640 --workers 1
#   edgemesh detector refiner-train export/configs/box_refiner.yaml --out runs/box_refiner
data_dir: data/refiner_480x640
seed: 0
epochs: 12
batch_size: 128
lr: 1.0e-3
threads: 2
modality_dropout_p: 0.4
context: 2.0          # window side over the proposal's longer side
min_side_px: 32
centre_sigma: 0.15    # proposal centre jitter, fraction of the true box's width / height
log_size_sigma: 0.3   # proposal log width / height jitter
model:
  crop_px: 64
  stem_channels: [24, 48]
  trunk_channels: [96, 128]
  hidden: 256
