"""``import pymoorfem.moordyn`` (what a host loads first) does not pull in the heavy optional modules: they are
imported where a file or a call needs them (the catenary start at Create, a 3-D seabed, water kinematics,
the coupled-stiffness extensions, plots, clusters, FMUs)."""
import subprocess
import sys

import pytest

HEAVY = ("scipy.optimize", "scipy.sparse", "scipy.linalg", "numba", "matplotlib", "dask", "fmpy")


def _imported_after(statement: str) -> list[str]:
    code = f"import sys\n{statement}\nprint(' '.join(m for m in {HEAVY!r} if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    return out.split()


def test_import_moordyn_leaves_the_heavy_modules_out():
    assert _imported_after("import pymoorfem.moordyn") == []


@pytest.mark.parametrize("statement, module", [
    ("from pymoorfem.physics.catenary import solve_catenary; solve_catenary(400.0, 100.0, 450.0, 500.0, 5e8)",
     "scipy.optimize"),
])
def test_the_lazy_import_happens_where_it_is_needed(statement, module):
    """The lazy import is real: the call that needs the module imports it (and works)."""
    assert module in _imported_after("import pymoorfem.moordyn\n" + statement)
