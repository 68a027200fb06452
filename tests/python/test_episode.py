"""Recorded episodes (utak-episode/1): every kind replays bit for bit; a corrupted or
truncated file is an error naming its line; a diverging replay names line and field."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import utak
from utak.cli import main
from utak.episode import EpisodeError, EpisodeWriter, read, replay


def lines(path: Path) -> list[dict]:  # type: ignore[type-arg]
    return [json.loads(x) for x in path.read_text().splitlines()]


def test_utak_run_records_an_episode_that_replays(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    ep = tmp_path / "run.jsonl"
    assert main(["run", "--world", "2", "--episode", str(ep), "--quiet"]) == 0
    recs = lines(ep)
    assert recs[0]["format"] == "utak-episode/1" and recs[0]["kind"] == "run"
    assert recs[-1]["end"]["success"] is True
    steps = recs[2:-1]
    assert steps and all("plan" in s for s in steps)  # the plan of each action's cycle
    assert [s["step"] for s in steps] == list(range(1, len(steps) + 1))
    assert replay(ep).ok
    assert main(["replay", str(ep)]) == 0
    assert "bit for bit" in capsys.readouterr().out


def test_noisy_runs_replay_from_the_seed(tmp_path: Path) -> None:
    ep = tmp_path / "noisy.jsonl"
    main(["run", "--world", "3", "--noise", "0.05,2", "--seed", "4", "--episode", str(ep), "--quiet", "--max-actions", "40"])
    e = read(ep)
    assert e.options["noise"] is not None and e.options["seed"] == 4
    r = replay(e)
    assert r.ok and r.steps == len(e.steps)


def test_repl_records_world_changes(tmp_path: Path) -> None:
    script = tmp_path / "s.txt"
    script.write_text("(SLIDE 5 NE)\n(WORLD 3)\n(SLIDE 2 N)\n(WORLD 7)\n(HOLD)\n(PUSHTO 3 N)\n(TURND 30)\n(LETGO)\n")
    ep = tmp_path / "repl.jsonl"
    assert main(["repl", "--script", str(script), "--episode", str(ep), "--transcript", str(tmp_path / "t.txt")]) == 0
    e = read(ep)
    assert [("world" in s) for s in e.steps] == [False, True, False, True, False, False, False, False]
    assert replay(e).ok


def test_library_writer_and_a_divergence_named(tmp_path: Path) -> None:
    t = utak.Tabletop(7)
    path = tmp_path / "e.jsonl"
    with EpisodeWriter(path, t, kind="env", task="anything") as w:
        for action in (("hold", None), ("pushto", 2.0, "N"), ("turnd", -30.0), ("pushto", 1.5, 1.0)):
            w.act(action, getattr(t, action[0])(*action[1:]))
            w.note(reward=0.0)
    assert replay(path).ok
    recs = path.read_text().splitlines()
    bad = json.loads(recs[4])
    bad["answer"]["achieved"] = 1.9
    recs[4] = json.dumps(bad)
    path.write_text("\n".join(recs) + "\n")
    r = replay(path)
    assert not r.ok and r.line == 5 and r.field == "answer.achieved" and r.recorded == 1.9
    assert main(["replay", str(path)]) == 1


@pytest.mark.parametrize(
    "corrupt, message",
    [
        (lambda ls: ls[:1], "no start line"),
        (lambda ls: ls[:3] + ["{not json"] + ls[4:], "line 4: not valid JSON"),
        (lambda ls: ls[:2] + ls[3:], "line 3: step 2 where step 1 was expected"),
        (lambda ls: [ls[0].replace("utak-episode/1", "utak-episode/9")] + ls[1:], "line 1: format"),
        (lambda ls: ls[:2] + [ls[2].replace('"slide"', '"fly"')] + ls[3:], "line 3: action"),
        (lambda ls: ls + ['{"end": {}}', '{"step": 9}'], "a line after the end line"),
        (lambda ls: ["[" * 50_000 + "]" * 50_000] + ls[1:], "line 1: nested too deeply"),
    ],
)
def test_corrupted_files_name_the_line(tmp_path: Path, corrupt, message: str) -> None:  # type: ignore[no-untyped-def]
    t = utak.Tabletop(2)
    path = tmp_path / "e.jsonl"
    with EpisodeWriter(path, t, kind="env") as w:
        for k in range(3):
            w.act(("slide", 2.0, "NE"), t.slide(2.0, "NE"))
    text = corrupt(path.read_text().splitlines())
    path.write_text("\n".join(text) + "\n")
    with pytest.raises(EpisodeError, match=message):
        read(path)


def test_a_truncated_file_is_named(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    t = utak.Tabletop(2)
    path = tmp_path / "e.jsonl"
    with EpisodeWriter(path, t, kind="env") as w:
        w.act(("slide", 2.0, "N"), t.slide(2.0, "N"))
    text = path.read_text()
    path.write_text(text[: len(text) - 40])
    with pytest.raises(EpisodeError, match="line 3: the file ends in the middle of a line"):
        read(path)
    assert main(["replay", str(path)]) == 2
    assert "episode line 3" in capsys.readouterr().err
