# Session 31: the zoom detector refreshed: the committed detector (session 29's one-hour run,
# export/checkpoints/detector_onehour_mix) fine-tuned on the runtime's zoom windows, as session 20's
# detector_zoom.yaml fine-tuned the session-7 GIoU detector. 2,000 new frames (6,000 windows of 240 x 320 at
# the camera's own resolution, rows 60-300, columns 0 / 160 / 320 of 640 x 480); val: session 20's 150 frames.
# Data:  edgemesh detector data --out data/zoom_train31_480x640 --frames 2000 --seed 31 --val-fraction 0 \
#            --test-fraction 0 --input-hw 480 640 --full-res-splits train,val,test --baseline-splits none --workers 2
#        edgemesh detector data --out data/zoom_val_480x640 --frames 150 --seed 6 --val-fraction 1.0 \
#            --test-fraction 0 --input-hw 480 640 --full-res-splits train,val,test --baseline-splits none --workers 2
#        python -m edgemesh_export.detector.zoom_windows data/zoom_train31_480x640 train data/zoom_windows31 train
#        python -m edgemesh_export.detector.zoom_windows data/zoom_val_480x640 val data/zoom_windows31 val
# Train: edgemesh detector train export/configs/detector_zoom_mix.yaml --out runs/detector_zoom_mix
data_dir: data/zoom_windows31
seed: 31
threads: 2
channels_last: true
epochs: 6  # 375 steps an epoch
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
freeze_batchnorm: true  # small batches of one band: keep the start's statistics
max_minutes: 40.0
eval_every: 2
init_checkpoint: export/checkpoints/detector_onehour_mix/ckpt.pt
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
