"""The system through the ``moordyn`` module under misuse and absurd input (issue 17): every error is a
MoorDynError with MoorDyn's code (or the TypeError/ValueError of a bad argument, as ``moordyn`` raises
them), non-finite or impossible results are errors, the limits on work hold, a failed Load changes nothing,
Close frees the system, and a system without lines works as MoorDyn's does."""
from __future__ import annotations

import gc
import math
import weakref
from pathlib import Path

import numpy as np
import pytest

import pymoorfem.moordyn as md
from pymoorfem.errors import ParameterError
from pymoorfem.limits import MAX_FE_NODES, MAX_INTERNAL_STEPS, MAX_SEGMENTS

CATENARY = Path(__file__).resolve().parents[2] / "r-test-cases" / "paper_catenary" / "catenary.dat"
X0, V0 = [796.7, 0.0, -14.0], [0.0, 0.0, 0.0]

NO_LINES = """--------------------- MoorDyn Input File ---------------------------
a coupled point and a fixed one, no lines
---------------------- LINE TYPES -----------------------------------
TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx
(name) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)
chain 0.0766 113.35 7.536000e+08 -1.0 0 2.0 0.0 0.4 0.0
---------------------- POINTS ---------------------------------------
ID Attachment X Y Z Mass Volume CdA Ca
(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)
1 Coupled 796.7 0.0 -14.0 10 0.002 0 0
2 Fixed 0 0.0 -200.0 0 0 0 0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name) (#) (#) (m) (-) (-)
---------------------- OPTIONS --------------------------------------
200.0 WtrDpth
---------------------- OUTPUTS --------------------------------------
---------------------- need this line -------------------------------
"""


def _write(tmp_path, text, name="catenary.dat") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def _catenary(tmp_path, old=None, new=None):
    text = CATENARY.read_text()
    if old is not None:
        assert old in text
        text = text.replace(old, new)
    return md.Create(str(_write(tmp_path, text)))


def _initialised(tmp_path, *edit):
    s = _catenary(tmp_path, *edit)
    assert md.Init(s, X0, V0) == 0
    return s


# ------------------------------------------------------------------ a system without lines
def test_a_system_without_lines_works_as_moordyns(tmp_path):
    """MoorDyn accepts it: the coupled point carries its own weight less its buoyancy, (ρV − m) g."""
    s = md.Create(str(_write(tmp_path, NO_LINES, "nolines.dat")))
    assert (md.GetNumberLines(s), md.GetNumberPoints(s), md.NCoupledDOF(s)) == (0, 2, 3)
    assert md.Init(s, X0, V0) == 0
    f = md.Step(s, X0, V0, 0.0, 0.1)
    fz = (1025.0 * 0.002 - 10.0) * 9.80665
    assert f == pytest.approx((0.0, 0.0, fz), abs=1e-9)
    assert md.GetTime(s) == pytest.approx(0.1)
    moordyn = pytest.importorskip("moordyn")
    ref_dir = tmp_path / "moordyn"
    ref_dir.mkdir()
    ref = moordyn.Create(str(_write(ref_dir, NO_LINES, "nolines.dat")))
    assert moordyn.Init(ref, X0, V0) == 0
    assert moordyn.Step(ref, X0, V0, 0.0, 0.1) == pytest.approx(f, rel=1e-6, abs=1e-9)
    moordyn.Close(ref)
    assert md.Close(s) == 0


def test_a_free_point_without_a_line_is_unsupported(tmp_path):
    text = NO_LINES.replace("2 Fixed 0 0.0 -200.0 0 0 0 0", "2 Free 0 0.0 -100.0 10 0 0 0")
    with pytest.raises(md.MoorDynError, match="free point with no line") as info:
        md.Create(str(_write(tmp_path, text, "free.dat")))
    assert info.value.code == md.ERRCODE_NON_IMPLEMENTED and "free.dat:11" in str(info.value)


