"""Physics tests of the ride FMUs BouncePitch2Dof, PitchPlane4Dof, RollPlane4Dof, FullCar7Dof and
of the RoadProfile FMU, against independent references only.

Sources of expected values:
* ``reference/ride.py``: each model's equations transcribed by hand in force form from the
  specification (reference sheet §3.3-3.6), NOT from the Rust sources; the M, C, K matrices are read
  off that force form, and trajectories are solved with scipy solve_ivp (DOP853, rtol 1e-10,
  atol 1e-12, split at every road kink);
* numpy's eigenvalues of those matrices; Wong's closed-form frequencies of the undamped
  bounce-pitch model; the lever rule for static wheel loads;
* symmetry (a symmetric vehicle on a symmetric road does not roll, on an antisymmetric one it does
  not bounce) and exact reductions (FullCar7Dof with equal left and right road is PitchPlane4Dof;
  PitchPlane4Dof with I_y = m l_f l_r is two QuarterCar2Dof, the FMU tested on its own against
  scipy in test_quarter_car.py);
* for RoadProfile: the ISO 8608 PSD formula and class values, closed-form road shapes.

Tolerance of trajectory comparisons (REL_TOL = 1e-5 of each signal's peak excursion): the FMUs
integrate with fixed-step RK4, substep 1 ms, split at the test road's kinks.  RK4's relative error
per step on a mode with eigenvalue lambda is about |lambda h|^5 / 120; the fastest modes here are
the wheel hops (|lambda| = 2 pi * 12 Hz = 76/s, damping ratio ~0.37, decaying within ~40 steps),
so the accumulated error is ~40 * 2e-8 = 1e-6 of the peak: a margin of ~10, and still ~100 times
below the O(h) error of mishandling a road kink (~1e-3 of the peak).
"""

import math

import numpy as np
import pytest

import fmu_helpers as fh
from reference import ride as ref

RIDE = ["BouncePitch2Dof", "PitchPlane4Dof", "RollPlane4Dof", "FullCar7Dof"]
REL_TOL = 1e-5
#: Calculated parameters vs numpy eig: double-precision eigen-decompositions of a well-conditioned
#: state matrix of at most 14x14 (backward errors ~1e-15); 1e-9 allows for the FMU's iterative
#: Schur solver's stopping criterion.
CALCULATED_TOL = 1e-9
#: ERA on noise-free samples of exact order identifies the RK4 discrete eigenvalues R(lambda h);
#: log(R)/h differs from lambda by about |lambda h|^4 / 120 = 3e-7 relative for the wheel hop at
#: h = 1 ms.  Tolerance: 30 times that bound.
MODAL_TOL = 1e-5
#: Two FMUs that integrate the same linear system in linearly related coordinates (RK4 commutes
#: with a linear change of coordinates) agree to round-off, ~1e-13 of the peak.
REDUCTION_TOL = 1e-9

#: Road-height step for the free responses (W road inputs in the order of the model's corners).
STEP_HEIGHTS = [0.01, -0.007, 0.005, 0.003]



def road_inputs(name):
    return [f"road_height_{suffix}" for suffix, _, _ in ref.model(name).corners()]


def calculated_mode_names(name):
    n = ref.model(name).n
    return [(f"natural_frequency_{i}", f"damping_ratio_{i}") for i in range(1, n + 1)]


def as_result(times, names, rows):
    return {"time": np.asarray(times), **{n: rows[:, i] for i, n in enumerate(names)}}


#: Absolute tolerance [SI units] of an output whose reference is identically zero (bounce on the
#: chassis twist): there only round-off of the FMU's arithmetic (~1e-15) is allowed.
ZERO_REFERENCE_TOL = 1e-12


def check_trajectory(request, result, left, right, names=None, rel_tol=REL_TOL, label=None):
    """Every output vs the reference (``fmu_helpers.compare``), the worst logged to deviations.txt."""
    names = names or list(left)
    deviations = fh.compare(result, names, left, right, rel_tol=rel_tol)
    for n, (dev, tol, where) in deviations.items():
        if tol == 0.0:
            deviations[n] = (dev, ZERO_REFERENCE_TOL, where + ", reference identically 0: absolute")
    failures = fh.report(label or request.node.name, deviations)
    assert not failures, "\n".join(failures)


@pytest.fixture(params=RIDE)
def ride_model(request):
    return request.param


# --------------------------------------------------------------------------------------------
# interface
# --------------------------------------------------------------------------------------------

def test_parameter_defaults(ride_model):
    """Start values in modelDescription.xml equal the specification's defaults: CommonRoad vehicle 2
    as typed into reference/ride.py from the reference sheet §5 (ride rates and the roll-plane
    lumping derived there), the test road of the specification."""
    v = fh.variable_by_name(fh.model_description(fh.fmu_of(ride_model)))
    expected = ref.DEFAULTS[ride_model]
    got = {n: float(v[n].start) if n in v else None for n in expected}
    print(got)
    assert got == pytest.approx(expected, rel=1e-12)


