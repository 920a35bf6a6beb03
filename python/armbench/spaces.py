"""A minimal Box space with gymnasium's interface (low, high, shape, dtype, sample, contains, seed),
used by armbench.Env when gymnasium is not installed; with gymnasium, Env uses gymnasium.spaces.Box.
"""
from __future__ import annotations

import numpy as np


class Box:
    """The set of float arrays of `shape` with low <= x <= high elementwise (bounds may be +-inf)."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        shape = tuple(shape) if shape is not None else np.shape(low)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), shape).copy()
        if np.any(self.low > self.high):
            raise ValueError("Box: low exceeds high")
        self.shape = shape
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        """Re-seeds sample(); returns [seed] as gymnasium does."""
        self.np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A uniform sample where both bounds are finite, a standard normal where one is not."""
        finite = np.isfinite(self.low) & np.isfinite(self.high)
        x = self.np_random.standard_normal(self.shape)
        x[finite] = self.np_random.uniform(self.low[finite], self.high[finite])
        return np.clip(x, self.low, self.high).astype(self.dtype)

    def contains(self, x) -> bool:
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"