# ------------------------------------------------------------------ arguments and clocks
@pytest.mark.parametrize("dt", [math.inf, -math.inf, math.nan])
def test_a_non_finite_time_step_is_an_error_and_the_clock_stays(tmp_path, dt):
    s = _initialised(tmp_path)
    md.Step(s, X0, V0, 0.0, 0.1)
    with pytest.raises(md.MoorDynError, match="finite time step") as info:
        md.Step(s, X0, V0, 0.1, dt)
    assert info.value.code == md.ERRCODE_INVALID_VALUE
    assert md.GetTime(s) == pytest.approx(0.1)
    md.Step(s, X0, V0, 0.1, 0.1)   # the system goes on
    assert md.GetTime(s) == pytest.approx(0.2)


def test_indices_are_integers_as_in_moordyn(tmp_path):
    s = _initialised(tmp_path)
    with pytest.raises(TypeError):
        md.GetLine(s, 1.5)
    with pytest.raises(TypeError):
        md.GetLineNodePos(md.GetLine(s, 1), 2.0)
    for bad in (0, 2, 2**32 - 1, 2**70, -1):
        with pytest.raises(md.MoorDynError, match="there is no line") as info:
            md.GetLine(s, bad)
        assert info.value.code == md.ERRCODE_INVALID_VALUE
    assert md.GetLineID(md.GetLine(s, np.int64(1))) == 1


# ------------------------------------------------------------------ physically impossible results
def test_a_fairlead_moved_1km_in_a_tenth_of_a_second_is_a_nan_error(tmp_path):
    """MoorDyn reports NaN here; pymoorfem finds a force far above 10 EA and reports MOORDYN_NAN_ERROR."""
    s = _initialised(tmp_path)
    with pytest.raises(md.MoorDynError, match=r"above 10 EA = 7\.536e\+09 N") as info:
        md.Step(s, [1796.7, 0.0, -14.0], [1e4, 0.0, 0.0], 0.0, 0.1)
    assert info.value.code == md.ERRCODE_NAN_ERROR
    assert "catenary.dat:15" in str(info.value)   # the line of the file that defines line 1


@pytest.mark.parametrize("old,new,field,words", [
    ("7.536000e+08", "1e300", "EA", "above the physical bound"),
    ("7.536000e+08", "2e14", "EA", "above the physical bound"),
    ("835.35 100", f"835.35 {MAX_SEGMENTS + 1}", "NumSegs", "MAX_SEGMENTS"),
    ("796.7 0.0 -14.0 0", "3e15 0.0 -14.0 0", "X Y Z", "MAX_EXTENT"),
    ("1 Fixed 0.0 0.0 -200.0 0 0", "1 Fixed 0.0 0.0 -200.0 1e300 0", "Mass", "MAX_MASS"),
])
def test_absurd_inputs_are_refused_with_file_line_and_field(tmp_path, old, new, field, words):
    with pytest.raises(md.MoorDynError) as info:
        _catenary(tmp_path, old, new)
    err = info.value.__cause__
    assert err.path.endswith("catenary.dat") and err.line is not None and err.field == field
    assert words in str(info.value)


def test_the_finite_element_node_limit(tmp_path):
    k = MAX_FE_NODES // 200 + 1     # 100 segments of order 2: 200·k + 1 nodes
    with pytest.raises(md.MoorDynError, match="MAX_FE_NODES") as info:
        _catenary(tmp_path, "1 disableOutTime", f"1 disableOutTime\n{k} pmf_elements_per_segment")
    assert info.value.code == md.ERRCODE_INVALID_INPUT


def test_element_order_is_bounded(tmp_path):
    with pytest.raises(md.MoorDynError, match=r"pmf_order.*\[1, 8\]"):
        _catenary(tmp_path, "1 disableOutTime", "1 disableOutTime\n50 pmf_order")
    s = _catenary(tmp_path)
    with pytest.raises(md.MoorDynError, match=r"\[1, 8\]") as info:
        md.SetOption(s, "pmf_order", 9)
    assert info.value.code == md.ERRCODE_INVALID_VALUE
    with pytest.raises(md.MoorDynError, match="an integer"):
        md.SetOption(s, "pmf_order", "two")
    assert md.SetOption(s, "pmf_order", 3) == 0 and md.Init(s, X0, V0) == 0


