"""Water kinematics side by side with the real MoorDyn (``moordyn`` package) on the r-test water files.

Each case takes the options of a real deck (WaveKin, Currents, dtWave, UnifyCurrentGrid, WtrDpth,
SeafloorFile) and its water files, and compares ``GetWavesKin`` of MoorDyn with
:meth:`WaterKinematics.kinematics_at` at the same points and times. MoorDyn runs on a small probe deck
in a copy of the case folder (its water files are read by fixed name from the deck's folder); large wave
grids are thinned to keep memory small, which changes where both interpolate but not what.
"""
from __future__ import annotations

import ctypes
import glob
import importlib.util
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from pymoorfem.io import water_kinematics as wk
from pymoorfem.io.bathymetry import read_seafloor_file
from pymoorfem.io.moordyn_input import read
from pymoorfem.physics.seafloor import Seafloor
from pymoorfem.physics.water_kinematics import build_water_kinematics
from pymoorfem.physics.waves import wave_number

moordyn = pytest.importorskip("moordyn")

CASES = Path(__file__).resolve().parents[2] / "r-test-cases"
SEAFLOOR = CASES / "mdc_seafloor" / "3D_seafloor" / "seafloor_profile_3d.txt"
G = 9.80665

PROBE = """--------------------- MoorDyn Input File ------------------------------------
probe of the water kinematics
----------------------- LINE TYPES ------------------------------------------
TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx
(name) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)
rope 0.05 10 1.0e5 -1.0 0 1.0 1.0 0.0 0.0
---------------------- POINTS --------------------------------
ID Type X Y Z Mass Volume CdA Ca
(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)
1 Fixed -5 0.0 -19.0 0 0 0 0
2 Fixed 5 0.0 -19.0 0 0 0 0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name) (#) (#) (m) (-) (-)
1 rope 1 2 10.5 2 -
---------------------- OPTIONS -----------------------------------------
0.01 dtM
0.0 TmaxIC
1 disableOutTime
1 disableOutput
{options}
------------------------- need this line --------------------------------------
"""


def deck_options(deck: Path, **overrides) -> dict:
    """The water options of a real deck, as MoorDyn reads them (with ``overrides``)."""
    o = read(deck).options
    opts = dict(WaveKin=o["WaveKin"], Currents=o["Currents"], dtWave=o["dtWave"], WtrDpth=o["WtrDpth"],
                UnifyCurrentGrid=o["UnifyCurrentGrid"], SeafloorFile=o["SeafloorFile"])
    opts.update(overrides)
    return opts


def thinned_grid(src: Path, dst: Path, step_x: int, step_z: int) -> None:
    grid = wk.read_water_grid(src)
    lines = ["thinned copy of " + src.name, "x, y, z lists", "(m)"]
    for axis, step in ((grid.x, step_x), (grid.y, 1), (grid.z, step_z)):
        lines += ["1", " ".join(repr(float(v)) for v in axis[::step])]
    dst.write_text("\n".join(lines) + "\n")


def case_folder(tmp_path: Path, case: str, thin=None) -> Path:
    folder = tmp_path / case.replace("/", "_")
    shutil.copytree(CASES / case, folder)
    if thin is not None and (folder / "water_grid.txt").exists():
        thinned_grid(CASES / case / "water_grid.txt", folder / "water_grid.txt", *thin)
    return folder


def moordyn_system(folder: Path, opts: dict):
    """(Init's return code, the system) of the probe deck with ``opts``, in ``folder``."""
    lines = [f"{opts[k]} {k}" for k in ("WaveKin", "Currents", "dtWave", "WtrDpth", "UnifyCurrentGrid")]
    if opts["SeafloorFile"]:
        lines.append(f"{SEAFLOOR} SeafloorFile")
    (folder / "probe.txt").write_text(PROBE.format(options="\n".join(lines)))
    system = moordyn.Create(str(folder / "probe.txt"))
    return moordyn.Init(system, [], []), system


