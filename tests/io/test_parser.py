"""The MoorDyn input reader on the real corpus (r-test-cases/) and on small lexing variants."""
from __future__ import annotations

import logging
import math

import numpy as np
import pytest

from io_cases import CASES, MAIN_INPUTS, MINIMAL
from pymoorfem.io.model import (
    AttachmentKind, BodyKind, DampingKind, OutputObject, OutputQuantity, PointKind, RodEnd, RodKind,
    StiffnessKind,
)
from pymoorfem.io.moordyn_input import read
from pymoorfem.io.options import Material

# (file, format, lines, points, bodies, rods) as counted in SOURCES.md
COUNTS = {
    "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat": ("v2", 3, 6, 0, 0),
    "md_case2/moordyn.dat": ("v2", 2, 3, 0, 0),
    "md_lineFail/moordyn.dat": ("v2", 4, 4, 0, 1),
    "MD_Shared/SharedMooring2.dat": ("v2", 7, 12, 0, 0),
    "MHK_RM1_Floating_Tank-scaled/FRM1Q_MoorDyn.dat": ("v2", 4, 11, 1, 35),
    "mdc_BodiesAndRods/BodiesAndRods.dat": ("v2", 6, 10, 1, 2),
    "moorpy_cases/case8.dat": ("v2", 9, 12, 1, 0),
    "moorpy_cases/case9.dat": ("v2", 5, 10, 2, 0),
    "wecsim_RM3_v1/lines.txt": ("v1", 6, 9, 0, 0),
    "wecsim_MOST_IEA15_v1/lines.txt": ("v1", 3, 6, 0, 0),
}


@pytest.mark.parametrize("name", MAIN_INPUTS)
def test_every_corpus_input_parses(name):
    model = read(CASES / name)
    assert model.lines, name
    assert [ln.id for ln in model.lines] == list(range(1, len(model.lines) + 1))
    assert [p.id for p in model.points] == list(range(1, len(model.points) + 1))
    for ln in model.lines:
        assert ln.n_segments >= 1 and ln.unstretched_length > 0
        assert ln.line_type in model.line_types
        for end in (ln.end_a, ln.end_b):
            if end.kind is AttachmentKind.POINT:
                assert 1 <= end.id <= len(model.points)
            else:
                assert 1 <= end.id <= len(model.rods)
    assert model.path == str((CASES / name).absolute())


@pytest.mark.parametrize("name", sorted(COUNTS))
def test_corpus_counts(name):
    fmt, n_lines, n_points, n_bodies, n_rods = COUNTS[name]
    model = read(CASES / name)
    assert (model.format_version, len(model.lines), len(model.points), len(model.bodies), len(model.rods)) == (
        fmt, n_lines, n_points, n_bodies, n_rods)


def test_oc4_paper_case():
    m = read(CASES / "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat")
    assert m.format_version == "v2"
    assert m.title == "Mooring system for OC4-DeepCwind Semi"
    (main,) = m.line_types
    assert main.name == "main" and main.line == 7
    assert main.diameter == 0.0766 and main.mass_per_length == 113.35
    assert main.ea.kind is StiffnessKind.CONSTANT and main.ea.value == 7.536e8
    assert main.ba.kind is DampingKind.CRITICAL_FRACTION and main.ba.zeta == 1.0
    assert main.ei.is_zero
    assert (main.cd, main.ca, main.cdax, main.caax, main.cl) == (2.0, 0.8, 0.4, 0.25, 0.0)
    assert len(m.lines) == 3
    for ln in m.lines:
        assert ln.unstretched_length == 835.35 and ln.n_segments == 20 and ln.output_flags == ""
    assert m.lines[0].end_a.kind is AttachmentKind.POINT and m.lines[0].end_a.id == 1
    assert m.lines[0].end_b.id == 4 and m.lines[2].line == 22
    p4 = m.point(4)
    assert p4.kind is PointKind.COUPLED and p4.position == (20.434, 35.393, -14.0) and p4.line == 14
    assert m.point(2).kind is PointKind.FIXED and m.point(2).position == (-837.6, 0.0, -200.0)
    opts = m.options
    assert opts["kbot"] == 3e6 and opts["kBot"] == 3e6 and opts.line_of("kBot") == 25
    assert opts["cBot"] == 3e5 and opts["dtM"] == 0.001 and opts["threshIC"] == 0.01
    assert opts["WtrDpth"] == 0.0 and not opts.is_set("WtrDpth")  # depth comes from OpenFAST here
    assert opts["g"] == 9.80665 and opts["rho"] == 1025.0  # defaults
    assert [(o.name_as_typed, o.object_id, o.end) for o in m.outputs] == [
        ("FairTen1", 1, RodEnd.B), ("FairTen2", 2, RodEnd.B), ("FairTen3", 3, RodEnd.B),
        ("AnchTen1", 1, RodEnd.A), ("AnchTen2", 2, RodEnd.A), ("AnchTen3", 3, RodEnd.A)]
    assert all(o.quantity is OutputQuantity.TEN and o.object_kind is OutputObject.LINE for o in m.outputs)
    assert m.section_lines["LINE TYPES"] == 4 and m.section_lines["OPTIONS"] == 23


