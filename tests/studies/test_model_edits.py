"""Load-case edits of a parsed file: options as if the file set them, lines removed with what dangles."""
from pathlib import Path

import numpy as np
import pytest

from pymoorfem import System, read
from pymoorfem.errors import InputError
from pymoorfem.io.model import OutputObject, PointKind
from pymoorfem.io.moordyn_input import read_text
from pymoorfem.io.options import Material
from pymoorfem.studies.model_edits import referenced_files, with_options, without_lines

CASES = Path(__file__).resolve().parents[2] / "r-test-cases"
OC4 = CASES / "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"

# anchor 1 - line 1 - clump 2 (free, 1 t) - line 2 - fairlead 3; anchor 4 - line 3 - free 5 - line 4 - free 6 -
# line 5 - fairlead 7. Line 2 (150 m) hangs clear of the 200 m seabed once line 1 is gone.
CHAINS = """--------------------- MoorDyn Input File ------------------------------------
two chains with free points
----------------------- LINE TYPES ------------------------------------------
TypeName     Diam      MassDen       EA    BA/-zeta    EI    Cd      Ca     CdAx   CaAx
(-)       (m)      (kg/m)        (N)    (N-s/-)    (-)   (-)     (-)    (-)    (-)
main     0.0766    113.35     7.536E8     -1.0      0    2.0     0.8    0.4   0.25
---------------------- POINTS --------------------------------
ID     Attachment   X          Y         Z      M      V       CdA   CA
(-)    (-)         (m)        (m)       (m)    (kg)   (m^3)   (m^2)  (-)
1      Fixed     -837.6        0.0     -200.0     0      0       0     0
2      Free      -40.868       0.0     -150.0  1000      0       0     0
3      Vessel     -40.868      0.0      -14.0     0      0       0     0
4      Fixed     418.8      725.383   -200.0     0      0       0     0
5      Free      200.0      362.0     -150.0     0      0       0     0
6      Free      100.0      181.0     -100.0     0      0       0     0
7      Vessel     20.434     35.393    -14.0     0      0       0     0
---------------------- LINES --------------------------------------
ID      LineType   AttachA   AttachB  UnstrLen  NumSegs   LineOutputs
(-)       (-)       (-)       (-)         (m)      (-)         (-)
1         main       1         2        820      10          -
2         main       2         3        150      10          -
3         main       4         5        300      8          -
4         main       5         6        300      8          -
5         main       6         7        235      8          -
---------------------- OPTIONS ---------------------------------------
200      WtrDpth
------------------------ OUTPUTS --------------------------------------------
FairTen2
FairTen5
Point2PX
END
------------------------- need this line --------------------------------------
"""


@pytest.fixture(scope="module")
def chains(tmp_path_factory):
    return read_text(CHAINS, tmp_path_factory.mktemp("chains") / "chains.dat")


def _static_fairlead_tensions(model):
    s = System.from_model(model)
    s.init(s.coupled.start(), np.zeros(s.n_coupled_dof))
    return np.linalg.norm(s.end_reactions[:, 1, :], axis=1)


def test_a_broken_upper_segment_keeps_what_hangs_and_drops_the_bare_anchor(chains):
    r = without_lines(chains, [1])
    assert r.line_ids == (2, 3, 4, 5) and r.removed_lines == (1,) and r.removed_points == (1,)
    assert [p.kind for p in r.model.points][:2] == [PointKind.FREE, PointKind.COUPLED]
    assert [(ln.end_a.id, ln.end_b.id) for ln in r.model.lines] == [(1, 2), (3, 4), (4, 5), (5, 6)]
    assert list(r.coupled_index) == list(range(6))
    # what is left of line 2 hangs from its fairlead: |F_B| = submerged weight of 150 m of chain + the 1 t clump
    w = (113.35 - 1025.0 * np.pi * 0.0766 ** 2 / 4) * 9.80665
    only = without_lines(chains, [1, 3, 4, 5])
    assert only.line_ids == (2,) and only.removed_points == (1, 4, 5, 6, 7)
    assert _static_fairlead_tensions(only.model)[0] == pytest.approx(150.0 * w + 1000.0 * 9.80665, rel=1e-5)


def test_a_group_left_between_free_points_floats_away(chains):
    r = without_lines(chains, [3, 5])
    assert r.line_ids == (1, 2) and r.removed_lines == (3, 4, 5) and r.removed_points == (4, 5, 6, 7)
    assert list(r.coupled_index) == [0, 1, 2]
    r = without_lines(chains, [1, 2])
    assert r.line_ids == (3, 4, 5) and r.removed_points == (1, 2, 3)
    assert [(ln.end_a.id, ln.end_b.id) for ln in r.model.lines] == [(1, 2), (2, 3), (3, 4)]
    assert list(r.coupled_index) == [3, 4, 5]   # the intact point 7 is the damaged point 4
    # outputs of removed objects go, the others follow the renumbering
    assert [(c.object_kind, c.object_id) for c in r.model.outputs] == [(OutputObject.LINE, 3)]


def test_removing_everything_or_a_missing_line_is_an_error(chains):
    with pytest.raises(InputError, match="leaves no line"):
        without_lines(chains, [1, 2, 3, 4, 5])
    with pytest.raises(InputError, match=r"lines 4 would float free"):
        without_lines(chains, [1, 2, 3, 5])
    with pytest.raises(InputError, match=r"line 6 does not exist.*1\.\.5") as err:
        without_lines(chains, [6])
    assert err.value.field == "remove_line"


def test_oc4_without_a_line_keeps_the_others_tensions():
    """With the fairleads prescribed, the lines are independent: removing line 1 leaves lines 2 and 3 as they
    were, and takes anchor 1 and fairlead 4 (3 coupled DOFs) with it."""
    intact = read(OC4)
    r = without_lines(intact, [1])
    assert r.removed_points == (1, 4) and list(r.coupled_index) == list(range(3, 9))
    assert _static_fairlead_tensions(r.model) == pytest.approx(_static_fairlead_tensions(intact)[1:], rel=1e-7)


def test_options_are_set_as_if_the_file_said_so(tmp_path):
    text = OC4.read_text()
    edited = tmp_path / "oc4.dat"
    edited.write_text(text.replace("3.0e6    kbot", "1.0e5    kbot").replace(
        "0.01    threshIC", "0.01    threshIC\n3        pmf_order\nsvk      pmf_material"))
    from_file = _static_fairlead_tensions(read(edited))
    overridden = with_options(read(OC4), [("kb", 1.0e5), ("pmf_order", 3), ("pmf_material", Material.SVK)])
    assert overridden.options["kBot"] == 1.0e5 and overridden.options.pmf_order == 3
    assert np.array_equal(_static_fairlead_tensions(overridden), from_file)
    assert not np.allclose(from_file, _static_fairlead_tensions(read(OC4)), rtol=1e-9)


def test_currents_override_reads_the_profile_beside_the_file(tmp_path):
    (tmp_path / "oc4.dat").write_text(OC4.read_text())
    (tmp_path / "current_profile.txt").write_text("header\nheader\nz ux uy uz\n-200 0.5 0 0\n0 1.0 0 0\n")
    model = read(tmp_path / "oc4.dat")
    assert model.current_profile is None and referenced_files(model) == []
    with_current = with_options(model, [("Currents", 1)])
    assert list(with_current.current_profile.ux) == [0.5, 1.0]
    assert referenced_files(with_current) == [str((tmp_path / "current_profile.txt").resolve())]
    still, current = _static_fairlead_tensions(model), _static_fairlead_tensions(with_current)
    assert abs(current[0] - still[0]) > 1e3     # the current loads the lines
