"""The SPH pair loops (numba, gather form, parallel over particles).

The loops are templates: ``density_loop``/``hydro_loop`` compile them once per combination
of kernel and viscosity plugin (``sphc_core.specialize``, cached on disk), so the plugin
seam costs nothing per pair.
Only particles ``i < n_real`` are updated; indices ``j >= n_real`` are boundary ghosts.

Pair smoothing length h_ij = (h_i + h_j)/2 keeps every pair term antisymmetric, so total
linear momentum is conserved to round-off and the energy split below conserves total energy
exactly in the semi-discrete equations (SPEC section 2).
"""

from __future__ import annotations

import math

from .jit import DIM_CONSTANTS, njit, njit_inline, njit_parallel, prange
from .specialize import specialize

# Plugin functions the loop templates call; bound per run by ``specialize`` (None here).
kernel_w = kernel_dwdr = visc_pi = None


@njit
def pair_separation(x, i, j, dim):
    """(dx, dy, dz, r^2) of x_i - x_j; unused components are zero."""
    dx = x[i, 0] - x[j, 0]
    dy = x[i, 1] - x[j, 1] if dim > 1 else 0.0
    dz = x[i, 2] - x[j, 2] if dim > 2 else 0.0
    return dx, dy, dz, dx * dx + dy * dy + dz * dz


@njit_inline
def particle_velocity(v, i, dim):
    """(vx, vy, vz) of particle i for ``pair_approach``; unused components are zero."""
    return v[i, 0], v[i, 1] if dim > 1 else 0.0, v[i, 2] if dim > 2 else 0.0


@njit_inline
def pair_approach(vxi, vyi, vzi, v, j, dx, dy, dz, dim):
    """(v_i - v_j) . (x_i - x_j) for particle i's velocity components (unused ones zero)
    and the separation of ``pair_separation``: negative while the pair closes."""
    vr = (vxi - v[j, 0]) * dx
    if dim > 1:
        vr += (vyi - v[j, 1]) * dy
    if dim > 2:
        vr += (vzi - v[j, 2]) * dz
    return vr


def summation_density(x, m, h, rho_corr, rho_resid, offsets, nbrs, n_real, rho_out):
    """rho_i = rho_corr_i * sum_j m_j W(|x_i - x_j|, h_ij) + rho_resid_i, self term included
    (kg/m^3). ``rho_corr`` is the quiet-start factor rho0 / S_i(t = 0) of a solid (1 for
    gases); ``rho_resid`` the last-bit residual rho0 - rho_corr S_i(0) (exact, Sterbenz),
    so a body at rest gets rho0 back bit for bit every step: a held body that wakes is then
    in the state it would have had (the run-time savers rely on it)."""
    dim = space_dim()  # noqa: F821 (bound by specialize: a constant, its branches fold)
    for i in prange(n_real):
        s = m[i] * kernel_w(0.0, h[i], dim)
        for k in range(offsets[i], offsets[i + 1]):
            j = nbrs[k]
            r2 = pair_separation(x, i, j, dim)[3]
            s += m[j] * kernel_w(math.sqrt(r2), 0.5 * (h[i] + h[j]), dim)
        rho_out[i] = rho_corr[i] * s + rho_resid[i]


