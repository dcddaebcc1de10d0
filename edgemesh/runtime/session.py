"""onnxruntime sessions built from the runtime config (threads, providers in order of preference)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import onnxruntime as ort

from edgemesh.runtime.config import InferenceConfig, resolve_providers


def session_options(config: InferenceConfig) -> ort.SessionOptions:
    """Thread counts and full graph optimisation for one session."""
    options = ort.SessionOptions()
    options.intra_op_num_threads = config.intra_op_threads
    options.inter_op_num_threads = config.inter_op_threads
    options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    apply_spinning(options, config.allow_spinning)
    return options


def apply_spinning(options: ort.SessionOptions, allow: bool) -> None:
    """Let (or stop) the intra- and inter-op worker threads busy-wait between runs."""
    flag = "1" if allow else "0"
    options.add_session_config_entry("session.intra_op.allow_spinning", flag)
    options.add_session_config_entry("session.inter_op.allow_spinning", flag)


def limit_blas_threads(threads: int) -> str | None:
    """Cap numpy's BLAS threads process-wide (``threadpoolctl``, optional); a note when it cannot be done."""
    if threads == 0:
        return None
    try:
        from threadpoolctl import threadpool_limits  # optional: not a runtime dependency
    except ModuleNotFoundError:
        return (f"inference.blas_threads {threads}: threadpoolctl is not installed, numpy's BLAS threads are left "
                f"as they are (set OPENBLAS_NUM_THREADS={threads} before starting instead)")
    threadpool_limits(limits=threads, user_api="blas")
    return None


def provider_list(config: InferenceConfig, available: list[str] | None = None) -> list[Any]:
    """Providers with their options, as ``InferenceSession(providers=...)`` takes them."""
    out: list[Any] = []
    for name in resolve_providers(config.execution_providers, available):
        if name == "TensorrtExecutionProvider":
            # int8 graphs are explicit QDQ, which TensorRT honours without its own calibration.
            opts: dict[str, Any] = {"trt_fp16_enable": config.tensorrt_fp16, "trt_int8_enable": False}
            if config.tensorrt_cache_dir:
                cache = Path(config.tensorrt_cache_dir).expanduser()
                cache.mkdir(parents=True, exist_ok=True)
                opts.update(trt_engine_cache_enable=True, trt_engine_cache_path=str(cache))
            out.append((name, opts))
        else:
            out.append(name)
    return out


def create_session(model: str | Path | bytes, config: InferenceConfig) -> ort.InferenceSession:
    """An InferenceSession over a model file (or serialised bytes) with ``config``'s settings."""
    source = model if isinstance(model, bytes) else str(model)
    return ort.InferenceSession(source, sess_options=session_options(config), providers=provider_list(config))
