"""Graph simplification of exported graphs with onnxslim (constant folding, shape-op elimination).

The TorchScript tracer writes every ``reshape(b, n, heads, -1)`` of the attention layers as
Shape -> Gather -> Unsqueeze -> Concat chains (the batch axis is symbolic), several hundred small
nodes that onnxruntime's own optimiser leaves in place (the default rgb graph: 1,105 nodes, 464 after
onnxruntime's fusions). onnxslim folds what it can prove constant and removes dead or identity nodes:
1,105 -> 587 nodes, outputs equal to 1e-7, INT8 graphs 5-10 % faster at batch 1-4 on this CPU
(docs/int8_findings.md, session 15). Node names, inputs, outputs, opset and metadata are kept, so
the INT8 step still finds its layers by scope.
"""

from __future__ import annotations

from pathlib import Path

import onnx

from .errors import ExportError


def simplify_graph(path: Path) -> dict:
    """Simplify the graph at ``path`` in place; returns what was done (for the manifest)."""
    import onnxslim

    model = onnx.load(str(path))
    before = len(model.graph.node)
    io = ([i.name for i in model.graph.input], [o.name for o in model.graph.output])
    slim = onnxslim.slim(model)
    got = ([i.name for i in slim.graph.input], [o.name for o in slim.graph.output])
    if got != io:
        raise ExportError(f"{path.name}: onnxslim changed the graph's inputs/outputs from {io} to {got}; "
                          "export with --no-simplify")
    onnx.save(slim, str(path))
    return {"tool": "onnxslim", "version": str(onnxslim.__version__), "nodes_before": before,
            "nodes_after": len(slim.graph.node)}