def hydro_rates(x, v, m, h, rho, p, cs, offsets, nbrs, n_real, visc_coeffs, a_out, dedt_out,
                mu_max_out, pair_out):
    """Momentum and energy equations (SPEC section 2; Monaghan 1992 Eqs. 3.4 and 4.1).

    dv_i/dt = -sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij
    de_i/dt =  sum_j m_j (P_i/rho_i^2 + Pi_ij/2) v_ij . grad_i W_ij
    The viscous work is split equally between i and j, so sum m (e + v^2/2) is conserved.
    mu_max_out gets max_j |mu_ij| for the viscous time-step limit. A non-empty
    ``pair_out`` (nnz, 4) gets every pair's terms (acceleration, de/dt) in its list slot,
    for ``pair_kicks`` (block time steps)."""
    dim = space_dim()  # noqa: F821 (bound by specialize)
    store = pair_out.shape[0] > 0
    for i in prange(n_real):
        pr_i = p[i] / (rho[i] * rho[i])
        ax = 0.0
        ay = 0.0
        az = 0.0
        de = 0.0
        mu_max = 0.0
        vxi, vyi, vzi = particle_velocity(v, i, dim)
        for k in range(offsets[i], offsets[i + 1]):
            j = nbrs[k]
            dx, dy, dz, r2 = pair_separation(x, i, j, dim)
            if r2 == 0.0:
                if store:
                    pair_out[k, :] = 0.0
                continue  # coincident particles exert no central force
            vr = pair_approach(vxi, vyi, vzi, v, j, dx, dy, dz, dim)
            r = math.sqrt(r2)
            hij = 0.5 * (h[i] + h[j])
            dw_r = kernel_dwdr(r, hij, dim) / r  # grad_i W_ij = dw_r * (x_i - x_j)
            pi_ij, mu = visc_pi(vr, r2, hij, 0.5 * (rho[i] + rho[j]), 0.5 * (cs[i] + cs[j]),
                                visc_coeffs)
            if mu > mu_max:
                mu_max = mu
            f = m[j] * (pr_i + p[j] / (rho[j] * rho[j]) + pi_ij) * dw_r
            ax -= f * dx
            ay -= f * dy
            az -= f * dz
            dei = m[j] * (pr_i + 0.5 * pi_ij) * dw_r * vr
            de += dei
            if store:
                pair_out[k, 0] = -(f * dx)
                pair_out[k, 1] = -(f * dy)
                pair_out[k, 2] = -(f * dz)
                pair_out[k, 3] = dei
        a_out[i, 0] = ax
        if dim > 1:
            a_out[i, 1] = ay
        if dim > 2:
            a_out[i, 2] = az
        dedt_out[i] = de
        mu_max_out[i] = mu_max


@njit
def ring_pair_weights(ma, mb, rinv_i, j):
    """(m_j phi_ij, m_j phi_ji): the weights of pair (i, j) in the ring density
    rho_i = c_i sum_j m_j phi_ij W_ij, phi_ij = 1 / (2 pi r_j) (Petschek & Libersky 1993),
    from ``ma`` = m / (2 pi r), ``mb`` = m / (2 pi) and ``rinv`` = 1 / r: (mu_j, mu_j r_j / r_i).
    The first is the weight of j in i's own density (and velocity gradient), the second
    that of i in j's. Since m_i w(i, j) = m_j w'(j, i), a pair term m_i (w X_i + w' X_j) is
    symmetric in i and j and conserves momentum. Planar runs pass ma = mb = m, rinv = 1:
    both weights are m_j."""
    return ma[j], mb[j] * rinv_i


def ring_hydro_rates(x, v, ma, mb, rinv, h, rho, p, cs, offsets, nbrs, n_real, visc_coeffs,
                     a_out, dedt_out, mu_max_out, pair_out):
    """The pair part of the cylindrical momentum and energy equations (2-D, x = (r, z)):
    ``hydro_rates`` with the ring weights (w, w') = ``ring_pair_weights`` in place of m_j,

    dv_i/dt = -sum_j (w P_i/rho_i^2 + w' P_j/rho_j^2 + (w + w')/2 Pi_ij) grad_i W_ij
    de_i/dt =  sum_j (w P_i/rho_i^2 + (w + w')/4 Pi_ij) v_ij . grad_i W_ij,

    P = c p (the quiet-start factor c), so the pressure term is minus the gradient of
    sum m e(rho) through the kernels; the hoop part is added by the caller
    (``Simulation.add_ring_hoop``). ``pair_out``: as in ``hydro_rates``."""
    store = pair_out.shape[0] > 0
    for i in prange(n_real):
        pr_i = p[i] / (rho[i] * rho[i])
        ax = 0.0
        ay = 0.0
        de = 0.0
        mu_max = 0.0
        for k in range(offsets[i], offsets[i + 1]):
            j = nbrs[k]
            dx, dy, dz, r2 = pair_separation(x, i, j, 2)
            if r2 == 0.0:
                if store:
                    pair_out[k, :] = 0.0
                continue
            vr = (v[i, 0] - v[j, 0]) * dx + (v[i, 1] - v[j, 1]) * dy
            r = math.sqrt(r2)
            hij = 0.5 * (h[i] + h[j])
            dw_r = kernel_dwdr(r, hij, 2) / r
            pi_ij, mu = visc_pi(vr, r2, hij, 0.5 * (rho[i] + rho[j]), 0.5 * (cs[i] + cs[j]),
                                visc_coeffs)
            if mu > mu_max:
                mu_max = mu
            w_own, w_other = ring_pair_weights(ma, mb, rinv[i], j)
            w_visc = 0.5 * (w_own + w_other) * pi_ij
            f = (w_own * pr_i + w_other * p[j] / (rho[j] * rho[j]) + w_visc) * dw_r
            ax -= f * dx
            ay -= f * dy
            dei = (w_own * pr_i + 0.5 * w_visc) * dw_r * vr
            de += dei
            if store:
                pair_out[k, 0] = -(f * dx)
                pair_out[k, 1] = -(f * dy)
                pair_out[k, 2] = 0.0
                pair_out[k, 3] = dei
        a_out[i, 0] = ax
        a_out[i, 1] = ay
        dedt_out[i] = de
        mu_max_out[i] = mu_max


