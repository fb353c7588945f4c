//! Physics only, one file per model, and the registry of every FMU the project builds.

pub mod control;
pub mod handling;
pub mod held;
pub mod limits;
pub mod longitudinal;
pub mod powertrain;
pub mod ranges;
pub mod ride;
pub mod road;
pub mod tire;

use crate::fmi2::ModelInfo;
use crate::interface::Interface;
use crate::model::{Model, StateVariable};

/// One FMU of the project: its crate under fmu/ and its generated interface.
pub struct Entry {
    /// Name of the cdylib crate in fmu/ (the library is `lib<crate_name>.so`).
    pub crate_name: &'static str,
    /// The interface and its modelDescription.xml.
    pub build: fn() -> (Interface, String),
}

fn entry<M: Model>(crate_name: &'static str) -> Entry {
    fn build<M: Model>() -> (Interface, String) {
        let info = ModelInfo::<M>::new();
        let text = crate::description::model_description(&info.interface, info.guid);
        (info.interface, text)
    }
    Entry { crate_name, build: build::<M> }
}

/// The state-variable groups `groups` one after the other, as one array of `N` entries: how a model
/// whose state vector is made of shared groups (wheels, path, trip) declares `STATE_VARIABLES`.
/// Evaluated at compile time; a wrong `N` fails the build.
pub(crate) const fn join_states<const N: usize>(groups: &[&[StateVariable]]) -> [StateVariable; N] {
    const NONE: StateVariable = crate::state_variable!("", "", "", "");
    let mut joined = [NONE; N];
    let (mut group, mut next) = (0, 0);
    while group < groups.len() {
        let mut i = 0;
        while i < groups[group].len() {
            assert!(next < N, "the groups have more states than N");
            joined[next] = groups[group][i];
            i += 1;
            next += 1;
        }
        group += 1;
    }
    assert!(next == N, "the groups have fewer states than N");
    joined
}

/// The `Model` output methods of a model whose `outputs_at(t, x, derivatives)` (its own, or that of
/// the part at `self.$field…`) computes the outputs and, where `derivatives` is Some, writes dx/dt there
/// on the way.
macro_rules! outputs_with_derivatives {
    ($($field:ident).*) => {
        fn outputs(&mut self, t: f64, x: &[f64]) {
            self$(.$field)*.outputs_at(t, x, None);
        }

        fn outputs_and_derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> bool {
            self$(.$field)*.outputs_at(t, x, Some(dx));
            true
        }
    };
}
pub(crate) use outputs_with_derivatives;

/// Calls the macro `$callback` with every model of the project as `Type => "crate_name"` (the cdylib
/// crate under fmu/), in the order the documentation lists them: the one list that the registry and
/// the tests that need each model's type iterate. Adding a model = one line here.
#[macro_export]
macro_rules! for_each_model {
    ($callback:ident) => {
        $callback! {
            $crate::models::ride::QuarterCar1Dof => "quarter_car_1dof",
            $crate::models::ride::QuarterCar2Dof => "quarter_car_2dof",
            $crate::models::ride::BouncePitch2Dof => "bounce_pitch_2dof",
            $crate::models::ride::PitchPlane4Dof => "pitch_plane_4dof",
            $crate::models::ride::RollPlane4Dof => "roll_plane_4dof",
            $crate::models::ride::FullCar7Dof => "full_car_7dof",
            $crate::models::road::RoadProfile => "road_profile",
            $crate::models::handling::KinematicBicycle => "kinematic_bicycle",
            $crate::models::handling::Bicycle2Dof => "bicycle_2dof",
            $crate::models::handling::YawRoll3Dof => "yaw_roll_3dof",
            $crate::models::longitudinal::Longitudinal2Dof => "longitudinal_2dof",
            $crate::models::longitudinal::Vehicle7Dof => "vehicle_7dof",
            $crate::models::tire::TireLinear => "tire_linear",
            $crate::models::tire::TireDugoff => "tire_dugoff",
            $crate::models::tire::TireMagicFormula => "tire_magic_formula",
            $crate::models::tire::TireCalspan => "tire_calspan",
            $crate::models::tire::TireLookup => "tire_lookup",
            $crate::models::powertrain::Powertrain => "powertrain",
            $crate::models::control::AccController => "acc_controller",
            $crate::models::control::AccVehicle => "acc_vehicle",
        }
    };
}