def test_md_5mw_outputs_nodes_and_points():
    m = read(CASES / "md_5MW_OC4Semi/moordyn.dat")
    by_name = {o.name_as_typed: o for o in m.outputs}
    assert len(m.outputs) == 36
    o = by_name["L1N10T"]
    assert (o.object_kind, o.object_id, o.node, o.end, o.quantity) == (
        OutputObject.LINE, 1, 10, None, OutputQuantity.TEN)
    o = by_name["P4Fx"]
    assert (o.object_kind, o.object_id, o.quantity) == (OutputObject.POINT, 4, OutputQuantity.FX)
    assert by_name["L3N19Pz"].node == 19 and by_name["L3N19Pz"].quantity is OutputQuantity.PZ
    assert m.options["disableOutTime"] == 1


def test_v1_rm3_columns_map_correctly():
    m = read(CASES / "wecsim_RM3_v1/lines.txt")
    assert m.format_version == "v1"
    (chain,) = m.line_types
    # LineType Diam MassDenInAir EA BA/-zeta Can Cat Cdn Cdt = chain 0.144 126.0 583.376E6 -0.8 1.0 0.0 1.6 0.05
    assert chain.name == "chain" and chain.diameter == 0.144 and chain.mass_per_length == 126.0
    assert chain.ea.value == 583.376e6 and chain.ba.kind is DampingKind.CRITICAL_FRACTION
    assert chain.ba.zeta == 0.8
    assert (chain.ca, chain.caax, chain.cd, chain.cdax) == (1.0, 0.0, 1.6, 0.05)
    assert chain.ei.is_zero and chain.cl == 0.0
    # NODE PROPERTIES: 12 columns with FX FY FZ, Type Vessel|Fix|Connect
    p1, p2, p7 = m.point(1), m.point(2), m.point(7)
    assert p1.kind is PointKind.COUPLED and p1.position == (-3.0, 0.0, -10.0)
    assert p2.kind is PointKind.FIXED and p2.position == (-267.0, 0.0, -70.0)
    assert p7.kind is PointKind.FREE and p7.mass == 16755 and p7.volume == 33.51
    assert p7.force == (0.0, 0.0, 0.0) and p7.cda == 12.566 and p7.ca == 1.0
    # LINE PROPERTIES: Line LineType UnstrLen NumSegs NodeAnch NodeFair Flags
    l1, l4 = m.line(1), m.line(4)
    assert (l1.unstretched_length, l1.n_segments, l1.end_a.id, l1.end_b.id, l1.output_flags) == (
        240.0, 15, 2, 7, "tp")
    assert (l4.unstretched_length, l4.n_segments, l4.end_a.id, l4.end_b.id) == (40.0, 5, 7, 1)
    assert [o.name_as_typed for o in m.outputs] == ["FairTen4", "FairTen5", "FairTen6"]
    assert m.options["WtrDpth"] == 70 and m.options["WriteUnits"] == 0


