"""The learned heuristic's U-Net, layer for layer as flight/learned/unet.hpp runs it.

3 levels of two 3x3 convolutions (zero padding, ReLU) with 2x2 max pooling down, nearest x2
upsampling up, skips concatenated after the upsampled channels, and a 1x1 head giving 8 logits
(one per heading, k * 45 deg counter-clockwise from world +x).
"""
import torch
from torch import nn

IN_CHANNELS = 10  # flight/learned/unet.hpp kLearnedInputChannels
HEADINGS = 8


class Block(nn.Module):
    """Two 3x3 convolutions with ReLU; with batch_norm, each convolution is followed by a batch
    normalisation, which training uses and export folds into the convolution's weights."""

    def __init__(self, cin, cout, batch_norm=False):
        super().__init__()
        self.a = nn.Conv2d(cin, cout, 3, padding=1)
        self.b = nn.Conv2d(cout, cout, 3, padding=1)
        self.na = nn.BatchNorm2d(cout) if batch_norm else nn.Identity()
        self.nb = nn.BatchNorm2d(cout) if batch_norm else nn.Identity()

    def forward(self, x):
        return torch.relu(self.nb(self.b(torch.relu(self.na(self.a(x))))))


class UNet3(nn.Module):
    def __init__(self, widths=(8, 16, 32), batch_norm=False):
        super().__init__()
        w0, w1, w2 = widths
        self.widths = tuple(widths)
        self.enc1 = Block(IN_CHANNELS, w0, batch_norm)
        self.enc2 = Block(w0, w1, batch_norm)
        self.mid = Block(w1, w2, batch_norm)
        self.dec2 = Block(w2 + w1, w1, batch_norm)
        self.dec1 = Block(w1 + w0, w0, batch_norm)
        self.head = nn.Conv2d(w0, HEADINGS, 1)

    def forward(self, x):
        pool = nn.functional.max_pool2d
        up = nn.functional.interpolate
        e1 = self.enc1(x)
        e2 = self.enc2(pool(e1, 2))
        m = self.mid(pool(e2, 2))
        d2 = self.dec2(torch.cat([up(m, scale_factor=2, mode="nearest"), e2], dim=1))
        d1 = self.dec1(torch.cat([up(d2, scale_factor=2, mode="nearest"), e1], dim=1))
        return self.head(d1)


# The flight reads the tensors in this order (flight/learned/unet.cpp, unet_conv_specs).
TENSOR_ORDER = [f"{layer}.{part}"
                for layer in ("enc1.a", "enc1.b", "enc2.a", "enc2.b", "mid.a", "mid.b",
                              "dec2.a", "dec2.b", "dec1.a", "dec1.b", "head")
                for part in ("weight", "bias")]


def folded(conv, norm):
    """A convolution's (weight, bias) with the batch normalisation after it folded in (its
    running statistics, as in evaluation): w * g / s and (b - mean) * g / s + beta."""
    w, b = conv.weight.detach().double(), conv.bias.detach().double()
    if isinstance(norm, nn.BatchNorm2d):
        g = norm.weight.detach().double() / torch.sqrt(norm.running_var.double() + norm.eps)
        w = w * g.reshape(-1, 1, 1, 1)
        b = (b - norm.running_mean.double()) * g + norm.bias.detach().double()
    return w.float().numpy(), b.float().numpy()


def tensors_for_export(model):
    """The flight's tensors, in TENSOR_ORDER, each batch normalisation folded in."""
    out = []
    for layer in TENSOR_ORDER[::2]:
        name = layer[:-len(".weight")]
        if name == "head":
            w, b = folded(model.head, None)
        else:
            block, conv = name.split(".")
            part = getattr(model, block)
            w, b = folded(getattr(part, conv), getattr(part, "n" + conv))
        out += [(name + ".weight", w), (name + ".bias", b)]
    return out
