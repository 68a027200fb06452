"""The skeletal graph (V.2.5) and the pathgraph (V.3) as numpy arrays, with conversions to
networkx and to a skan-style branch table."""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt

from utak.errors import optional

KINDS = ("ridge cell", "ridge point", "connector", "junction set")


class SkeletalGraph:
    """Vertices (ridge cells, constructed ridge points, connectors, junction sets) and
    crests.

    Attributes
    ----------
    pos : float64 (n, 2)
        (x, y) of each vertex; cell centres at integers.
    quench : float64 (n,)
        The quench value (height) at each vertex.
    kind : uint8 (n,)
        Index into :data:`KINDS`.
    edges : int64 (m, 2)
        Crests as vertex pairs.
    length : float64 (m,)
        Euclidean length of each crest.

    References
    ----------
    Rowat (1979), section V.2.5 "Ridge-following" (crests, junction cells, junction sets).
    """

    def __init__(
        self,
        pos: npt.NDArray[np.float64],
        quench: npt.NDArray[np.float64],
        kind: npt.NDArray[np.uint8],
        edges: npt.NDArray[np.int64],
        length: npt.NDArray[np.float64],
    ) -> None:
        self.pos = pos
        self.quench = quench
        self.kind = kind
        self.edges = edges
        self.length = length

    def degrees(self) -> npt.NDArray[np.int64]:
        """Degree of every vertex; junction cells are those of degree >= 3."""
        return np.bincount(self.edges.ravel(), minlength=len(self.pos))

    def to_networkx(self) -> Any:
        """The graph as a networkx graph.

        Returns
        -------
        networkx.Graph
            Node attrs 'pos' (x, y), 'quench', 'kind'; edge attrs 'length' and 'cells' (the
            two ridge points the crest joins, as (x, y)).

        Examples
        --------
        >>> import numpy as np, utak
        >>> g = utak.skeleton(np.zeros((3, 9), dtype=int)).graph.to_networkx()
        >>> g.nodes[0]["quench"] > 0
        True
        """
        nx = optional("networkx", "graph", "SkeletalGraph.to_networkx()")
        g = nx.Graph()
        pos = [tuple(p) for p in self.pos.tolist()]
        kinds = [KINDS[k] for k in self.kind.tolist()]
        g.add_nodes_from(
            (i, {"pos": pos[i], "quench": q, "kind": kinds[i]})
            for i, q in enumerate(self.quench.tolist())
        )
        g.add_edges_from(
            (a, b, {"length": ln, "cells": (pos[a], pos[b])})
            for (a, b), ln in zip(self.edges.tolist(), self.length.tolist())
        )
        return g


