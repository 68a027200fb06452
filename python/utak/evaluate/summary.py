"""The summary of a batch evaluation: a table per family and a figure (success per family,
the distribution of actions)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from utak.errors import optional

HEADER = ("family", "episodes", "success", "false", "actions", "HIT!", "re-plans", "IoU", "s/ep")


def _mean(xs: Sequence[float]) -> float:
    return sum(xs) / len(xs) if xs else float("nan")


def table(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """One line per family (in the order of :data:`utak.tasks.FAMILIES`, others after),
    then ``all`` when there are several: episodes, success rate, false claims (the controller
    said done, the judge did not), mean actions, HIT!, re-plans, IoU (over the episodes that
    have one) and wall seconds per episode.

    >>> table([{"family": "go-room", "success": True, "claimed": True, "actions": 4, "hits": 0,
    ...         "replans": 1, "iou": 0.5, "time": 0.25}])[0]["success"]
    1.0
    """
    from utak.tasks import FAMILIES

    order = {f: k for k, f in enumerate(FAMILIES)}
    families = sorted({r["family"] for r in rows}, key=lambda f: (order.get(f, len(order)), f))
    groups = [(f, [r for r in rows if r["family"] == f]) for f in families]
    if len(groups) > 1:
        groups.append(("all", list(rows)))
    out = []
    for name, rs in groups:
        ious = [r["iou"] for r in rs if r["iou"] is not None]
        out.append(
            {
                "family": name,
                "episodes": len(rs),
                "success": _mean([float(r["success"]) for r in rs]),
                "false": sum(1 for r in rs if r["claimed"] and not r["success"]),
                "actions": _mean([r["actions"] for r in rs]),
                "hits": _mean([r["hits"] for r in rs]),
                "replans": _mean([r["replans"] for r in rs]),
                "iou": _mean(ious),
                "seconds": _mean([r["time"] for r in rs]),
            }
        )
    return out


def text(rows: Sequence[dict[str, Any]]) -> str:
    """:func:`table` as aligned text."""
    lines = [f"{HEADER[0]:>20} {HEADER[1]:>8} {HEADER[2]:>8} {HEADER[3]:>6} {HEADER[4]:>8} {HEADER[5]:>5} {HEADER[6]:>8} {HEADER[7]:>6} {HEADER[8]:>6}"]
    for s in table(rows):
        lines.append(
            f"{s['family']:>20} {s['episodes']:>8} {s['success']:>8.0%} {s['false']:>6} {s['actions']:>8.1f} {s['hits']:>5.1f}"
            f" {s['replans']:>8.1f} {s['iou']:>6.3f} {s['seconds']:>6.2f}"
        )
    return "\n".join(lines)


def figure(rows: Sequence[dict[str, Any]], path: str | Path, title: str = "") -> Path:
    """Write the summary figure (PNG): success per family (bars) and the actions per episode
    of each family (box plots, successes and failures as dots)."""
    optional("matplotlib", "eval", "the summary figure of utak eval")
    from matplotlib.figure import Figure

    lines = [s for s in table(rows) if s["family"] != "all"]
    names = [s["family"] for s in lines]
    fig = Figure(figsize=(max(6.0, 1.1 * len(names) + 4.0), 4.2), layout="constrained")
    left, right = fig.subplots(1, 2)
    xs = list(range(len(names)))
    bars = left.bar(xs, [100 * s["success"] for s in lines], color="#4c72b0")
    for b, s in zip(bars, lines):
        left.annotate(f"{s['success']:.0%}\nn={s['episodes']}", (b.get_x() + b.get_width() / 2, b.get_height()), ha="center", va="bottom", fontsize=7)
    left.set_ylim(0, 118)
    left.set_ylabel("success (%)")
    left.set_title("success per family (the judge on the true table)", fontsize=9)
    actions = [[r["actions"] for r in rows if r["family"] == f] for f in names]
    right.boxplot(actions, positions=xs, widths=0.6, showfliers=False)
    labelled: set[bool] = set()
    for x, f in zip(xs, names):
        for ok, colour in ((True, "#55a868"), (False, "#c44e52")):
            ys = [r["actions"] for r in rows if r["family"] == f and bool(r["success"]) == ok]
            if not ys:
                continue
            jitter = [x + 0.25 * ((k * 0.618034) % 1 - 0.5) for k in range(len(ys))]
            label = None if ok in labelled else ("success" if ok else "failure")
            labelled.add(ok)
            right.scatter(jitter, ys, s=6, color=colour, alpha=0.6, label=label, zorder=3)
    right.set_ylabel("actions per episode")
    right.set_title("actions distribution", fontsize=9)
    if labelled:
        right.legend(fontsize=7, loc="upper left")
    for ax in (left, right):
        ax.set_xticks(xs, names, rotation=30, ha="right", fontsize=8)
    if title:
        fig.suptitle(title, fontsize=10)
    out = Path(path)
    fig.savefig(out, dpi=110)
    return out
