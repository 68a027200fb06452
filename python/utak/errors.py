"""Errors shared across the package."""

from __future__ import annotations

import importlib
from types import ModuleType


class PlanError(Exception):
    """A planner found no plan. Subclasses say which planner (e.g. :class:`utak.shape.NoPlan`)."""


class MissingDependency(ImportError):
    """A feature needs an optional package that is not installed; the message names the
    package and the extra that installs it (``pip install 'utak[graph]'``)."""


def optional(module: str, extra: str, feature: str) -> ModuleType:
    """Import ``module`` for ``feature``, or raise :class:`MissingDependency` naming the
    extra of ``pyproject.toml`` that installs it.

    Examples
    --------
    >>> optional("json", "graph", "a test").__name__
    'json'
    >>> optional("no_such_module_here", "graph", "Skeleton.graph.to_networkx()")
    Traceback (most recent call last):
    ...
    utak.errors.MissingDependency: Skeleton.graph.to_networkx() needs no_such_module_here, which is not installed: pip install 'utak[graph]'
    """
    try:
        return importlib.import_module(module)
    except ImportError:
        package = {"skimage": "scikit-image"}.get(module.split(".")[0], module.split(".")[0])
        raise MissingDependency(
            f"{feature} needs {package}, which is not installed: pip install 'utak[{extra}]'"
        ) from None
