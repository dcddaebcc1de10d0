"""``edgemesh body``: inspect the body model and render posed bodies to PNG."""

from __future__ import annotations

import argparse
import sys

import numpy as np

from edgemesh.body.lbs import lbs
from edgemesh.body.model import BodyModel, load_body_model
from edgemesh.body.poses import NAMED_POSES, load_pose
from edgemesh.body.render import VIEW_ROTATIONS, render_mesh, save_png
from edgemesh.errors import EdgemeshError


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("body", help="inspect the SMPL-layout body model, render posed bodies")
    sub = parser.add_subparsers(dest="body_command", metavar="ACTION")
    sub.required = True

    info = sub.add_parser("info", help="counts, provenance, identity and bake errors of a body model")
    info.add_argument("--model", default=None, help="body model .npz/.pkl (default: the bundled open model)")
    info.set_defaults(func=run_info)

    render = sub.add_parser("render", help="pose the body and draw it to a PNG")
    render.add_argument("--pose", required=True,
                        help=f"pose name ({', '.join(NAMED_POSES)}) or a .npy/.npz/.json file of 72 numbers")
    render.add_argument("--betas", type=float, nargs="*", default=[], help="shape coefficients (missing ones are 0)")
    render.add_argument("--model", default=None, help="body model .npz/.pkl (default: the bundled open model)")
    render.add_argument("--out", required=True, help="output PNG path")
    render.add_argument("--size", type=int, default=512, help="image side in pixels")
    render.add_argument("--view", choices=sorted(VIEW_ROTATIONS), default="front", help="orthographic view")
    render.set_defaults(func=run_render)


def describe(model: BodyModel) -> list[str]:
    """Lines printed by ``edgemesh body info``."""
    lines = [
        f"name:      {model.name}",
        f"source:    {model.source}",
        f"licence:   {model.licence}",
        f"identity:  {model.identity}",
        f"vertices:  {model.num_vertices}",
        f"faces:     {model.num_faces}",
        f"joints:    {model.num_joints}",
        f"betas:     {model.num_betas}",
        f"posedirs:  {'yes' if model.posedirs_active else 'none (zero)'}",
    ]
    lines += [f"{key}: {value:.3f}" for key, value in sorted(model.bake_metrics_mm.items())]
    return lines


def run_info(args: argparse.Namespace) -> int:
    try:
        model = load_body_model(args.model)
    except EdgemeshError as exc:
        print(f"edgemesh body info: {exc}", file=sys.stderr)
        return 2
    print("\n".join(describe(model)))
    return 0


def run_render(args: argparse.Namespace) -> int:
    try:
        model = load_body_model(args.model)
        pose = load_pose(args.pose)
        betas = np.asarray(args.betas, dtype=np.float32).reshape(1, -1)
        out = lbs(model, betas, pose[None], return_vertices=True)
        image = render_mesh(out.vertices[0], model.faces, size_px=args.size, view=args.view)
    except (EdgemeshError, ValueError) as exc:
        print(f"edgemesh body render: {exc}", file=sys.stderr)
        return 2
    path = save_png(args.out, image)
    print(f"wrote {path} ({args.size}x{args.size}, pose {args.pose}, model {model.name})")
    return 0
