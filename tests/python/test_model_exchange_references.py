"""Model Exchange against the independent scipy references, and ME against Co-Simulation for the
models with discrete logic (issue 11).

1. ME vs references: fmpy's own ME driver (SUNDIALS CVode, BDF, rtol 1e-10, atol 1e-10 times the
   nominals, which are 1) integrates the FMU's right-hand side; the references are the hand
   transcriptions of the specification in tests/python/reference (solve_ivp DOP853, rtol 1e-10 ..
   1e-11, split at every kink), the same ones the Co-Simulation tests use, with the same cases.
   Tolerances, relative to each output's scale (peak excursion or peak magnitude of the reference):
   * ride (quarter cars, bounce-pitch, pitch/roll plane, full car): CS with RK4 is held to 1e-5
     (test_quarter_car.py, test_ride.py). CVode's local error is 1e-10 of the state (whose scale is
     the 50 mm bump, so ~2e-9 relative); its global error over the bump transient of the wheel-hop
     modes (|lambda| ~ 90 /s, ~100 periods of BDF steps) grows to ~1e-7 of the peak in the
     accelerations, which amplify the fast mode. ME_RIDE_TOL = 1e-6: ten times tighter than RK4,
     still ten times above that growth.
   * handling (single track, yaw-roll, kinematic bicycle): CS with RK4 is held to 1e-7
     (test_handling.py). The modes are slow (|lambda| <= 20 /s) and the states of order one, so
     CVode's global error stays ~1e-8 of the scale. ME_HANDLING_TOL = 5e-8.
   An output whose reference is identically zero (bounce on the chassis twist) is held to 1e-12
   absolute, round-off of the FMU's arithmetic, as in test_ride.py.
   At a time event fmpy records the values before and after it; each is compared with the nearer
   one-sided limit of the reference.

2. ME vs CS for the event models: the ME run (CVode at 1e-10, fmpy's event handling) and the CS
   run with dopri5 at 1e-10 take their discrete decisions at the same instants (the sampled
   clocks, the substep ticks, the state events both locate), so they must agree to what the two
   tolerances allow; and every instant at which a clocked discrete output changes in ME must lie
   within 1e-9 s of one of those clock instants, computed here from the clock-period parameters.
   The instants of state events are checked against scipy's own event location (full brake).
"""

import numpy as np
import pytest
from fmpy import simulate_fmu

import fmu_helpers as fh
from reference import handling as href
from reference import longitudinal as lref
from reference import quarter_car as qref
from reference import ride as rref

ME_RIDE_TOL = 1e-6
ME_HANDLING_TOL = 5e-8
ZERO_REFERENCE_TOL = 1e-12


def simulate_me(name, values=None):
    """The default experiment of ``name`` in Model Exchange with CVode at rtol 1e-10."""
    return fh.simulate(fh.fmu_of(name), fmi_type="ModelExchange", solver="CVode",
                       relative_tolerance=1e-10, start_values=values or {})


def at_times(reference, times):
    """``reference(times)`` -> (left, right) evaluated on the distinct times (scipy needs them
    strictly increasing; fmpy repeats the time of an event) and spread back to every row."""
    distinct, back = np.unique(np.asarray(times, dtype=float), return_inverse=True)
    left, right = reference(distinct)
    spread = lambda side: {k: np.asarray(v, dtype=float)[back] for k, v in side.items()}  # noqa: E731
    return spread(left), spread(right)


def bicycle_reference(times):
    p = href.BICYCLE_DEFAULTS
    base, changes = href.steer_schedule(p)
    return href.simulate_bicycle(p, times, href.Schedule({**base, "speed": p["vehicle_speed"]}, changes))


#: The yaw-roll and kinematic cases of test_handling.py (raised roll centres, side force and
#: wind; rear steer and handwheel angle), so that every term of the models acts.
YAW_ROLL_VALUES = {"front_roll_center_height": 0.05, "rear_roll_center_height": 0.12,
                   "speed_source": 2, "longitudinal_speed": 24.0, "side_force": 600.0,
                   "side_force_distance": -0.3, "side_wind_speed": 6.0}
KINEMATIC_VALUES = {"vehicle_speed": 8.0, "rear_steer_angle": -0.03, "handwheel_angle": 0.2}


def yaw_roll_reference(times):
    p = {**href.YAW_ROLL_DEFAULTS, **{k: v for k, v in YAW_ROLL_VALUES.items() if k in href.YAW_ROLL_DEFAULTS}}
    base, changes = href.steer_schedule(p)
    schedule = href.Schedule({**base, "speed": 24.0, "side_force": 600.0, "side_wind_speed": 6.0}, changes)
    return href.simulate_yaw_roll(p, times, schedule)


