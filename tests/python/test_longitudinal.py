"""Physics tests of Longitudinal2Dof and Vehicle7Dof against independent references.

Sources of expected values:
* closed forms written in ``reference/longitudinal.py`` from the reference sheet: coast-down under
  a + b v^2, the locked-wheel stopping distance v0^2/(2 mu g) with Gillespie's drag correction, the
  peak-friction bound v0^2/(2 mu_peak g), the terminal speed where drive torque equals road load, the
  kinematic turn radius, the quasi-static load transfer;
* ``reference.longitudinal.Quarter``: the quarter-vehicle equations transcribed from the sheet and the
  model documentation, solved with scipy solve_ivp (DOP853, rtol 1e-10) phase by phase between events;
* the published data of the MathWorks ABS example (sheet 6.5) and CommonRoad vehicle 2 (sheet 5);
* physical identities checked from outputs alone: sum of forces = m a, mirror symmetry, consistency of
  the two FMUs, exact standstill.

The FMUs integrate with fixed-step RK4 (Longitudinal2Dof 0.5 ms, Vehicle7Dof 0.1 ms substeps); each
tolerance below says what it allows for.
"""

import math

import numpy as np
import pytest

import fmu_helpers as fh
from reference import longitudinal as ref

L2 = "Longitudinal2Dof"
V7 = "Vehicle7Dof"

#: Road load used by several quarter-vehicle tests: drag of a quarter of a 2.4 m^2, c_d 0.35 car and
#: a constant rolling-resistance coefficient.
ROAD_LOAD = {"drag_coefficient": 0.35, "frontal_area": 0.6, "rolling_resistance_coefficient": 0.012}



def run(name, start_values, stop_time, step):
    return fh.simulate(fh.fmu_of(name), start_values=start_values, stop_time=stop_time,
                       output_interval=step)


def col(result, name):
    return np.asarray(result[name], dtype=float)


def quarter_parameters(overrides=None):
    """The quarter-vehicle parameters of the reference (the example's data) plus overrides."""
    p = dict(ref.QUARTER)
    p.update(overrides or {})
    return p


def fmu_start_values(p):
    """Start values for the FMU: every parameter of the reference dict (all are FMU parameters)."""
    return dict(p)


# --------------------------------------------------------------------------------------------
# Longitudinal2Dof
# --------------------------------------------------------------------------------------------

def test_defaults_are_the_abs_example():
    """The default parameters are the MathWorks ABS example's data (sheet 6.5) converted to SI by
    the conversion factors of this test (exact definitions of ft, lbf, psi)."""
    md = fh.model_description(fh.fmu_of(L2))
    start = {v.name: float(v.start) for v in md.modelVariables
             if v.causality == "parameter" and v.type == "Real"}
    bad = {k: (start[k], v) for k, v in ref.QUARTER.items()
           if not math.isclose(start[k], v, rel_tol=1e-12)}
    assert not bad, f"defaults differ from the example's data: {bad}"


def test_coast_down_closed_form_and_scipy():
    """Coast-down from 30 m/s with drag and constant rolling resistance, no brake.

    Closed form: with the wheel rolling without slip, (m + I/r^2) v' = -(a + b v^2), a = f0 m g,
    b = rho c_d A / 2, whose solution is a tangent (reference.coast_down_speed).  It neglects the
    slip kappa (~1e-3): the tire force moves momentum between wheel and body whenever the slip
    changes, which shifts v by (I/r^2)/m_eff * v * (change of kappa).  Tolerance: that bound with
    v0 and the range of kappa over the run (taken from the scipy solution), ~7e-3 m/s; the tanh fade
    of rolling resistance is < 1e-17 above 5 m/s.
    scipy: the full model (reference.Quarter) at rtol 1e-10; RK4 at 0.5 ms on this smooth problem is
    accurate to far below 1e-8 m/s: tolerance 1e-7 m/s and 1e-6 m on the distance."""
    p = quarter_parameters({**ROAD_LOAD, "initial_speed": 30.0})
    sv = {**fmu_start_values(p), "test_brake": False}
    res = run(L2, sv, 40.0, 0.01)
    t, v, s = col(res, "time"), col(res, "vehicle_speed"), col(res, "distance")
    m, r, inertia = p["vehicle_mass"], p["wheel_radius"], p["wheel_inertia"]
    a = p["rolling_resistance_coefficient"] * m * ref.G
    b = 0.5 * p["air_density"] * p["drag_coefficient"] * p["frontal_area"]
    m_eff = m + inertia / r ** 2
    closed = ref.coast_down_speed(t, p["initial_speed"], m_eff, a, b)
    q = ref.Quarter(p)
    tr, yr, _ = q.simulate([30.0, 30.0 / r, 0, 0, 0], 40.0, t)
    assert np.allclose(tr, t)
    kappa = (yr[1] * r - yr[0]) / yr[0]
    tol_closed = inertia / r ** 2 / m_eff * p["initial_speed"] * np.ptp(kappa)
    dev_closed = np.max(np.abs(v - closed))
    fh.record_deviation("longitudinal coast-down vs closed form (speed)", dev_closed, tol_closed)

    dev_v = np.max(np.abs(v - yr[0]))
    dev_s = np.max(np.abs(s - yr[2]))
    dev_w = np.max(np.abs(col(res, "wheel_speed") - yr[1]))
    fh.record_deviation("longitudinal coast-down vs scipy (speed)", dev_v, 1e-7)
    fh.record_deviation("longitudinal coast-down vs scipy (distance)", dev_s, 1e-6)
    assert v[-1] < 30.0 - 5.0, "the vehicle hardly slowed down: road load missing"
    assert dev_closed <= tol_closed
    assert dev_v <= 1e-7 and dev_s <= 1e-6 and dev_w <= 1e-7 / r