def ring_loop(kernel, viscosity):
    """``ring_hydro_rates`` compiled for this kernel and viscosity plugin."""
    return specialize(ring_hydro_rates, parallel=True, kernel_dwdr=kernel.functions()[1],
                      visc_pi=viscosity.pair_function())


def kernel_sums_and_rate(x, v, w, h, rho_corr, rate_rows, offsets, nbrs, n_real, out,
                         rate_out):
    """out[i, c] = sum_j w[j, c] W(|x_i - x_j|, h_ij), self term included: several kernel
    sums in one pass over the neighbours (the cylindrical density and hoop terms); in the
    same pass, for the rows with ``rate_rows[i]`` (0 for the others), the continuity rate
    of the density at fixed h with the masses m = w[:, 0] and the velocities ``v``,
    rate_out_i = rho_corr_i sum_j m_j (v_i - v_j) . grad_i W(|x_i - x_j|, h_ij)
    (kg/m^3/s; Monaghan 1992 Eq. 2.9), which ``sph.h_evolution: continuity`` moves h
    with."""
    dim = space_dim()  # noqa: F821 (bound by specialize)
    nc = w.shape[1]
    for i in prange(n_real):
        w0 = kernel_w(0.0, h[i], dim)
        for c in range(nc):
            out[i, c] = w[i, c] * w0
        rate = rate_rows[i]
        s = 0.0
        vxi, vyi, vzi = particle_velocity(v, i, dim)
        for k in range(offsets[i], offsets[i + 1]):
            j = nbrs[k]
            dx, dy, dz, r2 = pair_separation(x, i, j, dim)
            r = math.sqrt(r2)
            h_ij = 0.5 * (h[i] + h[j])
            wk = kernel_w(r, h_ij, dim)
            for c in range(nc):
                out[i, c] += w[j, c] * wk
            if rate and r2 != 0.0:
                vr = pair_approach(vxi, vyi, vzi, v, j, dx, dy, dz, dim)
                s += w[j, 0] * kernel_dwdr(r, h_ij, dim) / r * vr
        rate_out[i] = rho_corr[i] * s if rate else 0.0


def sums_and_rate_loop(kernel, dim: int):
    """``kernel_sums_and_rate`` compiled for this kernel plugin and dimension."""
    w, dw = kernel.functions()
    return specialize(kernel_sums_and_rate, parallel=True, kernel_w=w, kernel_dwdr=dw,
                      space_dim=DIM_CONSTANTS[dim])


def density_loop(kernel, dim: int):
    """``summation_density`` compiled for this kernel plugin and dimension."""
    return specialize(summation_density, parallel=True, kernel_w=kernel.functions()[0],
                      space_dim=DIM_CONSTANTS[dim])


def hydro_loop(kernel, viscosity, dim: int):
    """``hydro_rates`` compiled for this kernel and viscosity plugin and dimension."""
    return specialize(hydro_rates, parallel=True, kernel_dwdr=kernel.functions()[1],
                      visc_pi=viscosity.pair_function(), space_dim=DIM_CONSTANTS[dim])


@njit
def smoothing_length_from_density(m, rho, h_factor, dim, n_real, h_out):
    """h_i = h_factor (m_i / rho_i)^(1/dim): about 16 neighbours in 2-D, 60 in 3-D at 1.2."""
    inv = 1.0 / dim
    for i in range(n_real):
        h_out[i] = h_factor * (m[i] / rho[i]) ** inv



@njit
def pair_length(h, offsets, nbrs, n_real, out):
    """out_i = min_j h_ij = (h_i + h_j) / 2 over i's neighbours (h_i without any): the
    shortest smoothing length i interacts through. Every pair term uses h_ij, and only the
    constant self term of the density h_i, so this is the length a signal must not cross
    in a step (``sph.cfl_length: pair``)."""
    for i in range(n_real):
        hmin = math.inf
        for k in range(offsets[i], offsets[i + 1]):
            hij = 0.5 * (h[i] + h[nbrs[k]])
            if hij < hmin:
                hmin = hij
        out[i] = h[i] if hmin == math.inf else hmin


