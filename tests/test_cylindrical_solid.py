"""Strength in 2-D cylindrical (axisymmetric) geometry, both formulations (issue 6): quiet
start of solids of revolution (acceptance 1 with strength), the breathing period of a thin
elastic ring against theory, conservation of the semi-discrete equations with the hoop
terms, and axial momentum and energy over a short rod-on-plate impact (acceptance 4)."""

import numpy as np
import pytest

from sphc_core.simulation import Simulation

from .helpers import deck_from

C0 = 5328.0  # m/s, bulk sound speed of the library's 2024-T81 (sphc EOS)
RHO0 = 2780.0  # kg/m^3
G_AL = 28e9  # Pa, the library's default strength (elastic_plastic) shear modulus
FORMULATIONS = ["tensor", "vsp"]


def cyl_deck(formulation, bodies, run='t_end: "1 s", max_steps: 100000', solid_extra=""):
    return deck_from(f"""\
        geometry: cylindrical
        solid: {{formulation: {formulation}{solid_extra}}}
        materials:
          al: {{library: 2024-T81}}
        bodies:
        {bodies}
        run: {{{run}}}
        output: {{snapshots: false}}
        """)


@pytest.mark.parametrize("formulation", FORMULATIONS)
@pytest.mark.parametrize("shape", [
    '{kind: box, lower: ["0 mm", "0 mm"], upper: ["10 mm", "20 mm"]}',   # a cylinder
    '{kind: sphere, center: ["0 mm", "0 mm"], radius: "10 mm"}',          # a sphere
])
def test_resting_solid_of_revolution_with_strength_stays_at_rest(shape, formulation):
    """Issue 6 acceptance 1 with strength (2024-T81: sphc EOS, elastic-plastic): free
    surfaces everywhere, no particle faster than 1e-9 C0 after 1000 steps, none crosses
    the axis."""
    deck = cyl_deck(formulation, f'  - {{name: body, material: al, shape: {shape}, '
                                 f'spacing: "1 mm"}}', run='t_end: "1 s", max_steps: 1000')
    sim = Simulation.from_deck(deck)
    assert sim.stages, "the library material has strength: a solid stage must run"
    assert np.all(sim.state.p == 0.0)
    sim.run()
    st = sim.state
    assert st.step == 1000
    assert np.sqrt((st.v ** 2).sum(axis=1)).max() <= 1e-9 * C0
    assert getattr(sim, "axis_reflections", 0) == 0
    assert np.all(st.x[:, 0] > 0.0)
    assert np.all(st.extra["state_code"] == 0)


def ring_period_theory(radius):
    """Breathing (n = 0) mode of a thin ring, plane stress: T = 2 pi R / sqrt(E / rho)."""
    k = RHO0 * C0 ** 2
    young = 9.0 * k * G_AL / (3.0 * k + G_AL)
    return 2.0 * np.pi * radius / np.sqrt(young / RHO0)


