"""Physics tests of Powertrain, AccController and AccVehicle against independent references.

Sources of expected values:
* ``reference/powertrain_acc.py``: the tables and equations of the reference sheet (section 7.1,
  the MathWorks sldemo_autotrans / ARCH-COMP AT benchmark) typed in their own US units, the
  benchmark's hybrid dynamics solved with scipy solve_ivp (DOP853, rtol 1e-11) with events at the
  exact shift-threshold crossings, and the documented sampled PID;
* the shift schedule and converter tables evaluated in the test (shift speeds, K and TR at stall,
  the stall speed as the root of Te = (N / K)^2);
* closed forms of the ACC (section 9): with integral action the speed settles at the set speed,
  behind a constant-speed leader the gap at standstill distance + time gap * leader speed;
* ISO 15622 (ACC systems): the smallest time gap an ACC may settle at is 0.8 s, used as the
  stated safety minimum of the default scenario.

The co-simulation of the AccController and Powertrain FMUs in a Python master
(scripts/examples/acc_cosim.py) is compared with the AccVehicle FMU, which holds the same code
(see test_cosimulation_reproduces_acc_vehicle for the tolerance).
"""

import sys
from pathlib import Path

import numpy as np
import pytest

import fmu_helpers as fh
from reference import powertrain_acc as ref

sys.path.insert(0, str(fh.REPO / "scripts" / "examples"))
import acc_cosim  # noqa: E402

#: Substep of the FMUs' integrator (solver_max_step default) [s].
SUBSTEP = 1e-3



def powertrain(stop, start_values=None, interval=SUBSTEP):
    return fh.simulate(fh.fmu_of("Powertrain"), stop_time=stop, output_interval=interval,
                       start_values=start_values or {})


def acc_vehicle(stop, start_values=None, interval=0.02):
    return fh.simulate(fh.fmu_of("AccVehicle"), stop_time=stop, output_interval=interval,
                       start_values=start_values or {})


def shifts(result):
    """[(time of the first sample in the new gear, from, to)]."""
    g = np.asarray(result["gear"])
    return [(float(result["time"][i + 1]), int(g[i]), int(g[i + 1])) for i in np.nonzero(np.diff(g))[0]]


# --------------------------------------------------------------------------------------------
# Powertrain
# --------------------------------------------------------------------------------------------

def _read_csv(path):
    """(header cells, rows of cells) of a shipped table, comments and blank lines skipped."""
    lines = [ln.strip() for ln in Path(path).read_text().splitlines()]
    rows = [ln.split(",") for ln in lines if ln and not ln.startswith("#")]
    return rows[0], rows[1:]


def _numbers(cells):
    return np.array([float(c.split("[")[0]) for c in cells])


def test_shipped_tables_are_the_reference_sheet():
    """The CSV files in the FMU's resources/ hold the reference sheet's tables (section 7.1) in
    the units their headers name: a transcription check of the shipped data, exact."""
    folder = Path(fh.extracted(fh.fmu_of("Powertrain"))) / "resources"
    header, rows = _read_csv(folder / "engine_torque.csv")
    assert header[0] == "engine_torque [lbf.ft]" and all(c.endswith("[rpm]") for c in header[1:])
    assert np.array_equal(_numbers(header[1:]), ref.ENGINE_RPM)
    assert all(r[0].endswith("[%]") for r in rows)
    assert np.array_equal(_numbers([r[0] for r in rows]), ref.ENGINE_THROTTLE)
    assert np.array_equal(np.array([_numbers(r[1:]) for r in rows]), ref.ENGINE_TORQUE)
    header, rows = _read_csv(folder / "torque_converter.csv")
    assert header == ["speed_ratio [1]", "capacity_factor [rpm/sqrt(lbf.ft)]", "torque_ratio [1]"]
    table = np.array([_numbers(r) for r in rows])
    assert np.array_equal(table, np.column_stack([ref.SPEED_RATIO, ref.CAPACITY_FACTOR, ref.TORQUE_RATIO]))
    for name, throttle, speeds in (("upshift_schedule.csv", ref.UPSHIFT_THROTTLE, ref.UPSHIFT_MPH),
                                   ("downshift_schedule.csv", ref.DOWNSHIFT_THROTTLE, ref.DOWNSHIFT_MPH)):
        header, rows = _read_csv(folder / name)
        assert header[0] == "throttle [%]" and all(c.endswith("[mph]") for c in header[1:])
        table = np.array([_numbers(r) for r in rows])
        assert np.array_equal(table, np.column_stack([throttle, speeds])), name
    md = fh.variable_by_name(fh.model_description(fh.fmu_of("Powertrain")))
    ratios = [float(md[f"gear_ratio_{g}"].start) for g in range(1, 5)]
    assert ratios == ref.GEAR_RATIOS, "4th gear is 0.677 (0.667 is a known transcription error)"


