"""Invalid parameters raise a ParameterError (a PymoorfemError) that names the parameter and the value."""
import numpy as np
import pytest

from pymoorfem.errors import ParameterError, PymoorfemError
from pymoorfem.fem.lagrange import LagrangeElement
from pymoorfem.fem.mesh import Mesh1D
from pymoorfem.physics.environment import Environment
from pymoorfem.physics.materials import MoorDynLinear, SaintVenantKirchhoff, Tabulated
from pymoorfem.physics.section import LineSection
from pymoorfem.solvers.generalised_alpha import GeneralisedAlpha


@pytest.mark.parametrize("make, name, value", [
    (lambda: SaintVenantKirchhoff(0.0), "EA", "0.0"),
    (lambda: MoorDynLinear(-5.0), "EA", "-5.0"),
    (lambda: MoorDynLinear(1e6, ba=-1.0), "BA", "-1.0"),
    (lambda: Tabulated([0.1, 0.05], [1.0, 2.0]), "curve strain", "0.1"),
    (lambda: Mesh1D.uniform(0.0, 10, 2), "length", "0.0"),
    (lambda: Mesh1D.uniform(-3.0, 10, 2), "length", "-3.0"),
    (lambda: Mesh1D.uniform(10.0, 10, 0), "order", "0"),
    (lambda: LagrangeElement(0), "order", "0"),
    (lambda: Mesh1D.uniform(10.0, 0, 2), "n_elements", "0"),
    (lambda: LineSection(0.0, 10.0, MoorDynLinear(1e6)), "diameter", "0.0"),
    (lambda: LineSection(0.1, -1.0, MoorDynLinear(1e6)), "mass_per_length", "-1.0"),
    (lambda: Environment(depth=-10.0), "depth", "-10.0"),
    (lambda: GeneralisedAlpha(1.2), "rho_inf", "1.2"),
])
def test_bad_parameter_is_named(make, name, value):
    with pytest.raises(ParameterError) as info:
        make()
    assert isinstance(info.value, PymoorfemError)
    assert info.value.name == name
    assert value in str(info.value)
