"""Solid mechanics: deviatoric stress with strength, fracture and a tensile-instability
remedy, in two formulations selected by ``solid.formulation`` (docs/solid.md):

* ``tensor`` (this module): a deviatoric stress tensor S per particle, advanced with the
  Jaumann rate from an SPH velocity gradient, von Mises radial return after every step,
  stress in the momentum and energy equations of one combined pair loop (pressure,
  viscosity, stress and Monaghan/Gray artificial stress);
* ``vsp`` (``sphc_core.vsp``): SPHC's virtual stress points, one per particle pair.

Conventions. Deviators are stored packed per particle, ``nc`` components:
1-D ``[xx]``; 2-D ``[xx, yy, xy]``; 3-D ``[xx, yy, zz, xy, xz, yz]``. They are full 3-D
trace-free deviators: the missing normal components follow from tr S = 0 (2-D planar is
plane strain, S_zz = -(S_xx + S_yy); 1-D is uniaxial strain, S_yy = S_zz = -S_xx / 2), so
von Mises and the longitudinal modulus K + 4G/3 are those of the 3-D material. In an
axisymmetric run the implied component is the hoop stress S_theta (the hook is the
out-of-plane strain rate ``d_out``, zero in planar geometry).

Energy: the specific internal energy e receives the full stress power (pairwise split,
exactly conservative with the momentum equation), so e contains the elastic shear energy
and the plastic work; ``plastic_work`` and ``elastic_energy`` are diagnostics of those
parts. A radial return leaves e unchanged (the dissipated elastic energy becomes heat).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .boundaries import extend_to_ghosts
from .errors import ConfigError, PluginError
from .jit import DIM_CONSTANTS, njit, prange
from .specialize import specialize
from .sph import ring_pair_weights
from .stages import EvalContext, Stage
from .state import active_index

# Plugin functions the loop templates call; bound per run by ``specialize`` (None here).
# ``return_fn`` is ``plastic_return`` compiled for the model's flow (``return_function``).
kernel_w = kernel_dwdr = visc_pi = shear_fn = flow_fn = fail_fn = return_fn = None

if TYPE_CHECKING:
    from .simulation import Models, Simulation

#: state colour code of the study's pictures (``state_code`` extra)
STATE_SOLID, STATE_PLASTIC, STATE_FRACTURED, STATE_MELTED, STATE_VAPOUR = 0, 1, 2, 3, 4
STATE_CODES = {STATE_SOLID: "solid (elastic)", STATE_PLASTIC: "plastic (has yielded)",
               STATE_FRACTURED: "fractured", STATE_MELTED: "melted (liquid)",
               STATE_VAPOUR: "vapour (phase >= 2)"}

#: packed component index pairs per dimension
COMPONENTS = {1: ((0, 0),), 2: ((0, 0), (1, 1), (0, 1)),
              3: ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))}
COMPONENT_NAMES = {1: "xx", 2: "xx, yy, xy", 3: "xx, yy, zz, xy, xz, yz"}


def n_components(dim: int) -> int:
    return len(COMPONENTS[dim])


def component_arrays(dim: int) -> tuple[np.ndarray, np.ndarray]:
    ia = np.array([a for a, _ in COMPONENTS[dim]], dtype=np.int64)
    ib = np.array([b for _, b in COMPONENTS[dim]], dtype=np.int64)
    return ia, ib


# ---------------------------------------------------------------------------------------
# small tensor helpers (numba)
# ---------------------------------------------------------------------------------------


@njit
def unpack3(s, dim, out):
    """Packed deviator -> full 3x3 trace-free matrix ``out``."""
    for a in range(3):
        for b in range(3):
            out[a, b] = 0.0
    if dim == 1:
        out[0, 0] = s[0]
        out[1, 1] = -0.5 * s[0]
        out[2, 2] = -0.5 * s[0]
    elif dim == 2:
        out[0, 0] = s[0]
        out[1, 1] = s[1]
        out[0, 1] = s[2]
        out[1, 0] = s[2]
        out[2, 2] = -(s[0] + s[1])
    else:
        out[0, 0] = s[0]
        out[1, 1] = s[1]
        out[2, 2] = s[2]
        out[0, 1] = s[3]
        out[1, 0] = s[3]
        out[0, 2] = s[4]
        out[2, 0] = s[4]
        out[1, 2] = s[5]
        out[2, 1] = s[5]


@njit
def von_mises(s, dim):
    """sigma_eq = sqrt(3/2 S:S) of a packed deviator (implied components included)."""
    if dim == 1:
        return 1.5 * abs(s[0])
    if dim == 2:
        zz = -(s[0] + s[1])
        q = s[0] * s[0] + s[1] * s[1] + zz * zz + 2.0 * s[2] * s[2]
    else:
        q = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]
             + 2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]))
    return math.sqrt(1.5 * q)


@njit
def deviator_rate(lg, s, shear, d_out, dim, out, sm, w):
    """Jaumann rate 2G (D - tr D / 3) + Omega S - S Omega, packed into ``out``.

    ``lg`` is the velocity gradient dv_a/dx_b (3x3, rows and columns >= dim ignored),
    ``s`` the packed deviator, ``d_out`` the out-of-plane strain rate (v_r / r in an
    axisymmetric run, 0 in planar geometry: plane strain). ``sm`` and ``w`` are 3x3
    scratch arrays. Returns the equivalent strain rate sqrt(2/3 D':D')."""
    tr = d_out
    for a in range(dim):
        tr += lg[a, a]
    third = tr / 3.0
    if dim == 1:
        q = (lg[0, 0] - third) ** 2 + 2.0 * third * third
        out[0] = 2.0 * shear * (lg[0, 0] - third)
        return math.sqrt(2.0 / 3.0 * q)
    q = 0.0
    for a in range(dim):
        for b in range(dim):
            dab = 0.5 * (lg[a, b] + lg[b, a])
            if a == b:
                dab -= third
            q += dab * dab
    if dim == 2:
        q += (d_out - third) ** 2
        w01 = 0.5 * (lg[0, 1] - lg[1, 0])  # Omega_xy; Omega_yx = -w01
        sxx, syy, sxy = s[0], s[1], s[2]
        # (Omega S - S Omega)_xx = 2 w01 sxy ; _yy = -2 w01 sxy ; _xy = w01 (syy - sxx)
        out[0] = 2.0 * shear * (lg[0, 0] - third) + 2.0 * w01 * sxy
        out[1] = 2.0 * shear * (lg[1, 1] - third) - 2.0 * w01 * sxy
        out[2] = shear * (lg[0, 1] + lg[1, 0]) + w01 * (syy - sxx)
        return math.sqrt(2.0 / 3.0 * q)
    unpack3(s, 3, sm)
    for a in range(3):
        for b in range(3):
            w[a, b] = 0.5 * (lg[a, b] - lg[b, a])
    for c in range(6):
        if c < 3:
            a = c
            b = c
        elif c == 3:
            a, b = 0, 1
        elif c == 4:
            a, b = 0, 2
        else:
            a, b = 1, 2
        val = shear * (lg[a, b] + lg[b, a])
        if a == b:
            val -= 2.0 * shear * third
        for k in range(3):
            val += w[a, k] * sm[k, b] - sm[a, k] * w[k, b]
        out[c] = val
    return math.sqrt(2.0 / 3.0 * q)


@njit
def sym_eig2(a, b, c):
    """Eigenvalues (l1 >= l2) and the unit eigenvector angle of [[a, c], [c, b]]."""
    mean = 0.5 * (a + b)
    rad = math.sqrt(0.25 * (a - b) ** 2 + c * c)
    theta = 0.5 * math.atan2(2.0 * c, a - b)
    return mean + rad, mean - rad, theta


@njit
def max_principal(s, p, dim):
    """Largest principal value of the total stress -p I + S (full 3-D, implied parts
    included)."""
    sm = np.empty((3, 3))
    unpack3(s, dim, sm)
    for a in range(3):
        sm[a, a] -= p
    if dim == 1:
        return max(sm[0, 0], sm[1, 1])
    if dim == 2:
        l1, _, _ = sym_eig2(sm[0, 0], sm[1, 1], sm[0, 1])
        return max(l1, sm[2, 2])
    return np.linalg.eigvalsh(sm)[2]


#: ``StrengthModel.rate_measure`` values (docs/solid.md, "Strain rate of the flow stress")
RATE_MEASURES = ("total", "plastic")

#: iteration cap and relative residual of the implicit (plastic-rate) return
RETURN_MAX_ITER = 50
RETURN_RTOL = 1e-12


def plastic_return(plastic_rate, seq, g, eps_p, eps_rate, dt, T, p, rho, coeffs):
    """Plastic increment of the von Mises radial return of one stress state; a template
    on the strength model's ``flow_fn`` (``return_function`` compiles it), called by the
    return loops of both formulations as ``return_fn``. Y below is ``flow_fn`` at the
    given T, p, rho.

    ``seq`` is the trial von Mises stress (Pa), ``g`` the shear modulus (Pa, > 0),
    ``eps_p`` the plastic strain before the step, ``eps_rate`` the total equivalent strain
    rate (1/s), ``dt`` the step (s). Returns ``(d_eps_p, y, rate)``: the plastic increment
    (0: elastic), the returned von Mises stress (the deviator is scaled by y / seq) and the
    strain rate the flow stress took (for the failure strain).

    * total rate (``plastic_rate`` False): explicit, y = Y(eps_p, eps_rate),
      d_eps_p = (seq - y) / 3G.
    * plastic rate: y = seq - 3 G d_eps_p with d_eps_p the root of
      F(d) = seq - 3 G d - Y(eps_p + d, d / dt) (the consistency condition; Johnson &
      Cook 1983 take the plastic rate). Elastic when seq <= Y(eps_p, 0). F is strictly
      decreasing (Y does not decrease with strain or rate), F(0) = seq - Y(eps_p, 0)
      > 0 and F(d_hi) <= 0 at d_hi = (seq - Y(eps_p, 0)) / 3G, so the root is
      bracketed in [0, d_hi]. Brent's method (inverse quadratic interpolation, secant or
      bisection, always inside the bracket; robust at the kink of a rate term's
      max(rate / rate0, 1)) finds it to |F| <= ``RETURN_RTOL`` seq or a bracket
      ``RETURN_RTOL`` d wide, in at most ``RETURN_MAX_ITER`` flow evaluations after the
      bracket's two (on 6,000 sampled Johnson-Cook copper states: 9-10 on average, 30 at
      most)."""
    if not plastic_rate:
        y = flow_fn(eps_p, eps_rate, T, p, rho, coeffs)
        if seq > y:
            return (seq - y) / (3.0 * g), y, eps_rate
        return 0.0, y, eps_rate
    y0 = flow_fn(eps_p, 0.0, T, p, rho, coeffs)
    if seq <= y0:
        return 0.0, y0, 0.0
    inv_dt = 1.0 / dt if dt > 0.0 else 0.0
    # Brent's method (Brent 1973, "zeroin") on [a, b] = [0, (seq - y0) / 3G]
    a = 0.0
    f_a = seq - y0
    b = f_a / (3.0 * g)
    f_b = y0 - flow_fn(eps_p + b, b * inv_dt, T, p, rho, coeffs)
    if f_b >= 0.0:  # no hardening over the bracket: the root is its end
        return b, seq - 3.0 * g * b, b * inv_dt
    tol_f = RETURN_RTOL * seq
    c = a
    f_c = f_a
    step = b - a
    step_old = step
    for _ in range(RETURN_MAX_ITER):
        if (f_b > 0.0) == (f_c > 0.0):
            c = a
            f_c = f_a
            step = b - a
            step_old = step
        if abs(f_c) < abs(f_b):  # b is the best estimate, c the other bracket end
            a, b, c = b, c, b
            f_a, f_b, f_c = f_b, f_c, f_b
        tol_x = (2.0e-16 + 0.5 * RETURN_RTOL) * max(abs(b), 1e-300)
        half = 0.5 * (c - b)
        if abs(half) <= tol_x or abs(f_b) <= tol_f:
            break
        if abs(step_old) >= tol_x and abs(f_a) > abs(f_b):
            sr = f_b / f_a
            if a == c:  # secant
                pn = 2.0 * half * sr
                qd = 1.0 - sr
            else:  # inverse quadratic interpolation
                qa = f_a / f_c
                rb = f_b / f_c
                pn = sr * (2.0 * half * qa * (qa - rb) - (b - a) * (rb - 1.0))
                qd = (qa - 1.0) * (rb - 1.0) * (sr - 1.0)
            if pn > 0.0:
                qd = -qd
            pn = abs(pn)
            if 2.0 * pn < min(3.0 * half * qd - abs(tol_x * qd), abs(step_old * qd)):
                step_old = step
                step = pn / qd
            else:
                step = half
                step_old = step
        else:
            step = half
            step_old = step
        a = b
        f_a = f_b
        b += step if abs(step) > tol_x else math.copysign(tol_x, half)
        f_b = seq - 3.0 * g * b - flow_fn(eps_p + b, b * inv_dt, T, p, rho, coeffs)
    d = b
    return d, seq - 3.0 * g * d, d * inv_dt


def return_function(flow):
    """``plastic_return`` compiled for the njit flow function ``flow`` (cached on disk)."""
    return specialize(plastic_return, flow_fn=flow)


@njit
def artificial_stress_weight(f, quartic, exponent):
    """f^n, the artificial-stress weight of a pair (f = W(r)/W(dp)); the usual n = 4 as two
    squarings (a general power is slow in the pair loops)."""
    if quartic:
        f *= f
        return f * f
    return f ** exponent


@njit
def artificial_stress_tensor(s, p, rho, eps, dim, out):
    """Monaghan (2000) / Gray, Monaghan & Swift (2001) artificial stress R (dim x dim into
    ``out``): in the principal frame of the in-plane total stress, R' = -eps sigma' / rho^2
    where sigma' > 0 (tension), 0 otherwise."""
    for a in range(3):
        for b in range(3):
            out[a, b] = 0.0
    if eps == 0.0:
        return
    r2 = rho * rho
    if dim == 1:
        sig = s[0] - p
        if sig > 0.0:
            out[0, 0] = -eps * sig / r2
        return
    if dim == 2:
        l1, l2, th = sym_eig2(s[0] - p, s[1] - p, s[2])
        c = math.cos(th)
        sn = math.sin(th)
        r1 = -eps * l1 / r2 if l1 > 0.0 else 0.0
        rr2 = -eps * l2 / r2 if l2 > 0.0 else 0.0
        out[0, 0] = r1 * c * c + rr2 * sn * sn
        out[1, 1] = r1 * sn * sn + rr2 * c * c
        out[0, 1] = (r1 - rr2) * c * sn
        out[1, 0] = out[0, 1]
        return
    sm = np.empty((3, 3))
    unpack3(s, 3, sm)
    for a in range(3):
        sm[a, a] -= p
    vals, vecs = np.linalg.eigh(sm)
    for k in range(3):
        if vals[k] > 0.0:
            rk = -eps * vals[k] / r2
            for a in range(3):
                for b in range(3):
                    out[a, b] += rk * vecs[a, k] * vecs[b, k]


