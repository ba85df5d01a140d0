"""SPHC's virtual stress points (SPEC section 2; docs/solid.md).

A stress point sits midway between each particle and each of its neighbours. Particles
carry mass, velocity and energy; the stress points carry the deviatoric stress (a full
trace-free tensor, packed as in ``sphc_core.solid``), the equivalent plastic strain and
the damage / fracture state. All stress forces act along the line of centres: the pair
force uses the normal stress n.S.n of the pair's stress point, so angular momentum is
conserved exactly, and a broken stress point cuts the pair's tension (a crack between two
particles) while compression is still carried by the pressure.

Strain rate of a stress point: the mean of the two particles' SPH velocity gradients,
with its component along the line of centres replaced by the bond's own stretch rate
v_ij . r_ij / r^2 (``vsp_bond_stretch``), advanced with the Jaumann rate.

Central forces and Poisson's ratio. The isotropic average of the central projection
n.S.n n(x)n over neighbour directions gives only 2/(d+2) of the deviatoric force density
div S (1/2 in 2-D, 2/5 in 3-D; isotropic parts are carried exactly): a plain central
stress-point model has the effective shear modulus 2G/(d+2), so its shear and
longitudinal wave speeds and Poisson's ratio are those of a different material.
``vsp_shear_correction`` (default on) scales the deviatoric part of n.S.n by (d+2)/2,
which restores div S in the continuum limit for any Poisson's ratio (measured in
tests/test_solid_waves.py and docs/solid.md).

Bookkeeping. Stress points are stored per directed pair in per-particle rows (both
(i, j) and (j, i) exist and are updated with bitwise-symmetric arithmetic, so they stay
identical), padded to the longest row, keyed by ``key = 128 * j_source + image`` (image
0 for a real neighbour, the mirror/periodic image code of a boundary ghost) and sorted by
key. After every neighbour-list rebuild each particle's new keys are merged against its
old row: persisting pairs keep their whole history, new pairs start from the mean of the
two particles' (stress-point averaged) states with zero rate. Pairs between different
bodies or materials are contact points: pressure only, no tension (``weld_bodies``).
The rows live in ``state.extra`` (``vsp_key``, ``vsp_S``, ``vsp_dS``, ``vsp_eps_p``,
``vsp_damage``, ``vsp_rate``, ``vsp_rate_p``), so snapshots hold them and a restart
continues bit for bit.

Strain rate of the flow stress. The return is the tensor formulation's
(``sphc_core.solid.plastic_return``) per stress point: a model with ``rate_measure =
"plastic"`` (Johnson-Cook) gets the implicit plastic-rate return, and the predicted stress
the forces see is capped at the flow stress at the stress point's last plastic rate
(``vsp_rate_p``) instead of its total rate.

Cylindrical geometry (x = r, y = z; particles are rings). The packed deviator [rr, zz, rz]
implies the hoop stress S_tt = -(S_rr + S_zz); a stress point's hoop strain rate is the
pair mean of the particles' v_r / r. The pair loop runs on ring quantities as the core's
hydro loop and ``TensorSolidStage`` do (rho, p -> 2 pi r rho, 2 pi r p; the stress-point
normal stress weighted by 2 pi r at each end of the pair, ``vsp_rates``), and each particle
gets the hoop force (p - S_tt) / (rho r) and its work, S_tt from the kernel-weighted mean
of its own stress points (``vsp_particle_mean``). Axial momentum is conserved to
round-off and total energy exactly in the semi-discrete equations (docs/solid.md).
"""

from __future__ import annotations

import math

import numpy as np

from .boundaries import extend_to_ghosts
from .jit import DIM_CONSTANTS, njit, njit_parallel, prange
from .solid import (
    COMPONENT_NAMES,
    COMPONENTS,
    SolidStageBase,
    artificial_stress_tensor,
    artificial_stress_weight,
    corrected_velocity_gradient,
    deviator_rate,
    extend_packed,
    extend_tensor,
    ghost_images,
    n_components,
    return_function,
    unpack3,
    von_mises,
)
from .specialize import specialize
from .sph import ring_pair_weights
from .stages import EvalContext

# Plugin functions the loop templates call; bound per run by ``specialize`` (None here).
# ``return_fn`` is the shared radial return ``sphc_core.solid.plastic_return`` compiled
# for the model's flow function (``return_function``).
kernel_w = kernel_dwdr = visc_pi = shear_fn = flow_fn = fail_fn = return_fn = None
# ``space_dim`` returns the run's dimension, bound to one of ``jit.DIM_CONSTANTS``
space_dim = None

MAXKEY = np.int64(2**62)
KEY_MULT = 128




def isotropic_correction(dim: int) -> np.ndarray:
    """Packed (nc x nc) map T -> (d+2)/2 (T - tr T/d I) + tr T/d I (continuum inverse of
    the central projection on deviators; identity in 1-D)."""
    nc = n_components(dim)
    c = 0.5 * (dim + 2.0)
    out = np.zeros((nc, nc))
    normals = [k for k, (a, b) in enumerate(COMPONENTS[dim]) if a == b]
    for k in range(nc):
        out[k, k] = c
    for k in normals:
        for q in normals:
            out[k, q] += (1.0 - c) / dim
    return out


