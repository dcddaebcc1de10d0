"""A checkpoint whose per-modality stems come from other runs: starting points for multimodal training.

    python -m edgemesh_export.model.merge_stems BASE.pt OUT.pt --stem rgb=RGB_RUN.pt --stem ir=IR_RUN.pt

With separate patch embeddings (``patch_embed: separate``) each modality has its own stem
(``embed.stems.<modality>.*``, or ``embed.projs.<modality>.*`` with the linear stem). A model started from one single-modality run keeps that modality as its
best single one (TRAINING.md, session 13); this writes BASE's checkpoint with the named modalities' stems
(weights and BatchNorm statistics) taken from the runs that learnt them, everything else (blocks, head,
tokens, embeddings, root bins) BASE's. The runs must share the network config apart from what they were
trained on; shapes are checked key by key.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import torch

from edgemesh.errors import ConfigError
from edgemesh.modality import parse_modality

from .checkpoint import read_checkpoint, save_checkpoint


def stem_prefixes(modality: str) -> tuple[str, ...]:
    """Key prefixes of one modality's own patch embedding: its conv/CNN stem, or its linear patch conv."""
    m = parse_modality(modality).value
    return f"embed.stems.{m}.", f"embed.projs.{m}."


def merge_stems(base: dict[str, Any], stems: dict[str, dict[str, Any]], sources: dict[str, str]) -> dict[str, Any]:
    """``base`` checkpoint dict with ``stems[modality]``'s stem tensors in place of its own."""
    state = dict(base["state_dict"])
    for modality, ckpt in stems.items():
        prefixes = stem_prefixes(modality)
        theirs = {k: v for k, v in ckpt["state_dict"].items() if k.startswith(prefixes)}
        ours = {k for k in state if k.startswith(prefixes)}
        if not theirs or set(theirs) != ours:
            raise ConfigError(f"--stem {modality}: expected the keys {prefixes[0]}* or {prefixes[1]}* of the base "
                              f"({len(ours)}), got {len(theirs)} (is patch_embed 'separate' in both?)")
        for k, v in theirs.items():
            if v.shape != state[k].shape:
                raise ConfigError(f"--stem {modality}: {k} is {tuple(v.shape)}, the base's {tuple(state[k].shape)}")
            state[k] = v
    merged = {**base, "state_dict": state}
    merged["merged_stems"] = dict(sources)
    return merged


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m edgemesh_export.model.merge_stems", description=__doc__.split("\n")[0])
    parser.add_argument("base", type=Path, help="checkpoint whose blocks, head and other stems are kept")
    parser.add_argument("out", type=Path)
    parser.add_argument("--stem", action="append", default=[], metavar="MODALITY=CKPT", required=True,
                        help="take MODALITY's stem from CKPT (repeatable)")
    args = parser.parse_args(argv)
    sources = {}
    for item in args.stem:
        modality, sep, path = item.partition("=")
        if not sep or not path:
            parser.error(f"--stem: expected MODALITY=CKPT, got {item!r}")
        sources[parse_modality(modality).value] = path
    base = read_checkpoint(args.base)
    merged = merge_stems(base, {m: read_checkpoint(p) for m, p in sources.items()}, sources)
    save_checkpoint(args.out, merged)
    print(f"merged stems {sorted(sources)} into {args.base} -> {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
