"""The restricted SMPL unpickler: official-style streams load, anything that could run code is refused."""

from __future__ import annotations

import builtins
import io
import os
import pickle
import struct
import subprocess
import sys
import types
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse

from edgemesh.body.model import load_body_model
from edgemesh.body.smpl_pickle import load_smpl_pickle
from edgemesh.body.synthetic import synthetic_body_model
from edgemesh.errors import BodyModelError, UnsafePickleError


class _Py2Pickler(pickle._Pickler):
    """Protocol-2 pickler writing bytes as Python 2 ``str`` opcodes, as the SMPL files were written."""

    dispatch = pickle._Pickler.dispatch.copy()

    def save_py2_str(self, obj: bytes) -> None:
        if len(obj) < 256:
            self.write(pickle.SHORT_BINSTRING + bytes([len(obj)]) + obj)
        else:
            self.write(pickle.BINSTRING + struct.pack("<i", len(obj)) + obj)
        self.memoize(obj)

    dispatch[bytes] = save_py2_str


def _py2_dumps(obj: object, protocol: int = 2) -> bytes:
    buffer = io.BytesIO()
    _Py2Pickler(buffer, protocol=protocol).dump(obj)
    # Python 2 numpy spelled its reconstructor numpy.core.multiarray.
    return buffer.getvalue().replace(b"cnumpy._core.multiarray\n", b"cnumpy.core.multiarray\n")


@pytest.fixture()
def fake_modules(monkeypatch: pytest.MonkeyPatch) -> dict[str, type]:
    """Classes living in modules named chumpy.ch, chumpy.reordering and scipy.sparse.csc."""
    classes: dict[str, type] = {}
    for module_name, class_name in (("chumpy.ch", "Ch"), ("chumpy.reordering", "Select"), ("scipy.sparse.csc", "csc_matrix")):
        module = types.ModuleType(module_name)
        cls = type(class_name, (), {"__module__": module_name})
        setattr(module, class_name, cls)
        monkeypatch.setitem(sys.modules, module_name, module)
        classes[class_name] = cls
    monkeypatch.setitem(sys.modules, "chumpy", types.ModuleType("chumpy"))
    return classes


def _official_style_dict(fake_modules: dict[str, type], with_select: bool = False) -> tuple[dict, dict]:
    """A dict shaped like SMPL_*.pkl built from a synthetic model, and the arrays it should load as."""
    model = synthetic_body_model(num_vertices=800, seed=3, with_posedirs=True)
    v = model.num_vertices
    shapedirs = fake_modules["Ch"]()
    shapedirs.__dict__.update({"x": model.shapedirs.astype(np.float64), "_depends_on_deps": {}})
    sparse = scipy.sparse.csc_matrix(model.J_regressor.astype(np.float64))
    regressor = fake_modules["csc_matrix"]()
    regressor.__dict__.update({"_shape": sparse.shape, "data": sparse.data, "indices": sparse.indices,
                               "indptr": sparse.indptr, "maxprint": 50})
    kintree = np.stack([model.parents, np.arange(24)]).astype(np.uint32)
    kintree[0, 0] = 2**32 - 1
    content = {
        "v_template": model.v_template.astype(np.float64),
        "shapedirs": shapedirs,
        "posedirs": model.posedirs.reshape(v, 3, 207).astype(np.float64),
        "J_regressor": regressor,
        "weights": model.weights.astype(np.float64),
        "kintree_table": kintree,
        "f": model.faces.astype(np.uint32),
        "bs_style": "lbs",
        "bs_type": "lrotmin",
        "J": model.J_template.astype(np.float64),
    }
    if with_select:
        select = fake_modules["Select"]()
        select.__dict__.update({"x": np.arange(6.0).reshape(2, 3)})
        content["extra"] = select
    return content, {"model": model}


@pytest.mark.parametrize("protocol", [1, 2])  # protocol 1 rebuilds objects through copy_reg._reconstructor
def test_official_style_pickle_loads_and_matches(tmp_path: Path, fake_modules: dict[str, type], protocol: int) -> None:
    content, ref = _official_style_dict(fake_modules, with_select=True)
    path = tmp_path / "SMPL_FAKE.pkl"
    path.write_bytes(_py2_dumps(content, protocol))
    stream = path.read_bytes()
    assert b"cchumpy.ch\nCh\n" in stream and b"cscipy.sparse.csc\ncsc_matrix\n" in stream
    assert (b"ccopy_reg\n_reconstructor\n" in stream) == (protocol == 1)
    arrays = load_smpl_pickle(path)
    model = ref["model"]
    np.testing.assert_array_equal(arrays["shapedirs"], model.shapedirs.astype(np.float64))
    np.testing.assert_array_equal(arrays["J_regressor"], model.J_regressor.astype(np.float64))
    np.testing.assert_array_equal(arrays["extra"], np.arange(6.0).reshape(2, 3))
    assert arrays["bs_style"] == "lbs"
    loaded = load_body_model(path)
    assert loaded.identity == model.identity
    assert loaded.parents[0] == -1 and loaded.name == "SMPL_FAKE"


