"""Wrappers for :class:`utak.env.core.TabletopEnv`: a discrete action set, and recording.

- :class:`CompassActions`: ``Discrete(n)`` actions, each a slide or push of one step size in
  one of the 8 compass directions, a grasp, a release or a turn (MiniGrid-style agents, DQN).
- :class:`RecordEpisode`: every episode written as a ``utak-episode/1`` file (kind ``env``)
  in a folder, to replay bit for bit with :func:`utak.episode.replay` (``utak replay``).

>>> import gymnasium as gym
>>> import utak
>>> from utak.env import CompassActions
>>> env = CompassActions(gym.make("utak/GoCorner-v0"))
>>> env.action_space, env.commands[:3], env.commands[-4:]
(Discrete(36), [('slide', 1.0, 'N'), ('slide', 4.0, 'N'), ('slide', 1.0, 'NE')], [('hold',), ('letgo',), ('turn', 90.0), ('turn', -90.0)])
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any, SupportsFloat

import gymnasium
from gymnasium import spaces

from utak.env.core import VERBS, TabletopEnv

#: Radians of the compass words, within [-pi, pi] as the action space has them.
COMPASS_RADIANS = {w: (k if k <= 4 else k - 8) * math.pi / 4 for k, w in enumerate(("N", "NE", "E", "SE", "S", "SW", "W", "NW"))}


class CompassActions(gymnasium.ActionWrapper[dict[str, Any], Any, dict[str, Any]]):
    """Discrete actions: compass direction and step size.

    Parameters
    ----------
    env
        A :class:`~utak.env.core.TabletopEnv` (or a wrapper of one).
    steps : sequence of float
        The step sizes, in squares, of the slides and pushes.
    turns : sequence of float
        The turns, in degrees; each is offered clockwise and anticlockwise.

    Notes
    -----
    The actions, in order (:attr:`commands` lists them as ``(verb, amount, compass)``):
    ``slide`` by each step towards N, then NE, ... NW; ``pushto`` likewise; ``hold`` (the
    first adjacent movable object in the order N NE ... NW); ``letgo``; ``turn`` by each of
    ``turns`` clockwise, then anticlockwise. The defaults give 8x2 + 8x2 + 2 + 2 = 36.
    """

    def __init__(self, env: gymnasium.Env[dict[str, Any], dict[str, Any]], steps: Sequence[float] = (1.0, 4.0), turns: Sequence[float] = (90.0,)) -> None:
        super().__init__(env)
        if not steps or any(not (0 < s <= 64) for s in steps):
            raise ValueError(f"steps {steps!r}: expected step sizes in (0, 64] squares")
        self.commands: list[tuple[Any, ...]] = []
        for verb in ("slide", "pushto"):
            self.commands += [(verb, float(s), w) for w in COMPASS_RADIANS for s in steps]
        self.commands += [("hold",), ("letgo",)]
        for sign in (1.0, -1.0):
            self.commands += [("turn", sign * float(d)) for d in turns]
        self.action_space = spaces.Discrete(len(self.commands))

    def action(self, action: int) -> dict[str, Any]:
        """The ``Dict`` action of discrete action ``action``."""
        k = int(action)
        if not 0 <= k < len(self.commands):
            raise ValueError(f"action {action!r}: expected 0-{len(self.commands) - 1}")
        verb, *args = self.commands[k]
        a: dict[str, Any] = {"verb": VERBS.index(verb)}
        if verb in ("slide", "pushto"):
            a["distance"], a["direction"] = args[0], COMPASS_RADIANS[args[1]]
        elif verb == "turn":
            a["angle"] = math.radians(args[0])
        elif verb == "hold":
            a["which"] = 0
        return a


class RecordEpisode(gymnasium.Wrapper[dict[str, Any], Any, dict[str, Any], Any]):
    """Write each episode as a ``utak-episode/1`` file (kind ``env``) in ``folder``.

    Parameters
    ----------
    env
        A :class:`~utak.env.core.TabletopEnv`, or a wrapper of one (then the actions recorded
        are the tabletop calls the environment made, whatever the outer action space).
    folder : path
        Created if missing. Episode ``k`` (from 0, counted from this wrapper's first reset)
        goes to ``<folder>/<prefix>-<k:05d>.jsonl``.
    prefix : str
        The files' name before the number.
    meta : dict, optional
        Added to every file's header ``meta`` (beside the environment's id, the family, the
        scene's seed and ``max_steps``).

    Notes
    -----
    Each line after the start records the action (the tabletop call of
    :func:`utak.env.core.command`), its answer, the impression and the true state, and the
    reward; the end line has ``success`` (``terminated``) and the judge's verdict. An episode
    left before it ends (another reset, or :meth:`close`) is closed without an end line.
    :attr:`paths` lists the files written.
    """

    def __init__(self, env: gymnasium.Env[dict[str, Any], Any], folder: str | Path, prefix: str = "episode", meta: dict[str, Any] | None = None) -> None:
        super().__init__(env)
        if not isinstance(env.unwrapped, TabletopEnv):
            raise TypeError(f"RecordEpisode wraps a utak TabletopEnv, not {type(env.unwrapped).__name__}")
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.prefix = prefix
        self.meta = dict(meta or {})
        self.paths: list[Path] = []
        self._writer: Any = None

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[dict[str, Any], dict[str, Any]]:
        from utak.episode import EpisodeWriter

        self._close_writer()
        obs, info = self.env.reset(seed=seed, options=options)
        u = self.env.unwrapped
        assert isinstance(u, TabletopEnv)
        path = self.folder / f"{self.prefix}-{len(self.paths):05d}.jsonl"
        meta = {
            "env": None if u.spec is None else u.spec.id,
            "family": u.episode_family,
            "scene_seed": u.scene_seed,
            "max_steps": u.max_steps,
            **self.meta,
        }
        self._writer = EpisodeWriter(path, u.tabletop, kind="env", task=None if u.task is None else u.task.text, meta=meta)
        self.paths.append(path)
        return obs, info

    def step(self, action: Any) -> tuple[dict[str, Any], SupportsFloat, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        u = self.env.unwrapped
        assert isinstance(u, TabletopEnv)
        if self._writer is not None and u.last_action is not None:
            self._writer.act(u.last_action, u.last_result)
            self._writer.note(reward=float(reward))
            if terminated or truncated:
                self._writer.end(success=bool(terminated), why=str(info.get("verdict", "")) + (" (step limit)" if truncated else ""))
                self._writer = None
        return obs, reward, terminated, truncated, info

    def _close_writer(self) -> None:
        if self._writer is not None:
            self._writer.close()
            self._writer = None

    def close(self) -> None:
        self._close_writer()
        super().close()
