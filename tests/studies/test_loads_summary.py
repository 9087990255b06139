"""Extremes, statistics and the rainflow damage-equivalent load against hand counts and closed forms."""
import numpy as np
import pytest

from pymoorfem.errors import ParameterError
from pymoorfem.studies.loads_summary import (damage_equivalent_load, default_n_eq, governing_cases,
                                             rainflow_cycles, summarise_tension)


def _counted(series):
    ranges, counts = rainflow_cycles(series)
    table = {}
    for r, n in zip(ranges, counts):
        table[float(r)] = table.get(float(r), 0.0) + float(n)
    return table


def test_astm_e1049_example_counted_by_hand():
    """ASTM E1049-85 §5.4.4 (Fig. 6): the reversals A..I = -2 1 -3 5 -1 3 -4 4 -2, counted by hand.

    X is the range just read, Y the one before it, S the start. A B C: Y = 3 holds S, X = 4 >= Y: half cycle 3,
    drop A (S = B). B C D: Y = 4 holds S, X = 8: half cycle 4, drop B (S = C). C D E F: X = 4 < Y = 6. E F G:
    Y = 4, X = 7, Y without S: full cycle 4, drop E and F. C D G: Y = 8 holds S, X = 9: half cycle 8, drop C
    (S = D). D G H I: X = 8 < 9, X = 6 < 8, end: the residue 9, 8, 6 as half cycles.
    So 3: ½, 4: 1½, 6: ½, 8: 1, 9: ½.
    """
    series = [-2, 1, -3, 5, -1, 3, -4, 4, -2]
    assert _counted(series) == {3.0: 0.5, 4.0: 1.5, 6.0: 0.5, 8.0: 1.0, 9.0: 0.5}
    for m in (3.0, 4.0, 5.0):
        closed = ((0.5 * 3 ** m + 1.5 * 4 ** m + 0.5 * 6 ** m + 1.0 * 8 ** m + 0.5 * 9 ** m) / 7.0) ** (1 / m)
        assert damage_equivalent_load(series, m, 7.0) == pytest.approx(closed, rel=1e-14)


@pytest.mark.parametrize("k_blocks", [1, 4, 25])
def test_blocks_of_large_and_small_cycles(k_blocks):
    """K blocks 0 10 4 8 4 8 (then 0): each holds two full 4-unit cycles (4 8 4 and 8 4 8 close inside it) and
    the 0-10-0 swing; the swings pair up into K full 10-unit cycles (2K half cycles, the first and the last
    from the residue). DEL = ((K·10^m + 2K·4^m) / N_eq)^(1/m)."""
    series = [0, 10, 4, 8, 4, 8] * k_blocks + [0]
    assert _counted(series) == {4.0: 2.0 * k_blocks, 10.0: 1.0 * k_blocks}
    for m in (3.0, 5.0):
        n_eq = 100.0
        closed = ((k_blocks * 10 ** m + 2 * k_blocks * 4 ** m) / n_eq) ** (1 / m)
        assert damage_equivalent_load(series, m, n_eq) == pytest.approx(closed, rel=1e-14)


def test_sampled_cosine_and_sum_of_two_cosines():
    """A cos(2π t/T) over n whole periods, sampled on its peaks: n cycles of range 2A, so DEL = 2A (n/N_eq)^(1/m).
    Adding a cos(2π·3t/T) with a < A/3 keeps one turning point per half period of the slow wave (the derivative
    −(A sin θ + 3a sin 3θ) = −sin θ (A + 9a − 12a sin²θ) vanishes only at θ = kπ), with range 2(A + a):
    DEL = 2(A + a)(n/N_eq)^(1/m)."""
    a_big, a_small, n = 3.0e5, 2.0e4, 12
    theta = 2 * np.pi * np.arange(40 * n + 1) / 40
    for x, rng in ((a_big * np.cos(theta), 2 * a_big),
                   (a_big * np.cos(theta) + a_small * np.cos(3 * theta), 2 * (a_big + a_small))):
        for m in (3.0, 5.0):
            assert damage_equivalent_load(1e6 + x, m, n_eq=3600.0) == pytest.approx(rng * (n / 3600.0) ** (1 / m),
                                                                                   rel=1e-12)


def test_statistics_against_numpy_and_closed_forms():
    rng = np.random.default_rng(5)
    t = np.arange(2001) * 0.05
    x = 8e5 + 5e4 * np.sin(2 * np.pi * t / 9.0) + 1e4 * rng.standard_normal(t.size)
    s = summarise_tension(t, x, m=3.0, n_eq=default_n_eq(t[-1] - 20.0), transient=20.0)
    w = t >= 20.0
    assert s.max == np.max(x[w]) and s.t_max == t[w][np.argmax(x[w])]
    assert s.min == np.min(x[w]) and s.t_min == t[w][np.argmin(x[w])]
    assert s.mean == pytest.approx(np.mean(x[w]), rel=1e-15) and s.std == pytest.approx(np.std(x[w]), rel=1e-13)
    assert s.del_ == pytest.approx(damage_equivalent_load(x[w], 3.0, 80.0), rel=1e-15)
    # whole periods of a sampled sine: mean = offset, std = A/√2
    t = np.arange(400) * 0.25           # 10 periods of 10 s, 40 samples each (the last sample left out)
    s = summarise_tension(t, 5e5 + 2e4 * np.sin(2 * np.pi * t / 10.0), m=3.0, n_eq=10.0)
    assert s.mean == pytest.approx(5e5, rel=1e-14) and s.std == pytest.approx(2e4 / np.sqrt(2), rel=1e-12)
    assert (s.max, s.t_max) == (pytest.approx(5.2e5, rel=1e-15), 2.5)


def test_bad_fatigue_parameters_are_refused():
    with pytest.raises(ParameterError):
        damage_equivalent_load([1, 2, 1], m=0.0, n_eq=1.0)
    with pytest.raises(ParameterError):
        damage_equivalent_load([1, 2, 1], m=3.0, n_eq=-1.0)
    with pytest.raises(ParameterError):
        summarise_tension([0.0, 1.0], [1.0, 2.0], 3.0, 1.0, transient=2.0)


def test_governing_cases_pick_the_extreme_run_first_on_ties():
    def row(name, line, fmax, fmin, fdel):
        return {"name": name, "line": line, "fairlead_max_N": fmax, "anchor_max_N": fmax - 1, "fairlead_min_N": fmin,
                "fairlead_del_N": fdel, "anchor_del_N": fdel}
    rows = [row("a", 1, 10.0, 3.0, 2.0), row("b", 1, 12.0, 3.0, 1.0), row("c", 2, 5.0, 1.0, 7.0),
            {"name": "failed", "line": None}, row("d", 2, 5.0, 0.5, 7.0)]
    g = {(x["line"], x["criterion"]): x["row"]["name"] for x in governing_cases(rows)}
    assert g[(1, "fairlead_max_N")] == "b" and g[(1, "fairlead_del_N")] == "a"
    assert g[(1, "fairlead_min_N")] == "a"                      # a tie: the first row
    assert g[(2, "fairlead_max_N")] == "c" and g[(2, "fairlead_min_N")] == "d"
    assert len(g) == 10