def vsp_moment_inverse(x, m, rho, h, offsets, nbrs, n_real, iso, det_iso, tr_iso,
                       kinv_out):
    """Per particle the inverse of K_i = sum_j (m_j/rho_i) (-r dW/dr) u(n) (x) c(n), the
    map from a stress-point deviator to the stress its central pair forces represent
    (u = packed n n, c = the coefficients of n.S.n). With it the pair forces reproduce
    div S for uniform gradients on the particle's own neighbour set (any lattice); the
    isotropic map ``iso`` is used where K_i is ill-conditioned (fragments). K_i is first
    scaled to the trace of the isotropic moment ``tr_iso``: the map corrects the shape of
    the neighbourhood, not a missing half of it at a free surface (there the pair forces
    keep the one-sided deficiency of the pressure term, as in standard SPH)."""
    dim = space_dim()
    nc = dim * (dim + 1) // 2  # packed components, a constant as dim is
    for i in prange(n_real):
        km = np.zeros((nc, nc))
        inv = np.empty((nc, nc))
        u = np.zeros(nc)
        cf = np.zeros(nc)
        for k in range(offsets[i], offsets[i + 1]):
            j = nbrs[k]
            r2 = 0.0
            for d in range(dim):
                dx = x[i, d] - x[j, d]
                r2 += dx * dx
            if r2 == 0.0:
                continue
            r = math.sqrt(r2)
            w = -m[j] / rho[i] * kernel_dwdr(r, 0.5 * (h[i] + h[j]), dim) * r
            n0 = (x[i, 0] - x[j, 0]) / r
            if dim == 1:
                u[0] = n0 * n0
                cf[0] = n0 * n0
            elif dim == 2:
                n1 = (x[i, 1] - x[j, 1]) / r
                u[0] = n0 * n0
                u[1] = n1 * n1
                u[2] = n0 * n1
                cf[0] = n0 * n0
                cf[1] = n1 * n1
                cf[2] = 2.0 * n0 * n1
            else:
                n1 = (x[i, 1] - x[j, 1]) / r
                n2 = (x[i, 2] - x[j, 2]) / r
                u[0] = n0 * n0
                u[1] = n1 * n1
                u[2] = n2 * n2
                u[3] = n0 * n1
                u[4] = n0 * n2
                u[5] = n1 * n2
                for c in range(3):
                    cf[c] = u[c]
                for c in range(3, 6):
                    cf[c] = 2.0 * u[c]
            # K = M diag(cf / u) with M symmetric: the upper triangle here, the lower below
            for a in range(nc):
                wu = w * u[a]
                for b in range(a, nc):
                    km[a, b] += wu * cf[b]
        for a in range(nc):
            for b in range(a):
                # cf / u is 1 for the normal components (index < dim), 2 for the shear ones
                km[a, b] = km[b, a] * ((1.0 if b < dim else 2.0) / (1.0 if a < dim else 2.0))
        tr = 0.0
        for a in range(nc):
            tr += km[a, a]
        if tr > 0.0:
            for a in range(nc):
                for b in range(nc):
                    km[a, b] *= tr_iso / tr
        ok = False
        if nc == 1:
            if km[0, 0] > 0.2:
                kinv_out[i, 0, 0] = 1.0 / km[0, 0]
                ok = True
        else:
            det = _gauss_jordan_inverse(km, inv)
            if det > 0.05 * det_iso:
                big = 0.0
                for a in range(nc):
                    for b in range(nc):
                        big = max(big, abs(inv[a, b]))
                if big < 10.0:
                    for a in range(nc):
                        for b in range(nc):
                            kinv_out[i, a, b] = inv[a, b]
                    ok = True
        if not ok:
            for a in range(nc):
                for b in range(nc):
                    kinv_out[i, a, b] = iso[a, b]


@njit
def _gauss_jordan_inverse(a, inv):
    """det(a), and a^-1 into ``inv`` (meaningful when det != 0), by Gauss-Jordan
    elimination with partial pivoting; ``a`` is overwritten. For the small (<= 6 x 6)
    moment matrices: the LAPACK calls of np.linalg cost more than the pair sums."""
    n = a.shape[0]
    for r in range(n):
        for c in range(n):
            inv[r, c] = 1.0 if r == c else 0.0
    det = 1.0
    for col in range(n):
        piv = col
        big = abs(a[col, col])
        for r in range(col + 1, n):
            if abs(a[r, col]) > big:
                big = abs(a[r, col])
                piv = r
        if big == 0.0:
            return 0.0
        if piv != col:
            det = -det
            for c in range(n):
                a[col, c], a[piv, c] = a[piv, c], a[col, c]
                inv[col, c], inv[piv, c] = inv[piv, c], inv[col, c]
        d = a[col, col]
        det *= d
        for c in range(n):
            a[col, c] /= d
            inv[col, c] /= d
        for r in range(n):
            f = a[r, col]
            if r != col and f != 0.0:
                for c in range(n):
                    a[r, c] -= f * a[col, c]
                    inv[r, c] -= f * inv[col, c]
    return det


def iso_moment(dim: int) -> np.ndarray:
    """K for an isotropic continuum neighbourhood (sum -> integral)."""
    nc = n_components(dim)
    # <n_a n_b n_c n_d> d = (d_ab d_cd + d_ac d_bd + d_ad d_bc) / (d + 2)
    def m4(a, b, c, d):
        return ((a == b) * (c == d) + (a == c) * (b == d) + (a == d) * (b == c)) / (dim + 2.0)
    comps = COMPONENTS[dim]
    km = np.zeros((nc, nc))
    for p, (a, b) in enumerate(comps):
        for q, (c, d) in enumerate(comps):
            km[p, q] = m4(a, b, c, d) * (1.0 if c == d else 2.0)
    return km


def extend_packed_matrix(arr, src, sign, dim):
    """(n, nc, nc) maps between packed tensors extended to the ghosts with parity."""
    if src is None:
        return arr
    n = arr.shape[0]
    ext = extend_to_ghosts(arr, src)
    if sign.shape[0]:
        comps = COMPONENTS[dim]
        par = np.stack([sign[:, a] * sign[:, b] for a, b in comps], axis=1)
        ext[n:] *= par[:, :, None] * par[:, None, :]
    return ext


@njit_parallel
def vsp_pair_keys(offsets, nbrs, n_real, src_e, image_code, body, material, weld, keys_out,
                  contact_out):
    """Per neighbour-list entry its stress point's key (``KEY_MULT`` * source + the ghost's
    image code) and whether it is a contact point (another material, or with ``weld``
    False another body)."""
    for i in prange(n_real):
        for k in range(offsets[i], offsets[i + 1]):
            j = nbrs[k]
            js = src_e[j]
            image = image_code[j - n_real] if j >= n_real else 0
            keys_out[k] = js * KEY_MULT + image
            contact_out[k] = material[js] != material[i] or (not weld and body[js] != body[i])


