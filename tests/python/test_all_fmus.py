"""Generic checks run for EVERY ``dist/*.fmu`` (later FMUs are covered automatically).

Model-specific settings live in the dicts below; a model without an entry gets the generic
behaviour.
"""

import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy.validation import validate_fmu

import fmu_helpers as fh

FMUS = fh.all_fmus()
IDS = [p.stem for p in FMUS]

#: Parameter start values for the dependency test, so that every declared direct feedthrough is
#: observable (road_height_rate reaches the 2 DOF outputs only through tire_damping, 0 by default).
DEPENDENCY_START_VALUES = {
    "QuarterCar2Dof": {"tire_damping": 500.0},
    "PitchPlane4Dof": {"front_tire_damping": 300.0, "rear_tire_damping": 300.0},
    "RollPlane4Dof": {"tire_damping": 300.0},
    "FullCar7Dof": {"front_tire_damping": 300.0, "rear_tire_damping": 300.0},
    **dict.fromkeys(["Bicycle2Dof", "YawRoll3Dof"], {"speed_source": 2, "side_wind_speed": 1.0}),
    "Longitudinal2Dof": {"drag_coefficient": 0.3, "frontal_area": 0.5, "rolling_resistance_coefficient": 0.01},
}

#: Parameter changes of the second instance in the two-instance test.  Models without an entry
#: get the first Real parameter (not a framework parameter) with a non-zero start value * 1.5.
SECOND_INSTANCE_CHANGES = {
    "QuarterCar1Dof": {"sprung_mass": 400.0},
    "QuarterCar2Dof": {"sprung_mass": 400.0},
}

FRAMEWORK_PARAMETERS = {"solver", "solver_max_step", "solver_tolerance"}

#: A change of an output larger than this (relative to max(1, |value|)) counts as "changed":
#: far above round-off of an unchanged computation, far below any real feedthrough of an input
#: perturbation of 1e-2 * max(1, |input|).
CHANGE_THRESHOLD = 1e-9


def _md(path):
    return fh.model_description(path)


def test_dist_contains_fmus():
    """The build put FMUs into dist/ (otherwise every parametrized test below is skipped)."""
    assert FMUS, f"no *.fmu in {fh.DIST}; run scripts/build.sh first"


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_validate(fmu):
    """fmpy.validate_fmu (schema, names, model structure, start values, units) finds nothing."""
    problems = validate_fmu(str(fmu))
    assert problems == [], "\n".join(problems)


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_archive_contents(fmu):
    """The archive holds modelDescription.xml, documentation/index.html and the Linux binary."""
    md = _md(fmu)
    names = fh.archive_names(fmu)
    expected = ["modelDescription.xml", "documentation/index.html",
                f"binaries/linux64/{md.coSimulation.modelIdentifier}.so"]
    missing = [n for n in expected if n not in names]
    assert not missing, f"missing in {fmu.name}: {missing}; archive has {sorted(names)}"


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_default_experiment_finite(fmu):
    """The default experiment runs to its stop time and every output is finite at every step."""
    md = _md(fmu)
    start, stop, step = fh.default_experiment(md)
    result = fh.simulate_default(fmu)
    n_expected = int(round((stop - start) / step)) + 1
    assert len(result) == n_expected, f"{len(result)} samples, expected {n_expected}"
    assert result["time"][-1] == pytest.approx(stop, abs=1e-9)
    bad = [n for n in fh.output_names(md) if not np.all(np.isfinite(result[n]))]
    assert not bad, f"non-finite values in {bad}"


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_variable_metadata(fmu):
    """Every variable has a description; every Real output and calculated parameter has a unit
    (or says 'dimensionless' in its description)."""
    md = _md(fmu)
    problems = []
    for v in md.modelVariables:
        if not (v.description or "").strip():
            problems.append(f"{v.name}: no description")
        if v.causality in ("output", "calculatedParameter") and v.type == "Real":
            if fh.variable_unit(v) is None and "dimensionless" not in (v.description or "").lower():
                problems.append(f"{v.name}: no unit")
    assert not problems, "\n".join(problems)


