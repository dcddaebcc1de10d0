"""Fixtures shared by the pipeline tests (module-scoped: each module renders and trains once)."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    """The rendered few-frame recording as a runtime source (a module may define its own)."""
    from edgemesh.runtime.sources import RecordingSource
    from pipeline_fixtures import rendered_recording

    return RecordingSource(rendered_recording(tmp_path_factory))


@pytest.fixture(scope="module")
def graphs(tmp_path_factory):
    """(export dir, body model path) of the seconds-trained tiny model."""
    from pipeline_fixtures import models

    return models(tmp_path_factory)