def kinematic_reference(times):
    p = href.KINEMATIC_DEFAULTS
    base, changes = href.steer_schedule(p, steer=0.2 / p["steering_ratio"])
    return href.simulate_kinematic(p, times, href.Schedule({**base, "speed": 8.0, "rear_steer": -0.03}, changes))


#: case: (model, start values, reference(times) -> (left, right), tolerance)
REFERENCE_CASES = {
    "QuarterCar1Dof": ("QuarterCar1Dof", {}, lambda t: qref.simulate("QuarterCar1Dof", t), ME_RIDE_TOL),
    "QuarterCar2Dof": ("QuarterCar2Dof", {}, lambda t: qref.simulate("QuarterCar2Dof", t), ME_RIDE_TOL),
    "BouncePitch2Dof": ("BouncePitch2Dof", {}, lambda t: rref.simulate_test_road("BouncePitch2Dof", t),
                        ME_RIDE_TOL),
    "PitchPlane4Dof": ("PitchPlane4Dof", {}, lambda t: rref.simulate_test_road("PitchPlane4Dof", t),
                       ME_RIDE_TOL),
    "RollPlane4Dof": ("RollPlane4Dof", {}, lambda t: rref.simulate_test_road("RollPlane4Dof", t),
                      ME_RIDE_TOL),
    "FullCar7Dof": ("FullCar7Dof", {}, lambda t: rref.simulate_test_road("FullCar7Dof", t), ME_RIDE_TOL),
    "Bicycle2Dof": ("Bicycle2Dof", {}, bicycle_reference, ME_HANDLING_TOL),
    "YawRoll3Dof": ("YawRoll3Dof", YAW_ROLL_VALUES, yaw_roll_reference, ME_HANDLING_TOL),
    "KinematicBicycle": ("KinematicBicycle", KINEMATIC_VALUES, kinematic_reference, ME_HANDLING_TOL),
}


@pytest.mark.parametrize("case", list(REFERENCE_CASES))
def test_model_exchange_matches_the_scipy_reference(request, case):
    name, values, reference, tol = REFERENCE_CASES[case]
    result = simulate_me(name, values)
    outputs = fh.output_names(fh.model_description(fh.fmu_of(name)))
    left, right = at_times(reference, result["time"])
    assert set(outputs) <= set(left), set(outputs) - set(left)
    deviations = {}
    for n in outputs:
        got = np.asarray(result[n], dtype=float)
        err = np.minimum(np.abs(got - left[n]), np.abs(got - right[n]))
        scale = max(np.max(np.abs(left[n] - left[n][0])), np.max(np.abs(left[n])))
        i = int(np.argmax(err))
        where = f"t={result['time'][i]:.4f}"
        if scale == 0.0:
            deviations[n] = (float(err[i]), ZERO_REFERENCE_TOL, where + ", reference identically 0: absolute")
        else:
            deviations[n] = (float(err[i]), tol * scale, where)
    failures = fh.report(request.node.name, deviations)
    assert not failures, "\n".join(failures)


#: CVode's rtol -> tolerances of the full brake: (speed [m/s], stopping distance [m], pressure / PBmax,
#: instants [s] of the pressure limit, the wheel lock and the stop). See the test's docstring.
FULL_BRAKE_TOLERANCES = {
    1e-10: (1e-7, 1e-6, 1e-9, {"full": 1e-9, "locked": 1e-8, "rest": 1e-8}),
    1e-12: (1e-9, 1e-8, 1e-10, {"full": 1e-9, "locked": 1e-9, "rest": 1e-9}),
}