@njit_parallel
def neighbour_max(values, offsets, nbrs, rows, out):
    """out_i = the largest of values_i and values_j over i's neighbours, for ``rows``
    (int64 indices; ``values`` extended to the ghosts)."""
    for r in prange(rows.shape[0]):
        i = rows[r]
        top = values[i]
        for k in range(offsets[i], offsets[i + 1]):
            c = values[nbrs[k]]
            if c > top:
                top = c
        out[r] = top


@njit
def limit_step_ratio(ticks, src, offsets, nbrs, n_real):
    """Block time steps: no particle steps more than twice as long as any neighbour
    (``ticks``: each particle's step in units of the shortest, powers of two; ``src``:
    the real particle behind each list index, ghosts included). Repeated until nothing
    changes, so the steps widen by at most a factor two per neighbour shell (Saitoh &
    Makino 2009: a long-stepping particle must not miss a shock its neighbour sees)."""
    changed = True
    while changed:
        changed = False
        for i in range(n_real):
            cap = ticks[i]
            for k in range(offsets[i], offsets[i + 1]):
                t2 = 2 * ticks[src[nbrs[k]]]
                if t2 < cap:
                    cap = t2
            if cap < ticks[i]:
                ticks[i] = cap
                changed = True


@njit
def kick_rows(target, base, half, rate, rows):
    """Block time steps: target_i = base_i + half_i rate_i for the particles with
    ``rows[i]`` (arrays (n, k); the same arithmetic as the NumPy expression, in one pass
    without temporaries)."""
    for i in range(target.shape[0]):
        if rows[i]:
            f = half[i]
            for c in range(target.shape[1]):
                target[i, c] = base[i, c] + f * rate[i, c]


@njit
def copy_rows(target, source, rows):
    """target_i = source_i for the particles with ``rows[i]`` (arrays (n, k))."""
    for i in range(target.shape[0]):
        if rows[i]:
            for c in range(target.shape[1]):
                target[i, c] = source[i, c]


@njit_parallel
def pair_kicks(offsets, nbrs, src, pair_rates, a, dedt, due, half, rows, v_from, e_from,
               v_to, e_to, v_mid, e_mid):
    """Block time steps: a kick of the rows ``rows`` (bool) at a time where the particles
    ``due`` (bool) finish a step, from the pair terms the force loop stored
    (``pair_rates``, (nnz, 4): acceleration, de/dt, in the slots of ``offsets``/``nbrs``):

    kick_i = sum_j min(half_i, half_j) f_ij  [+ half_i (rate_i - sum_j f_ij) if due_i],

    over the listed pairs (each with a due member). Every pair is kicked on the schedule of
    its shorter-stepping member, with the same weight on both sides, so it exchanges equal
    and opposite momentum, and its work is done at the times of its kicks; what is not a
    pair term (the ring hoop force) kicks with the particle's own step. ``half`` (s, (n,)):
    each particle's half step on the side of the time being closed (or opened); ghosts
    j >= n count as ``src[j]``. A due row gets v_to = v_from + kick (likewise e), another
    row, in mid-step, v_mid += kick."""
    dim = v_to.shape[1]
    for i in prange(rows.shape[0]):
        if not rows[i]:
            continue
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        se = 0.0
        k0 = 0.0
        k1 = 0.0
        k2 = 0.0
        ke = 0.0
        for k in range(offsets[i], offsets[i + 1]):
            w = min(half[i], half[src[nbrs[k]]])
            s0 += pair_rates[k, 0]
            s1 += pair_rates[k, 1]
            s2 += pair_rates[k, 2]
            se += pair_rates[k, 3]
            k0 += w * pair_rates[k, 0]
            k1 += w * pair_rates[k, 1]
            k2 += w * pair_rates[k, 2]
            ke += w * pair_rates[k, 3]
        if due[i]:  # and the rest of its rates (rate - pair sum: 0 in planar hydrodynamics)
            k0 += half[i] * (a[i, 0] - s0)
            v_to[i, 0] = v_from[i, 0] + k0
            if dim > 1:
                k1 += half[i] * (a[i, 1] - s1)
                v_to[i, 1] = v_from[i, 1] + k1
            if dim > 2:
                k2 += half[i] * (a[i, 2] - s2)
                v_to[i, 2] = v_from[i, 2] + k2
            e_to[i] = e_from[i] + ke + half[i] * (dedt[i] - se)
        else:
            v_mid[i, 0] += k0
            if dim > 1:
                v_mid[i, 1] += k1
            if dim > 2:
                v_mid[i, 2] += k2
            e_mid[i] += ke
