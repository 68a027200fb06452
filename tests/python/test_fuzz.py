"""Fuzzing the inputs a user hands the package: world files, REPL command lines, transcripts.

Three targets, each with hypothesis (bounded by default: ``FUZZ`` runs ``EXAMPLES`` cases per
target, derandomized so CI is repeatable; ``UTAK_DEEP=n`` runs ``n`` times as many, drawn at
random, for a longer hunt):

1. the world loader: :meth:`utak.World.from_dict` on arbitrary JSON-like values and on every
   predefined world with fields replaced by values of the wrong type, huge integers, NaN,
   nested lists, control characters; :meth:`utak.World.load` on mutated files. The only
   exception allowed is :class:`utak.WorldError`; a world accepted must build a Tabletop and
   round-trip through ``to_dict``.
2. the REPL: :func:`utak.repl.parse` on arbitrary lines gives a Command or raises
   :class:`utak.repl.CommandError`; :meth:`utak.repl.Session.execute` never raises, answers an
   error in one line and then leaves the state as it was.
3. transcripts: a transcript made by a session replays identically
   (:func:`utak.repl.replay`); a mutated one replays or raises a named error of the package.

Every fault found is pinned by a test at the end (one minimal reproducer each); all are fixed,
so the targets above draw from every input (a new fault would be pinned there the same way).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import pytest
from conftest import DEEP
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import utak
from utak import repl
from utak.repl import CommandError, Session
from utak.tabletop import MODES
from utak.world import FORMAT, World, WorldError

#: Cases per target (times UTAK_DEEP).
EXAMPLES = 150
FUZZ = settings(
    derandomize=DEEP == 1,
    database=None,
    deadline=None,
    max_examples=EXAMPLES * DEEP,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much, HealthCheck.data_too_large],
)

#: The pinned faults' fuzz targets: no shrinking (they fail until fixed; then drop this).
FUZZ_PINNED = settings(FUZZ, phases=(Phase.explicit, Phase.generate))

PREDEFINED = [World.predefined(n).to_dict() for n in range(9)]

# --------------------------------------------------------------------------------------
# values
# --------------------------------------------------------------------------------------


def nested(depth: int, leaf: Any = 1) -> Any:
    v = leaf
    for _ in range(depth):
        v = [v]
    return v


#: Values that have broken loaders before: huge and tiny numbers, NaN, wrong types, control
#: characters, nesting (moderate: very deep nesting is pinned separately).
NASTY: list[Any] = [
    2**63, -(2**63), 2**64, 2**1024, 10**400, -(10**400), int("9" * 1000),
    math.nan, math.inf, -math.inf, -0.0, 5e-324, 1e308, 1e-320, 0, 1, -1, 16385, 16384, 65536,
    True, False, None, "", " ", "\n", "\x00", "a\nb", "a\rb", "\u2028", "\x85", "\t", "\x1b[2J",
    "; mode: exact", "* (SLIDE 1 N)", "B", "AA", "a", "\ud7ff", "é",
    [], {}, [[]], [{}], [1], [1, 2, 3], [[1, 2]], [[1, 2], [3]], [[math.nan, 1]], [[1, 2], [3, 4], [5, 6]],
    nested(50), nested(200, [1, 2]), {"a": nested(100)}, [[0, 0], [1e308, 0], [0, 1e308]],
    [[10**400, 1], [2, 2], [3, 1]], [["1", "2"], ["3", "4"], ["5", "6"]],
]  # fmt: skip

text = st.text(st.characters(codec="utf-8"), max_size=12) | st.sampled_from(["\n", "\x00", "é\u2028", "B", "A"])
leaf = (
    st.none()
    | st.booleans()
    | st.integers()
    | st.integers(min_value=-(10**401), max_value=10**401)
    | st.floats(allow_nan=True, allow_infinity=True)
    | text
    | st.sampled_from(NASTY)
)
KEYS = ["format", "name", "size", "verge", "objects", "utak", "task", "description", "position", "heading",
        "colour", "movable", "polygon"]  # fmt: skip
json_like = st.recursive(
    leaf,
    lambda kids: st.lists(kids, max_size=5) | st.dictionaries(st.sampled_from(KEYS) | text, kids, max_size=5),
    max_leaves=25,
)


def paths(v: Any, here: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    """Every path into a JSON value (dict keys and list indices), the root excluded."""
    out = []
    if isinstance(v, dict):
        for k, c in v.items():
            out.append(here + (k,))
            out += paths(c, here + (k,))
    elif isinstance(v, list):
        for k, c in enumerate(v):
            out.append(here + (k,))
            out += paths(c, here + (k,))
    return out


def copy_json(v: Any) -> Any:
    if isinstance(v, dict):
        return {k: copy_json(c) for k, c in v.items()}
    if isinstance(v, list):
        return [copy_json(c) for c in v]
    return v


@st.composite
def mutated_world(draw: Any) -> Any:
    """A predefined world with 1-4 of its fields replaced, deleted or added."""
    d = copy_json(draw(st.sampled_from(PREDEFINED)))
    for _ in range(draw(st.integers(1, 4))):
        ps = paths(d)
        if not ps:
            break
        p = draw(st.sampled_from(ps))
        parent = d
        for k in p[:-1]:
            parent = parent[k]
        how = draw(st.sampled_from(["replace", "replace", "replace", "delete", "add", "swap", "number", "number"]))
        if how == "number":  # a number of the world (a coordinate, a size, the heading)
            nums = [q for q in ps if isinstance(_at(d, q), (int, float)) and not isinstance(_at(d, q), bool)]
            if nums:
                p = draw(st.sampled_from(nums))
                parent = _at(d, p[:-1])
            how = "replace"
        # (A copy: later mutations must not reach into the shared NASTY values.)
        value = copy_json(draw(st.sampled_from(NUMBERS) | json_like) if isinstance(_at(d, p), (int, float)) else draw(json_like))
        if how == "replace":
            parent[p[-1]] = value
        elif how == "delete":
            del parent[p[-1]]
        elif how == "add":
            if isinstance(parent, dict):
                parent[draw(st.sampled_from(KEYS) | text)] = value
            else:
                parent.insert(draw(st.integers(0, len(parent))), value)
        else:  # swap: a value from elsewhere in the world (right type, wrong place)
            q = draw(st.sampled_from(ps))
            other = d
            for k in q:
                other = other[k]
            parent[p[-1]] = copy_json(other)
    return d


def _at(d: Any, path: tuple[Any, ...]) -> Any:
    for k in path:
        d = d[k]
    return d


#: Numbers for a numeric field.
NUMBERS: list[Any] = [2**64, 10**400, -(10**400), 2**1024, math.nan, math.inf, -math.inf, -0.0, 5e-324, 1e308, -1e308,
                      1e300, 1e-300, 1e9, -1, 0, 16384, 16385, 0.5, 47.5, 48, True, "1", None, [1], 2**53 + 1]  # fmt: skip


def expect_world_error(fn: Any, *args: Any) -> World | None:
    """Call a loader: a World, or None when it raised WorldError; anything else fails."""
    try:
        w = fn(*args)
    except WorldError as e:
        assert isinstance(e, ValueError)
        assert "\n" not in str(e), "a WorldError message is one line"
        return None
    assert isinstance(w, World)
    return w


def accepted(w: World) -> None:
    """What an accepted world must do: build a Tabletop, round-trip through its dict."""
    t = utak.Tabletop(w)
    t.check_invariants()
    again = World.from_dict(json.loads(json.dumps(w.to_dict())))
    assert again.to_dict() == w.to_dict()


# --------------------------------------------------------------------------------------
# 1. the world loader
# --------------------------------------------------------------------------------------


@FUZZ
@given(v=json_like)
def test_from_dict_arbitrary_values(v: Any) -> None:
    w = expect_world_error(World.from_dict, v)
    if w is not None:
        accepted(w)


@FUZZ
@given(d=mutated_world())
def test_from_dict_mutated_predefined_worlds(d: Any) -> None:
    w = expect_world_error(World.from_dict, d)
    if w is not None:
        accepted(w)


@FUZZ
@given(
    fields=st.fixed_dictionaries(
        {"format": st.just(FORMAT)},
        optional={k: json_like for k in ("name", "size", "verge", "objects", "utak", "task", "description")},
    )
)
def test_from_dict_right_format_arbitrary_fields(fields: dict[str, Any]) -> None:
    w = expect_world_error(World.from_dict, fields)
    if w is not None:
        accepted(w)


def test_predefined_worlds_load_and_round_trip() -> None:
    for d in PREDEFINED:
        accepted(World.from_dict(copy_json(d)))


_TMP = tempfile.TemporaryDirectory(prefix="utak-fuzz-")


@st.composite
def world_file(draw: Any) -> tuple[str, bytes]:
    """A world file's suffix and bytes: a (mutated) world as JSON or TOML-ish text, then
    perhaps cut, spliced with junk, or raw bytes."""
    suffix = draw(st.sampled_from([".json", ".json", ".toml", ".JSON", ""]))
    d = draw(mutated_world() | st.sampled_from(PREDEFINED) | json_like)
    try:
        body = json.dumps(d, allow_nan=True)
    except (TypeError, ValueError, RecursionError):
        body = "{}"
    if suffix == ".toml":
        body = draw(st.sampled_from([body, 'format = "utak-world/1"\nname = "x"\nsize = [10, 10]\n', "a = [[[[", "x = 1e400"]))
    raw = body.encode("utf-8", "surrogatepass")
    how = draw(st.sampled_from(["as is", "cut", "splice", "bytes", "nest"]))
    if how == "cut" and raw:
        raw = raw[: draw(st.integers(0, len(raw)))]
    elif how == "splice":
        k = draw(st.integers(0, len(raw)))
        raw = raw[:k] + draw(st.binary(max_size=16) | st.sampled_from([b"\xff", b"\x00", b"NaN", b"Infinity", b"-", b"[" * 60, b"9" * 500])) + raw[k:]
    elif how == "bytes":
        raw = draw(st.binary(max_size=64))
    elif how == "nest":
        raw = b"[" * draw(st.integers(1, 3000)) + raw
    return suffix, raw


@FUZZ
@given(f=world_file())
def test_load_mutated_files(f: tuple[str, bytes]) -> None:
    suffix, raw = f
    p = Path(_TMP.name) / f"w{suffix}"
    p.write_bytes(raw)
    w = expect_world_error(World.load, p)
    if w is not None:
        accepted(w)


# --------------------------------------------------------------------------------------
# 2. the REPL command parser and session
# --------------------------------------------------------------------------------------

VERB_WORDS = ["SLIDE", "ROLL", "HOLD", "LETGO", "PUSHTO", "PUSH", "TURN", "TURND", "WORLD", "THLOOK",
              "TABLETOP", "HELP", "QUIT", "slide", "Turn", "hold", "world", "FOO", ""]  # fmt: skip
TOKENS = st.one_of(
    st.sampled_from(["N", "ne", "E", "SE", "s", "SW", "W", "NW", "NNE", "PI", "-PI", "PI/2", "-PI/4", "PI/0", "PI/-0",
                     "PI/1e-320", "PI/nan", "pi/3", "PI/", "A", "B", "Z", "a", "1e400", "-1e400", "nan", "inf",
                     "1e308", "-1e308", "1e-320", "0", "-0", "0.0", ".5", "5.", "1.", "+1", "--1", "1e", "e5", "0x10",
                     "1_000", "١٢", "½", "9" * 400, "0" * 400 + "1", "0", "3", "8", "9", "-1", "(", ")", ";", "",
                     "\x00", "\u2028"]),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.floats(-1e3, 1e3).map(lambda x: f"{x:.6g}"),
    st.integers(-(10**30), 10**30).map(str),
    st.text(max_size=6),
)  # fmt: skip


@st.composite
def command_line(draw: Any) -> str:
    """Lines that look like commands: a verb and tokens in parentheses, with variations."""
    words = [draw(st.sampled_from(VERB_WORDS))] + draw(st.lists(TOKENS, max_size=3))
    sep = draw(st.sampled_from([" ", "  ", "\t", " \u00a0"]))
    body = sep.join(words)
    line = draw(st.sampled_from(["({})", "({}", "{})", "{}", " ( {} ) ", "({}) ; comment", "({}) (HOLD)", "(({}))"])).format(body)
    return line


any_line = st.text(max_size=40) | command_line()


@FUZZ
@given(line=any_line)
def test_parse_gives_a_command_or_command_error(line: str) -> None:
    try:
        cmd = repl.parse(line)
    except CommandError as e:
        assert "\n" not in str(e), "a CommandError is one line"
        return
    assert cmd.verb in repl.VERBS
    # The canonical text parses to the same command.
    again = repl.parse(cmd.text)
    assert again.verb == cmd.verb
    assert len(again.args) == len(cmd.args)
    for a, b in zip(again.args, cmd.args):
        assert a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b)), (line, cmd, again)


@FUZZ
@given(world=st.integers(0, 8), mode=st.sampled_from(MODES), script=st.lists(any_line, min_size=1, max_size=8))
def test_session_execute_never_raises(world: int, mode: str, script: list[str]) -> None:
    s = Session(world, mode=mode)
    for line in script:
        try:
            cmd: repl.Command | None = repl.parse(line)
        except CommandError:
            cmd = None
        before = s.tabletop.fingerprint()
        source = s.tabletop.world.name
        out = s.execute(line)
        assert isinstance(out, str)
        if out.startswith("> ERROR"):
            assert "\n" not in out, "an error is one line"
            assert s.tabletop.fingerprint() == before and s.tabletop.world.name == source, "an error changed the state"
        if s.done:
            break


# --------------------------------------------------------------------------------------
# 3. transcripts
# --------------------------------------------------------------------------------------

COMPASS = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"]
amount = st.floats(-12, 12, allow_nan=False).map(lambda x: f"{x:.3f}") | st.sampled_from(["5.0", "1.", "0", "-2", "20"])
direction = st.sampled_from(COMPASS + ["ne", "0.3", "-1.2", "3.14159"])
angle = st.sampled_from(["PI", "PI/2", "-PI/4", "PI/6", "-PI/3", "0.5", "-1.2", "3"]) | st.floats(-7, 7).map(lambda x: f"{x:.4f}")
valid_command = st.one_of(
    st.tuples(st.sampled_from(["SLIDE", "ROLL", "roll", "slide"]), amount, direction).map(lambda t: f"({t[0]} {t[1]} {t[2]})"),
    st.tuples(st.sampled_from(["PUSHTO", "PUSH", "pushto"]), amount, direction).map(lambda t: f"({t[0]} {t[1]} {t[2]})"),
    st.sampled_from(["(HOLD)", "(HOLD)", "(hold)", "(HOLD NE)", "(HOLD S)", "(HOLD A)", "(HOLD C)", "(HOLD 0.5)", "(LETGO)"]),
    angle.map(lambda a: f"(TURN {a})"),
    st.floats(-200, 200).map(lambda x: f"(TURND {x:.2f})"),
    st.integers(0, 8).map(lambda n: f"(WORLD {n})"),
    st.sampled_from(["(THLOOK)", "(TABLETOP)", "(HELP)", "(SLIDE far N)", "(TURN PI/0)", "; a comment", "(HOLD) ; grasp"]),
)


@st.composite
def session_script(draw: Any) -> tuple[int, str, float, list[str]]:
    world = draw(st.integers(0, 8))
    mode = draw(st.sampled_from(MODES))
    eps = draw(st.sampled_from([0.01, 0.01, 0.05, 0.001]))
    cmds = draw(st.lists(valid_command, max_size=10))
    # Slides towards the nearest movable object's side are likelier to lead to grasps.
    if draw(st.booleans()):
        cmds = ["(SLIDE 30 N)", "(HOLD)", "(PUSHTO 3 S)", "(TURND 45)", "(LETGO)"] + cmds
    if draw(st.booleans()):
        cmds.append("(QUIT)")
    return world, mode, eps, cmds


@FUZZ
@given(s=session_script())
def test_session_transcript_replays_identically(s: tuple[int, str, float, list[str]]) -> None:
    world, mode, eps, cmds = s
    text = repl.transcript(world, cmds, mode=mode, epsilon=eps)
    assert repl.replay(text) == text
    assert repl.transcript_options(text) == {"world": str(world), "mode": mode, "epsilon": eps}


def _allowed_replay_error(e: BaseException) -> bool:
    """A named error of the package (CommandError, WorldError, ...)."""
    return isinstance(e, ValueError) and type(e).__module__.split(".")[0] == "utak"


@st.composite
def mutated_transcript(draw: Any) -> str:
    world, mode, eps, cmds = draw(session_script())
    lines = repl.transcript(world, cmds, mode=mode, epsilon=eps).split("\n")
    for _ in range(draw(st.integers(1, 4))):
        # Line 0 is the transcript's mark; lines 1-4 its header (mutated separately below).
        if len(lines) < 7:
            break
        k = draw(st.integers(5, len(lines) - 1))
        how = draw(st.sampled_from(["delete", "duplicate", "swap", "replace", "insert", "command", "char", "truncate"]))
        if how == "delete" and len(lines) > 6:
            del lines[k]
        elif how == "duplicate":
            lines.insert(k, lines[k])
        elif how == "swap":
            j = draw(st.integers(5, len(lines) - 1))
            lines[k], lines[j] = lines[j], lines[k]
        elif how == "replace":
            lines[k] = draw(st.text(max_size=30))
        elif how == "insert":
            lines.insert(k, "* " + draw(any_line))
        elif how == "command":
            lines.insert(k, "* " + draw(valid_command))
        elif how == "char":
            i = k
            line = lines[i]
            if line:
                c = draw(st.integers(0, len(line) - 1))
                lines[i] = line[:c] + draw(st.sampled_from(list("0123456789.-eE()NSEWP/; *\t\n")) | st.characters()) + line[c + 1 :]
        else:
            lines = lines[: max(1, k)]
    return "\n".join(lines)



@FUZZ
@given(text=mutated_transcript())
def test_mutated_transcript_replays_or_raises_named_error(text: str) -> None:
    try:
        out = repl.replay(text)
    except Exception as e:  # noqa: BLE001 - the point is which exceptions escape
        assert _allowed_replay_error(e), f"{type(e).__name__}: {e}"
        return
    assert isinstance(out, str)
    # The replay of a replay is itself.
    assert repl.replay(out) == out


HEADER_VALUES = {
    "world": st.sampled_from(["0", "8", "07", "9", "12", "-1", "", " 3", "x", "/", "٣"]) | st.text(max_size=8),
    "mode": st.sampled_from([*MODES, "EXACT", "", "digital ", "foo"]) | st.text(max_size=8),
    "epsilon": st.sampled_from(["0.01", "0.5", "1", "0", "-0.01", "nan", "inf", "1e400", "1e-400", "0x1", "", "x"])
    | st.floats().map(repr),
}


@FUZZ_PINNED
@given(s=session_script(), key=st.sampled_from(list(HEADER_VALUES)), data=st.data())
def test_mutated_transcript_header_replays_or_raises_named_error(s: Any, key: str, data: Any) -> None:
    world, mode, eps, cmds = s
    text = repl.transcript(world, cmds[:3], mode=mode, epsilon=eps)
    value = data.draw(HEADER_VALUES[key])
    lines = text.split("\n")
    n = {"world": 1, "mode": 2, "epsilon": 3}[key]
    lines[n] = f"; {key}: {value}"
    try:
        repl.replay("\n".join(lines))
    except Exception as e:  # noqa: BLE001
        assert _allowed_replay_error(e), f"; {key}: {value!r} -> {type(e).__name__}: {e}"


@FUZZ_PINNED
@given(
    name=st.text(max_size=20) | st.sampled_from(["mode: exact", "epsilon: 0.5", "world: 3", "a\nb", "x\u2028y"]),
    task=st.none() | st.text(max_size=20) | st.sampled_from(["mode: focus", "\n* (SLIDE 9 N)"]),
    n=st.integers(0, 8),
    cmds=st.lists(valid_command, max_size=4),
)
def test_transcript_of_a_world_file_replays_identically(name: str, task: str | None, n: int, cmds: list[str]) -> None:
    d = copy_json(PREDEFINED[n])
    d["name"] = name
    if task is None:
        d.pop("task", None)
    else:
        d["task"] = task
    try:
        w = World.from_dict(d)
    except WorldError:
        return  # control characters are refused at load
    p = Path(_TMP.name) / f"world{n}.json"
    w.save(p)
    text = repl.transcript(str(p), cmds)
    assert repl.replay(text) == text


# --------------------------------------------------------------------------------------
# faults found by fuzzing, fixed: one minimal reproducer each
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize("field", ["size", "name", "verge", "format", "task"])
def test_from_dict_deeply_nested_value(field: str) -> None:
    d = copy_json(PREDEFINED[0])
    d[field] = nested(100_000)
    with pytest.raises(WorldError):
        World.from_dict(d)


@pytest.mark.parametrize(("suffix", "body"), [(".json", "9" * 5000), (".toml", "x = " + "9" * 5000)])
def test_load_huge_integer_literal(suffix: str, body: str) -> None:
    p = Path(_TMP.name) / f"huge{suffix}"
    p.write_text(body, encoding="utf-8")
    with pytest.raises(WorldError):
        World.load(p)


def test_world_number_with_too_many_digits() -> None:
    line = "(WORLD " + "0" * 4301 + ")"
    with pytest.raises(CommandError):
        repl.parse(line)
    assert Session(7).execute(line).startswith("> ERROR")


def test_turn_pi_over_tiny_is_a_command_error() -> None:
    with pytest.raises(CommandError):
        repl.parse("(TURN PI/1e-320)")


def test_thesis1979_huge_turn_terminates() -> None:
    # Found by fuzzing: turn(1e6) took about 12 s (the other modes answer at once) and
    # turn(1e300) never returned; a turn of more than a revolution now costs one revolution.
    code = "import utak; t = utak.Tabletop(7, mode='thesis1979'); t.hold(); print(t.turn(1e6).response, t.turn(1e300).response)"
    try:
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=4, env={**os.environ})
    except subprocess.TimeoutExpired:
        pytest.fail("turn(1e6) in thesis1979 mode ran past 4 s")
    assert r.returncode == 0, r.stderr


def test_world_named_like_a_header_option() -> None:
    d = copy_json(PREDEFINED[0])
    d["name"] = "mode: exact"
    d.pop("task", None)
    p = Path(_TMP.name) / "named.json"
    World.from_dict(d).save(p)
    text = repl.transcript(str(p), ["(SLIDE 30 N)"])
    assert repl.replay(text) == text


def test_transcript_with_utak_in_column_0_replays() -> None:
    text = repl.transcript(0, ["(SLIDE 6 W)"], mode="exact")
    assert repl.replay(text) == text


def test_huge_coordinates_are_a_world_error() -> None:
    # Found by fuzzing: a verge with coordinates like 1e300 panicked in the core (PanicException).
    d = copy_json(PREDEFINED[0])
    d["verge"] = [[0, 1e300], [1e9, 0], [0, 0]]
    try:
        World.from_dict(d)
    except WorldError:
        return
    except BaseException as e:  # noqa: BLE001 - pyo3's PanicException is a BaseException
        pytest.fail(f"{type(e).__name__}: {e}")
    pytest.fail("accepted")


def test_turn_after_a_huge_turn_is_exact() -> None:
    # Found by fuzzing: after a turn by 1e17 radians, turns rotated the held object by another
    # angle than answered (its angle was kept unreduced).
    import numpy as np

    t = utak.Tabletop(7)
    assert t.hold().response == "OK"
    t.turn(1e17)
    before = t.objects["L"].polygon.copy()
    x, y = t.position
    r = t.turn(0.3)
    s, c = math.sin(r.achieved), math.cos(r.achieved)
    q = before - [x, y]
    want = np.column_stack((q[:, 0] * c + q[:, 1] * s, -q[:, 0] * s + q[:, 1] * c)) + [x, y]
    assert np.abs(t.objects["L"].polygon - want).max() < 1e-9


def test_unknown_field_with_a_newline_is_one_line() -> None:
    d = copy_json(PREDEFINED[0])
    d["\n"] = None
    with pytest.raises(WorldError) as e:
        World.from_dict(d)
    assert "\n" not in str(e.value)
