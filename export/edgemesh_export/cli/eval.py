"""``edgemesh eval CKPT --data DIR``: MPJPE / PA-MPJPE tables per modality subset, day and night."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from edgemesh_export.model.config import ROOT_READOUTS

FIGURE_SAMPLES = 6  # crops drawn in meshes.png


def _named_path(text: str) -> tuple[str, Path]:
    name, sep, path = text.partition("=")
    if not sep or not name or not path:
        raise argparse.ArgumentTypeError(f"expected NAME=PATH (e.g. rgb-only=runs/tiny_rgb/ckpt.pt), got {text!r}")
    return name, Path(path)


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "eval",
        help="score a checkpoint (and baselines) per modality subset, day and night",
        description=("Score ckpt.pt on the held-out split for every modality subset it was trained for, "
                     "split by day and night; print tables like thesis Tables 5.1/5.2 and write "
                     "OUT/results.md, OUT/results.json and OUT/meshes.png."),
    )
    parser.add_argument("checkpoint", type=Path, help="the model's ckpt.pt")
    parser.add_argument("--data", type=Path, required=True, help="world samples folder (DIR/test/shard_*.npz)")
    parser.add_argument("--out", type=Path, default=None, help="output folder (default: beside the checkpoint, eval/)")
    parser.add_argument("--name", default="multimodal", help="row name of the checkpoint in the tables")
    parser.add_argument("--baseline", type=_named_path, action="append", default=[], metavar="NAME=PATH",
                        help="another checkpoint to score alongside (repeatable), e.g. rgb-only=runs/tiny_rgb/ckpt.pt")
    parser.add_argument("--split", default="test", choices=("train", "val", "test"))
    parser.add_argument("--body-model", type=Path, default=None, help="body model file (default: bundled)")
    parser.add_argument("--batch-size", type=int, default=64)
    parser.add_argument("--max-samples", type=int, default=None, help="score at most this many samples")
    parser.add_argument("--device", default="auto", help="auto, cpu or cuda")
    parser.add_argument("--threads", type=int, default=2, help="torch threads")
    parser.add_argument("--root-readout", default="auto", choices=ROOT_READOUTS,
                        help="root-bin models: the likeliest bin (argmax) or the bin of least expected joint "
                             "error (min_risk; auto picks it for root-bin models)")
    parser.set_defaults(func=run)
    return parser


def run(args: argparse.Namespace) -> int:
    import json

    import numpy as np
    import torch

    from edgemesh.body import load_body_model
    from edgemesh_export.body.lbs_torch import TorchBodyModel
    from edgemesh_export.evaluate.figure import mesh_figure
    from edgemesh_export.evaluate.runner import evaluate_all, load_models
    from edgemesh_export.evaluate.tables import findings, markdown_report
    from edgemesh_export.train.dataset import ShardDataset
    from edgemesh.vision.normalise import Normalisation

    torch.set_num_threads(args.threads)
    device = torch.device("cuda" if args.device == "auto" and torch.cuda.is_available() else
                          ("cpu" if args.device == "auto" else args.device))
    paths = {args.name: args.checkpoint, **dict(args.baseline)}
    try:
        missing = [str(p) for p in paths.values() if not p.is_file()]
        if missing:
            raise FileNotFoundError(f"checkpoint: expected a file at {', '.join(missing)}")
        body = load_body_model(args.body_model)
        models = load_models(paths, body, device, args.root_readout)
    except (FileNotFoundError, ValueError) as exc:
        print(f"edgemesh eval: error: {exc}", file=sys.stderr)
        return 2
    doc = evaluate_all(models, args.data, args.split, body, args.batch_size, device, args.max_samples)
    rgb_baseline = next((m.name for m in models[1:] if m.modalities == ("rgb",)), None)
    doc["findings"] = findings(doc, args.name, rgb_baseline)
    report = markdown_report(doc, doc["findings"])
    out = args.out or args.checkpoint.parent / "eval"
    out.mkdir(parents=True, exist_ok=True)
    (out / "results.json").write_text(json.dumps(doc, indent=2))
    (out / "results.md").write_text(report)
    main = models[0]
    norm = Normalisation.from_dict(main.ckpt["normalisation"])
    dataset = ShardDataset(args.data, args.split, norm, args.max_samples)
    picks = np.linspace(0, len(dataset) - 1, min(FIGURE_SAMPLES, len(dataset))).round().astype(int)
    allowed = np.array([m in main.modalities for m in ("rgb", "lidar", "ir")])
    mesh_figure(main.model, dataset, picks, TorchBodyModel(body).to(device), norm, out / "meshes.png", device, allowed)
    print(report)
    print(f"wrote {out / 'results.md'}, {out / 'results.json'}, {out / 'meshes.png'}")
    return 0