def test_v1_most_with_control_column():
    m = read(CASES / "wecsim_MOST_IEA15_v1/lines.txt")
    assert m.format_version == "v1"
    (main,) = m.line_types
    assert (main.ca, main.caax, main.cd, main.cdax) == (0.82, 0.27, 1.11, 0.20)
    assert m.line(3).end_a.id == 6 and m.line(3).end_b.id == 5 and m.line(3).n_segments == 50
    assert m.line(1).unstretched_length == 850.0


def test_v2_legacy_labels_are_read_by_position():
    # md_case2 labels its v2 columns "AttachAnch NodeFair UnstrLen"
    m = read(CASES / "md_case2/moordyn.dat")
    assert m.format_version == "v2"
    assert (m.line(2).end_a.id, m.line(2).end_b.id, m.line(2).unstretched_length, m.line(2).n_segments) == (
        2, 3, 350.0, 10)
    assert m.line(2).line_type.name == "rope" and m.line(2).line_type.mass_per_length == 100.0
    assert m.point(2).kind is PointKind.FREE
    assert m.options["TmaxIC"] == 0.0 and m.options["dtOut"] == 0.1
    assert [o.name_as_typed for o in m.outputs] == ["FAIRTEN2", "Line1NBPZ"]
    assert m.outputs[1].end is RodEnd.B and m.outputs[1].quantity is OutputQuantity.PZ


def test_linefail_rods_and_failures():
    m = read(CASES / "md_lineFail/moordyn.dat")
    (rod,) = m.rods
    assert rod.kind is RodKind.FREE and rod.end_a == (1.0, 0.0, -20.0) and rod.end_b == (1.0, 0.0, -10.0)
    assert rod.n_segments == 3 and rod.rod_type.name == "main" and rod.line == 14
    assert m.line(2).end_b.kind is AttachmentKind.ROD_END and m.line(2).end_b.rod_end is RodEnd.A
    assert m.line(4).end_a.rod_end is RodEnd.B
    assert len(m.failures) == 4
    f1, f3 = m.failures[0], m.failures[2]
    assert f1.attachment.kind is AttachmentKind.ROD_END and f1.attachment.rod_end is RodEnd.A  # "R1a"
    assert f1.line_ids == (2,) and f1.fail_time == 15 and f1.line == 32
    assert f3.fail_tension == 100000 and f3.fail_time == 10
    assert m.failures[1].attachment.kind is AttachmentKind.POINT and m.failures[1].attachment.id == 2


def test_bodies_and_rods():
    m = read(CASES / "mdc_BodiesAndRods/BodiesAndRods.dat")
    (body,) = m.bodies
    assert body.kind is BodyKind.FREE and body.mass == 1e6 and body.inertia == (1e10, 1e10, 1e10)
    assert body.cg == (0.0, 0.0, 0.0) and body.ca == (0.0, 0.0, 0.0)
    assert m.rods[0].kind is RodKind.BODY and m.rods[0].body_id == 1
    assert m.rods[1].kind is RodKind.BODY_PINNED and m.rods[1].body_id == 1
    assert m.point(1).kind is PointKind.BODY and m.point(1).body_id == 1
    assert m.options["CdScaleIC"] == 3.0  # given as ICDfac
    assert m.options["kBot"] == 3e6  # given as kb
    names = [o.name_as_typed for o in m.outputs]
    assert names == ["FairTen1", "FairTen2", "FairTen3", "Point2px", "Point2py", "Point2pz"]
    assert m.outputs[5].object_kind is OutputObject.POINT and m.outputs[5].quantity is OutputQuantity.PZ


def test_coupled_body_angles_and_body_points():
    m = read(CASES / "wecsim_RM3_v2/lines.txt")
    (body,) = m.bodies
    assert body.kind is BodyKind.COUPLED and body.position == (0.0, 0.0, -21.5)
    assert body.angles_rad == (0.0, 0.0, 0.0)
    assert m.point(3).kind is PointKind.BODY and m.point(3).position == (1.5, 2.598, 11.5)
    assert m.point(8).mass == 16755 and m.point(8).cda == 12.566


