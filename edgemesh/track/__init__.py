"""Multi-person tracking: ``tracker`` (Tracker, TrackerParams) and ``assignment`` (Hungarian)."""
