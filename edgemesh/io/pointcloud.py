"""Point cloud files: ``.bin`` (KITTI/STCrowd float32 N x 4), ``.npy`` and ``.pcd``.

Readers return (N,3) or (N,4) float32 (x, y, z[, intensity]) and raise InputError naming the
file. The PCD reader is written here for ASCII and binary data because ``pypcd4`` pulls
pydantic and python-neo-lzf into the runtime; ``binary_compressed`` (LZF) files are read
through ``pypcd4`` when it is installed, else refused with that advice.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from edgemesh.errors import InputError

POINT_CLOUD_SUFFIXES = (".bin", ".npy", ".pcd")
INTENSITY_FIELDS = ("intensity", "i", "reflectivity", "reflectance")
_PCD_TYPES = {("F", 4): "<f4", ("F", 8): "<f8", ("I", 1): "i1", ("I", 2): "<i2", ("I", 4): "<i4", ("I", 8): "<i8",
              ("U", 1): "u1", ("U", 2): "<u2", ("U", 4): "<u4", ("U", 8): "<u8"}
_PCD_HEADER_KEYS = ("VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA")


def read_point_cloud(path: str | Path, bin_columns: int = 4) -> np.ndarray:
    """(N,3|4) float32 from a ``.bin``, ``.npy`` or ``.pcd`` file, chosen by suffix."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in POINT_CLOUD_SUFFIXES:
        raise InputError(f"{path}: expected a point cloud ending in {', '.join(POINT_CLOUD_SUFFIXES)}, got {suffix!r}")
    if not path.is_file():
        raise InputError(f"{path}: point cloud file does not exist")
    reader = {".bin": lambda p: read_bin(p, bin_columns), ".npy": read_npy, ".pcd": read_pcd}[suffix]
    return reader(path)


def read_bin(path: str | Path, columns: int = 4) -> np.ndarray:
    """KITTI/STCrowd raw float32 rows of ``columns`` values; the first 3 (or 4) are x y z [intensity]."""
    raw = np.fromfile(path, dtype="<f4")
    if columns < 3 or raw.size % columns:
        raise InputError(f"{path}: expected float32 rows of {columns} values, got {raw.size * 4} bytes "
                         f"({raw.size % columns} values left over)")
    return raw.reshape(-1, columns)[:, : min(columns, 4)].astype(np.float32)


def read_npy(path: str | Path) -> np.ndarray:
    """A numeric (N,3) or (N,4) ``.npy`` array (no pickles)."""
    try:
        arr = np.load(path, allow_pickle=False)
    except ValueError as exc:
        raise InputError(f"{path}: not a plain numeric .npy array ({exc})") from None
    if not isinstance(arr, np.ndarray) or arr.ndim != 2 or arr.shape[1] not in (3, 4):
        raise InputError(f"{path}: expected an (N, 3) or (N, 4) array, got shape {getattr(arr, 'shape', None)}")
    if not (np.issubdtype(arr.dtype, np.floating) or np.issubdtype(arr.dtype, np.integer)):
        raise InputError(f"{path}: expected numbers, got dtype {arr.dtype}")
    return arr.astype(np.float32)


def _pcd_header(fh: io.BufferedReader, path: Path) -> dict[str, list[str]]:
    header: dict[str, list[str]] = {}
    while True:
        line = fh.readline()
        if not line:
            raise InputError(f"{path}: PCD header ends before its DATA line")
        text = line.decode("ascii", errors="replace").strip()
        if not text or text.startswith("#"):
            continue
        key, *values = text.split()
        if key.upper() not in _PCD_HEADER_KEYS:
            raise InputError(f"{path}: unknown PCD header line {text!r}; expected keys {', '.join(_PCD_HEADER_KEYS)}")
        header[key.upper()] = values
        if key.upper() == "DATA":
            return header


def _pcd_dtype(header: dict[str, list[str]], path: Path) -> np.dtype:
    fields = header.get("FIELDS", [])
    sizes, types = header.get("SIZE", []), header.get("TYPE", [])
    counts = header.get("COUNT", ["1"] * len(fields))
    if not fields or not (len(fields) == len(sizes) == len(types) == len(counts)):
        raise InputError(f"{path}: PCD FIELDS/SIZE/TYPE/COUNT disagree in length: {fields}, {sizes}, {types}, {counts}")
    parts = []
    for name, size, kind, count in zip(fields, sizes, types, counts):
        code = _PCD_TYPES.get((kind.upper(), int(size)))
        if code is None:
            raise InputError(f"{path}: PCD field {name!r} has unsupported TYPE {kind} SIZE {size}")
        parts.append((name, code, (int(count),)) if int(count) > 1 else (name, code))
    names = [p[0] for p in parts]
    if len(set(names)) != len(names):  # e.g. several "_" padding fields
        parts = [(f"{p[0]}__{i}",) + tuple(p[1:]) if names.count(p[0]) > 1 else p for i, p in enumerate(parts)]
    return np.dtype(parts)