def moordyn_kinematics(folder: Path, opts: dict, points, times):
    """MoorDyn's (U, Ud, zeta, PDyn) at ``points`` for each time, on the probe deck in ``folder``."""
    rc, system = moordyn_system(folder, opts)
    assert rc == 0
    waves, floor = moordyn.GetWaves(system), moordyn.GetSeafloor(system)
    t, out = 0.0, []
    for target in times:
        while t < target - 1e-12:
            dt = min(0.25, target - t)
            moordyn.Step(system, [], [], t, dt)
            t += dt
        rows = [moordyn.GetWavesKin(waves, *map(float, p), floor) for p in points]
        out.append([np.array([r[0] for r in rows]), np.array([r[1] for r in rows]), np.array([r[2] for r in rows]),
                    np.array([r[3] for r in rows])])
    moordyn.Close(system)
    return out


def ours(folder: Path, opts: dict):
    seafloor = Seafloor.from_bathymetry(read_seafloor_file(SEAFLOOR)) if opts["SeafloorFile"] else None
    files = wk.read_water_kinematics_files(folder, opts["WaveKin"], opts["Currents"])
    return build_water_kinematics(files, depth=opts["WtrDpth"], dt_wave=opts["dtWave"],
                                  unify_current_grid=bool(opts["UnifyCurrentGrid"]), seafloor=seafloor)


def points_in(box, n=24, seed=7):
    rng = np.random.default_rng(seed)
    (x0, x1), (y0, y1), (z0, z1) = box
    return np.column_stack([rng.uniform(x0, x1, n), rng.uniform(y0, y1, n), rng.uniform(z0, z1, n)])


def assert_agree(water, md, points, times, rel, skip_pdyn=False):
    """max |ours − MoorDyn| ≤ rel · max |MoorDyn| for U, Ud, ζ (and p_dyn), at every time."""
    names = ("U", "Ud", "zeta", "PDyn")
    for t, theirs in zip(times, md):
        got = water.kinematics_at(points, t)
        for name, a, b in zip(names, got, theirs):
            if skip_pdyn and name == "PDyn":
                continue
            scale = max(np.abs(b).max(), 1e-12)
            assert np.abs(a - b).max() <= rel * scale, (name, t, np.abs(a - b).max(), scale)


GRID_BOX = ((-440.0, 45.0), (-2.5, 2.5), (-52.0, 3.0))
SINGLE = 5e-6
"""MoorDyn parses dtWave in single precision (0.15 → 0.15000000596 s): its samples drift by ~1e-6 relative."""
TIMES = (0.0, 0.3, 3.75, 7.1, 14.9, 15.3, 22.0)

CASES_VS_MOORDYN = [
    # (case folder, deck, overrides, thinning (x step, z step), points box, relative tolerance)
    ("mdc_wavekin_2", "wavekin_2.txt", {}, (25, 4), GRID_BOX, 1e-6),                        # WaveKin 2 + Currents 1
    ("mdc_wavekin_2", "wavekin_2.txt", {"UnifyCurrentGrid": 0}, (25, 4), GRID_BOX, 1e-6),   # currents kept apart
    ("mdc_wavekin_2", "wavekin_3.txt", {}, (25, 4), GRID_BOX, SINGLE),                      # WaveKin 3, dtWave 0.15
    ("mdc_wavekin_2", "wavekin_3.txt", {"dtWave": 0.25}, (25, 4), GRID_BOX, 1e-6),
    ("mdc_wavekin_2", "wavekin_3_curr2.txt", {}, (25, 4), GRID_BOX, SINGLE),                # + dynamic currents
    ("mdc_wavekin_2", "wavekin_3_curr2.txt", {"UnifyCurrentGrid": 1}, (25, 4), GRID_BOX, SINGLE),
    ("mdc_wavekin_2", "wavekin_3_curr5.txt", {}, (25, 4), ((-35.0, 45.0), (-2.5, 2.5), (-28.0, 3.0)), SINGLE),
    ("mdc_wavekin_3", "test_dynamic_currents.txt", {}, None, ((-50.0, 50.0), (-5.0, 5.0), (-60.0, 5.0)), 1e-12),
    ("mdc_wavekin_4", "hanging_lines.txt", {}, None, ((-35.0, 60.0), (-3.0, 3.0), (-28.0, 8.0)), 1e-12),
    ("mdc_wavekin_7", "wavekin_7.txt", {}, None, GRID_BOX, 1e-6),
    ("mdc_wavekin_2", "wavekin_3.txt", {"WaveKin": 0, "Currents": 1}, None, GRID_BOX, 1e-12),
    ("mdc_wavekin_2", "wavekin_3.txt", {"WaveKin": 1, "Currents": 1}, None, GRID_BOX, 1e-12),
]


