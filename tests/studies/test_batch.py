"""The batch executor: identical results whichever executor runs it, resume from the cache."""
import os

import pytest

from pymoorfem.errors import ParameterError
from pymoorfem.studies.batch import RunFailure, run_batch, run_key

from batch_funcs import noisy_square, square_unless_two

POINTS = [{"x": x, "seed": s} for x in (1, 2, 3) for s in (7, 8)]


def test_serial_and_process_identical():
    serial = run_batch(noisy_square, POINTS, executor="serial", progress=False)
    process = run_batch(noisy_square, POINTS, executor="process", progress=False, max_workers=2)
    assert serial == process
    assert [r["x"] for r in serial] == [p["x"] for p in POINTS]
    assert serial[1]["arr"] == [0, 1, 2]


def test_resume_from_cache(tmp_path):
    cache, marks = tmp_path / "cache", tmp_path / "marks"
    marks.mkdir()
    params = [dict(p, marker_dir=str(marks)) for p in POINTS]
    first = run_batch(noisy_square, params[:3], executor="serial", cache_dir=cache, progress=False)
    assert len(os.listdir(marks)) == 3 and len(os.listdir(cache)) == 3
    # "interrupted" after three points: the full batch computes only the three missing ones
    full = run_batch(noisy_square, params, executor="process", cache_dir=cache, progress=False,
                     max_workers=2)
    assert len(os.listdir(marks)) == 6
    assert full[:3] == first
    again = run_batch(noisy_square, params, executor="serial", cache_dir=cache, progress=False)
    assert again == full and len(os.listdir(marks)) == 6
    assert run_key(noisy_square, {"seed": 7, "x": 1}) == run_key(noisy_square, {"x": 1, "seed": 7})


def test_progress_bar_on_stderr(capsys):
    run_batch(noisy_square, POINTS[:2], executor="serial", progress=True)
    assert "2/2" in capsys.readouterr().err


def test_bad_executor():
    with pytest.raises(ParameterError):
        run_batch(noisy_square, POINTS, executor="threads")


def test_dask_local_cluster_identical():
    distributed = pytest.importorskip("dask.distributed")
    serial = run_batch(noisy_square, POINTS, executor="serial", progress=False)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        res = run_batch(noisy_square, POINTS, scheduler=cluster.scheduler_address, progress=False)
    assert res == serial


@pytest.mark.parametrize("executor", ["serial", "process"])
def test_failures_are_recorded_not_cached_and_the_others_go_on(tmp_path, executor):
    cache, marks = tmp_path / "cache", tmp_path / "marks"
    marks.mkdir()
    params = [dict(p, marker_dir=str(marks)) for p in POINTS]
    res = run_batch(square_unless_two, params, executor=executor, cache_dir=cache, progress=False, max_workers=2,
                    on_error="record")
    failed = [i for i, r in enumerate(res) if isinstance(r, RunFailure)]
    assert failed == [2, 3] and str(res[2]) == "ValueError: no square for x = 2"
    good = run_batch(noisy_square, POINTS, executor="serial", progress=False)
    assert [r for i, r in enumerate(res) if i not in failed] == [r for i, r in enumerate(good) if i not in failed]
    assert len(os.listdir(cache)) == 4 and len(os.listdir(marks)) == 4
    with pytest.raises(ValueError, match="x = 2"):
        run_batch(square_unless_two, params, executor=executor, cache_dir=cache, progress=False, max_workers=2)
    assert len(os.listdir(marks)) == 4    # the four good runs came from the cache


def test_a_caller_key_names_the_cache_and_equal_keys_run_once(tmp_path):
    cache, marks = tmp_path / "cache", tmp_path / "marks"
    marks.mkdir()
    params = [{"x": 3, "seed": 7, "marker_dir": str(marks), "label": label} for label in ("a", "b", "c")]

    def key(p):
        return f"x{p['x']}-seed{p['seed']}"   # the label does not change the result

    res = run_batch(_labelled, params, executor="serial", cache_dir=cache, progress=False, key=key)
    assert res[0] == res[1] == res[2] and len(os.listdir(marks)) == 1
    assert os.listdir(cache) == ["x3-seed7.json"]


def _labelled(x, seed, marker_dir, label):
    return noisy_square(x, seed, marker_dir)
