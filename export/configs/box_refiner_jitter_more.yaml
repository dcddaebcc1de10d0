# Session 16 control: box_refiner_proposals.yaml without the detector's boxes (detector_fraction 0):
# the same 10 more epochs of box_refiner_fine.yaml's jittered proposals.
#   edgemesh detector refiner-train export/configs/box_refiner_jitter_more.yaml --out runs/box_refiner_jitter_more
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
detector_fraction: 0.0
model:
  crop_px: 64
  stem_channels: [24, 48]
  trunk_channels: [96, 128]
  hidden: 256
