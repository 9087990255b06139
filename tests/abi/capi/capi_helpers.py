"""Helpers of the C ABI tests (kept out of conftest.py, whose module name is not unique).

Every host runs as its own process with a clean environment (no PYTHONPATH / PYTHONHOME): the
library must find its interpreter by itself.  The fake backend (``fake_backend.py`` here) is
selected with ``PYMOORFEM_CAPI_BACKEND=fake_backend`` and found through ``PYMOORFEM_CAPI_PATH``.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path


HERE = Path(__file__).resolve().parent
REPO = HERE.parents[2]
EXAMPLES = REPO / "capi" / "examples"
OC4 = REPO / "r-test-cases" / "OC4Semi_WSt_WavesWN" / "NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"
CATENARY = REPO / "r-test-cases" / "paper_catenary" / "catenary.dat"
OC4_REFINED = REPO / "r-test-cases" / "capi_oc4_refined" / "OC4Semi_MoorDyn_pmf8.dat"
#: a file with a feature the model does not support (a FAST.Farm Turbine<n> point)
UNSUPPORTED = HERE / "unsupported_turbine.txt"
#: Timeout [s] of a host on the real backend: the first Create in a fresh clone compiles numba's
#: kernels (20-40 s on 2 cores) before anything runs.
REAL_TIMEOUT = 900

FAKE_INPUT = """\
# fake backend input: two springs, anchor -> fairlead
k 1000.0
segments 4
dt 0.01
line 10 0 -100   0 0 -10
line -10 0 -100  0 5 -10
"""


def clean_env(**extra) -> dict:
    """The environment of a host process: no Python variables, plus ``extra``."""
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("PYTHON", "PYMOORFEM_")) and k not in ("VIRTUAL_ENV",)}
    env.update({k: str(v) for k, v in extra.items()})
    return env


def fake_env(**extra) -> dict:
    """A clean environment selecting the fake backend (``extra`` may override it)."""
    return clean_env(**{"PYMOORFEM_CAPI_BACKEND": "fake_backend", "PYMOORFEM_CAPI_PATH": HERE, **extra})


def run(cmd, env, cwd=None, timeout=120, check=True) -> subprocess.CompletedProcess:
    proc = subprocess.run([str(c) for c in cmd], env=env, cwd=cwd, capture_output=True,
                          timeout=timeout)
    proc.stdout = proc.stdout.decode(errors="replace")
    proc.stderr = proc.stderr.decode(errors="replace")
    if check and proc.returncode != 0:
        raise AssertionError(f"{cmd} exited with {proc.returncode}\nstdout:\n{proc.stdout}\n"
                             f"stderr:\n{proc.stderr}")
    return proc


def tagged(text: str, tag: str) -> list[list[str]]:
    """The fields after every ``TAG`` in a host's output (MoorDyn's progress output has no newlines)."""
    return [m.split() for m in re.findall(rf"\b{tag} ([^\n]*)", text)]



PYTHON = sys.executable