def read_pcd(path: str | Path) -> np.ndarray:
    """x y z [intensity] of a PCD file (DATA ascii or binary; binary_compressed through pypcd4)."""
    path = Path(path)
    with open(path, "rb") as fh:
        header = _pcd_header(fh, path)
        body = fh.read()
    data_kind = header["DATA"][0].lower() if header["DATA"] else ""
    dtype = _pcd_dtype(header, path)
    points = int(header.get("POINTS", [0])[0]) if "POINTS" in header else (
        int(header.get("WIDTH", ["0"])[0]) * int(header.get("HEIGHT", ["1"])[0]))
    if data_kind == "ascii":
        values = np.loadtxt(io.StringIO(body.decode("ascii", errors="replace")), dtype=np.float64, ndmin=2)
        per_point = sum(int(np.prod(dtype[name].shape or (1,))) for name in dtype.names)
        if values.size == 0:
            values = values.reshape(0, per_point)
        if values.shape != (points, per_point):
            raise InputError(f"{path}: PCD ascii data: expected {points} rows of {per_point} values, got {values.shape}")
        table = np.zeros(points, dtype)
        col = 0
        for name in dtype.names:
            width = int(np.prod(dtype[name].shape or (1,)))
            table[name] = values[:, col: col + width].reshape(table[name].shape)
            col += width
    elif data_kind == "binary":
        if len(body) < points * dtype.itemsize:
            raise InputError(f"{path}: PCD binary data: expected {points * dtype.itemsize} bytes, got {len(body)}")
        table = np.frombuffer(body, dtype=dtype, count=points)
    elif data_kind == "binary_compressed":
        table = _read_compressed_pcd(path)
    else:
        raise InputError(f"{path}: PCD DATA: expected ascii, binary or binary_compressed, got {data_kind!r}")
    return _xyzi(table, path)


def _read_compressed_pcd(path: Path) -> np.ndarray:
    try:
        from pypcd4 import PointCloud  # optional: pulls pydantic and python-neo-lzf
    except ImportError:
        raise InputError(f"{path}: PCD binary_compressed (LZF) needs the optional package pypcd4 "
                         "(pip install pypcd4), or convert the file to binary") from None
    pc = PointCloud.from_path(str(path))
    return pc.pc_data


def _xyzi(table: np.ndarray, path: Path) -> np.ndarray:
    names = table.dtype.names or ()
    missing = [f for f in ("x", "y", "z") if f not in names]
    if missing:
        raise InputError(f"{path}: PCD fields: expected x, y, z, got {', '.join(names)}")
    columns = [table["x"], table["y"], table["z"]]
    intensity = next((f for f in INTENSITY_FIELDS if f in names), None)
    if intensity is not None:
        columns.append(table[intensity])
    return np.stack([np.asarray(c, np.float32).reshape(-1) for c in columns], axis=1)


def write_pcd(path: str | Path, points: np.ndarray, data: str = "binary") -> None:
    """Write (N,3|4) points as PCD v0.7 with float32 fields x y z [intensity], DATA ascii or binary."""
    pts = np.asarray(points, dtype=np.float32)
    if pts.ndim != 2 or pts.shape[1] not in (3, 4):
        raise InputError(f"write_pcd: expected (N, 3) or (N, 4) points, got {pts.shape}")
    if data not in ("ascii", "binary"):
        raise InputError(f"write_pcd: expected data 'ascii' or 'binary', got {data!r}")
    fields = ["x", "y", "z", "intensity"][: pts.shape[1]]
    k, n = len(fields), pts.shape[0]
    header = (
        f"# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS {' '.join(fields)}\n"
        f"SIZE {' '.join(['4'] * k)}\nTYPE {' '.join(['F'] * k)}\nCOUNT {' '.join(['1'] * k)}\n"
        f"WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA {data}\n"
    )
    with open(path, "wb") as fh:
        fh.write(header.encode("ascii"))
        if data == "ascii":
            buf = io.StringIO()
            np.savetxt(buf, pts, fmt="%.9g")
            fh.write(buf.getvalue().encode("ascii"))
        else:
            fh.write(pts.astype("<f4").tobytes())