def test_outputs_and_dependencies_as_specified(ride_model):
    """The FMU has exactly the outputs of the specification's output set, and its declared direct
    feedthrough is the structural one: with wheel masses only the wheel's own road reaches its
    tire deflection (height), tire loads and wheel acceleration (height and rate); without wheel
    masses (BouncePitch2Dof) the body accelerations see every road height and rate; the models with
    roll have a roll_moment input, which reaches the roll acceleration and the body accelerations
    above the corners (all off the centre line) directly."""
    md = fh.model_description(fh.fmu_of(ride_model))
    mdl = ref.model(ride_model)
    zeros = np.zeros(mdl.n), np.zeros(len(mdl.corners()))
    expected_outputs = set(mdl.outputs(zeros[0], zeros[0], zeros[1], zeros[1]))
    assert set(fh.output_names(md)) == expected_outputs
    # The inputs among the knowns (the direct feedthrough); the states an output also lists for Model
    # Exchange (FMI 2.0 section 2.2.8) are checked in test_model_exchange.py.
    input_names = {v.name for v in fh.variables(md, "input")}
    declared = {u.variable.name: {d.name for d in (u.dependencies or [])} & input_names for u in md.outputs}
    every = {f"road_height{kind}_{s}" for s, _, _ in mdl.corners() for kind in ("", "_rate")}
    rolls = ride_model in ("RollPlane4Dof", "FullCar7Dof")
    assert rolls == ("roll_moment" in {v.name for v in fh.variables(md, "input")})
    for name, deps in declared.items():
        suffix = name.rsplit("_", 1)[-1]
        own = {f"road_height_{suffix}", f"road_height_rate_{suffix}"}
        if name.startswith(("tire_load", "dynamic_tire_load")):
            expected = own
        elif name.startswith(("tire_deflection", "road_height_total")):
            expected = {f"road_height_{suffix}"}
        elif name.startswith("wheel_acceleration"):
            expected = own
        elif name.startswith("suspension_travel") and not mdl.has_wheels:
            expected = {f"road_height_{suffix}"}
        elif name.endswith("acceleration") or name.startswith("body_acceleration"):
            expected = set() if mdl.has_wheels else every
        else:
            expected = set()
        if rolls and (name == "roll_acceleration" or name.startswith("body_acceleration_")):
            expected = expected | {"roll_moment"}
        assert deps == expected, f"{name}: declared {sorted(deps)}, expected {sorted(expected)}"


# --------------------------------------------------------------------------------------------
# modal properties
# --------------------------------------------------------------------------------------------

MODE_VARIANTS = {
    "BouncePitch2Dof": {"front_suspension_damping": 900.0, "pitch_inertia": 1200.0},
    "PitchPlane4Dof": {"rear_tire_damping": 300.0, "cg_to_front_axle": 1.3},
    "RollPlane4Dof": {"anti_roll_bar_stiffness": 20000.0, "tire_damping": 200.0},
    "FullCar7Dof": {"front_anti_roll_bar_stiffness": 15000.0, "rear_tire_damping": 250.0,
                    "roll_inertia": 300.0},
}


@pytest.mark.parametrize("variant", ["default", "changed"])
def test_calculated_modes(request, ride_model, variant):
    """Calculated natural frequencies and damping ratios (all modes, rising frequency) vs numpy eig
    of the reference's M, C, K; with the default parameters and with a changed set
    (MODE_VARIANTS) given as start values.  Relative deviation, tolerance CALCULATED_TOL."""
    values = MODE_VARIANTS[ride_model] if variant == "changed" else {}
    names = calculated_mode_names(ride_model)
    with fh.Slave(fh.fmu_of(ride_model), values) as s:
        got = [tuple(s.get(pair)) for pair in names]
    expected = ref.modes(ref.model(ride_model, values))
    print("expected (Hz, 1):", expected, "\ngot:", got)
    deviations = {}
    for (f_name, z_name), (f_got, z_got), (f_exp, z_exp) in zip(names, got, expected):
        deviations[f_name] = (abs(f_got - f_exp) / f_exp, CALCULATED_TOL, "relative")
        deviations[z_name] = (abs(z_got - z_exp) / z_exp, CALCULATED_TOL, "relative")
    failures = fh.report(request.node.name, deviations, "parameter")
    assert not failures, "\n".join(failures)


def test_free_response_modes(request, ride_model):
    """Free response after a step of every road_height input (STEP_HEIGHTS as start values,
    test_road = external: the car starts in the old equilibrium and moves freely around the new
    one): the continuous eigenvalues identified by ERA (Hankel SVD, fmu_helpers.era_eigenvalues)
    from the sampled velocities (zero in every equilibrium) vs numpy eig of the reference's M, C, K.
    Also: the Hankel matrix has exactly the model order (next normalised singular value < 1e-10,
    round-off ~1e-15), i.e. the sampled response is that of a linear system of the expected order."""
    fmu = fh.fmu_of(ride_model)
    mdl = ref.model(ride_model)
    starts = {"test_road": ref.EXTERNAL, **dict(zip(road_inputs(ride_model), STEP_HEIGHTS))}
    step = 1e-3
    result = fh.simulate(fmu, start_values=starts, stop_time=600 * step, output_interval=step)
    channels = [n for n in fh.output_names(fh.model_description(fmu))
                if n.endswith(("_velocity", "_rate")) or "wheel_velocity" in n]
    order = 2 * mdl.n
    y = np.column_stack([result[n] for n in channels])
    eigenvalues, sv = fh.era_eigenvalues(y, step, order)
    identified = fh.modes(eigenvalues)
    expected = ref.modes(mdl)
    print("channels:", channels, "\nnormalised singular values:", sv[:order + 2])
    print("expected (Hz, 1):", expected, "\nidentified:", identified)
    assert len(identified) == len(expected)
    deviations = {"singular value n+1": (float(sv[order]), 1e-10, "normalised")}
    for i, ((f_id, z_id), (f_exp, z_exp)) in enumerate(zip(identified, expected), start=1):
        deviations[f"frequency {i}"] = (abs(f_id - f_exp) / f_exp, MODAL_TOL, "relative")
        deviations[f"damping ratio {i}"] = (abs(z_id - z_exp), MODAL_TOL, "absolute")
    failures = fh.report(request.node.name, deviations, "quantity")
    assert not failures, "\n".join(failures)


