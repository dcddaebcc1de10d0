"""Evaluation: MPJPE / PA-MPJPE metrics, per-subset day/night tables, mesh figures."""
