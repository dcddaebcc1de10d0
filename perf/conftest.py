"""Benchmark settings shared by perf/.

BLAS runs single-threaded unless the environment already says otherwise: the calls timed
here are small (one body, one frame), and on a shared 2-core machine a multi-threaded
OpenBLAS turned a 0.5 ms LBS into 16 ms. The variables must be set before numpy loads
OpenBLAS, so this file sets them at import, before any perf module imports numpy.
"""

from __future__ import annotations

import os
import sys
import warnings

BLAS_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
PERF_BLAS_THREADS = "1"  # threads per BLAS call in benchmarks: more only pays for large batches

if "numpy" in sys.modules:
    warnings.warn("perf/conftest.py: numpy was imported before the BLAS thread count could be set", stacklevel=1)
for _name in BLAS_THREAD_VARIABLES:
    os.environ.setdefault(_name, PERF_BLAS_THREADS)


def pytest_report_header() -> list[str]:
    """Also measures the machine speed factor here, before any benchmark's sessions exist."""
    from machine_speed import calibration_ms
    from perf_helpers import machine_factor, perf_config

    reference = perf_config().budget.stages.machine_calibration_ms
    return [f"perf BLAS threads: {', '.join(f'{n}={os.environ[n]}' for n in BLAS_THREAD_VARIABLES)}",
            f"perf machine speed: calibration {calibration_ms():.1f} ms against the profile's {reference} ms: "
            f"time limits x{machine_factor():.2f}"]
