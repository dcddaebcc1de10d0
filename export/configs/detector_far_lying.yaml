# Session 33: the committed one-hour detector (detector_onehour_mix.yaml, 43.9 min) fine-tuned for two epochs on
# the 17,400 grid frames rendered for the box refiner in sessions 14-32, none of which it has seen: 7,700 of the
# world's usual mix (seeds 14, 3102) and 9,700 aimed at where it fails (seeds 3201, 3202: people 8-25 m away,
# 70 % night scenes, lying postures drawn 2.5x as often). Through the shipped pipeline the detector finds many
# lying people at night with scores under the 0.35 the refiner rescores from (lying recall 0.725 at the floor,
# 0.831 at a floor of 0.1, session 32): this asks whether their scores rise when it has seen more of them.
# Result (session 33, 2 epochs, 2,174 steps, 912 s; not shipped, checkpoint not kept): through the shipped pipeline
# (session 32's refiner, zoom off) RGB+LiDAR at night on the 800 test frames standing 0.921 -> 0.910, sitting
# 0.827 -> 0.817, lying 0.791 -> 0.788, 18-40 m 0.773 -> 0.764; on the 600 fresh frames standing 0.902 -> 0.904,
# lying 0.746 -> 0.741. No gain: the faint lying peaks stay faint (edgemesh/models/detector/README.md, session 33).
# Data: each folder's meta.yaml holds its command (export/configs/box_refiner_far_lying{,2}.yaml list them).
# Train: edgemesh detector train export/configs/detector_far_lying.yaml --out runs/detector_far_lying
data_dir: data/refiner_240x320
extra_data_dirs: [data/refiner2_240x320, data/refiner3_240x320, data/refiner4_240x320]
init_checkpoint: export/checkpoints/detector_onehour_mix/ckpt.pt
seed: 33
threads: 2
channels_last: true
epochs: 2  # 1,087 steps an epoch (17,400 frames)
batch_size: 16
lr: 5.0e-4
weight_decay: 1.0e-4
warmup_steps: 100
modality_dropout_p: 0.4
flip_prob: 0.5
rgb_gain_range: [0.6, 1.4]
size_loss_weight: 1.0
offset_loss_weight: 1.0
giou_loss_weight: 2.0
max_minutes: 16.0  # with the one-hour run's 43.9 min: inside the hour
eval_every: 2
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
