"""Small network building blocks shared by the experts."""
from __future__ import annotations

from torch import nn


def mlp(sizes: list[int], last_relu: bool) -> nn.Sequential:
    """Linear layers ``sizes[0] -> sizes[1] -> ...`` with a ReLU after each, the last one only if ``last_relu``.

    The paper's FC stacks (Sec. 6): "ReLU activation functions are applied after each FC layer except for
    the last layer" of the output heads.
    """
    layers: list[nn.Module] = []
    for n, (a, b) in enumerate(zip(sizes[:-1], sizes[1:])):
        layers.append(nn.Linear(a, b))
        if n < len(sizes) - 2 or last_relu:
            layers.append(nn.ReLU())
    return nn.Sequential(*layers)