def _band_deviation(got, t, bands):
    """Distance of ``got`` from the band spanned by the reference over [t - 1 substep, t]:
    ``bands`` are reference values at t, at t - 1 substep and, where a shift (a kink) lies in
    between, at the shift."""
    low, high = np.minimum.reduce(bands), np.maximum.reduce(bands)
    dev = np.maximum(0.0, np.maximum(low - got, got - high))
    i = int(np.argmax(dev))
    print(f"  largest deviation {dev[i]:.3e} at t = {t[i]:.3f} s")
    return dev


def test_throttle_step_matches_scipy_transcription():
    """Default experiment (throttle step to 60 % at t = 0, 30 s) vs the scipy transcription of the
    benchmark in US units (reference/powertrain_acc.py), sampled every 1 ms.

    The FMU locates the crossing of each shift speed as a state event and starts the 0.08 s wait
    there, as the reference does: each shift time must lie within offset = speed_tol / a of the
    reference's, a the reference's acceleration at the crossing (the speed offset below moves the
    crossing by that), and the first 1 ms sample in the new gear up to 1 ms later.  Vehicle speed
    and engine speed are compared with the band of the reference over [t - offset, t + offset].
    Tolerances: rolling resistance fades in through tanh(4 v / 0.1 m/s) in the FMU where the
    reference uses sgn(v); the missing impulse is computed here from the reference trajectory
    (about 7e-4 m/s); the speed tolerance is twice that, the engine-speed tolerance that speed
    offset carried to the engine through the 1st-gear ratio (turbine speed), times two."""
    result = powertrain(30.0)
    t = result["time"]
    expected, expected_shifts = ref.simulate_constant_throttle(60.0, 30.0, t)
    # Impulse of the rolling resistance the FMU's smooth sign leaves out, per unit mass.
    v = expected["mph"] * ref.MPH
    mass = ref.IV * ref.LBF_FT / ref.RPM / ref.FOOT ** 2
    missing = 40 * ref.POUND_FORCE * (1 - np.tanh(4 * v / 0.1)) / mass
    speed_offset = float(np.sum(0.5 * (missing[1:] + missing[:-1]) * np.diff(t)))
    speed_tol = 2 * speed_offset
    first_gear = ref.GEAR_RATIOS[0] * ref.FINAL_DRIVE / ref.FOOT / ref.RPM
    rpm_tol = 2 * speed_offset * first_gear

    got = shifts(result)
    assert [(a, b) for _, a, b in got] == [(1, 2), (2, 3), (3, 4)]
    # lag: the first 1 ms sample in the new gear minus the reference's shift: the FMU's shift time
    # error (at most offset = speed_tol / a) plus up to one sample.
    lag = [g[0] - e[0] for g, e in zip(got, expected_shifts)]
    print("shift lag FMU - reference [ms]:", np.round(np.array(lag) * 1e3, 3))
    accel = np.gradient(v, t)
    offset = [speed_tol / float(np.interp(e[0] - 0.08, t, accel)) for e in expected_shifts]
    # The FMU may shift up to max(offset) earlier or later than the reference: the band is the
    # reference over [t - offset, t + offset], including its value at a shift inside that window.
    off = max(offset)
    ahead, _ = ref.simulate_constant_throttle(60.0, 30.0, np.minimum(t + off, 30.0))
    behind, _ = ref.simulate_constant_throttle(60.0, 30.0, np.maximum(t - off, 0.0))
    kinks = t.copy()
    for t_shift, _, _ in expected_shifts:
        kinks[(t - off <= t_shift) & (t_shift <= t + off)] = t_shift
    at_kinks, _ = ref.simulate_constant_throttle(60.0, 30.0, kinks)
    dev_v = _band_deviation(result["vehicle_speed"], t,
                            [v] + [r["mph"] * ref.MPH for r in (ahead, behind, at_kinks)])
    dev_n = _band_deviation(result["engine_speed"] / ref.RPM, t,
                            [expected["rpm"]] + [r["rpm"] for r in (ahead, behind, at_kinks)])
    fh.record_deviation("test_throttle_step_matches_scipy_transcription shift lag",
                        max(lag), SUBSTEP + max(offset), "s, FMU vs the exact crossing + delay")
    fh.record_deviation("test_throttle_step_matches_scipy_transcription vehicle_speed",
                        float(dev_v.max()), speed_tol, "m/s")
    fh.record_deviation("test_throttle_step_matches_scipy_transcription engine_speed",
                        float(dev_n.max()), rpm_tol, "rpm")
    assert all(-dt <= x <= SUBSTEP + dt for x, dt in zip(lag, offset)), (lag, offset)
    assert dev_v.max() <= speed_tol
    assert dev_n.max() <= rpm_tol


