"""Minimum-cost assignment (Hungarian method), small and numpy-only: scipy is not a runtime dependency.

The shortest-augmenting-path form with potentials (Kuhn-Munkres, as in Jonker-Volgenant's
O(n^2 m)); the inner scan over columns is vectorised. At the sizes a tracker meets (tens of
tracks) one call takes well under a millisecond. Tested against ``scipy.optimize`` in tests.
"""

from __future__ import annotations

import numpy as np


def _hungarian_rows_le_cols(cost: np.ndarray) -> np.ndarray:
    """Column (n,) assigned to each row of ``cost`` (n,m), n <= m, minimising the total."""
    n, m = cost.shape
    a = np.zeros((n + 1, m + 1))
    a[1:, 1:] = cost
    u, v = np.zeros(n + 1), np.zeros(m + 1)
    p = np.zeros(m + 1, np.int64)  # p[j]: row matched to column j (1-based, 0 = none)
    way = np.zeros(m + 1, np.int64)
    for i in range(1, n + 1):
        p[0], j0 = i, 0
        minv = np.full(m + 1, np.inf)
        used = np.zeros(m + 1, bool)
        while True:
            used[j0] = True
            i0 = p[j0]
            free = ~used
            cur = a[i0] - u[i0] - v
            better = free & (cur < minv)
            minv[better], way[better] = cur[better], j0
            masked = np.where(free, minv, np.inf)
            j1 = int(np.argmin(masked))
            delta = masked[j1]
            u[p[used]] += delta
            v[used] -= delta
            minv[free] -= delta
            j0 = j1
            if p[j0] == 0:
                break
        while j0:
            j1 = way[j0]
            p[j0] = p[j1]
            j0 = j1
    rows_to_cols = np.zeros(n, np.int64)
    cols = np.flatnonzero(p[1:]) + 1
    rows_to_cols[p[cols] - 1] = cols - 1
    return rows_to_cols


def linear_assignment(cost: np.ndarray, max_cost: float = np.inf) -> np.ndarray:
    """Pairs (K,2) of (row, col) minimising total cost, dropping pairs with cost > ``max_cost``.

    ``cost`` (n,m) may hold ``inf`` for forbidden pairs; those are never returned.
    """
    cost = np.asarray(cost, dtype=np.float64)
    if cost.ndim != 2:
        raise ValueError(f"cost: expected a 2-D (n, m) matrix, got shape {cost.shape}")
    if cost.size == 0:
        return np.zeros((0, 2), np.int64)
    finite = np.isfinite(cost)
    # Forbidden pairs cost more than any allowed assignment in total, so they are used only when unavoidable.
    big = (np.abs(cost[finite]).sum() + 1.0) * 2 if finite.any() else 1.0
    work = np.where(finite, cost, big)
    if work.shape[0] <= work.shape[1]:
        rows = np.arange(work.shape[0])
        cols = _hungarian_rows_le_cols(work)
    else:
        cols = np.arange(work.shape[1])
        rows = _hungarian_rows_le_cols(work.T)
    pairs = np.stack([rows, cols], axis=1)
    ok = finite[rows, cols] & (cost[rows, cols] <= max_cost)
    return pairs[ok]
