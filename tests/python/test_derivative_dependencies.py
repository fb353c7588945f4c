"""<ModelStructure><Derivatives>: the declared dependencies hold along real trajectories.

Independent check by finite differences through the FMI API itself (issue 11): each FMU's default
experiment (and the extra cases below, which reach the regimes it does not) runs in Model Exchange
with fmpy's CVode; after an integrator step at each of 200 instants the probe perturbs each continuous state
(fmi2SetContinuousStates) and each Real input (fmi2SetReal) in turn, reads fmi2GetDerivatives,
and restores it. A derivative that changes, in any bit, depends on what was perturbed there.

* Sound: every dependency observed anywhere is declared (a missing one would give an importer a
  wrong sparse Jacobian). This is the part that can fail for any model.
* Exact: every declared dependency is observed somewhere in the runs, except the few listed in
  REGIME_ONLY with the regime that needs them and why the runs do not reach it.

Perturbation: 1e-6 of max(|value|, nominal) for states, 1e-6 of max(|value|, 1) for inputs, up
and down (a one-sided change can sit on a clamp); an input is not moved outside its declared range. Derivatives of a model without states are not
probed (there are none).
"""

from ctypes import POINTER, c_double

import numpy as np
import pytest

import fmu_helpers as fh

FMUS = [p for p in fh.all_fmus() if any(v.derivative is not None for v in fh.model_description(p).modelVariables)]
IDS = [p.stem for p in FMUS]

#: Extra runs per model (start values) that reach regimes and terms the default experiment does
#: not: tire damping (0 by default, a parameter), the forward speed from the input, a side force
#: off the CG, rear steer, a full brake without ABS (wheel lock), driving off without a brake.
SINGLE_TRACK = [{"speed_source": 2, "longitudinal_speed": 24.0, "side_force": 600.0,
                 "side_force_distance": -0.3, "side_wind_speed": 6.0}]
EXTRA_CASES = {
    "QuarterCar2Dof": [{"tire_damping": 300.0}],
    "PitchPlane4Dof": [{"front_tire_damping": 300.0, "rear_tire_damping": 200.0}],
    "RollPlane4Dof": [{"tire_damping": 300.0}],
    "FullCar7Dof": [{"front_tire_damping": 300.0, "rear_tire_damping": 200.0}],
    "Bicycle2Dof": SINGLE_TRACK,
    "YawRoll3Dof": SINGLE_TRACK + [{"tire_model": 2}],
    "KinematicBicycle": [{"rear_steer_angle": -0.03}],
    "Longitudinal2Dof": [{"abs_enabled": False, "drag_coefficient": 0.3, "frontal_area": 0.5,
                          "head_wind": 5.0},
                         {"test_brake": False, "drive_torque": 300.0}],
    "Vehicle7Dof": [{"test_brake": False, "drive_torque": 800.0, "drive_torque_front_share": 0.5}],
}


def _pairs(derivatives, knowns):
    return {(f"der({d})", k) for d in derivatives for k in knowns}


#: Declared dependencies that the runs above do not show, with the regime that needs them. Both
#: longitudinal models decide at every evaluation whether the brakes hold the vehicle at rest (then
#: the velocities' rates are 0, and the stopping time and distance stand still), on the brake and
#: drive torques against the tire's grip and the road loads. That switch is on these knowns, but a
#: 1e-6 perturbation does not cross its threshold anywhere along the runs (it is crossed at the
#: events of the standstill indicator instead).
L2_SPEEDS = ["vehicle_speed", "wheel_speed"]
V7_SPEEDS = ["longitudinal_speed", "lateral_velocity", "yaw_rate"] + [f"wheel_speed_{w}" for w in
                                                                     ("fl", "fr", "rl", "rr")]
V7_TORQUES = ["drive_torque", "brake_torque"] + [f"{q}_{w}" for w in ("fl", "fr", "rl", "rr")
                                                 for q in ("drive_torque", "brake_torque")]
