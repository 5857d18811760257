"""The learned heuristic's U-Net, layer for layer as flight/learned/unet.hpp runs it.

3 levels of two 3x3 convolutions (zero padding, ReLU) with 2x2 max pooling down, nearest x2
upsampling up, skips concatenated after the upsampled channels, and a 1x1 head giving 8 logits
(one per heading, k * 45 deg counter-clockwise from world +x).
"""
import torch
from torch import nn

IN_CHANNELS = 8
HEADINGS = 8


class Block(nn.Module):
    def __init__(self, cin, cout):
        super().__init__()
        self.a = nn.Conv2d(cin, cout, 3, padding=1)
        self.b = nn.Conv2d(cout, cout, 3, padding=1)

    def forward(self, x):
        return torch.relu(self.b(torch.relu(self.a(x))))


class UNet3(nn.Module):
    def __init__(self, widths=(8, 16, 32)):
        super().__init__()
        w0, w1, w2 = widths
        self.widths = tuple(widths)
        self.enc1 = Block(IN_CHANNELS, w0)
        self.enc2 = Block(w0, w1)
        self.mid = Block(w1, w2)
        self.dec2 = Block(w2 + w1, w1)
        self.dec1 = Block(w1 + w0, w0)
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


def tensors_for_export(model):
    state = model.state_dict()
    return [(name, state[name].detach().cpu().numpy()) for name in TENSOR_ORDER]
