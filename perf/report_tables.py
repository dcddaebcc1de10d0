"""perf/README.md from pytest-benchmark's JSON: targets judged, stage budgets, ratios, profile (perf/report.py)."""

from __future__ import annotations

import statistics
from typing import Any

from machines import machines_table
from perf_targets import TARGETS

REGENERATE = "python perf/report.py"
SHORT_MODE = "pytest perf --benchmark-max-time=0.05 --benchmark-min-rounds=3"
CEILING_CASE, TOKENS_CASE = "peak 1024x1024x1024", "tokens 48x192x768"  # perf/test_perf_int8_ceiling.py's cases


def _by_name(benchmarks: list[dict]) -> dict[str, dict]:
    return {b["name"]: b for b in benchmarks}


def _extra(benchmarks: list[dict], name: str, key: str) -> float | None:
    b = _by_name(benchmarks).get(name)
    value = None if b is None else b.get("extra_info", {}).get(key)
    return None if value is None else float(value)


def _ratio_cases(benchmarks: list[dict], key: str) -> list[tuple[str, float]]:
    return [(b["extra_info"]["label"], float(b["extra_info"][key])) for b in benchmarks
            if key in b.get("extra_info", {})]


def judge_targets(benchmarks: list[dict]) -> list[dict[str, Any]]:
    """One row per issue target: the figure it is judged on, how it was got, met or missed."""
    rows = []

    def row(name: str, figure: float | None, how: str) -> None:
        t = TARGETS[name]
        verdict = "not measured" if figure is None else ("met" if t.met(figure) else "missed")
        shown = "-" if figure is None else f"{figure:.3g} {t.unit}"
        rows.append({"name": name, "target": f"{'>=' if t.at_least else '<='} {t.value:g} {t.unit}", "what": t.what,
                     "figure": shown, "how": how, "verdict": verdict})

    for people, name in ((1, "fps_1_person"), (4, "fps_4_people")):
        sequential = _extra(benchmarks, f"test_frame_loop_stages[{people}]", "fps")
        overlapped = _extra(benchmarks, f"test_frame_loop_overlapped[{people}]", "fps")
        if overlapped is None:
            row(name, sequential, "1 / median frame time, perf/test_perf_frame_stages.py")
            continue
        name_o = f"test_frame_loop_overlapped[{people}]"
        speedup, one = _extra(benchmarks, name_o, "overlap_speedup"), _extra(benchmarks, name_o, "sequential_fps")
        precision = _by_name(benchmarks)[name_o].get("extra_info", {}).get("mesh_precision", "int8")
        row(name, overlapped, f"mesh graphs {precision} (the profile's `inference.precision` on this CPU); frames / "
            "wall time with the mesh half of each frame overlapped (Pipeline.stream, "
            f"`inference.overlap_frames`, as `edgemesh run` runs), perf/test_perf_frame_overlap.py; one thread in "
            f"the same run {one:.1f} FPS (frames / wall, {speedup:.2f}x less); one thread as 1 / median frame "
            f"{sequential or float('nan'):.1f} FPS (perf/test_perf_frame_stages.py; a median passes over the slow frames)")
    for key, name in (("int8_vs_fp32", "int8_vs_fp32"), ("ort_fp32_vs_torch", "ort_vs_torch")):
        cases = _ratio_cases(benchmarks, key)
        values = [v for _, v in cases]
        how = (f"median of {len(cases)} cases (range {min(values):.2f}-{max(values):.2f}x), "
               "perf/test_perf_ratios.py" if cases else "perf/test_perf_ratios.py")
        row(name, statistics.median(values) if values else None, how)
    _int8_ceiling(benchmarks, next(r for r in rows if r["name"] == "int8_vs_fp32"))
    flops = _extra(benchmarks, "test_hmr2_per_crop", "flops_ratio")
    row("hmr2_per_crop", _extra(benchmarks, "test_hmr2_per_crop", "time_ratio_vs_int8"),
        "hmr2 torch eager ms / default ORT INT8 ms per RGB crop" + (f"; FLOPs ratio {flops:.0f}x" if flops else ""))
    row("rss_mb", _extra(benchmarks, "test_peak_rss_edgemesh_run", "value"), "ru_maxrss of the child, whole demo")
    row("cold_start_s", _extra(benchmarks, "test_cold_start", "value"), "spawn to Pipeline ready, median of 3")
    return rows


