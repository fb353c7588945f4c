"""Independent reference for the vdfmu longitudinal FMUs (Longitudinal2Dof, Vehicle7Dof).

Transcribed by hand from the reference sheet (sections 6.1, 6.2, 6.3, 6.5, 8.7) and the model
documentation (equations in words, low-speed regularisation, brake and standstill rules), NOT from the
Rust sources and NOT from FMU results.  Trajectories are solved with scipy's ``solve_ivp`` (DOP853,
rtol 1e-10, atol 1e-10) as a sequence of smooth phases separated by events (wheel lock, pressure
limit, vehicle at rest), so the integrator never steps over a switch.

Conventions: ISO 8855, SI units.  Longitudinal slip kappa = (r omega - v)/max(|v|, v_low) (0 rolling,
-1 locked); braking slip s = -kappa.

Quarter vehicle (Longitudinal2Dof), states v, omega, distance (+ valve lag q and pressure p):

    m v'   = Fx - F_aero - m g sin(theta)             Fz = m g cos(theta)
    I w'   = T_drive - T_b sgn(w) - r Fx + r F_rr      T_b = K_f p + T_brake
    F_aero = 1/2 rho cd A (v + v_w)|v + v_w|,  F_rr = -(f0 + f1|v| + f2 v^2) Fz tanh(4 v / v_low)
    ABS off: T_B q' = 1 - q,  p' = R q  until p reaches the driver's pressure.

The tire of the ABS example is Fx = -mu(s) Fz with the mu-slip table of sheet 6.5 (piecewise linear),
mirrored for driving, held at mu(1) beyond |kappa| = 1; on a road of friction mu it is scaled by
Pacejka's similarity method, Fx(kappa) = mu Fx_1(kappa / mu) (the tire library's look-up rule).
"""

import math

import numpy as np
from scipy.integrate import quad, solve_ivp

G = 9.80665
FOOT = 0.3048
POUND_FORCE = 4.4482216152605
SLUG = POUND_FORCE / FOOT
PSI = POUND_FORCE / 0.0254 ** 2

#: DOP853's default rtol and atol.
RTOL = 1e-10

#: sldemo_absdata.m, reference sheet 6.5: braking slip 0:0.05:1 and friction coefficient.
MU_SLIP_S = np.linspace(0.0, 1.0, 21)
MU_SLIP_MU = np.array([0, .4, .8, .97, 1.0, .98, .96, .94, .92, .9, .88, .855, .83, .81, .79, .77,
                       .75, .73, .72, .71, .7])
MU_PEAK = float(MU_SLIP_MU.max())
MU_LOCKED = float(MU_SLIP_MU[-1])

#: The quarter vehicle of the ABS example in SI: the example's wheel carries W = m g / 4 of its
#: m = 50 slug vehicle, so the quarter vehicle has 12.5 slug.
QUARTER = {
    "vehicle_mass": 12.5 * SLUG,
    "wheel_radius": 15.0 / 12.0 * FOOT,
    "wheel_inertia": 5.0 * SLUG * FOOT ** 2,
    "initial_speed": 88.0 * FOOT,
    "brake_gain": (POUND_FORCE * FOOT) / PSI,   # Kf = 1 lbf ft / psi
    "test_brake_pressure": 1500.0 * PSI,        # PBmax
    "brake_time_constant": 0.01,                # TB
    "abs_target_slip": 0.2,
    "low_speed_threshold": 0.5,
    "air_density": 1.225,
}

#: Speed below which a braked vehicle is at rest, as a fraction of the low-speed threshold
#: (model documentation: 1/100 of the threshold).
STOP_FRACTION = 1e-2


def mu_slip(s):
    """Friction coefficient of the ABS example's table at braking slip s (clamped to [0, 1])."""
    return np.interp(np.clip(s, 0.0, 1.0), MU_SLIP_S, MU_SLIP_MU)


def fx_mu_slip(kappa, fz, mu=1.0):
    """Longitudinal force [N] of the mu-slip tire at ISO slip kappa, load fz, road friction mu."""
    if mu <= 0.0:
        return 0.0
    k = kappa / mu
    return mu * math.copysign(1.0, k) * float(mu_slip(abs(k))) * fz if k != 0.0 else 0.0


def slip(rolling_speed, v, v_low):
    """ISO longitudinal slip with the low-speed regularisation."""
    return (rolling_speed - v) / max(abs(v), v_low)


def rolling_resistance(v, fz, f, v_low):
    """Rolling-resistance force [N] (negative when moving forward), f = (f0, f1, f2)."""
    f0, f1, f2 = f
    return -(f0 + f1 * abs(v) + f2 * v * v) * fz * math.tanh(4.0 * v / v_low)


def drag(v, wind, rho, cd, area):
    w = v + wind
    return 0.5 * rho * cd * area * w * abs(w)


