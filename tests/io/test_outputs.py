"""The .out writers against what the real MoorDyn-C (the `moordyn` wheel) writes.

Each MoorDyn run happens in a tmp directory (MoorDyn writes next to its input). Our writers are fed
the values parsed back from MoorDyn's files, so the files must come out byte-identical: header,
units row, column widths and number format.
"""
from __future__ import annotations

import ctypes
import glob
import math
import os
from pathlib import Path

import numpy as np
import pytest

from pymoorfem.errors import InputError
from pymoorfem.io.model import OutputQuantity
from pymoorfem.io.moordyn_input import read
from pymoorfem.io.outputs import (
    BODY_COLUMNS,
    BodyOutputWriter,
    LineOutputWriter,
    MainOutputWriter,
    line_columns,
    line_file_wanted,
    output_due,
    output_paths,
    units_of,
)
from pymoorfem.io.out_reader import read_out_file
from pymoorfem.io.output_record import OutputRecorder

SYSTEM = """\
--------------------- MoorDyn Input File ---------------------------
outputs test: a coupled body holding two lines to a fixed anchor
---------------------- LINE TYPES -----------------------------------
TypeName Diam Mass/m EA     BA/-zeta EI      Cd  Ca  CdAx CaAx
(name)   (m)  (kg/m) (N)    (N-s/-)  (N-m^2) (-) (-) (-)  (-)
chain    0.1  150.0  1.0e9  -1.0     0       1.2 1.0 0.2  0.0
---------------------- BODIES ------------------------------------------------------
ID   Attachment  X0   Y0   Z0   r0    p0    y0   Mass  CG*   I*     Volume  CdA*   Ca*
(#)     (-)      (m)  (m)  (m) (deg) (deg) (deg) (kg)  (m) (kg-m^2) (m^3)   (m^2)  (-)
1    Coupled      0    0  -10    0     0     0     0    0     0       0       0     0
---------------------- POINTS ---------------------------------------
ID Attachment X     Y   Z      Mass Volume CdA Ca
(#) (-)       (m)   (m) (m)    (kg) (m^3)  (m^2) (-)
1  Fixed      400.0 0.0 -100.0 0    0      0   0
2  Body1      0.0   0.0 0.0    0    0      0   0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name)  (#)     (#)     (m)      (-)     (-)
1  chain    1       2       420.0    4      bdsctVDUvKp
2  chain    1       2       420.0    3      pvt
3  chain    1       2       420.0    3      b
---------------------- OPTIONS --------------------------------------
0.001  dtM            internal time step (s)
100.0  WtrDpth        water depth (m)
1      disableOutTime
{write_units} WriteUnits
{dt_out} dtOut
---------------------- OUTPUTS --------------------------------------
FairTen1
AnchTen1
L1N2pz
Line1N3Ten
L1NAtena L1NBTenB
Point2Fz P1px P2sub
B1px B1Ry B1vz B1RVx B1Ax B1RAz B1Fx B1Mz
---------------------- need this line -------------------------------
"""
N_STEPS = 6
DT = 0.1

moordyn = pytest.importorskip("moordyn")


def _pose(k):
    """Coupled body pose and velocity after k steps (nonzero angles to exercise the body file)."""
    x = [0.05 * k, 0.0, -10.0, 0.1, 0.2, 0.3]
    v = [0.5, 0.0, 0.0, 0.0, 0.0, 0.0]
    return x, v


def _run_python_wrapper(path: Path):
    s = moordyn.Create(str(path))
    x, v = _pose(0)
    assert moordyn.Init(s, x, v) == 0
    t = 0.0
    for k in range(1, N_STEPS + 1):
        x, v = _pose(k)
        moordyn.Step(s, x, v, t, DT)
        t += DT
    moordyn.Close(s)


