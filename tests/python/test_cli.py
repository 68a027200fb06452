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
    assert "(WORLD 7)" in out and "(HOLD)  ->  OK" in out


def test_bad_world_number_exits_2(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo", "--world", "12"]) == 2
    assert "predefined worlds are 0 to 8" in capsys.readouterr().err
