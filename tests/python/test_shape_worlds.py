"""Path-finding on every predefined world (concave objects, doorways, verge notches) against
the visibility-graph oracle: routes never cross, never beat the exact path, and the best is
usually it. The deep sweep (more queries, a finer resolution) is marked slow."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from test_shape_scenes import crosses

import utak
from utak.shape import Screen, exact_path, find_path


def sweep(worlds: list[int], resolutions: list[float], queries: int) -> tuple[int, int]:
    total = within = 0
    for n in worlds:
        w = utak.World.predefined(n)
        width, height = w.size
        material = shapely.union_all(
            [shapely.Polygon(o.polygon) for o in w.objects]
            + [shapely.box(-5, -5, width + 5, height + 5).difference(shapely.Polygon(w.verge))]
        )
        for res in resolutions:
            scr = Screen.from_world(w, resolution=res)
            rng = np.random.default_rng(n)
            for _ in range(queries):
                p = rng.uniform(0, [width, height], (2, 2))
                s, g = (float(p[0, 0]), float(p[0, 1])), (float(p[1, 0]), float(p[1, 1]))
                if shapely.Point(s).distance(material) < 0.3 or shapely.Point(g).distance(material) < 0.3:
                    continue
                routes = find_path(scr, s, g, k=3)
                exact = exact_path(scr, s, g)
                if exact is None:
                    assert not routes
                    continue
                total += 1
                assert routes, f"world {n} at {res}: no route where the exact path exists"
                for r in routes:
                    assert not crosses(r.points, material), f"world {n} at {res}: route crosses"
                    assert r.length >= exact[1] - 1e-7
                within += routes[0].length <= exact[1] * 1.01
    return total, within


def test_every_world_every_resolution() -> None:
    total, within = sweep(list(range(9)), [1.0, 2.0, 3.0], 30)
    # Narrow doors closed at coarse resolutions send some routes round: most are still exact.
    assert total > 400 and within >= 0.9 * total


@pytest.mark.slow
def test_every_world_deep() -> None:
    total, within = sweep(list(range(9)), [1.0, 2.0, 4.0], 160)
    assert total > 2000 and within >= 0.9 * total