def test_bounce_pitch_wong_closed_form(request):
    """Undamped BouncePitch2Dof (both damper rates 0): calculated natural frequencies vs Wong's
    closed form w^2 = (A+C)/2 -+ sqrt(((A-C)/2)^2 + B^2/k_y^2) (reference sheet §3.3), for the
    default set and for one with l_f k_f = l_r k_r, where the modes decouple into pure bounce
    sqrt((k_f+k_r)/m) and pure pitch sqrt((l_f^2 k_f + l_r^2 k_r)/I_y).  Also checks that the
    reference's force form gives exactly the matrices printed in §3.3."""
    cases = {
        "default": {"front_suspension_damping": 0.0, "rear_suspension_damping": 0.0},
        "decoupled": {"front_suspension_damping": 0.0, "rear_suspension_damping": 0.0,
                      "rear_suspension_stiffness": 21181.10 * 1.156196 / 1.422717},
    }
    deviations = {}
    for case, values in cases.items():
        mdl = ref.model("BouncePitch2Dof", values)
        for a, b in zip(mdl.matrices(), mdl.wong_matrices()):
            np.testing.assert_allclose(a, b, rtol=1e-14, atol=1e-9)
        expected = ref.wong_undamped_frequencies(mdl)
        if case == "decoupled":
            p = mdl.p
            kf, kr = 2 * p["front_suspension_stiffness"], 2 * p["rear_suspension_stiffness"]
            lf, lr = p["cg_to_front_axle"], p["cg_to_rear_axle"]
            pure = sorted([math.sqrt((kf + kr) / p["sprung_mass"]) / (2 * math.pi),
                           math.sqrt((lf**2 * kf + lr**2 * kr) / p["pitch_inertia"]) / (2 * math.pi)])
            assert expected == pytest.approx(pure, rel=1e-12)
        with fh.Slave(fh.fmu_of("BouncePitch2Dof"), values) as s:
            got = s.get(["natural_frequency_1", "natural_frequency_2"])
            ratios = s.get(["damping_ratio_1", "damping_ratio_2"])
        print(case, "Wong:", expected, "FMU:", got, "damping ratios:", ratios)
        for i in range(2):
            deviations[f"{case} frequency {i + 1}"] = (abs(got[i] - expected[i]) / expected[i],
                                                       CALCULATED_TOL, "relative")
            deviations[f"{case} damping ratio {i + 1}"] = (abs(ratios[i]), CALCULATED_TOL, "absolute")
    failures = fh.report(request.node.name, deviations, "quantity")
    assert not failures, "\n".join(failures)


# --------------------------------------------------------------------------------------------
# trajectories against the scipy transcription
# --------------------------------------------------------------------------------------------

TRAJECTORY_CASES = {
    "BouncePitch2Dof-default": ("BouncePitch2Dof", {}),
    "PitchPlane4Dof-default": ("PitchPlane4Dof", {}),
    "PitchPlane4Dof-tire_damping": ("PitchPlane4Dof", {"front_tire_damping": 400.0,
                                                       "rear_tire_damping": 400.0}),
    "RollPlane4Dof-default": ("RollPlane4Dof", {}),
    "RollPlane4Dof-left_step": ("RollPlane4Dof", {"test_road": ref.STEP, "test_road_tracks": ref.LEFT_ONLY,
                                                  "tire_damping": 300.0}),
    "FullCar7Dof-default": ("FullCar7Dof", {}),
    "FullCar7Dof-twist_tire_damping": ("FullCar7Dof", {"test_road_tracks": ref.TWIST,
                                                       "front_tire_damping": 500.0,
                                                       "rear_tire_damping": 300.0}),
}


@pytest.mark.parametrize("case", list(TRAJECTORY_CASES))
def test_test_road_response(request, case):
    """Built-in test road (default experiment, or a variant with tire damping so that the road
    rate, which jumps at the kinks, acts on the wheels): every output at every sample vs the scipy
    transcription (reference/ride.py), tolerance REL_TOL * peak (module docstring).  Includes the
    rear wheels' delay wheelbase/speed, the track selection (left only, twist) and the static tire
    loads (lever rule).  On a kink sample the feedthrough outputs may show either one-sided limit."""
    name, values = TRAJECTORY_CASES[case]
    fmu = fh.fmu_of(name)
    result = fh.simulate(fmu, start_values=values)
    outputs = fh.output_names(fh.model_description(fmu))
    left, right = ref.simulate_test_road(name, result["time"], values)
    assert set(outputs) == set(left)
    check_trajectory(request, result, left, right, outputs)


def test_full_car_bump_on_one_wheel(request):
    """FullCar7Dof driven through its road_height_fl input alone (test_road = external): a 40 mm,
    1.5 m half-sine bump at 10 m/s sampled at each communication point (1 ms) and held over the
    step, as a master does.  Every output vs the scipy transcription with the same held inputs
    (solve_ivp per communication step), tolerance REL_TOL * peak."""
    fmu = fh.fmu_of("FullCar7Dof")
    outputs = fh.output_names(fh.model_description(fmu))
    h, n_steps = 1e-3, 2000
    times = np.arange(n_steps + 1) * h
    x = 10.0 * (times - 0.2)
    bump = np.where((x >= 0) & (x <= 1.5), 0.04 * np.sin(np.pi * np.clip(x, 0, 1.5) / 1.5), 0.0)
    heights = np.zeros((len(times), 4))
    heights[:, 0] = bump
    rows = []
    with fh.Slave(fmu, {"test_road": ref.EXTERNAL}) as s:
        for k in range(n_steps + 1):
            s.set({"road_height_fl": heights[k, 0]})
            rows.append(s.get(outputs))
            if k < n_steps:
                s.step(h)
    result = as_result(times, outputs, np.array(rows))
    expected = ref.simulate_held_inputs("FullCar7Dof", times, heights)
    check_trajectory(request, result, expected, expected, outputs)


# --------------------------------------------------------------------------------------------
# structure: symmetry and reductions
# --------------------------------------------------------------------------------------------

SYMMETRIC_CASES = ["RollPlane4Dof", "FullCar7Dof"]


def _pairs(name):
    """(left, right) output name pairs of corresponding corners."""
    md = fh.model_description(fh.fmu_of(name))
    pairs = []
    for n in fh.output_names(md):
        for l_suffix, r_suffix in (("_left", "_right"), ("_fl", "_fr"), ("_rl", "_rr")):
            if n.endswith(l_suffix):
                pairs.append((n, n[: -len(l_suffix)] + r_suffix))
    return pairs


