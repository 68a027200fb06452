"""``utak eval`` (utak.evaluate): the same rows on 1 and 2 workers and on Ray, resuming a
killed run, the controller API's errors, and episode files that replay."""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

from utak import cli
from utak.episode import read, replay
from utak.evaluate import COLUMNS, VOLATILE, ControllerError, evaluate, load_controller, read_rows, run_episode
from utak.evaluate.store import Store, write_rows
from utak.ppa import Controller

pytest.importorskip("pyarrow", reason="utak eval needs pyarrow: pip install 'utak[eval]'")

HERE = Path(__file__).resolve().parent
FAMILIES = "go-corner,go-room"  # 2 families x 3 seeds: 6 go-family episodes
SEEDS = 3


class Sleepy:
    """A controller of the API: ours, after a pause (so that a run can be killed halfway)."""

    def __init__(self, task: Any) -> None:
        self.inner = Controller(task)

    def run(self, body: Any, max_actions: int = 500) -> Any:
        time.sleep(0.4)
        return self.inner.run(body, max_actions=max_actions)


class NoCounts:
    """Breaks the API: its run returns nothing of what a result needs."""

    def __init__(self, task: Any) -> None:
        pass

    def run(self, body: Any, max_actions: int = 500) -> Any:
        return object()


def stable(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Rows without the columns that vary from run to run (wall time)."""
    return [{k: v for k, v in r.items() if k not in VOLATILE} for r in rows]


def episode_bytes(out: Path, rows: list[dict[str, Any]]) -> dict[str, bytes]:
    return {r["episode"].rsplit("/", 1)[-1]: (out.parent / r["episode"]).read_bytes() for r in rows}


@pytest.fixture(scope="module")
def local_runs(tmp_path_factory: pytest.TempPathFactory) -> dict[int, tuple[Path, Any]]:
    runs = {}
    for workers in (1, 2):
        out = tmp_path_factory.mktemp(f"w{workers}") / "results.parquet"
        runs[workers] = (out, evaluate(FAMILIES, SEEDS, out, workers=workers))
    return runs


def test_two_workers_give_the_rows_of_one(local_runs: dict[int, tuple[Path, Any]]) -> None:
    (out1, e1), (out2, e2) = local_runs[1], local_runs[2]
    assert len(e1.rows) == 2 * SEEDS and len(e1.ran) == 2 * SEEDS and e1.skipped == 0
    assert [(r["family"], r["seed"]) for r in e1.rows] == [(f, s) for f in sorted(FAMILIES.split(",")) for s in range(SEEDS)]
    assert stable(e1.rows) == stable(e2.rows)
    assert stable(read_rows(out1)) == stable(e1.rows)  # what the file holds is what was returned
    assert episode_bytes(out1, e1.rows) == episode_bytes(out2, e2.rows)
    assert all(r["time"] > 0 for r in e1.rows)
    assert [c for c, _ in COLUMNS] == list(e1.rows[0])
    assert not Store(out1).parts.exists()  # merged


def test_episode_files_replay(local_runs: dict[int, tuple[Path, Any]], tmp_path: Path) -> None:
    out, e = local_runs[2]
    for r in e.rows:
        ep = read(out.parent / r["episode"])
        assert ep.kind == "run" and ep.meta["seed"] == r["seed"] and ep.meta["family"] == r["family"]
        assert len([s for s in ep.steps if "action" in s]) == r["actions"]
        assert ep.end is not None and ep.end["success"] == r["success"]
        assert replay(ep).ok, r["episode"]
    # with noise: the tabletop's randomised effects are seeded by the episode's seed
    row = run_episode("go-corner", 1, noise=(0.05, math.radians(2)), episode_dir=tmp_path)
    assert row["noise_amount"] == 0.05 and Path(row["episode"]).exists()
    assert replay(row["episode"]).ok


def test_ray_gives_the_rows_of_local(local_runs: dict[int, tuple[Path, Any]], tmp_path: Path) -> None:
    pytest.importorskip("ray", reason="ray is not installed: pip install 'utak[ray]' to test the Ray backend")
    out, local = local_runs[2]
    ray_out = tmp_path / "results.parquet"  # the name of the local one: the same episode paths
    e = evaluate(FAMILIES, SEEDS, ray_out, workers=2, backend="ray")  # a local cluster of 2 CPUs
    assert stable(e.rows) == stable(local.rows)
    assert episode_bytes(ray_out, e.rows) == episode_bytes(out, local.rows)


def test_a_killed_run_resumes_without_redoing_episodes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "results.parquet"
    store = Store(out)
    n = 10
    args = ["eval", "--task-family", "go-corner", "--episodes", str(n), "--controller", "test_eval:Sleepy", "-o", str(out)]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(HERE), os.environ.get("PYTHONPATH", "")]))
    proc = subprocess.Popen([sys.executable, "-m", "utak", *args, "--quiet", "--no-figure"], env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and proc.poll() is None and len(list(store.parts.glob("*.parquet"))) < 3:
            time.sleep(0.05)
        assert proc.poll() is None, proc.stderr.read().decode() if proc.stderr else ""
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)  # the session we started: the command and its workers
        proc.wait()
        if proc.stderr:
            proc.stderr.close()
    assert not out.exists()  # killed before the merge
    finished = {p.stem: p.stat().st_mtime_ns for p in store.parts.glob("*.parquet")}
    episodes = {name: store.episodes.joinpath(name + ".jsonl").stat().st_mtime_ns for name in finished}
    assert 3 <= len(finished) < n
    e = evaluate("go-corner", n, out, controller="test_eval:Sleepy", workers=2)
    assert e.skipped == len(finished) and len(e.ran) == n - len(finished)
    assert not {f"{f}-{s:05d}" for f, s in e.ran} & set(finished)
    assert {name: store.episodes.joinpath(name + ".jsonl").stat().st_mtime_ns for name in finished} == episodes
    assert [r["seed"] for r in e.rows] == list(range(n)) and all(r["controller"] == "test_eval:Sleepy" for r in e.rows)
    assert not store.parts.exists()
    # once more through the command: nothing to do, the summary and the figure
    assert cli.main([*args, "--quiet"]) == 0
    printed = capsys.readouterr().out
    assert f"{n} episodes (0 run now, {n} already done)" in printed and "go-corner" in printed
    assert out.with_suffix(".png").stat().st_size > 1000


def test_the_store_survives_debris(tmp_path: Path, local_runs: dict[int, tuple[Path, Any]]) -> None:
    out1, e1 = local_runs[1]
    store = Store(tmp_path / "r.parquet")
    store.parts.mkdir(parents=True)
    write_rows(store.parts / "go-corner-00000.parquet", [dict(e1.rows[0], episode=None)])
    (store.parts / "go-corner-00001.parquet").write_bytes(b"PAR1 torn")  # a part a disk lost
    (store.parts / ".go-corner-00002.parquet.99.tmp").write_bytes(b"half")  # a kill mid-write
    rows = store.load()
    assert list(rows) == [("go-corner", 0)]
    assert sorted(p.name for p in store.parts.iterdir()) == ["go-corner-00000.parquet"]
    (tmp_path / "bad.parquet").write_bytes(b"not parquet")
    with pytest.raises(ValueError, match="cannot read the results"):
        Store(tmp_path / "bad.parquet").load()


def test_a_resumed_output_must_have_the_same_options(local_runs: dict[int, tuple[Path, Any]]) -> None:
    out, _ = local_runs[1]
    with pytest.raises(ValueError, match="max_actions 400, noise none; this run asks for .*max_actions 5, noise none: choose another -o"):
        evaluate(FAMILIES, SEEDS, out, max_actions=5)


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("utak.ppa", "expected module:Class"),
        ("a:b:c", "expected module:Class"),
        ("no_such_module_here:X", "cannot import module 'no_such_module_here'"),
        ("utak.ppa:Nope", "module 'utak.ppa' has no attribute 'Nope'"),
        ("utak.tasks:FAMILIES", "'FAMILIES' is a dict, not a class"),
        ("utak.tasks:Task", "class 'Task' has no run"),
    ],
)
def test_a_bad_controller_is_a_named_error(spec: str, message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(ControllerError, match=message):
        load_controller(spec)
    out = tmp_path / "r.parquet"
    assert cli.main(["eval", "--task-family", "go-corner", "--episodes", "1", "--controller", spec, "-o", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"utak eval: controller {spec!r}: ") and message in err
    assert not out.exists() and not Store(out).folder.exists()  # refused before any episode


def test_a_result_without_the_counts_is_a_named_error(tmp_path: Path) -> None:
    with pytest.raises(ControllerError, match=r"the result of run\(\) \(object\) has no done, actions, hits, replans"):
        evaluate("go-corner", 1, tmp_path / "r.parquet", controller="test_eval:NoCounts")


def test_bad_families_and_numbers(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["eval", "--task-family", "go-rooms", "--episodes", "1", "-o", str(tmp_path / "r.parquet")]) == 2
    assert "task family 'go-rooms': expected all or one of go-corner" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        cli.main(["eval", "--task-family", "go-room", "--episodes", "0", "-o", str(tmp_path / "r.parquet")])
    assert "must be an integer from 1" in capsys.readouterr().err