@pytest.mark.parametrize("case", [
    {"label": "level", "grade": 0.0, "mu": 1.0, "road": {}},
    {"label": "drag, uphill 5 %, mu 0.5", "grade": math.atan(0.05), "mu": 0.5, "road": ROAD_LOAD},
])
def test_locked_wheel_stopping_distance(case):
    """A wheel locked from the start (initial_wheel_slip = 1, brake torque far above the tire's
    torque) slides to rest.

    Expected: above v_low the friction is mu_locked = mu mu_table(1/mu) (0.7 mu for mu <= 1; the
    similarity scaling of the look-up tire), so SD = v0^2/(2 mu_locked g) on the level, and with drag
    and grade Gillespie's (m/2b) ln(...) from v0 down to v_low; below v_low (the documented slip
    regularisation, braking slip v/v_low) the remaining distance and time are integrated numerically
    down to the documented stop speed v_low/100 (reference.locked_stop).  A sliding locked tire has
    no rolling resistance (the moment is taken by the brake), so f0 has no effect here.
    Tolerances: RK4 at 0.5 ms on a smooth deceleration ~1e-10; the stop is detected at the end of the
    substep in which v falls below the stop speed: <= 0.5 ms more time, < 5e-3 m/s * 0.5 ms = 2.5e-6 m
    more distance.  Distance 1e-5 m, time 1e-3 s."""
    p = quarter_parameters(case["road"])
    v0 = p["initial_speed"]
    sv = {**fmu_start_values(p), "test_brake": False, "initial_wheel_slip": 1.0,
          "friction_coefficient": case["mu"]}
    inputs = {"brake_torque": 5000.0, "road_grade": case["grade"]}
    res = run(L2, {**sv, **inputs}, 7.0, 1e-3)
    stopped = col(res, "vehicle_stopped") > 0.5
    assert stopped[-1], "the vehicle did not come to rest"
    assert np.all(col(res, "wheel_speed") == 0.0), "the wheel did not stay locked"
    sd, st = col(res, "stopping_distance")[-1], col(res, "stopping_time")[-1]
    mu_locked = case["mu"] * float(ref.mu_slip(1.0 / case["mu"]))
    b = 0.5 * p["air_density"] * p.get("drag_coefficient", 0.0) * p.get("frontal_area", 0.0)
    sd_ref, st_ref = ref.locked_stop(v0, mu_locked, p["vehicle_mass"], b, case["grade"],
                                     p["low_speed_threshold"])
    if case["grade"] == 0.0 and b == 0.0:
        # the textbook value, the regularised tail included in sd_ref changes it by < 1e-3
        textbook = v0 ** 2 / (2 * mu_locked * ref.G)
        assert abs(sd_ref - textbook) < 1e-3 * textbook
    label = case["label"]
    fh.record_deviation(f"locked-wheel stopping distance ({label})", abs(sd - sd_ref), 1e-5,
                        f"SD {sd:.6f} m vs {sd_ref:.6f} m")
    fh.record_deviation(f"locked-wheel stopping time ({label})", abs(st - st_ref), 1e-3)
    assert abs(sd - sd_ref) <= 1e-5
    assert abs(st - st_ref) <= 1e-3
    # after the stop nothing moves any more
    i = int(np.argmax(stopped))
    assert np.all(col(res, "vehicle_speed")[i:] == 0.0)
    assert np.all(col(res, "distance")[i:] == col(res, "distance")[i])


