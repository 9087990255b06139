"""Every corpus file without unsupported features builds a system and reaches its static equilibrium."""
from pathlib import Path

import numpy as np
import pytest

from pymoorfem.io import read
from pymoorfem.system.support import unsupported_features
from pymoorfem.system import System

CASES = Path(__file__).resolve().parents[2] / "r-test-cases"
MAIN_INPUTS = [
    "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat", "md_5MW_OC4Semi/moordyn.dat",
    "md_case2/moordyn.dat", "md_case5/moordyn.dat", "md_cable/moordyn.dat", "mdc_lines_OC3Hywind/lines.txt",
    "mdc_example_driver/body.txt", "moorpy_cases/case6.dat", "moorpy_cases/case8.dat", "moorpy_cases/case9.dat",
    "IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi_MoorDyn.dat", "wecsim_RM3_v2/lines.txt",
    "wecsim_RM3_v1/lines.txt", "wecsim_MOST_IEA15_v1/lines.txt", "paper_catenary/catenary.dat",
    # with seabed friction
    "mdc_polyester/simple.txt", "mdc_quasi_static_chain/WD0050_Chain.txt",
    "mdc_quasi_static_chain/WD0200_Chain.txt", "mdc_quasi_static_chain/WD0600_Chain.txt",
    # viscoelastic ropes
    "mdc_polyester/visco.txt", "moorpy_cases/MoordynSemiTautUpd.dat",
    # with bending stiffness (pinned ends, a line cantilevered on a fixed rod)
    "mdc_beam/BeamSimplySupported.txt", "mdc_beam/BeamCantilevered.txt",
    "mdc_MHK_RM1_Floating/MHK_RM1_Floating_MoorDyn.dat",
]


@pytest.mark.parametrize("name", MAIN_INPUTS)
def test_supported_corpus_file_reaches_equilibrium(name, case):
    model = read(case(name))
    assert unsupported_features(model) == []
    s = System(model)
    x0 = s.file_coupled_state()
    s.init(x0, np.zeros(s.n_coupled_dof))
    R = s.static_residual()
    if float(model.options["TmaxIC"]) > 0:
        assert np.max(np.abs(R[s.free])) <= 1e-7 * s.force_scale(R)
    else:  # TmaxIC 0: no IC, as MoorDyn; the lines start from their catenary (or straight) shapes
        np.testing.assert_array_equal(s.state.q[s.free], s.initial_guess()[s.free])
    for _ in range(3):
        f = s.step(np.array(x0), np.zeros(s.n_coupled_dof), 0.05)
    assert np.all(np.isfinite(f))