# ---------------------------------------------------------------------------------------
# velocity gradient and correction matrix (one pass over particles)
# ---------------------------------------------------------------------------------------


def corrected_velocity_gradient(x, v, ma, mb, rinv, rho, h, offsets, nbrs, n_real, correct,
                                lg_out, b_out):
    """Template (``kernel_dwdr`` and ``space_dim``, the dimension as a compile-time
    constant (``jit.DIM_CONSTANTS``), bound by ``specialize``), scalar accumulators in 2-D.

    L_i = [sum_j (w_ij/rho_i) (v_j - v_i) (x) grad_i W_ij] . B_i with the correction
    B_i = [sum_j (w_ij/rho_i) (x_j - x_i) (x) grad_i W_ij]^-1 (exact for linear velocity
    fields; Randles & Libersky 1996, Bonet & Lok 1999). B_i = I when ``correct`` is False
    or the matrix is ill-conditioned (fewer than dim independent neighbour directions).
    w_ij = m_j, or in cylindrical runs the ring density's weight of j in i
    (``sph.ring_pair_weights`` from ``ma, mb, rinv``), which makes the stress force
    of ``tensor_rates`` the exact partner of this L."""
    # a constant: the loops over dimensions unroll (run-time bounds ran ~2x slower)
    dim = space_dim()  # noqa: F821 (bound by specialize)
    for i in prange(n_real):
        if dim != 2:
            gm = np.zeros((3, 3))
            lm = np.zeros((3, 3))
            for k in range(offsets[i], offsets[i + 1]):
                j = nbrs[k]
                r2 = 0.0
                for d in range(dim):
                    dx = x[i, d] - x[j, d]
                    r2 += dx * dx
                if r2 == 0.0:
                    continue
                r = math.sqrt(r2)
                wm = ring_pair_weights(ma, mb, rinv[i], j)[0]
                w = wm / rho[i] * kernel_dwdr(r, 0.5 * (h[i] + h[j]), dim) / r
                for a in range(dim):
                    for b in range(dim):
                        gb = w * (x[i, b] - x[j, b])
                        gm[a, b] += (x[j, a] - x[i, a]) * gb
                        lm[a, b] += (v[j, a] - v[i, a]) * gb
            bm = np.eye(3)
            if correct:
                tr = 0.0
                for a in range(dim):
                    tr += gm[a, a]
                if tr > 0.0 and dim == 1:
                    if gm[0, 0] > 0.05 * tr:
                        bm[0, 0] = 1.0 / gm[0, 0]
                elif tr > 0.0:
                    # symmetrised inverse from the cofactors (np.linalg's det and inv per
                    # particle cost more than the pair sums): B = (C + C^T) / (2 det G)
                    c00 = gm[1, 1] * gm[2, 2] - gm[1, 2] * gm[2, 1]
                    c01 = gm[1, 2] * gm[2, 0] - gm[1, 0] * gm[2, 2]
                    c02 = gm[1, 0] * gm[2, 1] - gm[1, 1] * gm[2, 0]
                    det = gm[0, 0] * c00 + gm[0, 1] * c01 + gm[0, 2] * c02
                    if det > 0.05 * (tr / dim) ** dim:
                        c10 = gm[0, 2] * gm[2, 1] - gm[0, 1] * gm[2, 2]
                        c11 = gm[0, 0] * gm[2, 2] - gm[0, 2] * gm[2, 0]
                        c12 = gm[0, 1] * gm[2, 0] - gm[0, 0] * gm[2, 1]
                        c20 = gm[0, 1] * gm[1, 2] - gm[0, 2] * gm[1, 1]
                        c21 = gm[0, 2] * gm[1, 0] - gm[0, 0] * gm[1, 2]
                        c22 = gm[0, 0] * gm[1, 1] - gm[0, 1] * gm[1, 0]
                        f = 0.5 / det
                        bm[0, 0] = 2.0 * f * c00
                        bm[1, 1] = 2.0 * f * c11
                        bm[2, 2] = 2.0 * f * c22
                        bm[0, 1] = bm[1, 0] = f * (c01 + c10)
                        bm[0, 2] = bm[2, 0] = f * (c02 + c20)
                        bm[1, 2] = bm[2, 1] = f * (c12 + c21)
            for a in range(3):
                for b in range(3):
                    acc = 0.0
                    if a < dim and b < dim:
                        for c in range(dim):
                            acc += lm[a, c] * bm[c, b]
                    lg_out[i, a, b] = acc
                    b_out[i, a, b] = bm[a, b]
            continue
        xi = x[i, 0]
        yi = x[i, 1]
        vxi = v[i, 0]
        vyi = v[i, 1]
        hi = h[i]
        g00 = g01 = g10 = g11 = 0.0
        l00 = l01 = l10 = l11 = 0.0
        for k in range(offsets[i], offsets[i + 1]):
            j = nbrs[k]
            dx = xi - x[j, 0]
            dy = yi - x[j, 1]
            r2 = dx * dx + dy * dy
            if r2 == 0.0:
                continue
            r = math.sqrt(r2)
            wm = ring_pair_weights(ma, mb, rinv[i], j)[0]
            w = wm * kernel_dwdr(r, 0.5 * (hi + h[j]), 2) / r
            gx = w * dx
            gy = w * dy
            g00 -= dx * gx
            g01 -= dx * gy
            g10 -= dy * gx
            g11 -= dy * gy
            dvx = v[j, 0] - vxi
            dvy = v[j, 1] - vyi
            l00 += dvx * gx
            l01 += dvx * gy
            l10 += dvy * gx
            l11 += dvy * gy
        inv_rho = 1.0 / rho[i]
        g00 *= inv_rho
        g01 *= inv_rho
        g10 *= inv_rho
        g11 *= inv_rho
        l00 *= inv_rho
        l01 *= inv_rho
        l10 *= inv_rho
        l11 *= inv_rho
        b00 = 1.0
        b01 = 0.0
        b11 = 1.0
        if correct:
            tr = g00 + g11
            det = g00 * g11 - g01 * g10
            if tr > 0.0 and det > 0.05 * (0.5 * tr) ** 2:
                b00 = g11 / det
                b11 = g00 / det
                b01 = -0.5 * (g01 + g10) / det
        for a in range(3):
            for b in range(3):
                lg_out[i, a, b] = 0.0
                b_out[i, a, b] = 0.0
        lg_out[i, 0, 0] = l00 * b00 + l01 * b01
        lg_out[i, 0, 1] = l00 * b01 + l01 * b11
        lg_out[i, 1, 0] = l10 * b00 + l11 * b01
        lg_out[i, 1, 1] = l10 * b01 + l11 * b11
        b_out[i, 0, 0] = b00
        b_out[i, 0, 1] = b01
        b_out[i, 1, 0] = b01
        b_out[i, 1, 1] = b11
        b_out[i, 2, 2] = 1.0