def _abs_runs():
    p = quarter_parameters()
    sv = fmu_start_values(p)
    on = run(L2, {**sv, "abs_enabled": True}, 5.0, 1e-3)
    off = run(L2, {**sv, "abs_enabled": False}, 5.0, 1e-3)
    return p, on, off


def test_abs_stops_shorter_near_peak_friction_and_never_locks():
    """The default experiment (the example's full brake from 88 ft/s) with and without ABS.

    Expected (sheet 6.5, structural properties): with ABS the stopping distance is at least the
    peak-friction bound v0^2/(2 g mu_peak) (no tire force exceeds mu_peak Fz) and shorter than
    without ABS; the braking slip oscillates around the target 0.2 (mean over the regulation above
    10 m/s within 0.2 +- 0.05); the wheel never locks while the ABS regulates (omega > 0 whenever
    v > abs_minimum_speed); without ABS the wheel locks.  "Close to the bound": a bang-bang valve
    through a 10 ms lag keeps the slip within ~0.1..0.4 where mu >= 0.8; the measured friction
    utilisation must be at least 0.85 (SD <= bound / 0.85)."""
    p, on, off = _abs_runs()
    v0 = p["initial_speed"]
    bound = v0 ** 2 / (2 * ref.G * ref.MU_PEAK)
    locked = v0 ** 2 / (2 * ref.G * ref.MU_LOCKED)
    sd_on, sd_off = col(on, "stopping_distance")[-1], col(off, "stopping_distance")[-1]
    assert col(on, "vehicle_stopped")[-1] and col(off, "vehicle_stopped")[-1]
    fh.record_deviation("ABS stopping distance / peak-friction bound - 1", sd_on / bound - 1, 1 / 0.85 - 1,
                        f"ABS {sd_on:.3f} m, no ABS {sd_off:.3f} m, bound {bound:.3f} m, locked {locked:.3f} m")
    assert bound <= sd_on <= bound / 0.85
    assert sd_on < sd_off
    v, w = col(on, "vehicle_speed"), col(on, "wheel_speed")
    regulating = v > 2.0  # abs_minimum_speed default
    assert np.all(w[regulating] > 0.0), "the wheel locked while the ABS regulated"
    active = (col(on, "abs_active") > 0.5) & (v > 10.0)
    mean_slip = -np.mean(col(on, "longitudinal_slip")[active])
    fh.record_deviation("ABS mean braking slip above 10 m/s - target", abs(mean_slip - 0.2), 0.05)
    assert abs(mean_slip - 0.2) <= 0.05
    assert np.any(col(off, "wheel_speed")[col(off, "vehicle_speed") > 5.0] == 0.0), \
        "without ABS the wheel should lock"
    assert not np.any(col(off, "abs_active") > 0.5)
    assert np.max(col(on, "applied_brake_torque")) <= p["brake_gain"] * p["test_brake_pressure"] * (1 + 1e-12)


