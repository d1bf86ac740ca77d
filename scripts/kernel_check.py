"""Which numerical kernels a machine's torch computes alike with another's: fixed inputs
and weights through predator-prey's CNN and a maze MLP, forward and backward, under
torch's default settings, its deterministic algorithms, and with oneDNN (mkldnn) off,
one sha256 (16 hex) per output. Run it on two machines and compare the lines: a line that
differs names the operation and setting that make runs diverge there.

    python scripts/kernel_check.py

The first line is the machine (``runner.io.machine``: CPU, instruction sets, torch's
dispatch level), as every run's ``meta.json`` records it."""

from __future__ import annotations

import hashlib
import json
from contextlib import contextmanager

import numpy as np


def digest(t) -> str:
    return hashlib.sha256(t.detach().contiguous().numpy().tobytes()).hexdigest()[:16]


@contextmanager
def setting(name: str):
    import torch
    det, mkl = torch.are_deterministic_algorithms_enabled(), torch.backends.mkldnn.enabled
    if name == "deterministic":
        torch.use_deterministic_algorithms(True)
    elif name == "mkldnn off":
        torch.backends.mkldnn.enabled = False
    try:
        yield
    finally:
        torch.use_deterministic_algorithms(det)
        torch.backends.mkldnn.enabled = mkl


def nets():
    """(name, module, input batch): built from fixed seeds."""
    import gymnasium as gym
    import torch
    import torch.nn as nn
    from runner.networks import SmallCNN
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    grid = gym.spaces.Box(0.0, 1.0, (3, 11, 11), np.float32)
    cnn = SmallCNN(grid, features_dim=128)
    obs = torch.as_tensor(rng.integers(0, 2, (256, 3, 11, 11)).astype(np.float32))
    mlp = nn.Sequential(nn.Linear(8, 64), nn.Tanh(), nn.Linear(64, 64), nn.Tanh(), nn.Linear(64, 4))
    x = torch.as_tensor(rng.normal(size=(256, 8)).astype(np.float32))
    return [("cnn", cnn, obs), ("mlp", mlp, x)]


def check(threads: int = 1) -> list[str]:
    import torch
    torch.set_num_threads(threads)
    lines = []
    for name in ("default", "deterministic", "mkldnn off"):
        with setting(name):
            for net, module, batch in nets():
                module.zero_grad()
                out = module(batch)
                out.square().mean().backward()
                grads = torch.cat([p.grad.flatten() for p in module.parameters()])
                lines.append(f"{net:4s} {name:14s} forward {digest(out)} backward {digest(grads)}")
    return lines


def main() -> list[str]:
    from runner.io import machine
    print(json.dumps(machine()))
    lines = check()
    print("\n".join(lines))
    return lines


if __name__ == "__main__":
    main()
