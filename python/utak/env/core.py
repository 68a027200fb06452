"""The Gymnasium environment: Utak's senses in, his actions out, the task judge's verdict as
the reward (``docs/env.md``).

:class:`TabletopEnv` runs one TABLETOP world per episode with a task set in it. What the agent
observes is what the PPA controller gets (SPEC §7): the retina's 160 graylevels, the 8 tactile
answers, and the last action's answer (its response and proprioception), plus the task
sentence. It never sees the TABLE, Utak's position or the objects' names; the environment's
:attr:`~TabletopEnv.tabletop` is there for wrappers and for researchers who want the truth.

An action is a ``Dict``: the verb and its amounts. Success is :class:`utak.tasks.Judge` on the
true state after each action: ``terminated`` and a reward of 1. ``truncated`` comes after
``max_steps`` actions.

Examples
--------
>>> import math
>>> import gymnasium as gym
>>> import utak
>>> env = gym.make("utak/GoCorner-v0")
>>> obs, info = env.reset(seed=1)
>>> info["task"], obs["retina"].shape, obs["tactile"].tolist()
('Go to the north-west corner', (160,), [0, 0, 0, 0, 0, 0, 0, 0])
>>> from utak.env.core import task_text
>>> task_text(obs["task"])
'Go to the north-west corner'
>>> obs, reward, terminated, truncated, info = env.step({"verb": 0, "distance": 3.0, "direction": -math.pi / 4})
>>> info["response"], obs["proprioception"].round(4).tolist(), reward, terminated
('OK', [3.0, 3.0, -0.7854], 0.0, False)
>>> env.close()
"""

from __future__ import annotations

import importlib
import math
import string
from typing import Any, SupportsFloat

import gymnasium
import numpy as np
from gymnasium import spaces

from utak.tabletop import Tabletop
from utak.task_scenes import task_scene
from utak.tasks import FAMILIES, Judge, Task, Verdict, parse
from utak.world import World

#: The verbs of the action's ``verb`` (``turnd`` is ``turn`` in other units: left out).
VERBS = ("slide", "hold", "letgo", "pushto", "turn")
#: The observation's ``response``: 0 before any action, then the action's answer.
RESPONSES = ("", "OK", "HIT!", "NIL")
#: The action's ``which`` for ``hold``: 0 the first candidate (N NE ... NW), 1-8 a compass word.
WHICH = (None, "N", "NE", "E", "SE", "S", "SW", "W", "NW")
#: The observation's ``tactile`` codes: 0 an empty square, 1-26 the colour letters A-Z (B the verge).
TACTILE = "." + string.ascii_uppercase
#: The largest distance of one slide or push, in TABLE squares (larger ones are clipped).
MAX_DISTANCE = 64.0
#: The observation's ``task``: the sentence's ASCII codes, 0 after its end (at most this long).
TASK_LENGTH = 128
_NO_WINDOW = {"agg", "cairo", "pdf", "pgf", "ps", "svg", "template"}


def observation_space(observe_task: bool = True) -> spaces.Dict:
    """The observation space (see :class:`TabletopEnv`)."""
    d: dict[str, spaces.Space[Any]] = {
        "retina": spaces.Box(0, 7, (160,), np.uint8),
        "tactile": spaces.MultiDiscrete(np.full(8, len(TACTILE), dtype=np.int64)),
        "response": spaces.Discrete(len(RESPONSES)),
        "proprioception": spaces.Box(-MAX_DISTANCE, MAX_DISTANCE, (3,), np.float64),
    }
    if observe_task:
        d["task"] = spaces.Box(0, 127, (TASK_LENGTH,), np.uint8)
    return spaces.Dict(d)


def task_codes(text: str) -> np.ndarray:
    """The observation's ``task`` for a sentence (see :func:`task_text`)."""
    if len(text) > TASK_LENGTH or not all(32 <= ord(c) < 127 for c in text):
        raise ValueError(f"task {text[:40]!r}: the observation holds at most {TASK_LENGTH} printable ASCII characters")
    out = np.zeros(TASK_LENGTH, dtype=np.uint8)
    out[: len(text)] = np.frombuffer(text.encode("ascii"), dtype=np.uint8)
    return out


