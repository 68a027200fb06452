"""The browser replay viewer (``utak view``, :mod:`utak.view`) in a real headless Chromium.

The session fixture ``chrome`` finds Chromium and its driver (``/usr/bin/chromium`` and
``/usr/bin/chromedriver``, or ``$UTAK_CHROMIUM`` / ``$UTAK_CHROMEDRIVER``); where they are
missing, the process is root and ``apt-get`` exists, it installs them from the Debian archive::

    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y chromium chromium-driver

(``UTAK_BROWSER_INSTALL=0`` forbids that). Selenium comes with the test extra
(``pip install -e '.[test]'``); where it is missing the fixture installs it with pip. The
browser tests are skipped, saying why, only where no browser can be had.

The page is checked as a user sees it: it loads with no script error, plays to the end,
steps and scrubs, switches episodes from its list, and at several steps k the frame shown is
the recorded state at step k, both through ``window.utakViewer.state()`` and by sampling the
canvases' pixels where the recorded state says Utak, an object's interior and each retinal
field must be drawn (the coordinates computed here from the record and the page's
documented scale, not asked of the page).
"""

from __future__ import annotations

import importlib
import math
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

from utak.cli import main
from utak.episode import Episode, read
from utak.render import EMPTY_RGB, GRAY_RAMP, UTAK_RGB, letter_rgb, tint

ROOT = Path(__file__).resolve().parents[2]
LSHAPE = ROOT / "tests" / "data" / "transcripts" / "lshape_iii14.script"

CHROMIUM = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
DRIVERS = ("chromedriver",)
APT_PACKAGES = ("chromium", "chromium-driver")


# -- the browser ----------------------------------------------------------------------------
def _which(env: str, names: tuple[str, ...], extra: tuple[str, ...] = ()) -> str | None:
    given = os.environ.get(env)
    if given:
        return given if Path(given).exists() else None
    for n in names:
        found = shutil.which(n)
        if found:
            return found
    return next((p for p in extra if Path(p).exists()), None)


def _find_browser() -> tuple[str | None, str | None]:
    return (
        _which("UTAK_CHROMIUM", CHROMIUM, ("/usr/lib/chromium/chromium",)),
        _which("UTAK_CHROMEDRIVER", DRIVERS, ("/usr/lib/chromium/chromedriver",)),
    )


def _apt_install() -> str:
    """Install Chromium and its driver with apt-get; '' on success, else why not."""
    if os.environ.get("UTAK_BROWSER_INSTALL", "1") == "0":
        return "UTAK_BROWSER_INSTALL=0 forbids installing it"
    if not hasattr(os, "geteuid") or os.geteuid() != 0:
        return "installing it needs root (run: apt-get install -y chromium chromium-driver)"
    apt = shutil.which("apt-get")
    if apt is None:
        return "there is no apt-get to install it with"
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    for cmd, limit in (([apt, "update"], 300), ([apt, "install", "-y", *APT_PACKAGES], 900)):
        try:
            r = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=limit, check=False)
        except subprocess.TimeoutExpired:
            return f"{' '.join(cmd)} took more than {limit} s"
        if r.returncode != 0:
            tail = (r.stderr or r.stdout).strip().splitlines()[-3:]
            return f"{' '.join(cmd)} failed ({r.returncode}): {' / '.join(tail)}"
    return ""


def _selenium() -> Any:
    try:
        return importlib.import_module("selenium.webdriver")
    except ImportError:
        pass
    if os.environ.get("UTAK_BROWSER_INSTALL", "1") == "0":
        pytest.skip("selenium is not installed (pip install -e '.[test]'); UTAK_BROWSER_INSTALL=0 forbids installing it")
    try:
        r = subprocess.run([sys.executable, "-m", "pip", "install", "selenium>=4.10"], capture_output=True, text=True, timeout=300, check=False)
    except subprocess.TimeoutExpired:
        pytest.skip("selenium is not installed and pip install selenium took more than 300 s")
    if r.returncode != 0:
        pytest.skip(f"selenium is not installed and pip could not install it: {(r.stderr or r.stdout).strip().splitlines()[-1:]}")
    importlib.invalidate_caches()
    return importlib.import_module("selenium.webdriver")


