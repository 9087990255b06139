"""Top-level (picklable) functions for the batch-executor tests."""
import os

import numpy as np


def noisy_square(x, seed, marker_dir=None):
    """A pure function of (x, seed); touches a marker file per call when marker_dir is given."""
    if marker_dir is not None:
        open(os.path.join(marker_dir, f"call_{x}_{seed}_{os.getpid()}_{np.random.rand()}"), "w").close()
    rng = np.random.default_rng(seed)
    return {"x": x, "y": float(x * x + rng.normal()), "arr": np.arange(3) * x}


def square_unless_two(x, seed, marker_dir=None):
    """noisy_square, but x = 2 raises (a failing run)."""
    if x == 2:
        raise ValueError(f"no square for x = {x}")
    return noisy_square(x, seed, marker_dir)
