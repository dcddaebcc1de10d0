format: edgemesh-recording
version: 1
frames: 100
rate_hz: 10.0
generator: edgemesh world
seed: 2025
night: false
casualties:
- id: 0
  motor_label: normal
  activity: walking
  posture: walking
- id: 1
  motor_label: absent
  activity: still
  posture: lying_supine
config:
  frames: 100
  rate_hz: 10.0
  people: 2
  seed: 2025
  night: false
  beams: 128
  azimuth_steps: 384
  motor_labels:
  - normal
  - absent
  activities:
  - walking
  - still
  postures:
  - walking
  - lying_supine
  distance_range_m:
  - 6.0
  - 11.0
  occluder_range:
  - 1
  - 2
  missing:
  - - lidar
    - 40
    - 59
  missing_prob: 0.0
  timestamp_jitter_s: 0.002
  start_time_s: 0.1
  sensor_offsets_s:
  - - rgb
    - 0.0
  - - lidar
    - -0.011
  - - ir
    - 0.007
  lidar_max_range_m: 25.0
  lidar_sector_deg: 40.0
  rgb_noise: false