# ---------------------------------------------------------------------------------------
# ghosts: parity of mirror images and image codes
# ---------------------------------------------------------------------------------------


def ghost_images(sim: Simulation, xe: np.ndarray, src: np.ndarray | None
                 ) -> tuple[np.ndarray, np.ndarray]:
    """(sign (G, 3), code (G,)) of the boundary ghosts in ``xe[n:]``, from the simulation's
    ghost plan (``boundaries.GhostPlan``).

    sign[g, a] = -1 where the ghost is a mirror image across a wall normal to axis a (a
    tensor component T_ab of the ghost is s_a s_b T_ab of its source). code encodes the
    image per axis (0 none, 1 lower wall, 2 upper wall, 3 periodic +, 4 periodic -) in
    base 5; (source, code) identifies a ghost across neighbour-list rebuilds."""
    n = sim.state.n
    if src is None or xe.shape[0] == n:
        return np.ones((0, 3)), np.zeros(0, dtype=np.int64)
    plan = sim.ghost_plan
    dim = xe.shape[1]
    sign = np.ones((plan.n, 3))
    sign[:, :dim] = plan.flip
    return sign, plan.code


def extend_tensor(arr: np.ndarray, src: np.ndarray | None, sign: np.ndarray) -> np.ndarray:
    """(n, 3, 3) per-particle tensors extended to the ghosts with mirror parity."""
    if src is None:
        return arr
    ext = np.empty((src.shape[0], 3, 3))
    ext[: arr.shape[0]] = arr
    image_tensors(ext, src, sign, arr.shape[0])
    return ext


