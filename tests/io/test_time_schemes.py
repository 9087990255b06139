"""MoorDyn's time-scheme names: the ones MoorDyn 2.7 accepts are accepted, the others refused with
MOORDYN_INVALID_VALUE, decided side by side with the real MoorDyn's SetTimeScheme."""
import pytest

from pymoorfem.errors import MoorDynCode, ParameterError
from pymoorfem.io.time_schemes import parse_time_scheme

ACCEPTED = ["Euler", "euler", "LEuler", "HEUN", "rk2", "RK4", "AB2", "ab3", "Ab4", "lab2", "LAB3", "lab4",
            "BEuler5", "beuler10", "Midpoint0", "midpoint20", "ACA5", "aca10", "Wilson20", "wilson0",
            "beuler 5", "beuler+5", "aca5.5", "beuler5x", "beuler-1"]
REFUSED = ["", "foo", "rk3", "ab5", "ACA", "beuler", "midpoint", "wilson", "beulerx", "anderson5", " rk2",
           "euler ", "rk 2", "aca+", "wilson-"]


@pytest.mark.parametrize("name", ACCEPTED)
def test_accepted(name):
    scheme = parse_time_scheme(name)
    assert scheme.name == name and scheme.description


def test_iteration_counts_read_as_stoi():
    assert parse_time_scheme("beuler 5").iterations == 5
    assert parse_time_scheme("aca5.5").iterations == 5
    assert parse_time_scheme("beuler-1").iterations == 2 ** 32 - 1     # MoorDyn's unsigned int
    assert parse_time_scheme("rk4").iterations is None


@pytest.mark.parametrize("name", REFUSED + ["beuler99999999999"])   # the last one makes MoorDyn abort
def test_refused_with_invalid_value(name):
    with pytest.raises(ParameterError) as err:
        parse_time_scheme(name)
    assert err.value.code == MoorDynCode.INVALID_VALUE


def test_same_verdicts_as_the_real_moordyn(tmp_path):
    md = pytest.importorskip("moordyn")
    deck = tmp_path / "line.txt"
    deck.write_text("""--- MoorDyn input ---
----------------------- LINE TYPES ------------------------------------------
TypeName   Diam    Mass/m     EA         BA/-zeta    EI         Cd     Ca     CdAx    CaAx
(name)     (m)     (kg/m)     (N)        (N-s/-)     (N-m^2)    (-)    (-)    (-)     (-)
main       0.1     10.0       1.0E8      -1.0        0          1.0    1.0    0.0     0.0
---------------------- POINT PROPERTIES --------------------------------
ID    Type      X       Y       Z       Mass   Volume  CdA    Ca
(#)   (-)       (m)     (m)     (m)     (kg)   (mˆ3)   (m^2)  (-)
1     Fixed     0       0       -50     0      0       0      0
2     Fixed     90      0       -10     0      0       0      0
---------------------- LINES ----------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)   (name)     (#)      (#)       (m)       (-)     (-)
1     main       1        2         100       10      -
---------------------- OPTIONS -----------------------------------------
100           WtrDpth
------------------------- need this line --------------------------------------
""")
    s = md.Create(str(deck))
    try:
        for name in ACCEPTED + REFUSED:
            try:
                md.SetTimeScheme(s, name)
                moordyn_accepts = True
            except RuntimeError:
                moordyn_accepts = False
            try:
                parse_time_scheme(name)
                ours = True
            except ParameterError:
                ours = False
            assert ours == moordyn_accepts, name
    finally:
        md.Close(s)
