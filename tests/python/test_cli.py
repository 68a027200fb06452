"""The command line: help, the demo, exit codes."""

from __future__ import annotations

import pytest

from utak.cli import main


def test_help_lists_the_demo(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as e:
        main(["--help"])
    assert e.value.code == 0
    assert "demo" in capsys.readouterr().out


def test_demo_runs_the_default_world(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo"]) == 0
    out = capsys.readouterr().out
    assert "(WORLD 7)" in out and "* (HOLD)\n> OK (HOLDING L)" in out
    # Degrees commands answer in degrees, as the REPL prints them.
    assert "* (TURND -90)\n> OK (-90.0)" in out


def test_bad_world_number_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo", "--world", "12"]) == 2
    assert "predefined worlds are 0 to 8" in capsys.readouterr().err


def test_run_solves_the_default_task_and_draws_it(tmp_path, capsys: pytest.CaptureFixture[str]) -> None:  # type: ignore[no-untyped-def]
    out_gif = tmp_path / "run.gif"
    assert main(["run", "-o", str(out_gif), "--scale", "3"]) == 0
    out = capsys.readouterr().out
    assert "TASK: Go round the square object to the south-east corner" in out
    assert "cycle 1: RTI-2 -> WM-1" in out and "PLAN-1 (new)" in out and "ACT: (SLIDE" in out
    assert "JUDGE (the true table): achieved" in out
    from PIL import Image

    with Image.open(out_gif) as im:
        assert im.n_frames > 5


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["run", "--world", "0", "--task", "Go to the kitchen"], "'kitchen'"),
        (["run", "--world", "3", "--task", "Push the L into the north-east corner"], "no movable L"),
        (["run", "--world", "8"], "no task of its own"),
        (["run", "--world", "0", "--noise", "lots"], "--noise"),
    ],
)
def test_run_refuses_bad_input_before_acting(argv: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert message in captured.err and "cycle 1" not in captured.out


def test_run_says_when_the_judge_refuses(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", "--world", "2", "--max-actions", "2", "--quiet"]) == 1
    assert "not achieved" in capsys.readouterr().out
