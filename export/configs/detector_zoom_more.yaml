# Session 22: the zoom detector trained 8 more epochs (its val AP50 still rose at session 20's last epoch:
# 0.786 / 0.829 / 0.843 / 0.859 at epochs 2 / 4 / 6 / 8), from the committed zoom checkpoint, on the same
# 3,000 windows (export/configs/detector_zoom.yaml's data commands), half its learning rate, a new seed.
# Train: edgemesh detector train export/configs/detector_zoom_more.yaml --out runs/detector_zoom_more   # 12.3 min
# Result (not adopted): val windows AP50 0.850 / 0.861 / 0.848 / 0.867 at epochs 2 / 4 / 6 / 8 (every sensor; RGB
# 0.681), but on the 150 val frames through the whole pipeline RGB+LiDAR at night lying 0.716 -> 0.705, standing
# 0.918 -> 0.923, every sensor lying 0.815 -> 0.802 (edgemesh/models/detector_zoom/README.md, session 22).
data_dir: data/zoom_windows
seed: 7
threads: 2
epochs: 8  # 187 steps an epoch
batch_size: 16
lr: 5.0e-4
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4
flip_prob: 0.5
rgb_gain_range: [0.6, 1.4]
size_loss_weight: 1.0
offset_loss_weight: 1.0
giou_loss_weight: 2.0
freeze_batchnorm: true  # the start's batch norms are folded into its convs
max_minutes: 30.0
eval_every: 2
init_checkpoint: export/checkpoints/detector_zoom/ckpt.pt
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