def test_internal_steps_per_coupling_step_are_bounded(tmp_path):
    s = _initialised(tmp_path, "1 disableOutTime", "1 disableOutTime\n1e-12 pmf_dt")
    with pytest.raises(md.MoorDynError, match="MAX_INTERNAL_STEPS") as info:
        md.Step(s, X0, V0, 0.0, 0.1)
    assert info.value.code == md.ERRCODE_INVALID_VALUE
    md.SetDt(s, 0.1 / MAX_INTERNAL_STEPS)   # exactly at the limit: allowed (here 10 000 steps is too slow)
    md.SetDt(s, 0.05)
    md.Step(s, X0, V0, 0.0, 0.1)
    assert md.GetTime(s) == pytest.approx(0.1)


def test_the_static_solve_has_a_wall_time_limit(tmp_path, capsys):
    s = _catenary(tmp_path, "1 disableOutTime", "1 disableOutTime\n1e-9 pmf_static_wall_time")
    assert md.Init(s, X0, V0) == md.ERRCODE_UNHANDLED_ERROR   # MoorDyn's code for an IC that fails
    assert "wall-time limit of 1e-09 s (option pmf_static_wall_time)" in capsys.readouterr().err


def test_a_static_solve_past_its_deadline_names_the_option():
    from pymoorfem.solvers.static import StaticSettings, solve_static
    from pymoorfem.errors import ConvergenceError

    class Spring:   # a 1-DOF spring k q = 1: Newton converges in one step, if it is let
        free = np.array([True])

        def linearize(self, q, shift):
            return np.array([2.0 * q[0] - 1.0]), np.array([[2.0]])

        def solve(self, J, rhs):
            return rhs / J[0, 0]

        def force_scale(self, R):
            return 1.0

        def merit(self, q):
            return None

    assert solve_static(Spring(), np.zeros(1), StaticSettings(wall_time=10.0)).q[0] == pytest.approx(0.5)
    with pytest.raises(ConvergenceError, match="pmf_static_wall_time"):
        solve_static(Spring(), np.zeros(1), StaticSettings(wall_time=0.0))


# ------------------------------------------------------------------ state, files, memory
def test_a_failed_load_changes_nothing(tmp_path):
    s = _initialised(tmp_path)
    md.Step(s, X0, V0, 0.0, 0.1)
    data = bytearray(md.Serialize(s))
    before = md.Step(s, X0, V0, 0.1, 0.0)
    positions = [md.GetLineNodePos(md.GetLine(s, 1), i) for i in range(101)]
    data[24 + 8 * (2 + 40):24 + 8 * (2 + 41)] = np.array([np.nan]).tobytes()   # a NaN node coordinate
    (tmp_path / "nan.bin").write_bytes(bytes(data))
    with pytest.raises(md.MoorDynError, match="NaN") as info:
        md.Load(s, str(tmp_path / "nan.bin"))
    assert info.value.code == md.ERRCODE_NAN_ERROR
    assert md.Step(s, X0, V0, 0.1, 0.0) == before
    assert [md.GetLineNodePos(md.GetLine(s, 1), i) for i in range(101)] == positions
    assert md.GetTime(s) == pytest.approx(0.1)
    (tmp_path / "short.bin").write_bytes(bytes(data[:20]))
    with pytest.raises(md.MoorDynError, match="Serialize") as info:
        md.Load(s, str(tmp_path / "short.bin"))
    assert md.Step(s, X0, V0, 0.1, 0.0) == before


def test_save_to_an_unwritable_path_is_moordyns_invalid_output_file(tmp_path):
    s = _initialised(tmp_path)
    with pytest.raises(md.MoorDynError, match="cannot be written") as info:
        md.Save(s, str(tmp_path / "missing" / "state.bin"))
    assert info.value.code == md.ERRCODE_INVALID_OUTPUT_FILE


def test_close_frees_the_system_even_if_the_handle_is_kept(tmp_path):
    s = _initialised(tmp_path)
    md.RecordOutputs(s, 100)
    system = weakref.ref(md.GetSystem(s))
    line = md.GetLine(s, 1)
    assert md.Close(s) == 0
    gc.collect()
    assert system() is None
    with pytest.raises(md.MoorDynError, match="closed"):
        md.GetLineFairTen(line)
    assert md.Close(s) == md.ERRCODE_INVALID_VALUE


