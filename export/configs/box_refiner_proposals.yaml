# Session 16: the committed box refiner fine-tuned with half its proposals the learned detector's own
# boxes (edgemesh_export.detector.refiner_proposals), the rest as box_refiner_fine.yaml draws them.
#   edgemesh detector data --out data/refiner_240x320 --frames 3000 --seed 14 --val-fraction 0.05 --test-fraction 0 --workers 1
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner_240x320 --full-res-data data/refiner_480x640 --split train
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner_240x320 --full-res-data data/refiner_480x640 --split val
#   edgemesh detector refiner-train export/configs/box_refiner_proposals.yaml --out runs/box_refiner_proposals
data_dir: data/refiner_480x640
init_checkpoint: export/checkpoints/box_refiner/ckpt.pt
seed: 2
epochs: 10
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
detector_fraction: 0.5
model:
  crop_px: 64
  stem_channels: [24, 48]
  trunk_channels: [96, 128]
  hidden: 256