def test_body_angles_are_converted_to_radians(write):
    text = MINIMAL.replace(
        "---------------------- POINTS",
        "---------------------- BODIES ---\n"
        "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG I Volume CdA Ca\n"
        "(#) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)\n"
        "1 Coupled 1 2 3 90 -45 180 10 1|2|3 4|5|6 7 1|2|3|4|5|6 0.5|0.6|0.7\n"
        "---------------------- POINTS", 1)
    m = read(write(text))
    b = m.body(1)
    assert b.angles_rad == pytest.approx((math.pi / 2, -math.pi / 4, math.pi))
    assert b.cg == (1.0, 2.0, 3.0) and b.inertia == (4.0, 5.0, 6.0) and b.cda == (1, 2, 3, 4, 5, 6)
    assert b.ca == (0.5, 0.6, 0.7) and b.volume == 7.0


def test_shared_mooring_turbines_and_comments():
    m = read(CASES / "MD_Shared/SharedMooring2.dat")
    assert m.point(1).kind is PointKind.TURBINE and m.point(1).turbine_id == 1
    assert m.point(4).turbine_id == 2
    assert m.point(2).mass == 100000.0
    assert m.point(5).ca == 0.0  # row ends in "# "
    assert m.line(1).output_flags == "p"  # "p  # shared line"
    assert [lt.name for lt in m.line_types] == ["rope", "cable", "buoyancy"]
    assert m.rod_types == () and m.bodies == () and m.rods == ()


def test_tabs_and_text_after_section_keyword():
    m = read(CASES / "MHK_RM1_Floating_Tank-scaled/FRM1Q_MoorDyn.dat")  # MoorDyn-C rejects the tabs
    assert m.line_types[0].name == "main" and m.line_types[0].diameter == 0.003162
    assert m.line_types[0].ea.value == 5558
    assert m.rod_types[2].name == "heaveplate" and m.rod_types[2].cd_end == 8.0
    assert m.rod(35).rod_type.name == "nacelle" and m.rod(35).end_b == (0.1, 0.0, -0.505)
    assert m.options["WaterKin"] == "SEASTATE"
    assert len(m.outputs) == 8  # two rows of four, then END


def test_viscoelastic_and_unusual_bytes():
    m = read(CASES / "mdc_polyester/visco.txt")  # unit row holds an invalid UTF-8 byte
    (rope,) = m.line_types
    assert rope.ea.kind is StiffnessKind.VISCOELASTIC
    assert rope.ea.value == 1.424e8 and rope.ea.dynamic == (1.586e8, 0.4)
    assert rope.ba.kind is DampingKind.VISCOELASTIC and rope.ba.value == 4e9 and rope.ba.dynamic == (11e6,)
    assert m.options["rho"] == 0.0  # rho then WtrDnsty: the later one wins
    assert m.options["g"] == 0.0


def test_syrope():
    m = read(CASES / "mdc_syrope/exp_wc/line.txt")
    (poly,) = m.line_types
    assert poly.ea.kind is StiffnessKind.SYROPE and poly.ea.dynamic == (1.53e8, 23.12)
    assert poly.ea.syrope_file.endswith("exp_wc/syrope.dat")
    (ic,) = m.syrope_ic
    assert ic.line_ids == (1,) and ic.tmax0 == 1.3886e6 and ic.tmean0 == 4.339e5 and ic.line == 18


def test_viv_eleven_columns_quoted_option_and_current_profile():
    m = read(CASES / "md_VIV/moordyn.dat")
    (cable,) = m.line_types
    assert cable.ei.value == 10.5 and cable.cl == 0.7 and cable.df == 0.08 and cable.cf == 0.18
    assert m.options["WaterKin"] == "WaterKin.dat"  # quoted in the file
    assert m.options["tScheme"] == "Rk4"
    assert m.options["MU_KT"] == 0.5
    v = read(CASES / "mdc_viv/viv.txt")
    assert v.line_types[0].cl == 0.7  # row ends with "#"
    assert v.options["Currents"] == 1 and v.options["ICgenDynamic"] == 1
    prof = v.current_profile
    assert prof is not None and len(prof.z) == 50
    assert prof.z[0] == -11.0 and prof.ux[0] == 0.2 and prof.uy[0] == 0.0 and prof.uz[-1] == 0.0
    assert not prof.z.flags.writeable