def _run_ctypes(path: Path) -> list[float]:
    """Drive the raw library (to see the internal time t that Step hands back); return the t's."""
    import moordyn as md_pkg
    libs = glob.glob(os.path.join(os.path.dirname(os.path.dirname(md_pkg.__file__)),
                                  "moordyn.libs", "libmoordyn*.so*"))
    if not libs:
        pytest.skip("libmoordyn shared object not found next to the moordyn wheel")
    lib = ctypes.CDLL(libs[0])
    lib.MoorDyn_Create.restype = ctypes.c_void_p
    lib.MoorDyn_Create.argtypes = [ctypes.c_char_p]
    handle = ctypes.c_void_p(lib.MoorDyn_Create(str(path).encode()))
    assert handle.value
    vec = ctypes.c_double * 6
    x, v = _pose(0)
    assert lib.MoorDyn_Init(handle, vec(*x), vec(*v)) == 0
    t, dt, f = ctypes.c_double(0.0), ctypes.c_double(DT), vec()
    times = []
    for k in range(1, N_STEPS + 1):
        x, v = _pose(k)
        assert lib.MoorDyn_Step(handle, vec(*x), vec(*v), f, ctypes.byref(t), ctypes.byref(dt)) == 0
        times.append(t.value)
    lib.MoorDyn_Close(handle)
    return times


@pytest.fixture(scope="module")
def md_run(tmp_path_factory):
    """MoorDyn's files for WriteUnits 1, dtOut 0 (every step)."""
    d = tmp_path_factory.mktemp("md_units")
    path = d / "sys.txt"
    path.write_text(SYSTEM.format(write_units=1, dt_out=0))
    _run_python_wrapper(path)
    return path


@pytest.fixture(scope="module")
def md_throttled(tmp_path_factory):
    """MoorDyn's files for WriteUnits 0, dtOut 0.25, with the internal times of each step."""
    d = tmp_path_factory.mktemp("md_throttled")
    path = d / "sys.txt"
    path.write_text(SYSTEM.format(write_units=0, dt_out=0.25))
    times = _run_ctypes(path)
    return path, times


def _lines(path):
    return Path(path).read_bytes().split(b"\n")


# ------------------------------------------------------------------------------------- main file

def test_main_file_identical_to_moordyn(md_run, tmp_path):
    model = read(md_run)
    names, units, data = read_out_file(md_run.with_suffix(".out"))
    assert names == ("Time",) + tuple(c.name_as_typed for c in model.outputs)
    assert data.shape == (N_STEPS + 1, len(names))
    ours = tmp_path / "ours.out"
    with MainOutputWriter(ours, model.outputs, model.options["WriteUnits"] == 1,
                          model.options["dtOut"]) as w:
        for row in data:
            assert w.write(row[0], row[1:])
    theirs = _lines(md_run.with_suffix(".out"))
    mine = _lines(ours)
    assert mine[0] == theirs[0]          # header
    assert mine[1] == theirs[1]          # units row
    assert mine == theirs                # every row, byte for byte


def test_units_of_every_quantity_as_moordyn_prints_them(md_run):
    model = read(md_run)
    _, units, _ = read_out_file(md_run.with_suffix(".out"))
    assert units[0] == "(s)"
    assert tuple(units_of(c.quantity) for c in model.outputs) == units[1:]
    table = {"PX": "m", "RY": "deg", "VZ": "m/s", "RVX": "deg/s", "AY": "m/s^2",
             "RAZ": "deg/s^2", "TEN": "N", "TENA": "N", "TENB": "N", "FX": "N", "MZ": "N*m",
             "SUB": "(frac)"}
    for q, u in table.items():
        assert units_of(OutputQuantity(q)) == u
    assert units_of("t") == "N"
    with pytest.raises(ValueError, match="unknown"):
        units_of("XYZ")


