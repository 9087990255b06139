"""The writers' shared header code and LineOutputWriter.write's keywords (the column table is their one source)."""
import pytest

from pymoorfem.io.outputs import LINE_QUANTITIES, LineOutputWriter, MainOutputWriter, line_columns
from pymoorfem.io.rod_outputs import RodOutputWriter


def test_line_write_takes_exactly_the_quantities_of_the_flags(tmp_path):
    assert LINE_QUANTITIES == {"positions", "velocities", "curvature", "fluid_velocity", "drag", "viv",
                               "segment_tension", "damping", "strain", "strain_rate", "seabed"}
    with LineOutputWriter(tmp_path / "l.out", 3, "pt", 2) as w:
        with pytest.raises(TypeError, match="unexpected keyword argument 'tension'"):
            w.write(0.0, positions=[[0, 0, 0]] * 3, tension=[1.0, 2.0])
        with pytest.raises(ValueError, match="line 3: output flag 't' needs segment_tension"):
            w.write(0.0, positions=[[0, 0, 0]] * 3)
        assert w.write(0.5, positions=[[0, 0, -1], [1, 0, -1], [2, 0, -1]], segment_tension=[10.0, 20.0],
                       strain=[9.0, 9.0])   # strain: not asked for by the flags, ignored
    rows = (tmp_path / "l.out").read_text().splitlines()
    assert len(rows) == 3 and rows[2].split() == ["0.5000", *(f"{v:.7e}" for v in (0, 0, -1, 1, 0, -1, 2, 0, -1,
                                                                                    10, 20))]


@pytest.mark.parametrize("write_units", [True, False])
def test_every_table_file_starts_with_the_same_header_rows(tmp_path, write_units):
    """Main, line and rod files: ``Time`` in 10 columns then the names in 20, and the units row when asked."""
    names, units = line_columns("p", 1)
    with LineOutputWriter(tmp_path / "line.out", 1, "p", 1, write_units=write_units):
        pass
    with RodOutputWriter(tmp_path / "rod.out", "p", 2, write_units=write_units):
        pass
    with MainOutputWriter(tmp_path / "main.out", [], write_units, 0.0):
        pass
    expected = ["      Time" + "".join(f"{n:>20}" for n in names)]
    if write_units:
        expected.append("       (s)" + "".join(f"{u:>20}" for u in units))
    assert (tmp_path / "line.out").read_text().splitlines() == expected
    assert (tmp_path / "rod.out").read_text().splitlines() == expected   # 2 rod nodes: the line's 2 nodes' columns
    assert (tmp_path / "main.out").read_text().splitlines() == ["      Time"] + (["       (s)"] if write_units else [])
