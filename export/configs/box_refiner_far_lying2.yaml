# Session 32, second round: box_refiner_far_lying.yaml's refiner fine-tuned again, on the first folder (the default
# mix) and 4,850 more frames aimed the same way (seed 3202): people 8-25 m away, 70 % night, lying drawn 2.5x.
#   (data/refiner_* with its proposals: box_refiner_wide.yaml's commands)
#   MIX="--distance-range 8 25 --night-prob 0.7 --posture-weight lying_supine=0.30 --posture-weight lying_prone=0.275 \
#       --posture-weight lying_side=0.275"
#   edgemesh detector data --out data/refiner4_480x640 --frames 5000 --seed 3202 --val-fraction 0.03 --test-fraction 0 \
#       --input-hw 480 640 --workers 2 $MIX
#   edgemesh detector data --out data/refiner4_240x320 --frames 5000 --seed 3202 --val-fraction 0.03 --test-fraction 0 \
#       --workers 2 $MIX
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner4_240x320 --full-res-data data/refiner4_480x640 --split train
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner4_240x320 --full-res-data data/refiner4_480x640 --split val
#   edgemesh detector refiner-train export/configs/box_refiner_far_lying2.yaml --out runs/box_refiner_far_lying2
data_dir: data/refiner_480x640
extra_data_dirs: [data/refiner4_480x640]
init_checkpoint: export/checkpoints/box_refiner_far_lying/ckpt.pt
seed: 321
epochs: 6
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
