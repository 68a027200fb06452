"""``utak skeleton``: the CLI sub-command over a .npy image."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from utak.cli import main


def test_skeleton_of_a_npy_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    img = np.zeros((12, 20), dtype=np.int32)
    img[5:7, 8:12] = 3
    path = tmp_path / "room.npy"
    np.save(path, img)
    assert main(["skeleton", str(path), "--bay", "4"]) == 0
    out = capsys.readouterr().out
    assert "holes 1, free components 1" in out
    assert "left" in out and "3" in out


def graph_vertices(out: str) -> int:
    """The vertex count in the printed ``Skeleton(...)`` line."""
    return int(out.split(" graph vertices")[0].rsplit(" ", 1)[1])


def test_skeleton_without_steps(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    yy, xx = np.mgrid[0:30, 0:40]
    img = (yy * 4 > xx + 60).astype(np.int32)  # a slanted wall: steps all along it
    path = tmp_path / "slant.npy"
    np.save(path, img)
    assert main(["skeleton", str(path), "--bay", "4"]) == 0
    pruned = capsys.readouterr().out
    assert main(["skeleton", str(path), "--without-steps"]) == 0
    lean = capsys.readouterr().out
    assert "holes 0, free components 1" in lean
    assert graph_vertices(lean) <= graph_vertices(pruned)


def test_missing_file_is_a_usage_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["skeleton", str(tmp_path / "nope.npy")]) == 2
    assert "no such file" in capsys.readouterr().err
