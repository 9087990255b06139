"""Top-level (picklable) functions for the batch-executor tests."""
import os

import numpy as np


def noisy_square(x, seed, marker_dir=None):
    """A pure function of (x, seed); touches a marker file per call when marker_dir is given."""
    if marker_dir is not None:
        open(os.path.join(marker_dir, f"call_{x}_{seed}_{os.getpid()}_{np.random.rand()}"), "w").close()
    rng = np.random.default_rng(seed)
    return {"x": x, "y": float(x * x + rng.normal()), "arr": np.arange(3) * x}