def test_full_brake_without_abs_vs_scipy():
    """The default full brake with ABS off against the scipy transcription (reference.Quarter):
    valve lag q = 1 - exp(-t/T_B), pressure ramp p' = R q up to PBmax, wheel locking when omega
    reaches 0, sliding to rest.  Tolerance: RK4 steps over the kinks of the mu-slip table while the
    slip runs through it (20 kinks within ~0.2 s); a kink inside a substep dt costs a speed error of
    about (1/2) g |jump of d mu/ds| |s'| dt^2 <= 0.5 * 9.8 * 4.6 * 20/s * (0.5 ms)^2 ~ 1e-4 m/s, so
    < 1e-3 m/s over all kinks and < 5e-3 m over the 52 m stop; the wheel lock and the stop are caught
    at the end of a substep, which changes nothing else (the wheel is snapped to rest, the remaining
    motion below the stop speed is < 1e-5 m).  The pressure is a smooth ramp: 1e-7 of PBmax."""
    p = quarter_parameters({"brake_pressure_rate": 2e8})
    res = run(L2, {**fmu_start_values(p), "abs_enabled": False}, 5.0, 1e-3)
    t = col(res, "time")
    q = ref.Quarter(p, pressure=p["test_brake_pressure"])
    v0, r = p["initial_speed"], p["wheel_radius"]
    tr, yr, log = q.simulate([v0, v0 / r, 0.0, 0.0, 0.0], 5.0, t)
    assert [ph for _, ph in log][-2:] == ["locked", "rest"], log
    dev_v = np.max(np.abs(col(res, "vehicle_speed") - yr[0]))
    sd_ref = yr[2][-1]
    dev_sd = abs(col(res, "stopping_distance")[-1] - sd_ref)
    dev_p = np.max(np.abs(col(res, "applied_brake_pressure") - yr[4])) / p["test_brake_pressure"]
    fh.record_deviation("full brake without ABS vs scipy (speed)", dev_v, 1e-3)
    fh.record_deviation("full brake without ABS vs scipy (stopping distance)", dev_sd, 5e-3)
    fh.record_deviation("full brake without ABS vs scipy (pressure / PBmax)", dev_p, 1e-7)
    assert dev_v <= 1e-3 and dev_sd <= 5e-3 and dev_p <= 1e-7


def test_abs_independent_of_communication_step():
    """The ABS valve decides on a fixed sample clock on which the substeps end, so communication
    steps of 1 ms, 5 ms and 10 ms (all on the 0.5 ms substep grid) give the same trajectory: at the
    common output points the outputs agree to round-off (1e-9 relative to their range)."""
    sv = fmu_start_values(quarter_parameters())
    names = ["vehicle_speed", "wheel_speed", "applied_brake_pressure", "stopping_distance"]
    base = run(L2, sv, 4.0, 1e-3)
    worst = 0.0
    for h in (5e-3, 1e-2):
        other = run(L2, sv, 4.0, h)
        k = int(round(h / 1e-3))
        for n in names:
            ref_values = col(base, n)[::k]
            scale = max(np.ptp(col(base, n)), 1e-300)
            worst = max(worst, np.max(np.abs(col(other, n) - ref_values)) / scale)
    fh.record_deviation("ABS trajectory, communication step 1/5/10 ms (relative)", worst, 1e-9)
    assert worst <= 1e-9


def test_terminal_speed_under_constant_drive_torque():
    """From rest, a constant drive torque T on a level road: the terminal speed is where the wheel
    torque balances the road load, T = r (rho c_d A v^2/2 + f0 Fz) (closed form, solved for v); at
    it the tire carries the drag, Fx = rho c_d A v^2/2, so the slip is Fx/(8 Fz) (first segment of the
    mu-slip table, slope 0.4/0.05).  The approach is ~tanh-like with time constant
    m_eff/(2 b v_t) ~ 9 s; after 120 s the remaining gap is ~2 v_t exp(-2 b v_t t/m_eff) ~ 1e-4 m/s:
    tolerance 1e-3 m/s on the speed and 1e-7 on the slip (the slip follows the remaining
    acceleration, ~1e-5 m/s^2)."""
    p = quarter_parameters({"drag_coefficient": 0.5, "frontal_area": 2.0,
                            "rolling_resistance_coefficient": 0.012, "initial_speed": 0.0})
    torque = 100.0
    res = run(L2, {**fmu_start_values(p), "test_brake": False, "drive_torque": torque}, 120.0, 0.1)
    m, r = p["vehicle_mass"], p["wheel_radius"]
    fz = m * ref.G
    b = 0.5 * p["air_density"] * p["drag_coefficient"] * p["frontal_area"]
    v_t = math.sqrt((torque / r - p["rolling_resistance_coefficient"] * fz) / b)
    slip_t = b * v_t ** 2 / (8.0 * fz)
    dev_v = abs(col(res, "vehicle_speed")[-1] - v_t)
    dev_k = abs(col(res, "longitudinal_slip")[-1] - slip_t)
    fh.record_deviation("terminal speed under constant drive torque", dev_v, 1e-3, f"v_t {v_t:.4f} m/s")
    fh.record_deviation("slip at terminal speed", dev_k, 1e-7)
    assert dev_v <= 1e-3 and dev_k <= 1e-7
    assert np.all(np.diff(col(res, "vehicle_speed")) >= 0.0), "speed should rise monotonically"