def _int8_ceiling(benchmarks: list[dict], int8_row: dict[str, Any]) -> None:
    """Adds to the INT8 target's row what this CPU's integer matmul kernel gives alone (its peak bounds any graph)."""
    peak = _extra(benchmarks, f"test_int8_matmul_ceiling[{CEILING_CASE}]", "int8_kernel_vs_fp32")
    if peak is None:
        return
    tokens = _extra(benchmarks, f"test_int8_matmul_ceiling[{TOKENS_CASE}]", "int8_kernel_vs_fp32")
    int8_row["how"] += (f"; this CPU's INT8 matmul kernel alone: {peak:.2f}x FP32 at 1024^3"
                        + (f", {tokens:.2f}x at the graphs' 48x192x768" if tokens is not None else "")
                        + " (perf/test_perf_int8_ceiling.py)")
    if not TARGETS["int8_vs_fp32"].met(peak):
        int8_row["note"] = f"CPU kernel ceiling {peak:.2f}x"
        int8_row["verdict"] = "missed"
        int8_row["how"] += ": the target is above what this CPU's integer kernels can give"


def _table(header: list[str], rows: list[list[Any]]) -> list[str]:
    return ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + \
           ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]


def _verdict(e: dict) -> str:
    return "within budget" if e["value"] <= e["budget"] else ("within limit" if e["value"] <= e["limit"] else "OVER")


def _budget_rows(benchmarks: list[dict]) -> list[list[Any]]:
    return [[e["label"], f"{e['value']:.3g} {e['unit']}", f"{e['budget']:g}", f"{e['limit']:g}", _verdict(e),
             e["budget_source"]] for e in (b.get("extra_info", {}) for b in benchmarks)
            if "budget" in e and "precision" not in e]


def _graph_rows(benchmarks: list[dict]) -> list[list[Any]]:
    """One row per subset: median ms FP32 / INT8 at batch 1 and 4, INT8 speed-up, worst budget verdict."""
    cells: dict[str, dict] = {}
    for e in (b.get("extra_info", {}) for b in benchmarks):
        if "precision" in e and "value" in e:
            cells.setdefault(e["subset"], {})[(e["precision"], e["batch"])] = e
    rows = []
    for subset, c in cells.items():
        def ms(key):
            return f"{c[key]['value']:.2f}" if key in c else "-"

        def speedup(batch):
            f, i = c.get(("fp32", batch)), c.get(("int8", batch))
            return f"{f['value'] / i['value']:.2f}x" if f and i else "-"

        verdicts = {_verdict(e) for e in c.values()}
        worst = next(v for v in ("OVER", "within limit", "within budget") if v in verdicts)
        rows.append([subset, ms(("fp32", 1)), ms(("int8", 1)), speedup(1), ms(("fp32", 4)), ms(("int8", 4)),
                     speedup(4), worst])
    return rows


def _ratio_rows(benchmarks: list[dict]) -> list[list[Any]]:
    return [[e["label"], f"{e['torch_ms']:.2f}", f"{e['ort_fp32_ms']:.2f}", f"{e['ort_int8_ms']:.2f}",
             f"{e['ort_fp32_vs_torch']:.2f}x", f"{e['int8_vs_fp32']:.2f}x"]
            for e in (b.get("extra_info", {}) for b in benchmarks) if "int8_vs_fp32" in e]