def task_text(codes: Any) -> str:
    """The sentence in an observation's ``task`` (the codes up to the first 0).

    >>> task_text(task_codes("Go to the next room"))
    'Go to the next room'
    """
    a = np.asarray(codes, dtype=np.uint8).reshape(-1)
    end = np.flatnonzero(a == 0)
    return a[: end[0] if end.size else a.size].tobytes().decode("ascii")


def action_space() -> spaces.Dict:
    """The action space (see :class:`TabletopEnv`)."""
    return spaces.Dict(
        {
            "verb": spaces.Discrete(len(VERBS)),
            "distance": spaces.Box(-MAX_DISTANCE, MAX_DISTANCE, (), np.float64),
            "direction": spaces.Box(-math.pi, math.pi, (), np.float64),
            "angle": spaces.Box(-math.pi, math.pi, (), np.float64),
            "which": spaces.Discrete(len(WHICH)),
        }
    )


def command(action: Any) -> tuple[Any, ...]:
    """The call an action makes on the tabletop: ``(verb, *arguments)`` as
    :class:`utak.Tabletop` takes them and ``utak-episode/1`` records them.

    ``distance`` is clipped to +-:data:`MAX_DISTANCE` and ``angle`` to +-pi; a ``direction``
    outside [-pi, pi] is taken modulo 2 pi (in range it passes unchanged, bit for bit). Keys a
    verb does not use may be left out.

    >>> command({"verb": 0, "distance": 2.5, "direction": 0.5})
    ('slide', 2.5, 0.5)
    >>> command({"verb": 1, "which": 3}), command({"verb": 4, "angle": 7.0})
    (('hold', 'E'), ('turn', 3.141592653589793))
    """
    try:
        k = _integer(action["verb"], "verb")
    except (KeyError, TypeError):
        raise ValueError(f"action {action!r}: expected a dict with a 'verb' (0-{len(VERBS) - 1}: {', '.join(VERBS)})") from None
    if not 0 <= k < len(VERBS):
        raise ValueError(f"action verb {k}: expected 0-{len(VERBS) - 1} ({', '.join(VERBS)})")
    verb = VERBS[k]
    if verb in ("slide", "pushto"):
        d = min(max(_number(action.get("distance", 0.0), "distance"), -MAX_DISTANCE), MAX_DISTANCE)
        a = _number(action.get("direction", 0.0), "direction")
        if not -math.pi <= a <= math.pi and math.isfinite(a):
            a = math.remainder(a, 2 * math.pi)
        return (verb, d, a)
    if verb == "turn":
        return (verb, min(max(_number(action.get("angle", 0.0), "angle"), -math.pi), math.pi))
    if verb == "hold":
        w = _integer(action.get("which", 0), "which")
        if not 0 <= w < len(WHICH):
            raise ValueError(f"action which {w}: expected 0 (any) or 1-8 (N NE E SE S SW W NW)")
        return (verb, WHICH[w])
    return (verb,)


def _number(x: Any, what: str) -> float:
    a = np.asarray(x, dtype=np.float64).reshape(-1)
    if a.size != 1:
        raise ValueError(f"action {what} {x!r}: expected one number")
    return float(a[0])


def _integer(x: Any, what: str) -> int:
    a = np.asarray(x).reshape(-1)
    if a.size != 1 or not np.issubdtype(a.dtype, np.integer):
        raise ValueError(f"action {what} {x!r}: expected one integer")
    return int(a[0])


