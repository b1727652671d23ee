"""A box space described by bounds, shape and dtype, as Gymnasium's spaces.Box is, for use where
Gymnasium is not installed (ssmc.gym gives real gymnasium.spaces)."""
import numpy as np


class Box:
    """The set {x : low <= x <= high} of arrays of `shape` and `dtype`."""

    def __init__(self, low, high, shape, dtype=np.float64):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()

    def contains(self, x) -> bool:
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    __contains__ = contains

    def sample(self, rng: np.random.Generator | None = None) -> np.ndarray:
        """Uniform where both bounds are finite, normal where both are infinite, shifted
        exponential where one is (Gymnasium's rule)."""
        rng = rng if rng is not None else np.random.default_rng()
        low, high = self.low, self.high
        out = np.empty(self.shape, dtype=self.dtype)
        both = np.isfinite(low) & np.isfinite(high)
        out[both] = rng.uniform(low[both], high[both])
        neither = ~np.isfinite(low) & ~np.isfinite(high)
        out[neither] = rng.normal(size=int(neither.sum()))
        lower = np.isfinite(low) & ~np.isfinite(high)
        out[lower] = low[lower] + rng.exponential(size=int(lower.sum()))
        upper = ~np.isfinite(low) & np.isfinite(high)
        out[upper] = high[upper] - rng.exponential(size=int(upper.sum()))
        return out

    def __repr__(self) -> str:
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other) -> bool:
        return (isinstance(other, Box) and self.shape == other.shape
                and self.dtype == other.dtype and np.array_equal(self.low, other.low)
                and np.array_equal(self.high, other.high))