def _declared_dependencies(md):
    """{output name: set of input names it is declared to depend on directly}.  A missing
    ``dependencies`` attribute means "depends on all knowns" (FMI 2.0 spec, 2.2.8)."""
    inputs = {v.name for v in fh.variables(md, "input")}
    declared = {}
    for unknown in md.outputs:
        if unknown.dependencies is None:
            declared[unknown.variable.name] = set(inputs)
        else:
            declared[unknown.variable.name] = {v.name for v in unknown.dependencies}
    return declared


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_output_dependencies_exact(fmu):
    """Declared output dependencies (ModelStructure/Outputs) are exactly the observed direct
    feedthrough: after stepping into a non-trivial state (a quarter of the default experiment,
    with the built-in default road excitation), each Real input is perturbed (Boolean inputs are
    flipped) without doStep and all outputs are read.  Changed output => input declared (safety); declared => output changes
    (exactness).  Restoring the input must restore the outputs bit for bit."""
    md = _md(fmu)
    declared = _declared_dependencies(md)
    outputs = fh.output_names(md)
    assert set(declared) == set(outputs), "ModelStructure/Outputs must list exactly the outputs"
    inputs = [v for v in fh.variables(md, "input") if v.type in ("Real", "Boolean")]
    # FMI 2.0 section 2.2.8: the knowns are the inputs and, for Model Exchange, the continuous states
    # (test_model_exchange.py checks the states). Here: nothing else, and the inputs exactly.
    states = {v.derivative.name for v in md.modelVariables if v.derivative is not None}
    input_names = {v.name for v in fh.variables(md, "input")}
    others = {o: d - input_names - states for o, d in declared.items()}
    assert not any(others.values()), f"dependencies on neither inputs nor states: {others}"
    declared = {o: d & input_names for o, d in declared.items()}

    start, stop, step = fh.default_experiment(md)
    n_steps = max(1, int(round(0.25 * (stop - start) / step)))
    problems = []
    with fh.Slave(fmu, DEPENDENCY_START_VALUES.get(md.modelName, {}), start_time=start) as s:
        for _ in range(n_steps):
            s.step(step)
        base = s.get(outputs)
        assert np.any(base != 0.0) or not outputs, "state still trivially zero"
        for u in inputs:
            u0 = s.get([u.name])[0]
            s.set({u.name: (not u0) if u.type == "Boolean" else u0 + 1e-2 * max(1.0, abs(u0))})
            perturbed = s.get(outputs)
            s.set({u.name: u0})
            restored = s.get(outputs)
            assert np.array_equal(restored, base), f"restoring {u.name} did not restore outputs"
            changed = np.abs(perturbed - base) > CHANGE_THRESHOLD * np.maximum(1.0, np.abs(base))
            for o, ch, b, p in zip(outputs, changed, base, perturbed):
                print(f"  d {o}/d {u.name}: {b:.6g} -> {p:.6g} changed={bool(ch)}")
                if ch and u.name not in declared[o]:
                    problems.append(f"{o} changes with {u.name} but does not declare it")
                if not ch and u.name in declared[o]:
                    problems.append(f"{o} declares {u.name} but does not change with it")
    assert not problems, "\n".join(problems)


def _second_instance_changes(md):
    if md.modelName in SECOND_INSTANCE_CHANGES:
        return SECOND_INSTANCE_CHANGES[md.modelName]
    for v in fh.variables(md, "parameter"):
        if v.type == "Real" and v.name not in FRAMEWORK_PARAMETERS and v.start is not None \
                and float(v.start) != 0.0:
            return {v.name: 1.5 * float(v.start)}
    pytest.fail(f"{md.modelName}: no parameter to change, add it to SECOND_INSTANCE_CHANGES")


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_two_instances_independent(fmu):
    """Two instances of one FMU in one process with different parameters: instance A, stepped
    interleaved with instance B (which is freed half-way), gives bit-identical outputs to A run
    alone (same binary, same inputs, same operations => same IEEE results), and B differs."""
    md = _md(fmu)
    outputs = fh.output_names(md)
    start, stop, step = fh.default_experiment(md)
    n = int(round((stop - start) / step))
    changes = _second_instance_changes(md)

    with fh.Slave(fmu, {}, instance_name="alone", start_time=start) as a:
        _, alone = a.run(n, step, outputs)

    a = fh.Slave(fmu, {}, instance_name="A", start_time=start)
    b = fh.Slave(fmu, changes, instance_name="B", start_time=start)
    rows_a, rows_b = [a.get(outputs)], [b.get(outputs)]
    for k in range(n):
        if k < n // 2:
            b.step(step)
            rows_b.append(b.get(outputs))
        elif k == n // 2:
            b.free()
        a.step(step)
        rows_a.append(a.get(outputs))
    a.free()
    rows_a, rows_b = np.array(rows_a), np.array(rows_b)

    assert np.array_equal(rows_a, alone), \
        f"instance A was disturbed by B: max diff {np.max(np.abs(rows_a - alone)):.3e}"
    half = alone[:len(rows_b)]
    rel = np.max(np.abs(rows_b - half), axis=0) / np.maximum(np.max(np.abs(half), axis=0), 1e-300)
    print("relative difference B vs A per output:", dict(zip(outputs, np.round(rel, 4))))
    assert np.max(rel) > 1e-3, f"changing {changes} in instance B had no visible effect"


#: The FMI 2.0 common (25), co-simulation (9) and model-exchange (10) functions, from fmi2Functions.h
#: of the standard.
FMI2_FUNCTIONS = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
    "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger",
    "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean",
    "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep",
    "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2EnterEventMode", "fmi2NewDiscreteStates", "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep", "fmi2SetTime", "fmi2SetContinuousStates", "fmi2GetDerivatives",
    "fmi2GetEventIndicators", "fmi2GetContinuousStates", "fmi2GetNominalsOfContinuousStates",
}


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_exports_exactly_the_fmi2_functions(fmu):
    """The shared library's dynamic symbol table (binutils nm -D --defined-only) holds exactly the 44
    FMI 2.0 common, co-simulation and model-exchange functions, nothing else."""
    md = _md(fmu)
    library = Path(fh.extracted(fmu)) / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so"
    listing = subprocess.run(["nm", "-D", "--defined-only", str(library)], check=True,
                             capture_output=True, text=True).stdout
    exported = {line.split()[-1] for line in listing.splitlines() if line.strip()}
    assert len(FMI2_FUNCTIONS) == 44
    assert exported == FMI2_FUNCTIONS, f"extra: {exported - FMI2_FUNCTIONS}, missing: {FMI2_FUNCTIONS - exported}"
