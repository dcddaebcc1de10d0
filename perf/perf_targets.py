"""Issue 7's targets: the goal beyond the asserted budgets, judged pass/miss in perf/README.md.

These are not thresholds of the runtime (those live in the runtime config): they are what the
report holds the measured figures against. Each is (value, direction, what it is).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Target:
    name: str
    value: float
    at_least: bool  # True: the figure must reach value; False: stay at or under it
    unit: str
    what: str

    def met(self, figure: float) -> bool:
        return figure >= self.value if self.at_least else figure <= self.value


TARGETS = {t.name: t for t in (
    Target("fps_1_person", 30.0, True, "FPS", "one person end to end, INT8 where the CPU has VNNI (demo frame loop)"),
    Target("fps_4_people", 10.0, True, "FPS", "four people end to end, INT8 where the CPU has VNNI (demo frame loop)"),
    Target("int8_vs_fp32", 1.8, True, "x", "INT8 graph speed-up over FP32 (same subset and batch)"),
    Target("ort_vs_torch", 2.0, True, "x", "onnxruntime FP32 speed-up over PyTorch eager, same weights"),
    Target("hmr2_per_crop", 100.0, True, "x", "cheaper per crop than the hmr2 size (HMR 2.0 ViT-H)"),
    Target("rss_mb", 400.0, False, "MB", "peak RSS of `edgemesh run` on the demo"),
    Target("cold_start_s", 2.0, False, "s", "cold start: interpreter, imports, every graph loaded"),
)}