@pytest.mark.parametrize("case, deck, overrides, thin, box, rel", CASES_VS_MOORDYN,
                         ids=[f"{c}/{d}{'-' + '-'.join(f'{k}{v}' for k, v in o.items()) if o else ''}"
                              for c, d, o, *_ in CASES_VS_MOORDYN])
def test_kinematics_agree_with_moordyn(tmp_path, case, deck, overrides, thin, box, rel):
    opts = deck_options(CASES / case / deck, **overrides)
    folder = case_folder(tmp_path, case, thin)
    points = points_in(box)
    md = moordyn_kinematics(folder, opts, points, TIMES)
    water = ours(folder, opts)
    assert_agree(water, md, points, TIMES, rel, skip_pdyn=opts["WaveKin"] == 7)
    if opts["WaveKin"] == 7:       # MoorDyn-C 2.7 leaves p_dyn at 0 for WaveKin 7; here it is ρ g P Re E
        assert all(not m[3].any() for m in md)


@pytest.mark.parametrize("wave_kin", [3, 7])
def test_waves_over_the_3d_seafloor_agree_with_moordyn(tmp_path, wave_kin):
    """Over the bathymetry the waves use its mean depth (−30 m, not WtrDpth = 30 … 50 m) and the local
    seabed in the stretching; MoorDyn reads the bathymetry in single precision."""
    opts = deck_options(CASES / "mdc_seafloor" / "3D_seafloor" / "hanging_lines.txt", WtrDpth=50.0)
    if wave_kin == 7:
        opts.update(WaveKin=7)
    folder = case_folder(tmp_path, "mdc_seafloor/3D_seafloor", thin=(20, 2))
    if wave_kin == 7:
        shutil.copy(CASES / "mdc_wavekin_7" / "wave_frequencies.txt", folder)
    points = points_in(((-60.0, 60.0), (-2.5, 2.5), (-45.0, 3.0)))
    md = moordyn_kinematics(folder, opts, points, TIMES[:5])
    assert_agree(ours(folder, opts), md, points, TIMES[:5], 5e-6, skip_pdyn=wave_kin == 7)


def test_dynamic_current_with_uneven_times_agrees_with_moordyn(tmp_path):
    """Currents 2 resampled at the smallest time step (2 s) of rows at 0, 2 and 5 s, periodic over 6 s."""
    (tmp_path / "current_profile_dynamic.txt").write_text(
        "h\nh\nh\nh\n-20.0 -10.0 0.0\nh\n0.0 1 2 3 0.1 0.2 0.3\n2.0 2 3 4 0.2 0.3 0.4\n5.0 5 6 7 0.5 0.6 0.7\n")
    opts = dict(WaveKin=0, Currents=2, dtWave=0.25, WtrDpth=50.0, UnifyCurrentGrid=1, SeafloorFile="")
    points = points_in(((-10.0, 10.0), (-1.0, 1.0), (-30.0, 5.0)))
    times = (0.0, 1.0, 3.0, 3.5, 4.5, 5.5, 7.25, 9.0)
    md = moordyn_kinematics(tmp_path, opts, points, times)
    assert_agree(ours(tmp_path, opts), md, points, times, 1e-12)


