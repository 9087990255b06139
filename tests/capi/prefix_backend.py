"""The fake backend, plus a report of which interpreter the library started (for test_discovery)."""
import sys

import fake_backend as _fb
from fake_backend import *  # noqa: F401,F403  (the whole backend contract)


def Create(path):
    sys.stderr.write(f"\nPREFIX {sys.prefix}\nEXECUTABLE {sys.executable}\n")
    return _fb.Create(path)
