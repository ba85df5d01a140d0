"""``sph.h_evolution: continuity``: h moves with the continuity rate of the density,
dh/dt = -(h/d) (drho/dt)/rho, instead of being set from the summed density after every
step. For a uniform expansion both give the same h; for rings the rate takes the change of
the ring masses too."""

import numpy as np
import pytest

from sphc_core.simulation import Simulation

from .helpers import gas_block_deck


def expanding_block(geometry, evolution, rate=200.0):
    """A block of gas at rest in pressure balance but moving as v = rate * x (uniform
    expansion about the origin, 1/s), 40 steps of 1e-5 s."""
    sim = Simulation.from_deck(gas_block_deck(f"sph: {{h_evolution: {evolution}}}",
                                              't_end: "1 s", dt_fixed: "1e-5 s"', geometry,
                                              lower=0.2, upper=0.6, spacing=0.02,
                                              pressure="1e-9 Pa"))
    st = sim.state
    st.v[:] = rate * st.x
    sim.refresh()
    h0 = st.h.copy()
    for _ in range(40):
        sim.step()
    inner = np.all((st.x > 0.3 * (1 + rate * st.t)) & (st.x < 0.5 * (1 + rate * st.t)), axis=1)
    return sim, h0, inner


def lattice_divergence_factor(dim, h_over_dx=1.2):
    """S = -(1/d) sum_j x_ij . grad W_ij / sum_j W_ij over a square or cubic lattice: the
    SPH estimate of div v for v = k x is S d k (S = 1 in the continuum limit)."""
    from sphc_models.kernels import cubic_spline_dwdr, cubic_spline_w

    g = np.arange(-4, 5)
    pts = np.stack(np.meshgrid(*([g] * dim)), axis=-1).reshape(-1, dim)
    r = np.sqrt((pts ** 2).sum(axis=1))
    w = sum(cubic_spline_w(ri, h_over_dx, dim) for ri in r)
    rw = sum(ri * cubic_spline_dwdr(ri, h_over_dx, dim) for ri in r)
    return -rw / (dim * w)


@pytest.mark.parametrize("geometry", ["2d", "cylindrical", "3d"])
def test_h_follows_a_uniform_expansion(geometry):
    """Inside the block the lattice stretches by s = 1 + rate t in every direction (and the
    rings' radii with it). h from the summed density grows by s (to 1e-3); with the
    continuity rate by s^S, S the lattice's divergence factor (0.99 in 2-D, 0.98 in 3-D at
    h = 1.2 dx: the SPH divergence of the lattice), to 2e-4. Rings: the ring masses' change
    cancels in the rate, which is the planar one."""
    sim, h0, inner = expanding_block(geometry, "continuity")
    st = sim.state
    stretch = 1.0 + 200.0 * st.t
    factor = lattice_divergence_factor(3 if geometry == "3d" else 2)
    assert inner.sum() > 10
    assert 0.97 < factor < 1.0
    assert np.abs(st.h[inner] / (h0[inner] * stretch ** factor) - 1.0).max() < 2e-4
    dens, h0d, inner_d = expanding_block(geometry, "density")
    assert np.abs(dens.state.h[inner_d] / (h0d[inner_d] * stretch) - 1.0).max() < 1e-3


@pytest.mark.parametrize("band", [1.5, 10.0])
def test_a_long_h_in_a_dense_block_is_pulled_into_the_density_band(band):
    """A particle whose h is 5 times its neighbours', at rest inside a block at rest: its
    continuity rate is zero, so the rate alone would keep the long h and the list of ~450
    neighbours that comes with it (a Whipple debris particle whose h had followed a
    receding neighbour 1000-fold reached the rear wall so). ``sph.h_density_band`` keeps
    h within that factor of h_factor (m / rho)^(1/d), which the summed density sets."""
    sim = Simulation.from_deck(gas_block_deck(
        f"sph: {{h_evolution: continuity, h_density_band: {band}}}",
        't_end: "1 s", dt_fixed: "1e-4 s"', spacing=0.02, pressure="1e-9 Pa"))
    st = sim.state
    centre = int(np.argmin(((st.x - 0.5) ** 2).sum(axis=1)))
    h_block = st.h[centre]
    st.h[centre] *= 5.0
    sim.refresh()
    sim.step()
    h_rho = 1.2 * np.sqrt(st.m[centre] / st.rho[centre])   # from the long-h density sum
    if band == 10.0:   # inside the band: the rate alone decides, and it is zero
        assert st.h[centre] == pytest.approx(5.0 * h_block, rel=1e-9)
    else:
        assert st.h[centre] == pytest.approx(band * h_rho, rel=1e-12)
        assert st.h[centre] < 1.6 * h_block
