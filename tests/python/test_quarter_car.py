"""Physics tests of QuarterCar1Dof and QuarterCar2Dof against independent references.

Sources of expected values:
* ``reference/quarter_car.py``: the model equations transcribed by hand from the specification
  and solved with scipy solve_ivp (DOP853, rtol 1e-10, atol 1e-12, split at road kinks);
* the M, C, K matrices written in this file and numpy's eigenvalue solver;
* closed forms (1 DOF natural frequency sqrt(k/m)/(2 pi), damping ratio c/(2 sqrt(k m)), static
  equilibrium z = zr of a constant road offset, static tire load (ms + mu) g).

Tolerance of the trajectory comparisons (REL_TOL): the FMU integrates with fixed-step RK4,
substep h <= 1 ms.  RK4's relative error per step on a mode with eigenvalue lambda is about
|lambda h|^5 / 120; for the fastest mode here (wheel hop, |lambda| = 2 pi * 14.1 Hz = 89/s,
damping ratio 0.29, decaying within ~40 steps) the accumulated relative error is ~40 *
5e-8 = 2e-6 of the peak; a kink-aware RK4 written for this estimate (not part of the tests) stays
below 1e-6 of the peak on every state of both models and all road shapes.  REL_TOL = 1e-5 of
each signal's peak excursion thus leaves a margin of ~10 for 2 DOF (~1e4 for 1 DOF) and is
still ~100 times smaller than the O(h) error of mishandling a road kink (1e-3 ... 2e-2 of peak).
"""

import math

import numpy as np
import pytest

import fmu_helpers as fh
from reference import quarter_car as ref

MODELS = ["QuarterCar1Dof", "QuarterCar2Dof"]
REL_TOL = 1e-5

#: RK4 changes the discrete eigenvalue z = exp(lambda h) into R(lambda h); the relative error of
#: log(R)/h is about |lambda h|^4 / 120 = 5e-7 for the wheel hop at h = 1 ms (measured with the
#: estimate RK4 above: 2.4e-7 in frequency, 4.5e-7 in damping ratio), ERA itself on noise-free
#: data of exact order is accurate to ~1e-12.  Tolerance: 20 times the RK4 bound.
MODAL_TOL = 1e-5
#: Calculated parameters vs numpy eig: both are double-precision eigen-decompositions of a
#: well-conditioned 4x4 (2x2) matrix (backward errors ~1e-15); 1e-9 allows for an iterative
#: solver's stopping criterion in the FMU.
CALCULATED_TOL = 1e-9

MODE_PARAMETERS = [("body_natural_frequency", "body_damping_ratio"),
                   ("wheel_hop_frequency", "wheel_hop_damping_ratio")]

#: Outputs whose equilibrium value under a constant road offset is 0 (used for ERA).
ZERO_EQUILIBRIUM_OUTPUTS = {
    "QuarterCar1Dof": ["body_velocity", "body_acceleration", "suspension_travel",
                       "suspension_force"],
    "QuarterCar2Dof": ["body_velocity", "body_acceleration", "suspension_travel",
                       "suspension_force", "wheel_velocity", "wheel_acceleration",
                       "tire_deflection", "dynamic_tire_load"],
}


@pytest.fixture(params=MODELS)
def model(request):
    return request.param



def parameters(name, values=None):
    """Model parameters: the specification defaults (from the reference module) + overrides."""
    p = dict(ref.MODELS[name].defaults)
    p.update({k: v for k, v in (values or {}).items() if k in p})
    return p


def mck(name, p):
    """Mass, damping and stiffness matrices of the model, coordinates (zs[, zu]), written from
    the equations of motion independently of the reference module's right-hand sides."""
    if name == "QuarterCar1Dof":
        return ([[p["sprung_mass"]]], [[p["suspension_damping"]]], [[p["suspension_stiffness"]]])
    ms, mu = p["sprung_mass"], p["unsprung_mass"]
    ks, cs = p["suspension_stiffness"], p["suspension_damping"]
    kt, ct = p["tire_stiffness"], p["tire_damping"]
    M = np.diag([ms, mu])
    C = np.array([[cs, -cs], [-cs, cs + ct]])
    K = np.array([[ks, -ks], [-ks, ks + kt]])
    return M, C, K