HOLD = ["modulated_brake_pressure", "drive_torque", "brake_torque", "head_wind"]
REGIME_ONLY = {
    "Longitudinal2Dof": (_pairs(["vehicle_speed"], HOLD) | _pairs(["wheel_speed"], ["head_wind"])
                         | _pairs(["stopping_time", "stopping_distance"],
                                  L2_SPEEDS + HOLD + ["road_grade", "friction_scale"])),
    "Vehicle7Dof": (_pairs(V7_SPEEDS[:3], V7_TORQUES) | _pairs(V7_SPEEDS[3:], V7_TORQUES)
                    | _pairs(["stopping_time", "stopping_distance"], V7_SPEEDS + V7_TORQUES)),
}

RELATIVE_STEP = 1e-6
#: Probes per run: after the first integrator step at or past each of PROBES instants evenly
#: spaced over the default experiment.
PROBES = 200


def _call(function, n, values=None):
    """An fmi2 array function of fmpy's low-level API on a numpy array of length ``n``."""
    array = np.zeros(n) if values is None else np.array(values, dtype=float)
    function(array.ctypes.data_as(POINTER(c_double)), n)
    return array


def _probe(fmu, states, inputs, seen):
    """Perturbs each state and input at the FMU's current point; adds (derivative index, known)
    pairs whose derivative changed to ``seen``."""
    n = len(states)
    derivatives = lambda: _call(fmu.getDerivatives, n)  # noqa: E731
    x = _call(fmu.getContinuousStates, n)
    base = derivatives()
    nominals = _call(fmu.getNominalsOfContinuousStates, n)
    for j in range(n):
        for sign in (1.0, -1.0):
            y = x.copy()
            y[j] += sign * RELATIVE_STEP * max(abs(x[j]), nominals[j])
            _call(fmu.setContinuousStates, n, y)
            seen.update((i, states[j]) for i in np.flatnonzero(derivatives() != base))
    _call(fmu.setContinuousStates, n, x)
    for name, vr, low, high in inputs:
        [value] = fmu.getReal([vr])
        for sign in (1.0, -1.0):
            perturbed = value + sign * RELATIVE_STEP * max(abs(value), 1.0)
            if low <= perturbed <= high:
                fmu.setReal([vr], [perturbed])
                seen.update((i, name) for i in np.flatnonzero(derivatives() != base))
        fmu.setReal([vr], [value])
    assert np.array_equal(derivatives(), base), "the probe restores the point"


def observed_dependencies(path, start_values):
    md = fh.model_description(path)
    states = [u.variable.derivative.name for u in md.derivatives]
    bound = lambda text, default: default if text is None else float(text)  # noqa: E731
    inputs = [(v.name, v.valueReference, bound(v.min, -np.inf), bound(v.max, np.inf))
              for v in md.modelVariables if v.causality == "input" and v.type == "Real"]
    seen = set()
    start, stop, _ = fh.default_experiment(md)
    spacing = (stop - start) / PROBES
    next_probe = [start]

    def step_finished(time, recorder):
        if time >= next_probe[0]:
            _probe(recorder.fmu, states, inputs, seen)
            next_probe[0] = time + spacing
        return True

    fh.simulate(path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8,
                start_values=start_values, step_finished=step_finished)
    names = [u.variable.name for u in md.derivatives]
    return {(names[i], known) for i, known in seen}


def declared_dependencies(md):
    states = [u.variable.derivative.name for u in md.derivatives]
    inputs = [v.name for v in md.modelVariables if v.causality == "input" and v.type == "Real"]
    declared = set()
    for u in md.derivatives:
        knowns = states + inputs if u.dependencies is None else [d.name for d in u.dependencies]
        declared.update((u.variable.name, k) for k in knowns)
    return declared


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_declared_derivative_dependencies_are_sound_and_exact(fmu):
    md = fh.model_description(fmu)
    observed = set()
    for values in [{}] + EXTRA_CASES.get(fmu.stem, []):
        observed |= observed_dependencies(fmu, values)
    declared = declared_dependencies(md)
    missing = sorted(observed - declared)
    unseen = sorted(declared - observed - set(REGIME_ONLY.get(fmu.stem, {})))
    print(f"{fmu.stem}: {len(declared)} declared, {len(observed)} observed")
    assert not missing, f"observed but not declared: {missing}"
    assert not unseen, f"declared but never observed: {unseen}"