def test_option_aliases_in_corpus():
    assert read(CASES / "moorpy_cases/case8.dat").options["WtrDpth"] == 100  # "depth"
    semi = read(CASES / "moorpy_cases/MoordynSemiTautUpd.dat")
    assert semi.options["rho"] == 1025 and semi.options["g"] == 9.81 and semi.options["kBot"] == 3e6
    assert [lt.name for lt in semi.line_types] == ["0", "1"]  # numeric type names
    assert semi.line(2).line_type.name == "1"
    chain = read(CASES / "mdc_quasi_static_chain/WD0050_Chain.txt")
    assert chain.options["CFL"] == 0.1 and not chain.options.is_set("dtM")
    assert chain.options["FrictionCoefficient"] == 0.5 and chain.options["fileIC"] == "WD0050_Chain.txt.ic"


def test_outputs_con_and_bare_tokens(caplog):
    with caplog.at_level(logging.WARNING):
        m = read(CASES / "IEA-15-240-RWT-UMaineSemi/IEA-15-240-RWT-UMaineSemi_MoorDyn.dat")
    cons = [o for o in m.outputs if o.name_as_typed.startswith("Con")]
    assert len(cons) == 18 and all(o.object_kind is OutputObject.POINT for o in cons)
    assert cons[0].object_id == 1 and cons[0].quantity is OutputQuantity.FX
    assert len(m.outputs) == 24
    dropped = [r for r in caplog.records if "cannot parse output channel" in r.getMessage()]
    assert [r.getMessage().split("'")[1] for r in dropped] == ["fx", "fy", "fz"]


def test_body_outputs():
    m = read(CASES / "moorpy_cases/case9.dat")
    body = [o for o in m.outputs if o.object_kind is OutputObject.BODY]
    assert [(o.object_id, o.quantity) for o in body[:3]] == [
        (1, OutputQuantity.FX), (1, OutputQuantity.FY), (1, OutputQuantity.FZ)]
    assert body[-1].object_id == 2 and body[-1].quantity is OutputQuantity.MZ


def test_extra_sections_kept():
    m = read(CASES / "md_BdyExtLdDmpg/moordyn.dat")
    (ext,) = m.extra_sections
    assert ext.name == "EXTERNAL LOADS" and ext.line == 19
    assert ext.rows[0][1][:2] == ("1", "Body1") and ext.rows[0][1][2] == "1.0417e5|0.5e5|-1.0e4"
    assert m.body(1).kind is BodyKind.FREE


# ----------------------------------------------------------------------------- lexing variants
def test_minimal(write):
    m = read(write(MINIMAL))
    assert m.title == "One chain line"
    assert m.line(1).output_flags == "pt"
    assert m.point(2).kind is PointKind.COUPLED


def test_tabs_crlf_no_final_newline_and_comments(write):
    text = MINIMAL.replace("chain    0.1  150.0", "chain\t0.1\t 150.0").replace(
        "1  chain    1       2       420.0    20      pt",
        "1\tchain\t1\t2\t420.0\t20\tpt   # the only line")
    text = text.replace("0.001  dtM", "0.002  dtM  # a comment").replace("\n", "\r\n").rstrip("\r\n")
    m = read(write(text))
    assert m.line_types[0].mass_per_length == 150.0
    assert m.line(1).n_segments == 20 and m.line(1).output_flags == "pt"
    assert m.options["dtM"] == 0.002
    assert m.options.line_of("dtM") == 17


def test_bare_cr_line_endings(write):
    m = read(write(MINIMAL.replace("\n", "\r")))
    assert len(m.lines) == 1 and m.options["WtrDpth"] == 100.0


def test_end_before_closing_line(write):
    text = MINIMAL.replace("AnchTen1\n", "AnchTen1\nEND\nFairTen1\n")
    m = read(write(text))
    assert [o.name_as_typed for o in m.outputs] == ["FairTen1", "AnchTen1"]


