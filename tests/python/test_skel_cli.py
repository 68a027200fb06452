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


def test_missing_file_is_a_usage_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["skeleton", str(tmp_path / "nope.npy")]) == 2
    assert "no such file" in capsys.readouterr().err
