# Session 25: the zoom detector's recipe (detector_zoom.yaml, same 3,000 windows, seed and schedule) started from the
# main detector after three rounds of fine-tuning on fresh frames (detector_round3.yaml) instead of session 7's GIoU one.
# Train: edgemesh detector train export/configs/detector_zoom_r3.yaml --out runs/detector_zoom_r3
data_dir: data/zoom_windows
seed: 5
threads: 1  # the triage runs beside it
epochs: 8  # 187 steps an epoch
batch_size: 16
lr: 1.0e-3
weight_decay: 1.0e-4
warmup_steps: 100
modality_dropout_p: 0.4
flip_prob: 0.5
rgb_gain_range: [0.6, 1.4]
size_loss_weight: 1.0
offset_loss_weight: 1.0
giou_loss_weight: 2.0
freeze_batchnorm: true  # the start's batch norms are folded into its convs
max_minutes: 45.0
eval_every: 2
init_checkpoint: runs/detector_round3/ckpt.pt  # detector_round3.yaml's
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
