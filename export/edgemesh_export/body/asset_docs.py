"""The text files shipped beside the baked body model: licence, credit, bake report."""

from __future__ import annotations

from importlib.metadata import distribution, version
from pathlib import Path
from typing import TYPE_CHECKING, Mapping

import numpy as np

if TYPE_CHECKING:
    from edgemesh_export.body.bake_anny import BakeConfig
    from edgemesh_export.body.bake_check import BakeError

CREDIT_LINE = ("Derived from Anny (NAVER LABS, Apache-2.0) and MakeHuman/MPFB2 assets "
               "(CC0 1.0).")


def apache_licence_text() -> str:
    """The Apache-2.0 licence shipped in anny's wheel (its dist-info `licenses/LICENSE`)."""
    dist = distribution("anny")
    for f in dist.files or []:
        if f.name == "LICENSE" and "licenses" in f.parts:
            text = f.read_text()
            if "Apache License" in text:
                return text
    raise FileNotFoundError("anny's dist-info: expected licenses/LICENSE with the Apache "
                            "licence, found none")


def cc0_text() -> str:
    """The CC0 1.0 text anny ships with the MakeHuman/MPFB2 data."""
    import anny.paths

    return (anny.paths.get_anny_root_dir() / "data" / "mpfb2" / "LICENSE.md").read_text()


def licence_file() -> str:
    return (
        "The body model anny_smpl.npz in this folder is derived from Anny and its data.\n"
        f"{CREDIT_LINE}\n\n"
        "Anny's code and model are under the Apache License 2.0 (text 1 below). The "
        "MakeHuman/MPFB2 assets it is built from are dedicated to the public domain under "
        "CC0 1.0 (text 2 below).\n\n"
        f"=== 1. Apache License 2.0 (from the anny {version('anny')} wheel) ===\n\n"
        f"{apache_licence_text()}\n\n"
        "=== 2. CC0 1.0 Universal (MakeHuman/MPFB2 assets, as shipped in the anny wheel) ===\n\n"
        f"{cc0_text()}\n"
    )


def credit_file(cfg: "BakeConfig", command: str) -> str:
    return (
        "# Credit: edgemesh's open SMPL-layout body model\n\n"
        f"`anny_smpl.npz` is {CREDIT_LINE[0].lower()}{CREDIT_LINE[1:]}\n"
        "Licences: `LICENSE-anny.txt` in this folder (Apache-2.0 text and the CC0 1.0 notice).\n\n"
        "It is not SMPL: it only shares SMPL's layout (24 joints, key names, T-pose at zero "
        "pose, Y up, facing +Z) and was made without any SMPL data.\n\n"
        "## How it was produced\n\n"
        f"```\n{command}\n```\n\n"
        f"Seed {cfg.seed}, {cfg.n_phenotypes} adult phenotypes (morphological ages "
        f"{cfg.age_min_years:g}-{cfg.age_max_years:g}), {cfg.n_components} principal "
        f"components, about {cfg.target_vertices} vertices. Code: "
        "`export/edgemesh_export/body/bake_anny.py`.\n"
    )


def report_file(arrays: Mapping[str, np.ndarray], err: "BakeError", cfg: "BakeConfig") -> str:
    v, f = len(arrays["v_template"]), len(arrays["f"])
    ev = arrays["bake_explained_variance"]
    names = ", ".join(str(n) for n in arrays["joint_names"])
    ck = cfg.check
    return (
        "# Bake report: anny_smpl.npz\n\n"
        f"- Vertices V = {v}, faces F = {f}, joints 24: {names}.\n"
        f"- Betas: {cfg.n_components}; explained shape variance {ev.sum() * 100:.2f} % "
        f"(first: {ev[0] * 100:.1f} %). Pose blend shapes: none (`posedirs` absent).\n"
        f"- Source: {arrays['source']}.\n"
        f"- Decimated vertices lie on Anny's mean surface (largest projection "
        f"{float(arrays['bake_decimation_distance_mm_max']):.2f} mm).\n\n"
        "## Error against Anny\n\n"
        "| what | mean (mm) | max (mm) |\n| --- | --- | --- |\n"
        f"| vertices, posed | {err.vertex_err_mean_mm:.2f} | {err.vertex_err_max_mm:.2f} "
        f"(99th percentile {err.vertex_err_p99_mm:.2f}) |\n"
        f"| joints, posed | {err.joint_err_mean_mm:.2f} | {err.joint_err_max_mm:.2f} |\n"
        f"| vertices, zero pose | {err.rest_vertex_err_mean_mm:.2f} | |\n"
        f"| joints, zero pose | {err.rest_joint_err_mean_mm:.2f} | |\n\n"
        f"The worst vertex is mostly skinned to {err.worst_vertex_joint}: the largest errors "
        "are where Anny's A-pose weights blend two bones that the T-pose turned apart "
        "(armpits, shoulders); without pose blend shapes the re-posed rest cannot carry them.\n"
        f"{regressor_note(arrays['J_regressor'])}\n\n"
        "## How it was measured\n\n"
        f"{ck.n_phenotypes} held-out adult phenotypes (seed {ck.seed}) are T-posed by Anny, "
        "carried onto the baked vertices by the bake's barycentric correspondence "
        "(`bake_anny_face`, `bake_anny_barycentric`) and given least-squares betas. Both "
        f"models are posed with the same {ck.n_poses} random poses per phenotype "
        f"({err.n_meshes} meshes; every joint's axis-angle components N(0, "
        f"{ck.pose_std_rad:g}^2) rad, root included): the baked model by SMPL's LBS "
        "(`bake_check.smpl_lbs`, numpy), Anny by its own LBS with each cmu_mb bone moved "
        "by its SMPL joint's rigid motion (merged bones follow their joint). Vertex error: "
        "distance between the baked vertex and the same barycentric point of Anny's posed "
        "mesh; joint error: baked joint (regressed, then posed) against Anny's bone head. "
        "The zero-pose rows isolate the shape-space and regressor error. Re-run with "
        "`pytest -m slow tests/test_bake_anny.py`.\n"
    )


def regressor_note(regressor: np.ndarray) -> str:
    """How much cancellation the joint regressor (J, V) uses."""
    neg = -np.where(regressor < 0, regressor, 0).sum(axis=1)
    gain = np.linalg.norm(regressor, axis=1)
    return (f"J_regressor rows sum to 1 with negative weights (Anny's joints sit on interior "
            f"helper geometry): negative mass per row mean {neg.mean():.1f}, max {neg.max():.1f}; "
            f"L2 norm per row (vertex-noise gain) mean {gain.mean():.2f}, max {gain.max():.2f}. "
            "Use the model's own joints rather than regressing joints from posed meshes.")


def write_docs(out_path: Path, arrays: Mapping[str, np.ndarray], err: "BakeError",
               cfg: "BakeConfig", command: str) -> None:
    folder = out_path.parent
    (folder / "LICENSE-anny.txt").write_text(licence_file())
    (folder / "CREDIT.md").write_text(credit_file(cfg, command))
    (folder / "BAKE_REPORT.md").write_text(report_file(arrays, err, cfg))
