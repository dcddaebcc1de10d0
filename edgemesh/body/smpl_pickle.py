"""Restricted unpickler for official SMPL ``.pkl`` files.

The files are Python 2 pickles holding numpy arrays, chumpy arrays (``chumpy.ch.Ch`` and
subclasses, whose pickled state is a dict with the ndarray under ``'x'``) and a scipy sparse
``csc_matrix`` J_regressor (state: data, indices, indptr, _shape). Neither chumpy nor scipy
is imported: their classes map to placeholders that keep only the arrays, numpy's array
reconstructors are allowed, and every other global is refused with ``UnsafePickleError``
before anything runs.
"""

from __future__ import annotations

import _compat_pickle
import copyreg
import pickle
from pathlib import Path
from typing import Any

import numpy as np

from edgemesh.errors import BodyModelError, UnsafePickleError

_np_core = getattr(np, "_core", None) or np.core  # numpy 2 moved numpy.core to numpy._core


def _latin1_encode(text: str, encoding: str = "latin1") -> bytes:
    """Python 3 protocol-2 pickles spell bytes as ``_codecs.encode(text, 'latin1')``: allow only that."""
    if encoding.replace("-", "").lower() != "latin1" or not isinstance(text, str):
        raise UnsafePickleError(f"pickle global _codecs.encode: expected (str, 'latin1'), got encoding {encoding!r}")
    return text.encode("latin1")


# Globals a SMPL pickle may name, mapped to what they resolve to. numpy.core and numpy._core
# spell the same functions; copyreg._reconstructor rebuilds protocol 0/1 objects of the
# classes this table allows (with builtins.object as their base); _codecs.encode is limited
# to latin1 (how Python 3 writes bytes at protocol 2).
_NUMPY_GLOBALS: dict[tuple[str, str], Any] = {
    ("numpy", "ndarray"): np.ndarray,
    ("numpy", "dtype"): np.dtype,
    ("copyreg", "_reconstructor"): copyreg._reconstructor,
    ("builtins", "object"): object,
    ("_codecs", "encode"): _latin1_encode,
}
for _core in ("numpy.core", "numpy._core"):
    _NUMPY_GLOBALS[(f"{_core}.multiarray", "_reconstruct")] = _np_core.multiarray._reconstruct
    _NUMPY_GLOBALS[(f"{_core}.multiarray", "scalar")] = _np_core.multiarray.scalar
    _NUMPY_GLOBALS[(f"{_core}.numeric", "_frombuffer")] = _np_core.numeric._frombuffer

_SPARSE_CLASSES = {"csc_matrix": "csc", "csr_matrix": "csr", "csc_array": "csc", "csr_array": "csr"}


class ChumpyArray:
    """Stands in for any ``chumpy`` class; keeps the ndarray of the pickled state's ``'x'``."""

    x: np.ndarray | None = None  # set by __setstate__; pickle skips __init__

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        self.x = None

    def __setstate__(self, state: Any) -> None:
        if not isinstance(state, dict):
            raise UnsafePickleError(f"chumpy state: expected a dict, got {type(state).__name__}")
        x = state.get("x")
        self.x = None if x is None else np.asarray(x)

    def to_numpy(self) -> np.ndarray:
        if self.x is None:
            raise BodyModelError(
                f"chumpy object: expected a stored 'x' array, got a {type(self).__name__} expression without one"
            )
        return self.x


class SparseMatrix:
    """Stands in for scipy's csc/csr matrices; rebuilds the dense array from the state."""

    layout = "csc"
    state: dict[str, Any] | None = None  # set by __setstate__; pickle skips __init__

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        self.state = {}

    def __setstate__(self, state: Any) -> None:
        if not isinstance(state, dict):
            raise UnsafePickleError(f"sparse matrix state: expected a dict, got {type(state).__name__}")
        self.state = state

    def to_numpy(self) -> np.ndarray:
        state = self.state or {}
        missing = [k for k in ("data", "indices", "indptr") if k not in state]
        shape = state.get("_shape", state.get("shape"))
        if missing or shape is None:
            raise BodyModelError(
                f"sparse matrix: expected data, indices, indptr and _shape in its state, got {sorted(state)}"
            )
        data = np.asarray(state["data"])
        indices = np.asarray(state["indices"], dtype=np.int64)
        indptr = np.asarray(state["indptr"], dtype=np.int64)
        n_rows, n_cols = (int(s) for s in shape)
        n_major = n_cols if self.layout == "csc" else n_rows
        if indptr.shape != (n_major + 1,) or indices.shape != data.shape or indptr[-1] != data.size:
            raise BodyModelError(
                f"sparse {self.layout} matrix {n_rows}x{n_cols}: expected indptr ({n_major + 1},) ending at "
                f"len(data) and indices like data {data.shape}, got indptr {indptr.shape}, indices {indices.shape}"
            )
        major = np.repeat(np.arange(n_major), np.diff(indptr))
        dense = np.zeros((n_rows, n_cols), dtype=data.dtype)
        rows, cols = (indices, major) if self.layout == "csc" else (major, indices)
        np.add.at(dense, (rows, cols), data)
        return dense


def _placeholder(base: type, module: str, name: str, **attrs: Any) -> type:
    """A subclass of ``base`` named like the pickled class (for messages)."""
    return type(name, (base,), {"__module__": module, **attrs})


class RestrictedUnpickler(pickle.Unpickler):
    """Unpickler that resolves only numpy array globals and the chumpy/sparse placeholders."""

    def find_class(self, module: str, name: str) -> Any:
        # Python 2 spellings (copy_reg, __builtin__, ...) as pickle's own find_class maps them.
        if (module, name) in _compat_pickle.NAME_MAPPING:
            module, name = _compat_pickle.NAME_MAPPING[(module, name)]
        module = _compat_pickle.IMPORT_MAPPING.get(module, module)
        allowed = _NUMPY_GLOBALS.get((module, name))
        if allowed is not None:
            return allowed
        if module == "chumpy" or module.startswith("chumpy."):
            return _placeholder(ChumpyArray, module, name)
        if (module == "scipy.sparse" or module.startswith("scipy.sparse.")) and name in _SPARSE_CLASSES:
            return _placeholder(SparseMatrix, module, name, layout=_SPARSE_CLASSES[name])
        raise UnsafePickleError(
            f"pickle global {module}.{name}: expected numpy arrays, chumpy arrays or scipy csc/csr "
            "matrices only; refused"
        )


def to_numpy_tree(value: Any) -> Any:
    """Replace placeholders by ndarrays in dicts, lists and tuples."""
    if isinstance(value, (ChumpyArray, SparseMatrix)):
        return value.to_numpy()
    if isinstance(value, dict):
        return {key: to_numpy_tree(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return type(value)(to_numpy_tree(item) for item in value)
    return value


def load_smpl_pickle(path: str | Path) -> dict[str, Any]:
    """Load an official SMPL ``.pkl`` into a dict of numpy arrays (and plain values)."""
    path = Path(path)
    with path.open("rb") as stream:
        try:
            content = RestrictedUnpickler(stream, encoding="latin1").load()
        except UnsafePickleError:
            raise
        except Exception as exc:  # truncated or foreign streams: any unpickling failure
            raise BodyModelError(f"{path}: expected an SMPL pickle, got an unreadable stream ({exc!r})") from exc
    if not isinstance(content, dict):
        raise BodyModelError(f"{path}: expected a pickled dict of SMPL arrays, got {type(content).__name__}")
    return to_numpy_tree(content)
