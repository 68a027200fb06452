"""SHAPE: the spatial planner of Rowat (1979), chapters IV.4.5 and V.

The Cartesian world is projected through a window onto a :class:`Screen`; on the screen's
skeleton of free space (the thesis's SKEL-3 without digitisation steps, pruned as in V.2.7) SHAPE finds routes (:func:`find_path`), tightens them like a rope and
describes them in the world's terms; it also finds space (:func:`findspace`), the shortest
distance between two shapes (:func:`shortest_distance`) and nearest-neighbourhood regions
(:func:`voronoi`), and plans to move objects (:func:`plan_move`). :func:`astar` is the grid baseline of V.1 and :func:`exact_path` the
visibility-graph oracle.
"""

from utak.shape.astar import AStarResult, astar
from utak.shape.findspace import Space, findspace, maximal_circles
from utak.shape.moving import MovePlan, NoPlan, plan_move
from utak.shape.pathfind import Route, exact_path, find_path
from utak.shape.screen import Screen
from utak.shape.shortest import Gap, shortest_distance
from utak.shape.voronoi import Regions, voronoi

__all__ = [
    "AStarResult",
    "Gap",
    "MovePlan",
    "NoPlan",
    "Regions",
    "Route",
    "Screen",
    "Space",
    "astar",
    "exact_path",
    "find_path",
    "findspace",
    "maximal_circles",
    "plan_move",
    "shortest_distance",
    "voronoi",
]
