"""Whether this CPU has an integer dot-product instruction, and so which graph precision pays.

onnxruntime's INT8 matmuls and convolutions are fast, and exact to the quantised product, only where the CPU
multiplies 8-bit integers into 32-bit sums in one instruction: VNNI (AVX-512 or AVX) or AMX on x86, the dot
product extension (``asimddp``, also ``i8mm``) on ARM, as on a Jetson Orin. With AVX2 alone the x86 kernels
pair ``vpmaddubsw`` products into saturating 16-bit sums: on the 2-core AMD EPYC without AVX-512 of session 19
a matmul of any size ran at FP32's speed (1.04x at 1024^3, ``perf/test_perf_int8_ceiling.py``), 0.2-0.3 % of
its outputs were off the quantised product, and the committed mesh graphs moved 3-8 mm (median per subset,
held-out crops) from FP32 instead of about 1 mm on a VNNI CPU. ``inference.precision: auto`` therefore runs INT8 only where such an
instruction is present.
"""

from __future__ import annotations

import functools
import platform
from pathlib import Path
from typing import NamedTuple

X86_INT8_DOT = ("amx_int8", "avx512_vnni", "avx_vnni")  # /proc/cpuinfo "flags"
ARM_INT8_DOT = ("i8mm", "asimddp")  # /proc/cpuinfo "Features" (aarch64)
CPUINFO = Path("/proc/cpuinfo")


def cpu_flags(cpuinfo: str) -> set[str]:
    """The first processor's ``flags`` (x86) or ``Features`` (ARM) in a /proc/cpuinfo text."""
    for line in cpuinfo.splitlines():
        key, _, value = line.partition(":")
        if key.strip().lower() in ("flags", "features"):
            return set(value.split())
    return set()


def int8_dot_product(cpuinfo: str | None = None, machine: str | None = None) -> str | None:
    """The integer dot-product instruction set of this CPU (e.g. ``avx512_vnni``, ``asimddp``), or None.

    ``cpuinfo`` / ``machine`` default to this machine's /proc/cpuinfo and ``platform.machine()``. On an
    aarch64 without /proc/cpuinfo (macOS), Apple's cores all have the dot product: ``asimddp``.
    """
    machine = (machine or platform.machine()).lower()
    if cpuinfo is None:
        cpuinfo = CPUINFO.read_text() if CPUINFO.is_file() else ""
    flags = cpu_flags(cpuinfo)
    if machine in ("aarch64", "arm64"):
        found = next((f for f in ARM_INT8_DOT if f in flags), None)
        return found or ("asimddp" if not cpuinfo and platform.system() == "Darwin" else None)
    return next((f for f in X86_INT8_DOT if f in flags), None)


@functools.lru_cache(maxsize=1)
def this_cpu_int8_dot_product() -> str | None:
    return int8_dot_product()


class Precision(NamedTuple):
    value: str  # the graphs' precision: fp32 or int8
    why: str  # how it was chosen, for logs and reports
    warning: bool = False  # int8 asked for on a CPU where it saturates: worth a note in the triage report


def resolve_precision(requested: str, dot_product: str | None = ...) -> Precision:
    """The graph precision for an ``inference.precision`` value: ``auto`` picks int8 where the CPU has an integer
    dot product and fp32 elsewhere; ``fp32`` / ``int8`` stay as asked (int8 without one with a warning)."""
    if dot_product is ...:
        dot_product = this_cpu_int8_dot_product()
    if requested == "auto":
        if dot_product:
            return Precision("int8", f"auto: int8, the CPU has an integer dot product ({dot_product})")
        return Precision("fp32", "auto: fp32, the CPU has no integer dot-product instruction (no VNNI / AMX / ARM "
                                 "dot product): INT8 would be no faster and off the quantised result by saturation")
    if requested == "int8" and not dot_product:
        return Precision("int8", "int8 as configured, but the CPU has no integer dot-product instruction: expect "
                                 "FP32's speed and several mm more error from saturating u8 x s8 sums (precision: "
                                 "auto avoids it)", warning=True)
    return Precision(requested, f"{requested} as configured")


def int8_scoring_caveat(dot_product: str | None = ...) -> str:
    """A clause for INT8-vs-FP32 failures scored on this CPU: empty where it has an integer dot product."""
    if dot_product is ...:
        dot_product = this_cpu_int8_dot_product()
    if dot_product:
        return ""
    return ("; note: this CPU has no integer dot-product instruction (no VNNI / AMX / ARM dot product), so its "
            "u8 x s8 kernels saturate and INT8 graphs score worse here than where they are meant to run: "
            "score them on such a CPU")
