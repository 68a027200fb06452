"""PPA, Utak's perceive-plan-act controller (Rowat 1979, chapter IV): the perceiving half.

- :class:`WorldModel` — the world model (IV.4.1) built by ACC-INIT and ACC-SUB from what a
  body reports (graylevels, field geometry, touch, answers to actions);
- :class:`TabletopBody` — the usual body, the one place that holds a simulator;
- :func:`wander` — a seeded exploring walk that gathers evidence.

See ``docs/ppa.md``.
"""

from utak.ppa.body import Body, TabletopBody, check_body
from utak.ppa.controller import Controller, Cycle, Run
from utak.ppa.explore import wander
from utak.ppa.tree import Border, Node, Relation, Segment
from utak.ppa.world_model import Perception, WorldModel

__all__ = ["Body", "Border", "Controller", "Cycle", "Run", "Node", "Perception", "Relation", "Segment", "TabletopBody", "WorldModel", "check_body", "wander"]
