"""``utak path`` draws and describes routes; exit codes mean something."""

from __future__ import annotations

from pathlib import Path

from PIL import Image

from utak import cli


def test_path_command_writes_a_picture_and_describes_routes(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "path.png"
    rc = cli.main(["path", "7", "--from", "10,30", "--to", "40,10", "-o", str(out), "--k", "2"])
    assert rc == 0
    text = capsys.readouterr().out
    assert "route 1: length" in text and "(move ((keep-right-of" in text
    with Image.open(out) as im:
        assert im.size[0] >= 400 and im.mode == "RGB"


def test_path_command_refuses_a_start_inside_an_object(capsys) -> None:  # type: ignore[no-untyped-def]
    rc = cli.main(["path", "7", "--from", "11,11", "--to", "40,10"])
    assert rc == 2
    assert "inside L" in capsys.readouterr().err


def test_path_command_exits_1_when_there_is_no_route(capsys) -> None:  # type: ignore[no-untyped-def]
    # A circle of radius 3 cannot pass the doorway of world 7 (4 wide).
    rc = cli.main(["path", "7", "--from", "10,30", "--to", "40,10", "--radius", "3"])
    assert rc == 1
    assert "no route" in capsys.readouterr().out