class Quarter:
    """The quarter vehicle with constant inputs; phases 'rolling', 'locked', 'rest'."""

    def __init__(self, p, drive=0.0, brake_torque=0.0, pressure=0.0, grade=0.0, wind=0.0,
                 mu=1.0, fx=fx_mu_slip):
        self.p = dict(p)
        self.drive, self.brake_torque, self.pressure = drive, brake_torque, pressure
        self.grade, self.wind, self.mu, self.fx = grade, wind, mu, fx
        self.m, self.r, self.inertia = p["vehicle_mass"], p["wheel_radius"], p["wheel_inertia"]
        self.fz = self.m * G * math.cos(grade)
        self.f = (p.get("rolling_resistance_coefficient", 0.0),
                  p.get("rolling_resistance_speed_coefficient", 0.0),
                  p.get("rolling_resistance_speed_squared_coefficient", 0.0))
        self.v_low = p["low_speed_threshold"]

    def forces(self, y):
        """(Fx, F_rr, F_aero, applied brake torque, free wheel torque) at y = [v, w, s, q, p]."""
        v, w, _, _, pressure = y
        k = slip(w * self.r, v, self.v_low)
        fx = self.fx(k, self.fz, self.mu)
        frr = rolling_resistance(v, self.fz, self.f, self.v_low)
        fa = drag(v, self.wind, self.p["air_density"], self.p.get("drag_coefficient", 0.0),
                  self.p.get("frontal_area", 0.0))
        tb = self.p["brake_gain"] * pressure + self.brake_torque
        free = self.drive - self.r * fx + self.r * frr
        return fx, frr, fa, tb, free

    def rhs(self, phase, saturated):
        def f(t, y):
            fx, frr, fa, tb, free = self.forces(y)
            dv = (fx - fa - self.m * G * math.sin(self.grade)) / self.m
            if phase == "rolling":
                dw = (free - tb * math.copysign(1.0, y[1]) if y[1] != 0.0 else free) / self.inertia
            else:
                dw = 0.0
            if phase == "rest":
                dv = 0.0
            dq = (1.0 - y[3]) / self.p["brake_time_constant"]
            dp = 0.0 if saturated else self.p.get("brake_pressure_rate", 0.0) * y[3]
            return [dv, dw, y[0], dq, dp]
        return f

    def simulate(self, y0, t_end, t_eval, phase="rolling", max_phases=20, tolerance=RTOL):
        """Piecewise solution; returns (t, y[5, n], list of (event time, new phase)). ``tolerance``
        is DOP853's rtol and atol; the mu-slip table's kinks are not phases, so the step across
        one errs by about the tolerance (1e-10 leaves ~3e-6 m/s after three kinks at low speed;
        1e-12 leaves 4e-11 m/s against 1e-13)."""
        y0 = np.array(y0, dtype=float)
        saturated = self.pressure <= y0[4]
        if saturated:
            y0[4] = self.pressure
        t0, ts, ys, log = 0.0, [], [], []
        v_stop = STOP_FRACTION * self.v_low
        for _ in range(max_phases):
            events = []

            def lock(t, y):
                return y[1]
            lock.terminal, lock.direction = True, -1

            def release(t, y):
                _, _, _, tb, free = self.forces(y)
                return abs(free) - tb
            release.terminal, release.direction = True, 1

            def stop(t, y):
                return y[0] - v_stop
            stop.terminal, stop.direction = True, -1

            def full(t, y):
                return y[4] - self.pressure
            full.terminal, full.direction = True, 1

            if phase == "rolling":
                events = [lock]
            elif phase == "locked":
                events = [release, stop]
            if not saturated:
                events.append(full)
            sel = t_eval[(t_eval >= t0) & (t_eval <= t_end)]
            sol = solve_ivp(self.rhs(phase, saturated), (t0, t_end), y0, method="DOP853",
                            rtol=tolerance, atol=tolerance, t_eval=sel, events=events or None)
            ts.append(sol.t)
            ys.append(sol.y)
            if sol.status != 1:
                break
            fired = [(e, ev[0], yv[0]) for e, ev, yv in zip(events, sol.t_events, sol.y_events)
                     if len(ev)]
            event, t0, y0 = min(fired, key=lambda f: f[1])
            y0 = np.array(y0)
            if event is full:
                saturated, y0[4] = True, self.pressure
            elif event is lock:
                y0[1] = 0.0
                _, _, _, tb, free = self.forces(y0)
                phase = "locked" if abs(free) <= tb else "rolling"
            elif event is release:
                phase = "rolling"
            elif event is stop:
                y0[0], phase = 0.0, "rest"
            log.append((t0, phase))
        return np.concatenate(ts), np.concatenate(ys, axis=1), log