def test_no_units_row_and_dtout_throttle_as_moordyn(md_throttled, tmp_path):
    path, times = md_throttled
    model = read(path)
    theirs_path = path.with_suffix(".out")
    names, units, data = read_out_file(theirs_path)
    assert units is None
    # MoorDyn's own rows: Init's t = 0 row is dropped when dtOut > 0
    due = [output_due(t, DT, 0.25) for t in times]
    assert not output_due(0.0, 0.0, 0.25)
    assert data.shape[0] == sum(due)
    np.testing.assert_allclose(data[:, 0], [round(t, 4) for t, d in zip(times, due) if d])
    # our writer, fed MoorDyn's internal times, picks the same rows and writes the same bytes
    ours = tmp_path / "ours.out"
    rows = iter(data)
    with MainOutputWriter(ours, model.outputs, write_units=False, dt_out=0.25) as w:
        assert not w.write(0.0, np.zeros(len(model.outputs)))   # Init
        for t, d in zip(times, due):
            vals = next(rows)[1:] if d else np.zeros(len(model.outputs))
            assert w.write(t, vals, dt=DT) == d
    assert _lines(ours) == _lines(theirs_path)


def test_throttle_rule():
    assert all(output_due(t, 0.1, 0.0) for t in (0.0, 0.1, 0.37))
    assert output_due(0.0, 0.0, 0.0)                 # Init row kept with dtOut = 0
    assert not output_due(0.0, 0.0, 0.5)             # ... and dropped with dtOut > 0
    # a row when a multiple of dtOut falls in (t - dt, t]
    assert output_due(0.5, 0.1, 0.5) and not output_due(0.6, 0.1, 0.5)
    assert output_due(1.0, 0.3, 0.25)                # crossing 0.75 → write
    # the rule is stateless: exactly what the floating-point time decides
    assert output_due(0.09999999999999999, 0.1, 0.25)
    assert not output_due(0.10000000000000002, 0.1, 0.25)


def test_writer_dt_defaults_to_time_since_previous_call(tmp_path):
    with MainOutputWriter(tmp_path / "a.out", (), True, 0.25) as w:
        written = [w.write(t, []) for t in np.arange(0.0, 1.01, 0.125)]   # exact binary times
    assert written == [False, False, True, False, True, False, True, False, True]
    text = (tmp_path / "a.out").read_text().splitlines()
    assert text[:2] == ["      Time", "       (s)"]
    assert text[2:] == ["    0.2500", "    0.5000", "    0.7500", "    1.0000"]


def test_throttle_inherits_moordyn_rounding():
    # (floor((0.6 - 0.1) / 0.2) + 1) * 0.2 = 3 * 0.2 = 0.6000000000000001 > 0.6: MoorDyn skips the
    # row at t = 0.6 and writes it one step later (0.7 covers 0.6000000000000001).
    assert not output_due(0.6, 0.6 - 0.5, 0.2)
    assert output_due(0.7, 0.7 - 0.6, 0.2)


def test_main_writer_errors(tmp_path, md_run):
    model = read(md_run)
    w = MainOutputWriter(tmp_path / "x.out", model.outputs, True, 0.0)
    with pytest.raises(ValueError, match="values given for"):
        w.write(0.0, [1.0])
    w.close()
    assert w.closed
    with pytest.raises(ValueError, match="closed"):
        w.write(0.0, np.zeros(len(model.outputs)))
    with pytest.raises(ValueError, match="dt_out"):
        MainOutputWriter(tmp_path / "y.out", (), True, -1.0)


# ------------------------------------------------------------------------------------- line files

_KEYS = [("positions", "p", 3, "node"), ("curvature", "K", 1, "node"),
         ("velocities", "v", 3, "node"), ("fluid_velocity", "U", 3, "node"),
         ("drag", "D", 3, "node"), ("viv", "V", 3, "node"), ("segment_tension", "t", 1, "seg"),
         ("damping", "c", 3, "seg"), ("strain", "s", 1, "seg"), ("strain_rate", "d", 1, "seg"),
         ("seabed", "b", 3, "node")]


def _line_kwargs(row, flags, n):
    """Split a line-file row (without time) into LineOutputWriter keywords."""
    kw, i = {}, 0
    for key, flag, width, where in _KEYS:
        if flag not in flags:
            continue
        rows = n + 1 if where == "node" else n
        cnt = rows * width
        kw[key] = row[i:i + cnt].reshape((rows, 3) if width == 3 else (rows,))
        i += cnt
    assert i == row.size
    return kw