@pytest.fixture(scope="session")
def chrome() -> Any:
    webdriver = _selenium()
    binary, driver = _find_browser()
    if binary is None or driver is None:
        why = _apt_install()
        binary, driver = _find_browser()
        if binary is None or driver is None:
            pytest.skip(f"no headless Chromium with chromedriver here and it cannot be installed: {why or 'apt-get installed no chromium'}")
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    opts.binary_location = binary
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1500,1000", "--force-device-scale-factor=1"):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    d = webdriver.Chrome(service=Service(executable_path=driver), options=opts)
    d.set_script_timeout(30)
    yield d
    d.quit()


# -- the episodes and the page --------------------------------------------------------------
@pytest.fixture(scope="session")
def pages(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """Three episodes (a PPA run with plans and world-model changes, the hand-steered L of
    figure III.14 turning an object, a REPL session that changes worlds) and the page."""
    d = tmp_path_factory.mktemp("view")
    run, lshape, worlds = d / "run.jsonl", d / "lshape.jsonl", d / "worlds.jsonl"
    assert main(["run", "--world", "2", "--episode", str(run), "--quiet"]) == 0
    assert main(["repl", "--world", "7", "--script", str(LSHAPE), "--episode", str(lshape)]) == 0
    script = d / "worlds.script"
    script.write_text("(SLIDE 2.0 N)\n(HOLD)\n(WORLD 3)\n(SLIDE 3.0 E)\n(TURND 30)\n", encoding="utf-8")
    assert main(["repl", "--world", "1", "--script", str(script), "--episode", str(worlds)]) == 0
    html = d / "view.html"
    assert main(["view", str(run), str(lshape), str(worlds), "-o", str(html)]) == 0
    return {"html": html, "episodes": [read(p) for p in (run, lshape, worlds)], "files": [run, lshape, worlds]}


@pytest.fixture
def page(chrome: Any, pages: dict[str, Any]) -> Any:
    chrome.get(pages["html"].as_uri())
    _wait(chrome, "return document.body.dataset.ready === 'true'")
    chrome.get_log("browser")  # what the load said is read by test_the_page_loads
    return chrome


def _wait(d: Any, script: str, timeout: float = 20.0) -> Any:
    end = time.monotonic() + timeout
    while True:
        v = d.execute_script(script)
        if v:
            return v
        if time.monotonic() > end:
            raise AssertionError(f"timed out waiting for: {script}")
        time.sleep(0.02)


def _records(ep: Episode) -> list[dict[str, Any]]:
    return [ep.start, *ep.steps]


def _worlds(ep: Episode) -> list[dict[str, Any]]:
    """The world in force at each step."""
    out, w = [], ep.world
    for rec in _records(ep):
        w = rec.get("world", w)
        out.append(w)
    return out


# -- geometry computed from the record and the documented scale (docs/viewer.md) ---------------
def doc_scale(world: dict[str, Any]) -> int:
    w, h = world["size"]
    return max(1, min(16, 640 // max(w, h)))


def pixel(world: dict[str, Any], x: float, y: float) -> tuple[int, int]:
    s = doc_scale(world)
    return (math.floor(x * s), math.floor((world["size"][1] - y) * s))


def polygon_at(obj: dict[str, Any], pose: list[float]) -> list[tuple[float, float]]:
    """The current polygon: the world file's turned clockwise by theta about the mean of its
    vertices, then moved by (dx, dy)."""
    pts = obj["polygon"]
    cx = sum(p[0] for p in pts) / len(pts)
    cy = sum(p[1] for p in pts) / len(pts)
    th, dx, dy = pose
    s, c = math.sin(th), math.cos(th)
    return [(cx + (x - cx) * c + (y - cy) * s + dx, cy - (x - cx) * s + (y - cy) * c + dy) for x, y in pts]


def _inside(poly: list[tuple[float, float]], x: float, y: float) -> bool:
    inside, j = False, len(poly) - 1
    for i in range(len(poly)):
        (xi, yi), (xj, yj) = poly[i], poly[j]
        if (yi > y) != (yj > y) and x < (xj - xi) * (y - yi) / (yj - yi) + xi:
            inside = not inside
        j = i
    return inside


def _edge_distance(poly: list[tuple[float, float]], x: float, y: float) -> float:
    best = math.inf
    for (ax, ay), (bx, by) in zip(poly, poly[1:] + poly[:1]):
        vx, vy = bx - ax, by - ay
        t = max(0.0, min(1.0, ((x - ax) * vx + (y - ay) * vy) / (vx * vx + vy * vy or 1.0)))
        best = min(best, math.hypot(x - ax - t * vx, y - ay - t * vy))
    return best


def interior_point(poly: list[tuple[float, float]] | list[list[float]], utak: list[float]) -> tuple[float, float] | None:
    """A square's centre well inside ``poly`` (away from its outline, from Utak's dot and
    heading line, and from the retinal fields' outlines, which lie on square edges)."""
    xs, ys = [p[0] for p in poly], [p[1] for p in poly]
    best = None
    for i in range(math.floor(min(xs)), math.ceil(max(xs))):
        for j in range(math.floor(min(ys)), math.ceil(max(ys))):
            x, y = i + 0.5, j + 0.5
            if not _inside(poly, x, y) or math.hypot(x - utak[0], y - utak[1]) < 2.5:
                continue
            d = _edge_distance(poly, x, y)
            if d >= 0.45 and (best is None or d > best[0]):
                best = (d, (x, y))
    return None if best is None else best[1]


def _free(world: dict[str, Any], state: dict[str, Any], x: float, y: float) -> bool:
    """Whether (x, y) lies inside the verge, two squares or more from every object's current
    polygon and the verge (an object's squares reach less than one square past its polygon),
    and three from Utak (his dot and heading line)."""
    verge = [(v[0], v[1]) for v in world["verge"]]
    if not _inside(verge, x, y) or _edge_distance(verge, x, y) < 2 or math.hypot(x - state["position"][0], y - state["position"][1]) < 3:
        return False
    polys = [polygon_at(o, p) for o, p in zip(world["objects"], state["poses"])]
    return all(not _inside(q, x, y) and _edge_distance(q, x, y) >= 2 for q in polys)


def free_point(world: dict[str, Any], state: dict[str, Any]) -> tuple[float, float] | None:
    """A free square's centre (:func:`_free`)."""
    w, h = world["size"]
    return next(((i + 0.5, j + 0.5) for i in range(w) for j in range(h) if _free(world, state, i + 0.5, j + 0.5)), None)


def _pixels(d: Any, canvas: str, points: list[tuple[int, int]]) -> list[tuple[int, int, int]]:
    got = d.execute_script(
        "var c = document.getElementById(arguments[0]).getContext('2d');"
        "return arguments[1].map(function (p) { return Array.from(c.getImageData(p[0], p[1], 1, 1).data); });",
        canvas,
        [list(p) for p in points],
    )
    return [tuple(v[:3]) for v in got]


def _canvas(d: Any, name: str) -> str:
    return str(d.execute_script("return document.getElementById(arguments[0]).toDataURL()", name))


def _state(d: Any) -> dict[str, Any]:
    return dict(d.execute_script("return window.utakViewer.state()"))


def assert_frame_is_record(d: Any, ep: Episode, k: int, where: str) -> int:
    """The page shows step k of ``ep``: its state through the API, and its pixels. Returns
    how many object interiors were sampled."""
    rec, world = _records(ep)[k], _worlds(ep)[k]
    st = _state(d)
    want = rec["state"]
    assert st["step"] == k, where
    for key in ("position", "heading", "holding", "poses", "fingerprint"):
        assert st[key] == want[key], f"{where}: {key} shown {st[key]!r}, recorded {want[key]!r}"
    assert st["retina"] == rec["impression"]["retina"] and st["tactile"] == rec["impression"]["tactile"], where
    assert st["world"] == world["name"], where
    s = doc_scale(world)
    assert d.execute_script("return Number(document.getElementById('table').dataset.scale)") == s, where
    assert d.execute_script("return [document.getElementById('table').width, document.getElementById('table').height]") == [world["size"][0] * s, world["size"][1] * s]
    # The TABLE: Utak's dot where the record puts him, each object's colour inside its polygon.
    points, colours = [pixel(world, *want["position"])], [UTAK_RGB]
    sampled = 0
    for obj, pose in zip(world["objects"], want["poses"]):
        if obj["colour"] == "B":
            continue
        p = interior_point(polygon_at(obj, pose), want["position"])
        if p is not None:
            points.append(pixel(world, *p))
            colours.append(tint(letter_rgb(obj["colour"])))
            sampled += 1
    # Where a moved object stood at the start and nothing stands now: the empty colour (no
    # squares left over from another step).
    for obj, pose in zip(world["objects"], want["poses"]):
        p = interior_point(obj["polygon"], want["position"])
        if obj["movable"] and p is not None and pose != [0.0, 0.0, 0.0] and _free(world, want, *p):
            points.append(pixel(world, *p))
            colours.append(EMPTY_RGB)
            sampled += 1
    got = _pixels(d, "table", points)
    assert got == colours, f"{where}: TABLE pixels {got} at {points}, expected {colours}"
    # The retina: each of the 160 fields' centre in its recorded graylevel (8 px a square).
    from utak import _core

    fields = _core.retinal_fields().tolist()
    pts = [((dx + 15) * 8 + size * 4, (17 - dy - size) * 8 + size * 4) for dx, dy, size in fields]
    got = _pixels(d, "retina", pts)
    want_gray = [GRAY_RAMP[v] for v in rec["impression"]["retina"]]
    assert got == want_gray, f"{where}: retina differs at fields {[n for n, (a, b) in enumerate(zip(got, want_gray)) if a != b][:10]}"
    return sampled


# -- without a browser -------------------------------------------------------------------------
def test_the_page_is_self_contained(pages: dict[str, Any]) -> None:
    text = pages["html"].read_text(encoding="utf-8")
    assert text.startswith("<!DOCTYPE html>")
    low = text.lower()
    for ref in ("src=", "href=", "http:", "https:", "@import", "url("):
        assert ref not in low, f"the page refers to something outside it: {ref}"
    assert low.count("</script>") == 2  # the data and the script, nothing closes them early


def test_a_bad_file_is_named_with_exit_2(tmp_path: Path, pages: dict[str, Any], capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.jsonl"
    good = pages["files"][0].read_text(encoding="utf-8").splitlines()
    bad.write_text(good[0] + "\n" + good[1] + "\n" + '{"step": 7}\n', encoding="utf-8")
    out = tmp_path / "out.html"
    assert main(["view", str(pages["files"][0]), str(bad), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert f"utak view: {bad}: episode line 3: step 7 where step 1 was expected" in err
    assert not out.exists()
    assert main(["view", str(tmp_path / "none.jsonl"), "-o", str(out)]) == 2


def test_the_digital_table_is_rebuilt_exactly(pages: dict[str, Any]) -> None:
    from utak.view import episode_data

    for ep in pages["episodes"]:
        data = episode_data(ep)
        assert all(f["table"] is not None and f["exact"] for f in data["frames"])
        assert len(data["frames"]) == len(ep.steps) + 1


# -- in the browser ----------------------------------------------------------------------------
def test_the_page_loads_without_errors(chrome: Any, pages: dict[str, Any]) -> None:
    chrome.get(pages["html"].as_uri())
    _wait(chrome, "return document.body.dataset.ready === 'true'")
    logs = [e for e in chrome.get_log("browser") if e.get("level") in ("SEVERE", "WARNING")]
    assert logs == [], logs
    assert chrome.execute_script("return window.utakViewer.errors") == []
    assert chrome.execute_script("return window.utakViewer.episodes.length") == 3
    names = chrome.execute_script("return Array.from(document.querySelectorAll('#episode-list button')).map(b => b.textContent)")
    assert len(names) == 3 and "run.jsonl" in names[0] and "lshape.jsonl" in names[1]
    st = _state(chrome)
    assert (st["episode"], st["step"], st["playing"]) == (0, 0, False)
    assert "PLAN-" not in chrome.find_element("id", "plan").text  # no plan before the first action


def test_it_plays_to_the_end(page: Any, pages: dict[str, Any]) -> None:
    from selenium.webdriver.support.ui import Select

    Select(page.find_element("id", "speed")).select_by_value("64")
    assert page.execute_script("return window.utakViewer.speed()") == 64
    page.find_element("id", "play").click()
    assert page.execute_script("return window.utakViewer.playing()") is True
    last = len(pages["episodes"][0].steps)
    seen = set()
    end = time.monotonic() + 20
    while time.monotonic() < end:
        st = _state(page)
        seen.add(st["step"])
        if st["step"] == last and not st["playing"]:
            break
        time.sleep(0.01)
    else:
        raise AssertionError(f"did not reach step {last}: at {_state(page)['step']}")
    assert len(seen) > 2, "the steps in between were shown"
    played = _canvas(page, "table")
    assert_frame_is_record(page, pages["episodes"][0], last, "after playing")
    assert "PLAN-" in page.find_element("id", "plan").text
    # Drawing is a pure function of the step: reaching it another way draws the same picture.
    page.execute_script("window.utakViewer.step(0); window.utakViewer.step(arguments[0])", last)
    assert _canvas(page, "table") == played
    # Play from the end starts again at the beginning; pause stops it (slowly: a WebDriver
    # click can take longer than a whole episode at 64 steps a second).
    Select(page.find_element("id", "speed")).select_by_value("1")
    page.find_element("id", "play").click()
    assert page.execute_script("return window.utakViewer.playing()") is True
    page.find_element("id", "play").click()
    st = _state(page)
    assert not st["playing"] and st["step"] < last


def test_step_and_scrub(page: Any, pages: dict[str, Any]) -> None:
    last = len(pages["episodes"][0].steps)
    click = lambda name: page.find_element("id", name).click()  # noqa: E731
    click("next")
    click("next")
    assert _state(page)["step"] == 2
    click("prev")
    assert _state(page)["step"] == 1
    click("last")
    assert _state(page)["step"] == last
    click("next")
    assert _state(page)["step"] == last  # no step past the end
    click("first")
    assert _state(page)["step"] == 0
    k = last // 2
    page.execute_script("var s = document.getElementById('scrub'); s.value = arguments[0]; s.dispatchEvent(new Event('input'));", k)
    assert _state(page)["step"] == k
    assert page.find_element("id", "steplabel").text == f"step {k} of {last}"
    page.find_element("tag name", "body").send_keys("\ue014")  # the right arrow
    assert _state(page)["step"] == k + 1
    assert_frame_is_record(page, pages["episodes"][0], k + 1, "after scrubbing")


def test_the_episode_list_switches_episodes(page: Any, pages: dict[str, Any]) -> None:
    buttons = page.find_elements("css selector", "#episode-list button")
    buttons[1].click()
    st = _state(page)
    ep = pages["episodes"][1]
    assert (st["episode"], st["step"], st["steps"]) == (1, 0, len(ep.steps))
    assert st["fingerprint"] == ep.start["state"]["fingerprint"]
    assert "current" in buttons[1].get_attribute("class") and "current" not in (buttons[0].get_attribute("class") or "")
    buttons[2].click()
    assert _state(page)["episode"] == 2


def test_the_frame_at_step_k_is_the_recorded_state(page: Any, pages: dict[str, Any]) -> None:
    sampled = 0
    for e, ep in enumerate(pages["episodes"]):
        page.execute_script("window.utakViewer.select(arguments[0])", e)
        n = len(ep.steps)
        turned = [k for k, rec in enumerate(_records(ep)) if any(p[0] != 0 for p in rec["state"]["poses"])]
        steps = sorted({0, 1, n // 3, n // 2, n - 1, n, *turned[:2], *turned[-1:]} & set(range(n + 1)))
        pictures = {}
        for k in steps:
            page.execute_script("window.utakViewer.step(arguments[0])", k)
            sampled += assert_frame_is_record(page, ep, k, f"episode {e} step {k}")
            pictures[k] = _canvas(page, "table")
        # Back to an earlier step: the same picture as before (nothing left over).
        k = steps[0]
        page.execute_script("window.utakViewer.step(arguments[0])", k)
        assert _canvas(page, "table") == pictures[k]
    assert sampled >= 10  # object interiors were really looked at


def test_a_new_world_mid_episode_is_drawn(page: Any, pages: dict[str, Any]) -> None:
    ep = pages["episodes"][2]
    k = next(n for n, rec in enumerate(_records(ep)) if "world" in rec)
    page.execute_script("window.utakViewer.select(2)")
    before, after = _worlds(ep)[k - 1], _worlds(ep)[k]
    assert before["name"] != after["name"]
    page.execute_script("window.utakViewer.step(arguments[0])", k)
    assert_frame_is_record(page, ep, k, "at the new world")
    assert "(WORLD)" in page.find_element("id", "action").text
    page.execute_script("window.utakViewer.step(arguments[0])", k - 1)
    assert_frame_is_record(page, ep, k - 1, "before the new world")
    # The retinal fields can be hidden: then a free square far from everything shows the
    # empty colour, with no outline over it.
    page.execute_script("window.utakViewer.fields(false)")
    assert page.find_element("id", "fields").is_selected() is False
    rec, world = _records(ep)[k - 1], _worlds(ep)[k - 1]
    p = free_point(world, rec["state"])
    assert p is not None
    assert _pixels(page, "table", [pixel(world, *p)]) == [EMPTY_RGB]
    page.execute_script("window.utakViewer.fields(true)")
