"""STCrowd-Mesh and LLVIP-Mesh labelling (thesis chapter 3): readers for the real datasets, a
teacher that gives initial SMPL parameters per person crop, the LiDAR-guided refinement of
Algorithm 1, and writers of training shards plus a per-person annotation file
(docs/label_format.md). Training side: may import torch (only ``refine`` does)."""
