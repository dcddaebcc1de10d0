"""edgemesh.safe_yaml: libyaml's parser where available, and still only the safe constructor."""

from __future__ import annotations

import pytest
import yaml

from edgemesh.safe_yaml import SAFE_LOADER, safe_load


def test_it_reads_what_yaml_safe_load_reads():
    text = "a: 1\nb: [1.5, null, true]\nc: {d: text}\n"
    assert safe_load(text) == yaml.safe_load(text)
    assert issubclass(SAFE_LOADER, (yaml.SafeLoader, getattr(yaml, "CSafeLoader", yaml.SafeLoader)))


@pytest.mark.parametrize("tag", ["!!python/object/apply:os.system ['true']", "!!python/name:os.system"])
def test_python_objects_are_refused(tag):
    with pytest.raises(yaml.constructor.ConstructorError):
        safe_load(f"x: {tag}\n")
