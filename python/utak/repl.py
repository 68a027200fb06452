"""The TABLETOP command language (thesis A.1) and the session display of figures III.14-15.

A session reads commands such as ``(SLIDE 5.0 NE)`` and after each one prints what the
thesis's TABLETOP printed: the TABLE with ``*`` for Utak, the 3x3 squares around him (the
centre shows OVERLAY), the response with the achieved amounts, the retinal impression laid
out like figure I.3(b), and the tactile impression.

Grammar (case-insensitive; one command per line; ``;`` starts a comment)::

    (SLIDE distance orientation)     alias (ROLL ...)
    (HOLD) | (HOLD orientation) | (HOLD colour)
    (LETGO)
    (PUSHTO distance orientation)    alias (PUSH ...)
    (TURN radians)                   radians: a number, PI, PI/2, -PI, PI/n, -PI/n
    (TURND degrees)
    (WORLD n)                        n: a predefined world 0-8
    (THLOOK)                         the retinal and tactile impressions
    (TABLETOP)                       the TABLE and the 3x3 squares around Utak
    (HELP) | (QUIT)

``distance`` is a number (negative moves backwards); ``orientation`` a compass word
(N NE E SE S SW W NW) or a number of radians clockwise from north. A.1 asks for numbers with
a decimal point; integers are accepted too.

A transcript is the text a session prints with each command echoed after ``* ``; replaying
its commands (:func:`replay`) reproduces it exactly, so sessions can be diffed.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from utak import _core
from utak.tabletop import Tabletop
from utak.world import World

COMPASS = ("N", "NE", "E", "SE", "S", "SW", "W", "NW")
ACTIONS = ("SLIDE", "HOLD", "LETGO", "PUSHTO", "TURN", "TURND")
VERBS = ACTIONS + ("WORLD", "THLOOK", "TABLETOP", "HELP", "QUIT")
ALIASES = {"ROLL": "SLIDE", "PUSH": "PUSHTO"}
PREDEFINED = 9

# A row of the printed TABLE: one character per square, blanks between.
_TABLE_ROW = re.compile(r"(?:[A-Z.*] )*[A-Z.*]")
_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", re.ASCII)
_PI = re.compile(r"([+-]?)PI(?:/(.+))?", re.IGNORECASE)

HELP = """commands (case-insensitive):
  (SLIDE distance orientation)  (ROLL ...)    move free Utak
  (HOLD) (HOLD NE) (HOLD A)                   grasp an adjacent movable object
  (LETGO)                                     release it
  (PUSHTO distance orientation)               move Utak and the held object
  (TURN radians) (TURN PI/2)  (TURND degrees) turn them, positive clockwise
  (WORLD n)                                   load predefined world 0-8
  (THLOOK)  (TABLETOP)                        show the impressions / the TABLE
  (QUIT)