@pytest.mark.parametrize("throttle", [0.3, 0.6, 0.9])
def test_upshift_speeds_follow_the_schedule(throttle):
    """Constant throttle from rest: every upshift happens 0.08 s (shift_delay) after the vehicle
    speed crossed the upshift table's speed for that gear at that throttle (the table evaluated
    here, reference sheet values).  The FMU detects the crossing at the end of a substep, so the
    speed shift_delay before the shift lies between the table value and the table value plus one
    substep of acceleration."""
    result = powertrain(40.0, {"test_throttle": throttle})
    t, v, a = result["time"], result["vehicle_speed"], result["longitudinal_acceleration"]
    got = shifts(result)
    assert [(f, to) for _, f, to in got] == [(1, 2), (2, 3), (3, 4)], got
    worst = 0.0
    for t_shift, gear, _ in got:
        table = ref.upshift_mph(gear, 100 * throttle) * ref.MPH
        i = int(round((t_shift - 0.08) / SUBSTEP))
        assert abs(t[i] - (t_shift - 0.08)) < 1e-9
        margin = a[i] * SUBSTEP
        print(f"{gear}->{gear + 1}: table {table / ref.MPH:.3f} mph, speed at crossing "
              f"{v[i] / ref.MPH:.4f} mph (+ {margin / ref.MPH:.4f} allowed)")
        assert table - 1e-9 <= v[i] <= table + margin + 1e-9
        assert v[i - 1] <= table + 1e-9, "the shift request started later than necessary"
        worst = max(worst, v[i] - table)
    fh.record_deviation(f"test_upshift_speeds_follow_the_schedule[{throttle}]", worst,
                        float(a.max() * SUBSTEP), "m/s above the table speed")