class TabletopEnv(gymnasium.Env[dict[str, Any], dict[str, Any]]):
    """Utak on TABLETOP, a task to do, as a Gymnasium environment.

    Parameters
    ----------
    family : str, optional
        A task family of :data:`utak.tasks.FAMILIES`: each episode is
        :func:`utak.task_scenes.task_scene` of it with a seed drawn from the environment's
        random generator. None (``utak/Tabletop-v0``): a family drawn at random too.
    world, task : optional
        A fixed world (a :class:`utak.World`, a dict, a path or a predefined number) and task
        sentence for every episode instead (``reset``'s options override them). A task alone:
        worlds of its family are drawn, the task set in them; a world alone: its own task.
    max_steps : int
        Actions in an episode before ``truncated``.
    mode, noise
        The tabletop's contact mode and motion noise (:class:`utak.Tabletop`); the noise's
        seed is drawn from the environment's generator at each reset.
    render_mode : {"rgb_array", "human", "ansi"}, optional
        ``rgb_array``: :meth:`render` returns :func:`utak.render.render` of the state as an
        (H, W, 3) uint8 array (the TABLE, the retina and a key; H and W vary with the world's
        size). ``human``: the same picture in a matplotlib window, redrawn after every reset and
        action at ``metadata["render_fps"]``; without matplotlib, or where it has no window to
        draw in (its backend is non-interactive, as on a machine without a display), the
        constructor raises ``gymnasium.error.DependencyNotInstalled`` saying so (so on such a
        machine ``check_env`` needs ``skip_render_check=True``, as for Gymnasium's own pygame
        environments). ``ansi``: the TABLE as text (:meth:`utak.Tabletop.render_ascii`).
    render_scale : int
        Pixels per TABLE square in the pictures.
    step_penalty, nil_penalty : float
        Optional shaping: subtracted from the reward on every action, and on every action
        answered NIL (refused: a grasp with nothing to grasp, a push while holding nothing).
    observe_task : bool
        Put the task sentence in the observation (key ``task``; the reset's ``info`` has it
        as text in any case).

    Notes
    -----
    Observation (a ``Dict``):

    - ``retina``: uint8 (160,), graylevels 0-7 of the retinal fields in the order of
      :func:`utak._core.retinal_fields` (SPEC §3);
    - ``tactile``: int64 (8,), the squares N NE E SE S SW W NW: 0 empty, 1-26 a colour letter
      A-Z (2 is B, the verge) (:data:`TACTILE`);
    - ``response``: 0 at the start, 1 OK, 2 HIT!, 3 NIL (:data:`RESPONSES`);
    - ``proprioception``: float64 (3,), the answer's intended and achieved amounts (squares or
      radians) and its direction (radians clockwise from north; for a turn, Utak's heading
      after it; for a grasp, the bearing of the square grasped); zeros at the start;
    - ``task``: uint8 (:data:`TASK_LENGTH`,), the task sentence's ASCII codes, 0 after its
      end (:func:`task_text` reads it; unless ``observe_task=False``). Codes rather than a
      ``Text`` space: they batch, flatten and travel through ``AsyncVectorEnv``'s shared
      memory like the rest (Gymnasium 1.x reads a ``Text`` observation from shared memory
      only once, so every later one would be stale).

    Action (a ``Dict``; :func:`command` turns it into the tabletop call):

    - ``verb``: 0 slide, 1 hold, 2 letgo, 3 pushto, 4 turn (:data:`VERBS`);
    - ``distance``: squares, for slide and pushto, within +-:data:`MAX_DISTANCE`;
    - ``direction``: radians clockwise from north (the retina's up), for slide and pushto;
    - ``angle``: radians, positive clockwise, for turn, within +-pi;
    - ``which``: for hold, 0 the first candidate in the order N NE ... NW, 1-8 that compass
      neighbour (N NE E SE S SW W NW).

    Reward: 1 on the action after which the judge finds the task done (``terminated``), else
    0, less the optional penalties. ``info``: ``response`` (text), ``success`` and
    ``verdict`` (the judge's reason), ``steps``; at reset also ``task`` (the sentence),
    ``family`` and ``scene_seed`` (None for a world given).

    References
    ----------
    Rowat (1979), III.2.2 (UTAK's senses and motor outputs), IV.2 (tasks).
    """

    metadata: dict[str, Any] = {"render_modes": ["human", "rgb_array", "ansi"], "render_fps": 4}

    def __init__(
        self,
        family: str | None = None,
        world: Any = None,
        task: str | None = None,
        *,
        max_steps: int = 500,
        mode: str = "digital",
        noise: tuple[float, float] | None = None,
        render_mode: str | None = None,
        render_scale: int = 6,
        step_penalty: float = 0.0,
        nil_penalty: float = 0.0,
        observe_task: bool = True,
    ) -> None:
        if family is not None and family not in FAMILIES:
            raise ValueError(f"family {family!r}: expected one of {', '.join(FAMILIES)}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode {render_mode!r}: expected one of {self.metadata['render_modes']} or None")
        if isinstance(max_steps, bool) or not isinstance(max_steps, int) or max_steps < 1:
            raise ValueError(f"max_steps {max_steps!r}: expected a positive integer")
        self.family = family
        self.observe_task = observe_task
        self._world = None if world is None else World.coerce(world)
        self._task = task
        if task is not None:
            self._check_task(task)
        self.max_steps = max_steps
        self.mode = mode
        self.noise = noise
        self.render_mode = render_mode
        self.render_scale = render_scale
        self.step_penalty = float(step_penalty)
        self.nil_penalty = float(nil_penalty)
        self.observation_space = observation_space(observe_task)
        self.action_space = action_space()
        self._window: Any = _window() if render_mode == "human" else None
        self._t: Tabletop | None = None
        self.task: Task | None = None
        self._codes: np.ndarray | None = None
        self.judge: Judge | None = None
        self.verdict: Verdict | None = None
        self.path: list[tuple[float, float]] = []
        self.steps = 0
        self.scene_seed: int | None = None
        self.episode_family: str | None = None
        #: The last action's call on the tabletop and its answer (None after reset).
        self.last_action: tuple[Any, ...] | None = None
        self.last_result: Any = None

    # -- the episode ----------------------------------------------------------------------
    @property
    def tabletop(self) -> Tabletop:
        """The episode's tabletop (the truth; the agent's observation is only its senses)."""
        if self._t is None:
            raise gymnasium.error.ResetNeeded("call reset() first")
        return self._t

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[dict[str, Any], dict[str, Any]]:
        """Start an episode: a world and a task (see the class docs).

        ``options``: ``world`` (a :class:`utak.World`, dict, path or predefined number) and
        ``task`` (a sentence), for this episode only.
        """
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - {"world", "task"}
        if unknown:
            raise ValueError(f"reset options {sorted(unknown)}: expected 'world' and/or 'task'")
        world = options.get("world", self._world)
        text = options.get("task")
        if text is None and "world" not in options:
            text = self._task
        self.scene_seed = None
        if world is None:
            if text is not None:
                family = parse(text).family
            elif self.family is not None:
                family = self.family
            else:
                family = list(FAMILIES)[int(self.np_random.integers(len(FAMILIES)))]
            self.scene_seed = int(self.np_random.integers(2**31))
            w, sentence = task_scene(family, self.scene_seed)
            text = sentence if text is None else text
        else:
            w = World.coerce(world)
            if text is None:
                text = w.task if w.task is not None else self._task
            if text is None:
                raise ValueError(f"world {w.name!r} has no task: give options['task'] (or the environment's task=)")
        self._check_task(text)
        self.task = parse(text)
        self._codes = task_codes(text) if self.observe_task else None
        self.episode_family = self.task.family
        noise_seed = int(self.np_random.integers(2**31))
        self._t = Tabletop(w, mode=self.mode, noise=self.noise, seed=noise_seed)
        self.judge = Judge(self.task, self._t)
        self.path = [self._t.position]
        self.steps = 0
        self.last_action = self.last_result = None
        self.verdict = self.judge(self._t, self.path)
        info = {"task": self.task.text, "family": self.episode_family, "scene_seed": self.scene_seed, **self._info()}
        if self.render_mode == "human":
            self.render()
        return self._observation(), info

    def step(self, action: dict[str, Any]) -> tuple[dict[str, Any], SupportsFloat, bool, bool, dict[str, Any]]:
        """Take one action (see the class docs)."""
        t, judge = self.tabletop, self.judge
        assert judge is not None
        call = command(action)
        r = getattr(t, call[0])(*call[1:])
        self.last_action, self.last_result = call, r
        self.steps += 1
        if call[0] in ("slide", "pushto"):
            self.path.append(t.position)
        self.verdict = judge(t, self.path)
        terminated = bool(self.verdict.ok)
        truncated = not terminated and self.steps >= self.max_steps
        reward = (1.0 if terminated else 0.0) - self.step_penalty - (self.nil_penalty if r.response == "NIL" else 0.0)
        if self.render_mode == "human":
            self.render()
        return self._observation(), reward, terminated, truncated, self._info()

    def _check_task(self, text: Any) -> None:
        if not isinstance(text, str):
            raise ValueError(f"task {text!r}: expected a sentence")
        parse(text)
        if self.observe_task:
            task_codes(text)

    def _observation(self) -> dict[str, Any]:
        t, r = self.tabletop, self.last_result
        try:
            touch = [TACTILE.index(c) for c in t.tactile()]
        except ValueError:
            raise ValueError(f"tactile impression {t.tactile()}: a colour the observation space has no code for") from None
        obs: dict[str, Any] = {
            "retina": np.array(t.retina().levels, dtype=np.uint8),
            "tactile": np.array(touch, dtype=np.int64),
            "response": 0 if r is None else RESPONSES.index(r.response),
            "proprioception": np.array([0.0, 0.0, 0.0] if r is None else [r.intended, r.achieved, r.direction], dtype=np.float64),
        }
        if self._codes is not None:
            obs["task"] = self._codes.copy()
        return obs

    def _info(self) -> dict[str, Any]:
        v = self.verdict
        assert v is not None
        return {
            "response": "" if self.last_result is None else self.last_result.response,
            "success": bool(v.ok),
            "verdict": v.why,
            "steps": self.steps,
        }

    # -- pictures -------------------------------------------------------------------------
    def render(self) -> Any:
        """The picture of the state (``rgb_array``), the TABLE as text (``ansi``), or draw the
        picture in the window (``human``)."""
        if self.render_mode is None:
            gymnasium.logger.warn("render() without a render_mode: make the environment with render_mode='rgb_array' or 'human'")
            return None
        t = self.tabletop
        if self.render_mode == "ansi":
            return t.render_ascii()
        from utak.render import render

        what = "" if self.last_action is None else f" after {self.last_action[0]} ({self.last_result.response})"
        caption = f"{self.task.text if self.task else ''}: step {self.steps}{what}"
        image = np.array(render(t, scale=self.render_scale, caption=caption).convert("RGB"), dtype=np.uint8)
        if self.render_mode == "human":
            self._window.show(image, 1.0 / self.metadata["render_fps"])
            return None
        return image

    def close(self) -> None:
        if self._window is not None:
            self._window.close()
        super().close()