@njit
def vsp_rows_match(offsets, keys, n_real, slot_of, key_rows):
    """True when every row of ``key_rows`` holds its neighbours' keys sorted, at the
    slots ``slot_of``, then padding: what ``vsp_remap`` would build from these keys."""
    kmax = key_rows.shape[1]
    for i in range(n_real):
        lo = offsets[i]
        cnt = offsets[i + 1] - lo
        if cnt > kmax:
            return False
        for s in range(kmax):
            if s < cnt:
                if s > 0 and key_rows[i, s] <= key_rows[i, s - 1]:
                    return False
            elif key_rows[i, s] != MAXKEY:
                return False
        for k in range(lo, lo + cnt):
            s = slot_of[k]
            if s < 0 or s >= cnt or key_rows[i, s] != keys[k]:
                return False
    return True


@njit_parallel
def vsp_remap(offsets, keys, n_real, old_key, old_s, old_ep, old_d, old_rate, old_rate_p, contact,
              kmax, new_key, new_s, new_ep, new_d, new_rate, new_rate_p, slot_of, jslot):
    """Sort each row's new keys and carry over the whole state of persisting pairs. New
    pairs are marked (eps_p = -1; damage 1 for contact pairs, else -1) for
    ``vsp_init_new``."""
    nc = new_s.shape[2]
    kold = old_key.shape[1]
    for i in prange(n_real):
        lo = offsets[i]
        cnt = offsets[i + 1] - lo
        order = np.argsort(keys[lo:lo + cnt], kind="mergesort")
        q = 0
        for s in range(kmax):
            if s >= cnt:
                new_key[i, s] = MAXKEY
                continue
            k = lo + order[s]
            key = keys[k]
            slot_of[k] = s
            jslot[i, s] = k
            new_key[i, s] = key
            while q < kold and old_key[i, q] < key:
                q += 1
            if q < kold and old_key[i, q] == key:
                for c in range(nc):
                    new_s[i, s, c] = old_s[i, q, c]
                new_ep[i, s] = old_ep[i, q]
                new_d[i, s] = old_d[i, q]
                new_rate[i, s] = old_rate[i, q]
                new_rate_p[i, s] = old_rate_p[i, q]
                q += 1
            else:
                new_ep[i, s] = -1.0
                new_d[i, s] = 1.0 if contact[k] else -1.0


@njit_parallel
def vsp_init_new(n_real, kmax, offsets, nbrs, jslot, new_key, init_s, init_ep, init_d,
                 frac_limit, new_s, new_ep, new_d):
    """State of the pairs created by this rebuild: means of the particles' states."""
    nc = new_s.shape[2]
    for i in prange(n_real):
        for s in range(kmax):
            if new_key[i, s] == MAXKEY:
                break
            if new_ep[i, s] >= 0.0:
                continue
            j = nbrs[jslot[i, s]]
            for c in range(nc):
                new_s[i, s, c] = 0.5 * (init_s[i, c] + init_s[j, c])
            new_ep[i, s] = 0.5 * (init_ep[i] + init_ep[j])
            if new_d[i, s] >= 1.0:
                new_d[i, s] = 1.0  # contact pair
                for c in range(nc):
                    new_s[i, s, c] = 0.0
            elif init_d[i] >= frac_limit or init_d[j] >= frac_limit:
                new_d[i, s] = 1.0
                for c in range(nc):
                    new_s[i, s, c] = 0.0
            else:
                new_d[i, s] = 0.5 * (init_d[i] + init_d[j])


@njit
def _pair_mean_state(i, j, rho, p, T, phase):
    return (0.5 * (rho[i] + rho[j]), 0.5 * (p[i] + p[j]), 0.5 * (T[i] + T[j]),
            max(phase[i], phase[j]))


def vsp_predict(lo, hi, dt, nbrs, jslot, key, s0, r0, ep, dmg, rate_prev, rho, p, T, phase,
                coeffs, s_pred):
    """S_pred = S + dt dS/dt (this step's rates ``r0``), capped at the flow stress (no
    history change) and zero for broken or fluid stress points: the stress the forces
    see."""
    dim = space_dim()
    nc = dim * (dim + 1) // 2  # packed components, a constant as dim is
    kmax = s0.shape[1]
    for i in prange(lo, hi):
        for s in range(kmax):
            if key[i, s] == MAXKEY:
                break
            j = nbrs[jslot[i, s]]
            rho_p, p_p, t_p, ph = _pair_mean_state(i, j, rho, p, T, phase)
            if dmg[i, s] >= 1.0 or ph >= 1:
                for c in range(nc):
                    s_pred[i, s, c] = 0.0
                continue
            for c in range(nc):
                s_pred[i, s, c] = s0[i, s, c] + dt * r0[i, s, c]
            y = flow_fn(ep[i, s], rate_prev[i, s], t_p, p_p, rho_p, coeffs)
            seq = von_mises(s_pred[i, s], dim)
            if seq > y:
                f = y / seq if seq > 0.0 else 0.0
                for c in range(nc):
                    s_pred[i, s, c] *= f


@njit
def _separation_and_approach(x, v, i, j, dim):
    """(|x_i - x_j|^2, (v_i - v_j) . (x_i - x_j)) of a pair."""
    r2 = 0.0
    vr = 0.0
    for d in range(dim):
        dx = x[i, d] - x[j, d]
        r2 += dx * dx
        vr += (v[i, d] - v[j, d]) * dx
    return r2, vr


def vsp_stress_rates(x, v, lg, gsh, dout, offsets, nbrs, slot_of, s_cur, dmg, n_real,
                     bond_stretch, r_out, rate_out):
    """The stress points' Jaumann rates dS/dt at the stress S_n (``s_cur``) and their
    equivalent strain rates, from the pair mean of the particles' velocity gradients ``lg``
    (with ``bond_stretch``, its normal component replaced by the bond's own stretch rate)
    and the pair mean of the out-of-plane rates ``dout``. Zero for a broken point."""
    dim = space_dim()
    for i in prange(n_real):
        lbar = np.zeros((3, 3))
        sm = np.empty((3, 3))
        w = np.empty((3, 3))
        nv = np.zeros(3)
        for k in range(offsets[i], offsets[i + 1]):
            j = nbrs[k]
            s = slot_of[k]
            r2, vr = _separation_and_approach(x, v, i, j, dim)
            g = 0.5 * (gsh[i] + gsh[j])
            if r2 == 0.0 or dmg[i, s] >= 1.0 or g <= 0.0:
                for c in range(r_out.shape[2]):
                    r_out[i, s, c] = 0.0
                rate_out[i, s] = 0.0
                continue
            r = math.sqrt(r2)
            for d in range(dim):
                nv[d] = (x[i, d] - x[j, d]) / r
            for a in range(dim):
                for b in range(dim):
                    lbar[a, b] = 0.5 * (lg[i, a, b] + lg[j, a, b])
            if bond_stretch:
                nln = 0.0
                for a in range(dim):
                    for b in range(dim):
                        nln += nv[a] * nv[b] * lbar[a, b]
                extra = vr / r2 - nln
                for a in range(dim):
                    for b in range(dim):
                        lbar[a, b] += extra * nv[a] * nv[b]
            # hoop strain rate of the stress point: the pair mean of the particles' v_r / r
            # (not (v_r,i + v_r,j) / (r_i + r_j), the midpoint interpolation, which is 0/0
            # for a particle and its own mirror image across the axis and ill-conditioned
            # for every pair straddling it; the mean is exact for v_r = a r, bounded near
            # the axis, and the same value from both ends of the pair)
            rate_out[i, s] = deviator_rate(lbar, s_cur[i, s], g, 0.5 * (dout[i] + dout[j]),
                                           dim, r_out[i, s], sm, w)