@pytest.mark.parametrize("throttle", [0.5, 1.0])
def test_converter_at_stall(throttle):
    """Stall: throttle held, vehicle held by a strong brake (max_brake_torque 20000 N m, brake 1).
    After 3 s the engine sits at the stall point.  Expected from the tables (reference sheet):
    the torque ratio T_turbine / T_impeller = TR(SR) and the capacity factor
    N_engine / sqrt(T_impeller) = K(SR) at the reported speed ratio SR, and the engine speed at
    the root of Te(throttle, N) = (N / K(SR))^2 (rounding-level tolerances).  Stall means SR < 0.002
    (the brake lets the car creep at a fraction of v_thr), so TR and K are within the table slope
    times 0.002 of the stall values TR(0) = 2.232 and K(0) = 137.465 rpm/sqrt(lbf.ft)."""
    values = {"test_throttle": throttle, "max_brake_torque": 20000.0}
    with fh.Slave(fh.fmu_of("Powertrain"), values) as s:
        s.set({"brake": 1.0})
        for _ in range(300):
            s.step(0.01)
        ne, ti, tt, sr = s.get(["engine_speed", "impeller_torque", "turbine_torque", "speed_ratio"])
    rpm, ti_us = ne / ref.RPM, ti / ref.LBF_FT
    capacity = rpm / np.sqrt(ti_us)
    stall_rpm = ref.stall_engine_rpm(100 * throttle, sr)
    stall = 0.002
    tr_slope = abs(ref.TORQUE_RATIO[1] - ref.TORQUE_RATIO[0]) / ref.SPEED_RATIO[1]
    k_slope = abs(ref.CAPACITY_FACTOR[1] - ref.CAPACITY_FACTOR[0]) / ref.SPEED_RATIO[1]
    deviations = {
        "speed_ratio": (sr, stall, ""),
        "torque_ratio": (abs(tt / ti - ref.torque_ratio(sr)), 1e-12, ""),
        "capacity_factor": (abs(capacity - ref.capacity_factor(sr)), 1e-9, "rpm/sqrt(lbf.ft)"),
        "stall_engine_speed": (abs(rpm - stall_rpm), 1e-6, "rpm"),
        "torque_ratio_vs_TR(0)": (abs(tt / ti - 2.232), tr_slope * stall, ""),
        "capacity_vs_K(0)": (abs(capacity - 137.465), k_slope * stall, "rpm/sqrt(lbf.ft)"),
    }
    print(f"SR {sr:.3e}, engine {rpm:.3f} rpm (root {stall_rpm:.3f}), TR {tt / ti:.5f}, K {capacity:.4f}")
    assert sr >= 0.0
    failures = fh.report(f"test_converter_at_stall[{throttle}]", deviations, "quantity")
    assert not failures, "\n".join(failures)


def test_engine_speed_stays_within_its_limits():
    """Engine speed (rpm) never leaves the clamp [600, 6000] at constant throttles up to full
    throttle for 60 s; in the default 60 % step it stays within the engine map's speed range
    (800 .. 4800 rpm, start 1000 rpm); and with max_engine_speed lowered to 3000 rpm at full
    throttle the engine speed is held at 3000 rpm (the saturating integrator) and never above."""
    for throttle in (0.0, 0.3, 0.6, 1.0):
        rpm = powertrain(60.0, {"test_throttle": throttle}, 0.01)["engine_speed"] / ref.RPM
        print(f"throttle {throttle}: engine speed {rpm.min():.1f} .. {rpm.max():.1f} rpm")
        assert rpm.min() >= 600 - 1e-9 and rpm.max() <= 6000 + 1e-9
        if throttle == 0.6:
            assert rpm.min() >= 800 and rpm.max() <= 4800
    clamped = powertrain(30.0, {"test_throttle": 1.0, "max_engine_speed": 3000 * ref.RPM}, 0.01)
    rpm = clamped["engine_speed"] / ref.RPM
    worst = rpm.max() - 3000
    fh.record_deviation("test_engine_speed_stays_within_its_limits", max(worst, 0.0), 1e-6,
                        "rpm above max_engine_speed 3000 rpm")
    assert worst <= 1e-6 and np.sum(rpm > 3000 - 1e-6) > 100, "limit not reached or exceeded"


