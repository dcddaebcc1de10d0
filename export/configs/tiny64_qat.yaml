# Session 15: quantisation-aware fine-tuning of the default's conv stems (train/qat.py), so that the
# exporter's `mixed` INT8 mode (stem convs as QLinearConv, 1.75-2.2x faster than FP32 on a VNNI CPU)
# keeps the FP32 graphs' accuracy. From the committed default, every sensor, modality dropout 0.4, one
# epoch at a tenth of the default's learning rate.
# Train: edgemesh train export/configs/tiny64_qat.yaml --out runs/tiny64_qat
# Export: edgemesh export runs/tiny64_qat/ckpt.pt -o DIR --int8 --calibration 256 --int8-mode mixed
data_dir: data/samples_64
model: {size: tiny, crop_hw: [64, 48], stem: cnn, patch_embed: separate, aux_joints: true, aux_heading: true,
        root_bins: 48}
seed: 0
threads: 2
batch_size: 32
phase1_epochs: 0
phase2_epochs: 1
lr: 3.0e-5
lr_phase2: 3.0e-5
weight_decay: 1.0e-4
warmup_steps: 50
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
normalisation: {lidar_fill_px: 3}
init_checkpoint: export/checkpoints/default/ckpt.pt
qat_stem: true
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, aux_keypoints_3d: 0.05, aux_keypoints_2d: 0.05, aux_heading: 1.0, root_bin: 1.0,
       scale: 1.0}
