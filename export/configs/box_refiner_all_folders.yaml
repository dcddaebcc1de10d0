# Session 33, third round: box_refiner_far_lying.yaml's refiner (the shipped one) fine-tuned on every folder rendered
# for the refiner at once, 17,400 frames (32 GB at 480 x 640, read memory-mapped with frames_on_disk): the default
# mix (seeds 14, 3102) and both aimed folders (seeds 3201, 3202: people 8-25 m away, 70 % night, lying drawn 2.5x),
# each with the committed detector's boxes on its scenes. Fewer epochs at a lower rate: it starts from a refiner that
# has seen half of them. The folders' commands are in box_refiner_far_lying{,2}.yaml and box_refiner_wide{,_more}.yaml.
#   edgemesh detector refiner-train export/configs/box_refiner_all_folders.yaml --out runs/box_refiner_all_folders
# Result (session 33; 43,528 train people, 3 epochs of 465 steps, 2,351 s wall, 1.27 s a step against 0.46 s with frames
# held in memory: 32 GB of copies do not fit the page cache; not shipped, checkpoint not kept): with the zoom, RGB+LiDAR
# at night, standing / lying against the shipped refiner's: 800 test frames 0.923 / 0.811 (0.921 / 0.813), 600 fresh
# 0.911 / 0.756 (0.903 / 0.758), 1,400 fresh (seed 3301) 0.912 / 0.764 (0.913 / 0.762); pooled lying 0.778, the same.
data_dir: data/refiner_480x640
extra_data_dirs: [data/refiner2_480x640, data/refiner3_480x640, data/refiner4_480x640]
init_checkpoint: export/checkpoints/box_refiner_far_lying/ckpt.pt
seed: 33
epochs: 3
batch_size: 128
lr: 2.0e-4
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
quality_boxes_per_epoch: 16000
frames_on_disk: true  # 17,400 frames of 480 x 640: 32 GB, past the memory
model:
  crop_px: 64
  stem_channels: [24, 48]
  trunk_channels: [96, 128]
  hidden: 256
  quality_head: true
  quality_hidden: 256