def test_outputs_stream_and_a_record_only_when_asked(tmp_path):
    s = _initialised(tmp_path)
    with pytest.raises(md.MoorDynError, match="RecordOutputs"):
        md.GetOutputs(s)
    md.Close(s)
    s = _catenary(tmp_path)
    md.RecordOutputs(s, 4)
    assert md.Init(s, X0, V0) == 0
    for k in range(10):
        md.Step(s, X0, V0, 0.1 * k, 0.1)
    rec = md.GetOutputs(s)
    assert np.allclose(rec["Time"], [0.7, 0.8, 0.9, 1.0])
    fairlead = np.linalg.norm(md.GetSystem(s).line_end_forces(0)[1])   # FairTen: the end force [N]
    assert rec["FairTen1"][-1] == pytest.approx(fairlead, rel=1e-12)
    md.Close(s)
    rows = (tmp_path / "catenary.out").read_text().splitlines()
    assert len(rows) == 2 + 11   # header, units, t = 0 and ten steps: every row is in the file


def test_two_systems_never_write_the_same_files(tmp_path, capsys):
    """A second live system of the same input writes <base>.2.out (and says so); a closed or dropped
    system's files are free again."""
    a = _initialised(tmp_path)
    b = _catenary(tmp_path)
    assert "catenary.2.out" in capsys.readouterr().err
    assert md.Init(b, [797.7, 0.0, -14.0], V0) == 0
    for k in range(3):
        md.Step(a, X0, V0, 0.1 * k, 0.1)
        md.Step(b, [797.7, 0.0, -14.0], V0, 0.1 * k, 0.1)
    fair_a = np.linalg.norm(md.GetSystem(a).line_end_forces(0)[1])
    fair_b = np.linalg.norm(md.GetSystem(b).line_end_forces(0)[1])
    md.Close(a)
    md.Close(b)
    from pymoorfem.io.out_reader import read_out_file
    _, _, rows_a = read_out_file(tmp_path / "catenary.out")
    _, _, rows_b = read_out_file(tmp_path / "catenary.2.out")
    assert rows_a.shape == rows_b.shape == (4, 3)
    assert rows_a[-1, 1] == pytest.approx(fair_a, rel=1e-6) and rows_b[-1, 1] == pytest.approx(fair_b, rel=1e-6)
    assert fair_b > 1.01 * fair_a   # the second fairlead sits 1 m further out: two systems, two files
    c = _catenary(tmp_path)
    assert md.GetSystem(c) is not None and "catenary.2.out" not in capsys.readouterr().err
    del c   # dropped without Close: its files are released when it is collected
    md.Close(_catenary(tmp_path))
    assert "catenary.2.out" not in capsys.readouterr().err


# ------------------------------------------------------------------ nothing raw escapes
@pytest.mark.parametrize("raised,code", [
    (np.linalg.LinAlgError("singular line Jacobian"), md.ERRCODE_UNHANDLED_ERROR),
    (OverflowError("math range error"), md.ERRCODE_NAN_ERROR),
    (MemoryError(), md.ERRCODE_MEM_ERROR),
    (ValueError("a CableStack needs at least one cable"), md.ERRCODE_UNHANDLED_ERROR),
    (ParameterError("x", 1, "2"), md.ERRCODE_INVALID_VALUE),
])
def test_whatever_the_system_raises_reaches_the_caller_as_a_moordyn_error(tmp_path, monkeypatch, raised, code):
    s = _initialised(tmp_path)
    system = md.GetSystem(s)

    def fail(*args, **kwargs):
        raise raised
    monkeypatch.setattr(system, "step", fail)
    monkeypatch.setattr(system, "step_motion", fail)   # (what moordyn.Step calls)
    monkeypatch.setattr(system, "line_node_tensions", fail)
    with pytest.raises(md.MoorDynError) as info:
        md.Step(s, X0, V0, 0.0, 0.1)
    assert info.value.code == code
    assert isinstance(raised, ParameterError) or type(raised).__name__ in str(info.value)
    with pytest.raises(md.MoorDynError) as info:
        md.GetLineFairTen(md.GetLine(s, 1))
    assert info.value.code == code
    assert " at 0x" not in str(info.value)


def test_a_message_never_prints_an_address():
    err = ParameterError("reference_curve", lambda s: s, "a regular curve")
    assert "0x" not in str(err) and "<function>" in str(err)