@pytest.mark.parametrize("grade", [0.0, 0.1])
def test_standstill_with_brake_exactly_at_rest(grade):
    """60 s at rest with the brake applied (brake torque 500 N m > drive torque 50 N m plus the
    torque r m g sin(grade) the tire must carry on a 10 % grade): speed, wheel speed and distance
    stay exactly zero at every output point, and the vehicle reports that it is stopped."""
    p = quarter_parameters({"initial_speed": 0.0})
    sv = {**fmu_start_values(p), "test_brake": False, "brake_torque": 500.0, "drive_torque": 50.0,
          "road_grade": grade}
    res = run(L2, sv, 60.0, 0.01)
    for n in ("vehicle_speed", "wheel_speed", "distance", "longitudinal_acceleration",
              "stopping_distance"):
        assert np.all(col(res, n) == 0.0), f"{n} moved: max |{n}| = {np.max(np.abs(col(res, n)))}"
    assert np.all(col(res, "vehicle_stopped") > 0.5)


def test_braked_to_rest_stays_at_rest_then_starts_smoothly():
    """A locked-wheel stop from 10 m/s, 60 s at rest with the brake on and a drive torque below the
    brake torque, then the brake released: the vehicle starts from rest under the drive torque.

    Expected: at rest the speed is exactly zero and the distance constant; after the release the
    motion equals the scipy transcription started from rest (reference.Quarter, rtol 1e-10) to
    1e-6 m/s over 3 s (RK4 at 0.5 ms; with the regularised slip the start is a smooth first-order
    spin-up of the wheel, time constant I v_low/(r^2 C) ~ 1.6 ms, so RK4 errs by ~1e-7 at most), and
    the start is free of chatter: the acceleration rises to its plateau without overshoot or
    oscillation (its increments change sign at most once)."""
    p = quarter_parameters({"initial_speed": 10.0})
    with fh.Slave(fh.fmu_of(L2), {**fmu_start_values(p), "test_brake": False,
                               "initial_wheel_slip": 1.0, "brake_torque": 3000.0}) as s:
        names = ["vehicle_speed", "wheel_speed", "distance", "longitudinal_acceleration",
                 "vehicle_stopped"]
        _, braking = s.run(3000, 1e-3, names)
        assert braking[-1, 4] == 1.0, "not at rest after 3 s"
        s.set({"drive_torque": 150.0})
        _, rest = s.run(60_000, 1e-3, names)
        assert np.all(rest[:, 0] == 0.0) and np.all(rest[:, 1] == 0.0)
        assert np.all(rest[:, 2] == braking[-1, 2])
        s.set({"brake_torque": 0.0})
        times, start = s.run(3000, 1e-3, names)
    q = ref.Quarter(p, drive=150.0)
    t_rel = times - times[0]
    _, yr, _ = q.simulate([0.0, 0.0, 0.0, 0.0, 0.0], t_rel[-1], t_rel)
    dev = np.max(np.abs(start[:, 0] - yr[0]))
    fh.record_deviation("start from rest vs scipy (speed)", dev, 1e-6)
    assert dev <= 1e-6
    assert_no_chatter(start[:, 3])
    assert start[-1, 0] > 0.5 and np.all(np.diff(start[:, 0]) >= 0.0)


def assert_no_chatter(acceleration):
    """The acceleration after a start from rest rises without overshoot or oscillation: its
    increments (beyond round-off, 1e-9 of its maximum) change sign at most once (rise, then the slow
    decline as the road load grows)."""
    steps = np.diff(acceleration)
    steps = steps[np.abs(steps) > 1e-9 * np.max(np.abs(acceleration))]
    changes = int(np.sum(np.sign(steps[1:]) != np.sign(steps[:-1])))
    assert changes <= 1, f"acceleration oscillates: {changes} sign changes of its increments"


# --------------------------------------------------------------------------------------------
# Vehicle7Dof
# --------------------------------------------------------------------------------------------

#: Test manoeuvres off: the master (the test) drives the inputs.
NO_MANOEUVRE = {"test_steer": 1, "test_brake": False}