@pytest.mark.parametrize("line_id", [1, 2])
def test_line_file_identical_to_moordyn(md_run, tmp_path, line_id):
    model = read(md_run)
    line = model.line(line_id)
    theirs = md_run.parent / f"sys_Line{line_id}.out"
    names, units, data = read_out_file(theirs)
    assert (names[1:], units[1:]) == line_columns(line.output_flags, line.n_segments)
    ours = tmp_path / "ours_line.out"
    with LineOutputWriter(ours, line_id, line.output_flags, line.n_segments) as w:
        for row in data:
            w.write(row[0], **_line_kwargs(row[1:], line.output_flags, line.n_segments))
    assert _lines(ours) == _lines(theirs)


def test_line_file_flag_order_and_creation_rule(md_run):
    # flags "bdsctVDUvKp" → columns in the fixed order p K v U D V t c s d b
    names, units, _ = read_out_file(md_run.parent / "sys_Line1.out")
    firsts = [names.index(n) for n in ("Node0px", "Node0Ku", "Node0vx", "Node0Ux", "Node0Dx",
                                       "Node0Vx", "Seg1Te", "Seg1cx", "Seg1St", "Seg1dSt",
                                       "Node0bx")]
    assert firsts == sorted(firsts)
    assert {units[names.index(n)] for n in ("Node4pz", "Node0Ku", "Node1vy", "Seg4St",
                                            "Seg2dSt")} == {"(m)", "(1/m)", "(m/s)", "(-)",
                                                            "(-/s)"}
    # line 3 only asks for "b": MoorDyn writes no file for it
    assert not (md_run.parent / "sys_Line3.out").exists()
    assert not line_file_wanted("b") and not line_file_wanted("-") and not line_file_wanted("")
    assert all(line_file_wanted(f) for f in "pvUDVKctsd")


def test_line_file_throttled_without_units_as_moordyn(md_throttled, tmp_path):
    path, times = md_throttled
    model = read(path)
    line = model.line(2)
    theirs = path.parent / "sys_Line2.out"
    names, units, data = read_out_file(theirs)
    assert units is None
    ours = tmp_path / "l.out"
    rows = iter(data)
    zero = {k: np.zeros((4, 3)) for k in ("positions", "velocities")}
    with LineOutputWriter(ours, 2, line.output_flags, 3, write_units=False, dt_out=0.25) as w:
        w.write(0.0, segment_tension=np.zeros(3), **zero)
        for t in times:
            if output_due(t, DT, 0.25):
                assert w.write(t, dt=DT, **_line_kwargs(next(rows)[1:], "pvt", 3))
            else:
                assert not w.write(t, dt=DT, segment_tension=np.zeros(3), **zero)
    assert _lines(ours) == _lines(theirs)


def test_line_writer_missing_or_misshaped_quantity(tmp_path):
    with LineOutputWriter(tmp_path / "l.out", 7, "pt", 3) as w:
        with pytest.raises(ValueError, match="line 7: output flag 't' needs segment_tension"):
            w.write(0.0, positions=np.zeros((4, 3)))
        with pytest.raises(ValueError, match=r"positions must have shape \(4, 3\)"):
            w.write(0.0, positions=np.zeros((3, 3)), segment_tension=np.zeros(3))
        # quantities not asked for are ignored
        assert w.write(0.0, positions=np.zeros((4, 3)), segment_tension=np.ones(3),
                       strain=np.zeros(3))
    with pytest.raises(ValueError, match="n_segments"):
        LineOutputWriter(tmp_path / "m.out", 1, "p", 0)


