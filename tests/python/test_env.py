"""The Gymnasium environment (utak.env): check_env on every id, agents, vectors, recording."""

from __future__ import annotations

import math
import subprocess
import sys
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")

import utak  # noqa: E402
from gymnasium.utils.env_checker import check_env  # noqa: E402
from gymnasium.utils.passive_env_checker import env_render_passive_checker  # noqa: E402
from utak.env import CompassActions, EnvBody, EpisodeEnded, RecordEpisode, TabletopEnv, env_ids  # noqa: E402
from utak.env.core import MAX_DISTANCE, command, task_text  # noqa: E402
from utak.episode import read, replay  # noqa: E402
from utak.ppa import Controller  # noqa: E402
from utak.tasks import FAMILIES  # noqa: E402

IDS = list(env_ids())


def test_ids_are_registered_one_per_family() -> None:
    assert len(IDS) == len(FAMILIES) + 1 and "utak/Tabletop-v0" in IDS and "utak/PushLNextRoom-v0" in IDS
    for name, family in env_ids().items():
        spec = gym.spec(name)
        assert spec.entry_point == "utak.env.core:TabletopEnv" and spec.kwargs == {"family": family}


@pytest.mark.parametrize("name", IDS)
def test_check_env_is_clean(name: str) -> None:
    # render modes checked below: "human" needs a display (check_env makes every declared mode).
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        env = gym.make(name)
        check_env(env.unwrapped, skip_render_check=True)
        env.close()
        for mode in ("rgb_array", "ansi"):
            e = gym.make(name, render_mode=mode)
            e.reset(seed=0)
            env_render_passive_checker(e.unwrapped)
            e.close()


class _FakePyplot:
    """Enough of matplotlib.pyplot for the human mode's window, recording what it is asked."""

    def __init__(self, backend: str) -> None:
        self.backend, self.calls, self.images = backend, [], []
        self.open = False

    def get_backend(self) -> str:
        return self.backend

    def subplots(self) -> tuple[Any, Any]:
        fake = self

        class Image:
            def __init__(self, a: Any) -> None:
                self.a, self.axes = a, ax

            def get_array(self) -> Any:
                return self.a

            def set_data(self, a: Any) -> None:
                self.a = a
                fake.images.append(a.shape)

        class Axes:
            def set_axis_off(self) -> None: ...
            def clear(self) -> None: ...

            def imshow(self, a: Any) -> Image:
                fake.images.append(a.shape)
                return Image(a)

        class Figure:
            number = 1

        ax = Axes()
        self.open = True
        return Figure(), ax

    def fignum_exists(self, n: int) -> bool:
        return self.open

    def close(self, fig: Any) -> None:
        self.open = False
        self.calls.append("close")

    def __getattr__(self, name: str) -> Any:
        return lambda *a, **k: self.calls.append(name)


def test_render_pictures_and_human_mode(monkeypatch: pytest.MonkeyPatch) -> None:
    env = gym.make("utak/GoCorner-v0", render_mode="rgb_array")
    env.reset(seed=2)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert env.metadata["render_fps"] > 0
    ansi = gym.make("utak/GoCorner-v0", render_mode="ansi")
    ansi.reset(seed=2)
    assert ansi.render() == ansi.unwrapped.tabletop.render_ascii()
    # "human" with a window (a stand-in pyplot), without a display, without matplotlib.
    import utak.env.core as core

    fake = _FakePyplot("qtagg")
    monkeypatch.setattr(core, "_pyplot", lambda: fake)
    human = gym.make("utak/GoCorner-v0", render_mode="human")
    human.reset(seed=2)
    human.step({"verb": 0, "distance": 1.0, "direction": 0.0})
    assert human.render() is None and fake.images == [frame.shape] * 3 and fake.calls.count("pause") == 3
    human.close()
    assert "close" in fake.calls
    fake.backend = "agg"
    with pytest.raises(gym.error.DependencyNotInstalled, match="no display"):
        gym.make("utak/GoCorner-v0", render_mode="human")

    def missing() -> Any:
        raise ModuleNotFoundError("matplotlib")

    monkeypatch.setattr(core, "_pyplot", missing)
    with pytest.raises(gym.error.DependencyNotInstalled, match="matplotlib is not installed"):
        gym.make("utak/GoCorner-v0", render_mode="human")