def test_v1_line_outputs_on_one_row(write):
    text = MINIMAL.replace("FairTen1\nAnchTen1\n", "FairTen1 AnchTen1 L1N20PZ\n")
    m = read(write(text))
    assert [o.node for o in m.outputs] == [None, None, 20]


def test_tabulated_ea_curve(write, tmp_path):
    write("Tension table\nStrain Tension\n(-) (N)\n0.0 0.0\n0.01 1.0e6\n0.02 3.0e6\n", "curves/ea.txt")
    m = read(write(MINIMAL.replace("1.0e9", "curves/ea.txt")))
    ea = m.line_types[0].ea
    assert ea.kind is StiffnessKind.CURVE
    np.testing.assert_array_equal(ea.curve.x, [0.0, 0.01, 0.02])
    np.testing.assert_array_equal(ea.curve.y, [0.0, 1.0e6, 3.0e6])
    assert ea.value == pytest.approx(1.5e8)  # secant of the last point, as MoorDyn uses for IC/CFL
    assert ea.curve.path == str((tmp_path / "curves/ea.txt").resolve())
    with pytest.raises(ValueError):
        ea.curve.x[0] = 1.0  # read-only


def test_curve_relative_to_input_directory_not_cwd(write, tmp_path, monkeypatch):
    write("a\nb\nc\n0 0\n1 2\n", "case/ea.txt")
    path = write(MINIMAL.replace("1.0e9", "ea.txt"), "case/in.dat")
    monkeypatch.chdir(tmp_path)
    assert read(path).line_types[0].ea.curve.y[-1] == 2.0


def test_nonlinear_ba_and_ei_curves(write):
    write("h\nh\nh\n0 0\n1 10\n", "ba.txt")
    write("h\nh\nh\n0 0\n0.1 5\n", "ei.txt")
    text = MINIMAL.replace("1.0e9  -1.0     0 ", "1.0e9  ba.txt   ei.txt ")
    lt = read(write(text)).line_types[0]
    assert lt.ba.kind is DampingKind.CURVE and lt.ba.curve.y[-1] == 10
    assert lt.ei.curve is not None and not lt.ei.is_zero


def test_thirteen_column_line_type(write):
    text = MINIMAL.replace("0.2  0.0\n", "0.2  0.0  0.9 0.1 0.2\n", 1)
    lt = read(write(text)).line_types[0]
    assert (lt.cl, lt.df, lt.cf) == (0.9, 0.1, 0.2)


def test_other_section_names(write):
    text = (MINIMAL.replace("LINE TYPES", "LINE DICTIONARY").replace("- POINTS -", "- CONNECTION PROPERTIES -")
            .replace("- LINES -", "- LINE LIST -").replace("- OPTIONS -", "- SOLVER OPTIONS -")
            .replace("- OUTPUTS -", "- OUTPUT -"))
    m = read(write(text))
    assert len(m.lines) == 1 and len(m.points) == 2 and m.options["dtM"] == 0.001 and len(m.outputs) == 2


def test_attachment_keywords_case_insensitive(write):
    text = MINIMAL.replace("1  Fixed  ", "1  aNcHoR  ").replace("2  Coupled", "2  fairlead")
    text = text.replace("1  chain    1       2 ", "1  chain    p1       Point2 ")
    m = read(write(text))
    assert m.point(1).kind is PointKind.FIXED and m.point(2).kind is PointKind.COUPLED
    assert (m.line(1).end_a.id, m.line(1).end_b.id) == (1, 2)


def test_pmf_options(write):
    text = MINIMAL.replace("100.0  WtrDpth", "100.0  WtrDpth\n3 pmf_order\n4 pmf_elements_per_segment\n"
                                              "0.5 pmf_rho_inf\nSVK pmf_material\n1e-10 pmf_newton_tol\n"
                                              "40 pmf_newton_maxit\n0.01 pmf_dt\n0.002 pmf_seabed_smoothing")
    o = read(write(text)).options
    assert (o.pmf_order, o.pmf_elements_per_segment, o.pmf_rho_inf, o.pmf_material) == (3, 4, 0.5, Material.SVK)
    assert (o.pmf_newton_tol, o.pmf_newton_maxit, o.pmf_dt, o.pmf_seabed_smoothing) == (1e-10, 40, 0.01, 0.002)


