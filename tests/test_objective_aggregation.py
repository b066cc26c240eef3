"""Hypothesis aggregation of the objective: pure functions checked against plain loops."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cosim.model.objective import aggregate_hypotheses, combine, qos


def plain(V, B, weights, aggregation):
    """Reference: a loop over vehicles and their valid hypotheses."""
    Vj, Bj = [], []
    for j in range(V.shape[0]):
        idx = [r for r in range(V.shape[1]) if weights[j, r] > 0]
        if aggregation == "worst":
            Vj.append(min(V[j, r] for r in idx))
            Bj.append(min(B[j, r] for r in idx))
        else:
            total = sum(weights[j, r] for r in idx)
            Vj.append(sum(weights[j, r] * V[j, r] for r in idx) / total)
            Bj.append(sum(weights[j, r] * B[j, r] for r in idx) / total)
    return np.array(Vj), np.array(Bj)


@settings(max_examples=100, deadline=None)
@given(seed=st.integers(0, 10**6), L=st.integers(1, 6), R=st.integers(1, 5),
       aggregation=st.sampled_from(["worst", "mean"]))
def test_aggregation_matches_plain_loops(seed, L, R, aggregation):
    rng = np.random.default_rng(seed)
    V, B = rng.normal(size=(L, R)), rng.normal(size=(L, R))
    weights = rng.uniform(0.1, 1, (L, R))
    counts = rng.integers(1, R + 1, L)
    for j, n in enumerate(counts):
        weights[j, n:] = 0.0  # padding
    got = aggregate_hypotheses(V, B, weights, aggregation)
    ref = plain(V, B, weights, aggregation)
    assert np.allclose(got[0], ref[0]) and np.allclose(got[1], ref[1])


def test_worst_ignores_padding_and_mean_respects_weights():
    V = np.array([[1.0, -5.0], [2.0, 0.0]])
    B = np.array([[1.0, 9.0], [0.0, 4.0]])
    w = np.array([[1.0, 0.0], [0.25, 0.75]])
    Vj, Bj = aggregate_hypotheses(V, B, w, "worst")
    assert Vj.tolist() == [1.0, 0.0] and Bj.tolist() == [1.0, 0.0]
    Vj, Bj = aggregate_hypotheses(V, B, w, "mean")
    assert Vj.tolist() == [1.0, 0.5] and Bj.tolist() == [1.0, 3.0]
    with pytest.raises(ValueError):
        aggregate_hypotheses(V, B, w, "median")


def test_combine_and_qos():
    seen = np.array([[True, False], [False, False]])
    d = np.array([[20.0, 5.0], [10.0, 50.0]])
    lc = qos(seen, d, c=0.1)
    assert lc.tolist() == [[0.05, -0.1], [-0.1, -0.1]]
    terms = combine(np.array([0.3, -0.2]), np.array([1.0, 2.0]), effort=10.0, beta=0.1, gamma=0.01)
    assert terms.coverage == -0.2 and terms.pairwise == pytest.approx(0.3) and terms.energy == pytest.approx(0.1)
    assert terms.total == pytest.approx(-0.2 + 0.3 - 0.1)


@settings(max_examples=100, deadline=None)
@given(seed=st.integers(0, 10**6), L=st.integers(0, 6), aggregation=st.sampled_from(["worst", "mean"]))
def test_flat_layout_matches_padded_layout(seed, L, aggregation):
    from cosim.model.objective import aggregate_flat

    rng = np.random.default_rng(seed)
    counts = rng.integers(1, 5, L)
    R = int(counts.max(initial=1))
    V, B = rng.normal(size=(3, L, R)), rng.normal(size=(3, L, R))
    weights = rng.uniform(0.1, 1, (L, R)) * (rng.uniform(size=(L, R)) > 0.2)
    weights[:, 0] = 0.5  # every vehicle keeps one valid hypothesis
    for j, n in enumerate(counts):
        weights[j, n:] = 0.0
    flat = [(j, r) for j in range(L) for r in range(counts[j])]
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(int) if L else np.zeros(0, int)
    fv = np.array([[V[k, j, r] for j, r in flat] for k in range(3)]).reshape(3, len(flat))
    fb = np.array([[B[k, j, r] for j, r in flat] for k in range(3)]).reshape(3, len(flat))
    fw = np.array([weights[j, r] for j, r in flat])
    got = aggregate_flat(fv, fb, starts, fw, aggregation)
    ref = aggregate_hypotheses(V, B, weights, aggregation)
    assert np.allclose(got[0], ref[0]) and np.allclose(got[1], ref[1])
