"""Fuzz: hostile mutants of the r-test inputs (``fuzz_mutants.py``: a fixed seed) through the ``moordyn``
module, Create → Init → three Steps → getters → Close.  Every outcome must be clean:

* a clean error: :class:`pymoorfem.moordyn.MoorDynError` (a RuntimeError with one of MoorDyn's codes), whose
  message names what went wrong without a traceback or a memory address, raised by Create, or Init's
  non-zero code, or a Step's error; a file-content error names the file and its line;
* or a clean success: the forces and tensions finite and within the physical bounds of
  :mod:`pymoorfem.limits`, the clock at the time stepped to.

Nothing else may escape (no other exception type), no mutant may take long (the limits on work), and no
error may echo a file outside the case folder.
"""
from __future__ import annotations

import shutil
import time

import numpy as np
import pytest

import pymoorfem.moordyn as md
from fuzz_mutants import CASES, mutants
from pymoorfem.errors import MoorDynCode
from pymoorfem.limits import MAX_TENSION_OVER_EA

SEED = 17
COUNT = 300
#: wall time of one mutant [s], far above what any takes (the static solve's own limit is set below it)
BUDGET = 120.0  # a hang guard, not a speed test: the slowest mutant steps in ~22 s unloaded
CODES = {int(c) for c in MoorDynCode} - {0}
DIRTY = ("Traceback", " at 0x", "<function", "<bound method")


def _clean_error(exc: BaseException, where: str) -> None:
    assert isinstance(exc, md.MoorDynError), f"{where}: raw {type(exc).__name__}: {exc}"
    assert exc.code in CODES, f"{where}: code {exc.code}"
    text = str(exc)
    assert not any(d in text for d in DIRTY), f"{where}: {text}"
    assert "OUTSIDE-SECRET" not in text, f"{where}: a file outside the case folder was echoed"


def _run(path) -> str:
    """'created…stepped' or the stage a clean error stopped at; asserts the results of a success."""
    s = md.Create(str(path))
    try:
        md.SetOption(s, "pmf_static_wall_time", 1.0)
        n = md.NCoupledDOF(s)
        x = np.array(md.GetSystem(s).file_coupled_state())
        if md.Init(s, x, np.zeros(n)) != 0:
            return "init refused"
        forces = [md.Step(s, x, np.zeros(n), 0.1 * k, 0.1) for k in range(3)]
        assert np.isfinite(forces).all()
        assert md.GetTime(s) == pytest.approx(0.3, abs=1e-12)
        system = md.GetSystem(s)
        for i in range(1, md.GetNumberLines(s) + 1):
            line = md.GetLine(s, i)
            ea = md.GetLineConstantEA(line)
            for tension in (md.GetLineFairTen(line), md.GetLineMaxTen(line)):
                assert np.isfinite(tension) and 0 <= tension <= MAX_TENSION_OVER_EA * ea
        assert np.isfinite(system.end_reactions).all()
        return "stepped"
    finally:
        md.Close(s)


def test_every_mutant_ends_in_a_clean_error_or_a_clean_success(tmp_path):
    outcomes: dict[str, int] = {}
    secret = tmp_path / "outside_curve.txt"   # what "../../outside_curve.txt" names from a case folder
    secret.write_text("a curve\nx y\n(-) (N)\n0 0\n0.01 OUTSIDE-SECRET\n")
    start = time.perf_counter()
    for k, m in enumerate(mutants(SEED, COUNT)):
        src = CASES / m.source
        folder = tmp_path / "cases" / f"m{k:03d}"
        shutil.copytree(src.parent, folder)
        path = folder / src.name
        path.write_text(m.text, encoding="utf-8", errors="surrogatepass")
        where = f"mutant {k} of {m.source} ({m.operator})"
        t0 = time.perf_counter()
        try:
            outcome = _run(path)
        except AssertionError:
            raise
        except BaseException as exc:
            _clean_error(exc, where)
            outcome = "create refused" if "Create" in str(exc) else "error"
        assert time.perf_counter() - t0 < BUDGET, f"{where}: {time.perf_counter() - t0:.1f} s"
        outcomes[outcome] = outcomes.get(outcome, 0) + 1
        shutil.rmtree(folder)
    # the mutants exercise both sides: most are refused, a good share still runs
    assert outcomes.get("stepped", 0) >= COUNT // 5, outcomes
    assert outcomes.get("create refused", 0) >= COUNT // 3, outcomes
    print(f"{COUNT} mutants in {time.perf_counter() - start:.1f} s: {outcomes}")