def markdown_report(info: dict, outcome: dict, benchmarks: list[dict], targets: list[dict], profile: dict,
                    plot_name: str, machines: list[dict] | None = None) -> str:
    out = ["# edgemesh performance", "",
           f"Regenerate everything on this page (figures, plot, profile) with `{REGENERATE}`; CI runs the same "
           f"benchmarks in a short mode (`{SHORT_MODE}`, hmr2 left out as `slow`).", "",
           "## Machine", "",
           f"- CPU: {info['cpu']}, {info['logical_cpus']} logical CPUs, INT8-relevant flags: "
           f"{', '.join(info['int8_flags']) or 'none'}; memory {info.get('memory_gb', '?')} GB",
           f"- load average before / after: {' '.join(info['loadavg'])} / {' '.join(info['loadavg_after'])} "
           "(timings are only comparable on an idle machine)",
           f"- speed: perf/machine_speed.py's calibration workload took {info['calibration_ms']:.1f} ms against the "
           f"profile's reference {info['reference_calibration_ms']} ms, so time limits are scaled "
           f"x{info['machine_factor']:.2f} (never below 1)",
           f"- onnxruntime {info['onnxruntime']}, numpy {info['numpy']}, torch {info['torch']}, Python "
           f"{info['python']}, {info['platform']}; run {info.get('date', '')}",
           f"- pytest: {outcome['summary']}", ""]
    out += [f"- {line}" for line in outcome.get("failures", [])]
    out += ["", "## Issue 7 targets", ""]
    out += _table(["target", "goal", "measured", "verdict", "how"],
                  [[t["what"], t["target"], t["figure"], t["verdict"] + (f" ({t['note']})" if t.get("note") else ""),
                    t["how"]] for t in targets])
    if machines:
        out += ["", "## The same targets on every machine measured (perf/machines/*.json)", "",
                "Machines of this kind differ by 2-7x per stage; each row is the latest full run on that CPU.", ""]
        out += machines_table(machines, [t["name"] for t in targets])
    out += ["", "## Stages against the runtime config's budgets", "",
            "Asserted limit = budget x the noise margin (perf/perf_helpers.py `NOISE_MARGIN`) x the machine's speed "
            "factor for times (above); the verdict says `within budget` only for the unscaled budget. Where the config "
            "has no budget for a stage yet the frame budget stands in, as the source column says.", ""]
    out += _table(["benchmark", "median", "budget", "limit", "verdict", "budget from"], _budget_rows(benchmarks))
    graphs = [e for e in (b.get("extra_info", {}) for b in benchmarks) if "precision" in e and "budget" in e]
    if graphs:
        out += ["", f"Mesh graphs (one `session.run`, runtime sessions), median ms; budget {graphs[0]['budget_source']}"
                    " (per batch where per person):", ""]
        out += _table(["subset", "FP32 b1", "INT8 b1", "INT8/FP32 b1", "FP32 b4", "INT8 b4", "INT8/FP32 b4",
                       "budget verdict (worst)"], _graph_rows(benchmarks))
    out += ["", "## Engines on the same weights (round-robin, same threads)", ""]
    out += _table(["case", "torch eager ms", "ORT FP32 ms", "ORT INT8 ms", "ORT/torch", "INT8/FP32"],
                  _ratio_rows(benchmarks))
    hmr2 = _by_name(benchmarks).get("test_hmr2_per_crop", {}).get("extra_info")
    if hmr2:
        out += ["", f"hmr2 size per RGB crop: {hmr2['hmr2_gflops']:.1f} GFLOPs, {hmr2['hmr2_ms']:.0f} ms torch eager "
                    f"(built in {hmr2['hmr2_build_s']:.0f} s); default {hmr2['default_gflops']:.2f} GFLOPs, "
                    f"{hmr2['default_torch_ms']:.2f} ms torch eager, {hmr2['default_int8_ms']:.2f} ms ORT INT8."]
    out += ["", "## Time per stage", "", f"![time per stage]({plot_name})", ""]
    loops = [b["extra_info"] for b in benchmarks if "stage_median_ms" in b.get("extra_info", {})]
    for e in loops:
        out.append(f"- {e['label']} ({e['meshed_per_frame']:.1f} meshed per frame): " +
                   ", ".join(f"{k} {v:.2f}" for k, v in e["stage_median_ms"].items()) + " ms (medians)")
    out += ["", "## Other benchmarks (figures printed by their own files)", ""]
    out += _table(["benchmark", "median ms", "min ms", "rounds"],
                  [[b["name"], f"{b['stats']['median'] * 1e3:.3f}", f"{b['stats']['min'] * 1e3:.3f}",
                    b["stats"]["rounds"]] for b in benchmarks if "budget" not in b.get("extra_info", {})
                   and "int8_vs_fp32" not in b.get("extra_info", {}) and b["name"] != "test_hmr2_per_crop"])
    out += ["", "## Profile of the frame loop", ""]
    if "error" in profile:
        out += ["profile failed:", "", "```", profile["error"], "```"]
    else:
        out += [f"cProfile of `{profile['command'].strip()}` on the demo: {profile['wall_s']:.2f} s wall. Cumulative "
                "seconds per stage: " + ", ".join(f"{k} {v:.2f}" for k, v in
                                                   sorted(profile["stages_cum_s"].items(), key=lambda kv: -kv[1])), ""]
        out += _table(["own s", "share", "cum s", "calls", "function"],
                      [[f"{f['own_s']:.3f}", f"{100 * f['own_share']:.1f}%", f"{f['cum_s']:.3f}", f["calls"],
                        f"`{f['function']}`"] for f in profile["functions"]])
    return "\n".join(out) + "\n"