def test_real_scipy_sparse_and_numpy2_names_load(tmp_path: Path) -> None:
    dense = np.zeros((24, 30))
    dense[np.arange(24), np.arange(24) + 3] = 1.0
    dense[5, 29] = 0.25
    path = tmp_path / "modern.pkl"
    with path.open("wb") as stream:  # numpy._core and scipy.sparse._csc names, protocol 4
        pickle.dump({"J_regressor": scipy.sparse.csc_matrix(dense), "csr": scipy.sparse.csr_matrix(dense.T),
                     "scalar": np.float64(2.5), "v": np.ones((3, 3), np.float32)}, stream, protocol=4)
    arrays = load_smpl_pickle(path)
    np.testing.assert_array_equal(arrays["J_regressor"], dense)
    np.testing.assert_array_equal(arrays["csr"], dense.T)
    assert arrays["scalar"] == 2.5


def test_python3_protocol2_bytes_via_codecs_load(tmp_path: Path) -> None:
    path = tmp_path / "p2.pkl"
    path.write_bytes(pickle.dumps({"v": np.arange(4.0)}, protocol=2))
    assert b"c_codecs\nencode\n" in path.read_bytes()
    np.testing.assert_array_equal(load_smpl_pickle(path)["v"], np.arange(4.0))


class _RunsShell:
    def __init__(self, call: object, args: tuple) -> None:
        self.call, self.args = call, args

    def __reduce__(self) -> tuple:
        return self.call, self.args


@pytest.mark.parametrize(
    ("make_call", "refused"),
    [
        (lambda marker: (os.system, (f"touch {marker}",)), "system"),
        (lambda marker: (builtins.eval, (f"open({str(marker)!r}, 'w')",)), "builtins.eval"),
        (lambda marker: (subprocess.call, (["touch", str(marker)],)), "subprocess.call"),
        (lambda marker: (builtins.exec, (f"open({str(marker)!r}, 'w')",)), "builtins.exec"),
        (lambda marker: (np.save, (str(marker), np.zeros(1))), "numpy.save"),
    ],
)
def test_malicious_pickles_are_refused_without_running(tmp_path: Path, make_call, refused: str) -> None:
    marker = tmp_path / "pwned"
    call, args = make_call(marker)
    path = tmp_path / "evil.pkl"
    # The evil object sits after a valid array, as an attacker would hide it.
    path.write_bytes(pickle.dumps({"v_template": np.zeros((3, 3)), "f": _RunsShell(call, args)}, protocol=2))
    with pytest.raises(UnsafePickleError, match=refused) as info:
        load_smpl_pickle(path)
    assert "refused" in str(info.value)
    with pytest.raises(UnsafePickleError):
        load_body_model(path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["evil.pkl"]  # nothing ran


def test_codecs_encode_only_latin1(tmp_path: Path) -> None:
    path = tmp_path / "codec.pkl"
    path.write_bytes(pickle.dumps(_RunsShell(__import__("_codecs").encode, ("abc", "rot13")), protocol=2))
    with pytest.raises(UnsafePickleError, match="expected \\(str, 'latin1'\\), got encoding 'rot13'"):
        load_smpl_pickle(path)


def test_not_a_pickle_and_chumpy_without_x(tmp_path: Path, fake_modules: dict[str, type]) -> None:
    path = tmp_path / "junk.pkl"
    path.write_bytes(b"this is not a pickle")
    with pytest.raises(BodyModelError, match="expected an SMPL pickle"):
        load_smpl_pickle(path)
    expression = fake_modules["Select"]()
    expression.__dict__.update({"a": np.zeros(3), "idxs": np.arange(3)})
    path.write_bytes(_py2_dumps({"shapedirs": expression}))
    with pytest.raises(BodyModelError, match="expected a stored 'x' array, got a Select expression"):
        load_smpl_pickle(path)