def test_moorpy_reads_our_files(tmp_path):
    moorpy = pytest.importorskip("moorpy")
    src = (tmp_path / "tiny.txt")
    src.write_text(SYSTEM.split("---------------------- BODIES")[0] + """\
---------------------- POINTS ---------------------------------------
ID Attachment X     Y   Z      Mass Volume CdA Ca
(#) (-)       (m)   (m) (m)    (kg) (m^3)  (m^2) (-)
1  Fixed      400.0 0.0 -100.0 0    0      0   0
2  Coupled    0.0   0.0 -10.0  0    0      0   0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name)  (#)     (#)     (m)      (-)     (-)
1  chain    1       2       420.0    10      pt
---------------------- OPTIONS --------------------------------------
100.0  WtrDpth        water depth (m)
---------------------- OUTPUTS --------------------------------------
FairTen1
AnchTen1
---------------------- need this line -------------------------------
""")
    model = read(src)
    n = model.line(1).n_segments
    paths = output_paths(src, line_ids=[1])
    with MainOutputWriter(paths["main"], model.outputs, True, 0.0) as w, \
            LineOutputWriter(paths["line"][1], 1, "pt", n) as wl:
        for k in range(4):
            t = 0.5 * k
            w.write(t, [1e5 + k, 2e5 - k])
            pos = np.c_[np.linspace(400, 0, n + 1), np.zeros(n + 1),
                        np.linspace(-100, -10, n + 1) + 0.1 * k]
            wl.write(t, positions=pos, segment_tension=np.full(n, 1e5 + k))
    ms = moorpy.System(file=str(src), dirname=str(tmp_path) + os.sep, rootname="tiny", qs=0,
                       Fortran=False)
    np.testing.assert_allclose(ms.data[:, ms.ch["FairTen1"]], [1e5, 1e5 + 1, 1e5 + 2, 1e5 + 3])
    line = ms.lineList[0]
    np.testing.assert_allclose(line.Tdata, [0.0, 0.5, 1.0, 1.5])
    assert line.xp.shape == (4, n + 1)
    np.testing.assert_allclose(line.zp[:, -1], [-10.0, -9.9, -9.8, -9.7])
    np.testing.assert_allclose(line.Te[:, 0], [1e5, 1e5 + 1, 1e5 + 2, 1e5 + 3])


# ------------------------------------------------------------------------------------- body file

def test_body_file_identical_to_moordyn(md_run, tmp_path):
    theirs = md_run.parent / "sys_Body1.out"
    names, units, data = read_out_file(theirs)
    assert names == BODY_COLUMNS and data.shape == (N_STEPS + 1, 7)
    # no header whatever WriteUnits; angles in degrees
    assert np.allclose(data[0, 4:], np.degrees([0.1, 0.2, 0.3]), rtol=1e-5)
    ours = tmp_path / "b.out"
    with BodyOutputWriter(ours, 1) as w:
        for row in data:
            w.write(row[0], row[1:4], np.radians(row[4:]))
    assert _lines(ours) == _lines(theirs)


def test_body_file_format_details(tmp_path):
    with BodyOutputWriter(tmp_path / "b.out", 1, dt_out=0.0) as w:
        w.write(0.0, [0.0, -0.0, 1e-5], [0.0, 0.0, math.pi])
        w.write(12.5, [123456789.0, 1.0 / 3.0, -10.0], [-0.0, 0.0, 0.0])
    assert (tmp_path / "b.out").read_text() == ("0\t 0\t -0\t 1e-05\t 0\t 0\t 180\n"
                                                "12.5\t 1.23457e+08\t 0.333333\t -10\t -0\t 0\t 0\n")
    with BodyOutputWriter(tmp_path / "c.out", 2) as w:
        with pytest.raises(ValueError, match="body 2"):
            w.write(0.0, [0, 0], [0, 0, 0])


# ------------------------------------------------------------------------------------- file names

@pytest.mark.parametrize("name, base", [("lines.txt", "lines"), ("a.b.txt", "a.b"),
                                        ("noext", "noext"), (".dotonly", ""),
                                        ("sub.d/x.dat", "sub.d/x")])