/// Every FMU, in the order of [`for_each_model!`](crate::for_each_model).
pub fn registry() -> Vec<Entry> {
    macro_rules! entries {
        ($($model:ty => $crate_name:literal),+ $(,)?) => {
            vec![$(entry::<$model>($crate_name)),+]
        };
    }
    crate::for_each_model!(entries)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::instance::{read, Kind};
    use crate::fmi2::logger::Logger;
    use crate::fmi2::types::fmi2CallbackFunctions;
    use crate::fmi2::Instance;
    use crate::model::{Causality, Value};
    use crate::units::{self, BaseUnits};
    use std::ffi::CString;
    use std::sync::Arc;

    /// Checks `M::STATE_VARIABLES` against the model's table and its state vector; returns the
    /// identifier and the state variables.
    fn check_state_variables<M: Model>() -> (&'static str, &'static [StateVariable]) {
        let (id, states) = (M::IDENTIFIER, M::STATE_VARIABLES);
        assert_eq!(states.len(), M::STATES, "{id}: one state variable per state");
        let info = Arc::new(ModelInfo::<M>::new());
        let table = &info.interface;
        for (i, state) in states.iter().enumerate() {
            let context = format!("{id}.{}", state.name);
            assert!(states[..i].iter().all(|other| other.name != state.name), "{context}: name used twice");
            assert!(!state.description.is_empty(), "{context}: no description");
            assert_eq!(state.derivative_name, format!("der({})", state.name), "{context}");
            let derivative =
                table.value_reference(state.derivative_name).expect("the framework adds der(...)");
            assert_eq!(
                table.variables[derivative].derivative_of,
                table.value_reference(state.name),
                "{context}: der(...) must name its state and be the only variable of that name"
            );
            let unit = units::lookup(state.unit).unwrap_or_else(|| panic!("{context}: unit {}", state.unit));
            let rate = units::lookup(state.derivative_unit)
                .unwrap_or_else(|| panic!("{context}: unit {}", state.derivative_unit));
            assert_eq!(
                rate.base,
                BaseUnits { s: unit.base.s - 1, ..unit.base },
                "{context}: not unit per second"
            );
            if let Some(vr) = table.value_reference(state.name) {
                let spec = &table.variables[vr];
                assert!(
                    matches!(spec.causality, Causality::Output | Causality::Local)
                        && matches!(spec.start, Value::Real(_)),
                    "{context}: the table has a variable of this name that is not a Real output or local"
                );
                assert_eq!(spec.unit, Some(state.unit), "{context}: unit differs from the table's");
            }
        }

        if M::STATES == 0 {
            return (id, states);
        }
        // Run the default experiment a few communication steps, then move every state by a different
        // amount, so that a state variable naming the wrong x[i] reads a wrong value.
        let callbacks = fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        let logger = Logger::new(&callbacks, CString::new(id).unwrap(), false);
        let mut instance = Instance::new(Arc::clone(&info), Kind::CoSimulation, logger, None);
        let experiment = M::EXPERIMENT;
        instance.setup_experiment(None, experiment.start_time, None).unwrap();
        instance.enter_initialization_mode().unwrap();
        instance.exit_initialization_mode().unwrap();
        let mut t = experiment.start_time;
        for _ in 0..5 {
            instance.do_step(t, experiment.step_size).unwrap();
            t += experiment.step_size;
        }
        let mut snapshot = instance.get_state().unwrap();
        for (i, x) in snapshot.x.iter_mut().enumerate() {
            *x += 1e-3 * std::f64::consts::SQRT_2.powi(i as i32 + 1) * (1.0 + x.abs());
        }
        let x = snapshot.x.clone();
        for (i, a) in x.iter().enumerate() {
            assert!(x[..i].iter().all(|b| b != a), "{id}: two states have the same value {a}");
        }
        let t = snapshot.time.next_up();
        snapshot.model.outputs(t, &x);
        // The derivatives the outputs give on the way are those of `derivatives`, bit for bit.
        let (mut derivatives, mut with_outputs) = (vec![0.0; M::STATES], vec![f64::NAN; M::STATES]);
        snapshot.model.derivatives(t, &x, &mut derivatives);
        if snapshot.model.clone().outputs_and_derivatives(t, &x, &mut with_outputs) {
            let bits = |v: &[f64]| v.iter().map(|d| d.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&with_outputs), bits(&derivatives), "{id}: outputs_and_derivatives");
        }
        // x' = A x + g: the unforced derivatives are the derivatives less those at the zero state,
        // and where the forcing is held it reads the same at every time inside.
        let mut unforced = vec![f64::NAN; M::STATES];
        if snapshot.model.unforced_derivatives(&x, &mut unforced) {
            assert!(M::LINEAR, "{id}: unforced derivatives, but not LINEAR");
            let mut forcing = vec![0.0; M::STATES];
            snapshot.model.derivatives(t, &vec![0.0; M::STATES], &mut forcing);
            for i in 0..M::STATES {
                let expected = derivatives[i] - forcing[i];
                let scale = derivatives[i].abs().max(forcing[i].abs()).max(1.0);
                assert!((unforced[i] - expected).abs() <= 1e-12 * scale, "{id}: unforced dx[{i}]");
            }
            // Over the default experiment in 1 ms windows: where the forcing is held, the derivatives
            // at both ends of the window are the same bits (a window over the test road is not held).
            let (mut first, mut last) = (vec![0.0; M::STATES], vec![0.0; M::STATES]);
            let windows = ((experiment.stop_time - experiment.start_time) / 1e-3).round() as usize;
            for k in 0..windows {
                let start = experiment.start_time + k as f64 * 1e-3;
                let end = start + 1e-3;
                if snapshot.model.forcing_held(start, end) {
                    snapshot.model.derivatives(start.next_up(), &x, &mut first);
                    snapshot.model.derivatives(end.next_down(), &x, &mut last);
                    assert_eq!(
                        first, last,
                        "{id}: the forcing is held over ({start}, {end}) s, but it changes"
                    );
                }
            }
        }
        for (state, &value) in states.iter().zip(&x) {
            if let Some(vr) = table.value_reference(state.name) {
                let read = read(&info.access[vr], &table.variables[vr], &mut snapshot);
                assert_eq!(
                    read,
                    Value::Real(value),
                    "{id}.{}: reads {read:?}, the state is {value}",
                    state.name
                );
            }
        }
        (id, states)
    }

    /// Every model's state variables are its states in the order of x; those the table already has are
    /// its outputs or locals of the same value and unit; names are unique, units known and per second for
    /// the derivatives; a name means the same unit in every FMU.
    #[test]
    fn state_variables_are_the_states() {
        macro_rules! check_all {
            ($($model:ty => $crate_name:literal),+ $(,)?) => {
                [$(check_state_variables::<$model>()),+]
            };
        }
        let checked = crate::for_each_model!(check_all);
        let all: Vec<&StateVariable> = checked.iter().flat_map(|(_, states)| states.iter()).collect();
        for a in &all {
            for b in all.iter().filter(|b| b.name == a.name) {
                assert_eq!(
                    (a.unit, a.derivative_unit),
                    (b.unit, b.derivative_unit),
                    "{}: units differ",
                    a.name
                );
            }
        }
    }
}
