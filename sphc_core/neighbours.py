"""Exact neighbour search for particles of varying smoothing length.

``find_neighbours`` searches from scratch; ``SkinNeighbourSearch`` (what the simulation
uses) keeps candidate lists with a skin and filters them to the same exact lists every step.

Pair criterion (symmetric in i and j): particle j != i is a neighbour of particle i iff

    |x_i - x_j| < support * (h_i + h_j) / 2,

evaluated in float64 as ``r2 < t * t`` with ``r2 = sum_d (x_i[d] - x_j[d])**2`` (summed in
order d = 0, 1, 2) and ``t = (0.5 * support) * (h_i + h_j)``. The brute-force reference
below evaluates exactly the same expression, so the two agree bit for bit, also for pairs
that sit exactly on the support boundary.

Algorithm (SPHC used an octree; this is the same idea as a balanced k-d tree):

1. **Build.** The active particles are copied in tree order into ``xs`` (3, N) (unused
   dimensions are zero, which adds exact zeros to ``r2``) and ``hs`` (N,). Each node is a
   contiguous range of that order. Nodes are split at the median (quickselect) along the
   longest side of their cell, so the tree is complete and implicit: node k has children
   2k+1 and 2k+2, the leaves hold ``ceil(N / 2**depth) <= leaf_size`` particles. Every
   node stores the tight bounding box of its points and the largest h among them. The
   top 4 levels are split serially, the 16 subtrees below them in parallel.
2. **Query**, in parallel over leaves (each leaf owns its particles' outputs: gather form,
   no write races). A leaf A walks the tree once for all its particles; node B is skipped
   when the gap between the two boxes is at least ``0.5 * support * (hmax_A + hmax_B)``,
   and a particle i of A skips a leaf B when its distance to B's box is at least
   ``0.5 * support * (h_i + hmax_B)``. Box distances never exceed point distances in
   floating point either (rounding is monotonic), so pruning is conservative and the
   search stays exact. Because every node carries its own hmax, a region of small
   particles is never searched with the reach of the largest particle in the problem,
   which is what makes a single uniform grid slow when h varies by 10x.
3. **Count, then fill** (no growing lists anywhere). Pass 1 counts the leaves near each
   leaf (tree walk only, cheap). Pass 2 walks again, stores those leaves and tests every
   candidate pair once, keeping the result as one 64-bit mask per (particle, near leaf)
   and the neighbour count per particle; prefix sums give the CSR offsets. Last, a
   serial CSR transpose reads the masks and writes the lists by original index, each
   sorted ascending without any sorting, so the result does not depend on the tree, the
   leaf size or the thread count.

Cost: build O(N log N), query O(N (log N + candidates)), memory: see
``NeighbourList.nbytes`` and ``docs/performance.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# numba's own count-trailing-zeros intrinsic (one instruction); "unsafe" only in that
# it is undefined for 0, which is never passed
from numba.cpython.unsafe.numbers import trailing_zeros

from sphc_core.jit import njit, njit_parallel, prange

__all__ = [
    "DEFAULT_LEAF_SIZE",
    "PARALLEL_MIN_PARTICLES",
    "NeighbourList",
    "SkinNeighbourSearch",
    "brute_force_neighbours",
    "find_neighbours",
]

#: particles per tree leaf (at most); tuned with benchmarks/bench_neighbours.py
DEFAULT_LEAF_SIZE = 32

#: below this many active particles the kernels run serially: a parallel region costs
#: tens of microseconds on an idle machine, and milliseconds when the cores are shared
PARALLEL_MIN_PARTICLES = 2000

#: a leaf's neighbours of one particle are a 64-bit mask
_MAX_LEAF_SIZE = 64

#: tree coordinates are always stored with 3 components (zero padded) so the hot loops
#: have a fixed, unrolled shape for 1-, 2- and 3-D problems
_TREE_DIM = 3


@dataclass(frozen=True, eq=False, slots=True)
class NeighbourList:
    """Neighbour lists of N particles in CSR (compressed sparse row) gather form.

    The neighbours of particle i are ``indices[offsets[i]:offsets[i + 1]]``, sorted
    ascending, without i itself. Every pair appears twice (in i's and in j's list).

    Attributes:
        offsets: (N + 1,) int64, ``offsets[0] == 0``, non-decreasing.
        indices: (M,) int32 (int64 when N >= 2**31), particle indices into the arrays
            the search was given.
    """

    offsets: np.ndarray
    indices: np.ndarray

    @property
    def n_particles(self) -> int:
        """N, the number of particles (active or not) the lists are for."""
        return self.offsets.shape[0] - 1

    @property
    def n_entries(self) -> int:
        """M = total length of all lists = 2 x the number of distinct pairs."""
        return int(self.indices.shape[0])

    @property
    def n_pairs(self) -> int:
        """Number of distinct unordered pairs {i, j}."""
        return self.n_entries // 2

    @property
    def counts(self) -> np.ndarray:
        """(N,) int64, the number of neighbours of each particle."""
        return np.diff(self.offsets)

    @property
    def nbytes(self) -> int:
        """Bytes held by ``offsets`` and ``indices``."""
        return int(self.offsets.nbytes + self.indices.nbytes)

    def neighbours_of(self, i: int) -> np.ndarray:
        """The sorted neighbour indices of particle ``i`` (a read-only view)."""
        return self.indices[self.offsets[i] : self.offsets[i + 1]]

    def row_indices(self) -> np.ndarray:
        """(M,) int64, the particle i that owns each entry of ``indices`` (COO rows)."""
        return np.repeat(np.arange(self.n_particles, dtype=np.int64), self.counts)


# --------------------------------------------------------------------------------------
# input checking shared by the tree search and the brute-force reference
# --------------------------------------------------------------------------------------


def _validated(x, h, support, active):
    """Return (x (N, dim) float64, h (N,) float64, support float, active (N,) bool)."""
    x = np.asarray(x, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] not in (1, 2, 3):
        raise ValueError(f"x must have shape (N, dim) with dim 1, 2 or 3, got {x.shape}")
    n = x.shape[0]
    h = np.asarray(h, dtype=np.float64)
    if h.shape != (n,):
        raise ValueError(f"h must have shape ({n},) like x, got {h.shape}")
    support = float(support)
    if not (np.isfinite(support) and support > 0.0):
        raise ValueError(f"support must be a positive finite number, got {support}")
    if active is None:
        active = np.ones(n, dtype=np.bool_)
        x_active, h_active = x, h
    else:
        active = np.asarray(active)
        if active.shape != (n,) or active.dtype != np.bool_:
            raise ValueError(f"active must be a bool array of shape ({n},)")
        # inactive particles are ignored, whatever they hold
        x_active, h_active = x[active], h[active]
    if not np.all(np.isfinite(x_active)):
        raise ValueError("x of an active particle is not finite")
    if not np.all(np.isfinite(h_active)) or np.any(h_active < 0.0):
        raise ValueError("h of an active particle is not finite or < 0")
    return x, h, support, active


def _index_dtype(n: int):
    return np.int32 if n < 2**31 else np.int64


def _empty_lists(n: int) -> NeighbourList:
    return _frozen(np.zeros(n + 1, dtype=np.int64), np.zeros(0, dtype=_index_dtype(n)))


def _frozen(offsets: np.ndarray, indices: np.ndarray) -> NeighbourList:
    offsets.setflags(write=False)
    indices.setflags(write=False)
    return NeighbourList(offsets=offsets, indices=indices)


# --------------------------------------------------------------------------------------
# tree build
# --------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False, slots=True)
class _Tree:
    """A complete binary k-d tree over the active particles (all arrays in tree order).

    Attributes:
        xs: (3, n) float64 [m], positions (one row per axis, so the pair loops read
            contiguous memory), zero padded beyond ``dim``.
        hs: (n,) float64 [m], smoothing lengths.
        perm: (n,) int64, original particle index of each tree slot.
        node_start, node_end: (n_nodes,) int64, range of tree slots of each node.
        box_lo, box_hi: (n_nodes, 3) float64 [m], tight bounding box of each node.
        node_hmax: (n_nodes,) float64 [m], largest h in each node.
        depth: levels below the root; the leaves are nodes 2**depth - 1 ... n_nodes - 1.
    """

    xs: np.ndarray
    hs: np.ndarray
    perm: np.ndarray
    node_start: np.ndarray
    node_end: np.ndarray
    box_lo: np.ndarray
    box_hi: np.ndarray
    node_hmax: np.ndarray
    depth: int

    @property
    def nbytes(self) -> int:
        arrays = (self.xs, self.hs, self.perm, self.node_start, self.node_end, self.box_lo,
                  self.box_hi, self.node_hmax)
        return int(sum(a.nbytes for a in arrays))


def _tree_depth(n: int, leaf_size: int) -> int:
    """Smallest depth whose leaves hold at most ``leaf_size`` of ``n`` particles
    (recursive halving makes leaves ``floor`` or ``ceil`` of n / 2**depth)."""
    depth = 0
    while -(-n // (1 << depth)) > leaf_size:
        depth += 1
    return depth


@njit
def _fill_node_ranges(node_start, node_end, n):
    """Ranges of the implicit complete tree: node k splits at its middle slot into
    children 2k+1 (lower half) and 2k+2 (upper half)."""
    node_start[0] = 0
    node_end[0] = n
    n_internal = (node_start.shape[0] - 1) // 2
    for k in range(n_internal):
        mid = node_start[k] + (node_end[k] - node_start[k]) // 2
        node_start[2 * k + 1] = node_start[k]
        node_end[2 * k + 1] = mid
        node_start[2 * k + 2] = mid
        node_end[2 * k + 2] = node_end[k]


@njit
def _swap_slots(xs, hs, perm, a, b):
    for d in range(xs.shape[0]):
        tmp = xs[d, a]
        xs[d, a] = xs[d, b]
        xs[d, b] = tmp
    tmp_h = hs[a]
    hs[a] = hs[b]
    hs[b] = tmp_h
    tmp_p = perm[a]
    perm[a] = perm[b]
    perm[b] = tmp_p


@njit
def _select_median(xs, hs, perm, start, end, k, d):
    """Reorder slots [start, end) so that slot k holds the value it would hold if sorted
    by coordinate d, with no larger value before it and no smaller one after it.

    Hoare-partition quickselect (Wirth's scheme) with a median-of-three pivot: stays
    O(n) on sorted input and on many equal keys (coincident particles)."""
    left = start
    right = end - 1
    while left < right:
        a = xs[d, left]
        b = xs[d, left + (right - left) // 2]
        c = xs[d, right]
        # median of three
        if a > b:
            a, b = b, a
        if b > c:
            b = c
        pivot = a if a > b else b
        i = left
        j = right
        while i <= j:
            # both scans stop at a value equal to the pivot, which exists in the range,
            # so they cannot run out of [left, right]
            while xs[d, i] < pivot:
                i += 1
            while xs[d, j] > pivot:
                j -= 1
            if i <= j:
                _swap_slots(xs, hs, perm, i, j)
                i += 1
                j -= 1
        if j < k:
            left = i
        if k < i:
            right = j


@njit
def _split_node(xs, hs, perm, node_start, node_end, box_lo, box_hi, k):
    """Median split of node k along the longest side of its cell, and the cells of its
    two children (the cell cut at the median).

    While splitting, ``box_lo`` / ``box_hi`` hold cells: the root's is the bounding box
    of all points, a child's is its parent's cut at the parent's median. Choosing the
    axis from the cell instead of from the points saves a pass over the points per level
    (the build is memory bound at large N); the tight boxes that the query needs are
    computed afterwards, from the leaves up, over the same arrays.
    """
    start = node_start[k]
    end = node_end[k]
    left = 2 * k + 1
    right = 2 * k + 2
    best_dim = 0
    best_side = -1.0
    for d in range(xs.shape[0]):
        side = box_hi[k, d] - box_lo[k, d]
        if side > best_side:
            best_side = side
            best_dim = d
        box_lo[left, d] = box_lo[k, d]
        box_hi[left, d] = box_hi[k, d]
        box_lo[right, d] = box_lo[k, d]
        box_hi[right, d] = box_hi[k, d]
    # a cell of zero size holds coincident points: any split is as good as the median
    if end - start >= 2 and best_side > 0.0:
        mid = start + (end - start) // 2
        _select_median(xs, hs, perm, start, end, mid, best_dim)
        box_hi[left, best_dim] = xs[best_dim, mid]
        box_lo[right, best_dim] = xs[best_dim, mid]


@njit
def _bound_leaf(xs, hs, node_start, node_end, box_lo, box_hi, node_hmax, k):
    for d in range(xs.shape[0]):
        box_lo[k, d] = np.inf
        box_hi[k, d] = -np.inf
    hmax = 0.0
    for s in range(node_start[k], node_end[k]):
        for d in range(xs.shape[0]):
            v = xs[d, s]
            if v < box_lo[k, d]:
                box_lo[k, d] = v
            if v > box_hi[k, d]:
                box_hi[k, d] = v
        if hs[s] > hmax:
            hmax = hs[s]
    node_hmax[k] = hmax


@njit
def _bound_from_children(box_lo, box_hi, node_hmax, k):
    left = 2 * k + 1
    right = 2 * k + 2
    for d in range(box_lo.shape[1]):
        box_lo[k, d] = min(box_lo[left, d], box_lo[right, d])
        box_hi[k, d] = max(box_hi[left, d], box_hi[right, d])
    node_hmax[k] = max(node_hmax[left], node_hmax[right])


@njit
def _split_top_levels(xs, hs, perm, node_start, node_end, box_lo, box_hi, top_level):
    """Median splits of the levels above ``top_level``. Serial: a few passes over the
    particles, cheaper than a parallel region per level for all but huge N."""
    for k in range((1 << top_level) - 1):
        _split_node(xs, hs, perm, node_start, node_end, box_lo, box_hi, k)


@njit
def _build_subtree(xs, hs, perm, node_start, node_end, box_lo, box_hi, node_hmax, root,
                   below):
    """Split every node of the ``below`` levels under ``root`` level by level, then bound
    them from the leaves up. The subtree owns the slots of ``root``: subtrees can be
    built concurrently."""
    # the descendants of node r, m levels down, are (r + 1) * 2**m - 1 + [0, 2**m)
    for m in range(below):
        first = (root + 1) * (1 << m) - 1
        for k in range(first, first + (1 << m)):
            _split_node(xs, hs, perm, node_start, node_end, box_lo, box_hi, k)
    first = (root + 1) * (1 << below) - 1
    for k in range(first, first + (1 << below)):
        _bound_leaf(xs, hs, node_start, node_end, box_lo, box_hi, node_hmax, k)
    for m in range(below - 1, -1, -1):
        first = (root + 1) * (1 << m) - 1
        for k in range(first, first + (1 << m)):
            _bound_from_children(box_lo, box_hi, node_hmax, k)


@njit_parallel
def _build_subtrees_parallel(xs, hs, perm, node_start, node_end, box_lo, box_hi, node_hmax,
                             top_level, depth):
    """All subtrees rooted at level ``top_level``, in parallel (one parallel region, not
    one per level: between levels the threads would wait for each other)."""
    first_root = (1 << top_level) - 1
    for q in prange(1 << top_level):
        _build_subtree(xs, hs, perm, node_start, node_end, box_lo, box_hi, node_hmax,
                       first_root + q, depth - top_level)


@njit
def _build_subtrees_serial(xs, hs, perm, node_start, node_end, box_lo, box_hi, node_hmax,
                           top_level, depth):
    first_root = (1 << top_level) - 1
    for q in range(1 << top_level):
        _build_subtree(xs, hs, perm, node_start, node_end, box_lo, box_hi, node_hmax,
                       first_root + q, depth - top_level)


@njit
def _bound_top_levels(box_lo, box_hi, node_hmax, top_level):
    for k in range((1 << top_level) - 2, -1, -1):
        _bound_from_children(box_lo, box_hi, node_hmax, k)


#: subtrees built in parallel (2**this); enough to balance a few threads
_TOP_LEVEL = 4


def _build_tree(x: np.ndarray, h: np.ndarray, active: np.ndarray, leaf_size: int,
                parallel: bool) -> _Tree:
    """k-d tree over the active particles of validated ``x`` (N, dim) and ``h`` (N,)."""
    perm = np.flatnonzero(active).astype(np.int64)
    n = perm.shape[0]
    xs = np.zeros((_TREE_DIM, n), dtype=np.float64)
    xs[: x.shape[1]] = x[perm].T
    hs = np.ascontiguousarray(h[perm])
    depth = _tree_depth(n, leaf_size)
    top_level = min(depth, _TOP_LEVEL)
    n_nodes = (1 << (depth + 1)) - 1
    node_start = np.empty(n_nodes, dtype=np.int64)
    node_end = np.empty(n_nodes, dtype=np.int64)
    box_lo = np.empty((n_nodes, _TREE_DIM), dtype=np.float64)
    box_hi = np.empty((n_nodes, _TREE_DIM), dtype=np.float64)
    node_hmax = np.empty(n_nodes, dtype=np.float64)
    _fill_node_ranges(node_start, node_end, n)
    # the root's cell; _split_node derives the others
    box_lo[0] = xs.min(axis=1)
    box_hi[0] = xs.max(axis=1)
    _split_top_levels(xs, hs, perm, node_start, node_end, box_lo, box_hi, top_level)
    build_subtrees = _build_subtrees_parallel if parallel else _build_subtrees_serial
    build_subtrees(xs, hs, perm, node_start, node_end, box_lo, box_hi, node_hmax, top_level,
                   depth)
    _bound_top_levels(box_lo, box_hi, node_hmax, top_level)
    return _Tree(xs, hs, perm, node_start, node_end, box_lo, box_hi, node_hmax, depth)


# --------------------------------------------------------------------------------------
# query
# --------------------------------------------------------------------------------------


@njit
def _leaves_near(leaf_a, node_start, node_end, box_lo, box_hi, node_hmax, depth,
                 half_support, stack, near):
    """Leaves B (in depth-first order) whose box comes closer to leaf A's box than
    ``0.5 * support * (hmax_A + hmax_B)``.

    Writes them to ``near`` if it is long enough (pass ``near`` of length 0 to count
    only) and returns how many there are. ``stack``: (depth + 2,) int64 scratch.
    """
    first_leaf = (1 << depth) - 1
    a_lo0 = box_lo[leaf_a, 0]
    a_lo1 = box_lo[leaf_a, 1]
    a_lo2 = box_lo[leaf_a, 2]
    a_hi0 = box_hi[leaf_a, 0]
    a_hi1 = box_hi[leaf_a, 1]
    a_hi2 = box_hi[leaf_a, 2]
    a_hmax = node_hmax[leaf_a]
    store = near.shape[0] > 0
    n_near = 0
    # pushing both children keeps at most depth + 1 entries on the stack
    stack[0] = 0
    n_stack = 1
    while n_stack > 0:
        n_stack -= 1
        node_b = stack[n_stack]
        if node_end[node_b] == node_start[node_b]:
            continue
        # box-to-box gap, per axis, squared and summed
        g0 = max(box_lo[node_b, 0] - a_hi0, a_lo0 - box_hi[node_b, 0], 0.0)
        g1 = max(box_lo[node_b, 1] - a_hi1, a_lo1 - box_hi[node_b, 1], 0.0)
        g2 = max(box_lo[node_b, 2] - a_hi2, a_lo2 - box_hi[node_b, 2], 0.0)
        reach = half_support * (a_hmax + node_hmax[node_b])
        if g0 * g0 + g1 * g1 + g2 * g2 >= reach * reach:
            continue
        if node_b < first_leaf:
            # right child below the left one, so the left subtree is walked first
            stack[n_stack] = 2 * node_b + 2
            stack[n_stack + 1] = 2 * node_b + 1
            n_stack += 2
        else:
            if store:
                near[n_near] = node_b
            n_near += 1
    return n_near


@njit_parallel
def _count_leaves_near_parallel(node_start, node_end, box_lo, box_hi, node_hmax, depth,
                                half_support, n_near):
    """(n_leaves,) ``n_near[q]``: number of leaves near leaf q (first pass)."""
    first_leaf = (1 << depth) - 1
    no_store = np.empty(0, dtype=np.int64)
    for q in prange(1 << depth):
        stack = np.empty(depth + 2, dtype=np.int64)
        n_near[q] = _leaves_near(first_leaf + q, node_start, node_end, box_lo, box_hi,
                                 node_hmax, depth, half_support, stack, no_store)


@njit
def _count_leaves_near_serial(node_start, node_end, box_lo, box_hi, node_hmax, depth,
                              half_support, n_near):
    first_leaf = (1 << depth) - 1
    no_store = np.empty(0, dtype=np.int64)
    stack = np.empty(depth + 2, dtype=np.int64)
    for q in range(1 << depth):
        n_near[q] = _leaves_near(first_leaf + q, node_start, node_end, box_lo, box_hi,
                                 node_hmax, depth, half_support, stack, no_store)


@njit
def _pair_masks_of_leaf(q, xs, hs, node_start, node_end, box_lo, box_hi, node_hmax, depth,
                        half_support, near_offsets, near, mask_offsets, masks, slot_counts):
    """Second pass for leaf q (= node A); it writes only its own outputs.

    For leaf q: ``near[near_offsets[q]:near_offsets[q + 1]]`` = its near leaves B, and
    for the k-th of them and the particle in slot ``node_start[A] + ia``,
    ``masks[mask_offsets[q] + k * n_A + ia]`` has bit b set iff slot
    ``node_start[B] + b`` is a neighbour (``masks`` is uint32 when no leaf holds more
    than 32 particles, else uint64). ``slot_counts[s]``: neighbours of slot s.
    Every pair is tested exactly once per direction; the lists are later read from the
    masks, so no distance is computed twice.
    """
    x0 = xs[0]
    x1 = xs[1]
    x2 = xs[2]
    first_leaf = (1 << depth) - 1
    leaf_a = first_leaf + q
    a_start = node_start[leaf_a]
    n_a = node_end[leaf_a] - a_start
    stack = np.empty(depth + 2, dtype=np.int64)
    my_near = near[near_offsets[q] : near_offsets[q + 1]]
    _leaves_near(leaf_a, node_start, node_end, box_lo, box_hi, node_hmax, depth,
                 half_support, stack, my_near)
    found = np.zeros(n_a, dtype=np.int64)
    mask_at = mask_offsets[q]
    for k in range(my_near.shape[0]):
        node_b = my_near[k]
        b_start = node_start[node_b]
        b_end = node_end[node_b]
        b_lo0 = box_lo[node_b, 0]
        b_lo1 = box_lo[node_b, 1]
        b_lo2 = box_lo[node_b, 2]
        b_hi0 = box_hi[node_b, 0]
        b_hi1 = box_hi[node_b, 1]
        b_hi2 = box_hi[node_b, 2]
        b_hmax = node_hmax[node_b]
        for ia in range(n_a):
            i = a_start + ia
            xi0 = x0[i]
            xi1 = x1[i]
            xi2 = x2[i]
            h_i = hs[i]
            # particle-to-box distance: skips most of the far side of a near leaf
            p0 = max(b_lo0 - xi0, xi0 - b_hi0, 0.0)
            p1 = max(b_lo1 - xi1, xi1 - b_hi1, 0.0)
            p2 = max(b_lo2 - xi2, xi2 - b_hi2, 0.0)
            reach_i = half_support * (h_i + b_hmax)
            mask = np.uint64(0)
            if p0 * p0 + p1 * p1 + p2 * p2 < reach_i * reach_i:
                n_found = 0
                for j in range(b_start, b_end):
                    # same expression, same order as brute_force_neighbours
                    d0 = xi0 - x0[j]
                    d1 = xi1 - x1[j]
                    d2 = xi2 - x2[j]
                    r2 = d0 * d0 + d1 * d1 + d2 * d2
                    t = half_support * (h_i + hs[j])
                    hit = (r2 < t * t) & (j != i)
                    mask |= np.uint64(hit) << np.uint64(j - b_start)
                    n_found += hit
                found[ia] += n_found
            masks[mask_at + k * n_a + ia] = mask
    for ia in range(n_a):
        slot_counts[a_start + ia] = found[ia]


@njit_parallel
def _pair_masks_parallel(xs, hs, node_start, node_end, box_lo, box_hi, node_hmax, depth,
                         half_support, near_offsets, near, mask_offsets, masks, slot_counts):
    for q in prange(1 << depth):
        _pair_masks_of_leaf(q, xs, hs, node_start, node_end, box_lo, box_hi, node_hmax,
                            depth, half_support, near_offsets, near, mask_offsets, masks,
                            slot_counts)


@njit
def _pair_masks_serial(xs, hs, node_start, node_end, box_lo, box_hi, node_hmax, depth,
                       half_support, near_offsets, near, mask_offsets, masks, slot_counts):
    for q in range(1 << depth):
        _pair_masks_of_leaf(q, xs, hs, node_start, node_end, box_lo, box_hi, node_hmax,
                            depth, half_support, near_offsets, near, mask_offsets, masks,
                            slot_counts)


@njit
def _lists_from_masks(slot_of, leaf_of_slot, node_start, node_end, depth, near_offsets, near,
                      mask_offsets, masks, perm, offsets, indices):
    """Write the CSR lists by original index, each sorted ascending, from the pair
    masks. Returns False if the relation was not symmetric (never expected).

    This is a CSR transpose: owners i are visited in ascending order and appended to
    the rows of their neighbours j, so every row comes out sorted without sorting;
    because the pair relation is symmetric, row j is exactly the neighbour list of j.
    Serial, O(N + M); sorting every list instead costs several times more.
    """
    n = slot_of.shape[0]
    first_leaf = (1 << depth) - 1
    write_at = offsets[:-1].copy()
    for i in range(n):
        s = slot_of[i]
        if s < 0:
            continue
        q = leaf_of_slot[s]
        a_start = node_start[first_leaf + q]
        n_a = node_end[first_leaf + q] - a_start
        ia = s - a_start
        for k in range(near_offsets[q + 1] - near_offsets[q]):
            mask = np.uint64(masks[mask_offsets[q] + k * n_a + ia])
            b_start = node_start[near[near_offsets[q] + k]]
            while mask != np.uint64(0):
                j = perm[b_start + np.int64(trailing_zeros(mask))]
                indices[write_at[j]] = i
                write_at[j] += 1
                mask &= mask - np.uint64(1)
    for j in range(n):
        if write_at[j] != offsets[j + 1]:
            return False
    return True


@njit
def _leaf_of_slot(node_start, node_end, depth, leaf_of):
    first_leaf = (1 << depth) - 1
    for q in range(1 << depth):
        for s in range(node_start[first_leaf + q], node_end[first_leaf + q]):
            leaf_of[s] = q


def _query_tree(tree: _Tree, n: int, support: float, parallel: bool) -> NeighbourList:
    """Neighbour lists of all ``n`` particles (inactive ones get empty lists)."""
    half_support = 0.5 * support
    n_slots = tree.perm.shape[0]
    n_leaves = 1 << tree.depth
    first_leaf = n_leaves - 1
    geometry = (tree.node_start, tree.node_end, tree.box_lo, tree.box_hi, tree.node_hmax,
                tree.depth, half_support)
    # pass 1: how many leaves are near each leaf
    n_near = np.empty(n_leaves, dtype=np.int64)
    count_leaves_near = _count_leaves_near_parallel if parallel else _count_leaves_near_serial
    count_leaves_near(*geometry, n_near)
    near_offsets = np.zeros(n_leaves + 1, dtype=np.int64)
    np.cumsum(n_near, out=near_offsets[1:])
    leaf_sizes = tree.node_end[first_leaf:] - tree.node_start[first_leaf:]
    mask_offsets = np.zeros(n_leaves + 1, dtype=np.int64)
    np.cumsum(n_near * leaf_sizes, out=mask_offsets[1:])
    # pass 2: near leaves and a bit mask of neighbours per (particle, near leaf)
    near = np.empty(int(near_offsets[-1]), dtype=np.int64)
    # 32-bit masks halve their memory whenever the leaves allow (the default leaf size)
    mask_dtype = np.uint32 if leaf_sizes.max(initial=0) <= 32 else np.uint64
    masks = np.empty(int(mask_offsets[-1]), dtype=mask_dtype)
    slot_counts = np.empty(n_slots, dtype=np.int64)
    pair_masks = _pair_masks_parallel if parallel else _pair_masks_serial
    pair_masks(tree.xs, tree.hs, *geometry, near_offsets, near, mask_offsets, masks, slot_counts)
    # CSR offsets by original index, then the lists
    counts = np.zeros(n, dtype=np.int64)
    counts[tree.perm] = slot_counts
    offsets = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(counts, out=offsets[1:])
    slot_of = np.full(n, -1, dtype=np.int64)
    slot_of[tree.perm] = np.arange(n_slots)
    leaf_of = np.empty(n_slots, dtype=np.int64)
    _leaf_of_slot(tree.node_start, tree.node_end, tree.depth, leaf_of)
    indices = np.empty(int(offsets[-1]), dtype=_index_dtype(n))
    if not _lists_from_masks(slot_of, leaf_of, tree.node_start, tree.node_end, tree.depth,
                             near_offsets, near, mask_offsets, masks, tree.perm, offsets,
                             indices):
        raise RuntimeError("neighbour lists are not symmetric (bug in the search)")
    return _frozen(offsets, indices)


def find_neighbours(x, h, support: float = 2.0, active=None, *,
                    leaf_size: int = DEFAULT_LEAF_SIZE,
                    parallel: bool | None = None) -> NeighbourList:
    """All pairs with ``|x_i - x_j| < support * (h_i + h_j) / 2`` (exact, tree search).

    Args:
        x: (N, dim) float64 [m], positions, dim 1, 2 or 3.
        h: (N,) float64 [m], smoothing lengths (>= 0; may vary strongly).
        support: kernel support in units of h (2.0 for the cubic B-spline).
        active: optional (N,) bool; inactive particles have no neighbours and are no
            one's neighbour.
        leaf_size: particles per tree leaf (at most, 1 to 64); changes speed, never the
            result.
        parallel: run the kernels on all numba threads; None (default) does so from
            ``PARALLEL_MIN_PARTICLES`` active particles on. Never changes the result.

    Returns:
        ``NeighbourList`` with (N + 1,) int64 ``offsets`` and (M,) int32 ``indices``
        (int64 when N >= 2**31); each list sorted ascending, each pair in both lists.
    """
    x, h, support, active = _validated(x, h, support, active)
    if not 1 <= leaf_size <= _MAX_LEAF_SIZE:
        raise ValueError(f"leaf_size must be in [1, {_MAX_LEAF_SIZE}], got {leaf_size}")
    n = x.shape[0]
    if not active.any():
        return _empty_lists(n)
    if parallel is None:
        parallel = int(np.count_nonzero(active)) >= PARALLEL_MIN_PARTICLES
    tree = _build_tree(x, h, active, int(leaf_size), bool(parallel))
    return _query_tree(tree, n, support, bool(parallel))


# --------------------------------------------------------------------------------------
# candidate lists with a skin (Verlet lists), filtered to the exact lists every step
# --------------------------------------------------------------------------------------


@njit
def _filter_row(i, cand_offsets, cand_indices, x, h, half_support, out):
    """Keep the neighbours of i among its candidates, in order, at the start of its own
    candidate range of ``out``; returns how many. Same expression as the tree search:
    r2 summed over d = 0, 1, 2 in order (the tree's zero padding adds exact zeros)."""
    dim = x.shape[1]
    found = 0
    h_i = h[i]
    start = cand_offsets[i]
    xi0 = x[i, 0]
    xi1 = x[i, 1] if dim > 1 else 0.0
    xi2 = x[i, 2] if dim > 2 else 0.0
    for k in range(start, cand_offsets[i + 1]):
        j = cand_indices[k]
        d0 = xi0 - x[j, 0]
        r2 = d0 * d0
        if dim > 1:
            d1 = xi1 - x[j, 1]
            r2 += d1 * d1
        if dim > 2:
            d2 = xi2 - x[j, 2]
            r2 += d2 * d2
        t = half_support * (h_i + h[j])
        if r2 < t * t:
            out[start + found] = j
            found += 1
    return found


@njit
def _compact_row(i, cand_offsets, kept, offsets, indices):
    start = cand_offsets[i]
    at = offsets[i]
    for k in range(offsets[i + 1] - at):
        indices[at + k] = kept[start + k]


@njit_parallel
def _filter_parallel(cand_offsets, cand_indices, x, h, half_support, kept, counts, keep):
    for i in prange(counts.shape[0]):
        if keep[i]:
            counts[i] = _filter_row(i, cand_offsets, cand_indices, x, h, half_support, kept)


@njit
def _filter_serial(cand_offsets, cand_indices, x, h, half_support, kept, counts, keep):
    for i in range(counts.shape[0]):
        if keep[i]:
            counts[i] = _filter_row(i, cand_offsets, cand_indices, x, h, half_support, kept)


@njit_parallel
def _compact_parallel(cand_offsets, kept, offsets, indices):
    for i in prange(offsets.shape[0] - 1):
        _compact_row(i, cand_offsets, kept, offsets, indices)


@njit
def _compact_serial(cand_offsets, kept, offsets, indices):
    for i in range(offsets.shape[0] - 1):
        _compact_row(i, cand_offsets, kept, offsets, indices)


@njit
def _moved_out_of_skin(x, h, x0, h0, budget, active, half_support):
    """True when some active particle may have a neighbour outside its candidates: moved
    by d and grown by dh with d + s/2 dh above its share ``budget`` of the skin (a pair of
    candidates stays one while both stay within their shares; 1e-9 h0 covers round-off)."""
    n, dim = x.shape
    for i in range(n):
        if not active[i]:
            continue
        d2 = 0.0
        for d in range(dim):
            dd = x[i, d] - x0[i, d]
            d2 += dd * dd
        left = budget[i] - half_support * (h[i] - h0[i]) - 1e-9 * h0[i]
        if left < 0.0 or d2 > left * left:
            return True
    return False


class SkinNeighbourSearch:
    """``find_neighbours`` result at every step, with the tree search run only every few.

    The tree search finds candidate lists with each h_i inflated to a search length
    ``search_h`` = h_i (1 + skin) + (2 / support) m_i, m_i a displacement the caller expects
    particle i to make before the next search (e.g. a few steps at its speed: fast debris
    then does not force a search every step); every call filters the candidates to the
    exact lists, ``|x_i - x_j| < support (h_i + h_j) / 2`` by the same floating-point
    expression, order and ascending rows as ``find_neighbours`` (bit for bit the same
    lists). The candidates are searched again only when ``stale`` says a particle may have
    left them: it moved by d and its h grew by dh with d + support/2 dh more than its share
    support/2 (search_h - h) of the skin, measured from the last search, or the set of
    particles or of active ones changed. ``skin = 0`` searches every step.

    The caller owns everything beyond the particles of the search (ghosts): it asks
    ``stale`` about the real particles, and when that is true makes its extended set with
    the reach of the search lengths and calls ``rebuild``.
    """

    def __init__(self, support: float, skin: float):
        if not skin >= 0.0:
            raise ValueError(f"skin must be >= 0, got {skin}")
        self.support = float(support)
        self.skin = float(skin)
        self.searches = 0
        self.calls = 0
        self._cand: NeighbourList | None = None
        self._x0 = self._h0 = self._budget = self._active0 = None

    @property
    def candidates(self) -> NeighbourList | None:
        """The candidate lists of the last ``rebuild`` (a superset of every exact list)."""
        return self._cand

    def search_h(self, h: np.ndarray, motion: np.ndarray | None = None) -> np.ndarray:
        """The search length of each particle (m): h (1 + skin) + (2 / support) motion;
        h itself when skin = 0."""
        if self.skin == 0.0:
            return h
        hs = h * (1.0 + self.skin)
        if motion is not None:
            hs = hs + (2.0 / self.support) * motion
        return hs

    def invalidate(self) -> None:
        """Forget the candidates (after particles were moved or edited by hand)."""
        self._cand = None

    def stale(self, x: np.ndarray, h: np.ndarray, active: np.ndarray) -> bool:
        """Whether the candidates must be searched again for these real particles."""
        if self._cand is None or self.skin == 0.0 or x.shape != self._x0.shape:
            return True
        if not np.array_equal(active, self._active0):
            return True
        return bool(_moved_out_of_skin(x, h, self._x0, self._h0, self._budget, active,
                                       0.5 * self.support))

    def rebuild(self, xe: np.ndarray, hse: np.ndarray, active_e, x: np.ndarray, h: np.ndarray,
                hs: np.ndarray, active: np.ndarray) -> None:
        """Search the candidates of the extended set (xe; hse, the search lengths; active_e:
        real particles first, then ghosts made with the reach of the search lengths) and
        remember the real particles' x, h, search lengths hs and active."""
        self._cand = find_neighbours(xe, hse, self.support, active_e)
        self._x0, self._h0, self._active0 = x.copy(), h.copy(), active.copy()
        self._budget = 0.5 * self.support * (hs - h)
        self.searches += 1

    def lists(self, xe: np.ndarray, he: np.ndarray, rows: int | None = None,
              keep: np.ndarray | None = None) -> NeighbourList:
        """The exact neighbour lists of the extended set (same rows as at ``rebuild``);
        with ``rows``, only those of the first ``rows`` (the real particles: the pair
        loops never read a ghost's own list), the others empty; with ``keep`` (bool, for
        the first ``len(keep)`` rows) only the rows where it is True."""
        self.calls += 1
        cand = self._cand
        if self.skin == 0.0:
            return cand if keep is None else rows_subset(cand, keep)
        n = xe.shape[0]
        if cand is None or cand.n_particles != n:
            raise RuntimeError("SkinNeighbourSearch.lists called without a matching rebuild")
        rows = n if rows is None else min(int(rows), n)
        x = np.ascontiguousarray(xe, dtype=np.float64)
        h = np.ascontiguousarray(he, dtype=np.float64)
        parallel = n >= PARALLEL_MIN_PARTICLES
        counts = np.zeros(n, dtype=np.int64)
        # scratch for the rows' kept candidates, reused from call to call: a fresh array of
        # every candidate is megabytes of new pages to fault in at each evaluation
        kept = self.__dict__.get("_kept")
        if kept is None or kept.shape[0] < cand.indices.shape[0] or kept.dtype != cand.indices.dtype:
            kept = self.__dict__["_kept"] = np.empty(cand.indices.shape[0] + cand.indices.shape[0] // 4,
                                                     dtype=cand.indices.dtype)
        if keep is None:
            keep = np.ones(rows, dtype=np.bool_)
        (_filter_parallel if parallel else _filter_serial)(
            cand.offsets, cand.indices, x, h, 0.5 * self.support, kept,
            counts[: min(rows, keep.shape[0])], keep)
        offsets = np.zeros(n + 1, dtype=np.int64)
        np.cumsum(counts, out=offsets[1:])
        indices = np.empty(int(offsets[-1]), dtype=cand.indices.dtype)
        (_compact_parallel if parallel else _compact_serial)(cand.offsets, kept, offsets[: rows + 1],
                                                              indices)
        return _frozen(offsets, indices)


def rows_and_neighbours(nl: NeighbourList, rows: np.ndarray, src: np.ndarray | None
                        ) -> np.ndarray:
    """Block time steps: the particles (bool, (len(rows),)) that are in ``rows`` or in the
    lists of one (ghosts ``j >= len(rows)`` count as their source particle ``src[j]``)."""
    out = rows.copy()
    _mark_neighbours(nl.offsets, nl.indices, rows,
                     np.arange(rows.shape[0]) if src is None else src, out)
    return out


@njit
def _mark_neighbours(offsets, indices, rows, src, out):
    for i in range(rows.shape[0]):
        if rows[i]:
            for k in range(offsets[i], offsets[i + 1]):
                out[src[indices[k]]] = True


def rows_subset(nl: NeighbourList, keep: np.ndarray) -> NeighbourList:
    """The lists of the rows ``i < len(keep)`` where ``keep[i]``; every other row empty (the
    pair loops then skip it). Block time steps: the particles finishing a step."""
    offsets = np.zeros(nl.offsets.shape[0], dtype=np.int64)
    _subset_counts(nl.offsets, keep, offsets)
    indices = np.empty(int(offsets[-1]), dtype=nl.indices.dtype)
    _subset_copy(nl.offsets, nl.indices, keep, offsets, indices)
    return _frozen(offsets, indices)


@njit
def _subset_counts(offsets, keep, out):
    for i in range(offsets.shape[0] - 1):
        k = offsets[i + 1] - offsets[i] if i < keep.shape[0] and keep[i] else 0
        out[i + 1] = out[i] + k


@njit
def _subset_copy(offsets, indices, keep, new_offsets, out):
    for i in range(keep.shape[0]):
        if keep[i]:
            o = new_offsets[i]
            for k in range(offsets[i], offsets[i + 1]):
                out[o + k - offsets[i]] = indices[k]


def force_lists(nl: NeighbourList, due: np.ndarray, halo: np.ndarray,
                src: np.ndarray | None) -> NeighbourList:
    """Block time steps: the lists the force loops run over when the particles ``due``
    finish a step: a due row keeps its whole list, another ``halo`` row only its due
    neighbours (ghosts count as their source ``src[j]``; the pairs it is kicked through,
    ``sph.pair_kicks``), every other row is empty."""
    owner = np.arange(nl.offsets.shape[0] - 1) if src is None else src
    offsets = np.zeros(nl.offsets.shape[0], dtype=np.int64)
    _force_counts(nl.offsets, nl.indices, due, halo, owner, offsets)
    indices = np.empty(int(offsets[-1]), dtype=nl.indices.dtype)
    _force_copy(nl.offsets, nl.indices, due, halo, owner, offsets, indices)
    return _frozen(offsets, indices)


@njit
def _force_counts(offsets, indices, due, halo, owner, out):
    for i in range(offsets.shape[0] - 1):
        c = 0
        if i < due.shape[0]:
            if due[i]:
                c = offsets[i + 1] - offsets[i]
            elif halo[i]:
                for k in range(offsets[i], offsets[i + 1]):
                    if due[owner[indices[k]]]:
                        c += 1
        out[i + 1] = out[i] + c


@njit
def _force_copy(offsets, indices, due, halo, owner, new_offsets, out):
    for i in range(due.shape[0]):
        o = new_offsets[i]
        if due[i]:
            for k in range(offsets[i], offsets[i + 1]):
                out[o + k - offsets[i]] = indices[k]
        elif halo[i]:
            for k in range(offsets[i], offsets[i + 1]):
                if due[owner[indices[k]]]:
                    out[o] = indices[k]
                    o += 1


# --------------------------------------------------------------------------------------
# reference
# --------------------------------------------------------------------------------------


def brute_force_neighbours(x, h, support: float = 2.0, active=None) -> NeighbourList:
    """Plain NumPy O(N^2) reference for ``find_neighbours`` (same criterion and the same
    floating-point expression, so results agree exactly). Works in row blocks to keep
    memory at about 32 MB; use for N up to ~1e4.

    Args and returns: as ``find_neighbours``.
    """
    x, h, support, active = _validated(x, h, support, active)
    n, dim = x.shape
    half_support = 0.5 * support
    block = max(1, 2**22 // max(n, 1))
    rows = []
    cols = []
    for start in range(0, n, block):
        stop = min(n, start + block)
        r2 = np.zeros((stop - start, n))
        for d in range(dim):
            diff = x[start:stop, d, None] - x[None, :, d]
            r2 += diff * diff
        t = half_support * (h[start:stop, None] + h[None, :])
        close = r2 < t * t
        close &= active[start:stop, None] & active[None, :]
        close[np.arange(stop - start), np.arange(start, stop)] = False
        block_rows, block_cols = np.nonzero(close)  # row-major: columns ascending per row
        rows.append(block_rows + start)
        cols.append(block_cols)
    row_of_entry = np.concatenate(rows) if rows else np.zeros(0, dtype=np.int64)
    indices = (np.concatenate(cols) if cols else np.zeros(0)).astype(_index_dtype(n))
    offsets = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(row_of_entry, minlength=n), out=offsets[1:])
    return _frozen(offsets, indices)
