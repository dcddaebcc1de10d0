# Session 20: the zoom detector (edgemesh/models/detector_zoom, runtime option detector.zoom): the session-7 GIoU
# detector fine-tuned on the runtime's zoom windows (240 x 320 at the camera's own resolution, rows 60-300,
# columns 0 / 160 / 320 of 640 x 480) cut from 1,000 new frames, 3,000 windows; val: 150 frames, 450 windows.
# Data:  edgemesh detector data --out data/zoom_train_480x640 --frames 1000 --seed 5 --val-fraction 0 \
#            --test-fraction 0 --input-hw 480 640 --full-res-splits train,val,test --baseline-splits none
#        edgemesh detector data --out data/zoom_val_480x640 --frames 150 --seed 6 --val-fraction 1.0 \
#            --test-fraction 0 --input-hw 480 640 --full-res-splits train,val,test --baseline-splits none
#        python -m edgemesh_export.detector.zoom_windows data/zoom_train_480x640 train data/zoom_windows train
#        python -m edgemesh_export.detector.zoom_windows data/zoom_val_480x640 val data/zoom_windows val
# Train: edgemesh detector train export/configs/detector_zoom.yaml --out runs/detector_zoom   # 8 epochs, 1,274 s
data_dir: data/zoom_windows
seed: 5
threads: 2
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
max_minutes: 24.0
eval_every: 2
init_checkpoint: export/checkpoints/detector_giou/ckpt.pt
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