@pytest.mark.parametrize("name", SYMMETRIC_CASES)
def test_symmetric_road_gives_no_roll(request, name):
    """Symmetric vehicle on a symmetric road (test_road_tracks = both, default bump or sine):
    roll angle, rate and acceleration stay 0 and every left output equals its right partner
    (closed form by symmetry).  Tolerance 1e-12 of the peak of the bounce (resp. left) signal."""
    values = {"test_road_tracks": ref.BOTH}
    result = fh.simulate(fh.fmu_of(name), start_values=values)
    scale = np.max(np.abs(result["body_displacement"]))
    assert scale > 1e-3
    deviations = {n: (float(np.max(np.abs(result[n]))), 1e-12 * np.max(np.abs(result[b])), "abs")
                  for n, b in (("roll_angle", "body_displacement"), ("roll_rate", "body_velocity"),
                               ("roll_acceleration", "body_acceleration"))}
    for a, b in _pairs(name):
        deviations[f"{a} - {b}"] = (float(np.max(np.abs(result[a] - result[b]))),
                                    1e-12 * max(np.max(np.abs(result[a])), 1e-300), "abs")
    failures = fh.report(request.node.name, deviations)
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("name", SYMMETRIC_CASES)
def test_chassis_twist_gives_no_bounce(request, name):
    """Symmetric vehicle on the chassis twist (test_road_tracks = twist: the left road and its
    negative on the right; RollPlane4Dof's default sine, FullCar7Dof's bump): bounce (and pitch)
    displacement, rate and acceleration stay 0, and every left output is minus its right partner
    (tire loads: the static load plus minus the other's dynamic part).  Closed form by symmetry;
    tolerance 1e-12 of the peak of the roll (resp. left) signal."""
    values = {"test_road_tracks": ref.TWIST}
    result = fh.simulate(fh.fmu_of(name), start_values=values)
    assert np.max(np.abs(result["roll_angle"])) > 1e-3
    zero = ["body_displacement", "body_velocity", "body_acceleration"]
    if name == "FullCar7Dof":
        zero += ["pitch_angle", "pitch_rate", "pitch_acceleration"]
    roll_of = {"displacement": "roll_angle", "velocity": "roll_rate", "acceleration": "roll_acceleration",
               "angle": "roll_angle", "rate": "roll_rate"}
    deviations = {}
    for n in zero:
        ref_name = roll_of[n.rsplit("_", 1)[-1]]
        deviations[n] = (float(np.max(np.abs(result[n]))), 1e-12 * np.max(np.abs(result[ref_name])), "abs")
    for a, b in _pairs(name):
        offset = result[a][0] + result[b][0] if a.startswith("tire_load") else 0.0
        deviations[f"{a} + {b}"] = (float(np.max(np.abs(result[a] + result[b] - offset))),
                                    1e-12 * max(np.max(np.abs(result[a] - result[a][0])), 1e-300), "abs")
    failures = fh.report(request.node.name, deviations)
    assert not failures, "\n".join(failures)


def test_full_car_reduces_to_pitch_plane(request):
    """FullCar7Dof with equal left and right road (test_road_tracks = both, default bump) and
    PitchPlane4Dof with the same parameters (per wheel, both FMUs' defaults): bounce, pitch and
    every front/rear output of the pitch-plane model equal the front-left/rear-left outputs of the
    full car (the full car's symmetric motion is the pitch-plane model).  Tolerance REDUCTION_TOL
    of each signal's peak."""
    full = fh.simulate(fh.fmu_of("FullCar7Dof"), start_values={"test_road_tracks": ref.BOTH})
    half = fh.simulate(fh.fmu_of("PitchPlane4Dof"))
    mapping = {}
    for n in fh.output_names(fh.model_description(fh.fmu_of("PitchPlane4Dof"))):
        mapping[n] = n.replace("_front", "_fl").replace("_rear", "_rl")
    left = {n: half[n] for n in mapping}
    got = {"time": full["time"], **{n: full[m] for n, m in mapping.items()}}
    check_trajectory(request, got, left, left, list(mapping), rel_tol=REDUCTION_TOL)


def test_pitch_plane_decouples_into_quarter_cars(request):
    """PitchPlane4Dof with pitch inertia m l_f l_r (dynamic index 1): the body point above each
    axle moves like a QuarterCar2Dof carrying that axle's share of the body per wheel
    (m l_r / (2 L) in front, m l_f / (2 L) at the rear) on the same per-wheel suspension, wheel and
    tire, whose test road starts wheelbase/speed later at the rear.  Compared: body displacement
    and acceleration above the axle, suspension travel, wheel motion, tire deflection, dynamic and
    total tire load (so also the static load), road height.  Tolerance REDUCTION_TOL of each
    signal's peak."""
    p = ref.model("PitchPlane4Dof").p
    m, lf, lr = p["sprung_mass"], p["cg_to_front_axle"], p["cg_to_rear_axle"]
    wheelbase = lf + lr
    # The speed puts the rear kinks on the 1 ms substep grid, so that all three FMUs integrate on
    # the same grid (otherwise their RK4 errors, ~1e-6 of the peak, would differ).
    speed = wheelbase / 0.25
    values = {"pitch_inertia": m * lf * lr, "front_tire_damping": 300.0, "rear_tire_damping": 300.0,
              "vehicle_speed": speed}
    half = fh.simulate(fh.fmu_of("PitchPlane4Dof"), start_values=values)
    half_body = {"front": half["body_displacement"] - lf * half["pitch_angle"],
                 "rear": half["body_displacement"] + lr * half["pitch_angle"]}
    deviations = {}
    for axle, share, delay in (("front", lr, 0.0), ("rear", lf, wheelbase / speed)):
        quarter_values = {
            "sprung_mass": m * share / (2 * wheelbase),
            "unsprung_mass": p[f"{axle}_unsprung_mass"],
            "suspension_stiffness": p[f"{axle}_suspension_stiffness"],
            "suspension_damping": p[f"{axle}_suspension_damping"],
            "tire_stiffness": p[f"{axle}_tire_stiffness"],
            "tire_damping": values[f"{axle}_tire_damping"],
            "test_road_start": p["test_road_start"] + delay,
            "vehicle_speed": speed,
        }
        quarter = fh.simulate(fh.fmu_of("QuarterCar2Dof"), start_values=quarter_values)
        names = ["body_acceleration", "suspension_travel", "wheel_displacement", "wheel_velocity",
                 "wheel_acceleration", "tire_deflection", "dynamic_tire_load", "tire_load",
                 "road_height_total"]
        expected = {n: quarter[n] for n in names}
        expected["body_displacement"] = quarter["body_displacement"]
        got = {"time": half["time"], "body_displacement": half_body[axle],
               **{n: half[f"{n}_{axle}"] for n in names}}
        for n, (dev, tol, where) in fh.compare(got, list(expected), expected,
                                               rel_tol=REDUCTION_TOL).items():
            deviations[f"{n}_{axle}"] = (dev, tol, where)
    failures = fh.report(request.node.name, deviations)
    assert not failures, "\n".join(failures)


