"""Unsupported-feature lists per corpus case, feature warnings, and the `check` summary."""
from __future__ import annotations

import pytest

from io_cases import CASES, MINIMAL
from pymoorfem.errors import MoorDynCode, UnsupportedFeatureError
from pymoorfem.system.support import describe, feature_warnings, unsupported_features
from pymoorfem.io.moordyn_input import read

# case → [(feature, line, field)] in file order
EXPECTED = {
    "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat": [],
    "md_case2/moordyn.dat": [],
    "md_case5/moordyn.dat": [],
    "md_cable/moordyn.dat": [],
    "moorpy_cases/case8.dat": [],
    "moorpy_cases/case9.dat": [],
    "wecsim_RM3_v2/lines.txt": [],
    "wecsim_RM3_v1/lines.txt": [],
    "mdc_example_driver/body.txt": [],
    "md_lineFail/moordyn.dat": [],
    "md_VIV/moordyn.dat": [("VIV", 8, "Cl")],   # its MU_KT/MU_KA: MoorDyn-F's friction (issue 15)
    "md_BdyExtLdDmpg/moordyn.dat": [],
    "mdc_BodiesAndRods/BodiesAndRods.dat": [],
    "mdc_beam/BeamCantilevered.txt": [],   # its line is cantilevered on a fixed rod (issue 13)
    "mdc_polyester/visco.txt": [],
    "mdc_polyester/simple.txt": [],
    "mdc_syrope/exp_wc/line.txt": [],   # the Syrope rope and its SYROPE IC (issue 15)
    "mdc_seafloor/seafloor.txt": [],
    "mdc_wavekin_2/wavekin_2.txt": [],
    "mdc_viv/viv.txt": [("VIV", 6, "Cl")],
    "mdc_lowe_and_langley_2006/line.txt": [],
    "moorpy_cases/MoordynSemiTautUpd.dat": [],
}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_unsupported_features_per_case(name):
    model = read(CASES / name)
    got = [(e.feature, e.line, e.field) for e in unsupported_features(model)]
    assert got == EXPECTED[name]
    for e in unsupported_features(model):
        assert isinstance(e, UnsupportedFeatureError) and e.path == model.path
        assert e.code is MoorDynCode.NON_IMPLEMENTED


def test_shared_mooring_turbines():
    errs = unsupported_features(read(CASES / "MD_Shared/SharedMooring2.dat"))
    assert {e.feature for e in errs} == {"Turbine<n> attachment (FAST.Farm)"}
    assert [e.line for e in errs] == [21, 24, 26, 28, 30, 32]


def test_tank_scaled_rods_and_seastate():
    errs = unsupported_features(read(CASES / "MHK_RM1_Floating_Tank-scaled/FRM1Q_MoorDyn.dat"))
    assert not any(e.feature == "rods" for e in errs)   # its 35 rods are supported (issue 12)
    assert "WaterKin" not in {e.field for e in errs}      # SEASTATE: the host's kinematics


def test_constant_ei_and_an_ei_curve_are_supported(write):
    write("h\nh\nh\n0 0\n0.1 1e3\n", "ei.txt")
    model = read(CASES / "mdc_beam/BeamSimplySupported.txt")
    assert unsupported_features(model) == []
    text = (CASES / "mdc_beam/BeamSimplySupported.txt").read_text().replace("1e7        0.0", "ei.txt     0.0", 1)
    model = read(write(text))
    assert model.line_types[0].ei.curve.y.tolist() == [0.0, 1e3]
    assert unsupported_features(model) == []


def test_ea_and_ba_curves_are_supported(write):
    write("h\nh\nh\n0 0\n0.1 1e6\n", "ea.txt")
    model = read(write(MINIMAL.replace("1.0e9  -1.0", "ea.txt  ea.txt")))
    assert unsupported_features(model) == []


def test_unused_line_types_are_not_reported(write):
    text = MINIMAL.replace("chain    0.1  150.0  1.0e9  -1.0     0       1.2 1.0 0.2  0.0\n",
                           "chain    0.1  150.0  1.0e9  -1.0     0       1.2 1.0 0.2  0.0\n"
                           "beam     0.1  150.0  1.0e9  -1.0     1e7     1.2 1.0 0.2  0.0  0.5\n")
    assert unsupported_features(read(write(text))) == []


def test_every_current_mode_and_every_wave_mode_but_6_are_supported(write):
    write("h\nh\nz ux uy uz\n-100 0.5 0 0\n0 1.0 0 0\n", "current_profile.txt")
    write("h\nh\nh\nh\n-100 0\nh\n0 0.1 0.2\n10 0.3 0.4\n", "current_profile_dynamic.txt")
    write("h\nh\nh\n1\n-5 0 5\n0\n0\n1\n-100 -50 0\n", "water_grid.txt")
    write("0 0 0\n0.5 0.2 0\n1.0 0 0\n", "wave_frequencies.txt")
    steady = read(write(MINIMAL.replace("100.0  WtrDpth", "100.0  WtrDpth\n1 Currents")))
    assert unsupported_features(steady) == []
    assert list(steady.current_profile.ux) == [0.5, 1.0]
    for waves, currents in ((2, 2), (4, 4), (7, 3), (1, 1)):
        model = read(write(MINIMAL.replace("100.0  WtrDpth", f"100.0  WtrDpth\n{waves} WaveKin\n{currents} Currents")))
        assert unsupported_features(model) == [], (waves, currents)
    grid = read(write(MINIMAL.replace("100.0  WtrDpth", "100.0  WtrDpth\n6 WaveKin")))
    assert [(e.feature, e.field) for e in unsupported_features(grid)] == [("wave kinematics", "WaveKin")]


def test_feature_warnings():
    warnings = feature_warnings(read(CASES / "mdc_lines_OC3Hywind/lines.txt"))
    assert [(w.feature, w.line) for w in warnings] == [("fileIC", 33)]
    viv = [(w.feature, w.line) for w in feature_warnings(read(CASES / "mdc_viv/viv.txt"))]
    assert viv == [("tScheme", 18), ("ICgenDynamic", 29)]
    v1 = feature_warnings(read(CASES / "wecsim_RM3_v1/lines.txt"))
    assert [w.feature for w in v1] == ["v1 Vessel points"]
    assert "fileIC" not in {e.feature for e in unsupported_features(read(CASES / "mdc_lines_OC3Hywind/lines.txt"))}


def test_describe_lists_counts_and_unsupported_features():
    model = read(CASES / "md_lineFail/moordyn.dat")
    text = describe(model)
    assert "lines: 4" in text and "points: 4 (1 coupled, 2 fixed, 1 free)" in text
    assert "rod types: 1, rods: 1" in text and "failures: 4" in text
    assert "supported: yes" in text   # FAILURE rows at points and rod ends are modelled
    assert "dtM = 0.001  (line 39)" in text


def test_describe_supported_case():
    text = describe(read(CASES / "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"))
    assert "supported: yes" in text and "format: MoorDyn v2" in text and "outputs: 6 (6 line)" in text