def vsp_rates(x, v, ma, mb, rinv, h, rho, p, cs, rm, kinv, offsets, nbrs, slot_of,
              s_pred, dmg, n_real, visc_coeffs, use_as, as_exp, q0, shear_corr,
              hoop_w, a_out, dedt_out, mu_max_out, hoop_out):
    """Momentum and energy with central stress-point forces.

    Pair force along r_ij = x_i - x_j with sigma_n = n.C_ij(S_ij).n, C_ij the mean of the
    particles' correction maps ``kinv`` when ``shear_corr`` (identity otherwise), and the
    artificial stress projected on n:

    dv_i/dt = sum_j m_j [sigma_n (1/rho_i^2 + 1/rho_j^2) + f^n n.(R_i + R_j).n
                         - (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij)] grad_i W_ij
    de_i/dt = sum_j m_j [(p_i/rho_i^2 + Pi_ij/2) - 1/2 (sigma_n (...) + f^n n.R.n)]
              v_ij . grad_i W_ij

    A broken stress point carries no shear and its pair no tension (p -> max(p, 0)).

    Cylindrical runs: the i terms take the weight w and the j terms w' of
    ``sph.ring_pair_weights`` in place of m_j and Pi their mean (as in
    ``solid.tensor_rates``; the hoop force is added by the caller, from the kernel sum
    hoop_out_i = sum_j hoop_w_j W_ij this pass makes when ``hoop_w`` is not empty, as
    ``solid.tensor_rates`` does)."""
    dim = space_dim()
    nc = dim * (dim + 1) // 2  # packed components, a constant as dim is
    # f = W(r, h) / W(q0 h, h) = W(r / h, 1) / W(q0, 1) (as solid.tensor_rates)
    inv_wq0 = 1.0 / kernel_w(q0, 1.0, dim) if use_as else 0.0
    quartic = as_exp == 4.0
    hoop = hoop_w.shape[0] > 0
    for i in prange(n_real):
        hoop_sum = hoop_w[i] * kernel_w(0.0, h[i], dim) if hoop else 0.0
        shat = np.zeros(nc)
        acc = np.zeros(3)
        de = 0.0
        mu_max = 0.0
        nv = np.zeros(3)
        inv_i = 1.0 / (rho[i] * rho[i])
        for k in range(offsets[i], offsets[i + 1]):
            j = nbrs[k]
            s = slot_of[k]
            r2, vr = _separation_and_approach(x, v, i, j, dim)
            if hoop:
                hoop_sum += hoop_w[j] * kernel_w(math.sqrt(r2), 0.5 * (h[i] + h[j]), dim)
            if r2 == 0.0:
                continue
            r = math.sqrt(r2)
            for d in range(dim):
                nv[d] = (x[i, d] - x[j, d]) / r
            hij = 0.5 * (h[i] + h[j])
            dw_r = kernel_dwdr(r, hij, dim) / r
            pi_ij, mu = visc_pi(vr, r2, hij, 0.5 * (rho[i] + rho[j]), 0.5 * (cs[i] + cs[j]),
                                visc_coeffs)
            if mu > mu_max:
                mu_max = mu
            inv_j = 1.0 / (rho[j] * rho[j])
            broken = dmg[i, s] >= 1.0
            wi, wj = ring_pair_weights(ma, mb, rinv[i], j)
            if broken:
                pr_i = max(p[i], 0.0) * inv_i
                pr_j = max(p[j], 0.0) * inv_j
                sig = 0.0
            else:
                pr_i = p[i] * inv_i
                pr_j = p[j] * inv_j
                # n.C(S).n of the stress point's deviator
                sp = s_pred[i, s]
                if shear_corr:
                    for c in range(nc):
                        acc_c = 0.0
                        for q in range(nc):
                            acc_c += 0.5 * (kinv[i, c, q] + kinv[j, c, q]) * sp[q]
                        shat[c] = acc_c
                else:
                    for c in range(nc):
                        shat[c] = sp[c]
                if dim == 1:
                    sig = shat[0]
                elif dim == 2:
                    sig = (shat[0] * nv[0] * nv[0] + shat[1] * nv[1] * nv[1]
                           + 2.0 * shat[2] * nv[0] * nv[1])
                else:
                    sig = (shat[0] * nv[0] * nv[0] + shat[1] * nv[1] * nv[1]
                           + shat[2] * nv[2] * nv[2]
                           + 2.0 * (shat[3] * nv[0] * nv[1] + shat[4] * nv[0] * nv[2]
                                    + shat[5] * nv[1] * nv[2]))
                rnn_i = 0.0
                rnn_j = 0.0
                if use_as:
                    fn = artificial_stress_weight(kernel_w(r / hij, 1.0, dim) * inv_wq0,
                                                  quartic, as_exp)
                    for a in range(dim):
                        for b in range(dim):
                            rnn_i += nv[a] * nv[b] * rm[i, a, b]
                            rnn_j += nv[a] * nv[b] * rm[j, a, b]
                    rnn_i *= fn
                    rnn_j *= fn
                sig = wi * (sig * inv_i + rnn_i) + wj * (sig * inv_j + rnn_j)
            pi_w = 0.5 * (wi + wj) * pi_ij
            coef = sig - (wi * pr_i + wj * pr_j + pi_w)
            for d in range(dim):
                acc[d] += coef * dw_r * (x[i, d] - x[j, d])
            de += ((wi * pr_i + 0.5 * pi_w) - 0.5 * sig) * dw_r * vr
        for d in range(dim):
            a_out[i, d] = acc[d]
        dedt_out[i] = de
        mu_max_out[i] = mu_max
        if hoop:
            hoop_out[i] = hoop_sum