@pytest.mark.parametrize("threshold_mph, start_kmh", [(50.0, 70.0), (30.0, 40.0)])
def test_no_hunting_at_constant_speed(threshold_mph, start_kmh):
    """The ACC (no leader) holds the speed at an upshift speed of the light-throttle schedule
    (3->4 at 50 mph, 2->3 at 30 mph for throttle <= 25 %, table) while the set speed dithers by
    +-0.2 km/h around it (period 12.6 s), so the speed crosses the threshold again and again.  The
    gearbox must shift up at most once and never back: the downshift speeds into the lower gear lie
    7-15 mph lower (hysteresis, table).  Counted from 20 s on (speed settled near the threshold);
    a gearbox without hysteresis would shift at every crossing."""
    threshold = threshold_mph * ref.MPH
    dither = 0.2 / 3.6
    values = {"leader_scenario": 1, "leader_present": False, "set_speed": threshold,
              "initial_speed": start_kmh / 3.6}
    assert ref.downshift_mph(4 if threshold_mph == 50 else 3, 25) < threshold_mph - 5
    times, speeds, gears, throttles = [], [], [], []
    with fh.Slave(fh.fmu_of("AccVehicle"), values) as s:
        vr = s.vars["gear"].valueReference
        for k in range(6000):
            t = 0.02 * k
            s.set({"set_speed": threshold + dither * np.sin(0.5 * t)})
            v, throttle = s.get(["vehicle_speed", "throttle"])
            times.append(t), speeds.append(v), throttles.append(throttle)
            gears.append(s.fmu.getInteger([vr])[0])
            s.step(0.02)
    t, v, g = np.array(times), np.array(speeds), np.array(gears)
    steady = t >= 20.0
    crossings = int(np.sum(np.diff(np.sign(v[steady] - threshold)) != 0))
    changes = int(np.sum(np.diff(g[steady]) != 0))
    print(f"{threshold_mph} mph: speed {v[steady].min() / ref.MPH:.3f} .. {v[steady].max() / ref.MPH:.3f} mph, "
          f"{crossings} threshold crossings, {changes} gear changes, throttle up to {max(throttles):.3f}")
    assert crossings >= 4, "the speed does not dither around the threshold"
    assert max(np.array(throttles)[steady]) < 0.25, "throttle left the flat part of the schedule"
    fh.record_deviation(f"test_no_hunting_at_constant_speed[{threshold_mph} mph] gear changes",
                        changes, 1, f"{crossings} crossings of the upshift speed")
    assert changes <= 1 and np.all(np.diff(g[steady]) >= 0)


# --------------------------------------------------------------------------------------------
# AccController alone
# --------------------------------------------------------------------------------------------

def test_controller_alone_is_the_documented_sampled_pid():
    """AccController with constant inputs (default experiment: 68 km/h, set 70 km/h, no leader,
    and a gap-control case behind a leader): the published commands equal the documented sampled
    PID (reference/powertrain_acc.py SampledPid, spacing policy written here) with logical
    execution time: sample k at k T (T = 1/50 s, k >= 1), published at (k + 1) T, 0 before 2 T.
    Exact up to rounding (1e-12)."""
    cases = [{}, {"leader_present": True, "gap": 30.0, "vehicle_speed": 60 / 3.6,
                  "leader_speed": 50 / 3.6}]
    worst = 0.0
    for inputs in cases:
        md = fh.variable_by_name(fh.model_description(fh.fmu_of("AccController")))
        p = {n: float(md[n].start) for n in ("speed_gain", "integral_gain", "derivative_gain",
                                             "max_throttle", "max_brake", "controller_rate",
                                             "standstill_distance", "gap_gain", "set_speed",
                                             "time_gap", "vehicle_speed", "gap", "leader_speed")}
        p.update({k: v for k, v in inputs.items() if k != "leader_present"})
        present = inputs.get("leader_present", False)
        period = 1 / p["controller_rate"]
        pid = ref.SampledPid(p["speed_gain"], p["integral_gain"], p["derivative_gain"],
                             p["max_throttle"], p["max_brake"], period)
        v = p["vehicle_speed"]
        gap_speed = max(p["leader_speed"] + p["gap_gain"] * (
            p["gap"] - ref.desired_gap(p["standstill_distance"], p["time_gap"], v)), 0.0)
        reference = gap_speed if present and gap_speed < p["set_speed"] else p["set_speed"]
        n = 500
        commands = [0.0, 0.0] + [pid(reference, v) for _ in range(n - 1)]  # published at k T
        with fh.Slave(fh.fmu_of("AccController"), inputs) as s:
            _, rows = s.run(n, period, ["throttle", "brake", "mode"])
        u = rows[:, 0] - rows[:, 1]
        dev = np.abs(u - np.array(commands[:n + 1])).max()
        worst = max(worst, dev)
        assert np.all(rows[:, 0] * rows[:, 1] == 0)
        assert set(rows[2:, 2]) == {2.0 if reference != p["set_speed"] else 1.0}
    fh.record_deviation("test_controller_alone_is_the_documented_sampled_pid", worst, 1e-12, "")
    assert worst <= 1e-12


