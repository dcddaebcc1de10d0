# Session 31: the committed 2:1 refiner (box_refiner_wide.yaml) fine-tuned on 2.6x the frames: its 2,850 train
# frames plus 4,850 new ones (extra_data_dirs), each folder with the committed detector's boxes on its scenes;
# validation stays on data/refiner_480x640's 150 val frames, so the figures compare with the committed run's.
# (Session 14 tried more frames on its square refiner without gain: box_refiner_more.yaml; this asks again of the 2:1
# refiner with the quality read-out and the detector's own boxes as proposals.)
#   (data/refiner_480x640 and data/refiner_240x320 with their proposals: box_refiner_wide.yaml's commands)
#   edgemesh detector data --out data/refiner2_480x640 --frames 5000 --seed 3102 --val-fraction 0.03 --test-fraction 0 \
#       --input-hw 480 640 --workers 2
#   edgemesh detector data --out data/refiner2_240x320 --frames 5000 --seed 3102 --val-fraction 0.03 --test-fraction 0 --workers 2
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner2_240x320 --full-res-data data/refiner2_480x640 --split train
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner2_240x320 --full-res-data data/refiner2_480x640 --split val
#   edgemesh detector refiner-train export/configs/box_refiner_wide_more.yaml --out runs/box_refiner_wide_more
data_dir: data/refiner_480x640
extra_data_dirs: [data/refiner2_480x640]
init_checkpoint: export/checkpoints/box_refiner_wide/ckpt.pt
seed: 31
epochs: 8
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
