//! The complete interface of one FMU: the model's variable table plus the variables the framework adds.
//! The XML writer, the documentation, the command line and the FMI runtime all read it from here;
//! it depends on none of them.

use crate::model::{Causality, Experiment, Value, VariableSpec};
use crate::units;

/// Log categories offered to masters (fmi2SetDebugLogging), in the order of the runtime's categories.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Mode changes, parameter updates and discrete events"),
    ("logStatusWarning", "Warnings"),
    ("logStatusError", "Errors: rejected calls and values, failed steps"),
    ("logStatusFatal", "Fatal errors: a panic caught at the C boundary"),
    ("logAll", "Every call"),
];

/// What an FMU exposes, independent of the model's Rust type.
#[derive(Debug, Clone)]
pub struct Interface {
    pub identifier: &'static str,
    pub description: &'static str,
    pub documentation: &'static str,
    pub parameter_source: &'static str,
    pub experiment: Experiment,
    pub resources: &'static [(&'static str, &'static [u8])],
    /// Number of continuous states.
    pub states: usize,
    /// Number of event indicators (`Model::EVENT_INDICATORS`).
    pub event_indicators: usize,
    /// In value-reference order: the value reference of `variables[i]` is `i`.
    pub variables: Vec<VariableSpec>,
}

impl Interface {
    /// Value reference (= position) of the variable with this name.
    pub fn value_reference(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }

    /// Every rule a table must satisfy; a broken table is a programming error caught by the tests.
    pub fn check(&self) -> Result<(), String> {
        for (i, var) in self.variables.iter().enumerate() {
            let context = format!("{}.{}", self.identifier, var.name);
            if self.variables[..i].iter().any(|other| other.name == var.name) {
                return Err(format!("{context}: name used twice"));
            }
            if var.description.is_empty() {
                return Err(format!("{context}: no description"));
            }
            if let Some(unit) = var.unit {
                let known =
                    units::lookup(unit).ok_or(format!("{context}: unit {unit} is not in units.rs"))?;
                if let Some(display) = var.display_unit {
                    if !known.display.iter().any(|d| d.name == display) {
                        return Err(format!("{context}: {display} is not a display unit of {unit}"));
                    }
                }
            } else if matches!(var.start, Value::Real(_)) {
                return Err(format!("{context}: a Real needs a unit (\"1\" when dimensionless)"));
            }
            if let Value::Real(start) = var.start {
                if var.has_start() {
                    if let Some(problem) = var.range.violation(start) {
                        return Err(format!("{context}: start value {start} {problem}"));
                    }
                }
            }
            if let Some(state) = var.derivative_of {
                let ok = self.variables.get(state).is_some_and(|s| {
                    matches!(s.start, Value::Real(_))
                        && s.variability == crate::model::Variability::Continuous
                });
                if !ok {
                    return Err(format!("{context}: derivative of {state}, which is no continuous Real"));
                }
            }
            for input in &var.dependencies {
                let ok = self.variables.iter().any(|v| v.name == *input && v.causality == Causality::Input);
                let unknown = var.causality == Causality::Output || var.derivative_of.is_some();
                if !unknown || !ok {
                    return Err(format!(
                        "{context}: dependency {input} is not an input of an output or a derivative"
                    ));
                }
            }
        }
        let derivatives = self.variables.iter().filter(|v| v.derivative_of.is_some()).count();
        if derivatives != self.states {
            return Err(format!(
                "{}: {derivatives} state variables for {} continuous states (Model::STATE_VARIABLES)",
                self.identifier, self.states
            ));
        }
        Ok(())
    }
}