def test_straight_braking_matches_longitudinal_2dof_per_wheel():
    """Vehicle7Dof with the CG midway and at ground level (equal, constant wheel loads m g/4), equal
    brake torque on every wheel and a symmetric tire (the shipped look-up table: no force at zero
    slip) brakes straight; each wheel is then exactly a Longitudinal2Dof quarter vehicle of mass
    m/4 with a quarter of the drag.  Both FMUs integrate with the same 0.1 ms RK4 substeps and
    evaluate the same equations in a different order: tolerance 1e-9 relative to the signal range
    (round-off, amplified near standstill where the wheel modes are fastest)."""
    common = {"wheel_radius": 0.344, "wheel_inertia": 1.7, "tire_model": 7, "solver": 1, "solver_max_step": 1e-4,
              "rolling_resistance_coefficient": 0.01, "rolling_resistance_speed_coefficient": 2e-4,
              "low_speed_threshold": 0.5, "initial_speed": 25.0, "drag_coefficient": 0.3}
    m = 1200.0
    v7 = run(V7, {**common, **NO_MANOEUVRE, "vehicle_mass": m, "cg_to_front_axle": 1.3,
                  "cg_to_rear_axle": 1.3, "cg_height": 0.0, "frontal_area": 2.0,
                  "brake_torque_front_share": 0.5, "brake_torque": 4 * 700.0}, 5.0, 1e-3)
    l2 = run(L2, {**common, "test_brake": False, "vehicle_mass": m / 4, "frontal_area": 0.5,
                  "brake_torque": 700.0}, 5.0, 1e-3)
    pairs = [("longitudinal_speed", "vehicle_speed"), ("longitudinal_acceleration", "longitudinal_acceleration"),
             ("distance", "distance"), ("stopping_distance", "stopping_distance")]
    for w in ref.WHEELS:
        pairs += [(f"wheel_speed_{w}", "wheel_speed"), (f"longitudinal_slip_{w}", "longitudinal_slip"),
                  (f"longitudinal_tire_force_{w}", "longitudinal_tire_force")]
    worst, where = 0.0, ""
    for a, b in pairs:
        scale = max(np.ptp(col(l2, b)), 1e-12)
        dev = np.max(np.abs(col(v7, a) - col(l2, b))) / scale
        if dev > worst:
            worst, where = dev, a
    assert col(v7, "vehicle_stopped")[-1] and col(l2, "vehicle_stopped")[-1]
    assert np.all(col(v7, "lateral_velocity") == 0.0) and np.all(col(v7, "yaw_rate") == 0.0)
    fh.record_deviation("Vehicle7Dof straight braking vs Longitudinal2Dof (relative)", worst, 1e-9, where)
    assert worst <= 1e-9


def test_low_speed_turn_matches_kinematic_radius():
    """At 3 m/s with a constant road-wheel angle the path radius V/r of the CG equals the kinematic
    bicycle's L/(cos(beta) tan(delta)) (sheet 4.1).  Deviations expected: the understeer term
    K a_y ~ 1e-3 rad/(m/s^2) x 0.35 m/s^2 ~ 4e-4 rad (0.4 % of delta = 0.1), the parallel steering of
    two front wheels ~ (t/2R)^2 ~ 1e-3, the slight deceleration (quasi-steady): tolerance 1 %."""
    delta = 0.1
    res = run(V7, {"test_steer": 2, "test_steer_angle": delta, "test_steer_start": 0.0,
                   "test_brake": False, "initial_speed": 3.0, "tire_model": 7,
                   "drive_torque": 40.0}, 20.0, 0.01)
    t = col(res, "time")
    late = t > 10.0
    radius = col(res, "vehicle_speed")[late] / col(res, "yaw_rate")[late]
    expected = ref.kinematic_radius(ref.BMW_320I, delta)
    dev = np.max(np.abs(radius / expected - 1.0))
    fh.record_deviation("low-speed turn radius vs kinematic (relative)", dev, 1e-2,
                        f"R {radius.mean():.3f} m vs {expected:.3f} m")
    assert dev <= 1e-2