def test_moordyn_skips_the_first_row_of_the_4d_current_file(tmp_path):
    """MoorDyn-C 2.7 reads ``current_profile_4d.txt`` from its 7th line, so the node of line 6 stays 0;
    pymoorfem reads every row (here ux = −5 m/s at (−50, −2, −30) m, t = 0)."""
    opts = deck_options(CASES / "mdc_wavekin_4" / "hanging_lines.txt")
    folder = case_folder(tmp_path, "mdc_wavekin_4")
    corner = np.array([[-50.0, -2.0, -30.0]])
    md = moordyn_kinematics(folder, opts, corner, [0.0])
    assert md[0][0][0, 0] == 0.0
    assert ours(folder, opts).kinematics_at(corner, 0.0).velocity[0, 0] == -5.0


def test_below_and_beside_the_4d_grid_moordyn_holds_the_edge_value_as_ours(tmp_path, caplog):
    """wavekin_3_curr5 below the 4-D grid's lowest level (z < −30 m) and beyond its x and y ends: MoorDyn holds
    the edge values, as ours does (no extrapolation). Its differences from ours there (−3.25 against −4.5 m/s at
    (−45, 0, −40) m, t = 0) all come from the first row it skips: ours read from a copy of the file with that
    row zeroed agree everywhere; reading the original warns about that row."""
    opts = deck_options(CASES / "mdc_wavekin_2" / "wavekin_3_curr5.txt", WaveKin=0)
    folder = case_folder(tmp_path / "original", "mdc_wavekin_2", (25, 4))
    rng = np.random.default_rng(11)
    points = np.column_stack([rng.uniform(-60.0, 60.0, 40), rng.uniform(-3.0, 3.0, 40), rng.uniform(-50.0, -25.0, 40)])
    points[:4] = [[-45.0, 0.0, -40.0], [-45.0, -2.0, -29.5], [-55.0, -2.5, -45.0], [0.0, 0.0, -40.0]]
    times = (0.0, 3.0, 7.5, 14.9, 20.0)
    md = moordyn_kinematics(folder, opts, points, times)
    with caplog.at_level("WARNING", logger="pymoorfem.io.water_kinematics"):
        as_read = ours(folder, opts)
    assert any("skips this first row" in r.getMessage() for r in caplog.records)
    assert md[0][0][0, 0] == pytest.approx(-3.25) and as_read.kinematics_at(points[:1], 0.0).velocity[0, 0] == -4.5
    zeroed = case_folder(tmp_path / "zeroed", "mdc_wavekin_2", (25, 4))
    lines = (zeroed / "current_profile_4d.txt").read_text().splitlines()
    lines[5] = " ".join(lines[5].split()[:4] + ["0", "0", "0"])
    (zeroed / "current_profile_4d.txt").write_text("\n".join(lines) + "\n")
    assert_agree(ours(zeroed, opts), md, points, times, SINGLE)


