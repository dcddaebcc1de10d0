# Session 7, the control of detector_giou.yaml (no GIoU term): the committed detector (session 4's 8,000-frame model, rebuilt from its graphs: its
# training checkpoint was never committed) fine-tuned on 3,000 new frames with a GIoU box loss
# beside the L1 terms, batch norms frozen (they are folded into the recovered convs).
# Recover: python -m edgemesh_export.detector.recover edgemesh/models/detector --out export/checkpoints/detector/ckpt.pt (committed)
# Data:    edgemesh detector data --out data/detector_s3 --frames 3000 --seed 3 --workers 2 --val-fraction 0.03 --test-fraction 0
# Train:   edgemesh detector train export/configs/detector_giou.yaml --out runs/detector_giou
# Control: the same with giou_loss_weight 0 (detector_giou_control.yaml), to tell the loss from the new frames.
data_dir: data/detector_s3
seed: 3
threads: 1  # the control run shares the 2 cores
epochs: 10  # 181 steps an epoch (2,910 frames)
batch_size: 16
lr: 1.0e-3
weight_decay: 1.0e-4
warmup_steps: 100
modality_dropout_p: 0.4
flip_prob: 0.5
rgb_gain_range: [0.6, 1.4]
size_loss_weight: 1.0
offset_loss_weight: 1.0
giou_loss_weight: 0.0  # the control: no GIoU
freeze_batchnorm: true
max_minutes: 75.0
eval_every: 2
init_checkpoint: export/checkpoints/detector/ckpt.pt  # the run read runs/detector_recovered/ckpt.pt: the same weights
model: {input_hw: [240, 320], stem_channels: [16, 24], stage_channels: [32, 48, 64], output_stride: 4, top_k: 32}
