"""How fast this machine is against the one a runtime profile's budgets were set on.

Machines of the same "2-core" kind differ by 3-4x (measured: the frame loop on the demo took 15 ms
on a 2-core Sapphire Rapids and 46-55 ms on a 2-core 2.0 GHz Skylake-class Xeon). A budget asserted
as-is fails on the slow one without any regression, so every limit is scaled by the machine's
speed factor: a fixed calibration workload (no project code, so a change to edgemesh cannot move
it) timed in the same process as the benchmarks, over the profile's
``budget.stages.machine_calibration_ms``. The factor never goes under 1: on a machine at least as
fast as the reference the budgets are asserted unscaled, and a 2x regression still fails
everywhere (the limit is budget x noise margin x factor).

The workload mixes what the frame loop spends its time on: onnxruntime kernels (a 4-block
MLP of the mesh graphs' width on 48 tokens, 2 threads), numpy element-wise and reductions on a
camera-sized array, and interpreter-bound Python (small dicts and lists, as in tracking and
alertness).

``python perf/machine_speed.py`` prints the calibration time and the factor under the profile.
"""

from __future__ import annotations

import functools
import os
import statistics
import time

import numpy as np

ROUNDS = 15  # calibration rounds; the median is taken


def _mlp_graph(width: int = 192, hidden: int = 768, blocks: int = 4) -> bytes:
    import onnx
    from onnx import TensorProto, helper, numpy_helper

    rng = np.random.default_rng(0)
    nodes, inits, x = [], [], "x"
    for b in range(blocks):
        w1 = numpy_helper.from_array((rng.standard_normal((width, hidden)) * 0.05).astype(np.float32), f"w1_{b}")
        w2 = numpy_helper.from_array((rng.standard_normal((hidden, width)) * 0.05).astype(np.float32), f"w2_{b}")
        inits += [w1, w2]
        nodes += [helper.make_node("MatMul", [x, f"w1_{b}"], [f"h_{b}"]),
                  helper.make_node("Relu", [f"h_{b}"], [f"r_{b}"]),
                  helper.make_node("MatMul", [f"r_{b}", f"w2_{b}"], [f"o_{b}"]),
                  helper.make_node("Add", [x, f"o_{b}"], [f"y_{b}"])]
        x = f"y_{b}"
    graph = helper.make_graph(nodes, "calibration_mlp",
                              [helper.make_tensor_value_info("x", TensorProto.FLOAT, [None, width])],
                              [helper.make_tensor_value_info(x, TensorProto.FLOAT, [None, width])], inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 17)])
    model.ir_version = 8
    return model.SerializeToString()


def _onnx_part(session, feed: dict, runs: int = 10) -> None:
    for _ in range(runs):
        session.run(None, feed)


def _numpy_part(image: np.ndarray, runs: int = 1) -> None:
    for _ in range(runs):
        scaled = image * np.float32(1 / 255.0) - np.float32(0.5)
        mask = scaled > 0.1
        float(scaled[mask].sum())
        np.clip(scaled, 0.0, 1.0, out=scaled)
        scaled.mean(axis=(0, 1))


def _python_part(items: int = 20000) -> None:
    book: dict[int, list[float]] = {}
    for i in range(items):
        book.setdefault(i % 37, []).append(i * 0.5)
    sum(len(v) for v in book.values())


@functools.lru_cache(maxsize=1)
def calibration_ms() -> float:
    """Median wall time (ms) of one round of the calibration workload on this machine (cached)."""
    import onnxruntime as ort

    options = ort.SessionOptions()
    options.intra_op_num_threads = 2
    session = ort.InferenceSession(_mlp_graph(), options, providers=["CPUExecutionProvider"])
    feed = {"x": np.random.default_rng(1).standard_normal((48, 192)).astype(np.float32)}
    image = np.random.default_rng(2).integers(0, 256, (240, 320, 3)).astype(np.float32)
    _onnx_part(session, feed, 3), _numpy_part(image, 1), _python_part(500)  # warm-up
    times = []
    for _ in range(ROUNDS):
        start = time.perf_counter()
        _onnx_part(session, feed)
        _numpy_part(image)
        _python_part()
        times.append((time.perf_counter() - start) * 1e3)
    return float(statistics.median(times))


def speed_factor(reference_ms: float | None) -> float:
    """max(1, this machine's calibration time / ``reference_ms``); 1 without a reference, or when
    ``EDGEMESH_PERF_SCALE`` is ``0`` (assert the budgets unscaled)."""
    if reference_ms is None or os.environ.get("EDGEMESH_PERF_SCALE", "1") == "0":
        return 1.0
    return max(1.0, calibration_ms() / reference_ms)


if __name__ == "__main__":
    import sys

    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from perf_helpers import PROFILE, perf_config

    reference = perf_config().budget.stages.machine_calibration_ms
    print(f"calibration workload: {calibration_ms():.2f} ms on this machine; profile {PROFILE} reference "
          f"{reference} ms; speed factor {speed_factor(reference):.2f}")