def test_pmf_option_defaults(write):
    o = read(write(MINIMAL)).options
    assert (o.pmf_order, o.pmf_elements_per_segment, o.pmf_rho_inf, o.pmf_material) == (2, 1, 0.0, Material.MOORDYN)
    assert (o.pmf_newton_tol, o.pmf_newton_maxit, o.pmf_dt, o.pmf_seabed_smoothing) == (1e-8, 25, 0.0, 1e-3)


def test_unknown_option_is_a_warning(write, caplog):
    text = MINIMAL.replace("100.0  WtrDpth", "100.0  WtrDpth\n1000 rhoWater  water density, not a MoorDyn name")
    with caplog.at_level(logging.WARNING):
        m = read(write(text))
    assert m.options["rho"] == 1025.0
    assert [(u.name, u.text, u.line) for u in m.options.unknown] == [("rhoWater", "1000", 19)]
    assert any("unrecognized option 'rhoWater'" in r.getMessage() and r.levelno == logging.WARNING
               for r in caplog.records)


def test_moordyn_f_friction_names_warn(write, caplog):
    text = MINIMAL.replace("100.0  WtrDpth", "100.0  WtrDpth\n0.5 MU_KT\n0.4 mu_ka")
    with caplog.at_level(logging.WARNING):
        m = read(write(text))
    assert m.options["MU_KT"] == 0.5 and m.options["MU_KA"] == 0.4 and m.options["FrictionCoefficient"] == 0
    assert sum("MoorDyn-F only" in r.getMessage() for r in caplog.records) == 2


def test_unknown_output_quantity_is_dropped_with_warning(write, caplog):
    text = MINIMAL.replace("AnchTen1\n", "AnchTen1\nL1N3QQ\nP2FX\n")
    with caplog.at_level(logging.WARNING):
        m = read(write(text))
    assert [o.name_as_typed for o in m.outputs] == ["FairTen1", "AnchTen1", "P2FX"]
    assert any("unknown quantity 'QQ'" in r.getMessage() for r in caplog.records)


def test_rod_and_line_end_output_forms(write):
    text = MINIMAL.replace(
        "---------------------- POINTS",
        "---------------------- ROD TYPES ---\nName Diam Mass Cd Ca CdEnd CaEnd\n(-) (m) (kg/m) (-) (-) (-) (-)\n"
        "can 1 10 1 1 1 1\n---------------------- RODS ---\nID RodType Att Xa Ya Za Xb Yb Zb N Out\n"
        "(#) (-) (-) (m) (m) (m) (m) (m) (m) (-) (-)\n1 can Fixed 0 0 -50 0 0 -40 4 -\n"
        "---------------------- POINTS", 1).replace("AnchTen1\n", "AnchTen1\nRod1Sub R1NAPZ r1n4fx L1TenB LINE1NAT\n")
    m = read(write(text))
    got = [(o.object_kind, o.object_id, o.node, o.end, o.quantity) for o in m.outputs[2:]]
    assert got == [
        (OutputObject.ROD, 1, None, None, OutputQuantity.SUB),
        (OutputObject.ROD, 1, None, RodEnd.A, OutputQuantity.PZ),
        (OutputObject.ROD, 1, 4, None, OutputQuantity.FX),
        (OutputObject.LINE, 1, None, RodEnd.B, OutputQuantity.TEN),
        (OutputObject.LINE, 1, None, RodEnd.A, OutputQuantity.TEN),
    ]
    assert m.rod(1).kind is RodKind.FIXED and m.rod(1).output_flags == ""


def test_transitional_lines_header_uses_v1_columns(write):
    text = MINIMAL.replace("ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs",
                           "Line LineType UnstrLen NumSegs NodeAnch NodeFair Flags").replace(
        "1  chain    1       2       420.0    20      pt", "1  chain    420.0    20    1    2    pt")
    m = read(write(text))
    assert m.format_version == "v2"
    assert (m.line(1).unstretched_length, m.line(1).n_segments, m.line(1).end_a.id, m.line(1).end_b.id) == (
        420.0, 20, 1, 2)