class PathGraph:
    """Junctions and ends as vertices, chains of the skeletal graph as edges (V.3).

    Attributes
    ----------
    vertices : int64 (k,)
        The skeletal-graph vertex of each pathgraph vertex.
    edges : int64 (e, 2)
        Pathgraph vertex pairs.
    length : float64 (e,)
        Length of each chain.
    inter_object : bool (e,)
        Edges with objects on both sides and none in common (V.2.7).

    References
    ----------
    Rowat (1979), section V.3 "Using the skeleton for path-finding" (the pathgraph, figure
    V.11) and V.2.7 (inter-object edges).
    """

    def __init__(
        self,
        graph: SkeletalGraph,
        vertices: npt.NDArray[np.int64],
        edges: npt.NDArray[np.int64],
        length: npt.NDArray[np.float64],
        chain_start: npt.NDArray[np.int64],
        chain: npt.NDArray[np.int64],
        left_start: npt.NDArray[np.int64],
        left: npt.NDArray[np.int32],
        right_start: npt.NDArray[np.int64],
        right: npt.NDArray[np.int32],
        inter_object: npt.NDArray[np.bool_],
    ) -> None:
        self.graph = graph
        self.vertices = vertices
        self.edges = edges
        self.length = length
        self._chain = (chain_start, chain)
        self._left = (left_start, left)
        self._right = (right_start, right)
        self.inter_object = inter_object

    def chain(self, k: int) -> npt.NDArray[np.int64]:
        """Skeletal-graph vertices along edge ``k``, both ends included."""
        s, c = self._chain
        return c[s[k] : s[k + 1]]

    def left(self, k: int) -> tuple[int, ...]:
        """Objects whose contact points lie left of edge ``k`` (-1 = outside)."""
        s, v = self._left
        return tuple(v[s[k] : s[k + 1]].tolist())

    def right(self, k: int) -> tuple[int, ...]:
        """Objects whose contact points lie right of edge ``k``."""
        s, v = self._right
        return tuple(v[s[k] : s[k + 1]].tolist())

    def degrees(self) -> npt.NDArray[np.int64]:
        """Degree of every pathgraph vertex (a loop counts twice)."""
        return np.bincount(self.edges.ravel(), minlength=len(self.vertices))

    def to_networkx(self) -> Any:
        """The pathgraph as ``networkx.MultiGraph`` (two chains may join the same pair of
        junctions, and a chain may return to its junction): node attrs 'pos', 'quench',
        'kind' ('junction', 'end', 'isolated' or 'cycle'); edge attrs 'length', 'left',
        'right' (tuples of objects), 'points' (float64 (k, 2) of the chain), 'inter_object'."""
        nx = optional("networkx", "graph", "PathGraph.to_networkx()")
        g = nx.MultiGraph()
        deg = self.degrees().tolist()
        gpos = self.graph.pos
        names = {0: "isolated", 1: "end", 2: "cycle"}
        for i, v in enumerate(self.vertices.tolist()):
            g.add_node(
                i,
                pos=tuple(gpos[v].tolist()),
                quench=float(self.graph.quench[v]),
                kind=names.get(deg[i], "junction"),
            )
        for k, (a, b) in enumerate(self.edges.tolist()):
            g.add_edge(
                a,
                b,
                key=k,
                length=float(self.length[k]),
                left=self.left(k),
                right=self.right(k),
                points=gpos[self.chain(k)],
                inter_object=bool(self.inter_object[k]),
            )
        return g

    def branch_table(self) -> dict[str, npt.NDArray[Any]]:
        """One row per edge in the columns of ``skan.summarize`` (image coordinates are
        (row, column)): 'skeleton-id', 'node-id-src', 'node-id-dst', 'branch-distance',
        'branch-type' (0 end-end, 1 junction-end, 2 junction-junction, 3 cycle),
        'mean-pixel-value' (mean quench along the chain), 'image-coord-src-0/1',
        'image-coord-dst-0/1', 'euclidean-distance'. Pass it to ``pandas.DataFrame``."""
        e = self.edges
        deg = self.degrees()
        src, dst = e[:, 0], e[:, 1]
        ends = (deg[src] == 1).astype(int) + (deg[dst] == 1).astype(int)
        btype = np.where(ends == 2, 0, np.where(ends == 1, 1, 2))
        btype = np.where(src == dst, 3, btype)
        s, c = self._chain
        q = self.graph.quench[c]
        counts = np.diff(s)
        mean_q = np.add.reduceat(q, s[:-1]) / np.maximum(counts, 1) if len(e) else np.zeros(0)
        comp = _components(len(self.vertices), e)
        p = self.graph.pos[self.vertices]
        return {
            "skeleton-id": comp[src] if len(e) else np.zeros(0, dtype=np.int64),
            "node-id-src": src,
            "node-id-dst": dst,
            "branch-distance": self.length,
            "branch-type": btype,
            "mean-pixel-value": mean_q,
            "image-coord-src-0": p[src, 1],
            "image-coord-src-1": p[src, 0],
            "image-coord-dst-0": p[dst, 1],
            "image-coord-dst-1": p[dst, 0],
            "euclidean-distance": np.hypot(*(p[src] - p[dst]).T) if len(e) else np.zeros(0),
        }


def _components(n: int, edges: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
    """Component label per vertex (labels numbered in order of first vertex)."""
    parent = list(range(n))

    def find(a: int) -> int:
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b in edges.tolist():
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    roots = [find(i) for i in range(n)]
    ids: dict[int, int] = {}
    return np.array([ids.setdefault(r, len(ids)) for r in roots], dtype=np.int64)
