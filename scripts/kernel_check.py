"""Which numerical kernels a machine's torch computes alike with another's: fixed inputs
and weights through predator-prey's CNN and a maze MLP, forward and backward, under
torch's default settings, its deterministic algorithms, and with oneDNN (mkldnn) off,
one sha256 (16 hex) per output. Run it on two machines and compare the lines: a line that
differs names the operation and setting that make runs diverge there.

    python scripts/kernel_check.py
    python scripts/kernel_check.py --variants > results/checks/kernels.txt

The first line is the machine (``runner.io.machine``: CPU, instruction sets, torch's
dispatch level), as every run's ``meta.json`` records it. ``--variants`` runs the check
again in fresh processes with each kernel cap of :data:`VARIANTS` (what a machine with
fewer instruction sets would pick) and times the CNN's forward and backward pass with
oneDNN on and off: on one machine, which lines a cap moves, and what turning oneDNN off
costs."""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import time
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


# environment caps on the kernels torch picks: oneDNN's instruction set, ATen's dispatch
VARIANTS = ["", "ONEDNN_MAX_CPU_ISA=AVX2", "ONEDNN_MAX_CPU_ISA=AVX", "ONEDNN_MAX_CPU_ISA=SSE41",
            "ATEN_CPU_CAPABILITY=default", "ATEN_CPU_CAPABILITY=default ONEDNN_MAX_CPU_ISA=SSE41"]


def timing(repeats: int = 5, calls: int = 50) -> dict:
    """Milliseconds per forward + backward pass of the CNN on its batch, oneDNN on and
    off, alternated ``repeats`` times: the best of each."""
    import torch
    torch.set_num_threads(1)
    _, cnn, obs = nets()[0]
    best = {"default": [], "mkldnn off": []}
    for _ in range(repeats):
        for name in best:
            with setting(name):
                start = time.perf_counter()
                for _ in range(calls):
                    cnn.zero_grad()
                    cnn(obs).square().mean().backward()
                best[name].append((time.perf_counter() - start) / calls * 1000)
    return {k: min(v) for k, v in best.items()}


def variants() -> None:
    for env in VARIANTS:
        extra = dict(kv.split("=", 1) for kv in env.split())
        out = subprocess.run([sys.executable, __file__], env={**os.environ, **extra},
                             capture_output=True, text=True, check=True).stdout
        print(f"== {env or 'as the machine picks'}")
        print("\n".join(out.splitlines()[1:]))
    t = timing()
    print(f"== time per CNN forward + backward (batch of 256, one thread): oneDNN on "
          f"{t['default']:.2f} ms, off {t['mkldnn off']:.2f} ms "
          f"(x{t['mkldnn off'] / t['default']:.2f})")


def main(argv=None) -> list[str]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--variants", action="store_true", help="every kernel cap, and the timing")
    args = ap.parse_args(argv)
    from runner.io import machine
    print(json.dumps(machine()))
    if args.variants:
        variants()
        return []
    lines = check()
    print("\n".join(lines))
    return lines


if __name__ == "__main__":
    main()
