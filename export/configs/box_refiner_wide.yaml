# Session 30: the committed box refiner fine-tuned whole (deltas and quality read-out) on windows up to 2:1
# (max_window_aspect 2.0): a wide box of a lying person gets a window half as tall as its square one, so twice
# its rows reach the 64 x 64 crop (tall standing boxes likewise gain columns). Half the proposals are the
# learned detector's own boxes, as box_refiner_proposals.yaml; the quality read-out learns from every box the
# detector keeps, as box_refiner_quality.yaml.
#   edgemesh detector data --out data/refiner_480x640 --frames 3000 --seed 14 --val-fraction 0.05 --test-fraction 0 \
#       --input-hw 480 640 --workers 2
#   edgemesh detector data --out data/refiner_240x320 --frames 3000 --seed 14 --val-fraction 0.05 --test-fraction 0 --workers 2
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner_240x320 --full-res-data data/refiner_480x640 --split train
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner_240x320 --full-res-data data/refiner_480x640 --split val
#   edgemesh detector refiner-train export/configs/box_refiner_wide.yaml --out runs/box_refiner_wide
data_dir: data/refiner_480x640
init_checkpoint: export/checkpoints/box_refiner/ckpt.pt
seed: 30
epochs: 10
batch_size: 128
lr: 3.0e-4
warmup_steps: 20
threads: 2
modality_dropout_p: 0.4
context: 2.0
min_side_px: 32
max_window_aspect: 2.0
centre_sigma: 0.15
log_size_sigma: 0.3
fine_fraction: 0.5
fine_scale: 0.35
detector_fraction: 0.5
quality_loss_weight: 1.0
quality_boxes_per_epoch: 8000
model:
  crop_px: 64
  stem_channels: [24, 48]
  trunk_channels: [96, 128]
  hidden: 256
  quality_head: true
  quality_hidden: 256
