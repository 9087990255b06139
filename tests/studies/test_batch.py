"""The batch executor: identical results whichever executor runs it, resume from the cache."""
import os

import pytest

from pymoorfem.errors import ParameterError
from pymoorfem.studies.batch import run_batch, run_key

from batch_funcs import noisy_square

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
