"""pymoorfem: the finite-strain mooring-line model of Agarwal, Sánchez Gómez and Colomés
(GNL-FEM and GNL-ANA) behind MoorDyn's interfaces.

The curated API: ``read`` a MoorDyn file into a Model, build a ``System`` from it (MoorDyn's lines,
points and bodies, solved as one implicit finite-element system), or compose a single line with
``Cable`` + ``LineSolver``. The ``moordyn``-compatible module is :mod:`pymoorfem.moordyn`.
"""
__version__ = "0.1.0"

from .errors import ConvergenceError, InputError, NaNError, PymoorfemError  # noqa: E402
from .io.moordyn_input import read  # noqa: E402
from .system.line import LineSolver  # noqa: E402
from .physics.cable import Cable  # noqa: E402
from .system.system import System  # noqa: E402

__all__ = ["__version__", "read", "System", "Cable", "LineSolver", "PymoorfemError", "InputError",
           "ConvergenceError", "NaNError"]