class _Window:
    """A matplotlib window that shows one picture at a time."""

    def __init__(self, plt: Any) -> None:
        self.plt = plt
        self.fig: Any = None
        self.im: Any = None

    def show(self, image: np.ndarray, pause: float) -> None:
        plt = self.plt
        if self.fig is None or not plt.fignum_exists(self.fig.number):
            plt.ion()
            self.fig, ax = plt.subplots()
            ax.set_axis_off()
            self.im = ax.imshow(image)
            plt.show(block=False)
        elif self.im.get_array().shape != image.shape:
            self.im.axes.clear()
            self.im.axes.set_axis_off()
            self.im = self.im.axes.imshow(image)
        else:
            self.im.set_data(image)
        plt.pause(pause)

    def close(self) -> None:
        if self.fig is not None:
            self.plt.close(self.fig)
            self.fig = None


def _pyplot() -> Any:
    return importlib.import_module("matplotlib.pyplot")


def _window() -> _Window:
    try:
        plt = _pyplot()
    except ImportError:
        raise gymnasium.error.DependencyNotInstalled(
            "render_mode='human' draws in a matplotlib window and matplotlib is not installed: pip install matplotlib, or use render_mode='rgb_array'"
        ) from None
    backend = str(plt.get_backend()).lower()
    if backend in _NO_WINDOW:
        raise gymnasium.error.DependencyNotInstalled(
            f"render_mode='human' needs a window, but matplotlib's backend is {backend!r} (no display?): "
            "set MPLBACKEND to an interactive backend where there is a display, or use render_mode='rgb_array'"
        )
    return _Window(plt)
