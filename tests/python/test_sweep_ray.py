"""The Ray engine: the same trials give byte-identical records on Ray (1 and 2 workers) and
on the local pool. Ray is started once for this module (about 6 s) and only here; it is a
test dependency (scripts/setup.sh installs the `cluster` extra), so these tests never skip."""

import pytest
import ray
from vgrasp import sweep


@pytest.fixture(scope="module")
def ray_instance():
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


@pytest.fixture(scope="module")
def local_records():
    ts = [sweep.make_task(obj, strategy, seed=77 + i, index=i, random_seed=1)
          for i, (obj, strategy) in enumerate([("triangle", "vision"), ("triangle", "tactile"), ("square", "vision")])]
    res = sweep.run_sweep(ts, engine=sweep.LocalEngine(jobs=2))
    return ts, {k: sweep.canonical(r) for k, r in res.records.items()}


@pytest.mark.parametrize("workers", [1, 2])
def test_ray_gives_the_local_engines_bytes(ray_instance, local_records, workers, tmp_path):
    ts, local = local_records
    out = tmp_path / "ray.jsonl"
    res = sweep.run_sweep(ts, out=str(out), engine=sweep.RayEngine(workers=workers))
    assert res.ran == len(ts)
    for t in ts:
        k = sweep.task_key(t)
        assert sweep.canonical(res.records[k]) == local[k]
    # the records ran in Ray's worker processes, and the file holds them all
    assert ray.is_initialized()
    assert len(out.read_text().splitlines()) == len(ts)
    assert {r["wall"]["pid"] for r in res.records.values()}.isdisjoint({__import__("os").getpid()})


def test_ray_engine_resumes_from_a_local_file(ray_instance, local_records, tmp_path):
    ts, _ = local_records
    out = tmp_path / "mixed.jsonl"
    sweep.run_sweep(ts[:1], out=str(out), engine=sweep.LocalEngine(jobs=1))
    res = sweep.run_sweep(ts, out=str(out), engine=sweep.RayEngine(workers=2), resume=True)
    assert (res.resumed, res.ran) == (1, len(ts) - 1)
    assert len(out.read_text().splitlines()) == len(ts)
