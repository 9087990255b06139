"""VTK output (pymoorfem.facade.vtk, pymoorfem.io.vtk, ``run --vtk``), read back with VTK's own readers."""
from __future__ import annotations

import json

import numpy as np
import pytest

import pymoorfem.moordyn as md
from pymoorfem.cli import main

vtk = pytest.importorskip("vtk")
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

OC4 = "md_5MW_OC4Semi/moordyn.dat"


def read_vtp(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    assert reader.GetErrorCode() == 0
    return reader.GetOutput()


def arrays(data, where):
    fields = data.GetPointData() if where == "point" else data.GetCellData()
    return {fields.GetArrayName(k): vtk_to_numpy(fields.GetArray(k)) for k in range(fields.GetNumberOfArrays())}


@pytest.fixture
def oc4(case):
    path = case(OC4)
    system = md.Create(str(path))
    md.Init(system, md.GetSystem(system).file_coupled_state(), np.zeros(9))
    yield system, path
    md.Close(system)


def test_line_vtk_holds_moordyns_arrays(oc4, tmp_path):
    system, _ = oc4
    line = md.GetLine(system, 2)
    assert md.SaveLineVTK(line, str(tmp_path / "line2.vtp")) == 0
    data = read_vtp(tmp_path / "line2.vtp")
    n = md.GetLineN(line)
    assert data.GetNumberOfPoints() == n + 1 and data.GetNumberOfCells() == n
    points = vtk_to_numpy(data.GetPoints().GetData())
    for i in (0, 7, n):
        assert points[i] == pytest.approx(md.GetLineNodePos(line, i), abs=1e-9)
    p, c = arrays(data, "point"), arrays(data, "cell")
    assert set(p) == {"rd", "Kurv", "M", "Fnet", "Drag", "U"} and set(c) == {"lstr", "ldstr", "V", "T", "F"}
    assert p["M"].shape == (n + 1, 9) and p["M"][3] == pytest.approx(np.ravel(md.GetLineNodeM(line, 3)))
    assert p["Fnet"][n] == pytest.approx(md.GetLineNodeForce(line, n))
    # segment lengths add up to more than the unstretched length (the chain is stretched a little, and
    # chords of the curve), the segments' tensions are MoorDyn's node tensions at the ends
    assert c["lstr"].sum() == pytest.approx(md.GetLineUnstretchedLength(line), rel=2e-3)
    assert np.linalg.norm(c["T"][-1]) == pytest.approx(md.GetLineFairTen(line), rel=1e-12)
    assert c["V"] == pytest.approx(np.pi / 4 * 0.0766 ** 2 * c["lstr"])


def test_save_vtk_multiblock_bodies_points_lines(oc4, tmp_path):
    system, _ = oc4
    assert md.SaveVTK(system, str(tmp_path / "oc4.vtm")) == 0
    reader = vtk.vtkXMLMultiBlockDataReader()
    reader.SetFileName(str(tmp_path / "oc4.vtm"))
    reader.Update()
    blocks = reader.GetOutput()
    assert blocks.GetNumberOfBlocks() == 6 + 3             # 6 points, then 3 lines (no bodies)
    fairlead = blocks.GetBlock(3)                           # point 4
    assert vtk_to_numpy(fairlead.GetPoints().GetData())[0] == pytest.approx([20.434, 35.393, -14.0])
    assert arrays(fairlead, "point")["Fnet"][0] == pytest.approx(md.GetPointForce(md.GetPoint(system, 4)))
    assert blocks.GetBlock(8).GetNumberOfPoints() == 21
    point = md.GetPoint(system, 5)
    assert md.SavePointVTK(point, str(tmp_path / "p5.vtp")) == 0
    assert read_vtp(tmp_path / "p5.vtp").GetNumberOfVerts() == 1


def test_save_vtk_errors(oc4, tmp_path):
    system, _ = oc4
    (tmp_path / "file").write_text("")
    with pytest.raises(md.MoorDynError) as err:
        md.SaveVTK(system, str(tmp_path / "file" / "x.vtm"))
    assert err.value.code == md.ERRCODE_INVALID_OUTPUT_FILE
    with pytest.raises(md.MoorDynError):
        md.SaveLineVTK(md.GetPoint(system, 1), str(tmp_path / "x.vtp"))


def test_body_vtk(tmp_path):
    from linearize_cases import BODY_AND_POINTS
    path = tmp_path / "body.dat"
    path.write_text(BODY_AND_POINTS)
    system = md.Create(str(path))
    x = np.zeros(9)
    x[:3], x[6:] = (0, 0, -70), (0, -60, -60)
    md.Init(system, x, np.zeros(9))
    assert md.SaveBodyVTK(md.GetBody(system, 1), str(tmp_path / "b.vtp")) == 0
    data = read_vtp(tmp_path / "b.vtp")
    assert vtk_to_numpy(data.GetPoints().GetData())[0] == pytest.approx([0, 0, -70])
    assert arrays(data, "point")["Fnet"][0] == pytest.approx(md.GetBodyForce(md.GetBody(system, 1)))
    md.Close(system)


def test_run_vtk_every_n_steps_and_pvd(case, tmp_path, capsys):
    path = case(OC4)
    assert main(["run", str(path), "--harmonic", "point4_x:1:10", "--tmax", "1", "--dt", "0.1",
                 "--vtk", str(tmp_path / "frames"), "--vtk-every", "4", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["vtk"]["frames"] == 3                      # steps 0, 4, 8
    frames = sorted((tmp_path / "frames").glob("*.vtm"))
    assert [f.name for f in frames] == ["moordyn_0000000.vtm", "moordyn_0000004.vtm", "moordyn_0000008.vtm"]
    text = (tmp_path / "frames" / "moordyn.pvd").read_text()
    assert 'timestep="0.4' in text and "moordyn_0000008.vtm" in text
    # the fairlead moved with the harmonic motion between the frames
    first, last = (vtk.vtkXMLMultiBlockDataReader() for _ in range(2))
    first.SetFileName(str(frames[0]))
    last.SetFileName(str(frames[-1]))
    first.Update()
    last.Update()
    x0 = vtk_to_numpy(first.GetOutput().GetBlock(3).GetPoints().GetData())[0, 0]
    x1 = vtk_to_numpy(last.GetOutput().GetBlock(3).GetPoints().GetData())[0, 0]
    assert x1 != pytest.approx(x0, abs=1e-6)