@pytest.mark.parametrize("formulation", FORMULATIONS)
def test_thin_ring_breathing_period(formulation):
    """A 3 x 3 mm ring of mean radius 30 mm (t/R = 0.1; 6 x 6 particles), given a uniform
    radial velocity of 2 m/s (peak hoop strain 4e-4, elastic), oscillates with the period
    2 pi R / c_E of a thin ring (finite-thickness correction ~ (t/R)^2 / 12 < 0.1 %). The
    restoring force is the hoop stress alone (sigma_rr = sigma_zz = 0 on the free ring), so
    the period checks the hoop strain rate, the hoop stress and the hoop force, and through
    c_E = sqrt(E/rho), the Poisson contraction in the (r, z) plane. Measured: tensor
    -0.17 %, VSP +0.10 % (docs/solid.md section 3)."""
    bodies = ('  - {name: ring, material: al, shape: {kind: box, lower: ["28.5 mm", "-1.5 mm"], '
              'upper: ["31.5 mm", "1.5 mm"]}, spacing: "0.5 mm", velocity: ["2 m/s", "0 m/s"]}')
    sim = Simulation.from_deck(cyl_deck(formulation, bodies))
    st = sim.state
    radius = float((st.m * st.x[:, 0]).sum() / st.m.sum())
    period = ring_period_theory(radius)
    times, v_mean = [0.0], [2.0]
    while st.t < 0.85 * period:
        sim.step()
        times.append(st.t)
        v_mean.append(float((st.m * st.v[:, 0]).sum() / st.m.sum()))
    t_arr, v_arr = np.array(times), np.array(v_mean)
    idx = np.flatnonzero(np.sign(v_arr[1:]) != np.sign(v_arr[:-1]))
    assert len(idx) == 2, "expected the zero crossings at T/4 and 3T/4"
    cross = t_arr[idx] - v_arr[idx] * (t_arr[idx + 1] - t_arr[idx]) / (v_arr[idx + 1] - v_arr[idx])
    measured = 2.0 * (cross[1] - cross[0])
    assert measured == pytest.approx(period, rel=0.01)
    assert st.extra["eps_p"].max() == 0.0, "the ring must stay elastic"


@pytest.mark.parametrize("formulation", FORMULATIONS)
def test_semi_discrete_conservation_with_hoop_terms(formulation):
    """Random positions, velocities and deviators in an axisymmetric block touching the
    axis: the axial force sum m a_z vanishes to round-off (ring-quantity pair terms,
    mirror ghosts at the axis) and so does the total energy rate sum m (v.a + de/dt) (the
    hoop force's work is booked in e)."""
    bodies = ('  - {name: block, material: al, shape: {kind: box, lower: ["0 mm", "0 mm"], '
              'upper: ["6 mm", "6 mm"]}, spacing: "1 mm"}')
    sim = Simulation.from_deck(cyl_deck(formulation, bodies, solid_extra=", artificial_stress: 0.3"))
    st = sim.state
    rng = np.random.default_rng(7)
    st.x += rng.uniform(-0.2e-3, 0.2e-3, st.x.shape)
    st.x[:, 0] = np.abs(st.x[:, 0])
    st.v[:] = rng.uniform(-50.0, 50.0, st.v.shape)
    st.extra["S"][:] = rng.uniform(-2e8, 2e8, st.extra["S"].shape)
    if "vsp_key" in st.extra:  # every stress point starts again from the particle means
        st.extra["vsp_key"] = np.zeros((st.n, 0), dtype=np.int64)
    sim.refresh()
    f = st.m[:, None] * st.a
    assert np.abs(f[:, 0]).sum() > 0.0
    assert abs(f[:, 1].sum()) <= 1e-12 * np.abs(f[:, 1]).sum()
    power = st.m * (st.v * st.a).sum(axis=1)
    edot = st.m * st.dedt
    assert abs(power.sum() + edot.sum()) <= 1e-11 * np.abs(power).sum()


