"""The ``utak`` command line: one sub-command per module in :mod:`utak.commands`.

Exit codes: 0 success, 1 the task or check failed, 2 bad usage or input.
"""

from __future__ import annotations

import argparse
import importlib
import sys

# Each name is a module utak.commands.<name> with ``add_parser(subparsers)`` and ``run(args)``.
COMMANDS = ("demo", "repl", "render", "skeleton", "path", "move", "run")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="utak",
        description="Rowat's 1979 robot world: TABLETOP, UTAK's senses, SHAPE and the PPA controller.",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    for name in COMMANDS:
        try:
            module = importlib.import_module(f"utak.commands.{name}")
        except ModuleNotFoundError as e:
            if e.name != f"utak.commands.{name}":
                raise
            continue
        module.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args) or 0)
    except (ValueError, OSError) as e:
        print(f"utak {args.command}: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