def test_output_paths_as_moordyn(tmp_path, name, base):
    minimal = SYSTEM.split("---------------------- POINTS")[0].split("---------------------- BODIES")
    text = ("--------------------- MoorDyn Input File ---------------------------\nmin\n"
            "---------------------- BODIES" + minimal[1] +
            "---------------------- OPTIONS --------------------------------------\n"
            "0.001  dtM\n100.0  WtrDpth\n1      disableOutTime\n"
            "---------------------- need this line -------------------------------\n")
    src = tmp_path / name
    src.parent.mkdir(parents=True, exist_ok=True)
    src.write_text(text)
    s = moordyn.Create(str(src))
    moordyn.Init(s, _pose(0)[0], _pose(0)[1])
    moordyn.Close(s)
    paths = output_paths(src, body_ids=[1], line_ids=[2])
    assert paths["main"] == tmp_path / f"{base}.out"
    assert paths["body"][1] == tmp_path / f"{base}_Body1.out"
    assert paths["line"][2] == tmp_path / f"{base}_Line2.out"
    assert paths["rod"] == {}
    made = sorted(p.name for p in src.parent.iterdir() if p.name.endswith(".out"))
    assert made == sorted([paths["main"].name, paths["body"][1].name])


# ------------------------------------------------------------------------------------- recorder, reader

def test_recorder_matches_file(md_run, tmp_path):
    model = read(md_run)
    _, _, data = read_out_file(md_run.with_suffix(".out"))
    rec = OutputRecorder(model.outputs)
    with MainOutputWriter(tmp_path / "o.out", model.outputs, True, 0.0) as w:
        for row in data:
            rec.append(row[0], row[1:])
            w.write(row[0], row[1:])
    arrays = rec.as_arrays()
    names, _, back = read_out_file(tmp_path / "o.out")
    assert list(arrays) == list(names)
    for k, name in enumerate(names):
        np.testing.assert_allclose(arrays[name], back[:, k], rtol=1e-7)
    assert rec.values.shape == (len(data), len(model.outputs)) and len(rec) == len(data)


def test_recorder_throttle_and_duplicate_names(md_run):
    model = read(md_run)
    chans = (model.outputs[0], model.outputs[0])
    rec = OutputRecorder(chans, dt_out=0.5)
    for t in (0.0, 0.25, 0.5, 0.75, 1.0):
        rec.append(t, [t, -t])
    arrays = rec.as_arrays()
    assert list(arrays) == ["Time", "FairTen1", "FairTen1#2"]
    np.testing.assert_array_equal(arrays["Time"], [0.5, 1.0])
    np.testing.assert_array_equal(arrays["FairTen1#2"], [-0.5, -1.0])
    assert OutputRecorder(()).values.shape == (0, 0)


def test_reader_errors_and_long_names(tmp_path):
    bad = tmp_path / "bad.out"
    bad.write_text("      Time                   A\n       (s)                   N\n"
                   "    0.0000       1.0000000e+00\n    0.1000               abc\n")
    with pytest.raises(InputError, match=r"bad.out:4"):
        read_out_file(bad)
    short = tmp_path / "short.out"
    short.write_text("      Time                   A\n    0.0000\n")
    with pytest.raises(InputError, match="1 values for 2 columns"):
        read_out_file(short)
    empty = tmp_path / "empty.out"
    empty.write_text("")
    with pytest.raises(InputError, match="empty"):
        read_out_file(empty)
    # a 20-character channel name touches its neighbour, as in MoorDyn; the reader splits on the grid
    from pymoorfem.io.model import OutputChannel, OutputObject
    long_name = "L1N2pz_____________X"[:20]
    ch = [OutputChannel("FairTen1", OutputObject.LINE, 1, None, None, OutputQuantity.TEN, 1),
          OutputChannel(long_name, OutputObject.LINE, 1, 2, None, OutputQuantity.PZ, 2)]
    with MainOutputWriter(tmp_path / "long.out", ch, True, 0.0) as w:
        w.write(0.0, [1.0, 2.0])
    names, units, data = read_out_file(tmp_path / "long.out")
    assert names == ("Time", "FairTen1", long_name) and units == ("(s)", "N", "m")
    np.testing.assert_array_equal(data, [[0.0, 1.0, 2.0]])
