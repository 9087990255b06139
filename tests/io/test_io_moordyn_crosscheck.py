"""Our reader against the real MoorDyn-C (the `moordyn` wheel) on corpus v2 files MoorDyn accepts.

MoorDyn writes .out/.log files next to its input, so each case folder is copied to tmp_path first.
Files MoorDyn itself rejects are left out: FRM1Q_MoorDyn.dat (tabs), SharedMooring2.dat (Turbine<n>),
seafloor.txt (SeafloorFile relative to MoorDyn's test working directory) and the two genuine v1 files.
"""
from __future__ import annotations

import shutil

import pytest

from io_cases import CASES
from pymoorfem.io.model import PointKind
from pymoorfem.io.moordyn_input import read

moordyn = pytest.importorskip("moordyn")

ACCEPTED_BY_MOORDYN = (
    "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat",
    "md_5MW_OC4Semi/moordyn.dat",
    "md_case2/moordyn.dat",
    "md_case5/moordyn.dat",
    "md_cable/moordyn.dat",
    "md_lineFail/moordyn.dat",
    "md_VIV/moordyn.dat",
    "md_BdyExtLdDmpg/moordyn.dat",
    "mdc_lines_OC3Hywind/lines.txt",
    "mdc_quasi_static_chain/WD0200_Chain.txt",
    "mdc_BodiesAndRods/BodiesAndRods.dat",
    "mdc_beam/BeamCantilevered.txt",
    "mdc_polyester/visco.txt",
    "mdc_syrope/exp_wc/line.txt",
    "mdc_wavekin_2/wavekin_2.txt",
    "mdc_MHK_RM1_Floating/MHK_RM1_Floating_MoorDyn.dat",
    "mdc_example_driver/body.txt",
    "moorpy_cases/case8.dat",
    "moorpy_cases/case9.dat",
    "moorpy_cases/MoordynSemiTautUpd.dat",
    "IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi_MoorDyn.dat",
    "wecsim_RM3_v2/lines.txt",
)

_MD_POINT_TYPE = {PointKind.COUPLED: -1, PointKind.FREE: 0, PointKind.FIXED: 1}


@pytest.mark.parametrize("name", ACCEPTED_BY_MOORDYN)
def test_counts_and_geometry_match_moordyn(name, tmp_path):
    case_dir = (CASES / name).parents[len(name.split("/")) - 2]
    shutil.copytree(case_dir, tmp_path / case_dir.name)
    path = tmp_path / case_dir.name / (CASES / name).relative_to(case_dir)
    model = read(path)
    system = moordyn.Create(str(path))
    try:
        assert moordyn.GetNumberLines(system) == len(model.lines)
        assert moordyn.GetNumberPoints(system) == len(model.points)
        assert moordyn.GetNumberBodies(system) == len(model.bodies)
        assert moordyn.GetNumberRods(system) == len(model.rods)
        for line in model.lines:
            md_line = moordyn.GetLine(system, line.id)
            assert moordyn.GetLineN(md_line) == line.n_segments
            assert moordyn.GetLineUnstretchedLength(md_line) == pytest.approx(line.unstretched_length)
        for point in model.points:
            if point.kind in _MD_POINT_TYPE:
                md_point = moordyn.GetPoint(system, point.id)
                assert moordyn.GetPointType(md_point) == _MD_POINT_TYPE[point.kind]
                assert moordyn.GetPointPos(md_point) == pytest.approx(point.position)
        n_dof = (6 * sum(b.kind.value.startswith("coupled") for b in model.bodies)
                 + 3 * sum(p.kind is PointKind.COUPLED for p in model.points))
        if not model.rods:
            assert moordyn.NCoupledDOF(system) == n_dof
    finally:
        moordyn.Close(system)
