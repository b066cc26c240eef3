"""Per-node QoS towards every hypothesis at every sample, held whole or, for a large last
level, each leaf's own piece only with the earlier samples through its parent
(``QosTable``), and its compiled weighted sums over the samples.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numba import njit

#: leaves materialised at once by ``QosTable.weighted`` (bounds its temporary memory)
WEIGHTED_ROWS = 1 << 14


@dataclass(frozen=True, eq=False)
class QosTable:
    """The QoS of n nodes towards H hypotheses at S samples [1/m, or -c where not seen],
    held by reference: node l's first P samples are row ``parent[l]`` of ``prefix``
    (m, P, H) (the nodes one level up, shared by their children), its later ones
    ``own[l]`` (n, S - P, H).  A large last level of a tree is held so
    (``MpcTuning.tiered_from``): a leaf stores its last piece's samples, not its whole
    sequence's; so is a large frontier's optimistic extension to the later samples
    (``followed_by``: the frontier's own table is the prefix).  With P = 0 (``whole``)
    ``own`` is the whole table.

    The compiled kernels take ``kernel``: (None, None, own) for a whole table, else
    (prefix, parent, own), read as ``prefix[parent[l], s]`` for s < P and
    ``own[l, s - P]`` after; numba compiles each kernel once for each form."""

    prefix: np.ndarray
    parent: np.ndarray
    own: np.ndarray

    @classmethod
    def whole(cls, q: np.ndarray) -> "QosTable":
        """A table of one tier (n, S, H)."""
        return cls(np.zeros((0, 0, q.shape[2])), np.zeros(0, dtype=np.intp), q)

    @classmethod
    def below(cls, prefix: np.ndarray, parent: np.ndarray, own: np.ndarray) -> "QosTable":
        """Children's table: their parents' QoS ``prefix`` (m, P, H) (of one tier), each
        child's parent row ``parent`` (n,) and its own samples ``own`` (n, S - P, H)."""
        if prefix.shape[1] == 0:
            return cls.whole(own)
        return cls(prefix, np.asarray(parent, dtype=np.intp), own)

    @property
    def shape(self) -> tuple[int, int, int]:
        n, later, H = self.own.shape
        return n, self.prefix.shape[1] + later, H

    @property
    def tiered(self) -> bool:
        """Whether the table holds samples by reference (P > 0)."""
        return self.prefix.shape[1] > 0

    @cached_property
    def kernel(self) -> tuple:
        """What the compiled kernels read (class docstring; contiguous arrays)."""
        own = np.ascontiguousarray(self.own, dtype=float)
        if not self.tiered:
            return None, None, own
        return np.ascontiguousarray(self.prefix, dtype=float), np.ascontiguousarray(self.parent, dtype=np.intp), own

    def kernel_as_tiered(self) -> tuple:
        """``kernel`` in the form by reference, also for a whole table (no sample held by
        the parents; for searches over several tables, which take one form)."""
        if self.tiered:
            return self.kernel
        return np.zeros((1, 0, self.own.shape[2])), np.zeros(len(self.own), dtype=np.intp), self.kernel[2]

    def row(self, node: int) -> np.ndarray:
        """One node's QoS (S, H) (a copy)."""
        if not self.tiered:
            return self.own[node].copy()
        return np.concatenate([self.prefix[self.parent[node]], self.own[node]])

    def full(self, rows=slice(None)) -> np.ndarray:
        """Some nodes' QoS as one array (n, S, H) (materialised: for small tables and tests)."""
        if not self.tiered:
            return self.own[rows]
        return np.concatenate([self.prefix[self.parent[rows]], self.own[rows]], axis=1)

    def rows(self, rows) -> "QosTable":
        """The table of some of its nodes (indices or a slice), the prefix shared."""
        if not self.tiered:
            return QosTable(self.prefix, self.parent, self.own[rows])
        return QosTable(self.prefix, self.parent[rows], self.own[rows])

    def extended(self, later: np.ndarray) -> "QosTable":
        """The same nodes with QoS at further samples appended (n, S', H), whole (a table by
        reference covers every sample: nothing is appended to it)."""
        if later.shape[1] == 0:
            return self
        return QosTable.whole(np.concatenate([self.full(), later], axis=1))

    def followed_by(self, later: np.ndarray) -> "QosTable":
        """The same nodes with QoS at further samples ``later`` (n, S', H) appended, by
        reference: this table (whole) is the prefix and each node its own parent, so that
        its samples are not copied."""
        if later.shape[1] == 0:
            return self
        if self.tiered:
            raise ValueError("a table by reference covers every sample: nothing follows it")
        return QosTable(self.own, np.arange(len(self.own), dtype=np.intp), later)

    def weighted(self, w: np.ndarray) -> np.ndarray:
        """sum_s w_s q[l, s, h] per node (n, H), as ``np.einsum("nsh,s->nh")`` of the whole
        table computes it (the same sums, bit for bit), a block of rows at a time."""
        if not self.tiered:
            return np.einsum("nsh,s->nh", self.own, w)
        n, _, H = self.shape
        if H > 1:  # einsum adds the samples in order for each (l, h) then: the compiled sums do too
            return weighted_sums(*self.kernel, np.asarray(w, dtype=float))
        out = np.empty((n, H))
        for lo in range(0, n, WEIGHTED_ROWS):
            hi = min(lo + WEIGHTED_ROWS, n)
            out[lo:hi] = np.einsum("nsh,s->nh", self.full(slice(lo, hi)), w)
        return out


@njit(cache=True)
def weighted_sums(qp, par, q, w):
    """sum_s w_s Lc[l, s, h] (n, H) of a table by reference (qp, par, q as in
    ``exact_values``), each sum in the order of the samples (as ``np.einsum("nsh,s->nh")``
    adds them when H > 1)."""
    n, H = q.shape[0], q.shape[2]
    P = qp.shape[1]
    S = P + q.shape[1]
    out = np.empty((n, H))
    for k in range(n):
        pr = par[k]
        for h in range(H):
            acc = 0.0
            for s in range(S):
                acc += (qp[pr, s, h] if s < P else q[k, s - P, h]) * w[s]
            out[k, h] = acc
    return out
