"""Reading sensor recordings (the edgemesh recording format, docs/recording_format.md)."""

from edgemesh.io.calibration import Calibration
from edgemesh.io.recording import Frame, Recording

__all__ = ["Calibration", "Frame", "Recording"]
