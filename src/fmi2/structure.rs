//! The exact dependencies of derivatives on states and inputs: declared by a nonlinear model
//! (`Model::DERIVATIVE_DEPENDENCIES`), or, with those of the outputs, measured for a model whose
//! equations are affine in both (`Model::LINEAR`): each state and each Real input is perturbed once
//! from a base point, and every derivative and output that changes depends on it. For an affine map
//! that is exact: a non-zero coefficient always changes the value, a zero one never does. Structure
//! must hold for every parameter set, so a Real parameter that starts at 0 (a tire damping, an
//! anti-roll bar) is given a generic non-zero value first: a coefficient it scales is not zero then.

use super::instance::{read, Snapshot};
use crate::model::{Access, Causality, Model, Reads, Value, Variable};

/// Sets the dependencies of the derivatives in `table`, whose state variables are `states` (value
/// references, in state order), from the names in `declared` (one union of groups per state). A
/// name that is neither a state nor a Real input is a defect of the model's declaration.
pub fn declare<M: Model>(table: &mut [Variable<Snapshot<M>>], states: &[usize], declared: &[Reads]) {
    assert_eq!(declared.len(), states.len(), "one dependency list per state");
    for (i, names) in declared.iter().enumerate() {
        let mut on_states = Vec::new();
        let mut on_inputs = Vec::new();
        for &name in names.iter().flat_map(|group| group.iter()) {
            let vr = table.iter().position(|v| v.spec.name == name);
            match vr {
                Some(vr) if states.contains(&vr) => on_states.push(vr),
                Some(vr)
                    if table[vr].spec.causality == Causality::Input
                        && matches!(table[vr].access, Access::Real(_)) =>
                {
                    on_inputs.push(name)
                }
                _ => panic!("derivative {i} depends on `{name}`, which is neither a state nor a Real input"),
            }
        }
        let derivative = table.iter().position(|v| v.spec.derivative_of == Some(states[i])).expect("der(x)");
        on_states.sort_unstable();
        on_states.dedup();
        on_inputs.sort_unstable();
        on_inputs.dedup();
        table[derivative].spec.state_dependencies = Some(on_states);
        table[derivative].spec.dependencies = on_inputs;
    }
}

/// What one evaluation gives: the derivatives, then every Real output.
fn evaluate<M: Model>(table: &[Variable<Snapshot<M>>], outputs: &[usize], s: &mut Snapshot<M>) -> Vec<f64> {
    let mut values = vec![0.0; M::STATES];
    s.model.derivatives(0.0, &s.x, &mut values);
    s.model.outputs(0.0, &s.x);
    for &vr in outputs {
        if let Value::Real(v) = read(&table[vr].access, &table[vr].spec, s) {
            values.push(v);
        }
    }
    values
}

/// Fills `state_dependencies` (and, for derivatives, the input `dependencies`) of every derivative
/// and Real output in `table`, whose state variables are `states` (value references, in state order).
pub fn measure<M: Model>(table: &mut [Variable<Snapshot<M>>], states: &[usize]) {
    let outputs: Vec<usize> = (0..table.len())
        .filter(|&vr| {
            table[vr].spec.causality == Causality::Output && matches!(table[vr].access, Access::Real(_))
        })
        .collect();
    let inputs: Vec<usize> = (0..table.len())
        .filter(|&vr| {
            table[vr].spec.causality == Causality::Input && matches!(table[vr].access, Access::Real(_))
        })
        .collect();
    let mut base = Snapshot::<M>::with_starts(table.iter().map(|v| (&v.spec, &v.access)));
    for (k, v) in table.iter().enumerate() {
        if let (Causality::Parameter, Value::Real(start), Access::Real(f)) =
            (v.spec.causality, &v.spec.start, &v.access)
        {
            if *start == 0.0 {
                *f(&mut base) = (0.3 + 0.01 * k as f64).min(v.spec.range.max.unwrap_or(f64::INFINITY));
            }
        }
    }
    base.model.update_parameters();
    base.model.initialize(&mut base.x);
    // A base point away from equilibrium, each state and input at its own value.
    for (j, x) in base.x.iter_mut().enumerate() {
        *x = 0.01 * (1.0 + 0.37 * j as f64);
    }
    for (k, &vr) in inputs.iter().enumerate() {
        if let Access::Real(f) = &table[vr].access {
            *f(&mut base) += 0.02 * (1.0 + 0.41 * k as f64);
        }
    }
    let reference = evaluate(table, &outputs, &mut base.clone());
    let changed_by = |perturb: &dyn Fn(&mut Snapshot<M>)| {
        let mut s = base.clone();
        perturb(&mut s);
        let values = evaluate(table, &outputs, &mut s);
        values.iter().zip(&reference).map(|(a, b)| a != b).collect::<Vec<bool>>()
    };
    let by_state: Vec<Vec<bool>> = (0..M::STATES).map(|j| changed_by(&|s| s.x[j] += 1.0)).collect();
    let by_input: Vec<Vec<bool>> = inputs
        .iter()
        .map(|&vr| match &table[vr].access {
            Access::Real(f) => changed_by(&|s| *f(s) += 1.0),
            _ => unreachable!("Real inputs only"),
        })
        .collect();
    let derivatives: Vec<usize> = (0..M::STATES)
        .map(|i| {
            table.iter().position(|v| v.spec.derivative_of == Some(states[i])).expect("der(x) variables")
        })
        .collect();
    for (row, &vr) in derivatives.iter().chain(&outputs).enumerate() {
        let on_states = (0..M::STATES).filter(|&j| by_state[j][row]).map(|j| states[j]).collect();
        table[vr].spec.state_dependencies = Some(on_states);
        if row < M::STATES {
            table[vr].spec.dependencies =
                (0..inputs.len()).filter(|&k| by_input[k][row]).map(|k| table[inputs[k]].spec.name).collect();
        }
    }
}
