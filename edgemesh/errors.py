"""Exception types of the runtime. Messages name what was expected and what came."""

from __future__ import annotations


class EdgemeshError(Exception):
    """Base class of edgemesh's own errors."""


class BodyModelError(EdgemeshError, ValueError):
    """A body model file or array set is malformed."""


class UnsafePickleError(EdgemeshError):
    """A pickle tried to load a class outside the allowed array types."""


class InputError(EdgemeshError, ValueError):
    """A sensor input (image, point cloud, calibration) is malformed."""


class ConfigError(EdgemeshError, ValueError):
    """A runtime or training configuration is malformed."""


class ManifestError(EdgemeshError):
    """An exported graph does not match its manifest (hash, metadata, shapes)."""