def vsp_return(lo, hi, dt, x, h, nbrs, jslot, key, contact_e, s, r1, ep, dmg, rate,
               rate_p, plastic_rate, rho, p, T, phase, coeffs,
               frac_stress, frac_limit, hoop, s_mean, ep_mean, d_mean, rate_mean, rate_p_mean,
               wp, code_out):
    """The stress points' drift S + dt dS/dt (rates ``r1`` of this step), radial return
    (``return_fn``, total or plastic
    strain rate by ``plastic_rate``), plastic strain and its rate ``rate_p``, damage and
    fracture (bond normal stress -p + n.S.n at the fracture stress; with ``hoop``, in
    cylindrical runs, also the hoop stress -p + S_tt, S_tt = -(S_rr + S_zz): the stress
    the tensor formulation's largest principal stress includes), and the particle means
    (kernel-weighted over the particle's own, non-contact stress points)."""
    dim = space_dim()
    nc = dim * (dim + 1) // 2  # packed components, a constant as dim is
    kmax = s.shape[1]
    for i in prange(lo, hi):
        wsum = 0.0
        acc_s = np.zeros(nc)
        acc_ep = 0.0
        acc_d = 0.0
        acc_rate = 0.0
        acc_rate_p = 0.0
        acc_wp = 0.0
        for sl in range(kmax):
            if key[i, sl] == MAXKEY:
                break
            k = jslot[i, sl]
            j = nbrs[k]
            rho_p, p_p, t_p, ph = _pair_mean_state(i, j, rho, p, T, phase)
            r2 = 0.0
            for d in range(dim):
                dx = x[i, d] - x[j, d]
                r2 += dx * dx
            r = math.sqrt(r2)
            wk = kernel_w(r, 0.5 * (h[i] + h[j]), dim)
            deps = 0.0
            yv = 0.0
            rate_p[i, sl] = 0.0
            if dmg[i, sl] >= 1.0 or ph >= 1:
                for c in range(nc):
                    s[i, sl, c] = 0.0
            else:
                for c in range(nc):
                    s[i, sl, c] += dt * r1[i, sl, c]
                # shear_fn again rather than the step's moduli self._gsh: for a constant G
                # the random read of gsh[j] made this pass ~10% slower
                g = 0.5 * (shear_fn(rho[i], T[i], p[i], coeffs) + shear_fn(rho[j], T[j], p[j], coeffs))
                if g <= 0.0:
                    for c in range(nc):
                        s[i, sl, c] = 0.0
                else:
                    seq = von_mises(s[i, sl], dim)
                    deps, yv, rate_y = return_fn(plastic_rate, seq, g, ep[i, sl], rate[i, sl],
                                                 dt, t_p, p_p, rho_p, coeffs)
                    if deps > 0.0:
                        f = yv / seq if seq > 0.0 else 0.0
                        for c in range(nc):
                            s[i, sl, c] *= f
                        ep[i, sl] += deps
                        rate_p[i, sl] = deps / dt if dt > 0.0 else 0.0
                        if yv > 0.0:
                            ef = fail_fn(-p_p / yv, rate_y, t_p, coeffs)
                            if ef < math.inf:
                                dmg[i, sl] += deps / ef if ef > 0.0 else 1.0
                    if frac_stress < math.inf and r2 > 0.0:
                        sp = s[i, sl]
                        if dim == 1:
                            snn = sp[0]
                        elif dim == 2:
                            n0 = (x[i, 0] - x[j, 0]) / r
                            n1 = (x[i, 1] - x[j, 1]) / r
                            snn = sp[0] * n0 * n0 + sp[1] * n1 * n1 + 2.0 * sp[2] * n0 * n1
                        else:
                            n0 = (x[i, 0] - x[j, 0]) / r
                            n1 = (x[i, 1] - x[j, 1]) / r
                            n2 = (x[i, 2] - x[j, 2]) / r
                            snn = (sp[0] * n0 * n0 + sp[1] * n1 * n1 + sp[2] * n2 * n2
                                   + 2.0 * (sp[3] * n0 * n1 + sp[4] * n0 * n2 + sp[5] * n1 * n2))
                        if snn - p_p >= frac_stress:
                            dmg[i, sl] = 1.0
                        if hoop and dim == 2 and -(sp[0] + sp[1]) - p_p >= frac_stress:
                            dmg[i, sl] = 1.0
                    if dmg[i, sl] >= 1.0:
                        dmg[i, sl] = 1.0
                        for c in range(nc):
                            s[i, sl, c] = 0.0
            if contact_e[k]:
                continue
            wsum += wk
            for c in range(nc):
                acc_s[c] += wk * s[i, sl, c]
            acc_ep += wk * ep[i, sl]
            acc_d += wk * (1.0 if dmg[i, sl] >= 1.0 else 0.0)
            acc_rate += wk * rate[i, sl]
            acc_rate_p += wk * rate_p[i, sl]
            acc_wp += wk * yv * deps / rho_p
        if wsum > 0.0:
            for c in range(nc):
                s_mean[i, c] = acc_s[c] / wsum
            ep_mean[i] = acc_ep / wsum
            d_mean[i] = acc_d / wsum
            rate_mean[i] = acc_rate / wsum
            rate_p_mean[i] = acc_rate_p / wsum
            wp[i] += acc_wp / wsum
        if phase[i] >= 1:
            code_out[i] = 3 if phase[i] == 1 else 4
        elif d_mean[i] >= frac_limit:
            code_out[i] = 2
        elif ep_mean[i] > 0.0:
            code_out[i] = 1
        else:
            code_out[i] = 0


