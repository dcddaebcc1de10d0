# Session 18: the committed box refiner (box_refiner_proposals.yaml) grows a quality read-out, the refined
# box's IoU with its person (0 on nobody), with its own hidden layer, trained alone on the refiner's frozen
# trunk features: the deltas, and so
# every refined box, stay the committed refiner's. It learns from the people's proposals and from every box
# the committed detector keeps in the same training frames (refiner_proposals writes detector_boxes_SPLIT.npz
# beside the proposals). The runtime mixes it into the detector's score (detector.learned.refiner_score_weight).
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner_240x320 --full-res-data data/refiner_480x640 --split train
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner_240x320 --full-res-data data/refiner_480x640 --split val
#   edgemesh detector refiner-train export/configs/box_refiner_quality_head.yaml --out runs/box_refiner_quality_head
# (box_refiner_quality.yaml trains every weight instead: the quality ranks as well, but its new deltas move the
# boxes, and with them the triage labels; edgemesh/models/box_refiner/README.md, session 18.)
data_dir: data/refiner_480x640
init_checkpoint: export/checkpoints/box_refiner/ckpt.pt
seed: 3
epochs: 6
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
detector_fraction: 0.5
quality_loss_weight: 1.0
quality_boxes_per_epoch: 8000
quality_only: true
model:
  crop_px: 64
  stem_channels: [24, 48]
  trunk_channels: [96, 128]
  hidden: 256
  quality_head: true
  quality_hidden: 256