# --------------------------------------------------------------------------------------------
# AccVehicle
# --------------------------------------------------------------------------------------------

@pytest.mark.parametrize("set_kmh", [90.0, 50.0])
def test_acc_without_leader_reaches_the_set_speed(set_kmh):
    """No leader (leader_scenario external, leader_present false), from 70 km/h: the speed
    converges to the set speed (integral action: zero steady-state error, section 9).  Final
    speed within 0.01 km/h after 90 s; controller in speed control throughout."""
    values = {"leader_scenario": 1, "leader_present": False, "set_speed": set_kmh / 3.6}
    result = acc_vehicle(90.0, values)
    v = result["vehicle_speed"] * 3.6
    dev = abs(v[-1] - set_kmh)
    fh.record_deviation(f"test_acc_without_leader_reaches_the_set_speed[{set_kmh}]", dev, 0.01, "km/h")
    assert dev <= 0.01
    assert np.all(result["mode"] == 1)


def test_gap_converges_to_the_spacing_policy():
    """Behind a leader at constant 60 km/h (it never leaves: cut_out_time beyond the end), set
    speed 100 km/h, time gap 2 s, standstill distance 5 m, ego from 80 km/h 80 m behind: the gap
    converges to l0 + h v_L = 5 + 2 * 16.667 = 38.33 m and the ego speed to the leader speed
    (closed form, section 9).  Tolerances after 150 s: 1 cm, 0.001 km/h (the spacing error decays
    with the time constant (1 + h lambda)/lambda = 4.5 s)."""
    v_lead = 60 / 3.6
    values = {"leader_scenario_speed": v_lead, "cut_out_time": 1e6, "set_speed": 100 / 3.6,
              "time_gap": 2.0, "initial_gap": 80.0, "initial_speed": 80 / 3.6}
    result = acc_vehicle(150.0, values)
    expected_gap = ref.desired_gap(5.0, 2.0, v_lead)
    dev_gap = abs(result["gap"][-1] - expected_gap)
    dev_v = abs(result["vehicle_speed"][-1] - v_lead) * 3.6
    fh.record_deviation("test_gap_converges_to_the_spacing_policy gap", dev_gap, 0.01, "m")
    fh.record_deviation("test_gap_converges_to_the_spacing_policy speed", dev_v, 0.001, "km/h")
    assert dev_gap <= 0.01 and dev_v <= 0.001
    assert result["mode"][-1] == 2


def test_default_scenario_is_safe_and_commands_are_exclusive():
    """Default experiment (Fig 10.28-like: leader at 50 km/h 100 m ahead, cut-out at 40 s):
    while the leader is present the time gap (gap - standstill distance) / ego speed never drops
    below 0.8 s (ISO 15622's smallest permitted ACC time gap; stated safety minimum) and the gap
    never below the standstill distance; throttle and brake stay in 0..1 and are never both > 0;
    the ego follows in gap control before the cut-out and is back at 70 km/h (0.1 km/h) in speed
    control 20 s after it."""
    result = fh.simulate_default(fh.fmu_of("AccVehicle"))
    t, gap, v = result["time"], result["gap"], result["vehicle_speed"]
    throttle, brake, mode = result["throttle"], result["brake"], result["mode"]
    present = t < 40.0
    time_gap = (gap[present] - 5.0) / v[present]
    print(f"min gap {gap[present].min():.2f} m, min time gap {time_gap.min():.3f} s")
    fh.record_deviation("test_default_scenario_is_safe time gap below 0.8 s",
                        max(0.0, 0.8 - float(time_gap.min())), 0.0,
                        f"min time gap {time_gap.min():.3f} s, min gap {gap[present].min():.2f} m")
    assert time_gap.min() >= 0.8 and gap[present].min() > 5.0
    assert throttle.min() >= 0 and throttle.max() <= 1 and brake.min() >= 0 and brake.max() <= 1
    assert not np.any((throttle > 0) & (brake > 0))
    assert brake.max() > 0.05 and throttle.max() > 0.5, "the scenario exercises both commands"
    assert np.all(mode[(t > 20) & (t < 40)] == 2) and np.all(mode[t > 40.1] == 1)
    assert abs(v[-1] * 3.6 - 70.0) < 0.1