@pytest.mark.parametrize("formulation", FORMULATIONS)
def test_stress_power_of_a_uniform_expansion_includes_the_hoop_work(formulation):
    """A ring block (r 10-16 mm, z 0-6 mm) compressed axially by 0.1 % (p ~ 0.14 GPa) with
    the uniform deviator S_rr = S_zz = 100 MPa (S_tt = -200 MPa) in the linear velocity
    field v_r = a r, v_z = b z (D_rr = D_tt = a = 100 /s, D_zz = b = -150 /s): away from
    the free surfaces de/dt must be the exact stress power sigma:D / rho =
    [-p (2a + b) + (S_rr + S_tt) a + S_zz b] / rho, hoop work S_tt v_r / (rho r)
    included (without it de/dt is 0.37 of the exact value; the conservation test above
    cannot see a hoop term missing from both the force and e, which conserves energy:
    checked by mutation), rho a_r the divergence of the stress with its hoop term
    (sigma_rr - sigma_tt) / r, and (tensor) dS/dt = 2G (D - tr D / 3) with D_tt = v_r / r.
    Measured: de/dt 1.0005 (tensor) and 1.0001-1.0011 (VSP) of the exact value, rho a_r
    1.0012 and 0.992-1.014 (the lattice sums of the kernel gradient); dS/dt exact to
    round-off."""
    deck = deck_from(f"""\
        geometry: cylindrical
        viscosity: {{name: monaghan, alpha: 0.0, beta: 0.0}}
        solid: {{formulation: {formulation}, artificial_stress: 0.0}}
        materials:
          cu: {{eos: {{name: linear, rho0: "8960 kg/m^3", bulk_modulus: "139 GPa"}},
                strength: {{name: elastic_plastic, G: "46 GPa", Y0: "100 GPa"}}}}
        bodies:
          - {{name: block, material: cu, shape: {{kind: box, lower: ["10 mm", "0 mm"],
              upper: ["16 mm", "6 mm"]}}, spacing: "0.5 mm"}}
        run: {{t_end: "1 s", max_steps: 10}}
        output: {{snapshots: false}}
        """)
    sim = Simulation.from_deck(deck)
    st = sim.state
    g, a, b = 46e9, 100.0, -150.0
    s_rr, s_zz = 1e8, 1e8
    s_tt = -(s_rr + s_zz)
    st.x[:, 1] = 3e-3 + (st.x[:, 1] - 3e-3) * (1.0 - 1e-3)
    st.v[:, 0] = a * st.x[:, 0]
    st.v[:, 1] = b * st.x[:, 1]
    st.extra["S"][:] = [s_rr, s_zz, 0.0]
    if "vsp_key" in st.extra:  # every stress point starts again from the particle means
        st.extra["vsp_key"] = np.zeros((st.n, 0), dtype=np.int64)
    sim.refresh()
    r, z = st.x[:, 0], st.x[:, 1]
    inner = (r > 11.3e-3) & (r < 14.7e-3) & (z > 1.3e-3) & (z < 4.7e-3)
    assert inner.sum() == 36
    p, rho = st.p[inner], st.rho[inner]
    assert p.min() > 1e8, "the block must be under pressure"
    exact = (-p * (2.0 * a + b) + (s_rr + s_tt) * a + s_zz * b) / rho
    assert st.dedt[inner] == pytest.approx(exact, rel=0.01)
    sig_rr, sig_tt = s_rr - p, s_tt - p
    assert rho * st.a[inner, 0] == pytest.approx((sig_rr - sig_tt) / r[inner], rel=0.02)
    if formulation == "tensor":
        third = (2.0 * a + b) / 3.0
        ds = st.extra["dSdt"][inner]
        assert ds[:, 0] == pytest.approx(2.0 * g * (a - third), rel=1e-9)
        assert ds[:, 1] == pytest.approx(2.0 * g * (b - third), rel=1e-9)


