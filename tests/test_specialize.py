"""sphc_core.specialize: loops compiled per plugin combination, on disk when importable."""

from __future__ import annotations

import math

import numba
import numpy as np

from sphc_core import specialize as spec
from sphc_core.jit import DIM_CONSTANTS
from sphc_core.sph import density_loop, summation_density
from sphc_models.kernels import CubicSpline, cubic_spline_w


def test_density_loop_matches_direct_sum(tmp_path, monkeypatch):
    """The specialised density loop equals sum_j m_j W(r_ij, h_ij) written out by hand."""
    monkeypatch.setenv("SPHC_JIT_DIR", str(tmp_path))
    rng = np.random.default_rng(3)
    n = 40
    x = rng.uniform(0.0, 1.0, (n, 2))
    m = rng.uniform(0.5, 1.5, n)
    h = rng.uniform(0.2, 0.4, n)
    offsets = np.arange(0, n * (n - 1) + 1, n - 1, dtype=np.int64)
    nbrs = np.array([j for i in range(n) for j in range(n) if j != i], dtype=np.int64)
    rho = np.empty(n)
    density_loop(CubicSpline(), 2)(x, m, h, np.ones(n), np.zeros(n), offsets, nbrs, n, rho)
    expect = np.array([m[i] * cubic_spline_w(0.0, h[i], 2) + sum(
        m[j] * cubic_spline_w(math.dist(x[i], x[j]), 0.5 * (h[i] + h[j]), 2)
        for j in range(n) if j != i) for i in range(n)])
    np.testing.assert_allclose(rho, expect, rtol=1e-13)


def test_generated_module_is_cached_on_disk(tmp_path, monkeypatch):
    monkeypatch.setenv("SPHC_JIT_DIR", str(tmp_path))
    spec._COMPILED.clear()
    fn = spec.specialize(summation_density, parallel=True, kernel_w=cubic_spline_w,
                         space_dim=DIM_CONSTANTS[2])
    files = list(tmp_path.glob("summation_density_*.py"))
    assert len(files) == 1
    text = files[0].read_text()
    assert "from sphc_models.kernels import cubic_spline_w as kernel_w" in text
    assert "cache=True" in text
    assert spec.specialize(summation_density, parallel=True, kernel_w=cubic_spline_w,
                         space_dim=DIM_CONSTANTS[2]) is fn


def test_unimportable_function_compiles_in_memory(tmp_path, monkeypatch):
    """A closure cannot be imported by name: same loop, compiled in this process only."""
    monkeypatch.setenv("SPHC_JIT_DIR", str(tmp_path))

    def make_flat_kernel(value):
        @numba.njit
        def flat(r, h, dim):
            return value

        return flat

    fn = spec.specialize(summation_density, parallel=False, kernel_w=make_flat_kernel(2.0),
                         space_dim=DIM_CONSTANTS[1])
    assert not list(tmp_path.glob("summation_density_*.py"))
    rho = np.empty(2)
    masses = np.array([1.0, 3.0])
    fn(np.zeros((2, 1)), masses, np.ones(2), np.ones(2), np.zeros(2),
       np.array([0, 1, 2], dtype=np.int64), np.array([1, 0], dtype=np.int64), 2, rho)
    np.testing.assert_array_equal(rho, [2.0 * 1.0 + 2.0 * 3.0, 2.0 * 3.0 + 2.0 * 1.0])