def locked_stop(v0, mu_locked, m, b, grade, v_low, v_stop=None, mu_curve=mu_slip):
    """Stopping distance [m] and time [s] of a locked wheel from v0, with drag b v^2 [N] and grade.

    Above v_low the braking slip of a locked wheel is 1, the friction mu_locked, and
    m v' = -(a + b v^2) with a = m g (mu_locked cos(theta) + sin(theta)): distance
    (m / 2b) ln((a + b v0^2)/(a + b v_low^2)) (Gillespie's form; v0^2/(2a/m) for b = 0) and time
    (m / sqrt(ab)) (atan(v0 sqrt(b/a)) - atan(v_low sqrt(b/a))).  Below v_low the regularised slip
    is v / v_low, the friction mu(v / v_low) (times the ratio mu_locked / mu(1) of the road), and the
    remaining distance and time to v_stop are integrated numerically (scipy quad).
    """
    v_stop = STOP_FRACTION * v_low if v_stop is None else v_stop
    scale = mu_locked / float(mu_curve(1.0))
    a = m * G * (mu_locked * math.cos(grade) + math.sin(grade))
    if b > 0:
        d_high = m / (2 * b) * math.log((a + b * v0 ** 2) / (a + b * v_low ** 2))
        t_high = m / math.sqrt(a * b) * (math.atan(v0 * math.sqrt(b / a))
                                         - math.atan(v_low * math.sqrt(b / a)))
    else:
        d_high = m * (v0 ** 2 - v_low ** 2) / (2 * a)
        t_high = m * (v0 - v_low) / a

    def force(v):
        mu = scale * float(mu_curve(v / v_low / scale)) if scale > 0 else 0.0
        return m * G * (mu * math.cos(grade) + math.sin(grade)) + b * v * v

    kinks = [v_low * s * scale for s in MU_SLIP_S if v_stop < v_low * s * scale < v_low]
    d_low = quad(lambda v: m * v / force(v), v_stop, v_low, epsabs=1e-13, epsrel=1e-12, limit=200,
                 points=kinks or None)[0]
    t_low = quad(lambda v: m / force(v), v_stop, v_low, epsabs=1e-13, epsrel=1e-12, limit=200,
                 points=kinks or None)[0]
    return d_high + d_low, t_high + t_low


def coast_down_speed(t, v0, m_eff, a, b):
    """Speed of m_eff v' = -(a + b v^2) from v0 (valid while v > 0):
    v = sqrt(a/b) tan(atan(v0 sqrt(b/a)) - sqrt(a b) t / m_eff)."""
    k = math.sqrt(a / b)
    return k * np.tan(math.atan(v0 / k) - math.sqrt(a * b) * np.asarray(t) / m_eff)


# --------------------------------------------------------------------------------------------
# Vehicle7Dof geometry (reference sheet 6.2), for the checks computed from outputs
# --------------------------------------------------------------------------------------------

WHEELS = ("fl", "fr", "rl", "rr")

#: CommonRoad vehicle 2 (BMW 320i), reference sheet section 5.
BMW_320I = {
    "vehicle_mass": 1093.2952,
    "yaw_inertia": 1791.6,
    "cg_to_front_axle": 1.156196,
    "cg_to_rear_axle": 1.422717,
    "cg_height": 0.574869,
    "front_track_width": 1.38684,
    "rear_track_width": 1.36398,
    "wheel_radius": 0.344,
    "wheel_inertia": 1.7,
}


def corner_positions(p):
    """(x_i, y_i) of FL, FR, RL, RR from the CG, y to the left."""
    lf, lr = p["cg_to_front_axle"], p["cg_to_rear_axle"]
    tf, tr = p["front_track_width"], p["rear_track_width"]
    return [(lf, tf / 2), (lf, -tf / 2), (-lr, tr / 2), (-lr, -tr / 2)]


def quasi_static_loads(p, ax, ay):
    """Wheel loads FL, FR, RL, RR [N] of sheet 6.2: static m g l_other/(2L), longitudinal transfer
    -/+ m h ax/(2L) front/rear, lateral transfer -/+ m h ay (l_other/L)/t on the left/right."""
    m, h = p["vehicle_mass"], p["cg_height"]
    lf, lr = p["cg_to_front_axle"], p["cg_to_rear_axle"]
    tf, tr = p["front_track_width"], p["rear_track_width"]
    wb = lf + lr
    ax, ay = np.asarray(ax), np.asarray(ay)
    front = m * G * lr / (2 * wb) - m * h * ax / (2 * wb)
    rear = m * G * lf / (2 * wb) + m * h * ax / (2 * wb)
    lat_f = m * h * ay * (lr / wb) / tf
    lat_r = m * h * ay * (lf / wb) / tr
    return [front - lat_f, front + lat_f, rear - lat_r, rear + lat_r]


def kinematic_radius(p, steer):
    """Turn radius of the CG of the kinematic bicycle (Rajamani 2.2, sheet 4.1):
    beta = atan(lr tan(delta)/L), R = L/(cos(beta) tan(delta))."""
    wb = p["cg_to_front_axle"] + p["cg_to_rear_axle"]
    beta = math.atan(p["cg_to_rear_axle"] * math.tan(steer) / wb)
    return wb / (math.cos(beta) * math.tan(steer))
