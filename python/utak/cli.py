"""The ``utak`` command line: one sub-command per module in :mod:`utak.commands`.

Exit codes: 0 success, 1 the task or check failed, 2 bad usage or input.
"""

from __future__ import annotations

import argparse
import importlib
import re
import sys

from utak import __version__
from utak.errors import MissingDependency

# Each name is a module utak.commands.<name> with ``add_parser(subparsers)`` and ``run(args)``.
COMMANDS = ("demo", "repl", "render", "skeleton", "path", "move", "run", "replay", "view", "eval")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="utak",
        description="Rowat's 1979 robot world: TABLETOP, UTAK's senses, SHAPE and the PPA controller.",
    )
    parser.add_argument("--version", action="version", version=f"utak {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    for name in COMMANDS:
        # A command that fails to import is a broken install: let the error show.
        importlib.import_module(f"utak.commands.{name}").add_parser(sub)
    return parser


# An option's value that begins with a minus and a digit ("--from -10,-10"): argparse would
# read it as an option of its own, since "-10,-10" is not a plain negative number.
_NEGATIVE = re.compile(r"-\.?\d")


def _join_negative_values(argv: list[str]) -> list[str]:
    out: list[str] = []
    for tok in argv:
        if out and out[-1].startswith("--") and "=" not in out[-1] and _NEGATIVE.match(tok):
            out[-1] = f"{out[-1]}={tok}"
        else:
            out.append(tok)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(_join_negative_values(sys.argv[1:] if argv is None else list(argv)))
    try:
        return int(args.run(args) or 0)
    except (ValueError, OSError, MemoryError, OverflowError, RecursionError, MissingDependency) as e:
        # Every fault of the input (a world, a file, an argument, a size past the memory
        # limit) is one line naming it.
        print(f"utak {args.command}: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
