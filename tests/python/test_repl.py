"""The TABLETOP command language (A.1): parsing every form, refusing bad input, the session
display, transcripts and their replay, and the recorded session of figure III.14."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import utak
from utak.cli import main
from utak.repl import (
    COMPASS,
    CommandError,
    Session,
    format_retina,
    lisp_number,
    parse,
    replay,
    script_lines,
    transcript,
)

DATA = Path(__file__).resolve().parents[1] / "data" / "transcripts"
Q = math.pi / 4


@pytest.mark.parametrize(
    ("line", "verb", "args"),
    [
        ("(SLIDE 5.0 NE)", "SLIDE", (5.0, Q)),
        ("(slide 5 ne)", "SLIDE", (5.0, Q)),
        ("  ( Slide   -2.5   sW )  ", "SLIDE", (-2.5, 5 * Q)),
        ("(SLIDE 3.0 1.5)", "SLIDE", (3.0, 1.5)),
        ("(SLIDE 3. -.5)", "SLIDE", (3.0, -0.5)),
        ("(ROLL 5.0 NE)", "SLIDE", (5.0, Q)),
        ("(HOLD)", "HOLD", (None,)),
        ("(hold ne)", "HOLD", ("NE",)),
        ("(HOLD a)", "HOLD", ("A",)),
        ("(HOLD 0.5)", "HOLD", (0.5,)),
        ("(LETGO)", "LETGO", ()),
        ("(PUSHTO 6.0 N)", "PUSHTO", (6.0, 0.0)),
        ("(push 1.0 w)", "PUSHTO", (1.0, 6 * Q)),
        ("(PUSHTO -1 S)", "PUSHTO", (-1.0, 4 * Q)),
        ("(TURN PI/2)", "TURN", (math.pi / 2,)),
        ("(TURN PI)", "TURN", (math.pi,)),
        ("(turn -pi/2)", "TURN", (-math.pi / 2,)),
        ("(TURN PI/4.0)", "TURN", (math.pi / 4,)),
        ("(TURN -0.3)", "TURN", (-0.3,)),
        ("(TURND -30)", "TURND", (-30.0,)),
        ("(TURND 45.5)", "TURND", (45.5,)),
        ("(WORLD 3)", "WORLD", (3,)),
        ("(WORLD 0)", "WORLD", (0,)),
        ("(world 8)", "WORLD", (8,)),
        ("(THLOOK)", "THLOOK", ()),
        ("(tabletop)", "TABLETOP", ()),
        ("(HELP)", "HELP", ()),
        ("(QUIT)", "QUIT", ()),
        ("(SLIDE 1.0 N)  ; a comment", "SLIDE", (1.0, 0.0)),
        ("(SLIDE 1e1 E)", "SLIDE", (10.0, 2 * Q)),
    ],
)
def test_every_command_form_parses(line: str, verb: str, args: tuple) -> None:
    cmd = parse(line)
    assert cmd.verb == verb
    assert cmd.args == pytest.approx(args) if all(isinstance(a, float) for a in args) else cmd.args == args
    assert parse(cmd.text) == cmd  # the canonical text parses back to the same command


@pytest.mark.parametrize(
    ("line", "fault"),
    [
        ("", "empty command"),
        ("   ; only a comment", "empty command"),
        ("()", "empty command"),
        ("SLIDE 5.0 NE", "written in parentheses"),
        ("(SLIDE 5.0 NE", "unbalanced"),
        ("(SLIDE 5.0 NE))", "unbalanced"),
        ("((SLIDE 5.0 NE))", "unbalanced"),
        ("(SLIDE 5.0) NE", "unbalanced"),
        ("(FLY 3 N)", "unknown command 'FLY'"),
        ("(SLIDE 5.0)", "SLIDE: takes a distance and an orientation, got 5.0"),
        ("(SLIDE)", "SLIDE: takes a distance and an orientation, got nothing"),
        ("(SLIDE 5.0 NE N)", "SLIDE: takes a distance and an orientation"),
        ("(SLIDE five NE)", "distance 'five' is not a number"),
        ("(SLIDE nan N)", "distance 'nan' is not a number"),
        ("(SLIDE inf N)", "distance 'inf' is not a number"),
        ("(SLIDE 1e999 N)", "is not finite"),
        ("(SLIDE 5.0 NX)", "orientation 'NX' is not a compass word"),
        ("(PUSHTO 6.0 north)", "orientation 'north' is not a compass word"),
        ("(HOLD B)", "HOLD: 'B' is neither"),
        ("(HOLD AB)", "HOLD: 'AB' is neither"),
        ("(HOLD N E)", "HOLD: takes nothing, an orientation or a colour letter"),
        ("(LETGO now)", "LETGO: takes no arguments"),
        ("(TURN)", "TURN: takes an angle"),
        ("(TURN half)", "angle 'half' is not a number of radians"),
        ("(TURN PI/0)", "divides PI by zero"),
        ("(TURN PI/x)", "divisor of PI 'x' is not a number"),
        ("(TURND ninety)", "TURND: angle 'ninety' is not a number"),
        ("(WORLD 9)", "WORLD: '9' is not a predefined world 0-8"),
        ("(WORLD -1)", "is not a predefined world"),
        ("(WORLD 2.5)", "is not a predefined world"),
        ("(WORLD)", "WORLD: takes a world number"),
        ("(THLOOK 3)", "THLOOK: takes no arguments"),
    ],
)
def test_bad_input_gets_a_one_line_error_naming_the_fault(line: str, fault: str) -> None:
    with pytest.raises(CommandError) as e:
        parse(line)
    assert fault in str(e.value)
    assert "\n" not in str(e.value)


@settings(max_examples=300, deadline=None, derandomize=True, database=None)
@given(st.text(alphabet="()SLIDEPUSHTOWRNE0123456789.-/ ;*", max_size=30))
def test_parse_never_fails_other_than_with_a_command_error(line: str) -> None:
    try:
        cmd = parse(line)
    except CommandError as e:
        assert "\n" not in str(e)
    else:
        assert parse(cmd.text) == cmd


def test_a_malformed_command_changes_nothing_and_the_session_goes_on() -> None:
    s = Session(7)
    s.execute("(HOLD)")
    before = s.tabletop.fingerprint()
    for bad in ("(PUSHTO 6.0 NORTH)", "(TURN)", "PUSHTO 6 N", "(WORLD 12)"):
        out = s.execute(bad)
        assert out.startswith("> ERROR ") and "\n" not in out
        assert s.tabletop.fingerprint() == before
    assert s.errors == 4
    out = s.execute("(PUSHTO 1.0 N)")
    assert "> OK (1.0 0.0)" in out.splitlines()


def test_display_after_an_action() -> None:
    s = Session(7)
    out = s.execute("(SLIDE 1.0 N)").splitlines()
    t = s.tabletop
    w, h = t.size
    assert out[:h] == [" ".join(row) for row in t.render_ascii().splitlines()]
    assert "*" in out[h - 1 - t.utak_square[1]]
    assert out[h] == ""
    n = dict(zip(COMPASS, t.tactile()))
    assert out[h + 1 : h + 4] == [
        f"{n['NW']} {n['N']} {n['NE']}",
        f"{n['W']} {t.overlay} {n['E']}",
        f"{n['SW']} {n['S']} {n['SE']}",
    ]
    assert out[h + 4] == "> OK (1.0 0.0)"
    assert out[h + 5] == "retinal impression:"
    assert out[h + 6 : h + 22] == format_retina(t.retina()).splitlines()
    assert out[h + 22] == "tactile: " + " ".join(f"{d}:{c}" for d, c in zip(COMPASS, t.tactile()))
    assert len(out) == h + 23


def test_the_centre_of_the_3x3_shows_overlay() -> None:
    # Utak tucks into the L's notch (12.01, 12.01), grasps, and turns 10 degrees clockwise:
    # the L's arm swings into his square, so OVERLAY is the L's colour (III.1.2.1).
    s = Session(7)
    h = s.tabletop.size[1]
    for c in ("(SLIDE 8 E)", "(SLIDE 3 N)", "(SLIDE 10 W)", "(SLIDE 1 S)", "(HOLD)"):
        s.execute(c)
    assert s.tabletop.overlay == "."
    out = s.execute("(TURND 10)").splitlines()
    assert s.tabletop.overlay == "A"
    assert out[h + 2].split()[1] == "A"
    assert "*" in out[h - 1 - s.tabletop.utak_square[1]]  # the TABLE still shows the BUGMARK


def test_responses_show_the_achieved_amounts() -> None:
    s = Session(7)
    # Nothing movable adjacent at first? Utak starts beside the L: HOLD works; LETGO when
    # not holding is NIL.
    assert "> NIL" in s.execute("(LETGO)").splitlines()
    out = s.execute("(SLIDE 30.0 E)").splitlines()
    hit = [line for line in out if line.startswith("> ")][0]
    m = re.fullmatch(r"> HIT! \((\S+) 1\.5708\)", hit)
    assert m, hit
    x = s.tabletop.position[0]
    assert float(m.group(1)) == pytest.approx(x - 9.5, abs=5e-5)
    assert x == pytest.approx(24 - 0.01)  # halted epsilon before the wall's closed square
    assert "> NIL" in s.execute("(TURND 30)").splitlines()
    assert "> NIL" in s.execute("(PUSHTO 1.0 N)").splitlines()


def test_turn_and_hold_responses() -> None:
    s = Session(7)
    assert "> OK (HOLDING L)" in s.execute("(HOLD)").splitlines()
    assert "> OK (-30.0)" in s.execute("(TURND -30)").splitlines()
    assert "> OK (0.523599)" in s.execute("(TURN PI/6)").splitlines()
    assert "> NIL" in s.execute("(HOLD)").splitlines()  # already holding
    assert "> OK" in s.execute("(LETGO)").splitlines()


def test_world_command_loads_a_predefined_world() -> None:
    s = Session(7)
    out = s.execute("(WORLD 0)")
    assert out.startswith("; world 0: ")
    assert s.tabletop.world.name == utak.World.predefined(0).name
    assert "> OK" in out.splitlines()


def test_lisp_numbers() -> None:
    assert lisp_number(3 * math.sqrt(2)) == "4.24264"
    assert lisp_number(math.pi / 4) == "0.785398"
    assert lisp_number(1.0) == "1.0"
    assert lisp_number(-2.0) == "-2.0"
    assert lisp_number(0.0) == lisp_number(-0.0) == "0.0"
    assert lisp_number(1e-7) == "1e-07"


def test_retina_layout_writes_every_field_once() -> None:
    rng = np.random.default_rng(5)
    t = utak.Tabletop(7)
    for _ in range(20):
        t.slide(float(rng.uniform(0, 8)), float(rng.uniform(0, 2 * math.pi)))
        r = t.retina()
        text = format_retina(r)
        lines = text.splitlines()
        assert len(lines) == 16 and all(len(line) <= 31 for line in lines)
        digits = sorted(int(c) for c in text if c.isdigit())
        assert digits == sorted(r.levels.tolist())
        assert lines[8][14] == "7"  # Utak's square


def test_script_lines_of_scripts_and_transcripts() -> None:
    script = "; comment\n(HOLD)\n\n  (PUSHTO 1.0 N)  \n"
    assert list(script_lines(script)) == ["(HOLD)", "(PUSHTO 1.0 N)"]
    text = transcript(7, script_lines(script))
    assert list(script_lines(text)) == ["(HOLD)", "(PUSHTO 1.0 N)"]


def test_transcripts_replay_exactly() -> None:
    text = transcript(7, ["(HOLD)", "(PUSHTO 3.0 N)", "(TURND -20)", "(BAD)", "(LETGO)", "(SLIDE 4.0 SW)", "(THLOOK)"])
    assert replay(text) == text


def test_quit_ends_a_script() -> None:
    text = transcript(7, ["(SLIDE 1.0 N)", "(QUIT)", "(SLIDE 1.0 N)"])
    assert [line for line in text.splitlines() if line.startswith("* ")] == ["* (SLIDE 1.0 N)", "* (QUIT)"]


def test_the_l_shaped_object_session_of_figure_iii_14() -> None:
    # A user steers Utak by hand in world 7 until the L is through the door. Regenerate with
    #   utak repl --world 7 --script tests/data/transcripts/lshape_iii14.script \
    #       --transcript tests/data/transcripts/lshape_iii14.txt
    script = (DATA / "lshape_iii14.script").read_text(encoding="utf-8")
    expected = (DATA / "lshape_iii14.txt").read_text(encoding="utf-8")
    got = transcript(7, script_lines(script))
    assert got == expected
    # The task is done: every square of the L lies east of the wall (x >= 25).
    t = utak.Tabletop(7)
    s = Session(7)
    for line in script_lines(script):
        s.execute(line)
    t = s.tabletop
    squares = np.array(t.objects["L"].squares)
    assert squares[:, 0].min() >= 25
    assert s.errors == 0
    t.check_invariants()


def test_cli_script_and_transcript(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "s.txt"
    script.write_text("(HOLD)\n(PUSHTO 2.0 N)\n", encoding="utf-8")
    out = tmp_path / "t.txt"
    assert main(["repl", "--world", "7", "--script", str(script), "--transcript", str(out)]) == 0
    assert out.read_text(encoding="utf-8") == transcript(7, ["(HOLD)", "(PUSHTO 2.0 N)"])
    # A transcript given as a script replays from its own header's world.
    assert main(["repl", "--script", str(out)]) == 0
    assert capsys.readouterr().out == out.read_text(encoding="utf-8")
    script.write_text("(HOLD)\n(FLY)\n", encoding="utf-8")
    assert main(["repl", "--script", str(script)]) == 2
    assert "> ERROR unknown command 'FLY'" in capsys.readouterr().out
    assert main(["repl", "--world", "12", "--script", str(script)]) == 2
    assert "predefined worlds are 0 to 8" in capsys.readouterr().err


ROOT = Path(__file__).resolve().parents[2]


def test_docs_example_transcript_is_current() -> None:
    text = (ROOT / "docs" / "repl.md").read_text(encoding="utf-8")
    block = text.split("<!-- example: box_room -->\n```text\n", 1)[1].split("```", 1)[0]
    commands = [line[2:] for line in block.splitlines() if line.startswith("* ")]
    assert commands == ["(ROLL 5.0 NE)", "(HOLD)", "(PUSHTO 6.0 NE)"]
    world = str(DATA / "box_room.json")
    assert block == transcript(world, commands).replace(world, "tests/data/transcripts/box_room.json")


@pytest.mark.parametrize("page", ["repl.md", "senses.md"])
def test_docs_python_snippets_run(page: str) -> None:
    text = (ROOT / "docs" / page).read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks
    for block in blocks:
        exec(compile(block, page, "exec"), {})


def test_interactive_session_logs_the_same_transcript(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    import builtins
    import sys

    lines = iter(["(HOLD)", "", "(pushto 2 n)", "(FLY)", "(QUIT)", "(SLIDE 1 N)"])

    def fake_input(prompt: str = "") -> str:
        return next(lines)

    monkeypatch.setattr(builtins, "input", fake_input)
    monkeypatch.setattr(sys.stdin, "isatty", lambda: True)
    monkeypatch.setenv("UTAK_HISTORY", str(tmp_path / "history"))
    out = tmp_path / "t.txt"
    assert main(["repl", "--world", "7", "--transcript", str(out)]) == 0
    assert out.read_text(encoding="utf-8") == transcript(7, ["(HOLD)", "(pushto 2 n)", "(FLY)", "(QUIT)"])
    shown = capsys.readouterr().out
    assert "> OK (2.0 0.0)" in shown and "> ERROR unknown command 'FLY'" in shown
    assert next(lines) == "(SLIDE 1 N)"  # (QUIT) ended the session
    pytest.importorskip("readline")
    assert (tmp_path / "history").exists()  # the history is kept for the next session
