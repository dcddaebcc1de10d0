"""The ``edgemesh`` command line.

Each subcommand lives in its own module exposing ``add_parser(subparsers)``; the parser's
``func`` runs it. Training-side subcommands are defined in ``edgemesh_export.cli.*`` modules
that import torch only inside their run functions, so ``edgemesh --help`` and the runtime
subcommands work on a torch-free install.
"""

from __future__ import annotations

import argparse
import importlib
import sys

# (module, needs the training extra). Order is the order shown in --help.
SUBCOMMAND_MODULES: tuple[tuple[str, bool], ...] = (
    ("edgemesh.cli.body", False),
    ("edgemesh.cli.alertness", False),
    ("edgemesh.cli.run", False),
    ("edgemesh.cli.bag", False),
    ("edgemesh.cli.triage_score", False),
    ("edgemesh.cli.mesh_score", False),
    ("edgemesh_export.cli.world", True),
    ("edgemesh_export.cli.label", True),
    ("edgemesh_export.cli.train", True),
    ("edgemesh_export.cli.eval", True),
    ("edgemesh_export.cli.export", True),
    ("edgemesh_export.cli.detector", True),
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="edgemesh",
        description="Multimodal human mesh recovery and motor-alertness triage at the edge.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for module_name, _training in SUBCOMMAND_MODULES:
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as exc:  # training package absent from this install
            if module_name.startswith("edgemesh_export") and exc.name and exc.name.startswith("edgemesh_export"):
                continue
            raise
        module.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        result = args.func(args)
    except ModuleNotFoundError as exc:
        if exc.name in {"torch", "onnx", "trimesh", "embreex", "anny", "scipy", "tqdm", "matplotlib"}:
            print(
                f"edgemesh {args.command}: needs the training extra (missing module {exc.name!r}); "
                "install it with: pip install 'edgemesh[export]'",
                file=sys.stderr,
            )
            return 2
        raise
    return int(result or 0)


if __name__ == "__main__":
    sys.exit(main())
