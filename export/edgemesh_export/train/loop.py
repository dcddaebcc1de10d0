"""The two-phase training run (thesis 4.3) with HMR 2.0's losses and a discriminator."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch.nn.parallel import DistributedDataParallel
from torch.utils.data import DataLoader
from tqdm import tqdm

from edgemesh.body import load_body_model
from edgemesh.errors import ConfigError
from edgemesh.modality import MODALITIES
from edgemesh.vision.normalise import DEFAULT_NORMALISATION, Normalisation
from edgemesh_export.body.lbs_torch import TorchBodyModel
from edgemesh_export.evaluate.metrics import mpjpe_mm, pa_mpjpe_mm
from edgemesh_export.evaluate.predict import predict, to_device
from edgemesh_export.model.checkpoint import checkpoint_dict, save_checkpoint
from edgemesh_export.model.discriminator import Discriminator
from edgemesh_export.model.losses import discriminator_loss, loss_terms, weighted_total
from edgemesh_export.model.network import MultimodalHMR, build_model
from edgemesh_export.model.root_readout import apply_root_readout
from edgemesh_export.model.sizes import model_config

from .config import TrainConfig
from .crop_jitter import jitter_batch, pad_values
from .dataset import ShardDataset, read_meta
from .distributed import ProcessEnv, all_reduce_mean, setup_process, teardown_process
from .init_weights import init_from_checkpoint
from .qat import prepare_qat_stem
from .root_centres import set_root_centres
from .sampling import ShardOrderSampler, modality_dropout
from .schedule import learning_rate, phase_of
from .state import CKPT_FILE, load_state, save_state

VAL_BATCH = 64  # validation batch size (inference only)


@dataclass
class Run:
    """What one training process holds."""

    cfg: TrainConfig
    env: ProcessEnv
    model: MultimodalHMR
    disc: Discriminator
    opt: torch.optim.Optimizer
    disc_opt: torch.optim.Optimizer
    body: TorchBodyModel
    body_identity: str
    norm: Normalisation
    allowed: torch.Tensor  # (3,) bool: modalities this model may see

    def joints(self, betas: torch.Tensor, rotmat: torch.Tensor) -> torch.Tensor:
        """Body-frame joints (B, 24, 3) of predicted parameters."""
        return self.body(betas, rotmat).joints


def _normalisation(meta: dict, overrides: dict) -> Normalisation:
    """The samples' normalisation (meta.yaml, else the default) with the config's overrides."""
    return Normalisation.from_dict({**meta.get("normalisation", DEFAULT_NORMALISATION.to_dict()), **overrides})


def build_run(cfg: TrainConfig) -> Run:
    env = setup_process(cfg.device, cfg.threads, cfg.seed, cfg.deterministic)
    body_model = load_body_model(cfg.body_model)
    mcfg = model_config(**cfg.model)
    meta = read_meta(cfg.data_dir)
    if "crop_hw" in meta and tuple(meta["crop_hw"]) != mcfg.crop_hw:
        raise ConfigError(f"model crop_hw {list(mcfg.crop_hw)} does not match the samples' crop_hw "
                          f"{meta['crop_hw']} ({cfg.data_dir}/meta.yaml)")
    model = build_model(mcfg)
    copied = init_from_checkpoint(model, cfg.init_checkpoint)["copied"] if cfg.init_checkpoint else []
    if mcfg.root_bins and "root_centres" not in copied:
        set_root_centres(model, cfg.data_dir, cfg.seed)
    apply_root_readout(model, "auto", body_model)  # val metrics with the bin decision eval and export use
                                                   # (a resumed run's centres are the same: fitted seeded)
    if cfg.qat_stem:
        convs = prepare_qat_stem(model)
        if env.is_main:
            tqdm.write(f"qat_stem: {len(convs)} stem convs round as INT8 in training (BatchNorm folded)")
    model.to(env.device)
    disc = Discriminator(num_betas=mcfg.num_betas).to(env.device)
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    disc_opt = torch.optim.AdamW(disc.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    allowed = torch.tensor([m.value in cfg.modalities for m in MODALITIES], device=env.device)
    return Run(cfg, env, model, disc, opt, disc_opt, TorchBodyModel(body_model).to(env.device),
               body_model.identity, _normalisation(meta, cfg.normalisation), allowed)


def forward(model: torch.nn.Module, batch: dict[str, torch.Tensor], presence: torch.Tensor, autocast: str,
            device_type: str) -> dict[str, torch.Tensor]:
    """The network's outputs on ``batch``, float32; the pass runs under bfloat16 autocast when
    ``autocast`` is "bf16" (the losses, the optimiser and the weights stay float32)."""
    if autocast == "off":
        return model(batch["rgb"], batch["lidar"], batch["ir"], presence)
    with torch.autocast(device_type=device_type, dtype=torch.bfloat16):
        out = model(batch["rgb"], batch["lidar"], batch["ir"], presence)
    return {k: v.float() if torch.is_tensor(v) and v.is_floating_point() else v for k, v in out.items()}


def warn_slow_autocast(cfg: TrainConfig, env: ProcessEnv) -> None:
    """bf16 autocast on a CPU without native bf16 (AVX-512 BF16 / AMX) is emulated: say so."""
    if cfg.autocast == "bf16" and env.device.type == "cpu" and not torch.ops.mkldnn._is_mkldnn_bf16_supported():
        tqdm.write("autocast bf16: this CPU has no native bfloat16 (AVX-512 BF16 / AMX); "
                   "steps will likely be slower than with autocast: off")


def _wrap(module: torch.nn.Module, env: ProcessEnv) -> torch.nn.Module:
    """DDP over the parameters that train in this phase (rebuilt when the phase changes)."""
    if not env.distributed:
        return module
    return DistributedDataParallel(module, device_ids=[env.device.index] if env.device.type == "cuda" else None)


def train_epoch(run: Run, loader: DataLoader, epoch: int, steps_done_in_phase: int,
                steps_in_phase: int) -> dict[str, float]:
    cfg, env = run.cfg, run.env
    phase = phase_of(epoch, cfg.phase1_epochs)
    run.model.head.requires_grad_(phase == 2)
    model, disc = _wrap(run.model, env), _wrap(run.disc, env)
    model.train()
    disc.train()
    peak = cfg.lr if phase == 1 else cfg.lr_phase2
    gen = torch.Generator().manual_seed(cfg.seed * 1_000_003 + epoch * 7919 + env.rank)
    use_adv = cfg.loss.adversarial > 0
    jitter = cfg.crop_jitter_scale > 0 or cfg.crop_jitter_shift > 0
    pads = pad_values(run.norm) if jitter else None
    sums: dict[str, float] = {}
    lr = 0.0
    bar = tqdm(loader, desc=f"epoch {epoch + 1}/{cfg.epochs} phase {phase}", disable=not env.is_main,
               leave=False)
    for i, batch in enumerate(bar):
        lr = learning_rate(steps_done_in_phase + i, steps_in_phase, peak, cfg.warmup_steps, cfg.min_lr_ratio)
        for group in run.opt.param_groups + run.disc_opt.param_groups:
            group["lr"] = lr
        if jitter:
            batch = jitter_batch(batch, cfg.crop_jitter_scale, cfg.crop_jitter_shift, pads, gen)
        batch = to_device(batch, env.device)
        available = (batch["available"] & run.allowed[None]).cpu()
        presence = modality_dropout(available, cfg.modality_dropout_p, gen).to(env.device)
        out = forward(model, batch, presence, cfg.autocast, env.device.type)
        # The generator term uses the bare discriminator with its weights frozen: no DDP hooks, no grads.
        run.disc.requires_grad_(False)
        terms = loss_terms(out, batch, run.joints, run.model.cfg.focal_px, run.model.cfg.crop_hw,
                           run.disc if use_adv else None)
        run.disc.requires_grad_(True)
        loss = weighted_total(terms, cfg.loss)
        if not torch.isfinite(loss):
            raise FloatingPointError(f"epoch {epoch + 1} step {i}: loss is {loss.item()}, terms "
                                     f"{ {k: float(v) for k, v in terms.items()} }")
        run.opt.zero_grad(set_to_none=True)
        loss.backward()
        if cfg.grad_clip > 0:
            torch.nn.utils.clip_grad_norm_([p for p in run.model.parameters() if p.requires_grad], cfg.grad_clip)
        run.opt.step()
        if use_adv:
            d_loss = discriminator_loss(disc, out["pred_rotmat"], out["pred_betas"], batch["rotmat"], batch["betas"])
            run.disc_opt.zero_grad(set_to_none=True)
            (cfg.loss.scale * cfg.loss.adversarial * d_loss).backward()
            run.disc_opt.step()
            terms["discriminator"] = d_loss
        terms["loss"] = loss
        for k, v in terms.items():
            sums[k] = sums.get(k, 0.0) + float(v.detach())
        shown = {"loss": loss, "kp3d": terms["keypoints_3d"]} | {
            name: terms[k] for name, k in (("bin", "root_bin"), ("risk", "root_risk"), ("heading", "aux_heading"))
            if k in terms}
        bar.set_postfix({k: f"{v.item():.3f}" for k, v in shown.items()})
    n = max(1, len(loader))
    means = {f"train_{k}": v / n for k, v in sums.items()}
    return all_reduce_mean(means, env) | {"lr": lr, "phase": float(phase)}


def validate(run: Run, dataset: ShardDataset) -> dict[str, float]:
    """Val MPJPE / PA-MPJPE (24 joints, mm) with each sample's available modalities."""
    idx = np.arange(len(dataset))
    res = predict(run.model, dataset, idx, run.joints, None, VAL_BATCH, run.env.device,
                  allowed=run.allowed.cpu().numpy())
    return {"val_mpjpe_24": float(mpjpe_mm(res["pred_joints"], res["gt_joints_cam"]).mean()),
            "val_pa_mpjpe_24": float(pa_mpjpe_mm(res["pred_joints"], res["gt_joints_cam"]).mean())}


