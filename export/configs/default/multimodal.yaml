# The committed default multimodal model, shortened to fit one 2-core session (the full recipe
# is export/configs/tiny.yaml). Train after default/rgb.yaml:
# edgemesh train export/configs/default/multimodal.yaml --out runs/default
data_dir: data/samples_tiny
model: {size: tiny}
seed: 0
threads: 1  # 1 thread: on a shared 2-core machine OpenMP spin-waits make 2 threads slower
batch_size: 32
phase1_epochs: 1  # head frozen: embeddings, blocks, MAA/MAF, ScoreNet, unifier train
phase2_epochs: 1  # everything trains
max_train_samples: 6400
lr: 2.0e-4
lr_phase2: 2.0e-4  # 5e-4 oscillated on a 16-sample overfit, 2e-4 fell steadily
weight_decay: 1.0e-4
warmup_steps: 100
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
init_checkpoint: runs/default_rgb/ckpt.pt  # phase 1 freezes the RGB baseline's head (thesis 4.3)
# HMR 2.0's weights, with the rotation and betas terms x10: HMR 2.0's weights are tuned for
# fine-tuning; from scratch they let the 3D keypoint term shrink the body (betas loss rose 11 -> 18
# in 200 steps) while x10 held betas and gave the better PA-MPJPE (180 vs 215 mm) in short runs.
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.01, body_pose: 0.01, betas: 0.005,
       adversarial: 0.0005, scale: 1.0}