def test_registration_does_not_import_gymnasium() -> None:
    # Without gymnasium (blocked), with it imported after utak, and before utak.
    after = (
        "import sys\n"
        "class Block:\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        "        if name.split('.')[0] == 'gymnasium': raise ModuleNotFoundError(name, name=name)\n"
        "b = Block(); sys.meta_path.insert(0, b)\n"
        "import utak\n"
        "assert 'gymnasium' not in sys.modules and 'utak.env.core' not in sys.modules\n"
        "try:\n    import gymnasium\nexcept ModuleNotFoundError: pass\nelse: raise AssertionError\n"
        "sys.meta_path.remove(b)\n"
        "import gymnasium\n"
        "assert 'utak/PushLNextRoom-v0' in gymnasium.registry\n"
        "assert not any(type(f).__name__ == '_WhenImported' for f in sys.meta_path)\n"
        "gymnasium.make('utak/GoCorner-v0').reset(seed=0)\n"
    )
    before = "import gymnasium, utak\nassert 'utak/Tabletop-v0' in gymnasium.registry\nutak.env.register()\n"
    for code in (after, before):
        r = subprocess.run([sys.executable, "-W", "error", "-c", code], capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr


def test_random_agent_episode_is_truncated_at_the_step_limit() -> None:
    env = gym.make("utak/PushCorner-v0", max_steps=40)
    obs, info = env.reset(seed=11)
    assert info["family"] == "push-corner" and obs in env.observation_space
    env.action_space.seed(11)
    seen = set()
    for k in range(1, 41):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert obs in env.observation_space and info["steps"] == k
        seen.add(info["response"])
        if terminated:
            assert reward == 1.0
            break
        assert reward == 0.0 and truncated == (k == 40)
    assert truncated or terminated
    assert seen <= {"OK", "HIT!", "NIL"} and "NIL" in seen


def test_the_controller_solves_go_corner_through_the_env() -> None:
    # The PPA controller as an agent: its actions are env.step calls, its senses the
    # observation; success is the environment's terminated flag.
    env = gym.make("utak/GoCorner-v0")
    body = EnvBody(env, *env.reset(seed=3))
    with pytest.raises(EpisodeEnded):
        Controller(body.task).run(body, max_actions=80)
    assert body.terminated and not body.truncated and body.total_reward == 1.0
    assert body.info["success"] and body.steps < 80


def test_the_controller_pushes_through_the_env() -> None:
    env = gym.make("utak/PushCorner-v0", step_penalty=0.001)
    body = EnvBody(env, *env.reset(seed=1))
    with pytest.raises(EpisodeEnded):
        Controller(body.task).run(body, max_actions=150)
    assert body.terminated, body.info["verdict"]
    assert body.total_reward == pytest.approx(1.0 - 0.001 * body.steps)


def _rollout(env: Any, seed: int, steps: int) -> list[Any]:
    out: list[Any] = [env.reset(seed=seed)[0]]
    env.action_space.seed(seed)
    for _ in range(steps):
        obs, reward, terminated, truncated, _ = env.step(env.action_space.sample())
        out.append((obs, reward, terminated, truncated))
        if terminated or truncated:
            break
    return out


def _same(a: Any, b: Any) -> bool:
    from gymnasium.utils.env_checker import data_equivalence

    return bool(data_equivalence(a, b, exact=True))


def test_deterministic_under_a_seed() -> None:
    a, b = gym.make("utak/Tabletop-v0", noise=(0.05, 0.02)), gym.make("utak/Tabletop-v0", noise=(0.05, 0.02))
    ra = _rollout(a, 7, 25)
    assert _same(ra, _rollout(b, 7, 25))
    assert _same(ra, _rollout(a, 7, 25))  # reset(seed) again on the same instance
    assert not _same(ra[0], _rollout(a, 8, 0)[0])
    # Without a seed, the next episodes follow from the first seed.
    a.reset(seed=5)
    b.reset(seed=5)
    assert _same(a.reset()[0], b.reset()[0])


def test_vector_envs_sync_and_async_agree() -> None:
    fns = [lambda: gym.make("utak/GoCorner-v0", max_steps=5) for _ in range(2)]
    sync = gym.vector.SyncVectorEnv(fns)
    asyn = gym.vector.AsyncVectorEnv(fns)
    try:
        so, _ = sync.reset(seed=[1, 2])
        ao, _ = asyn.reset(seed=[1, 2])
        assert so["retina"].shape == (2, 160) and so["tactile"].shape == (2, 8)
        assert _same(so, ao) and [task_text(c) for c in ao["task"]] == [i["task"] for i in (gym.make("utak/GoCorner-v0").reset(seed=s)[1] for s in (1, 2))]
        sync.action_space.seed(0)
        for _ in range(6):  # past the step limit: the sub-environments reset themselves
            act = sync.action_space.sample()
            s = sync.step(act)
            a = asyn.step(act)
            assert _same(s[:4], a[:4])
    finally:
        sync.close()
        asyn.close()


def test_compass_actions() -> None:
    env = CompassActions(gym.make("utak/GoCorner-v0"), steps=(1.0,), turns=(90.0,))
    assert env.action_space.n == 8 + 8 + 2 + 2
    assert env.commands[2] == ("slide", 1.0, "E") and env.commands[8] == ("pushto", 1.0, "N")
    env.reset(seed=4)
    u = env.unwrapped
    for k, verb in ((2, "slide"), (16, "hold"), (17, "letgo"), (18, "turn"), (8, "pushto")):
        obs, *_ = env.step(k)
        assert u.last_action[0] == verb
    assert env.action(6) == {"verb": 0, "distance": 1.0, "direction": -math.pi / 2}
    assert env.action(18) == {"verb": 4, "angle": math.pi / 2}
    with pytest.raises(ValueError):
        env.action(20)


def test_command_clips_and_wraps() -> None:
    assert command({"verb": 0, "distance": 100.0, "direction": 1.0}) == ("slide", MAX_DISTANCE, 1.0)
    assert command({"verb": 3, "distance": np.array(2.0), "direction": np.float64(3 * math.pi / 2)})[2] == pytest.approx(-math.pi / 2)
    assert command({"verb": 2}) == ("letgo",) and command({"verb": 1}) == ("hold", None)
    for bad in ({"verb": 5}, {"distance": 1.0}, {"verb": 1.5}, {"verb": 1, "which": 9}):
        with pytest.raises(ValueError):
            command(bad)


def test_reset_options_world_and_task() -> None:
    env = TabletopEnv()
    with pytest.raises(gym.error.ResetNeeded):
        env.step({"verb": 2})
    obs, info = env.reset(options={"world": 7, "task": "Push the L-shaped object into the next room"})
    assert task_text(obs["task"]) == info["task"] == "Push the L-shaped object into the next room" and info["scene_seed"] is None
    obs, info = env.reset(seed=3, options={"task": "Go to the north wall"})
    assert info["family"] == "go-corner" and task_text(obs["task"]) == "Go to the north wall" and info["scene_seed"] is not None
    plain = utak.World.predefined(0).to_dict()
    del plain["task"]
    with pytest.raises(ValueError, match="has no task"):
        env.reset(options={"world": plain})
    obs, info = env.reset(options={"world": 0})  # the world's own task
    assert info["task"] == "Go to the northeast corner"
    with pytest.raises(ValueError, match="expected 'world'"):
        env.reset(options={"seed": 1})
    with pytest.raises(ValueError, match="unknown word"):
        TabletopEnv(task="Go to the kitchen")
    with pytest.raises(ValueError, match="family"):
        TabletopEnv(family="fly")
    fixed = TabletopEnv(world=7, task="Push the L-shaped object into the next room", observe_task=False)
    obs, _ = fixed.reset(seed=0)
    assert "task" not in obs and obs in fixed.observation_space


def test_record_episode_replays_bit_for_bit(tmp_path: Path) -> None:
    env = RecordEpisode(CompassActions(gym.make("utak/PushDoor-v0", max_steps=15, noise=(0.05, 0.02))), tmp_path / "eps", meta={"agent": "random"})
    env.action_space.seed(0)
    for seed in (0, 1):
        env.reset(seed=seed)
        done = False
        while not done:
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            done = terminated or truncated
    env.close()
    # The controller's episode too, through the env and recorded.
    rec = RecordEpisode(gym.make("utak/GoCorner-v0"), tmp_path / "eps", prefix="ppa")
    body = EnvBody(rec, *rec.reset(seed=3))
    with pytest.raises(EpisodeEnded):
        Controller(body.task).run(body, max_actions=80)
    rec.close()
    paths = sorted((tmp_path / "eps").glob("*.jsonl"))
    assert [p.name for p in paths] == ["episode-00000.jsonl", "episode-00001.jsonl", "ppa-00000.jsonl"]
    assert paths == env.paths + rec.paths
    for p in paths:
        ep = read(p)
        assert ep.kind == "env" and ep.end is not None and "reward" in ep.steps[-1]
        result = replay(p)
        assert result.ok, str(result)
    first = read(paths[0])
    assert first.meta["agent"] == "random" and first.meta["env"] == "utak/PushDoor-v0" and first.options["noise"] == [0.05, 0.02]
    assert first.end is not None and first.end["success"] is False and len(first.steps) == 15
    ppa = read(paths[2])
    assert ppa.end is not None and ppa.end["success"] is True and ppa.steps[-1]["reward"] == 1.0


def test_docs_env_md_examples_run() -> None:
    import doctest

    path = Path(__file__).resolve().parents[2] / "docs" / "env.md"
    failures, tried = doctest.testfile(str(path), module_relative=False, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert tried > 30 and failures == 0