@pytest.mark.parametrize("rtol", list(FULL_BRAKE_TOLERANCES))
def test_model_exchange_full_brake_without_abs_matches_scipy(rtol):
    """Longitudinal2Dof's full brake with ABS off (the case of test_longitudinal.py) in ME vs the
    scipy transcription (reference.longitudinal.Quarter: valve lag, pressure ramp to PBmax, wheel
    lock at omega = 0, sliding to rest, each switch an event that solve_ivp locates on its own).
    In the FMU the pressure limit, the wheel lock and the stop are state events (event indicators)
    that CVode's root finder locates; so are the kinks of the mu-slip table and the slip's
    regularisation at v_low, which the reference does not split at: it is solved at rtol 1e-12,
    where crossing them costs 4e-11 m/s (against 1e-13; at 1e-10 it cost 3e-6 m/s).
    Tolerances per CVode rtol (measured values in brackets):
    * 1e-10, the issue's setting. The speed's global error over 3.9 s is CVode's: 1e-7 m/s
      (2.8e-8), the distance 1e-6 m (1.0e-7), the pressure 1e-9 of PBmax (2.7e-10). An instant that
      comes after integrating moves with that error: the wheel lock (after 0.3 s of wheel dynamics)
      1e-8 s (1.2e-9), the stop by the speed error over a deceleration of ~8 m/s^2, 1e-8 s
      (3.2e-9); the pressure limit depends on the hydraulics alone (q, p in closed form): 1e-9 s.
    * 1e-12, where the integration error no longer hides the location: every instant within
      1e-9 s (1.6e-13, 1.0e-11, 3.5e-11 s); speed 1e-9 m/s (2.4e-10), distance 1e-8 m (8.2e-10),
      pressure 1e-10 of PBmax (6.5e-12)."""
    speed_tol, distance_tol, pressure_tol, instant_tols = FULL_BRAKE_TOLERANCES[rtol]
    p = {**lref.QUARTER, "brake_pressure_rate": 2e8}
    result = fh.simulate(fh.fmu_of("Longitudinal2Dof"), start_values={**p, "abs_enabled": False},
                         stop_time=5.0, output_interval=1e-3, fmi_type="ModelExchange", solver="CVode",
                         relative_tolerance=rtol)
    times, rows = np.unique(np.asarray(result["time"], dtype=float)[::-1], return_index=True)
    rows = len(result) - 1 - rows  # the row after an event where fmpy recorded two
    col = lambda n: np.asarray(result[n], dtype=float)[rows]  # noqa: E731
    quarter = lref.Quarter(p, pressure=p["test_brake_pressure"])
    v0, radius = p["initial_speed"], p["wheel_radius"]
    _, expected, log = quarter.simulate([v0, v0 / radius, 0.0, 0.0, 0.0], 5.0, times, tolerance=1e-12)
    first = lambda condition: float(np.asarray(result["time"], dtype=float)[np.argmax(condition)])  # noqa: E731
    in_me = {
        "locked": first(np.asarray(result["wheel_speed"]) == 0.0),
        "full": first(np.asarray(result["applied_brake_pressure"]) == p["test_brake_pressure"]),
        "rest": first(np.asarray(result["vehicle_stopped"]).astype(bool)),
    }
    # The log's entries: the pressure reaches PBmax (logged with the phase it leaves unchanged,
    # "rolling"), the wheel locks ("locked"), the vehicle stops ("rest").
    assert [phase for _, phase in log] == ["rolling", "locked", "rest"], log
    in_scipy = {"full": log[0][0], "locked": log[1][0], "rest": log[2][0]}
    deviations = {
        "vehicle_speed": (float(np.max(np.abs(col("vehicle_speed") - expected[0]))), speed_tol, "m/s"),
        "stopping_distance": (abs(col("stopping_distance")[-1] - expected[2][-1]), distance_tol,
                              "m, at the end"),
        "applied_brake_pressure / PBmax": (
            float(np.max(np.abs(col("applied_brake_pressure") - expected[4]))) / p["test_brake_pressure"],
            pressure_tol, "relative"),
    }
    for event, tol in instant_tols.items():
        t = in_scipy[event]
        deviations[f"instant of {event!r}"] = (abs(in_me[event] - t), tol, f"s (scipy {t!r} s)")
    failures = fh.report(f"test_model_exchange_full_brake_without_abs_matches_scipy[{rtol}]", deviations)
    assert not failures, "\n".join(failures)


# --------------------------------------------------------------------------------------------
# ME vs CS for the models with discrete logic
# --------------------------------------------------------------------------------------------

DOPRI5 = {"solver": 2, "solver_tolerance": 1e-10}

#: model: (stop time [s] (None: the default experiment's), CS start values (the solver), tolerance
#: of the output agreement relative to each output's range). The reasons are in the test docstring.
EVENT_MODELS = {
    "Longitudinal2Dof": (None, DOPRI5, 1e-4),
    "Powertrain": (None, DOPRI5, 1e-5),
    "AccController": (None, DOPRI5, 1e-12),
    "AccVehicle": (45.0, DOPRI5, 1e-4),
    "Vehicle7Dof": (None, DOPRI5, 1e-6),
}

#: Discrete outputs that change at state events (an event indicator's sign change), not on a clock.
#: A gear changes shift_delay after the state event at which the schedule asked for it.
STATE_EVENT_OUTPUTS = {"Longitudinal2Dof": {"vehicle_stopped"}, "Vehicle7Dof": {"vehicle_stopped"},
                       "Powertrain": {"gear"}, "AccVehicle": {"gear"}}

#: Parameters that are periods (or rates) of a clock on which a model takes discrete decisions.
CLOCK_PERIODS = {"solver_max_step": lambda v: v, "abs_sample_time": lambda v: v,
                 "controller_rate": lambda v: 1.0 / v}


def clock_periods(md):
    """Periods [s] of the model's clocks, from the start values of its clock parameters."""
    v = fh.variable_by_name(md)
    return {n: f(float(v[n].start)) for n, f in CLOCK_PERIODS.items() if n in v}