def test_mirror_steering_gives_mirror_motion():
    """Steering left and right by the same angle (a step steer followed by braking to rest, with a
    symmetric tire) gives mirror images: vx, X and the speeds of mirrored wheels equal; vy, r, Y,
    yaw angle, slip angles and side forces of mirrored wheels opposite.  Tolerance 1e-9 relative to
    each signal's range (round-off of the mirrored sums)."""
    base = {"test_steer": 2, "test_steer_start": 0.2, "test_brake": True, "test_brake_start": 1.5,
            "tire_model": 7, "initial_speed": 15.0}
    left = run(V7, {**base, "test_steer_angle": 0.05}, 6.0, 1e-3)
    right = run(V7, {**base, "test_steer_angle": -0.05}, 6.0, 1e-3)
    even = ["longitudinal_speed", "position_x", "longitudinal_acceleration", "distance"]
    odd = ["lateral_velocity", "yaw_rate", "position_y", "yaw_angle", "lateral_acceleration"]
    swapped_even = ["wheel_speed", "longitudinal_slip", "longitudinal_tire_force", "wheel_load"]
    swapped_odd = ["slip_angle", "lateral_tire_force", "aligning_moment"]
    checks = [(n, n, 1) for n in even] + [(n, n, -1) for n in odd]
    for a, b in (("fl", "fr"), ("rl", "rr"), ("fr", "fl"), ("rr", "rl")):
        checks += [(f"{n}_{a}", f"{n}_{b}", 1) for n in swapped_even]
        checks += [(f"{n}_{a}", f"{n}_{b}", -1) for n in swapped_odd]
    worst, where = 0.0, ""
    for a, b, sign in checks:
        scale = max(np.ptp(col(left, a)), 1e-12)
        dev = np.max(np.abs(col(left, a) - sign * col(right, b))) / scale
        if dev > worst:
            worst, where = dev, a
    assert np.max(np.abs(col(left, "yaw_rate"))) > 0.1, "the car did not turn"
    fh.record_deviation("Vehicle7Dof mirror symmetry (relative)", worst, 1e-9, where)
    assert worst <= 1e-9


def test_sum_of_forces_equals_mass_times_acceleration():
    """At every output point of the default experiment (step steer, braking in the turn, rest) with
    aerodynamic drag added: the tire forces of the outputs, rotated by the road-wheel angle into body
    axes (front wheels steered), satisfy sum Fx_b - F_aero = m a_x, sum Fy_b = m a_y and
    sum (x_i Fy_b - y_i Fx_b) + sum Mz = Iz r' (sheet 6.2); the loads sum to m g and equal the
    quasi-static load transfer of sheet 6.2 at the output accelerations.  Tolerance 1e-8 of m g
    (1e-4 N) on forces and loads, times lf on the moment: the balances are algebraic in the outputs
    (round-off of sums of ~1e4 N is ~1e-11 N), and the load-transfer iteration, stopped at
    1e-10 m/s^2, moves the loads by ~m h/L * 1e-10 ~ 3e-8 N."""
    p = dict(ref.BMW_320I)
    res = run(V7, {"drag_coefficient": 0.3, "frontal_area": 2.0}, 8.0, 1e-3)
    delta = col(res, "road_wheel_angle")
    fx_b = np.zeros_like(delta)
    fy_b = np.zeros_like(delta)
    mz = np.zeros_like(delta)
    for i, (w, (x, y)) in enumerate(zip(ref.WHEELS, ref.corner_positions(p))):
        d = delta if i < 2 else 0.0
        fx, fy = col(res, f"longitudinal_tire_force_{w}"), col(res, f"lateral_tire_force_{w}")
        bx, by = fx * np.cos(d) - fy * np.sin(d), fx * np.sin(d) + fy * np.cos(d)
        fx_b += bx
        fy_b += by
        mz += x * by - y * bx + col(res, f"aligning_moment_{w}")
    m, weight = p["vehicle_mass"], p["vehicle_mass"] * ref.G
    ax, ay = col(res, "longitudinal_acceleration"), col(res, "lateral_acceleration")
    dev_x = np.max(np.abs(fx_b - col(res, "aerodynamic_drag") - m * ax))
    dev_y = np.max(np.abs(fy_b - m * ay))
    dev_z = np.max(np.abs(mz - p["yaw_inertia"] * col(res, "yaw_acceleration")))
    loads = ref.quasi_static_loads(p, ax, ay)
    dev_fz = max(np.max(np.abs(col(res, f"wheel_load_{w}") - fz)) for w, fz in zip(ref.WHEELS, loads))
    dev_sum = np.max(np.abs(sum(col(res, f"wheel_load_{w}") for w in ref.WHEELS) - weight))
    tol = 1e-8 * weight
    fh.record_deviation("Vehicle7Dof sum Fx - m ax", dev_x, tol)
    fh.record_deviation("Vehicle7Dof sum Fy - m ay", dev_y, tol)
    fh.record_deviation("Vehicle7Dof yaw moment - Iz r'", dev_z, tol * p["cg_to_front_axle"])
    fh.record_deviation("Vehicle7Dof wheel loads vs quasi-static load transfer", max(dev_fz, dev_sum), tol)
    assert np.max(np.abs(ay)) > 3.0 and np.min(ax) < -4.0, "manoeuvre too mild to test anything"
    assert dev_x <= tol and dev_y <= tol and dev_z <= tol * p["cg_to_front_axle"]
    assert dev_fz <= tol and dev_sum <= tol