@pytest.mark.parametrize("step", [0.02, 0.005])
def test_cosimulation_reproduces_acc_vehicle(step):
    """scripts/examples/acc_cosim.py (AccController + Powertrain FMUs + a Python leader in a
    master on FMU2Slave) vs the AccVehicle FMU over its default scenario, 60 s.

    Tolerance: both run the same code; the controller publishes each sample's commands one period
    (20 ms) later, so with a communication step dividing the period the master delivers every
    command at the instant AccVehicle applies it.  With step = the controller period (20 ms) both
    integrate on identical substeps (1 ms, split at the same shift-delay breakpoints); only the
    order of floating-point operations differs: 1e-6 m, m/s, rpm (measured ~1e-9).  With step = 5 ms
    the Powertrain FMU splits its steps at the shift-delay breakpoints differently from AccVehicle,
    so the two may differ by RK4's local error (1e-9 .. 3e-7 measured for steps of 1 .. 5 ms): 1e-5.  Gear and mode
    must agree exactly.  Any one-step timing error shows as ~1e-2 or more."""
    cosim = acc_cosim.cosimulate(fh.DIST, 60.0, step)
    loop = acc_cosim.composite(fh.DIST, 60.0, step)
    diff = acc_cosim.differences(cosim, loop)
    assert diff.pop("gear") == 0 and diff.pop("mode") == 0
    tol = 1e-6 if step == 0.02 else 1e-5
    failures = fh.report(f"test_cosimulation_reproduces_acc_vehicle[{step}]",
                         {name: (d, tol, "SI units") for name, d in diff.items()})
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("model, save_at, values", [
    ("Powertrain", 1.80, {}),  # inside the 0.08 s wait of the 1->2 upshift (request at ~1.76 s)
    ("AccVehicle", 40.01, {}),  # just after the cut-out: controller state and kickdown pending
])
def test_fmu_state_captures_gear_shift_and_controller_state(model, save_at, values):
    """The discrete state (gear, pending shift request and its start time; the controller's
    samples, pending commands and PID memory) lives in table variables, so fmi2GetFMUstate /
    fmi2SetFMUstate and the serialized bytes restore it: continuing from a restored state (in the
    same and in a fresh instance) gives bit-identical outputs to the uninterrupted run, through
    the shift that was pending when the state was saved."""
    md = fh.model_description(fh.fmu_of(model))
    outputs = fh.output_names(md)
    step, n_before, n_after = 0.01, int(round(save_at / 0.01)), 300
    with fh.Slave(fh.fmu_of(model), values, instance_name="original") as a:
        a.run(n_before, step, outputs)
        state = a.fmu.getFMUstate()
        serialized = a.fmu.serializeFMUstate(state)
        clock = (a.time, a.t0, a._h, a._n)  # the same communication points after restoring
        _, straight = a.run(n_after, step, outputs)
        a.fmu.setFMUstate(state)
        a.time, a.t0, a._h, a._n = clock
        _, again = a.run(n_after, step, outputs)
        a.fmu.freeFMUstate(state)
    with fh.Slave(fh.fmu_of(model), values, instance_name="fresh") as b:
        restored = b.fmu.deSerializeFMUstate(serialized)
        b.fmu.setFMUstate(restored)
        b.fmu.freeFMUstate(restored)
        b.time, b.t0, b._h, b._n = clock
        _, fresh = b.run(n_after, step, outputs)
    gear = outputs.index("gear")
    assert len(set(straight[:, gear])) > 1, "no shift after the saved state"
    assert np.array_equal(straight, again) and np.array_equal(straight, fresh)