def test_static_tire_loads(request, ride_model):
    """tire_load at rest (t = 0, flat road) vs the lever rule: front wheel m g l_r/(2 L) + m_u g,
    rear m g l_f/(2 L) + m_u g, roll plane (m/2 + m_u) g, bounce-pitch without the wheel weight.
    The FMU solves K q = G for the static deflection instead; both agree for a vehicle symmetric
    left/right.  Tolerance 1e-9 relative."""
    expected = ref.static_loads(ride_model)
    with fh.Slave(fh.fmu_of(ride_model), {"test_road": ref.EXTERNAL}) as s:
        got = dict(zip(expected, s.get(list(expected))))
    deviations = {n: (abs(got[n] - e) / e, 1e-9, "relative") for n, e in expected.items()}
    failures = fh.report(request.node.name, deviations)
    assert not failures, "\n".join(failures)


# --------------------------------------------------------------------------------------------
# RoadProfile
# --------------------------------------------------------------------------------------------

ROAD_OUTPUTS = [f"road_height{kind}_{w}" for kind in ("", "_rate") for w in ("fl", "fr", "rl", "rr")]
PROFILE = {"flat": 1, "step": 2, "bump": 3, "sine": 4, "iso8608": 5, "chassis_twist": 6}
ISO_PERIOD = 500.0
ISO_BAND = (0.011, 2.83)


def road_run(values, h, n_steps, speeds=None, names=ROAD_OUTPUTS + ["distance"]):
    """RoadProfile stepped by hand with communication step h; speeds[k] (optional) is the
    vehicle_speed input set before step k.  Returns (times, {name: array})."""
    rows, times = [], []
    with fh.Slave(fh.fmu_of("RoadProfile"), values) as s:
        for k in range(n_steps + 1):
            if speeds is not None:
                s.set({"vehicle_speed": speeds[min(k, len(speeds) - 1)]})
            times.append(s.time)
            rows.append(s.get(names))
            if k < n_steps:
                s.step(h)
    rows = np.array(rows)
    return np.array(times), {n: rows[:, i] for i, n in enumerate(names)}


@pytest.mark.parametrize("road_class, rho", [("A", 0.3), ("C", 0.6), ("H", 1.0)])
def test_iso8608_psd(request, road_class, rho):
    """ISO 8608 random road of random_road_length 500 m (the road's period; the default 10 km road
    is checked over its whole length in test_iso8608_whole_length_does_not_repeat), one full period
    sampled every 0.1 m (20 m/s, 5 ms steps, profile_start 0): the periodogram (reference.ride.periodogram) of each track, bin by bin over
    the band 0.011..2.83 cycles/m, vs the class PSD G_d(n) = G_d(0.1) (n/0.1)^-2 of ISO 8608
    (G_d(0.1) = 16e-6 m^3 * 4^(class - A)); bins outside the band (but DC) are empty; and a
    least-squares line through log G over the band gives waviness 2 and the class's G_d(0.1).
    Over exactly one period each harmonic falls into its own bin without leakage, so the
    comparison is exact up to round-off: tolerance 1e-6 relative (1e-6 absolute on the
    waviness).  The correlation coefficient of left and right heights (mean removed) equals
    track_correlation rho: every harmonic's phases differ by +-acos(rho), so over a period it is
    exactly rho; tolerance 1e-9."""
    values = {"profile": PROFILE["iso8608"], "road_class": "ABCDEFGH".index(road_class) + 1,
              "profile_start": 0.0, "vehicle_speed": 20.0, "seed": 11, "track_correlation": rho,
              "random_road_length": ISO_PERIOD}
    h, dx = 5e-3, 0.1
    n_samples = int(round(ISO_PERIOD / dx))
    _, out = road_run(values, h, n_samples - 1)
    assert out["distance"][-1] == pytest.approx((n_samples - 1) * dx, rel=1e-12)
    deviations = {}
    for track in ("fl", "fr"):
        n, psd = ref.periodogram(out[f"road_height_{track}"], dx)
        band = (n >= ISO_BAND[0] - 1e-9) & (n <= ISO_BAND[1] + 1e-9)
        expected = ref.iso_psd(road_class, n[band])
        rel = np.abs(psd[band] / expected - 1.0)
        i = int(np.argmax(rel))
        deviations[f"{track} PSD in band"] = (float(rel[i]), 1e-6, f"n={n[band][i]:.4f}")
        outside = psd[1:][~band[1:]]
        deviations[f"{track} PSD outside band"] = (float(np.max(outside) / np.min(expected)), 1e-6,
                                                   "relative to the smallest in-band value")
        slope, intercept = np.polyfit(np.log10(n[band] / ref.ISO_N0), np.log10(psd[band]), 1)
        deviations[f"{track} waviness"] = (abs(-slope - ref.ISO_WAVINESS), 1e-6, "absolute")
        deviations[f"{track} G_d(n0)"] = (abs(10**intercept / ref.ISO_CLASS_PSD[road_class] - 1), 1e-6,
                                          "relative")
    r = np.corrcoef(out["road_height_fl"], out["road_height_fr"])[0, 1]
    deviations["track correlation"] = (abs(r - rho), 1e-9, "absolute")
    failures = fh.report(request.node.name, deviations, "quantity")
    assert not failures, "\n".join(failures)