def test_velocities_integrate_the_output_accelerations():
    """The body states follow the output accelerations: vx' = a_x + vy r, vy' = a_y - vx r and
    (yaw rate)' = yaw_acceleration (sheet 6.2), with the derivatives taken from the outputs by central
    differences at 1 ms, over the default experiment.  Tolerance per sample: three times the central
    difference's truncation error h^2/6 |d3v/dt3| = |second difference of the right-hand side| / 6
    (largest of the neighbouring samples), plus 1e-9 of the signal; the samples within 3 ms of the
    steer step, the brake application, a wheel locking and the stop (jumps of the accelerations)
    are left out."""
    res = run(V7, {}, 8.0, 1e-3)
    t = col(res, "time")
    vx, vy, r = col(res, "longitudinal_speed"), col(res, "lateral_velocity"), col(res, "yaw_rate")
    rates = {"longitudinal_speed": (vx, col(res, "longitudinal_acceleration") + vy * r),
             "lateral_velocity": (vy, col(res, "lateral_acceleration") - vx * r),
             "yaw_rate": (r, col(res, "yaw_acceleration"))}
    jumps = [0.5, 3.0, t[np.argmax(col(res, "vehicle_stopped") > 0.5)]]  # steer, brake, stop
    for w in ref.WHEELS:
        spin = col(res, f"wheel_speed_{w}")
        jumps += list(t[1:][(spin[1:] == 0.0) & (spin[:-1] != 0.0)])
    inner = t[1:-1]
    keep = np.ones(inner.shape, bool)
    for jump in jumps:
        keep &= np.abs(inner - jump) > 3e-3
    worst = 0.0
    for v, f in rates.values():
        derivative = (v[2:] - v[:-2]) / 2e-3
        truncation = np.abs(f[2:] - 2 * f[1:-1] + f[:-2]) / 6
        local = np.maximum.reduce([truncation, np.roll(truncation, 1), np.roll(truncation, -1)])
        tol = 3 * local + 1e-9 * np.max(np.abs(f))
        ratio = np.abs(derivative - f[1:-1])[keep] / tol[keep]
        worst = max(worst, float(np.max(ratio)))
    fh.record_deviation("Vehicle7Dof velocities vs integrated accelerations (/ tolerance)", worst, 1.0)
    assert worst <= 1.0


def test_vehicle_7dof_standstill_and_start():
    """After braking to rest in the default experiment the vehicle stays exactly at rest for 60 s
    with the brakes on and a drive torque below the brake torque (all velocities exactly zero, path
    constant); with the brakes released it starts from rest under the drive torque: speed rises
    monotonically, no lateral motion with a symmetric tire, and the acceleration rises without
    overshoot or oscillation."""
    with fh.Slave(fh.fmu_of(V7), {"tire_model": 7}) as s:
        names = ["longitudinal_speed", "lateral_velocity", "yaw_rate", "position_x", "position_y",
                 "vehicle_stopped", "longitudinal_acceleration"] + [f"wheel_speed_{w}" for w in ref.WHEELS]
        _, first = s.run(8000, 1e-3, names)
        assert first[-1, 5] == 1.0, "not at rest at the end of the default experiment"
        s.set({"drive_torque": 300.0})
        _, rest = s.run(600, 0.1, names)
        moving = [n for k, n in enumerate(names) if k != 5 and np.any(rest[:, k] != first[-1, k])]
        assert not moving, f"moved while at rest: {moving}"
    start_sv = {**NO_MANOEUVRE, "tire_model": 7, "initial_speed": 0.0, "drive_torque": 600.0}
    res = run(V7, start_sv, 3.0, 1e-3)
    vx = col(res, "longitudinal_speed")
    assert vx[-1] > 1.0 and np.all(np.diff(vx) >= 0.0)
    assert np.all(col(res, "lateral_velocity") == 0.0) and np.all(col(res, "yaw_rate") == 0.0)
    assert_no_chatter(col(res, "longitudinal_acceleration"))
