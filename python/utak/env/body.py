"""A PPA body on a Gymnasium environment: the controller acting through ``env.step``.

:class:`EnvBody` is a body in the sense of :mod:`utak.ppa.body` whose actions are
:meth:`~utak.env.core.TabletopEnv.step` calls and whose senses are read from the last
observation only (the retina's graylevels, whose fields' geometry is fixed:
:func:`utak._core.retinal_fields`; the tactile codes; the response and proprioception for the
answer). So :class:`utak.ppa.Controller` is an agent like any other, and its episodes are
judged, rewarded, recorded (:class:`~utak.env.wrappers.RecordEpisode`) and vectorised like
any other's.

When the environment ends the episode (``terminated`` or ``truncated``) the body raises
:class:`EpisodeEnded` from the action that ended it, which stops the controller's run.

>>> import gymnasium as gym
>>> import utak
>>> from utak.env import EnvBody, EpisodeEnded
>>> from utak.ppa import Controller
>>> env = gym.make("utak/GoCorner-v0")
>>> body = EnvBody(env, *env.reset(seed=3))
>>> try:
...     Controller(body.task).run(body, max_actions=60)
... except EpisodeEnded:
...     pass
>>> body.terminated, body.total_reward
(True, 1.0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from utak import _core
from utak.env.core import RESPONSES, TACTILE, VERBS, WHICH, task_text

_COMPASS = {w: k * math.pi / 4 for k, w in enumerate(("N", "NE", "E", "SE", "S", "SW", "W", "NW"))}


class EpisodeEnded(Exception):
    """The environment ended the episode on the body's last action (``terminated`` or
    ``truncated``: see the body's attributes)."""


@dataclass(frozen=True)
class Answer:
    """An action's answer as the observation gives it."""

    action: str
    intended: float
    achieved: float
    direction: float
    response: str


class _Seen:
    __slots__ = ("levels", "fields")

    def __init__(self, levels: npt.NDArray[np.uint8], fields: npt.NDArray[np.int64]) -> None:
        self.levels = levels
        self.fields = fields


class EnvBody:
    """Utak's body on an environment: actions are steps, senses the observation.

    Parameters
    ----------
    env
        A :class:`~utak.env.core.TabletopEnv` or a wrapper of one with its ``Dict`` actions
        and observations.
    obs, info
        What ``env.reset`` returned.

    Attributes
    ----------
    task : str
        The task sentence of the observation (or of the reset's ``info``).
    terminated, truncated : bool
        How the episode ended, once it has.
    total_reward : float
        The sum of the rewards so far.
    steps : int
        Actions taken.
    """

    def __init__(self, env: Any, obs: dict[str, Any], info: dict[str, Any] | None = None) -> None:
        self.env = env
        self.obs = obs
        self.info = info or {}
        self.task = task_text(obs["task"]) if "task" in obs else str(self.info.get("task", ""))
        self.terminated = self.truncated = False
        self.total_reward = 0.0
        self.steps = 0
        self._fields = _core.retinal_fields()

    def _act(self, verb: str, **amounts: Any) -> Answer:
        if self.terminated or self.truncated:
            raise EpisodeEnded("the episode has ended: reset the environment")
        obs, reward, terminated, truncated, info = self.env.step({"verb": VERBS.index(verb), **amounts})
        self.obs, self.info = obs, info
        self.steps += 1
        self.total_reward += float(reward)
        self.terminated, self.truncated = bool(terminated), bool(truncated)
        p = obs["proprioception"]
        answer = Answer(verb, float(p[0]), float(p[1]), float(p[2]), RESPONSES[int(obs["response"])])
        if self.terminated or self.truncated:
            raise EpisodeEnded("terminated" if self.terminated else "truncated")
        return answer

    def slide(self, distance: float, direction: Any) -> Answer:
        """Slide free Utak (``direction``: radians clockwise from north or a compass word)."""
        return self._act("slide", distance=float(distance), direction=_radians(direction))

    def pushto(self, distance: float, direction: Any) -> Answer:
        """Push Utak with what he holds."""
        return self._act("pushto", distance=float(distance), direction=_radians(direction))

    def hold(self, direction: Any = None) -> Answer:
        """Grasp; ``direction`` (radians or a compass word) picks the neighbour whose compass
        sector holds it, as :meth:`utak.Tabletop.hold` does."""
        if direction is None:
            return self._act("hold", which=0)
        k = round(_radians(direction) / (math.pi / 4)) % 8
        return self._act("hold", which=WHICH.index(list(_COMPASS)[k]))

    def letgo(self) -> Answer:
        """Release the held object."""
        return self._act("letgo")

    def turn(self, radians: float) -> Answer:
        """Turn Utak with what he holds (radians, clockwise)."""
        return self._act("turn", angle=float(radians))

    def turnd(self, degrees: float) -> Answer:
        """Turn by degrees (sent as radians)."""
        return self.turn(math.radians(degrees))

    def retina(self) -> _Seen:
        """The graylevels of the last observation and the fields' fixed geometry."""
        return _Seen(np.asarray(self.obs["retina"], dtype=np.uint8), self._fields)

    def tactile(self) -> list[str]:
        """The tactile answers of the last observation, N NE E SE S SW W NW."""
        return [TACTILE[int(c)] for c in self.obs["tactile"]]

    def __repr__(self) -> str:
        return f"EnvBody({self.task!r}, steps={self.steps})"


def _radians(direction: Any) -> float:
    if isinstance(direction, str):
        word = direction.upper()
        if word not in _COMPASS:
            raise ValueError(f"direction {direction!r}: expected a compass word (N NE E SE S SW W NW) or radians")
        return _COMPASS[word]
    return float(direction)