def vsp_particle_mean(n_real, x, h, nbrs, jslot, key, contact_e, s_pt, out):
    """Per particle the kernel-weighted mean of its own (non-contact) stress points'
    deviators ``s_pt``, with the weights of ``vsp_return``'s particle means (broken points
    count with S = 0); 0 for a particle with contact points only."""
    dim = space_dim()
    nc = dim * (dim + 1) // 2  # packed components, a constant as dim is
    kmax = s_pt.shape[1]
    for i in prange(n_real):
        wsum = 0.0
        acc = np.zeros(nc)
        for sl in range(kmax):
            if key[i, sl] == MAXKEY:
                break
            k = jslot[i, sl]
            if contact_e[k]:
                continue
            j = nbrs[k]
            r2 = 0.0
            for d in range(dim):
                dx = x[i, d] - x[j, d]
                r2 += dx * dx
            wk = kernel_w(math.sqrt(r2), 0.5 * (h[i] + h[j]), dim)
            wsum += wk
            for c in range(nc):
                acc[c] += wk * s_pt[i, sl, c]
        for c in range(nc):
            out[i, c] = acc[c] / wsum if wsum > 0.0 else 0.0


class VSPSolidStage(SolidStageBase):
    """Virtual stress points (SPHC): per-pair stress, strength and fracture state."""

    #: the state lives on pairs (block time steps refuse it: ``Simulation``)
    stress_points = True

    #: axisymmetric runs (docs/solid.md section 3, "Cylindrical geometry")

    def __init__(self, deck, models):
        super().__init__(deck, models)
        self._cyl = deck.geometry == "cylindrical"
        comps = COMPONENT_NAMES[self.dim]
        self.extra_meta = {
            "S": ("Pa", f"deviatoric stress, kernel-weighted mean of the particle's stress "
                        f"points, packed {comps}"),
            "eps_p": ("1", "equivalent plastic strain, mean over the particle's stress points"),
            "eps_rate": ("1/s", "equivalent strain rate, mean over the stress points"),
            "eps_rate_p": ("1/s", "equivalent plastic strain rate d eps_p / dt of the last "
                                  "step, mean over the stress points"),
            "damage": ("1", "kernel-weighted fraction of the particle's broken stress points"),
            "plastic_work": ("J/kg", "specific plastic work (already part of e)"),
            "state_code": ("1", "0 solid, 1 plastic, 2 fractured, 3 melted, 4 vapour"),
            "vsp_key": ("1", "stress-point keys per particle row: 128 * neighbour + image "
                             "code, sorted, padded with 2^62"),
            "vsp_S": ("Pa", f"stress-point deviatoric stress (row, slot, {comps})"),
            "vsp_dS": ("Pa/s", "stress-point Jaumann stress rate of the last step"),
            "vsp_eps_p": ("1", "stress-point equivalent plastic strain"),
            "vsp_damage": ("1", "stress-point damage (>= 1: broken)"),
            "vsp_rate": ("1/s", "stress-point equivalent strain rate"),
            "vsp_rate_p": ("1/s", "stress-point equivalent plastic strain rate of the last step"),
        }
        self._offsets = self._slot_of = self._jslot = None  # the last remap's rows
        self._s_pred = None

    def setup(self, sim):
        st = sim.state
        n, nc = st.n, self.nc
        for name in ("eps_p", "eps_rate", "eps_rate_p", "damage", "plastic_work"):
            self._alloc(st, name, (n,))
        self._alloc(st, "S", (n, nc))
        self._alloc(st, "state_code", (n,), np.int8, 0)
        self._alloc(st, "vsp_key", (n, 0), np.int64, MAXKEY)
        for name in ("vsp_S", "vsp_dS"):
            self._alloc(st, name, (n, 0, nc))
        for name in ("vsp_eps_p", "vsp_damage", "vsp_rate", "vsp_rate_p"):
            self._alloc(st, name, (n, 0))

    def after_eos(self, sim, ctx: EvalContext):
        st = sim.state
        n, dim, nc = st.n, self.dim, self.nc
        opts = self.opts
        x = st.extra
        _, dw = sim.models.kernel.functions()
        nl = ctx.nl
        src = ctx.src
        sign, code = ghost_images(sim, ctx.xe, src)
        nbrs = nl.indices
        frac_limit = float(opts.fractured_fraction)
        offsets = nl.offsets[: n + 1]
        keys = np.empty(offsets[n], dtype=np.int64)
        contact = np.empty(offsets[n], dtype=np.bool_)
        vsp_pair_keys(offsets, nbrs, n, np.arange(ctx.xe.shape[0]) if src is None else src,
                      code, st.body, st.material, bool(opts.weld_bodies), keys, contact)
        same_rows = self._rows_match(offsets, keys, x["vsp_key"])
        if same_rows:
            # every stress point persists in its slot (all vsp_remap would do): the rows,
            # and the last step's rate arrays as buffers, are reused in place
            jslot, slot_of = self._jslot, self._slot_of
        else:
            jslot, slot_of = self._remap(sim, ctx, sign, keys, contact, frac_limit)
            self._offsets = offsets.copy()
        new_key, new_s, new_ep, new_d = x["vsp_key"], x["vsp_S"], x["vsp_eps_p"], x["vsp_damage"]
        new_rate_p = x["vsp_rate_p"]
        self._contact_e = contact
        # particle velocity gradients, shear moduli, artificial stress
        ext_m = ctx.ext(sim.density_mass())
        # the stress points drift with the half-step velocity at the new positions, as x
        # does (EvalContext.v_half): S_n+1 = S_n + dt dS/dt stays in step with the
        # configuration
        lg = np.zeros((n, 3, 3))
        bm = np.zeros((n, 3, 3))
        specialize(corrected_velocity_gradient, parallel=True, kernel_dwdr=dw,
                   space_dim=DIM_CONSTANTS[dim])(
            ctx.xe, ctx.v_drift, *ctx.pair_masses(sim), ctx.rho_e(sim), ctx.h_e(sim),
            nl.offsets, nbrs, n, opts.kernel_correction != "none", lg, bm)
        g = np.zeros(n)
        for sl, model in self.material_ranges(sim):
            if sl.stop > sl.start:
                shear, _, _, coeffs, _ = self.model_kernels(model)
                if model is None:
                    coeffs = np.array([0.0, 0.0])
                g[sl] = specialize(_shear_pass, shear_fn=shear)(sl.start, sl.stop, st.rho, st.T,
                                                                st.p, st.phase, coeffs)
        self._g = g
        self._jslot = jslot
        self._slot_of = slot_of
        self._lg = extend_tensor(lg, src, sign)
        self._gsh = ctx.ext(g)
        d_out = self._out_of_plane_rate(sim, ctx)
        self._dout = ctx.ext(d_out)
        # every live slot is written below; the padding keeps its zeros
        r1, rate1 = x.get("vsp_dS"), x.get("vsp_rate")
        if not same_rows or r1 is None or r1.shape != new_s.shape:
            r1 = np.zeros_like(new_s)
        if not same_rows or rate1 is None or rate1.shape != new_ep.shape:
            rate1 = np.zeros(new_s.shape[:2])
        specialize(vsp_stress_rates, parallel=True, space_dim=DIM_CONSTANTS[dim])(
            ctx.xe, ctx.v_drift, self._lg, self._gsh, self._dout, nl.offsets, nbrs, slot_of,
            new_s, new_d, n, bool(opts.vsp_bond_stretch), r1, rate1)
        s_pred = self._s_pred  # only live slots are read
        if s_pred is None or s_pred.shape != new_s.shape:
            s_pred = np.zeros_like(new_s)
        rho_e, p_e, t_e, ph_e = ctx.rho_e(sim), ctx.ext(st.p), ctx.ext(st.T), ctx.ext(st.phase)
        for sl, model in self.material_ranges(sim):
            if sl.stop <= sl.start:
                continue
            _, flow, _, coeffs, _ = self.model_kernels(model)
            if model is None:
                coeffs = np.array([0.0, 0.0])
            # the cap takes the rate the flow stress takes: total, or the last plastic rate
            rate_cap = new_rate_p if self.plastic_rate(model) else rate1
            specialize(vsp_predict, parallel=True, flow_fn=flow, space_dim=DIM_CONSTANTS[dim])(
                sl.start, sl.stop, float(ctx.dt), nbrs, jslot, new_key, new_s, r1, new_ep,
                new_d, rate_cap, rho_e, p_e, t_e, ph_e, coeffs, s_pred)
        self._s_pred = s_pred
        self._r1 = r1
        self._rate1 = rate1
        # artificial stress from the particle-mean stress, projected on the line of centres
        rm = np.zeros((n, 3, 3))
        eps_as = float(opts.artificial_stress)
        if eps_as > 0.0:
            _particle_artificial(n, x["S"], st.p, st.rho, st.phase, x["damage"], frac_limit,
                                 eps_as, dim, rm)
        self._use_as = bool(eps_as > 0.0 and np.any(rm != 0.0))
        if self._cyl:
            # the particle's hoop stress S_tt = -(S_rr + S_zz) from the mean of the stress
            # the forces see (its own stress points, kernel-weighted as x["S"])
            s_bar = np.zeros((n, nc))
            w_fn, _ = sim.models.kernel.functions()
            specialize(vsp_particle_mean, parallel=True, kernel_w=w_fn,
                       space_dim=DIM_CONSTANTS[dim])(
                n, ctx.xe, ctx.h_e(sim), nbrs, jslot, new_key, contact, s_pred, s_bar)
            self._s_tt = -(s_bar[:, 0] + s_bar[:, 1])
        self._rm = extend_tensor(rm, src, sign)
        mode = opts.vsp_shear_correction
        iso = isotropic_correction(dim)
        if mode == "lattice":
            kiso = iso_moment(dim)
            kinv = np.zeros((n, nc, nc))
            specialize(vsp_moment_inverse, parallel=True, kernel_dwdr=dw,
                       space_dim=DIM_CONSTANTS[dim])(
                ctx.xe, ext_m, ctx.rho_e(sim), ctx.h_e(sim), nl.offsets, nbrs, n, iso,
                float(np.linalg.det(kiso)), float(np.trace(kiso)), kinv)
            self._kinv = extend_packed_matrix(kinv, src, sign, dim)
        else:
            self._kinv = np.broadcast_to(iso, (ctx.xe.shape[0], nc, nc))
        self._xe = ctx.xe
        self._src = src
        self._nbrs = nbrs

    def _rows_match(self, offsets, keys, key_rows) -> bool:
        """True when the stress-point rows ``key_rows`` are exactly those the neighbour
        list (``offsets``, ``keys``) gives, laid out by the last remap's slots."""
        return (self._slot_of is not None and np.array_equal(self._offsets, offsets)
                and vsp_rows_match(offsets, keys, offsets.shape[0] - 1, self._slot_of,
                                   key_rows))

    def _remap(self, sim, ctx, sign, keys, contact, frac_limit):
        """New stress-point rows for a changed neighbour list (into ``state.extra``):
        persisting pairs keep their state, new ones start from the particle means.
        Returns (jslot, slot_of)."""
        st = sim.state
        x = st.extra
        n, dim, nc = st.n, self.dim, self.nc
        nl, src = ctx.nl, ctx.src
        ntot = nl.offsets[n]
        counts = np.diff(nl.offsets[: n + 1])
        kmax = int(counts.max()) if n else 0
        new_key = np.empty((n, kmax), dtype=np.int64)
        new_s = np.zeros((n, kmax, nc))
        new_ep = np.zeros((n, kmax))
        new_d = np.zeros((n, kmax))
        new_rate = np.zeros((n, kmax))
        new_rate_p = np.zeros((n, kmax))
        slot_of = np.full(ntot, -1, dtype=np.int64)
        jslot = np.zeros((n, kmax), dtype=np.int64)
        old_key = x["vsp_key"]
        if old_key.shape[1] == 0:
            old_key = np.full((n, 1), MAXKEY, dtype=np.int64)
            old_s = np.zeros((n, 1, nc))
            old_ep = np.zeros((n, 1))
            old_d = np.zeros((n, 1))
            old_rate = np.zeros((n, 1))
            old_rate_p = np.zeros((n, 1))
        else:
            old_s, old_ep, old_d = x["vsp_S"], x["vsp_eps_p"], x["vsp_damage"]
            old_rate = x["vsp_rate"]
            old_rate_p = x.get("vsp_rate_p")
            if old_rate_p is None or old_rate_p.shape != old_key.shape:  # older snapshot
                old_rate_p = np.zeros(old_key.shape)
        init_s = extend_packed(x["S"], src, sign, dim)
        init_ep = ctx.ext(x["eps_p"])
        init_d = ctx.ext(x["damage"])
        vsp_remap(nl.offsets, keys, n, old_key, old_s, old_ep, old_d, old_rate, old_rate_p,
                  contact, kmax, new_key, new_s, new_ep, new_d, new_rate, new_rate_p,
                  slot_of, jslot)
        vsp_init_new(n, kmax, nl.offsets, nl.indices, jslot, new_key, init_s, init_ep, init_d,
                     frac_limit, new_s, new_ep, new_d)
        x["vsp_key"], x["vsp_S"], x["vsp_eps_p"], x["vsp_damage"] = new_key, new_s, new_ep, new_d
        x["vsp_rate"] = new_rate
        x["vsp_rate_p"] = new_rate_p
        return jslot, slot_of

    def rates(self, sim, ctx: EvalContext) -> bool:
        st = sim.state
        x = st.extra
        w, dw = sim.models.kernel.functions()
        visc = sim.models.viscosity
        n = st.n
        mu_max = np.zeros(n)
        r1, rate = self._r1, self._rate1
        loop = specialize(vsp_rates, parallel=True, kernel_w=w, kernel_dwdr=dw,
                          visc_pi=visc.pair_function(), space_dim=DIM_CONSTANTS[self.dim])
        if self._cyl:
            # hoop force and work (Simulation.add_ring_hoop), its kernel sum made in the
            # force loop; a fractured particle carries no hoop tension (p -> max(p, 0),
            # S_tt = 0 already on its broken stress points)
            p_h = st.p
            broken = x["damage"] >= float(self.opts.fractured_fraction)
            if broken.any():
                p_h = np.where(broken, np.maximum(st.p, 0.0), st.p)
            hoop_w = sim.hoop_weights(ctx.src, p_h, self._s_tt)
        else:
            hoop_w = np.zeros(0)
        hoop_sum = np.zeros(n if self._cyl else 0)
        loop(ctx.xe, ctx.ve, *ctx.pair_masses(sim), ctx.h_e(sim), ctx.rho_e(sim),
             ctx.ext(st.p), ctx.ext(st.cs), self._rm, self._kinv, ctx.nl.offsets,
             ctx.nl.indices, self._slot_of, self._s_pred, x["vsp_damage"], n,
             visc.coefficients(), self._use_as,
             float(self.opts.artificial_stress_exponent), 1.0 / self.h_factor,
             self.opts.vsp_shear_correction != "none", hoop_w, st.a, st.dedt, mu_max,
             hoop_sum)
        if self._cyl:
            sim.add_ring_hoop(ctx.nl, ctx.xe, ctx.src, p_h, self._s_tt, self._hoop_rate_ve,
                              hoop_sum=hoop_sum)
        inactive = ~st.active
        if inactive.any():
            st.a[inactive] = 0.0
            st.dedt[inactive] = 0.0
            r1[inactive] = 0.0
        x["vsp_dS"] = r1
        x["vsp_rate"] = rate
        self._mu_max = mu_max
        sim._mu_max = mu_max
        return True

    def end_step(self, sim, dt):
        st = sim.state
        x = st.extra
        w, _ = sim.models.kernel.functions()
        src = self._src

        def ext(arr):
            return extend_to_ghosts(arr, src)

        rho_e, p_e, t_e, ph_e, h_e = (ext(a) for a in (st.rho, st.p, st.T, st.phase, st.h))
        for sl, model in self.material_ranges(sim):
            if sl.stop <= sl.start:
                continue
            shear, flow, fail, coeffs, fstress = self.model_kernels(model)
            if model is None:
                coeffs = np.array([0.0, 0.0])
            specialize(vsp_return, parallel=True, kernel_w=w, shear_fn=shear, fail_fn=fail,
                       return_fn=return_function(flow), space_dim=DIM_CONSTANTS[self.dim])(
                       sl.start, sl.stop, float(dt), self._xe, h_e, self._nbrs, self._jslot,
                       x["vsp_key"], self._contact_e, x["vsp_S"], x["vsp_dS"],
                       x["vsp_eps_p"], x["vsp_damage"], x["vsp_rate"], x["vsp_rate_p"],
                       self.plastic_rate(model), rho_e, p_e, t_e, ph_e, coeffs, fstress,
                       float(self.opts.fractured_fraction), self._cyl, x["S"], x["eps_p"],
                       x["damage"],
                       x["eps_rate"], x["eps_rate_p"], x["plastic_work"], x["state_code"])


