"""Plain reference implementations that compiled or optimised code is tested against.

Each is the obviously correct version, written for reading, not speed; the tests
compare the package's fast paths with them.
"""

from __future__ import annotations

import numpy as np

from cosim.model.objective import combine


def min_clearance_reference(terrain, a, b, chunk: int = 8192) -> np.ndarray:
    """``min_clearance`` in plain numpy (the reference the compiled kernel is tested against)."""
    a = np.asarray(a, dtype=float).reshape(-1, 3)
    b = np.asarray(b, dtype=float).reshape(-1, 3)
    out = np.empty(len(a))
    for s in range(0, len(a), chunk):
        out[s:s + chunk] = _min_clearance_block(terrain, a[s:s + chunk], b[s:s + chunk])
    return out



def _min_clearance_block(terrain, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ny, nx = terrain.heights.shape
    gax = (a[:, 0] - terrain.x0) / terrain.dx
    gay = (a[:, 1] - terrain.y0) / terrain.dy
    gbx = (b[:, 0] - terrain.x0) / terrain.dx
    gby = (b[:, 1] - terrain.y0) / terrain.dy
    cuts = [np.zeros((len(a), 1)), np.ones((len(a), 1))]
    for ga, gb in ((gax, gbx), (gay, gby)):
        n = np.abs(np.floor(gb) - np.floor(ga)).astype(np.intp)
        n_max = int(n.max(initial=0))
        if n_max == 0:
            continue
        k = np.arange(1, n_max + 1)[None, :]
        up = gb > ga
        lines = np.where(up[:, None], np.floor(ga)[:, None] + k, np.ceil(ga)[:, None] - k)
        span = gb - ga
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (lines - ga[:, None]) / span[:, None]
        t = np.where((k <= n[:, None]) & (t > 0) & (t < 1), t, 1.0)
        cuts.append(t)
    t = np.sort(np.concatenate(cuts, axis=1), axis=1)
    t0, t1 = t[:, :-1], t[:, 1:]
    tm = 0.5 * (t0 + t1)
    qx = (gbx - gax)[:, None]
    qy = (gby - gay)[:, None]
    i, j = terrain._cell(gax[:, None] + qx * tm, gay[:, None] + qy * tm)
    h = terrain.heights
    A = h[j, i]
    B = h[j, i + 1] - A
    C = h[j + 1, i] - A
    D = h[j + 1, i + 1] - h[j, i + 1] - h[j + 1, i] + A
    px = gax[:, None] - i
    py = gay[:, None] - j
    dz = (b[:, 2] - a[:, 2])[:, None]
    c0 = a[:, 2][:, None] - (A + B * px + C * py + D * px * py)
    c1 = dz - (B * qx + C * qy + D * (px * qy + py * qx))
    c2 = -D * qx * qy
    f0 = c0 + c1 * t0 + c2 * t0 * t0
    f1 = c0 + c1 * t1 + c2 * t1 * t1
    piece_min = np.minimum(f0, f1)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        tv = -c1 / (2 * c2)
        interior = (c2 > 0) & (tv > t0) & (tv < t1)
        fv = c0 + c1 * tv + c2 * tv * tv
    piece_min = np.where(interior, np.minimum(piece_min, fv), piece_min)
    result = piece_min.min(axis=1)
    inside = terrain.contains(a[:, 0], a[:, 1]) & terrain.contains(b[:, 0], b[:, 1])
    return np.where(inside, result, -np.inf)



def search_values_reference(search, assignment: list, m: int, cands: np.ndarray) -> np.ndarray:
    """``values`` in plain numpy (the definition the kernels are tested against).

    Three valid bounds, the smallest is kept (each term of (7) is non-decreasing
    in every QoS value, and the aggregations are monotone):
    (a) the free UAVs' QoS replaced by their elementwise maxima, efforts by minima;
    (b) max(a, b) <= b + (a + c)^+ for b >= -c, so each vehicle's term is at most
        what one free UAV f alone achieves for it, plus the most the other free
        UAVs could add on top of any view (their largest sum of (q + c)^+), plus what
        the fixed UAVs add;
    (c) min_r (x_r + y_r) <= min_r x_r + max_r y_r: the free UAVs' pairwise terms
        and efforts bounded together, per UAV.
    """
    trees = search.trees
    S, H = trees[0].leaf_qos.shape[1:]
    fixed = [(i, leaf) for i, leaf in enumerate(assignment) if i != m and leaf is not None]
    free = [i for i, leaf in enumerate(assignment) if i != m and leaf is None]
    if not free:
        return search.exact(fixed, m, cands)
    q_own = trees[m].leaf_qos.full(cands)                                   # (M, S, H)
    b_own = search.pairwise[m][cands]
    e_own = trees[m].leaf_effort[cands]
    for i, leaf in fixed:
        q_own = np.maximum(q_own, trees[i].leaf_qos.row(leaf))
        b_own = b_own + search.pairwise[i][leaf]
        e_own = e_own + trees[i].leaf_effort[leaf]
    q = q_own
    B = b_own
    e = e_own
    for i in free:
        q = np.maximum(q, search.q_max[i])
        B = B + search.b_max[i]
        e = e + search.e_min[i]
    V = np.einsum("msh,s->mh", q, search.w)
    Vj, Bj = search.per_vehicle(V, B)
    if free and Vj.shape[-1]:                                          # bound (b)
        gain = np.einsum("msh,s->mh", np.maximum(q_own + search.c, 0.0), search.w)
        extra = search.best_per_vehicle(gain) if search.agg == "worst" else search.per_vehicle(gain, gain)[0]
        # one free UAV f alone, the others' most possible gains on top of it
        gains = sum(search.gain_max[i] for i in free)
        alone = np.min([search.alone[f] + gains - search.gain_max[f] for f in free], axis=0)
        Vj = np.minimum(Vj, alone + extra)
    value = combine(Vj, Bj, e, search.beta, search.gamma).total
    if free:                                                           # bound (c)
        _, Bj_own = search.per_vehicle(V, b_own)
        cover = Vj.min(axis=-1) if Vj.shape[-1] else np.zeros(len(cands))
        other = cover + search.beta * Bj_own.sum(axis=-1) - search.gamma * e_own + sum(search.own_max[i] for i in free)
        value = np.minimum(value, other)
    return value



def numpy_tree_builder():
    """``TreeBuilder`` with its level grown by the plain numpy definition (the code the
    compiled ``grow.grow_level`` replaced): steps, (2), (4) by the compiled piece check,
    QoS by ``builder.node_qos`` (distinct observers, ``Terrain.line_of_sight``), and the
    filter (a ``NodeBound`` called as the numpy bound) on the children that keep (2)."""
    from cosim.model.uav import Control, UavState, altitude_ok, step
    from cosim.planners.mpc.hypotheses import node_qos
    from cosim.planners.mpc.tree.builder import TreeBuilder

    class NumpyTreeBuilder(TreeBuilder):
        def _children(self, parents, node_filter):
            sc, terrain, targets = self.problem, self.terrain, self.targets
            h, sps = sc.planner.h, sc.planner.samples_per_step
            k = self.level
            b = len(self.controls.v)
            rep = np.repeat(parents, b)
            ctl_idx = np.tile(np.arange(b), len(parents))
            e4 = self.ends4[rep]
            src = UavState(e4[:, 0], e4[:, 1], e4[:, 2], e4[:, 3])
            ctl = self.controls[ctl_idx]
            ends = step(src, ctl, h)
            alt = altitude_ok(ends, sc.constraints)
            self.expanded += len(rep)
            turning = np.zeros(len(rep), dtype=bool)  # left out first, counted as cut by the bound
            if (self.drop_hovering_turns and getattr(node_filter, "bound_terms", None) is not None
                    and k == sc.planner.N - 1):
                v, om = self.controls.v[self.path], self.controls.omega[self.path]  # (n, k)
                # a parent's last inputs that hover (v = 0) turn somewhere
                hovering_run = np.cumprod(v[:, ::-1] == 0, axis=1).astype(bool)
                run_turns = (hovering_run & (om[:, ::-1] != 0)).any(axis=1)
                turning = (ctl.v == 0) & ((ctl.omega != 0) | run_turns[rep])
            self.pruned_bound += int(turning.sum())
            self.pruned_altitude += int((~alt & ~turning).sum())
            keep = np.flatnonzero(alt & ~turning)
            if node_filter is None:
                keep = keep[self._clear_of_terrain(src[keep], ctl[keep])]
            src, ctl, ends = src[keep], ctl[keep], ends[keep]
            q = np.empty((len(keep), sps, targets.count))
            for s, off in enumerate(h * np.arange(1, sps + 1) / sps):
                pos = step(src, ctl, off).position() if s < sps - 1 else ends.position()
                q[:, s] = node_qos(pos, targets.sample(k * sps + s, terrain), terrain, sc.cone_angle, sc.objective.c,
                                   sc.line_of_sight)
            rows = rep[keep]
            qos = np.concatenate([self.qos.own[rows], q], axis=1)
            effort = self.effort[rows] + h * ctl.effort()
            path = np.concatenate([self.path[rows], ctl_idx[keep, None]], axis=1)
            if node_filter is not None and len(keep):
                cost = sc.objective.gamma * effort
                terminal = self.terminal_bound(ends, k + 1)
                if terminal is not None:
                    cost = cost + terminal
                alive = np.flatnonzero(node_filter(k, qos, cost, ends, path))
                self.pruned_bound += len(keep) - len(alive)
                alive = alive[self._clear_of_terrain(src[alive], ctl[alive])]
                src, ctl, ends, rows = src[alive], ctl[alive], ends[alive], rows[alive]
                qos, q, effort, path = qos[alive], q[alive], effort[alive], path[alive]
            four = lambda s: np.column_stack([s.x, s.y, s.z, s.heading])  # noqa: E731
            # the last level's children hold their own piece's QoS (``qos_table.QosTable``)
            return (four(src), np.column_stack([ctl.v, ctl.omega, ctl.u]), four(ends), rows,
                    q if self._own_only() else qos, effort, path,
                    np.zeros((0, 0, targets.count)))

    return NumpyTreeBuilder, Control
