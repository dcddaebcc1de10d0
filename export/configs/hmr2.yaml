# The hmr2 size (see edgemesh_export/model/sizes.py); meant for a GPU (torchrun for several).
data_dir: data/samples_256  # 256x192 crops
model: {size: hmr2}
seed: 0
threads: 2
batch_size: 48
phase1_epochs: 60  # thesis
phase2_epochs: 30  # thesis
lr: 1.0e-4
lr_phase2: 1.0e-5  # HMR 2.0 fine-tunes at 1e-5
weight_decay: 1.0e-4
warmup_steps: 1000
modality_dropout_p: 0.4
modalities: [rgb, lidar, ir]
loss: {keypoints_3d: 0.05, keypoints_2d: 0.01, global_orient: 0.001, body_pose: 0.001, betas: 0.0005,
       adversarial: 0.0005, scale: 1.0}