def train(cfg: TrainConfig, out_dir: str | Path, resume: bool = False, command: str = "",
          stop_after: int | None = None) -> Path:
    """Train per ``cfg`` into ``out_dir`` (state.pt and ckpt.pt each epoch); returns ckpt.pt's path.

    ``resume``: continue from ``out_dir/state.pt`` (same config); the result equals a straight
    run. ``stop_after``: train at most this many epochs in this call (time-sliced runs).
    """
    out_dir = Path(out_dir)
    run = build_run(cfg)
    env = run.env
    warn_slow_autocast(cfg, env)
    out_dir.mkdir(parents=True, exist_ok=True)
    start_epoch, metrics, elapsed = 0, [], 0.0
    state = load_state(out_dir, cfg.to_dict()) if resume else None
    if state is not None:
        run.model.load_state_dict(state["model"])
        run.disc.load_state_dict(state["disc"])
        run.opt.load_state_dict(state["opt"])
        run.disc_opt.load_state_dict(state["disc_opt"])
        start_epoch, metrics, elapsed = state["epoch"] + 1, list(state["metrics"]), state["elapsed_s"]
    allowed = run.allowed.cpu().numpy()
    train_ds = ShardDataset(cfg.data_dir, "train", run.norm, cfg.max_train_samples, allowed)
    val_ds = ShardDataset(cfg.data_dir, "val", run.norm, cfg.max_val_samples, allowed)
    sampler = ShardOrderSampler(train_ds.rows[:, 0], cfg.seed, True, env.rank, env.world_size)
    loader = DataLoader(train_ds, batch_size=cfg.batch_size, sampler=sampler, num_workers=cfg.num_workers,
                        drop_last=True)
    steps = len(loader)
    end_epoch = cfg.epochs if stop_after is None else min(cfg.epochs, start_epoch + stop_after)
    for epoch in range(start_epoch, end_epoch):
        t0 = time.perf_counter()
        sampler.set_epoch(epoch)
        phase = phase_of(epoch, cfg.phase1_epochs)
        first = 0 if phase == 1 else cfg.phase1_epochs
        last = cfg.phase1_epochs if phase == 1 else cfg.epochs
        row = train_epoch(run, loader, epoch, (epoch - first) * steps, (last - first) * steps)
        row |= validate(run, val_ds) | {"epoch": float(epoch + 1)}
        elapsed += time.perf_counter() - t0
        row["elapsed_s"] = elapsed
        metrics.append(row)
        if env.is_main:
            tqdm.write(f"epoch {epoch + 1}/{cfg.epochs} phase {phase}: loss {row.get('train_loss', 0):.4f} "
                       f"val MPJPE {row['val_mpjpe_24']:.1f} mm PA {row['val_pa_mpjpe_24']:.1f} mm "
                       f"({elapsed:.0f} s)")
            save_checkpoint(out_dir / CKPT_FILE, checkpoint_dict(
                run.model, body_model_identity=run.body_identity, normalisation=run.norm,
                modalities=cfg.modalities, metrics=metrics, seed=cfg.seed, command=command,
                train_config=cfg.to_dict(), elapsed_s=elapsed))
            save_state(out_dir, model=run.model, disc=run.disc, opt=run.opt, disc_opt=run.disc_opt,
                       epoch=epoch, metrics=metrics, elapsed_s=elapsed, config=cfg.to_dict())
    teardown_process(env)
    return out_dir / CKPT_FILE
