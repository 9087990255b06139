"""``pymoorfem bench``: a case times only warm code, reports its first run and its accuracy beside its speed."""
import json

import pytest
from numba import njit

from pymoorfem.cli import main
from pymoorfem.studies.bench import CASES, catenary
from pymoorfem.studies.bench_measure import CompileRecord, range_difference


def test_compile_record_names_what_numba_compiles():
    """A kernel compiled inside the block is listed once per compilation, its callee inside its time."""
    @njit
    def inner(x):
        return 2.0 * x

    @njit
    def outer(x):
        return inner(x) + 1.0

    with CompileRecord() as record:
        assert outer(1.5) == 4.0
    assert record.compiled.count(f"{outer.py_func.__module__}.{outer.py_func.__qualname__}") == 1
    assert record.compiled.count(f"{inner.py_func.__module__}.{inner.py_func.__qualname__}") == 1
    assert record.seconds > 0.0
    with CompileRecord() as again:
        outer(2.5)                   # compiled already: nothing to list
    assert again.compiled == [] and again.seconds == 0.0


def test_range_difference_in_percent_of_the_reference_width():
    assert range_difference([9.0, 21.0], [10.0, 20.0]) == {"min_pct": -10.0, "max_pct": 10.0}
    assert range_difference([1.0, 2.0], [3.0, 3.0]) == {"min_pct": None, "max_pct": None}


def test_catenary_bench_is_warm_and_agrees_with_moordyn():
    """6 cycles of the paper's catenary case: nothing compiles while timed, and the fairlead force of
    both models (the same case in the same run) agrees: range within 6 % of MoorDyn's, P_d < 1e-4
    (the paper's Table 4 gives 0.0043 over its last 10 of 20 cycles)."""
    pytest.importorskip("moordyn")
    res = catenary(cycles=6)
    assert res["steps"] == 600 and res["ms_per_step"] > 0 and res["ratio"] > 0
    assert res["compiled_while_timed"] == []
    first = res["first_run"]
    assert first["steps"] == 20 and first["cold_s"] > 0 and first["warm_s"] > 0
    assert set(first) >= {"functions", "compilations", "compile_s", "first_run_overhead_s"}
    acc = res["accuracy"]["fairlead_range_difference_pct_of_range"]
    assert abs(acc["min_pct"]) < 6 and abs(acc["max_pct"]) < 6
    assert res["accuracy"]["fairlead_Pd"] < 1e-4
    lo, hi = res["fairlead_range_N"]
    assert 0.9e6 < lo < 1.1039e6 < hi < 1.3e6   # swinging about the static 1.1039 MN (analytic catenary)


def test_bench_help_documents_every_case(capsys):
    with pytest.raises(SystemExit):
        main(["bench", "--help"])
    text = capsys.readouterr().out
    for name in CASES:
        assert f"  {name} " in text
    assert "first_run" in text and "accuracy" in text


def test_bench_scaling_json(capsys):
    """Two meshes of the catenary case: per-mesh cost and each range against the finer mesh's."""
    assert main(["bench", "scaling", "--elements", "20", "40", "--orders", "2", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["scaling"]
    assert [r["n_elements"] for r in rows] == [20, 40]
    assert rows[1]["range_difference_pct_vs_finest"] == {"min_pct": 0.0, "max_pct": 0.0}
    assert abs(rows[0]["range_difference_pct_vs_finest"]["max_pct"]) < 5
    assert all(r["ms_per_step"] > 0 and r["newton_per_step"] >= 1 for r in rows)
    # each mesh reports its untimed first run: what numba compiled (nothing on this path) and how long
    assert all(r["first_run"]["functions"] == [] and r["first_run"]["cold_s"] > 0 for r in rows)
