"""``utak repl``: a TABLETOP session in the command language of the thesis's A.1.

Interactive (line editing and history through readline) when standard input is a terminal;
otherwise, or with ``--script``, it runs the commands of a script (or of a transcript) and
writes the transcript to standard output or ``--transcript OUT``.

Exit codes: 0 every command was well formed (and a replayed transcript came out the same), 1 a
replayed transcript diverged (the first differing line is named), 2 some commands were not well
formed (the session went on past them) or the world could not be loaded.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import Any

from utak.repl import HELP, Session, divergence, run_script, script_lines
from utak.tabletop import MODES



def history_file() -> Path:
    """Where interactive sessions keep their readline history (``$UTAK_HISTORY``)."""
    return Path(os.environ.get("UTAK_HISTORY", Path.home() / ".utak_history"))


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "repl",
        help="steer Utak by hand with the TABLETOP command language (A.1)",
        description="A TABLETOP session: (SLIDE 5.0 NE), (HOLD), (PUSHTO 6.0 N), (TURN PI/2), "
        "(TURND -30), (LETGO), (WORLD 3), (THLOOK), (TABLETOP). Reads a script from --script "
        "or piped standard input and writes a transcript that replays exactly.",
    )
    where = p.add_mutually_exclusive_group()
    where.add_argument("world", nargs="?", help="a world file (or a predefined number 0-8)")
    where.add_argument("--world", dest="world_n", type=int, metavar="N", help="predefined world 0-8 (default 7)")
    p.add_argument("--script", metavar="FILE", help="commands to run, one a line ('-' for standard input)")
    p.add_argument("--transcript", metavar="OUT", help="write the session's transcript here")
    p.add_argument("--episode", metavar="OUT", help="also record the session as a utak-episode/1 file (utak replay)")
    p.add_argument(
        "--mode", choices=MODES, help="collision mode (default: a transcript's header, else digital)"
    )
    p.add_argument(
        "--epsilon", type=float, help="back-off distance of halted motions (default: a transcript's header, else 0.01)"
    )
    p.set_defaults(run=run)


def _world(args: argparse.Namespace) -> int | str | None:
    if args.world_n is not None:
        if not 0 <= args.world_n <= 8:
            raise ValueError(f"--world {args.world_n}: predefined worlds are 0 to 8")
        return args.world_n
    return args.world


def run(args: argparse.Namespace) -> int:
    if args.script is None and sys.stdin.isatty():
        world = _world(args)
        session = Session(
            7 if world is None else world,
            mode=args.mode or "digital",
            epsilon=0.01 if args.epsilon is None else args.epsilon,
        )
        episode = _episode(session, args.episode)
        try:
            return _interactive(session, args.transcript)
        finally:
            if episode is not None:
                episode.close()
    text = sys.stdin.read() if args.script in (None, "-") else Path(args.script).read_text(encoding="utf-8")
    # A transcript's header names the world, mode and epsilon it was made with; what the
    # command line gives explicitly wins (then the replay is a new session, not a check).
    session = Session.from_transcript(text, world=_world(args), mode=args.mode, epsilon=args.epsilon)
    episode = _episode(session, args.episode)
    out = "\n".join(run_script(session, script_lines(text))) + "\n"
    if episode is not None:
        episode.close()
    if args.transcript:
        Path(args.transcript).write_text(out, encoding="utf-8")
    else:
        sys.stdout.write(out)
    if session.errors:
        return 2
    overridden = _world(args) is not None or args.mode is not None or args.epsilon is not None
    where = divergence(text, out) if text.startswith("; utak repl transcript") and not overridden else None
    if where is not None:
        line, recorded, replayed = where
        print(
            f"utak repl: the replay diverges from {args.script or 'the transcript'} at line {line}: "
            f"recorded {recorded!r}, replayed {replayed!r}",
            file=sys.stderr,
        )
        return 1
    return 0


def _episode(session: Session, path: str | None) -> Any:
    if path is None:
        return None
    from utak.episode import EpisodeWriter

    session.episode = EpisodeWriter(path, session.tabletop, kind="repl")
    return session.episode


def _interactive(session: Session, transcript: str | None) -> int:
    try:
        import readline
    except ImportError:  # pragma: no cover - platforms without readline
        readline = None  # type: ignore[assignment]
    if readline is not None:
        try:
            readline.read_history_file(history_file())
        except OSError:
            pass
    log = [session.header(), session.state()]
    print(session.state())
    print("; (HELP) lists the commands; (QUIT) or end-of-file ends the session")
    try:
        while not session.done:
            try:
                line = input("* ")
            except EOFError:
                print()
                break
            if not line.strip():
                continue
            out = session.execute(line) if line.strip().upper() != "HELP" else HELP
            print(out)
            log += [f"* {line.strip()}", out]
    except KeyboardInterrupt:
        print()
    finally:
        if readline is not None:
            try:
                readline.write_history_file(history_file())
            except OSError:
                pass
        if transcript:
            Path(transcript).write_text("\n".join(log) + "\n", encoding="utf-8")
    return 0
