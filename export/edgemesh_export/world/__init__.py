"""The synthetic multimodal world: RGB, LiDAR and infrared with exact SMPL ground truth.

Training- and test-side only: the runtime never imports it. Modules, by layer:
``rig`` sensors and calibration; ``raycast`` the Embree ray engine; ``materials``,
``occluders``, ``posture``, ``people``, ``scene`` what is in the world; ``camera_render``,
``lidar_scan`` the sensors; ``groundtruth`` per-person labels; ``sequence`` casualty motion;
``recording`` the recording writer; ``samples`` person-centred training shards;
``contact_sheet`` and ``demo`` the documentation images and the shipped demo recording.

World frame: metres, z up, ground plane z = 0, robot base at the origin facing +x.
"""