def _shear_pass(lo, hi, rho, T, p, phase, coeffs):
    out = np.zeros(hi - lo)
    for i in range(lo, hi):
        out[i - lo] = 0.0 if phase[i] >= 1 else shear_fn(rho[i], T[i], p[i], coeffs)
    return out


@njit
def _never_tensile_3d(s, p):
    """True when the 3-D total stress -p I + S (packed S) has no positive principal value
    by Gershgorin's bound (every row's diagonal plus its off-diagonal magnitudes <= 0)."""
    a3, a4, a5 = abs(s[3]), abs(s[4]), abs(s[5])
    return (s[0] - p + a3 + a4 <= 0.0 and s[1] - p + a3 + a5 <= 0.0
            and s[2] - p + a4 + a5 <= 0.0)


@njit_parallel
def _particle_artificial(n, s_mean, p, rho, phase, dmg, frac_limit, eps, dim, rm):
    """Per particle the artificial stress of its mean stress (``artificial_stress_tensor``;
    rm stays 0 where it is). In 3-D the eigen-decomposition is skipped where no principal
    stress can be tensile (R = 0 there)."""
    for i in prange(n):
        if phase[i] >= 1 or dmg[i] >= frac_limit:
            continue
        if dim == 3 and _never_tensile_3d(s_mean[i], p[i]):
            continue
        tmp = np.empty((3, 3))
        artificial_stress_tensor(s_mean[i], p[i], rho[i], eps, dim, tmp)
        for a in range(3):
            for b in range(3):
                rm[i, a, b] = tmp[a, b]


_ = unpack3
