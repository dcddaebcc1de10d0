"""``edgemesh export``: one ONNX graph per modality subset (FP32, and INT8 for the unifier).

    from edgemesh_export.exporter import ExportOptions, export_checkpoint, check_export_dir
    out_dir = export_checkpoint(ExportOptions(checkpoint="runs/tiny/ckpt.pt", int8=True,
                                              calibration="data/samples"))
    report = check_export_dir(out_dir)
"""

from .errors import ExportError
from .options import ExportOptions

__all__ = ["ExportError", "ExportOptions", "export_checkpoint", "check_export_dir"]


def __getattr__(name: str):  # torch-heavy entry points load on first use
    if name == "export_checkpoint":
        from .export import export_checkpoint
        return export_checkpoint
    if name == "check_export_dir":
        from .check import check_export_dir
        return check_export_dir
    raise AttributeError(name)