def test_iso8608_whole_length_does_not_repeat(request):
    """ISO 8608 random road of class C at its default random_road_length (10 km), sampled every
    0.1 m over exactly that length (20 m/s, 5 ms steps, profile_start 0; 100 000 samples).
    Independent reference: ISO 8608's PSD and, from it alone, the autocorrelation of a sum of
    harmonics with amplitudes A_k = sqrt(2 G_d(n_k) dn) at n_k = k / 10 km over the band,
    R(tau) = sum G_d(n_k) cos(2 pi n_k tau) / sum G_d(n_k) (whatever the phases).
    * PSD: the periodogram over the whole length, bin by bin over the band 0.011..2.83 cycles/m
      (so down to the lowest ISO 8608 band, 0.011 cycles/m = bin 110 of 1/10 km), vs the class PSD;
      bins outside the band (but DC; from 1/10 km up to 0.0109 and above 2.83) are empty.  Each
      harmonic has its own bin over one length: exact up to round-off, tolerance 1e-6 relative (the
      worst bin, near 2.83 cycles/m, deviates by about 5e-7: the summed distance drifts by up to
      2e-8 m over 100 000 steps, 2 pi 2.83 * 2e-8 = 4e-7 of a harmonic's phase).
    * No repetition: the circular autocorrelation of the samples (mean removed) at every lag of
      the 0.1 m grid equals R(tau), tolerance 1e-6 absolute, and beyond 500 m (up to 10 km - 500 m)
      it stays below 0.05 (R itself reaches 0.028 there): a road repeating every 500 m, like the
      one before random_road_length existed, has 1 at 500 m.
    * The left/right correlation coefficient equals track_correlation 0.6 to 1e-9."""
    rho, road_class, length = 0.6, "C", 10_000.0
    values = {"profile": PROFILE["iso8608"], "road_class": "ABCDEFGH".index(road_class) + 1,
              "profile_start": 0.0, "vehicle_speed": 20.0, "seed": 5, "track_correlation": rho}
    h, dx = 5e-3, 0.1
    n_samples = int(round(length / dx))
    _, out = road_run(values, h, n_samples - 1, names=["road_height_fl", "road_height_fr", "distance"])
    # the summed distance is exact up to one rounding per step
    assert out["distance"][-1] == pytest.approx((n_samples - 1) * dx, abs=n_samples * np.spacing(length))
    deviations = {}
    for track in ("fl", "fr"):
        heights = out[f"road_height_{track}"]
        n, psd = ref.periodogram(heights, dx)
        band = (n >= ISO_BAND[0] - 1e-9) & (n <= ISO_BAND[1] + 1e-9)
        expected = ref.iso_psd(road_class, n[band])
        rel = np.abs(psd[band] / expected - 1.0)
        i = int(np.argmax(rel))
        deviations[f"{track} PSD in band"] = (float(rel[i]), 1e-6, f"n={n[band][i]:.4f}")
        lowest = int(np.argmax(band))
        deviations[f"{track} PSD at the lowest band"] = (
            float(abs(psd[lowest] / ref.iso_psd(road_class, n[lowest]) - 1.0)), 1e-6, f"n={n[lowest]:.4f}")
        outside = psd[1:][~band[1:]]
        deviations[f"{track} PSD outside band"] = (float(np.max(outside) / np.min(expected)), 1e-6,
                                                   "relative to the smallest in-band value")
        centred = heights - np.mean(heights)
        spectrum = np.fft.rfft(centred)
        autocorrelation = np.fft.irfft(np.abs(spectrum) ** 2, n=n_samples)
        autocorrelation /= autocorrelation[0]
        weights = np.zeros(n_samples // 2 + 1)
        weights[band] = ref.iso_psd(road_class, n[band])
        closed_form = np.fft.irfft(weights, n=n_samples)
        closed_form /= closed_form[0]
        deviations[f"{track} autocorrelation"] = (float(np.max(np.abs(autocorrelation - closed_form))), 1e-6,
                                                  "absolute, every lag")
        lags = np.arange(n_samples) * dx
        far = (lags >= 500.0 - 1e-9) & (lags <= length - 500.0 + 1e-9)
        j = int(np.argmax(np.abs(autocorrelation[far])))
        deviations[f"{track} autocorrelation beyond 500 m"] = (
            float(abs(autocorrelation[far][j])), 0.05, f"at {lags[far][j]:.1f} m; at 500 m "
            f"{autocorrelation[int(round(500.0 / dx))]:.4f}")
    r = np.corrcoef(out["road_height_fl"], out["road_height_fr"])[0, 1]
    deviations["track correlation"] = (abs(r - rho), 1e-9, "absolute")
    failures = fh.report(request.node.name, deviations, "quantity")
    assert not failures, "\n".join(failures)


def iso_bounds(road_class="C"):
    """Bounds of |slope| and |curvature| of any ISO 8608 sum of harmonics of the class, from the
    ISO formula alone: sum_k A_k (2 pi n_k)^j, A_k = sqrt(2 G_d(n_k) dn), n_k = k/500 over the band."""
    n = np.arange(math.ceil(ISO_BAND[0] * ISO_PERIOD), math.floor(ISO_BAND[1] * ISO_PERIOD) + 1) / ISO_PERIOD
    amplitude = np.sqrt(2 * ref.iso_psd(road_class, n) / ISO_PERIOD)
    return float(np.sum(amplitude * 2 * np.pi * n)), float(np.sum(amplitude * (2 * np.pi * n) ** 2))


def rounding_tolerances(substeps, distance, speed, road_class="C"):
    """Tolerances of road heights and rates [m, m/s] that differ only by round-off of the summed
    distance: ds = substeps * ulp(distance) times the slope bound, resp. ds * speed times the
    curvature bound (iso_bounds)."""
    slope_bound, curvature_bound = iso_bounds(road_class)
    ds = substeps * np.spacing(distance)
    print("slope bound", slope_bound, "1/m curvature bound", curvature_bound, "ds", ds)
    return {n: ds * (curvature_bound * speed if "rate" in n else slope_bound) for n in ROAD_OUTPUTS}


def test_iso8608_same_road_for_any_step(request):
    """Same seed: the road heights and rates at the common times (every 20 ms over 2 s at 20 m/s)
    agree for communication steps 1, 4 and 20 ms, for solver_max_step 1 s and 1 ms, and for a step
    sequence of varying length: the road is a function of the travelled distance, which is exact
    for a held speed up to the round-off of summing it.  Tolerance from that round-off: the
    distances differ by at most ds = (number of substeps) * ulp(80 m); heights then by ds times
    the slope bound, rates by ds * speed times the curvature bound (iso_bounds).  Another seed gives
    another road (differences > 1 mm), so the comparison can fail."""
    base = {"profile": PROFILE["iso8608"], "vehicle_speed": 20.0, "seed": 3}
    tolerances = rounding_tolerances(2000, 40.0, 20.0)
    reference_times, reference = road_run(base, 0.02, 100)
    runs = {"h=1ms": road_run(base, 1e-3, 2000), "h=4ms": road_run(base, 4e-3, 500),
            "h=1ms, solver_max_step=1ms": road_run({**base, "solver_max_step": 1e-3}, 1e-3, 2000)}
    deviations = {}
    for label, (times, out) in runs.items():
        pick = np.searchsorted(times, reference_times - 1e-9)
        assert np.allclose(times[pick], reference_times, atol=1e-9)
        for n in ROAD_OUTPUTS:
            deviations[f"{n} {label}"] = (float(np.max(np.abs(out[n][pick] - reference[n]))), tolerances[n], "abs")
    # uneven steps: 7 ms, 13 ms, ... ending on the 20 ms grid
    with fh.Slave(fh.fmu_of("RoadProfile"), base) as s:
        got = []
        for _ in range(100):
            for h in (0.007, 0.013):
                s.fmu.doStep(currentCommunicationPoint=s.time, communicationStepSize=h)
                s.time += h
            got.append(s.get(ROAD_OUTPUTS))
    got = np.array(got)
    for i, n in enumerate(ROAD_OUTPUTS):
        deviations[f"{n} 7 ms + 13 ms steps"] = (float(np.max(np.abs(got[:, i] - reference[n][1:]))),
                                                 tolerances[n], "abs")
    _, other = road_run({**base, "seed": 4}, 0.02, 100)
    difference = float(np.max(np.abs(other["road_height_fl"] - reference["road_height_fl"])))
    print("another seed differs by", difference)
    assert difference > 1e-3
    failures = fh.report(request.node.name, deviations)
    assert not failures, "\n".join(failures)


def test_rear_delay_is_wheelbase_over_speed(request):
    """Constant speed 10 m/s, wheelbase 2.5 m: the rear heights and rates equal the front ones
    0.25 s = 250 steps of 1 ms earlier (ISO 8608 road with left and right tracks, both rear
    wheels).  Tolerance: round-off of the summed distance (rounding_tolerances)."""
    values = {"profile": PROFILE["iso8608"], "vehicle_speed": 10.0, "wheelbase": 2.5,
              "profile_start": 1.0005, "track_correlation": 0.2}
    _, out = road_run(values, 1e-3, 1500)
    lag = 250
    tolerances = rounding_tolerances(1500, 15.0, 10.0)
    deviations = {}
    for rear, front in (("rl", "fl"), ("rr", "fr")):
        for kind in ("", "_rate"):
            a, b = out[f"road_height{kind}_{rear}"][lag:], out[f"road_height{kind}_{front}"][:-lag]
            assert np.max(np.abs(b)) > 1e-3
            name = f"road_height{kind}_{rear}"
            deviations[name] = (float(np.max(np.abs(a - b))), tolerances[name], "abs")
    failures = fh.report(request.node.name, deviations)
    assert not failures, "\n".join(failures)


def _shape(profile, x, height, length):
    """Closed-form height and slope of the deterministic profiles at x metres into the profile."""
    x = np.asarray(x, dtype=float)
    inside = x >= 0
    if profile == "flat":
        return np.zeros_like(x), np.zeros_like(x)
    if profile == "step":
        return np.where(inside, height, 0.0), np.zeros_like(x)
    k = (np.pi if profile == "bump" else 2 * np.pi) / length
    if profile == "bump":
        inside &= x <= length
    return (np.where(inside, height * np.sin(k * x), 0.0),
            np.where(inside, height * k * np.cos(k * x), 0.0))


@pytest.mark.parametrize("profile", ["flat", "step", "bump", "sine", "chassis_twist"])
def test_deterministic_profiles(request, profile):
    """Flat, step, bump, sine and chassis twist under all four wheels while the speed input changes
    (8 m/s for 0.5 s, then 14 m/s, then 5 m/s): heights vs the closed-form shape at the wheel's
    distance into the profile, s - s_0 (front) and s - L - s_0 (rear), with s = the integral of the
    held speed (piecewise linear, computed here); rates = slope * current speed; chassis twist:
    the right track is the negative of the left.  Samples closer than 1e-9 m to a kink of the
    shape are skipped (either side is right there).  Tolerance: the FMU's and this test's distance
    sums may differ by ds = 2 * steps * ulp(distance); heights then by ds times the largest slope
    H k, rates by ds * speed times the largest curvature H k^2 (k = pi/length or 2 pi/length)."""
    height, length, start, wheelbase = 0.04, 3.0, 2.0, 2.6
    values = {"profile": PROFILE[profile], "profile_height": height, "profile_length": length,
              "profile_start": start, "wheelbase": wheelbase}
    h, n_steps = 1e-3, 1500
    speeds = np.where(np.arange(n_steps + 1) < 500, 8.0, np.where(np.arange(n_steps + 1) < 1000, 14.0, 5.0))
    times, out = road_run(values, h, n_steps, speeds)
    distance = np.concatenate([[0.0], np.cumsum(speeds[:-1] * h)])
    ds = 2 * n_steps * np.spacing(distance[-1])
    k = 2 * np.pi / length
    tolerance = {"": ds * height * k, "_rate": ds * height * k**2 * np.max(speeds)}
    deviations = {"distance": (float(np.max(np.abs(out["distance"] - distance))), ds, "abs")}
    for wheel, behind, sign in (("fl", 0.0, 1), ("fr", 0.0, -1), ("rl", wheelbase, 1), ("rr", wheelbase, -1)):
        x = distance - behind - start
        z, slope = _shape("sine" if profile == "chassis_twist" else profile, x, height, length)
        if profile == "chassis_twist":
            z, slope = sign * z, sign * slope
        kinks = [0.0] + ([length] if profile == "bump" else [])
        keep = np.all([np.abs(x - k) > 1e-9 for k in kinks], axis=0)
        deviations[f"road_height_{wheel}"] = (float(np.max(np.abs(out[f"road_height_{wheel}"] - z)[keep])),
                                              tolerance[""], "abs")
        deviations[f"road_height_rate_{wheel}"] = (
            float(np.max(np.abs(out[f"road_height_rate_{wheel}"] - slope * speeds)[keep])), tolerance["_rate"], "abs")
    if profile != "flat":
        assert np.max(np.abs(out["road_height_rl"])) > 0.5 * height
    failures = fh.report(request.node.name, deviations)
    assert not failures, "\n".join(failures)


def test_road_fullcar_example_runs():
    """scripts/examples/road_fullcar.py (RoadProfile -> FullCar7Dof through FMU2Slave) for 1 s:
    the road reaches the car (the full car's total road equals what RoadProfile put on its input,
    so it is non-zero once the profile starts 5 m ahead, i.e. after 0.25 s at 72 km/h), the body
    responds, and every recorded output is finite."""
    import importlib.util

    path = fh.REPO / "scripts" / "examples" / "road_fullcar.py"
    spec = importlib.util.spec_from_file_location("road_fullcar", path)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    times, out = example.run(fh.DIST, speed_kmh=72.0, stop=1.0, step=1e-3)
    assert all(np.all(np.isfinite(v)) for v in out.values())
    before = times < 0.25 - 1e-9
    assert np.all(out["road_height_total_fl"][before] == 0.0)
    assert np.max(np.abs(out["road_height_total_fl"][~before])) > 1e-3
    assert np.max(np.abs(out["body_acceleration"])) > 0.1


def test_serialized_state_continues_in_another_instance():
    """PitchPlane4Dof: instance A steps 0.4 s, changes the tunable front_suspension_damping to
    4000 N s/m and serializes its FMU state; a fresh instance B (default parameters) deserializes
    and sets it.  Both then step 0.3 s: B must continue exactly like A (bit-identical outputs),
    since the FMU state holds every parameter."""
    fmu = fh.fmu_of("PitchPlane4Dof")
    outputs = fh.output_names(fh.model_description(fmu))
    with fh.Slave(fmu, {}, instance_name="A") as a, fh.Slave(fmu, {}, instance_name="B") as b:
        for _ in range(400):
            a.step(1e-3)
        a.set({"front_suspension_damping": 4000.0})
        state = a.fmu.serializeFMUstate(a.fmu.getFMUstate())
        b.fmu.setFMUstate(b.fmu.deSerializeFMUstate(state))
        b.t0, b.time, b._h, b._n = a.t0, a.time, a._h, a._n  # the same communication points as A
        _, ya = a.run(300, 1e-3, outputs)
        _, yb = b.run(300, 1e-3, outputs)
    assert np.array_equal(ya, yb), f"max difference {np.max(np.abs(ya - yb)):.3e}"


def _roll_stiffness(suspension, tire, bar, track):
    """Reference sheet section 3.5: K_eff = K_s K_t / (K_s + K_t), with K_s = 2 (t/2)^2 k + k_arb
    (springs and bar in parallel) and K_t = 2 (t/2)^2 k_t (tires), in series."""
    k_s = 2.0 * (track / 2.0) ** 2 * suspension + bar
    k_t = 2.0 * (track / 2.0) ** 2 * tire
    return k_s * k_t / (k_s + k_t)


@pytest.mark.parametrize("model", ["RollPlane4Dof", "FullCar7Dof"])
def test_static_roll_moment_gives_roll_over_k_eff(request, model):
    """A constant roll_moment M = 2000 N m from t = 0 on a flat road (test_road = external): once the
    transient has died out (10 s, modes damped in well under 1 s) the roll angle is M / K_eff, and
    bounce and pitch stay 0 (left-right symmetric car). K_eff is the reference sheet's closed form
    (section 3.5) from the FMU's own start values; for the full car the front and rear axles, each
    springs-and-bar in series with its tires, carry the rigid body's roll in parallel."""
    fmu = fh.fmu_of(model)
    v = fh.variable_by_name(fh.model_description(fmu))
    start = lambda name: float(v[name].start)  # noqa: E731
    if model == "RollPlane4Dof":
        k_eff = _roll_stiffness(start("suspension_stiffness"), start("tire_stiffness"),
                                start("anti_roll_bar_stiffness"), start("track_width"))
    else:
        k_eff = sum(_roll_stiffness(start(f"{a}_suspension_stiffness"), start(f"{a}_tire_stiffness"),
                                    start(f"{a}_anti_roll_bar_stiffness"), start(f"{a}_track_width"))
                    for a in ("front", "rear"))
    moment = 2000.0
    result = fh.simulate(fmu, start_values={"test_road": 1, "roll_moment": moment}, stop_time=10.0,
                         output_interval=1e-2)
    expected = moment / k_eff
    deviation = abs(result["roll_angle"][-1] - expected)
    tolerance = 1e-9 * expected
    fh.record_deviation(request.node.name, deviation, tolerance,
                     f"roll {result['roll_angle'][-1]:.9e} rad vs M/K_eff {expected:.9e} rad")
    assert deviation < tolerance
    assert abs(result["body_displacement"][-1]) < 1e-12
    if model == "FullCar7Dof":
        assert abs(result["pitch_angle"][-1]) < 1e-12
