# Session 26: the whole committed box refiner (deltas and quality read-out) fine-tuned on the boxes of the
# detector committed in session 25 (export/checkpoints/detector_round2), as box_refiner_quality.yaml did in
# session 18 for session 4's boxes. The proposals and detector boxes are that detector's, made by
# refiner_proposals on the scenes of session 25's render. Tried, not adopted (triage +12 against +21:
# edgemesh/models/box_refiner/README.md, session 26), so it starts from the committed checkpoint.
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner_240x320 --full-res-data data/refiner_480x640 --split train
#   python -m edgemesh_export.detector.refiner_proposals --grid-data data/refiner_240x320 --full-res-data data/refiner_480x640 --split val
#   edgemesh detector refiner-train export/configs/box_refiner_round2.yaml --out runs/box_refiner_round2   # 8 epochs, 402 s
data_dir: data/refiner_480x640
init_checkpoint: export/checkpoints/box_refiner/ckpt.pt
seed: 3
epochs: 8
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
quality_loss_weight: 1.0
quality_boxes_per_epoch: 8000
model:
  crop_px: 64
  stem_channels: [24, 48]
  trunk_channels: [96, 128]
  hidden: 256
  quality_head: true
  quality_hidden: 256