def discrete_outputs(md):
    return [v.name for v in md.modelVariables if v.causality == "output" and v.variability == "discrete"]


def changes(result, name):
    """Indices i of the rows where output ``name`` differs from row i - 1."""
    values = np.asarray(result[name], dtype=float)
    return np.nonzero(np.diff(values) != 0)[0] + 1


@pytest.mark.parametrize("name", list(EVENT_MODELS))
def test_model_exchange_agrees_with_cosimulation_across_events(request, name):
    """ME (CVode rtol 1e-10, fmpy's event handling) vs CS (dopri5 at solver_tolerance 1e-10; RK4 for
    Longitudinal2Dof, see below) over the default experiment: every output at the common output
    points (the row after an event, as CS reports the right limit), every discrete output's
    sequence of values, and its change instants.

    * Every change of a discrete output in ME happens in event mode (between the two rows fmpy
      records at one event time, never between two integration points), and at an instant within
      1e-9 s of a tick of one of the model's clocks (solver_max_step, abs_sample_time,
      1/controller_rate, from the parameters); CS shows the same change within one output step.
    * Output tolerances: AccController has no continuous state, so both interfaces compute the
      same samples: 1e-12. Powertrain: both integrators at 1e-10 on smooth dynamics between the
      events; 1e-5 of the range covers CVode's interpolation to the output points and the shift
      transients (measured 2.5e-6). AccVehicle: the tire slip (r omega - v) / max(|v|, v_low)
      amplifies state differences by 1/v_low in the last hundredths of a second before
      standstill, where the dynamics are stiff (measured 1.5e-5 of the range, elsewhere below
      1e-6): 1e-4. Vehicle7Dof: 1e-6 (measured 1.1e-7; 5e-5 when its wheel lock and standstill
      were taken on the substep clock).
    * Longitudinal2Dof and Vehicle7Dof: the pressure limits, wheel lock and release and the
      standstill are state events, located by CVode's root finder in ME and by bisection inside
      the dopri5 step in CS; their vehicle_stopped changes at a state event, not on a clock. Their
      other discrete decisions (the ABS valve) are on a clock. Longitudinal2Dof: 1e-4 (measured
      2.9e-6, the tire force just before standstill, where the slip amplifies the difference).
      Before the limits were events, dopri5 could not pass the pressure rate's jump at all and
      the RK4 run differed by 7.5e-3."""
    stop, cs_values, tol = EVENT_MODELS[name]
    fmu = fh.fmu_of(name)
    md = fh.model_description(fmu)
    options = {} if stop is None else {"stop_time": stop}
    me = fh.simulate(fmu, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10, **options)
    cs = fh.simulate(fmu, start_values=cs_values, **options)
    step = fh.default_experiment(md)[2]

    periods = clock_periods(md)
    late = me[::-1]  # at duplicate (event) times, np.intersect1d then picks the row after the event
    common, i_me, i_cs = np.intersect1d(np.round(late["time"], 9), np.round(cs["time"], 9),
                                        return_indices=True)
    assert len(common) >= len(cs) - 1
    deviations = {}
    for n in cs.dtype.names[1:]:
        a, b = late[n][i_me].astype(float), cs[n][i_cs].astype(float)
        i = int(np.argmax(np.abs(a - b)))
        deviations[n] = (float(np.abs(a - b)[i]), tol * max(np.ptp(b), 1e-12), f"t={common[i]:.4f}")

    wrong = []
    for n in discrete_outputs(md):
        rows = changes(me, n)
        at = me["time"][rows]
        for i, t in zip(rows, at):
            if me["time"][i - 1] != t:
                wrong.append(f"{n} changed between {me['time'][i - 1]} and {t} s, not at an event")
            off = min(abs(t - round(t / p) * p) for p in periods.values())
            if off > 1e-9 and n not in STATE_EVENT_OUTPUTS.get(name, ()):
                wrong.append(f"{n} changed at {t!r} s, {off:.1e} s off every clock {periods}")
        me_values = list(np.asarray(me[n], dtype=float)[np.r_[0, rows]])
        cs_rows = changes(cs, n)
        cs_values = list(np.asarray(cs[n], dtype=float)[np.r_[0, cs_rows]])
        if me_values != cs_values:
            wrong.append(f"{n}: values {me_values} in ME, {cs_values} in CS")
        else:
            lag = cs["time"][cs_rows] - at
            if not np.all((lag >= -1e-9) & (lag <= step + 1e-9)):
                wrong.append(f"{n}: CS shows the changes of {list(at)} at {list(cs['time'][cs_rows])}")
        print(f"  {n}: changes at {list(np.round(at, 9))}")
    failures = fh.report(request.node.name, deviations)
    assert not failures and not wrong, "\n".join(failures + wrong)