@pytest.mark.parametrize("node_mode, grid_mode", [(4, 2), (5, 3)])
def test_node_modes_are_moordyns_grid_modes_at_the_nodes(tmp_path, node_mode, grid_mode):
    """MoorDyn-C 2.7 computes still water for WaveKin 5 and 6, Currents 3 and 4, and WaveKin 4 with a
    current, and fails Init (-6) for WaveKin 4 alone; ours sum the spectrum at the point, which equals
    MoorDyn's WaveKin 2/3 grid at its nodes and samples."""
    opts = deck_options(CASES / "mdc_wavekin_2" / "wavekin_3.txt", dtWave=0.25, Currents=0)
    folder = case_folder(tmp_path, "mdc_wavekin_2", thin=(50, 8))
    probe = points_in(GRID_BOX, n=4)
    for idle in ({"WaveKin": 5}, {"WaveKin": 6}, {"WaveKin": 4, "Currents": 3}, {"WaveKin": 0, "Currents": 3},
                 {"WaveKin": 0, "Currents": 4}):
        still = moordyn_kinematics(folder, {**opts, **idle}, probe, [1.0])[0]
        assert not any(np.any(part) for part in still)
    rc, system = moordyn_system(folder, {**opts, "WaveKin": 4})
    moordyn.Close(system)
    assert rc == -6
    grid = wk.read_water_grid(folder / "water_grid.txt")
    node = ours(folder, {**opts, "WaveKin": node_mode})
    rng = np.random.default_rng(0)
    x, y, zs = rng.choice(grid.x, 12), rng.choice(grid.y, 12), rng.choice(grid.z[grid.z <= 0], 12)
    dt = 0.25 if grid_mode == 3 else 2 * math.pi / 0.05 / 240
    for n in (0, 3, 11):
        t = n * dt
        zeta = node.kinematics_at(np.column_stack([x, y, 0 * x]), t).elevation
        z = (zs + 50.0) * (zeta + 50.0) / 50.0 - 50.0              # the physical z whose stretched z is a node
        pts = np.column_stack([x, y, z])
        md = moordyn_kinematics(folder, {**opts, "WaveKin": grid_mode}, pts, [t])[0]
        assert np.abs(md[2]).max() > 0.1
        assert_agree(node, [md], pts, [t], 1e-6)


def test_seafloor_getters_agree_with_moordyn(tmp_path):
    opts = deck_options(CASES / "mdc_seafloor" / "seafloor.txt")
    folder = case_folder(tmp_path, "mdc_seafloor")
    (folder / "probe.txt").write_text(PROBE.format(options=f"0 WaveKin\n500 WtrDpth\n{SEAFLOOR} SeafloorFile"))
    system = moordyn.Create(str(folder / "probe.txt"))
    floor = moordyn.GetSeafloor(system)
    sea = Seafloor.from_bathymetry(read_seafloor_file(SEAFLOOR))
    assert opts["SeafloorFile"].endswith("seafloor_profile_3d.txt")
    pts = points_in(((-70.0, 70.0), (-3.0, 3.0), (0.0, 0.0)), n=40)
    want = [moordyn.GetDepthAt(floor, x, y) for x, y in pts[:, :2]]
    np.testing.assert_allclose(sea.z_at(pts[:, 0], pts[:, 1]), want, rtol=1e-6)
    assert sea.mean_z == pytest.approx(moordyn.GetAverageDepth(floor), rel=1e-6)
    assert sea.highest_z == pytest.approx(moordyn.GetMinDepth(floor), rel=1e-6)
    moordyn.Close(system)


def _moordyn_library():
    spec = importlib.util.find_spec("moordyn")
    found = sorted(glob.glob(str(Path(spec.origin).resolve().parent.parent / "moordyn.libs" / "libmoordyn*.so*")))
    return ctypes.CDLL(found[0]) if found else None


def test_wave_number_agrees_with_moordyns_seven_digits():
    """MoorDyn's ``WaveNumber`` (Newman's approximation plus one Newton step) is good to ~7 digits;
    ours solves the dispersion relation to round-off."""
    lib = _moordyn_library()
    if lib is None:
        pytest.skip("libmoordyn not found next to the moordyn package")
    lib.WaveNumber.restype = ctypes.c_double
    lib.WaveNumber.argtypes = [ctypes.c_double] * 3
    for h in (5.0, 50.0, 500.0):
        omega = np.geomspace(0.01, 5.0, 40)
        theirs = np.array([lib.WaveNumber(w, G, h) for w in omega])
        np.testing.assert_allclose(wave_number(omega, G, h), theirs, rtol=2e-7)
