# Session 32: the committed refiner (box_refiner_wide_more.yaml, which has learnt data/refiner2_480x640's frames)
# fine-tuned on its first 2,850 frames plus 4,850 frames aimed at where it still fails: people 8-25 m away, 70 % night
# scenes, lying postures drawn 2.5x as often (about 56 % of the people lying against 34 %), each folder with the
# committed detector's boxes on its scenes. All three folders at once would not fit: the refiner holds its frames
# in memory, 1.8 MB each at 480 x 640, and 12,550 of them are this machine's 23 GB.
# Validation stays on data/refiner_480x640's 150 val frames, so the figures compare with the committed run's.
#   (data/refiner_* and data/refiner2_* with their proposals: box_refiner_wide.yaml's and box_refiner_wide_more.yaml's)
#   MIX="--distance-range 8 25 --night-prob 0.7 --posture-weight lying_supine=0.30 --posture-weight lying_prone=0.275 \
#       --posture-weight lying_side=0.275"
#   edgemesh detector data --out data/refiner3_480x640 --frames 5000 --seed 3201 --val-fraction 0.03 --test-fraction 0 \
#       --input-hw 480 640 --workers 2 $MIX
#   edgemesh detector data --out data/refiner3_240x320 --frames 5000 --seed 3201 --val-fraction 0.03 --test-fraction 0 \
#       --workers 2 $MIX
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner3_240x320 --full-res-data data/refiner3_480x640 --split train
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner3_240x320 --full-res-data data/refiner3_480x640 --split val
#   edgemesh detector refiner-train export/configs/box_refiner_far_lying.yaml --out runs/box_refiner_far_lying
data_dir: data/refiner_480x640
extra_data_dirs: [data/refiner3_480x640]
init_checkpoint: export/checkpoints/box_refiner_wide_more/ckpt.pt
seed: 32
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
