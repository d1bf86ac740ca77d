"""Feature extractors a domain's PPO may use instead of SB3's flattening
(``ppo.features_extractor``; a domain sets it in its ``ppo:`` block)."""

from __future__ import annotations

import torch
import torch.nn as nn
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor


class SmallCNN(BaseFeaturesExtractor):
    """Two 3x3 convolutions (16 and 32 channels, padding kept, ReLU) over a (C, H, W)
    grid observation, then one linear layer of ``features_dim`` units: for a grid whose
    channels mark objects (predator-prey's agent, predator and food, 3 x 11 x 11)."""

    def __init__(self, observation_space, features_dim: int = 128):
        super().__init__(observation_space, features_dim)
        c, h, w = observation_space.shape
        self.conv = nn.Sequential(nn.Conv2d(c, 16, 3, padding=1), nn.ReLU(),
                                  nn.Conv2d(16, 32, 3, padding=1), nn.ReLU(), nn.Flatten())
        self.head = nn.Sequential(nn.Linear(32 * h * w, features_dim), nn.ReLU())

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.head(self.conv(obs))


FEATURES = {"small_cnn": SmallCNN}
