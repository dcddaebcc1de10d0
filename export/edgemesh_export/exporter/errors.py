"""The exporter's error type: every refusal names what was expected and what came."""

from __future__ import annotations

from edgemesh.errors import EdgemeshError


class ExportError(EdgemeshError, ValueError):
    """An export (or ``--check``) was refused: bad checkpoint, option, data or a failed measurement."""
