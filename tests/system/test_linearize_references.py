"""The platform stiffness of OC4 and IEA-15 against MoorPy's analytic catenaries and against central
differences of the real MoorDyn's static solve (pymoorfem.studies.stiffness_compare).

MoorPy is an approximation (quasi-static elastic catenaries on a frictionless rigid seabed, i.e. the
converged continuum); MoorDyn's static solve has the files' discretisation, as ours has. Measured
(diagonal, relative to ours): OC4 20 segments: MoorPy −3.4 % surge, −4.8 % heave, −0.04 % roll/pitch;
with 4 elements per segment −1.0 % / −1.5 %; MoorDyn −0.1 % surge, +0.5 % heave, −0.2 % roll.
IEA-15 50 segments: MoorPy −0.6 % surge, −0.9 % heave, −0.1 % roll.
"""
from __future__ import annotations

import numpy as np
import pytest

from pymoorfem.studies.stiffness_compare import (moordyn_platform_stiffness, moorpy_platform_stiffness,
                                                 pymoorfem_platform_stiffness)

pytest.importorskip("moorpy")

OC4 = "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"
IEA15 = "IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi_MoorDyn.dat"


def diagonal_difference(reference, ours):
    return (np.diag(reference) - np.diag(ours)) / np.diag(ours)


@pytest.mark.parametrize("relative, options, tolerance", [
    (OC4, (), (0.06, 0.06, 0.06, 0.002, 0.002, 0.001)),
    (OC4, (("pmf_elements_per_segment", 4),), (0.02, 0.02, 0.02, 0.002, 0.002, 0.001)),
    (IEA15, (), (0.015, 0.015, 0.015, 0.002, 0.002, 0.001)),
], ids=["oc4", "oc4-refined", "iea15"])
def test_platform_stiffness_against_moorpy(case, relative, options, tolerance):
    path = case(relative)
    ours = pymoorfem_platform_stiffness(path, options)
    reference = moorpy_platform_stiffness(path, depth=200.0)
    assert np.all(np.abs(diagonal_difference(reference, ours)) <= tolerance)
    # the surge–pitch coupling (the fairleads sit 14 m down) has the same sign and size
    assert ours[0, 4] == pytest.approx(reference[0, 4], rel=0.12)
    assert ours[1, 3] == pytest.approx(reference[1, 3], rel=0.12)


def test_refining_the_lines_moves_towards_moorpy(case):
    path = case(OC4)
    reference = np.diag(moorpy_platform_stiffness(path, depth=200.0))
    coarse = np.diag(pymoorfem_platform_stiffness(path))
    fine = np.diag(pymoorfem_platform_stiffness(path, (("pmf_elements_per_segment", 4),)))
    assert np.all(np.abs(fine - reference)[:3] < 0.5 * np.abs(coarse - reference)[:3])


@pytest.mark.slow
def test_platform_stiffness_against_moordyn_statics(case):
    pytest.importorskip("moordyn")
    path = case(OC4)
    ours = pymoorfem_platform_stiffness(path)
    fd = moordyn_platform_stiffness(path)
    assert np.all(np.abs(diagonal_difference(fd, ours)) <= 0.01)
    assert fd[0, 4] == pytest.approx(ours[0, 4], rel=0.03)
