"""Reading sensor recordings (the edgemesh recording format, docs/recording_format.md).

The calibration type is the runtime's one, ``edgemesh.runtime.calibration.Calibration``.
"""

from edgemesh.io.recording import Frame, Recording
from edgemesh.runtime.calibration import Calibration

__all__ = ["Calibration", "Frame", "Recording"]