orientation: N NE E SE S SW W NW or radians clockwise from north"""


class CommandError(ValueError):
    """A malformed command; the message is one line naming what is wrong."""


@dataclass(frozen=True)
class Command:
    """One parsed command.

    ``verb`` is the canonical name (aliases resolved); ``args`` the parsed arguments
    (floats in radians or squares, a world number, or a HOLD selector); ``text`` the command
    as written back in canonical form.
    """

    verb: str
    args: tuple[Any, ...]
    text: str


def _number(tok: str, verb: str, what: str) -> float:
    if not _NUMBER.fullmatch(tok):
        raise CommandError(f"{verb}: {what} {tok!r} is not a number")
    v = float(tok)
    if not math.isfinite(v):
        raise CommandError(f"{verb}: {what} {tok!r} is not finite")
    return v


def _orientation(tok: str, verb: str) -> float:
    up = tok.upper()
    if up in COMPASS:
        return COMPASS.index(up) * math.pi / 4
    if not _NUMBER.fullmatch(tok):
        raise CommandError(
            f"{verb}: orientation {tok!r} is not a compass word (N NE E SE S SW W NW) or a number of radians"
        )
    return _number(tok, verb, "orientation")


def _radians(tok: str, verb: str) -> float:
    m = _PI.fullmatch(tok)
    if m:
        sign = -1.0 if m.group(1) == "-" else 1.0
        if m.group(2) is None:
            return sign * math.pi
        d = _number(m.group(2), verb, "divisor of PI")
        if d == 0:
            raise CommandError(f"{verb}: {tok!r} divides PI by zero")
        if not math.isfinite(math.pi / d):
            raise CommandError(f"{verb}: {tok!r} is not a finite angle")
        return sign * math.pi / d
    if not _NUMBER.fullmatch(tok):
        raise CommandError(f"{verb}: angle {tok!r} is not a number of radians, PI or PI/n")
    return _number(tok, verb, "angle")


def _arity(verb: str, args: list[str], n: int, usage: str) -> None:
    if len(args) != n:
        got = "nothing" if not args else " ".join(args)
        raise CommandError(f"{verb}: takes {usage}, got {got}")


def parse(line: str) -> Command:
    """Parse one command of the TABLETOP command language.

    Parameters
    ----------
    line : str
        A command such as ``"(SLIDE 5.0 NE)"``; case-insensitive, surrounding blanks and a
        trailing ``;`` comment ignored.

    Returns
    -------
    Command
        The verb (aliases resolved), the parsed arguments, and the canonical text.

    Raises
    ------
    CommandError
        A one-line message naming what is wrong (unbalanced parentheses, an unknown command,
        a wrong number of arguments, a bad number, orientation or colour).

    Notes
    -----
    Orientations are compass words or radians clockwise from north; angles for ``TURN`` are
    radians or ``PI``, ``PI/2``, ``-PI/n``; ``TURND`` takes degrees. ``HOLD`` takes an
    optional compass word (the adjacent square to grasp) or colour letter.

    References
    ----------
    Rowat (1979), appendix A.1 (TABLETOP user's manual); figure III.14.

    Examples
    --------
    >>> parse("(roll 5.0 ne)")
    Command(verb='SLIDE', args=(5.0, 0.7853981633974483), text='(SLIDE 5.0 NE)')
    >>> parse("(TURN PI/2)").args
    (1.5707963267948966,)
    >>> parse("(SLIDE 5.0)")
    Traceback (most recent call last):
    ...
    utak.repl.CommandError: SLIDE: takes a distance and an orientation, got 5.0
    """
    s = line.split(";", 1)[0].strip()
    if not s:
        raise CommandError("empty command")
    if not s.startswith("("):
        raise CommandError(f"commands are written in parentheses, e.g. (SLIDE 5.0 NE); got {s!r}")
    if s.count("(") != 1 or s.count(")") != 1 or not s.endswith(")"):
        if re.fullmatch(r"(\([^()]*\)\s*){2,}", s):
            raise CommandError(f"one command per line; {s!r} holds {s.count('(')}")
        raise CommandError(f"unbalanced or nested parentheses in {s!r}")
    words = s[1:-1].split()
    if not words:
        raise CommandError("empty command ()")
    verb, args = words[0].upper(), words[1:]
    verb = ALIASES.get(verb, verb)
    if verb not in VERBS:
        raise CommandError(f"unknown command {words[0]!r} (try (HELP))")
    if verb in ("SLIDE", "PUSHTO"):
        _arity(verb, args, 2, "a distance and an orientation")
        d = _number(args[0], verb, "distance")
        o = _orientation(args[1], verb)
        return Command(verb, (d, o), f"({verb} {args[0]} {args[1].upper()})")
    if verb == "HOLD":
        if not args:
            return Command(verb, (None,), "(HOLD)")
        _arity(verb, args, 1, "nothing, an orientation or a colour letter")
        up = args[0].upper()
        if up in COMPASS:
            return Command(verb, (up,), f"(HOLD {up})")
        if len(up) == 1 and "A" <= up <= "Z" and up != "B":
            return Command(verb, (up,), f"(HOLD {up})")
        try:
            return Command(verb, (_orientation(args[0], verb),), f"(HOLD {args[0]})")
        except CommandError:
            raise CommandError(
                f"HOLD: {args[0]!r} is neither a compass word, a number of radians nor a colour letter A-Z other than B"
            ) from None
    if verb == "TURN":
        _arity(verb, args, 1, "an angle in radians (a number, PI, PI/2)")
        return Command(verb, (_radians(args[0], verb),), f"(TURN {args[0].upper()})")
    if verb == "TURND":
        _arity(verb, args, 1, "an angle in degrees")
        return Command(verb, (_number(args[0], verb, "angle"),), f"(TURND {args[0]})")
    if verb == "WORLD":
        _arity(verb, args, 1, f"a world number 0-{PREDEFINED - 1}")
        if not re.fullmatch(r"[0-9]{1,3}", args[0]) or not 0 <= int(args[0]) < PREDEFINED:
            raise CommandError(f"WORLD: {args[0]!r} is not a predefined world 0-{PREDEFINED - 1}")
        return Command(verb, (int(args[0]),), f"(WORLD {int(args[0])})")
    _arity(verb, args, 0, "no arguments")
    return Command(verb, (), f"({verb})")


def lisp_number(x: float) -> str:
    """A number as TABLETOP prints it: six significant digits, always with a decimal point.

    Examples
    --------
    >>> lisp_number(3 * 2 ** 0.5), lisp_number(math.pi / 4), lisp_number(1.0), lisp_number(-0.0)
    ('4.24264', '0.785398', '1.0', '0.0')
    """
    if x == 0:
        return "0.0"
    s = f"{x:.6g}"
    return s if any(c in s for c in ".en") else s + ".0"


# The retina laid out like figure I.3(b): one text cell per band of the window, the bands
# being the rows/columns of the finest fields there (4 4 2 2 1x8 2 2 4 4 squares).
_BANDS = np.array([0, 4, 8, 10, 12, 13, 14, 15, 16, 17, 18, 19, 20, 22, 24, 28])


def _field_ids() -> np.ndarray:
    ids = np.full((32, 32), -1, dtype=np.int64)
    for k, (dx, dy, size) in enumerate(_core.retinal_fields().tolist()):
        ids[dy + 15 : dy + 15 + size, dx + 15 : dx + 15 + size] = k
    return ids


_IDS = _field_ids()
_BAND_IDS = _IDS[np.ix_(_BANDS, _BANDS)]
# A field's graylevel is written once, in its north-west band cell (as in figure I.3(b)).
_SHOW = np.ones_like(_BAND_IDS, dtype=bool)
_SHOW[:-1, :] &= _BAND_IDS[:-1, :] != _BAND_IDS[1:, :]
_SHOW[:, 1:] &= _BAND_IDS[:, 1:] != _BAND_IDS[:, :-1]


def format_retina(impression: _core.RetinalImpression) -> str:
    """The retinal impression as text, laid out like figure I.3(b).

    One text cell per band (4 4 2 2 1 1 1 1 1 1 1 1 2 2 4 4 squares across and up), north
    up; each field's graylevel is written once, in its north-west cell. Utak's own square,
    the south-west of the central four, shows 7.

    References
    ----------
    Rowat (1979), III.2.2 and figure I.3(b).

    Examples
    --------
    >>> t = Tabletop(World.predefined(7))
    >>> lines = format_retina(t.retina()).splitlines()
    >>> len(lines), lines[8][2 * 7]     # Utak: row 8 from the top, column 7, two characters a cell
    (16, '7')
    """
    shown = impression.levels[_BAND_IDS]
    cells = np.where(_SHOW, shown.astype(str), " ")
    return "\n".join(" ".join(row).rstrip() for row in cells[::-1])


def format_neighbourhood(t: Tabletop) -> str:
    """The 3x3 TABLE squares around Utak, north up; the centre shows OVERLAY.

    Parameters
    ----------
    t : Tabletop
        The state.

    Returns
    -------
    str
        Three lines of three letters (``.`` empty, ``B`` verge, a colour letter); the centre
        is the OVERLAY variable: ``.`` unless Utak's square is inside an object's.

    References
    ----------
    Rowat (1979), III.1.2.1 (the overlay problem) and III.1.3 (the session of figure III.14).

    Examples
    --------
    >>> print(format_neighbourhood(Tabletop(7)))    # the L's corner touches him NE
    . . A
    . . .
    . . .
    """
    n = dict(zip(COMPASS, t.tactile()))
    rows = ((n["NW"], n["N"], n["NE"]), (n["W"], t.overlay, n["E"]), (n["SW"], n["S"], n["SE"]))
    return "\n".join(" ".join(r) for r in rows)


def format_tactile(t: Tabletop) -> str:
    """The tactile impression as one line, in the order N NE E SE S SW W NW.

    References
    ----------
    Rowat (1979), III.2.2 (the tactile receptors).

    Examples
    --------
    >>> format_tactile(Tabletop(7))
    'tactile: N:. NE:A E:. SE:. S:. SW:. W:. NW:.'
    """
    return "tactile: " + " ".join(f"{d}:{c}" for d, c in zip(COMPASS, t.tactile()))


def format_table(t: Tabletop) -> str:
    """The TABLE as TABLETOP displayed it: north up, one letter a square, blank-separated.

    References
    ----------
    Rowat (1979), III.1.3 and figure III.14 (``*`` is the BUGMARK).

    Examples
    --------
    >>> format_table(Tabletop(7)).splitlines()[0][:9]
    'B B B B B'
    """
    return "\n".join(" ".join(row) for row in t.render_ascii().splitlines())


def format_response(cmd: Command, r: _core.ActionResult) -> str:
    """The response line: ``> OK``, ``> HIT!`` or ``> NIL`` and the achieved amounts.

    Parameters
    ----------
    cmd : Command
        The action command.
    r : ActionResult
        What the action did.

    Returns
    -------
    str
        ``> RESPONSE (distance direction)`` for SLIDE and PUSHTO, ``(angle)`` for TURN
        (radians) and TURND (degrees), ``(HOLDING name)`` for HOLD; ``> NIL`` alone.

    References
    ----------
    Rowat (1979), III.2.3 and figure III.15 (proprioception: ``(4.24264 0.785398)``).

    Examples
    --------
    >>> t = Tabletop(7)
    >>> format_response(parse("(SLIDE 1 N)"), t.slide(1.0, "N"))
    '> OK (1.0 0.0)'
    """
    if r.response == "NIL":
        return "> NIL"
    if cmd.verb in ("SLIDE", "PUSHTO"):
        return f"> {r.response} ({lisp_number(r.achieved)} {lisp_number(r.direction)})"
    if cmd.verb == "TURN":
        return f"> {r.response} ({lisp_number(r.achieved)})"
    if cmd.verb == "TURND":
        return f"> {r.response} ({lisp_number(math.degrees(r.achieved))})"
    if cmd.verb == "HOLD":
        return f"> {r.response} (HOLDING {r.object})"
    return f"> {r.response}"


class Session:
    """A TABLETOP session: executes commands and returns what TABLETOP prints for each.

    Parameters
    ----------
    world : World, int or str
        The starting world: a predefined number or a path (written in the transcript
        header as an absolute path, so the transcript replays); a World object is named there by its name only,
        and such a transcript replays only through :func:`transcript` with the same object.
    mode, epsilon
        Passed to :class:`utak.Tabletop`.

    References
    ----------
    Rowat (1979), A.1 and the session of figure III.14.

    Examples
    --------
    >>> s = Session(7)
    >>> out = s.execute("(slide 1 n)")
    >>> [line for line in out.splitlines() if line.startswith(">")]
    ['> OK (1.0 0.0)']
    >>> s.execute("(SLIDE far N)")
    "> ERROR SLIDE: distance 'far' is not a number"
    """

    def __init__(self, world: World | int | str = 7, mode: str = "digital", epsilon: float = 0.01) -> None:
        self.source = _source(world)
        self.mode, self.epsilon = mode, epsilon
        self.tabletop = Tabletop(world, mode=mode, epsilon=epsilon)
        self.errors = 0
        self.done = False
        #: An :class:`utak.episode.EpisodeWriter` recording every action (``--episode``).
        self.episode: Any = None

    def header(self) -> str:
        """Transcript header: the world and the options (read back by :func:`replay`)."""
        return (
            f"; utak repl transcript\n; world: {_one_line(self.source)}\n"
            f"; mode: {self.mode}\n; epsilon: {self.epsilon!r}\n"
            f"; {_one_line(self.tabletop.world.name)}"
            + (f" -- task: {_one_line(self.tabletop.world.task)}" if self.tabletop.world.task else "")
        )

    @classmethod
    def from_transcript(
        cls, text: str, world: World | int | str | None = None, mode: str | None = None, epsilon: float | None = None
    ) -> Session:
        """A session at the start of a transcript: its header's world, mode and epsilon,
        each unless given here (a plain script starts from world 7, digital, 0.01).

        This is how :func:`replay`, ``utak repl --script`` and ``render --transcript`` read a
        header, so all three start a recorded session alike.

        Examples
        --------
        >>> text = transcript(3, ["(SLIDE 1 N)"], mode="exact", epsilon=0.05)
        >>> s = Session.from_transcript(text)
        >>> s.source, s.mode, s.epsilon
        ('3', 'exact', 0.05)
        """
        o = transcript_options(text)
        try:
            return cls(
                o["world"] if world is None else world,
                mode=o["mode"] if mode is None else mode,
                epsilon=o["epsilon"] if epsilon is None else epsilon,
            )
        except (ValueError, OSError) as e:
            # A header's world that cannot be loaded, or an epsilon TABLETOP refuses.
            raise CommandError(f"cannot start the transcript's session: {e}") from None

    def state(self) -> str:
        """The full display: TABLE, 3x3, retinal and tactile impressions."""
        return "\n".join((self.look_table(), self.look_senses()))

    def look_table(self) -> str:
        return format_table(self.tabletop) + "\n\n" + format_neighbourhood(self.tabletop)

    def look_senses(self) -> str:
        return "retinal impression:\n" + format_retina(self.tabletop.retina()) + "\n" + format_tactile(self.tabletop)

    def execute(self, line: str) -> str:
        """Run one command line; return what TABLETOP prints (an error is one line and
        changes nothing)."""
        try:
            cmd = parse(line)
        except CommandError as e:
            self.errors += 1
            return f"> ERROR {e}"
        try:
            return self._run(cmd)
        except ValueError as e:
            self.errors += 1
            return f"> ERROR {cmd.verb}: {e}"

    def _run(self, cmd: Command) -> str:
        t = self.tabletop
        if cmd.verb == "HELP":
            return HELP
        if cmd.verb == "QUIT":
            self.done = True
            return "> OK"
        if cmd.verb == "THLOOK":
            return self.look_senses()
        if cmd.verb == "TABLETOP":
            return self.look_table()
        if cmd.verb == "WORLD":
            self.tabletop = Tabletop(World.predefined(cmd.args[0]), mode=self.mode, epsilon=self.epsilon)
            if self.episode is not None:
                self.episode.world(self.tabletop)
            w = self.tabletop.world
            task = f"\n; task (read by the user, not Utak!): {w.task}" if w.task else ""
            return f"; world {cmd.args[0]}: {w.name}{task}\n" + self.state_with("> OK")
        r = self.act(cmd)
        return self.state_with(format_response(cmd, r))

    def act(self, cmd: Command) -> _core.ActionResult:
        """Apply an action command to the tabletop and return the action's result (recorded
        in :attr:`episode` when there is one)."""
        if cmd.verb not in ACTIONS:
            raise CommandError(f"{cmd.verb} is not an action")
        verb = cmd.verb.lower()
        args = cmd.args if cmd.verb != "LETGO" else ()
        r = getattr(self.tabletop, verb)(*args)
        if self.episode is not None:
            self.episode.act((verb, *args), r)
        return r

    def state_with(self, response: str) -> str:
        return "\n".join((self.look_table(), response, self.look_senses()))


def script_lines(text: str) -> Iterator[str]:
    """The command lines of a script or a transcript.

    A transcript's commands are its lines starting with ``* `` (everything else is output);
    in a plain script every line that is not blank or a ``;`` comment is a command.

    References
    ----------
    Rowat (1979), A.1 (the commands).

    Examples
    --------
    >>> list(script_lines("; push it\\n(HOLD)\\n\\n(PUSHTO 1.0 N)\\n"))
    ['(HOLD)', '(PUSHTO 1.0 N)']
    """
    lines = text.splitlines()
    transcript = any(line.startswith("; utak repl transcript") for line in lines[:1])
    for line in lines:
        if transcript:
            # A TABLE row whose first square is Utak's ("* . . B", Utak in column 0) is output.
            if line.startswith("* ") and not _TABLE_ROW.fullmatch(line):
                yield line[2:]
        elif line.strip() and not line.lstrip().startswith(";"):
            yield line.strip()


def transcript_options(text: str) -> dict[str, Any]:
    """``world``, ``mode`` and ``epsilon`` from a transcript's header (defaults if absent,
    or if the text is a plain script).

    Raises
    ------
    CommandError
        A header value that cannot be used, naming its line (``transcript line 3: mode ...``).

    Examples
    --------
    >>> transcript_options("; utak repl transcript\\n; world: 3\\n; mode: exact\\n")
    {'world': '3', 'mode': 'exact', 'epsilon': 0.01}
    """
    from utak.tabletop import MODES

    opts: dict[str, Any] = {"world": "7", "mode": "digital", "epsilon": 0.01}
    lines = text.splitlines()
    if not lines or not lines[0].startswith("; utak repl transcript"):
        return opts
    # Lines 2-4 only: line 5 is the world's name and task, which may read like an option.
    for n, line in enumerate(lines[1:4], start=2):
        for key in ("world", "mode", "epsilon"):
            if not line.startswith(f"; {key}: "):
                continue
            value = line[len(key) + 4 :].strip()
            if key == "epsilon":
                try:
                    opts[key] = float(value)
                except ValueError:
                    raise CommandError(f"transcript line {n}: epsilon {value!r} is not a number") from None
            elif key == "mode" and value not in MODES:
                raise CommandError(f"transcript line {n}: mode {value!r} is not one of {', '.join(MODES)}")
            else:
                opts[key] = value
    return opts


def divergence(recorded: str, replayed: str) -> tuple[int, str, str] | None:
    """Where a replay first differs from its transcript: ``(line number, recorded line,
    replayed line)`` (1-based; a missing line reads ``""``), or None when they agree.

    Examples
    --------
    >>> divergence("a\\nb\\nc\\n", "a\\nB\\nc\\n")
    (2, 'b', 'B')
    >>> divergence("a\\n", "a\\n") is None
    True
    """
    old, new = recorded.splitlines(), replayed.splitlines()
    for n in range(max(len(old), len(new))):
        a = old[n] if n < len(old) else ""
        b = new[n] if n < len(new) else ""
        if a != b:
            return n + 1, a, b
    return None


def run_script(session: Session, commands: Iterable[str]) -> Iterator[str]:
    """Execute commands in order, yielding the transcript piece by piece.

    Yields the header, the starting state, then each command echoed after ``* `` and its
    output; stops after ``(QUIT)``. Malformed commands yield their error line and the
    session goes on.

    References
    ----------
    Rowat (1979), A.1 and the session of figure III.14.
    """
    yield session.header()
    yield session.state()
    for line in commands:
        yield f"* {line}"
        yield session.execute(line)
        if session.done:
            break


def transcript(world: World | int | str, commands: Iterable[str], mode: str = "digital", epsilon: float = 0.01) -> str:
    """The full transcript of a scripted session.

    Parameters
    ----------
    world : World, int or str
        The starting world (a predefined number or a path; a path is written in the header
        made absolute, so the transcript replays from any directory).
    commands : iterable of str
        Command lines.
    mode, epsilon
        Passed to :class:`utak.Tabletop`.

    References
    ----------
    Rowat (1979), A.1 and figure III.14.

    Examples
    --------
    >>> text = transcript(7, ["(HOLD)", "(PUSHTO 2.0 N)"])
    >>> [l for l in text.splitlines() if l.startswith(("* ", "> "))]
    ['* (HOLD)', '> OK (HOLDING L)', '* (PUSHTO 2.0 N)', '> OK (2.0 0.0)']
    """
    return "\n".join(run_script(Session(world, mode=mode, epsilon=epsilon), commands)) + "\n"


def replay(text: str) -> str:
    """Replay a transcript's commands from its header's world and options.

    The result equals the transcript when the simulation is unchanged (sessions are
    deterministic), so a diff shows what a change to TABLETOP did to a recorded session.

    Examples
    --------
    >>> text = transcript(7, ["(HOLD)", "(TURND -30)"])
    >>> replay(text) == text
    True
    """
    return "\n".join(run_script(Session.from_transcript(text), script_lines(text))) + "\n"


def check_replay(text: str) -> None:
    """Replay a transcript and raise :class:`ReplayError` at the first line that differs.

    Examples
    --------
    >>> check_replay(transcript(7, ["(SLIDE 2 N)"]))
    >>> check_replay(transcript(7, ["(SLIDE 2 N)"]).replace("> OK (2.0", "> OK (3.0"))
    Traceback (most recent call last):
    ...
    utak.repl.ReplayError: the replay diverges from the transcript at line ...: recorded '> OK (3.0 0.0)', replayed '> OK (2.0 0.0)'
    """
    where = divergence(text, replay(text))
    if where is not None:
        raise ReplayError(*where)


class ReplayError(ValueError):
    """A replay that differs from its transcript; ``line`` (1-based), ``recorded`` and
    ``replayed`` say where and how."""

    def __init__(self, line: int, recorded: str, replayed: str) -> None:
        self.line, self.recorded, self.replayed = line, recorded, replayed
        super().__init__(
            f"the replay diverges from the transcript at line {line}: recorded {recorded!r}, replayed {replayed!r}"
        )


def _source(world: World | int | str) -> str:
    """How a transcript header names the starting world: a predefined number, a world
    file's absolute path (so the transcript replays from any directory), or a World's name."""
    if isinstance(world, World):
        return world.name
    text = str(world)
    return text if text.isdigit() else str(Path(text).resolve())


def _one_line(text: str) -> str:
    """Text for a one-line header comment: control characters escaped, so a name can
    never start a line of its own (which a replay would read as a command)."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)
