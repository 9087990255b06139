"""The fake backend, plus a report of which interpreter the library started (for test_discovery)."""
import sys

import fake_backend


def Create(path):
    sys.stderr.write(f"\nPREFIX {sys.prefix}\nEXECUTABLE {sys.executable}\n")
    return fake_backend.Create(path)


def __getattr__(name):
    """Every other function of the backend contract is the fake backend's."""
    return getattr(fake_backend, name)
