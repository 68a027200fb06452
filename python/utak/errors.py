"""Errors shared across the package."""

from __future__ import annotations


class PlanError(Exception):
    """A planner found no plan. Subclasses say which planner (e.g. :class:`utak.shape.NoPlan`)."""