@pytest.mark.parametrize(("geometry", "strength", "formulation"), [
    ("2d", "elastic", "tensor"),
    ("2d", "elastic", "vsp"),
    ("2d", "none", "tensor"),
    ("cylindrical", "none", "tensor"),
    ("cylindrical", "elastic", "tensor"),
    ("cylindrical", "elastic", "vsp"),
])
def test_perturbed_rod_at_rest_stays_quiet_without_viscosity(geometry, strength, formulation):
    """A copper rod (r 3.81 mm, 12.2 mm long, 0.762 mm spacing: the Taylor bar's 5 across
    R0, 80 particles), linear EOS, elastic or no strength, free surfaces, no viscosity and
    a fixed h (``variable_h: false``; with h tied to the density every step the planar
    rod is unstable as well), given 1 cm/s random velocities: over 20 us the kinetic
    energy must not grow above 10 times its start (a growing mode feeds on e, which the
    linear EOS does not feel). Before session 6 the rings grew 52 times without strength
    (the eta-form pressure force, not the partner of the ring density) and 2.8e5 times
    with it (also the stress integrated with the predicted velocity, which drifts off the
    configuration: test_stress_drift.py); now none exceeds its start (docs/physics.md,
    "Forces: the exact partners"; docs/solid.md section 2)."""
    mat = '{eos: {name: linear, rho0: "8960 kg/m^3", bulk_modulus: "139 GPa"}'
    if strength == "elastic":
        mat += ', strength: {name: elastic_plastic, G: "46 GPa", Y0: "100 GPa"}'
    walls = '[{kind: wall, axis: x, lower: "0 mm"}]' if geometry == "2d" else "[]"
    deck = deck_from(f"""\
        geometry: {geometry}
        viscosity: {{name: monaghan, alpha: 0.0, beta: 0.0}}
        sph: {{variable_h: false}}
        solid: {{formulation: {formulation}}}
        materials:
          cu: {mat}}}
        bodies:
          - {{name: rod, material: cu, shape: {{kind: box, lower: ["0 mm", "0 mm"],
              upper: ["3.81 mm", "12.192 mm"]}}, spacing: "0.762 mm"}}
        boundaries: {walls}
        run: {{t_end: "20 us"}}
        output: {{snapshots: false}}
        """)
    sim = Simulation.from_deck(deck)
    st = sim.state
    st.v[:] = np.random.default_rng(3).normal(0.0, 0.01, st.v.shape)
    ke0 = st.kinetic_energy()
    ke_max = ke0
    while not sim.done():
        sim.step()
        ke_max = max(ke_max, st.kinetic_energy())
    print(f"{geometry} {strength} {formulation}: largest KE / start {ke_max / ke0:.3g}")
    assert ke_max <= 10.0 * ke0


def impact_run(formulation, dt):
    """A 3 mm radius, 6 mm long rod at 400 m/s along the axis onto a 3 mm plate, 3 us."""
    bodies = ('  - {name: rod, material: al, shape: {kind: box, lower: ["0 mm", "0.25 mm"], '
              'upper: ["3 mm", "6.25 mm"]}, spacing: "0.5 mm", velocity: ["0 m/s", "-400 m/s"]}\n'
              '          - {name: plate, material: al, shape: {kind: box, lower: ["0 mm", "-3 mm"], '
              'upper: ["10 mm", "0 mm"]}, spacing: "0.5 mm"}')
    sim = Simulation.from_deck(cyl_deck(formulation, bodies,
                                        run=f't_end: "3 us", dt_fixed: "{dt} s"'))
    st = sim.state
    pz0 = float((st.m * st.v[:, 1]).sum())
    scale = float((st.m * np.abs(st.v[:, 1])).sum())
    e0 = st.kinetic_energy() + st.internal_energy()
    drift = 0.0
    while not sim.done():
        sim.step()
        drift = max(drift, abs(float((st.m * st.v[:, 1]).sum()) - pz0) / scale)
    e_err = (st.kinetic_energy() + st.internal_energy() - e0) / e0
    return sim, drift, e_err


def test_vsp_impact_conserves_axial_momentum_and_energy():
    """Issue 6 acceptance 4 for the cylindrical VSP with plastic flow, fracture and
    contact: axial momentum to round-off at every step; total (kinetic + internal) energy
    to the integrator's second order. Measured: momentum drift 3e-16 / 7e-16, energy error
    2.4e-5 / 4.8e-6 of the initial energy at dt = 10 / 5 ns (ratio 5.0)."""
    sim, drift, e_err = impact_run("vsp", 1e-8)
    _, drift_half, e_err_half = impact_run("vsp", 5e-9)
    st = sim.state
    assert st.extra["eps_p"].max() > 0.1, "the impact must be plastic"
    assert getattr(sim, "axis_reflections", 0) == 0
    assert max(drift, drift_half) <= 1e-13
    assert abs(e_err) <= 1e-4
    assert abs(e_err) >= 3.0 * abs(e_err_half), "energy error must fall ~4x when dt halves"