def expected_modes(name, values=None):
    """[(natural frequency, damping ratio)] from numpy eig of the M, C, K state matrix, body first."""
    M, C, K = mck(name, parameters(name, values))
    return fh.modes(np.linalg.eigvals(fh.state_matrix(M, C, K)))


def mode_names(name):
    """Names of the calculated (frequency, damping ratio) parameters, body mode first."""
    return MODE_PARAMETERS[:ref.MODELS[name].n_states // 2]


def check_calculated(test_name, name, got, values=None):
    """Calculated modal parameters ``got`` {name: value(s)} vs numpy eig of M, C, K (relative
    deviation, tolerance CALCULATED_TOL); for 1 DOF the eig result is first checked against the
    closed forms sqrt(k/m)/(2 pi) and c/(2 sqrt(k m))."""
    expected = expected_modes(name, values)
    if name == "QuarterCar1Dof":
        p = parameters(name, values)
        k, c, m = p["suspension_stiffness"], p["suspension_damping"], p["sprung_mass"]
        closed = (math.sqrt(k / m) / (2 * math.pi), c / (2 * math.sqrt(k * m)))
        assert expected[0] == pytest.approx(closed, rel=1e-12)
    print("expected (Hz, 1):", expected, "got:", got)
    deviations = {}
    for (f_name, z_name), (f_exp, z_exp) in zip(mode_names(name), expected):
        for n, exp in ((f_name, f_exp), (z_name, z_exp)):
            dev = float(np.max(np.abs(np.asarray(got[n]) - exp))) / exp
            deviations[n] = (dev, CALCULATED_TOL, "relative")
    failures = fh.report(test_name, deviations, "parameter")
    assert not failures, "\n".join(failures)


def calculated_names(name):
    return [n for pair in mode_names(name) for n in pair]


def check_against_reference(request, name, result, values=None, switches=(), rel_tol=REL_TOL):
    """All outputs of an FMU result vs the scipy reference at the same sample times."""
    left, right = ref.simulate(name, result["time"], values, switches)
    outputs = fh.output_names(fh.model_description(fh.fmu_of(name)))
    assert set(outputs) == set(left), "FMU outputs differ from the specified output set"
    deviations = fh.compare(result, outputs, left, right, rel_tol=rel_tol)
    failures = fh.report(request.node.name, deviations)
    assert not failures, "\n".join(failures)
    return left


# --------------------------------------------------------------------------------------------
# interface
# --------------------------------------------------------------------------------------------

def test_parameter_defaults(model):
    """Start values in modelDescription.xml equal the specification's defaults (model and road
    parameters, solver_max_step = 1e-3 s, inputs 0); suspension_damping is tunable."""
    md = fh.model_description(fh.fmu_of(model))
    v = fh.variable_by_name(md)
    expected = {**ref.ROAD_DEFAULTS, **ref.MODELS[model].defaults, "solver_max_step": 1e-3}
    got = {n: float(v[n].start) if n in v and v[n].start is not None else None for n in expected}
    print(got)
    assert got == pytest.approx(expected, rel=1e-15)
    assert v["test_road"].type == "Enumeration"
    assert v["suspension_damping"].variability == "tunable"
    assert v["road_height"].causality == v["road_height_rate"].causality == "input"


# --------------------------------------------------------------------------------------------
# trajectories
# --------------------------------------------------------------------------------------------

@pytest.mark.parametrize("road", [ref.STEP, ref.BUMP, ref.SINE], ids=["step", "bump", "sine"])
def test_test_road_response(request, model, road):
    """Built-in test road (step / bump / sine, default dimensions), default experiment: every
    output vs the scipy reference (reference/quarter_car.py), tolerance REL_TOL * peak (see the
    module docstring).  At the kink instants themselves the FMU may report either one-sided
    limit of the feedthrough outputs (depends on float rounding of t)."""
    values = {"test_road": road}
    result = fh.simulate(fh.fmu_of(model), start_values=values)
    check_against_reference(request, model, result, values)


def test_bump_with_tire_damping(request):
    """QuarterCar2Dof over the default bump with tire_damping = 500 N s/m, so that the road
    rate (which jumps at both ends of the bump) acts on the wheel: every output vs the scipy
    reference, tolerance REL_TOL * peak (module docstring).  With the default tire_damping = 0
    the 2 DOF road-rate path is not exercised by test_test_road_response."""
    values = {"test_road": ref.BUMP, "tire_damping": 500.0}
    result = fh.simulate(fh.fmu_of("QuarterCar2Dof"), start_values=values)
    check_against_reference(request, "QuarterCar2Dof", result, values)


#: The error-controlled solver at a tight tolerance.
DOPRI5 = {"solver": 2, "solver_tolerance": 1e-10}
#: Its bound: DOPRI5 with local error control at 1e-10 (absolute 1e-13) leaves a global error of a
#: few 1e-10 of the peak; 1e-8 is 1000 times tighter than the RK4 bound REL_TOL.
DOPRI5_REL_TOL = 1e-8


@pytest.mark.parametrize("road", [ref.STEP, ref.BUMP], ids=["step", "bump"])
def test_dopri5_matches_reference_tightly(request, model, road):
    """solver = dopri5, solver_tolerance = 1e-10: every output vs the scipy reference
    (reference/quarter_car.py) within DOPRI5_REL_TOL * peak."""
    values = {"test_road": road}
    result = fh.simulate(fh.fmu_of(model), start_values={**values, **DOPRI5})
    check_against_reference(request, model, result, values, rel_tol=DOPRI5_REL_TOL)


def test_dopri5_takes_the_tolerance_of_setup_experiment(request):
    """A tolerance passed to fmi2SetupExperiment (fmpy's relative_tolerance) tighter than the
    default 1e-6 replaces solver_tolerance: it reads back as 1e-10, and the bump response meets the
    dopri5 bound against the scipy reference."""
    fmu = fh.fmu_of("QuarterCar2Dof")
    outputs = fh.output_names(fh.model_description(fmu))
    result = fh.simulate(fmu, start_values={"solver": 2}, relative_tolerance=1e-10,
                         output=outputs + ["solver_tolerance"])
    assert result["solver_tolerance"][-1] == 1e-10
    check_against_reference(request, "QuarterCar2Dof", result, {}, rel_tol=DOPRI5_REL_TOL)


def test_dopri5_is_independent_of_the_communication_step(request, model):
    """dopri5 at 1e-10 with communication steps 1e-4 s and 1e-2 s: both within the dopri5 bound
    of the same scipy reference (sampled every 10 ms)."""
    fmu = fh.fmu_of(model)
    for step in (1e-4, 1e-2):
        result = fh.simulate(fmu, start_values=DOPRI5, output_interval=step)
        every = int(round(1e-2 / step))
        check_against_reference(request, model, result[::every], {}, rel_tol=DOPRI5_REL_TOL)


def test_start_value_parameter(request, model):
    """sprung_mass = 400 kg set through start_values takes effect: calculated modal parameters
    vs closed form (1 DOF) and numpy eig of M, C, K (both models), bump response vs the scipy
    reference with m = 400 kg."""
    values = {"sprung_mass": 400.0}
    fmu = fh.fmu_of(model)
    calculated = calculated_names(model)
    outputs = fh.output_names(fh.model_description(fmu))
    result = fh.simulate(fmu, start_values=values, output=outputs + calculated)
    check_calculated(request.node.name + " calculated", model,
                     {n: result[n] for n in calculated}, values)
    check_against_reference(request, model, result, values)


def test_tunable_damping_switch(request, model):
    """suspension_damping (tunable) changed from 1000 to 3000 N s/m at t = 0.6 s (inside the
    bump) via FMU2Slave.setReal in step mode: all outputs vs the scipy reference with the damping
    switched at that time.  The switch must matter: switched and unswitched references differ by
    more than 100 tolerances.  The calculated modal parameters (tunable; they follow the damping)
    match numpy eig of M, C, K with the new damping right after the change."""
    fmu = fh.fmu_of(model)
    md = fh.model_description(fmu)
    outputs = fh.output_names(md)
    start, stop, step = fh.default_experiment(md)
    n_switch = int(round(0.6 / step))
    n_total = int(round((stop - start) / step))
    with fh.Slave(fmu, {}, start_time=start) as s:
        t1, y1 = s.run(n_switch, step, outputs)
        t_switch = s.time
        s.set({"suspension_damping": 3000.0})
        calculated = dict(zip(calculated_names(model), s.get(calculated_names(model))))
        t2, y2 = s.run(n_total - n_switch, step, outputs)
    check_calculated(request.node.name + " calculated", model, calculated,
                     {"suspension_damping": 3000.0})
    times = np.concatenate([t1, t2[1:]])
    values = np.vstack([y1, y2[1:]])
    result = {"time": times, **{n: values[:, i] for i, n in enumerate(outputs)}}
    switched = check_against_reference(request, model, result,
                                       switches=[(t_switch, {"suspension_damping": 3000.0})])
    unswitched, _ = ref.simulate(model, times)
    effect = fh.compare(unswitched | {"time": times}, outputs, switched, rel_tol=REL_TOL)
    print("effect of the switch:", {n: f"{d:.2e}" for n, (d, _, _) in effect.items()})
    assert effect["body_acceleration"][0] > 100 * effect["body_acceleration"][1]


def test_communication_step_independence(request, model):
    """Bump road with communication steps 1e-4, 1e-3 and 1e-2 s: the outputs agree at the common
    time points (multiples of 1e-2 s).  The test road is evaluated inside the FMU at every RK4
    substep, so only the RK4 error differs; each run is within REL_TOL * peak of the exact
    solution (module docstring), hence two runs differ by at most 2 * REL_TOL * peak (peak from
    the scipy reference).  Samples on a road kink are skipped (feedthrough outputs there may be
    either one-sided limit); the state after each kink is still compared at later samples."""
    fmu = fh.fmu_of(model)
    outputs = fh.output_names(fh.model_description(fmu))
    intervals = [1e-4, 1e-3, 1e-2]
    coarse = intervals[-1]
    runs = {}
    for dt in intervals:
        r = fh.simulate(fmu, output_interval=dt)
        ratio = int(round(coarse / dt))
        runs[dt] = r[::ratio]
    times = runs[coarse]["time"]
    for dt in intervals:
        assert len(runs[dt]) == len(times)
        assert np.allclose(runs[dt]["time"], times, rtol=0, atol=1e-9)
    left, _ = ref.simulate(model, times)
    on_kink = np.zeros(times.shape, dtype=bool)
    for t_k in ref.road_kinks(ref.ROAD_DEFAULTS):
        on_kink |= np.abs(times - t_k) < ref.BREAKPOINT_TOL
    deviations = {}
    for i, a in enumerate(intervals):
        for b in intervals[i + 1:]:
            d = fh.compare(runs[a], outputs, {n: runs[b][n] for n in outputs},
                           rel_tol=2 * REL_TOL, mask=~on_kink)
            for n, (dev, _, where) in d.items():
                tol = 2 * REL_TOL * np.max(np.abs(left[n] - left[n][0]))
                deviations[f"{n} ({a:g} vs {b:g})"] = (dev, tol, where)
    failures = fh.report(request.node.name, deviations)
    assert not failures, "\n".join(failures)


# --------------------------------------------------------------------------------------------
# modal properties
# --------------------------------------------------------------------------------------------

def test_calculated_modal_parameters(request, model):
    """Calculated parameters (natural frequencies, damping ratios) with default parameters vs
    numpy eig of the M, C, K matrices written here; for 1 DOF also vs the closed forms
    sqrt(k/m)/(2 pi) and c/(2 sqrt(k m))."""
    names = calculated_names(model)
    with fh.Slave(fh.fmu_of(model), {}) as s:
        got = dict(zip(names, s.get(names)))
    check_calculated(request.node.name, model, got)


def test_free_response_modes(request, model):
    """Free response after a step of the road_height input (start value 0.01 m, test_road =
    external; the system starts in the old equilibrium and is free around the new one): discrete
    eigenvalues identified by ERA (Hankel SVD) from the sampled zero-equilibrium outputs,
    converted with log(z)/dt, vs numpy eig of M, C, K.  Also: the Hankel matrix has exactly the
    model order (next normalised singular value < 1e-10, round-off level ~1e-15), i.e. the
    FMU's sampled response is that of a linear system of the expected order."""
    fmu = fh.fmu_of(model)
    md = fh.model_description(fmu)
    _, _, step = fh.default_experiment(md)
    result = fh.simulate(fmu, start_values={"test_road": ref.EXTERNAL, "road_height": 0.01},
                         stop_time=600 * step, output_interval=step)
    channels = ZERO_EQUILIBRIUM_OUTPUTS[model]
    order = ref.MODELS[model].n_states
    y = np.column_stack([result[n] for n in channels])
    dt = float(np.mean(np.diff(result["time"])))
    eigenvalues, sv = fh.era_eigenvalues(y, dt, order)
    identified = fh.modes(eigenvalues)
    expected = expected_modes(model)
    print("normalised singular values:", sv[:order + 2])
    print("expected (Hz, 1):", expected, "identified:", identified)
    assert len(identified) == len(expected)
    deviations = {"singular value n+1": (float(sv[order]), 1e-10, "normalised")}
    for (f_name, z_name), (f_id, z_id), (f_exp, z_exp) in zip(mode_names(model), identified,
                                                                expected):
        deviations[f_name] = (abs(f_id - f_exp) / f_exp, MODAL_TOL, "relative")
        deviations[z_name] = (abs(z_id - z_exp), MODAL_TOL, "absolute")
    failures = fh.report(request.node.name, deviations, "quantity")
    assert not failures, "\n".join(failures)


# --------------------------------------------------------------------------------------------
# static
# --------------------------------------------------------------------------------------------

def test_steady_state_gain(request, model):
    """Constant road offset road_height = 0.02 m (test_road = external): after settling, body and
    wheel displacement and road_height_total equal 0.02 m, suspension travel 0 and the tire load
    the static (ms + mu) g (closed-form static equilibrium).  Simulated for 30 / sigma_min
    (sigma_min: slowest decay rate from eig), so the transient is < e^-30 = 1e-13 of its initial
    size; RK4's fixed point of a linear system with constant input is the exact equilibrium, so
    the tolerance is 1e-10 m (1e-10 m * tire stiffness for the tire load)."""
    fmu = fh.fmu_of(model)
    p = parameters(model)
    M, C, K = mck(model, p)
    sigma_min = -np.max(np.linalg.eigvals(fh.state_matrix(M, C, K)).real)
    stop = math.ceil(30.0 / sigma_min)
    result = fh.simulate(fmu, start_values={"test_road": ref.EXTERNAL, "road_height": 0.02},
                         stop_time=stop, output_interval=1e-2)
    final = result[-1]
    expected = {"body_displacement": 0.02, "road_height_total": 0.02, "suspension_travel": 0.0}
    tolerances = dict.fromkeys(expected, 1e-10)
    if model == "QuarterCar2Dof":
        expected["wheel_displacement"] = 0.02
        tolerances["wheel_displacement"] = 1e-10
        expected["tire_load"] = (p["sprung_mass"] + p["unsprung_mass"]) * ref.STANDARD_GRAVITY
        tolerances["tire_load"] = 1e-10 * p["tire_stiffness"]
    deviations = {n: (abs(float(final[n]) - e), tolerances[n], f"t={final['time']:g}")
                  for n, e in expected.items()}
    failures = fh.report(request.node.name, deviations)
    assert not failures, "\n".join(failures)
