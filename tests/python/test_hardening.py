"""Regressions of the hardening issue: named errors for hostile input, the memory limit,
transcript headers read one way, and what the package advertises existing."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import utak
from utak import World, WorldError
from utak.cli import COMMANDS, main
from utak.repl import CommandError, ReplayError, Session, check_replay, divergence, parse, replay, transcript


def world2() -> dict:  # type: ignore[type-arg]
    return json.loads(json.dumps(World.predefined(2).to_dict()))


# -- 3. named errors instead of tracebacks ------------------------------------------------
@pytest.mark.parametrize(
    "edit, field",
    [
        (lambda d: d.update(size=[2**64, 40]), "size"),
        (lambda d: d.update(size=[16385, 40]), "size"),
        (lambda d: d["utak"].update(heading=int("9" * 401)), "utak.heading"),
        (lambda d: d["utak"].update(position=[int("9" * 401), 3]), "utak.position"),
        (lambda d: d["objects"][0].update(polygon=[[1e400, 0], [1, 0], [1, 1]]), "polygon"),
        (lambda d: d["utak"].update(foo=1), "utak.foo"),
        (lambda d: d.update(name="a\nb"), "name"),
        (lambda d: d.update(task="go to the NE corner\n(SLIDE 3 N)"), "task"),
        (lambda d: d.update(description="tab\there"), "description"),
        (lambda d: d["objects"][0].update(name="sq\r"), "name"),
    ],
)
def test_hostile_fields_are_world_errors(edit, field: str) -> None:  # type: ignore[no-untyped-def]
    d = world2()
    edit(d)
    with pytest.raises(WorldError) as e:
        World.from_dict(d)
    assert e.value.field == field
    assert len(str(e.value)) < 300  # a 401-digit number is cut short in the message


def test_deep_json_and_bad_bytes_are_world_errors(tmp_path: Path) -> None:
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(WorldError, match="nested too deeply"):
        World.load(deep)
    binary = tmp_path / "bin.json"
    binary.write_bytes(b"\xff\xfe{}")
    with pytest.raises(WorldError, match="not UTF-8"):
        World.load(binary)


def test_cli_gives_one_line_and_status_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    d = world2()
    d["size"] = [2**64, 40]
    (tmp_path / "w.json").write_text(json.dumps(d))
    np.save(tmp_path / "f.npy", np.zeros((5, 5)))
    (tmp_path / "deep.json").write_text("[" * 100_000 + "]" * 100_000)
    for argv, fault in (
        (["render", str(tmp_path / "w.json"), "-o", str(tmp_path / "x.png")], "world field size"),
        (["render", str(tmp_path / "deep.json"), "-o", str(tmp_path / "x.png")], "nested too deeply"),
        (["skeleton", str(tmp_path / "f.npy")], "got dtype float64"),
    ):
        assert main(argv) == 2
        err = capsys.readouterr().err.strip()
        assert err.count("\n") == 0 and fault in err, err


def test_negative_coordinates_are_values_not_options(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["path", "0", "--from", "-10,-10", "--to", "30,30"]) == 2
    assert "start (-10, -10) is outside the window" in capsys.readouterr().err


@pytest.mark.parametrize("argv", [["render", "2", "-o", "x.png", "--scale", "0"], ["path", "2", "--from", "2,2", "--to", "5,5", "--scale", "-3"]])
def test_bad_scales_are_refused_by_the_parser(argv: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as e:
        main(argv)
    assert e.value.code == 2
    assert "--scale" in capsys.readouterr().err


def test_tabletop_arguments_are_not_world_fields() -> None:
    with pytest.raises(ValueError, match="^Tabletop argument epsilon: -1"):
        utak.Tabletop(2, epsilon=-1)


def test_two_commands_on_a_line_are_named_as_such() -> None:
    with pytest.raises(CommandError, match="one command per line"):
        parse("(SLIDE 1 N) (SLIDE 1 E)")
    with pytest.raises(CommandError, match="unbalanced or nested"):
        parse("(SLIDE (1) N)")


# -- 1. the memory limit ------------------------------------------------------------------
def big_world(w: int, h: int) -> dict:  # type: ignore[type-arg]
    d = world2()
    d["size"] = [w, h]
    d["verge"] = [[0.5, 0.5], [w - 0.5, 0.5], [w - 0.5, h - 0.5], [0.5, h - 0.5]]
    return d


def test_over_the_limit_is_refused_before_allocating() -> None:
    old = utak.limits.set_max_memory("64M")
    try:
        world = World.from_dict(big_world(2048, 2048))  # 4M squares: 32 MiB, allowed
        with pytest.raises(utak.MemoryLimitError, match="screen of 4096 x 4096 cells .* above the memory limit of 64.0 MiB"):
            utak.shape.Screen.from_world(world, resolution=2)
        with pytest.raises(utak.MemoryLimitError, match="skeleton of a 1024 x 1024 image"):
            utak.skeleton(np.ones((1024, 1024), bool))
        with pytest.raises(WorldError, match="world field size: a TABLE of 4096 x 4096 squares needs about 128.0 MiB"):
            World.from_dict(big_world(4096, 4096))
    finally:
        utak.limits.set_max_memory(old)
    assert isinstance(utak.MemoryLimitError("x"), MemoryError)


def test_limit_sizes_parse_and_refuse_nonsense() -> None:
    assert utak.limits.parse_size("8G") == 8 << 30
    assert utak.limits.parse_size("512MiB") == 512 << 20
    for bad in ("lots", "-1G", "10", "1e3G"):
        with pytest.raises(ValueError, match="memory size"):
            utak.limits.parse_size(bad)


def test_environment_sets_the_limit_and_a_bad_one_is_named() -> None:
    code = "import utak; print(utak.limits.max_memory())"
    env = {"PATH": "/usr/bin:/bin", "UTAK_MAX_MEMORY": "3G"}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert int(out.stdout) == 3 << 30
    env["UTAK_MAX_MEMORY"] = "plenty"
    bad = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert bad.returncode != 0 and "UTAK_MAX_MEMORY='plenty'" in bad.stderr


@pytest.mark.skipif(sys.platform != "linux", reason="ulimit -v is how the abort was seen")
def test_a_huge_world_under_ulimit_is_an_error_not_an_abort(tmp_path: Path) -> None:
    # The case: utak path on a valid 16384 x 4096 world with 4 GB of address space
    # died with SIGABRT inside the allocator.
    path = tmp_path / "big.json"
    path.write_text(json.dumps(big_world(16384, 4096)))
    script = (
        "import resource, sys; resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30));"
        "from utak.cli import main; sys.exit(main(sys.argv[1:]))"
    )
    r = subprocess.run(
        [sys.executable, "-c", script, "path", str(path), "--from", "2,2", "--to", "100,100"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2, r.stderr
    assert "above the memory limit" in r.stderr and r.stderr.count("\n") == 1


# -- 2. one header, read the same way everywhere ------------------------------------------
def test_repl_script_replays_with_the_headers_mode_and_epsilon(tmp_path: Path) -> None:
    cmds = ["(SLIDE 5 NE)", "(HOLD)", "(SLIDE 3 E)", "(SLIDE 10 N)", "(TURND 30)", "(PUSHTO 9 E)"]
    text = transcript(2, cmds, mode="exact", epsilon=0.05)
    assert text != transcript(2, cmds)  # the options matter on this session
    (tmp_path / "t.txt").write_text(text)
    out = tmp_path / "again.txt"
    assert main(["repl", "--script", str(tmp_path / "t.txt"), "--transcript", str(out)]) == 0
    assert out.read_text() == text
    assert replay(text) == text
    s = Session.from_transcript(text)
    assert (s.mode, s.epsilon) == ("exact", 0.05)


def test_a_diverging_replay_names_its_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    text = transcript(7, ["(HOLD)", "(PUSHTO 2.0 N)"])
    lines = text.splitlines()
    k = next(n for n, line in enumerate(lines) if line.startswith("> OK (2.0"))
    lines[k] = "> OK (3.0 0.0)"
    edited = "\n".join(lines) + "\n"
    assert divergence(edited, replay(edited)) == (k + 1, "> OK (3.0 0.0)", "> OK (2.0 0.0)")
    with pytest.raises(ReplayError) as e:
        check_replay(edited)
    assert e.value.line == k + 1
    (tmp_path / "t.txt").write_text(edited)
    assert main(["repl", "--script", str(tmp_path / "t.txt")]) == 1
    assert f"at line {k + 1}" in capsys.readouterr().err


def test_bad_header_values_are_named_with_their_line() -> None:
    text = transcript(7, ["(HOLD)"]).replace("; mode: digital", "; mode: fuzzy")
    with pytest.raises(CommandError, match="transcript line 3: mode 'fuzzy'"):
        replay(text)
    with pytest.raises(CommandError, match="transcript line 4: epsilon 'x'"):
        replay(transcript(7, []).replace("; epsilon: 0.01", "; epsilon: x"))


def test_header_names_a_world_file_absolutely_and_escapes_control_characters(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    World.predefined(3).save(tmp_path / "w.json")
    monkeypatch.chdir(tmp_path)
    text = transcript("w.json", ["(SLIDE 1 N)"])
    assert f"; world: {tmp_path / 'w.json'}" in text
    monkeypatch.chdir("/")
    assert replay(text) == text
    # A World built in code can hold any name; the header keeps it on one line.
    w = World.predefined(3)
    odd = World(w.name + "\n(SLIDE 9 N)", w.size, w.verge, w.objects, w.utak_position, w.utak_heading)
    header = Session(odd).header()
    assert "(SLIDE 9 N)" in header and not any(line.startswith("(") for line in header.splitlines())


# -- 7, 8. dependencies and what the package advertises ---------------------------------
def test_every_listed_command_imports() -> None:
    import importlib

    for name in COMMANDS:
        module = importlib.import_module(f"utak.commands.{name}")
        assert callable(module.add_parser) and callable(module.run)


def test_a_missing_optional_dependency_names_its_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "networkx", None)  # as if not installed
    with pytest.raises(utak.errors.MissingDependency, match=r"pip install 'utak\[graph\]'"):
        utak.skeleton(np.zeros((3, 9), dtype=int)).graph.to_networkx()


def test_version_is_printed(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0 and capsys.readouterr().out.strip() == f"utak {utak.__version__}"


# -- 9. the planners refuse the same bad endpoints -----------------------------------------
def test_planners_agree_on_endpoints_inside_obstacles() -> None:
    from utak.shape import Screen, astar, exact_path, find_path

    scr = Screen.from_polygons({"ob1": [(4, 2), (6, 2), (6, 8), (4, 8)]}, bounds=(0, 0, 10, 10))
    for f in (find_path, exact_path, astar):
        with pytest.raises(ValueError, match=r"start \(5, 5\) lies inside ob1"):
            f(scr, (5, 5), (8.5, 5))
        with pytest.raises(ValueError, match="outside the window"):
            f(scr, (1.5, 5), (20, 5))


@pytest.mark.parametrize("n", [0, 2, 3, 6, 8])
def test_demo_acts_on_every_world(n: int, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo", "--world", str(n)]) == 0
    answers = [line for line in capsys.readouterr().out.splitlines() if line.startswith("> ")]
    assert len(answers) >= 3 and not any(a.startswith("> NIL") for a in answers), answers


def test_pictures_are_refused_before_drawing() -> None:
    from utak.render import render

    old = utak.limits.set_max_memory("64M")
    try:
        t = utak.Tabletop(World.from_dict(big_world(2048, 2048)))
        with pytest.raises(utak.MemoryLimitError, match="picture of the TABLE and the retina of 49152 x 24576 pixels"):
            render(t, scale=12)
    finally:
        utak.limits.set_max_memory(old)
