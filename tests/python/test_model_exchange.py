"""Model Exchange: every FMU declares it, validates, and runs its default experiment in fmpy's own
ME drivers (CVode with fmpy's event handling, and fmpy's explicit Euler).

Reference for the agreement test: the Co-Simulation interface of the same FMU with the
error-controlled dopri5 solver at 1e-10.  Both integrate the same right-hand side with independent
integrators (SUNDIALS CVode in the master vs our Dormand-Prince inside fmi2DoStep), and both take
their discrete decisions at the same instants (time events = breakpoints and clock ticks), so they
must agree to what the two tolerances allow, at every communication point both runs record,
including the kinks of the built-in signals (compared on the side after the event).
"""

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

import fmu_helpers as fh

FMUS = fh.all_fmus()
IDS = [p.stem for p in FMUS]

#: Smooth models (ride, handling, powertrain without shifts in the window) and the tolerance of the
#: ME-vs-CS agreement relative to each output's range: CVode at rtol 1e-10 and dopri5 at 1e-10,
#: both far below 1e-6; 1e-6 leaves room for CVode's interpolation of the output points.
AGREEMENT = ["QuarterCar1Dof", "QuarterCar2Dof", "BouncePitch2Dof", "PitchPlane4Dof", "FullCar7Dof",
             "KinematicBicycle", "Bicycle2Dof", "YawRoll3Dof"]


def _md(path):
    return fh.model_description(path)


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_declares_both_interfaces(fmu):
    md = _md(fmu)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier
    assert validate_fmu(str(fmu)) == []
    states = [v for v in md.modelVariables if v.derivative is not None]
    assert len(states) == len(md.derivatives)
    for der in states:
        assert der.name == f"der({der.derivative.name})"


#: The knowns each derivative of the quarter cars depends on, read off their equations
#: (vehicle-models.md section 3.1: m z'' = -k (z - z_r) - c (z' - z_r'); section 3.2: the sprung mass
#: sees the suspension only, the unsprung mass the suspension and the tire k_t (z_u - z_r) +
#: c_t (z_u' - z_r'), with the tire damping c_t a parameter, 0 by default but not structurally).
BODY = {"body_displacement", "body_velocity"}
WHEEL = {"wheel_displacement", "wheel_velocity"}
ROAD = {"road_height", "road_height_rate"}
EQUATION_DEPENDENCIES = {
    "QuarterCar1Dof": {"der(body_displacement)": {"body_velocity"}, "der(body_velocity)": BODY | ROAD},
    "QuarterCar2Dof": {"der(body_displacement)": {"body_velocity"}, "der(body_velocity)": BODY | WHEEL,
                       "der(wheel_displacement)": {"wheel_velocity"},
                       "der(wheel_velocity)": BODY | WHEEL | ROAD},
}


@pytest.mark.parametrize("model", list(EQUATION_DEPENDENCIES))
def test_derivative_dependencies_follow_the_equations(model):
    """<Derivatives> of a linear model lists exactly the states and inputs of its equations."""
    md = _md(fh.fmu_of(model))
    declared = {u.variable.name: {d.name for d in u.dependencies} for u in md.derivatives}
    assert declared == EQUATION_DEPENDENCIES[model]


#: The models whose equations are affine in states and inputs, so that their output dependencies
#: are measured exactly (Model::LINEAR).
LINEAR = {"QuarterCar1Dof", "QuarterCar2Dof", "BouncePitch2Dof", "PitchPlane4Dof", "RollPlane4Dof",
          "FullCar7Dof"}


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_outputs_depend_on_the_states_for_model_exchange(fmu):
    """FMI 2.0 section 2.2.8: in Model Exchange an output depends on inputs and continuous states.
    Each output lists the states it depends on (all of them, unless the model is linear and they
    were found exactly) and no knowns other than states and inputs; every derivative declares its
    dependencies (measured for a linear model, declared by a nonlinear one; that they hold is
    test_derivative_dependencies.py)."""
    md = _md(fmu)
    states = {v.derivative.name for v in md.modelVariables if v.derivative is not None}
    for unknown in md.outputs:
        names = {d.name for d in unknown.dependencies}
        kinds = {d.causality for d in unknown.dependencies if d.name not in states}
        assert kinds <= {"input"}, (unknown.variable.name, kinds)
        if fmu.stem not in LINEAR:
            assert states <= names, (unknown.variable.name, states - names)
    assert all(u.dependencies is not None for u in md.derivatives)


@pytest.mark.parametrize("solver", ["CVode", "Euler"])
@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_default_experiment_in_model_exchange(fmu, solver):
    md = _md(fmu)
    step = float(md.defaultExperiment.stepSize)
    result = simulate_fmu(fh.extracted(fmu), model_description=md, fmi_type="ModelExchange",
                          solver=solver, relative_tolerance=1e-8,
                          step_size=step / 10 if solver == "Euler" else None, output_interval=step)
    assert len(result) > 10
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name].astype(float))), f"{fmu.stem}.{name} not finite ({solver})"


@pytest.mark.parametrize("model", AGREEMENT)
def test_model_exchange_agrees_with_cosimulation(model):
    fmu = fh.fmu_of(model)
    md = _md(fmu)
    step = float(md.defaultExperiment.stepSize)
    me = simulate_fmu(fh.extracted(fmu), model_description=md, fmi_type="ModelExchange", solver="CVode",
                      relative_tolerance=1e-10, output_interval=step)
    cs = simulate_fmu(fh.extracted(fmu), model_description=md, fmi_type="CoSimulation", output_interval=step,
                      start_values={"solver": 2, "solver_tolerance": 1e-10})
    # At a time event fmpy records the point before and after the event; the later row is the
    # right limit, which is what Co-Simulation reports at a communication point on a kink.
    me = me[::-1]
    common, i_me, i_cs = np.intersect1d(np.round(me["time"], 9), np.round(cs["time"], 9), return_indices=True)
    assert len(common) > 100
    worst = {}
    for name in cs.dtype.names[1:]:
        a, b = me[name][i_me].astype(float), cs[name][i_cs].astype(float)
        worst[name] = float(np.max(np.abs(a - b)) / max(np.ptp(b), 1e-12))
    fh.report(f"test_model_exchange_agrees_with_cosimulation[{model}]",
              {n: (d, 1e-6, "of range") for n, d in worst.items()})
    bad = {n: d for n, d in worst.items() if d > 1e-6}
    assert not bad, bad


def test_readme_model_table_matches_the_model_descriptions():
    """The README's model table (its "Models" section) lists every FMU with the number of continuous
    states and event indicators of its modelDescription.xml, and both interfaces."""
    readme = (fh.REPO / "README.md").read_text()
    section = readme.split("## Models\n", 1)[1].split("\n## ", 1)[0]
    rows = {cells[0]: cells for cells in
            ([c.strip() for c in line.strip("|").split("|")] for line in section.splitlines()
             if line.startswith("| ") and not line.startswith("| FMU"))}
    assert set(rows) == {p.stem for p in FMUS}
    for fmu in FMUS:
        md = _md(fmu)
        _, _, states, indicators, interfaces = rows[fmu.stem]
        assert int(states) == len(md.derivatives), fmu.stem
        assert int(indicators) == md.numberOfEventIndicators, fmu.stem
        assert interfaces == "Co-Simulation + Model Exchange", fmu.stem
