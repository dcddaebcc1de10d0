"""Quantisation-aware fine-tuning of the conv stems (``TrainConfig.qat_stem``).

The exporter's ``static_full`` and ``mixed`` INT8 modes run every patch-embedding conv as
onnxruntime's ``QLinearConv``: weights S8 symmetric per output channel, the conv's input and output
U8 per tensor over their calibrated min/max (docs/int8_findings.md). On a VNNI CPU that makes the
mesh graphs 1.8-2.3x faster than FP32 against 1.3-1.4x with the convs in float. Here each stem conv
rounds as onnxruntime will, in the forward pass of training (straight-through gradients), so the
network learns weights that survive it. On the committed default it did not help (session 15): the
30-40 mm that sessions 5 and 13 read as the stem's rounding were root-bin flips of ambiguous crops,
which this fine-tuning leaves as they were; the option stays for a stem whose rounding costs accuracy.

- BatchNorm is folded into the conv before (as the ONNX export folds it) and left as an identity
  (weight 1, bias 0, mean 0, variance 1 - eps): the state-dict keys and the architecture stay the
  plain model's, so a checkpoint fine-tuned this way loads, evaluates and exports like any other.
- Activation ranges follow an exponential moving average of each batch's min and max (0 always
  inside, as onnxruntime's U8 ranges), kept in non-persistent buffers: the exporter calibrates its
  own ranges on held-out crops, as for any checkpoint.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

U8_MIN, U8_MAX = 0, 255
S8_MIN, S8_MAX = -128, 127
RANGE_MOMENTUM = 0.01  # EMA weight of a batch's min/max (torch's MovingAverageMinMaxObserver default)


class RangeObserver(nn.Module):
    """A tensor's running min/max; fake-quantises it to U8 over that range (0 kept inside)."""

    def __init__(self, momentum: float = RANGE_MOMENTUM) -> None:
        super().__init__()
        self.momentum = momentum
        self.register_buffer("lo", torch.zeros(()), persistent=False)
        self.register_buffer("hi", torch.zeros(()), persistent=False)
        self.register_buffer("seen", torch.zeros((), dtype=torch.bool), persistent=False)

    @torch.no_grad()
    def _observe(self, x: torch.Tensor) -> None:
        lo, hi = x.min().clamp(max=0.0), x.max().clamp(min=0.0)
        if not bool(self.seen):
            self.lo.copy_(lo)
            self.hi.copy_(hi)
            self.seen.fill_(True)
        else:
            self.lo.lerp_(lo, self.momentum)
            self.hi.lerp_(hi, self.momentum)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if self.training:
            self._observe(x)
        if not bool(self.seen):
            return x
        scale = ((self.hi - self.lo) / (U8_MAX - U8_MIN)).clamp(min=1e-8).float()
        zero_point = (U8_MIN - self.lo / scale).round().clamp(U8_MIN, U8_MAX).int()
        return torch.fake_quantize_per_tensor_affine(x, scale, zero_point, U8_MIN, U8_MAX)


def fake_quant_weight(weight: torch.Tensor) -> torch.Tensor:
    """S8 symmetric per output channel, as onnxruntime quantises a conv's weight (reduce_range off)."""
    absmax = weight.detach().abs().flatten(1).amax(dim=1)
    scale = (absmax * 2 / (S8_MAX - S8_MIN)).clamp(min=1e-8)
    zero_point = torch.zeros_like(scale, dtype=torch.int32)
    return torch.fake_quantize_per_channel_affine(weight, scale, zero_point, 0, S8_MIN, S8_MAX)


class QuantStemConv(nn.Conv2d):
    """A stem conv that rounds its input, weight and output as ``QLinearConv`` will.

    It shares the original conv's parameters, so the optimiser and the state dict see no change.
    """

    def __init__(self, conv: nn.Conv2d) -> None:
        super().__init__(conv.in_channels, conv.out_channels, conv.kernel_size, stride=conv.stride,
                         padding=conv.padding, dilation=conv.dilation, groups=conv.groups,
                         bias=conv.bias is not None, padding_mode=conv.padding_mode)
        self.weight, self.bias = conv.weight, conv.bias
        self.inp, self.out = RangeObserver(), RangeObserver()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = F.conv2d(self.inp(x), fake_quant_weight(self.weight), self.bias, self.stride, self.padding,
                     self.dilation, self.groups)
        return self.out(y)


class FoldedBatchNorm(nn.BatchNorm2d):
    """A BatchNorm already folded into the conv before it: the identity, its buffers kept for the state dict."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x


@torch.no_grad()
def fold_batch_norm(conv: nn.Conv2d, bn: nn.BatchNorm2d) -> FoldedBatchNorm:
    """Fold ``bn`` (its running statistics) into ``conv`` in place; returns the identity that replaces it."""
    k = bn.weight / torch.sqrt(bn.running_var + bn.eps)
    conv.weight.mul_(k.view(-1, 1, 1, 1))
    bias = conv.bias if conv.bias is not None else torch.zeros_like(bn.running_mean)
    conv.bias = nn.Parameter((bias - bn.running_mean) * k + bn.bias)
    folded = FoldedBatchNorm(bn.num_features, eps=bn.eps, momentum=bn.momentum)
    folded.to(bn.weight.device)
    folded.weight.fill_(1.0)
    folded.bias.zero_()
    folded.running_mean.zero_()
    folded.running_var.fill_(1.0 - bn.eps)
    folded.num_batches_tracked.copy_(bn.num_batches_tracked)
    folded.requires_grad_(False)
    return folded


def stem_sequences(model: nn.Module) -> dict[str, nn.Sequential]:
    """The model's conv stems by module path (``embed.stems.<m>`` or the shared ``embed.stem``)."""
    embed = model.embed
    if not embed.conv_stem:
        raise ValueError(f"qat_stem: expected a conv stem (stem 'conv' or 'cnn'), got stem {model.cfg.stem!r}")
    if embed.shared:
        return {"embed.stem": embed.stem}
    return {f"embed.stems.{m}": s for m, s in embed.stems.items()}


def prepare_qat_stem(model: nn.Module) -> list[str]:
    """Fold each stem's BatchNorms and make its convs round as INT8; returns the convs' module paths.

    Call before the optimiser is built or after: parameters are shared, except the conv biases
    that BatchNorm folding creates where a conv had none (the stems' convs all have biases).
    """
    paths = []
    for name, seq in stem_sequences(model).items():
        for i, layer in enumerate(seq):
            if isinstance(layer, nn.Conv2d):
                nxt = seq[i + 1] if i + 1 < len(seq) else None
                if isinstance(nxt, nn.BatchNorm2d) and not isinstance(nxt, FoldedBatchNorm):
                    seq[i + 1] = fold_batch_norm(layer, nxt)
                seq[i] = QuantStemConv(layer)
                paths.append(f"{name}.{i}")
    return paths