@njit
def image_tensors(ext, src, sign, n):
    """The ghost rows ``ext[n:]`` of (n + G, 3, 3) tensors from their sources' rows
    ``ext[:n]``, with mirror parity (in place)."""
    for g in range(src.shape[0] - n):
        j = src[n + g]
        for a in range(3):
            for b in range(3):
                ext[n + g, a, b] = ext[j, a, b] * (sign[g, a] * sign[g, b])


def extend_packed(arr: np.ndarray, src: np.ndarray | None, sign: np.ndarray,
                  dim: int) -> np.ndarray:
    """(n, nc) packed deviators extended to the ghosts with mirror parity."""
    if src is None:
        return arr
    n = arr.shape[0]
    ext = extend_to_ghosts(arr, src)
    if sign.shape[0]:
        for c, (a, b) in enumerate(COMPONENTS[dim]):
            ext[n:, c] *= sign[:, a] * sign[:, b]
    return ext


# ---------------------------------------------------------------------------------------
# tensor formulation kernels
# ---------------------------------------------------------------------------------------


def _tensor_particle_pass(lo, hi, dt, role, s_old, lg, bm, rho, p, T, phase, eps_p, damage, d_out,
                          eps_as, nc, coeffs, stress_force, plastic_rate, rate_p,
                          g_out, ds_out, rate_out, pm_out, rm_out, s_trial, s_out):
    """Per particle of one material: shear modulus, Jaumann rate at S_n, the trial stress
    S_n + dt dS/dt (drifted with the half-step velocity gradient ``lg``), the stress the
    force uses (the trial capped at the yield surface, at the total rate or, with
    ``plastic_rate``, at the last step's plastic rate ``rate_p``; zero when fractured,
    melted or vapour), P = S B / rho^2 and the artificial stress R.

    ``dt`` (n,): each particle's step. ``role`` (n,) (block time steps,
    ``EvalContext.roles``): 2 finishing a step; 1 in mid-step next to one, which keeps S,
    its rates and dS/dt (its ``lg`` is not computed) and only gets the force's stress, P
    and R at the present state; 0 untouched."""
    dim = space_dim()  # noqa: F821 (bound by specialize: the loops over it unroll)
    # chunks of 256 particles on the threads, each with its own scratch arrays
    for chunk in prange((hi - lo + 255) // 256):
        s = np.empty(nc)
        rtmp = np.empty((3, 3))
        sm = np.empty((3, 3))
        w = np.empty((3, 3))
        for i in range(lo + 256 * chunk, min(hi, lo + 256 * (chunk + 1))):
            if role[i] == 0:
                for c in range(nc):
                    s_trial[i, c] = s_old[i, c]
                continue
            fluid = phase[i] >= 1
            broken = damage[i] >= 1.0
            g = 0.0 if fluid else shear_fn(rho[i], T[i], p[i], coeffs)
            g_out[i] = g
            no_shear = fluid or broken or g <= 0.0
            for c in range(nc):
                s[c] = 0.0 if no_shear else s_old[i, c]
                s_trial[i, c] = s_old[i, c]
            if role[i] == 2:
                rate = deviator_rate(lg[i], s, g, d_out[i], dim, ds_out[i], sm, w)
                rate_out[i] = rate
                for c in range(nc):
                    if no_shear:
                        ds_out[i, c] = 0.0
                    else:
                        s[c] += dt[i] * ds_out[i, c]
                        s_trial[i, c] = s[c]
            else:
                rate = rate_out[i]  # in mid-step: the rate of its last step
            if not no_shear:
                y = flow_fn(eps_p[i], rate_p[i] if plastic_rate else rate, T[i], p[i], rho[i],
                            coeffs)
                seq = von_mises(s, dim)
                if seq > y:
                    f = y / seq if seq > 0.0 else 0.0
                    for c in range(nc):
                        s[c] *= f
            for c in range(nc):
                s_out[i, c] = s[c]
            unpack3(s, dim, sm)
            inv2 = 1.0 / (rho[i] * rho[i])
            for a in range(dim):
                for b in range(dim):
                    acc = 0.0
                    if stress_force:
                        for k in range(dim):
                            acc += sm[a, k] * bm[i, k, b]
                    else:
                        acc = sm[a, b]
                    pm_out[i, a, b] = acc * inv2
            artificial_stress_tensor(s, p[i], rho[i], eps_as, dim, rtmp)
            for a in range(dim):
                for b in range(dim):
                    rm_out[i, a, b] = rtmp[a, b]


def tensor_rates(x, v, ma, mb, rinv, h, rho, pr, cs, vf, pm, rm, offsets, nbrs, n_real, visc_coeffs,
                 use_as, as_exp, q0, hoop_w, a_out, dedt_out, mu_max_out, hoop_out, pair_out):
    """Momentum and energy with pressure, viscosity, deviatoric stress and artificial stress
    (Gray, Monaghan & Swift 2001, Eqs. 2-3 and 11); a template (``kernel_w``,
    ``kernel_dwdr``, ``visc_pi`` bound by ``specialize``):

    dv_i/dt = sum_j m_j [P_i + P_j + f^n (R_i + R_j) - (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) I]
              . grad_i W_ij,      P = S B / rho^2,  f = W(r_ij) / W(dp)
    de_i/dt = sum_j m_j [(p_i/rho_i^2 + Pi_ij/2) v_ij . grad_i W
              - 1/2 v_ij . (P_i + P_j + f^n (R_i + R_j)) . grad_i W]

    ``pr`` is p / rho^2 of each particle (extended), made once rather than for every pair.

    Pi_ij carries the viscosity's per-particle factor as (vf_i + vf_j) / 2 (1 without a
    switch). Every pair term is antisymmetric (momentum to round-off) and the stress and
    artificial stress work are split equally between i and j (total energy exact,
    semi-discrete). Cylindrical runs: m_j is w (the i terms) and w' (the j terms) of
    ``sph.ring_pair_weights``, (w + w')/2 on Pi; the stress force is then the partner of
    ``corrected_velocity_gradient``'s L and the pressure term that of the ring density
    (up to the quiet-start factor, as in planar runs; the hoop part:
    ``Simulation.add_ring_hoop``).
    f = W(r / h, 1) / W(q0, 1): kernels scale as W(r, h) = W(r / h, 1) / h^d.

    With ``hoop_w`` (extended, non-empty: cylindrical runs) it also sums
    hoop_out_i = sum_j hoop_w_j W_ij, self term included, for the hoop force
    (``Simulation.add_ring_hoop``) in the same pass; the same sum as ``sph.kernel_sums_and_rate``'s.
    A non-empty ``pair_out`` (nnz, 4) gets every pair's terms (acceleration, de/dt) in its
    list slot, for ``sph.pair_kicks`` (block time steps)."""
    dim = space_dim()  # noqa: F821 (bound by specialize: a constant, its branches fold)
    inv_wq0 = 1.0 / kernel_w(q0, 1.0, dim) if use_as else 0.0
    quartic = as_exp == 4.0
    hoop = hoop_w.shape[0] > 0
    store = pair_out.shape[0] > 0
    for i in prange(n_real):
        pr_i = pr[i]
        hoop_sum = hoop_w[i] * kernel_w(0.0, h[i], dim) if hoop else 0.0
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        de = 0.0
        mu_max = 0.0
        for k in range(offsets[i], offsets[i + 1]):
            j = nbrs[k]
            d0 = x[i, 0] - x[j, 0]
            w0 = v[i, 0] - v[j, 0]
            d1 = 0.0
            w1 = 0.0
            d2 = 0.0
            w2 = 0.0
            if dim > 1:
                d1 = x[i, 1] - x[j, 1]
                w1 = v[i, 1] - v[j, 1]
            if dim > 2:
                d2 = x[i, 2] - x[j, 2]
                w2 = v[i, 2] - v[j, 2]
            r2 = d0 * d0 + d1 * d1 + d2 * d2
            if hoop:
                hoop_sum += hoop_w[j] * kernel_w(math.sqrt(r2), 0.5 * (h[i] + h[j]), dim)
            if r2 == 0.0:
                if store:
                    pair_out[k, :] = 0.0
                continue
            vr = w0 * d0 + w1 * d1 + w2 * d2
            r = math.sqrt(r2)
            hij = 0.5 * (h[i] + h[j])
            dw_r = kernel_dwdr(r, hij, dim) / r
            pi_ij, mu = visc_pi(vr, r2, hij, 0.5 * (rho[i] + rho[j]), 0.5 * (cs[i] + cs[j]),
                                visc_coeffs)
            pi_ij *= 0.5 * (vf[i] + vf[j])
            if mu > mu_max:
                mu_max = mu
            fn = 0.0
            if use_as:
                fn = artificial_stress_weight(kernel_w(r / hij, 1.0, dim) * inv_wq0, quartic,
                                              as_exp)
            wi, wj = ring_pair_weights(ma, mb, rinv[i], j)
            pi_w = 0.5 * (wi + wj) * pi_ij
            iso = (wi * pr_i + wj * pr[j] + pi_w) * dw_r
            g0 = dw_r * d0
            g1 = dw_r * d1
            g2 = dw_r * d2
            # t_a = (w (P_i + f R_i) + w' (P_j + f R_j))_ab grad_b
            t0 = ((wi * (pm[i, 0, 0] + fn * rm[i, 0, 0]) + wj * (pm[j, 0, 0] + fn * rm[j, 0, 0]))
                  * g0)
            t1 = 0.0
            t2 = 0.0
            if dim > 1:
                t0 += (wi * (pm[i, 0, 1] + fn * rm[i, 0, 1])
                       + wj * (pm[j, 0, 1] + fn * rm[j, 0, 1])) * g1
                t1 = ((wi * (pm[i, 1, 0] + fn * rm[i, 1, 0])
                       + wj * (pm[j, 1, 0] + fn * rm[j, 1, 0])) * g0
                      + (wi * (pm[i, 1, 1] + fn * rm[i, 1, 1])
                         + wj * (pm[j, 1, 1] + fn * rm[j, 1, 1])) * g1)
            if dim > 2:
                t0 += (wi * (pm[i, 0, 2] + fn * rm[i, 0, 2])
                       + wj * (pm[j, 0, 2] + fn * rm[j, 0, 2])) * g2
                t1 += (wi * (pm[i, 1, 2] + fn * rm[i, 1, 2])
                       + wj * (pm[j, 1, 2] + fn * rm[j, 1, 2])) * g2
                t2 = ((wi * (pm[i, 2, 0] + fn * rm[i, 2, 0])
                       + wj * (pm[j, 2, 0] + fn * rm[j, 2, 0])) * g0
                      + (wi * (pm[i, 2, 1] + fn * rm[i, 2, 1])
                         + wj * (pm[j, 2, 1] + fn * rm[j, 2, 1])) * g1
                      + (wi * (pm[i, 2, 2] + fn * rm[i, 2, 2])
                         + wj * (pm[j, 2, 2] + fn * rm[j, 2, 2])) * g2)
            vtg = w0 * t0 + w1 * t1 + w2 * t2
            f0 = t0 - iso * d0
            f1 = t1 - iso * d1
            f2 = t2 - iso * d2
            dei = (wi * pr_i + 0.5 * pi_w) * dw_r * vr - 0.5 * vtg
            a0 += f0
            a1 += f1
            a2 += f2
            de += dei
            if store:
                pair_out[k, 0] = f0
                pair_out[k, 1] = f1
                pair_out[k, 2] = f2
                pair_out[k, 3] = dei
        a_out[i, 0] = a0
        if dim > 1:
            a_out[i, 1] = a1
        if dim > 2:
            a_out[i, 2] = a2
        dedt_out[i] = de
        mu_max_out[i] = mu_max
        if hoop:
            hoop_out[i] = hoop_sum


def _tensor_return(lo, hi, dt_of, plastic_rate, s, eps_p, eps_rate, damage, wp, rho, p, T,
                   phase, dim, nc, coeffs, frac_stress, rate_p_out, code_out):
    """Radial return to the von Mises surface (``plastic_return``), plastic strain, its
    rate d eps_p / dt, plastic work, damage, fracture and the state code, for particles
    lo..hi of one material, each after its step ``dt_of[i]`` (0: in mid-step, untouched)."""
    for chunk in prange((hi - lo + 255) // 256):  # chunks of 256 particles on the threads
        for i in range(lo + 256 * chunk, min(hi, lo + 256 * (chunk + 1))):
            dt = dt_of[i]
            if dt <= 0.0:
                continue
            rate_p_out[i] = 0.0
            if phase[i] >= 1:
                for c in range(nc):
                    s[i, c] = 0.0
                code_out[i] = 3 if phase[i] == 1 else 4
                continue
            if damage[i] >= 1.0:
                for c in range(nc):
                    s[i, c] = 0.0
                code_out[i] = 2
                continue
            g = shear_fn(rho[i], T[i], p[i], coeffs)
            if g <= 0.0:
                for c in range(nc):
                    s[i, c] = 0.0
                code_out[i] = 3
                continue
            seq = von_mises(s[i], dim)
            deps, y, rate = return_fn(plastic_rate, seq, g, eps_p[i], eps_rate[i], dt, T[i], p[i],
                                      rho[i], coeffs)
            if deps > 0.0:
                f = y / seq if seq > 0.0 else 0.0
                for c in range(nc):
                    s[i, c] *= f
                eps_p[i] += deps
                rate_p_out[i] = deps / dt if dt > 0.0 else 0.0
                wp[i] += y * deps / rho[i]
                seq_new = y
                if seq_new > 0.0:
                    ef = fail_fn(-p[i] / seq_new, rate, T[i], coeffs)
                    if ef < math.inf:
                        damage[i] += deps / ef if ef > 0.0 else 1.0
            if frac_stress < math.inf and damage[i] < 1.0:
                if max_principal(s[i], p[i], dim) >= frac_stress:
                    damage[i] = 1.0
            if damage[i] >= 1.0:
                damage[i] = 1.0
                for c in range(nc):
                    s[i, c] = 0.0
                code_out[i] = 2
            elif eps_p[i] > 0.0:
                code_out[i] = 1
            else:
                code_out[i] = 0


# ---------------------------------------------------------------------------------------
# the stages
# ---------------------------------------------------------------------------------------


class SolidStageBase(Stage):
    """What both formulations share: options, per-material strength models, state codes,
    the tension cut-off of fractured material and the longitudinal-wave time step."""

    def __init__(self, deck, models: Models):
        self.opts = deck.solid
        self.dim = deck.dim
        self.nc = n_components(self.dim)
        self.h_factor = deck.sph.h_factor
        self.strength = [m.strength for m in models.materials]
        for mat in models.materials:
            if mat.strength is not None:
                mat.strength.bind(mat.eos.reference_density)
                try:
                    mat.strength.coefficients()
                except ValueError as exc:
                    raise ConfigError(f"materials.{mat.key}.strength: {exc}") from None
                measure = getattr(mat.strength, "rate_measure", "total")
                if measure not in RATE_MEASURES:
                    raise PluginError(
                        f"materials.{mat.key}.strength: {type(mat.strength).__name__}."
                        f"rate_measure is {measure!r}; allowed: {', '.join(RATE_MEASURES)}")
        self._g = None
        self._buffers: dict[str, np.ndarray] = {}
        self._mu_max = None
        self._no_strength_fns = None

    # --- helpers -------------------------------------------------------------------------
    def _scratch(self, name: str, shape: tuple) -> np.ndarray:
        """A work array of this stage, allocated once per run."""
        buf = self._buffers.get(name)
        if buf is None or buf.shape != shape:
            buf = self._buffers[name] = np.zeros(shape)
        return buf

    def _scratch_rows(self, name: str, rows: int, tail: tuple) -> np.ndarray:
        """The first ``rows`` rows of a work array (rows, *tail) that grows as needed (the
        count of ghosts changes from one neighbour search to the next)."""
        buf = self._buffers.get(name)
        if buf is None or buf.shape[0] < rows or buf.shape[1:] != tail:
            buf = self._buffers[name] = np.zeros((max(rows, 1) + rows // 8,) + tail)
        return buf[:rows]

    def _alloc(self, st, name, shape, dtype=np.float64, fill=0.0):
        if name not in st.extra or st.extra[name].shape[0] != st.n:
            st.extra[name] = np.full(shape, fill, dtype=dtype)
        return st.extra[name]

    def material_ranges(self, sim):
        """(slice, strength model or None) per material."""
        return [(sim._material_slice(mi), model) for mi, model in enumerate(self.strength)]

    @staticmethod
    def plastic_rate(model) -> bool:
        """True when the model's flow stress takes the plastic strain rate (implicit
        return, ``plastic_return``); False for the total rate and for no strength."""
        return model is not None and model.rate_measure == "plastic"

    @staticmethod
    def model_kernels(model):
        if model is None:
            from sphc_models.strength.elastic_plastic import ElasticPlastic

            model = ElasticPlastic(G=1.0, Y0=0.0)  # no strength: G used as 0 below
            shear, flow, fail = model.functions()
            return shear, flow, fail, np.array([0.0, 0.0]), math.inf
        shear, flow, fail = model.functions()
        return shear, flow, fail, model.coefficients(), model.fracture_stress()

    def dt_limit(self, sim: Simulation, rows=None) -> float | np.ndarray:
        """cfl L / signal with the longitudinal speed sqrt((K + 4G/3)/rho), K = rho cs^2 (L:
        ``Simulation.cfl_length``), per active particle (or per particle of ``rows``)."""
        st = sim.state
        if self._g is None or self._mu_max is None:
            return math.inf
        act = active_index(st.active) if rows is None else rows
        cl = np.sqrt(st.cs[act] ** 2 + 4.0 * self._g[act] / (3.0 * st.rho[act]))
        signal = sim.models.viscosity.signal_speed(cl, self._mu_max[act])
        with np.errstate(divide="ignore"):
            return sim.deck.sph.cfl * (sim.cfl_length()[act] / np.maximum(signal, 1e-300))

    def longitudinal_speed(self, sim) -> np.ndarray:
        st = sim.state
        g = self._g if self._g is not None else np.zeros(st.n)
        return np.sqrt(st.cs ** 2 + 4.0 * g / (3.0 * st.rho))

    def _out_of_plane_rate(self, sim, ctx) -> np.ndarray:
        """Strain rate normal to the plane of a 2-D run: 0 (plane strain), or the hoop
        strain rate of an axisymmetric run, the kernel-smoothed v_r / r the ring density
        sees (``EvalContext.hoop_rates``), whose partner force is the kernel sum of
        ``Simulation.add_ring_hoop``. Keeps the same rate at the predicted velocity for the
        hoop work (``rates``)."""
        st = sim.state
        if not getattr(sim, "cylindrical", False):
            return np.zeros(st.n)
        self._hoop_rate_ve = ctx.hoop_rate_ve
        return ctx.hoop_rates[0]

    def elastic_energy(self, sim) -> float:
        """sum m S:S / (4 G rho): the elastic shear energy (a part of sum m e), J."""
        st = sim.state
        s = st.extra.get("S")
        if s is None or self._g is None:
            return 0.0
        full = np.zeros((st.n, 3, 3))
        for c, (a, b) in enumerate(COMPONENTS[self.dim]):
            full[:, a, b] = s[:, c]
            full[:, b, a] = s[:, c]
        if self.dim == 2:
            full[:, 2, 2] = -(s[:, 0] + s[:, 1])
        elif self.dim == 1:
            full[:, 1, 1] = full[:, 2, 2] = -0.5 * s[:, 0]
        ss = (full ** 2).sum(axis=(1, 2))
        g = self._g
        ok = g > 0
        return float(np.sum(st.m[ok] * ss[ok] / (4.0 * g[ok] * st.rho[ok])))


class TensorSolidStage(SolidStageBase):
    """Stress-tensor SPH (Libersky & Petschek 1991; Gray, Monaghan & Swift 2001)."""

    def __init__(self, deck, models):
        super().__init__(deck, models)
        comps = COMPONENT_NAMES[self.dim]
        self.extra_meta = {
            "S": ("Pa", f"deviatoric stress, packed components {comps} (trace-free 3-D "
                        "deviator: missing normal components follow from tr S = 0)"),
            "dSdt": ("Pa/s", "Jaumann rate of S of the last step (half-step velocity "
                             "gradient)"),
            "eps_p": ("1", "equivalent plastic strain"),
            "eps_rate": ("1/s", "equivalent strain rate sqrt(2/3 D':D')"),
            "eps_rate_p": ("1/s", "equivalent plastic strain rate d eps_p / dt of the last "
                                  "step (0: elastic)"),
            "damage": ("1", "damage D (>= 1: fractured, carries no tension and no shear)"),
            "plastic_work": ("J/kg", "specific plastic work (already part of e)"),
            "state_code": ("1", "0 solid, 1 plastic, 2 fractured, 3 melted, 4 vapour"),
        }

    def setup(self, sim):
        st = sim.state
        n, nc = st.n, self.nc
        self._alloc(st, "S", (n, nc))
        self._alloc(st, "dSdt", (n, nc))
        for name in ("eps_p", "eps_rate", "eps_rate_p", "damage", "plastic_work"):
            self._alloc(st, name, (n,))
        self._alloc(st, "state_code", (n,), np.int8, 0)

    def after_eos(self, sim, ctx: EvalContext):
        st = sim.state
        n, dim, nc = st.n, self.dim, self.nc
        opts = self.opts
        _, dw = sim.models.kernel.functions()
        ext_rho, ext_h = ctx.rho_e(sim), ctx.h_e(sim)
        damage = st.extra["damage"]
        dt_of, role = ctx.dt_each(n), ctx.roles(n)
        self._no_tension_if_fractured(st)
        # every row the passes below compute is written in full (rows they skip in a block
        # substep are read by nobody), so the arrays are kept from one evaluation to the next
        lg, bm = (self._scratch(name, (n, 3, 3)) for name in ("lg", "bm"))
        # P and R are written into the first rows of their ghost-extended arrays
        n_ext = ctx.xe.shape[0]
        pm_ext, rm_ext = (self._scratch_rows(name, n_ext, (3, 3)) for name in ("pm", "rm"))
        pm, rm = pm_ext[:n], rm_ext[:n]
        g = self._scratch("g", (n,))
        s_used, s_trial = self._scratch("s_used", (n, nc)), self._scratch("s_trial", (n, nc))
        # the stress drifts with the half-step velocity at the new positions, as x does
        # (EvalContext.v_half): S_n+1 = S_n + dt dS/dt stays in step with the configuration
        specialize(corrected_velocity_gradient, parallel=True, kernel_dwdr=dw,
                   space_dim=DIM_CONSTANTS[dim])(
            ctx.xe, ctx.v_drift, *ctx.pair_masses(sim), ext_rho, ext_h, ctx.nl.offsets,
            ctx.nl.indices, n, opts.kernel_correction != "none", lg, bm)
        d_out = self._out_of_plane_rate(sim, ctx)
        self._visc_factor = ctx.ext(self._viscosity_factor(sim, lg, d_out))
        rate = st.extra["eps_rate"]
        for sl, model in self.material_ranges(sim):
            if sl.stop <= sl.start:
                continue
            shear, flow, _, coeffs, _ = self.model_kernels(model)
            if model is None:
                coeffs = np.array([0.0, 0.0])
            specialize(_tensor_particle_pass, parallel=True, shear_fn=shear, flow_fn=flow,
                       space_dim=DIM_CONSTANTS[dim])(
                sl.start, sl.stop, dt_of, role, st.extra["S"], lg, bm, st.rho, st.p, st.T,
                st.phase, st.extra["eps_p"], damage, d_out, float(opts.artificial_stress),
                nc, coeffs, opts.kernel_correction == "full", self.plastic_rate(model),
                st.extra["eps_rate_p"], g, st.extra["dSdt"], rate, pm, rm, s_trial, s_used)
        self._g = g
        self._s_used = s_used
        # the drift S_n+1 = S_n + dt dS/dt, committed here (end_step returns it to the yield
        # surface); held particles keep theirs
        inactive = ~st.active
        if inactive.any():
            s_trial[inactive] = st.extra["S"][inactive]
            st.extra["dSdt"][inactive] = 0.0
        st.extra["S"][:] = s_trial
        sign, _ = ghost_images(sim, ctx.xe, ctx.src)
        if ctx.src is not None:
            image_tensors(pm_ext, ctx.src, sign, n)
            image_tensors(rm_ext, ctx.src, sign, n)
        self._pm, self._rm = pm_ext, rm_ext
        self._use_as = bool(opts.artificial_stress > 0.0 and rm.any())

    #: the viscosity's per-particle switch (``particle_factor``) is applied here
    applies_viscosity_factor = True

    @staticmethod
    def _viscosity_factor(sim, lg, d_out) -> np.ndarray:
        """The viscosity's factor from div v = tr L (+ v_r / r in cylindrical runs) and
        |curl v| (the antisymmetric part of L); ones without a switch."""
        st = sim.state
        visc = sim.models.viscosity
        if not visc.uses_particle_factor:
            return np.ones(st.n)
        div = np.trace(lg, axis1=1, axis2=2) + d_out
        curl = np.sqrt((lg[:, 0, 1] - lg[:, 1, 0]) ** 2 + (lg[:, 0, 2] - lg[:, 2, 0]) ** 2
                       + (lg[:, 1, 2] - lg[:, 2, 1]) ** 2)
        return visc.particle_factor(div, curl, st.cs, st.h)

    def rates(self, sim, ctx: EvalContext) -> bool:
        st = sim.state
        w, dw = sim.models.kernel.functions()
        visc = sim.models.viscosity
        mu_max = np.zeros(st.n)
        cyl = getattr(sim, "cylindrical", False)
        loop = specialize(tensor_rates, parallel=True, kernel_w=w, kernel_dwdr=dw,
                          visc_pi=visc.pair_function(), space_dim=DIM_CONSTANTS[self.dim])
        # cylindrical: with the ring weights the pair terms are the partners of the ring
        # density and of L (docs/physics.md, "Forces: the exact partners"); the pressure
        # without the quiet-start factor c, as in planar runs: the stress force has none,
        # and at a free surface the two must cancel (with c p a thin ring rings 1.6% slow)
        s_tt = -(self._s_used[:, 0] + self._s_used[:, 1]) if cyl else None
        hoop_w = sim.hoop_weights(ctx.src, st.p, s_tt) if cyl else np.zeros(0)
        hoop_sum = np.zeros(st.n if cyl else 0)
        forces = ctx.forces
        loop(ctx.xe, ctx.ve, *ctx.pair_masses(sim), ctx.h_e(sim), ctx.rho_e(sim),
             ctx.ext(st.p / (st.rho * st.rho)), ctx.ext(st.cs), self._visc_factor, self._pm,
             self._rm,
             forces.offsets, forces.indices, st.n, visc.coefficients(), self._use_as,
             float(self.opts.artificial_stress_exponent), 1.0 / self.h_factor, hoop_w,
             st.a, st.dedt, mu_max, hoop_sum, ctx.pair_out)
        if cyl:
            sim.add_ring_hoop(ctx.nl, ctx.xe, ctx.src, st.p, s_tt, self._hoop_rate_ve,
                              hoop_sum=hoop_sum)
        inactive = ~st.active
        if inactive.any():
            st.a[inactive] = 0.0
            st.dedt[inactive] = 0.0
            st.extra["dSdt"][inactive] = 0.0
        self._mu_max = mu_max
        sim._mu_max = mu_max
        return True

    @staticmethod
    def _no_tension_if_fractured(st) -> None:
        """Fractured material carries no tension: p >= 0 where damage >= 1."""
        broken = st.extra["damage"] >= 1.0
        if broken.any():
            np.maximum(st.p, 0.0, out=st.p, where=broken)

    def after_step_eos(self, sim):
        # the output and the failure monitor see the pressure the forces use
        self._no_tension_if_fractured(sim.state)

    def end_step(self, sim, dt):
        st = sim.state
        x = st.extra
        dt_of = dt if isinstance(dt, np.ndarray) else np.full(st.n, float(dt))
        for sl, model in self.material_ranges(sim):
            if sl.stop <= sl.start:
                continue
            shear, flow, fail, coeffs, fstress = self.model_kernels(model)
            if model is None:
                x["S"][sl] = 0.0
                continue
            specialize(_tensor_return, parallel=True, shear_fn=shear, fail_fn=fail,
                       return_fn=return_function(flow))(
                sl.start, sl.stop, dt_of, self.plastic_rate(model), x["S"], x["eps_p"],
                x["eps_rate"], x["damage"], x["plastic_work"], st.rho, st.p, st.T, st.phase,
                self.dim, self.nc, coeffs, fstress, x["eps_rate_p"], x["state_code"])


def make_solid_stage(deck, models: Models) -> Stage:
    """The solid-mechanics stage of a deck: tensor or virtual-stress-point formulation."""
    if deck.solid.formulation == "vsp":
        from .vsp import VSPSolidStage

        return VSPSolidStage(deck, models)
    return TensorSolidStage(deck, models)
