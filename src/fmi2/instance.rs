//! One FMU instance: the FMI 2.0 co-simulation state machine around a model, in safe Rust.
//!
//! Every method returns `Err(message)` for a call that is rejected; the C layer logs the message and
//! returns fmi2Error. A rejected call changes nothing, so the instance stays usable. Only a failed
//! integration (a non-finite state) moves the instance into the Error phase, from which fmi2Reset or
//! fmi2SetFMUstate recover.

use super::info::{RealSlot, NOT_INLINE};
use super::logger::{Category, Logger};
use super::read_plan::ReadPlan;
use super::steady::TickRun;
use super::ModelInfo;
use crate::clock::{self, Clock};
use crate::model::{Access, Causality, Model, Value, Variability, Variable, VariableSpec};
use crate::solver::{step_factor, stiff_substep_end, Dopri5, FirstStage, LinearRk4, Method, Rk4};
use std::cell::Cell;
use std::ffi::CString;
use std::path::PathBuf;
use std::sync::Arc;

/// Where an instance is in the FMI 2.0 co-simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    /// Model Exchange: discrete changes happen here (fmi2NewDiscreteStates).
    EventMode,
    /// Model Exchange: the master integrates the continuous states.
    ContinuousTimeMode,
    Fatal,
}

impl Phase {
    /// Every phase; the position is the phase's code in serialized FMU state.
    pub const ALL: [Phase; 9] = [
        Phase::Instantiated,
        Phase::InitializationMode,
        Phase::StepComplete,
        Phase::StepFailed,
        Phase::Terminated,
        Phase::Error,
        Phase::EventMode,
        Phase::ContinuousTimeMode,
        Phase::Fatal,
    ];
}

/// Phases in which variables can be read.
pub(super) const READABLE: &[Phase] = &[
    Phase::InitializationMode,
    Phase::StepComplete,
    Phase::StepFailed,
    Phase::Terminated,
    Phase::Error,
    Phase::EventMode,
    Phase::ContinuousTimeMode,
];

/// Phases that are not Fatal: after a fatal error only fmi2FreeInstance is allowed.
pub(super) const NOT_FATAL: &[Phase] = Phase::ALL.split_last().expect("phases").1;

/// Everything that makes up the FMU state: what fmi2GetFMUstate copies and serialization writes.
#[derive(Clone)]
pub struct Snapshot<M> {
    pub model: M,
    pub x: Vec<f64>,
    pub time: f64,
    pub phase: Phase,
    pub solver: Method,
    pub solver_max_step: f64,
    /// Relative tolerance of the error-controlled solver (fmi2SetupExperiment's tolerance replaces it).
    pub solver_tolerance: f64,
    pub last_successful_time: f64,
    pub terminated: bool,
    /// The last instant at which the discrete logic ran [s].
    pub discrete_time: f64,
    /// Derivatives of the states at `time`, read through the der(...) variables.
    pub dx: Vec<f64>,
}

impl<M: Model> Snapshot<M> {
    pub fn model_mut(&mut self) -> &mut M {
        &mut self.model
    }

    /// Variables every FMU has, appended after the model's own.
    pub fn framework_variables() -> Vec<Variable<Self>> {
        vec![
            Variable::parameter("solver", M::SOLVER, |s: &mut Self| &mut s.solver)
                .describe("Integrator inside fmi2DoStep: rk4 (fixed substeps, split where the model is stiff) or dopri5 (error-controlled substeps)"),
            Variable::parameter("solver_max_step", M::MAX_STEP, |s: &mut Self| &mut s.solver_max_step)
                .unit("s")
                .min(MIN_SOLVER_STEP)
                .describe("Substep clock: substeps end at every multiple of this (and at breakpoints and communication points), where discrete logic runs; at least 1e-6 s, and one fmi2DoStep takes at most 1e6 substeps"),
            Variable::parameter("solver_tolerance", M::SOLVER_TOLERANCE, |s: &mut Self| &mut s.solver_tolerance)
                .unit("1")
                .positive()
                .describe("Relative tolerance of dopri5 (absolute: 1e-3 times this); a tighter tolerance given to fmi2SetupExperiment replaces it (a looser one is ignored: set this parameter to loosen)"),
        ]
    }

    /// The state right after fmi2Instantiate: every variable at its start value.
    pub(super) fn at_start(info: &ModelInfo<M>) -> Self {
        Self::with_starts(info.interface.variables.iter().zip(&info.access))
    }

    /// Every variable of `table` at its start value.
    pub(super) fn with_starts<'a>(table: impl Iterator<Item = (&'a VariableSpec, &'a Access<Self>)>) -> Self
    where
        M: 'a,
    {
        let mut snapshot = Snapshot {
            model: M::default(),
            x: vec![0.0; M::STATES],
            time: 0.0,
            phase: Phase::Instantiated,
            solver: M::SOLVER,
            solver_max_step: M::MAX_STEP,
            solver_tolerance: M::SOLVER_TOLERANCE,
            last_successful_time: 0.0,
            terminated: false,
            discrete_time: 0.0,
            dx: vec![0.0; M::STATES],
        };
        for (spec, access) in table {
            write(access, &mut snapshot, &spec.start);
        }
        snapshot
    }
}

/// Reads a variable's value as a [`Value`].
pub fn read<M>(access: &Access<Snapshot<M>>, spec: &VariableSpec, s: &mut Snapshot<M>) -> Value {
    match access {
        Access::Real(f) => Value::Real(*f(s)),
        Access::Integer(f) => Value::Integer(*f(s)),
        Access::Boolean(f) => Value::Boolean(*f(s)),
        Access::String(f) => Value::String(f(s).clone()),
        Access::Enumeration(f) => match spec.start {
            Value::Enumeration { kind, .. } => Value::Enumeration { value: f(s).index(), kind },
            _ => Value::Integer(f(s).index()),
        },
    }
}

/// Writes a value of the variable's own type; false if the type does not match or the enumeration
/// index names no item.
pub fn write<M>(access: &Access<Snapshot<M>>, s: &mut Snapshot<M>, value: &Value) -> bool {
    match (access, value) {
        (Access::Real(f), Value::Real(v)) => *f(s) = *v,
        (Access::Integer(f), Value::Integer(v)) => *f(s) = *v,
        (Access::Boolean(f), Value::Boolean(v)) => *f(s) = *v,
        (Access::String(f), Value::String(v)) => v.clone_into(f(s)),
        (Access::Enumeration(f), Value::Enumeration { value, .. } | Value::Integer(value)) => {
            return f(s).set_index(*value)
        }
        _ => return false,
    }
    true
}

pub type Outcome<T = ()> = Result<T, String>;

/// `Model::next_breakpoint(after)` gave `answer`: the first breakpoint later than `after`. The same
/// answer holds for every later query time before it, as long as the model data is unchanged.
#[derive(Debug, Clone, Copy)]
struct BreakpointMemo {
    after: f64,
    answer: Option<f64>,
}

impl BreakpointMemo {
    fn answers(&self, after: f64) -> Option<Option<f64>> {
        (self.after <= after && self.answer.is_none_or(|b| after < b)).then_some(self.answer)
    }
}

/// `Instance::snap` gave `instant` for `time`; `instant` is its own snap.
#[derive(Debug, Clone, Copy)]
pub(super) struct SnapMemo {
    pub(super) time: f64,
    pub(super) instant: f64,
}

/// `count` is `Clock::count(time)` for the substep clock of `period`: the number of the last tick at
/// or before `time`. A pure function of the two, so it holds whatever else changes.
#[derive(Debug, Clone, Copy)]
pub(super) struct ClockCount {
    pub(super) time: f64,
    pub(super) period: f64,
    pub(super) count: i64,
}

/// The result of a step that did not fail: fmi2OK or fmi2Discard (stop time reached).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepResult {
    Complete,
    Discard,
}

/// The variable with value reference `vr`, and its index.
fn lookup<M>(info: &ModelInfo<M>, vr: u32) -> Outcome<(usize, &VariableSpec)> {
    let variables = &info.interface.variables;
    variables.get(vr as usize).map(|spec| (vr as usize, spec)).ok_or_else(|| {
        format!("unknown value reference {vr} (this FMU has 0..={})", variables.len().saturating_sub(1))
    })
}

/// The f64 at `offset` inside `data`.
fn inline_real<M>(data: &Snapshot<M>, offset: usize) -> f64 {
    debug_assert!(offset + std::mem::size_of::<f64>() <= std::mem::size_of::<Snapshot<M>>());
    // SAFETY: `offset` is a RealSlot::Inline of this model: the place of an f64 field of every
    // Snapshot<M> (found from a field-path accessor, see `real_slots`), so it is in bounds,
    // aligned and initialized, and the shared borrow keeps it from being written meanwhile.
    unsafe { std::ptr::from_ref(data).cast::<u8>().add(offset).cast::<f64>().read() }
}

/// A word whose sign bit is set exactly when `value` is not finite, so that the OR of the words
/// of many values tells whether all are finite without a branch per value: a value is NaN or
/// infinite exactly when its exponent bits are all ones, and then adding one unit of the
/// exponent's lowest bit to them carries into the sign bit.
fn finite_carry(value: f64) -> u64 {
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    const EXPONENT_UNIT: u64 = 1 << 52;
    (value.to_bits() & EXPONENT) + EXPONENT_UNIT
}

/// Whether the OR of [`finite_carry`] over some values says they are all finite.
fn finite_carries(carried: u64) -> bool {
    carried >> 63 == 0
}

/// A Real value about to be returned at time `t`: a non-finite one is refused, naming the variable.
fn finite(spec: &VariableSpec, value: f64, t: f64) -> Outcome<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!(
            "{} is {value} at t = {t} s: a parameter or input lies outside what the model can represent",
            spec.name
        ))
    }
}

/// The interface an instance was created for (fmi2Instantiate's fmuType).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    CoSimulation,
    ModelExchange,
}

pub struct Instance<M: Model> {
    pub info: Arc<ModelInfo<M>>,
    pub kind: Kind,
    pub logger: Logger,
    resources: Option<PathBuf>,
    stop_time: Option<f64>,
    start_time: f64,
    pub data: Snapshot<M>,
    /// The outputs in `data.model` are those of the current time, state and inputs.
    outputs_valid: bool,
    /// The model's last answer to next_breakpoint, reused until the model data changes.
    breakpoints: Cell<Option<BreakpointMemo>>,
    /// The last answer of `snap`, reused until the model data changes: fmi2DoStep snaps the end of
    /// the step, and the outputs read after it are evaluated at that same instant.
    pub(super) snapped: Cell<Option<SnapMemo>>,
    /// The clock's count at the last snapped instant that is no breakpoint, for the next steady step
    /// (`steady.rs`); unlike the memos above it survives inputs set between steps.
    pub(super) counted: Cell<Option<ClockCount>>,
    /// `data.dx` holds the derivatives at the current state, evaluated at `derivatives_at` [s]
    /// (meaningful while `outputs_valid`).
    derivatives_valid: bool,
    derivatives_at: f64,
    /// Whether the next output evaluation also asks the model for the derivatives (for the next
    /// step's first stage), and whether the last one got them: a master that sets inputs between
    /// reading the outputs and the next step makes them useless, and then they are not asked for.
    offer_first_stage: bool,
    first_stage_offered: bool,
    pub(super) rk4: Rk4,
    /// RK4 substeps in closed form, for a linear model whose forcing is held.
    pub(super) linear_rk4: LinearRk4,
    pub(super) dopri5: Dopri5,
    pub(super) x_before_substep: Vec<f64>,
    pub(super) x_trial: Vec<f64>,
    /// The event indicators at the last accepted step or event: the reference for the next sign
    /// change (`events.rs`).
    pub(super) indicators: Vec<f64>,
    /// The event indicators at the point being checked.
    pub(super) indicators_now: Vec<f64>,
    /// While a sign change is located: the indicators at the ends of the bracket (those at an end
    /// that stays are halved, the Illinois rule).
    pub(super) indicators_before: Vec<f64>,
    pub(super) indicators_after: Vec<f64>,
    /// Keeps the strings returned by fmi2GetString alive until the next call.
    returned_strings: Vec<CString>,
    /// The list fmi2GetReal read last, as offsets (room for as many references as variables).
    read_plan: ReadPlan,
}

/// The most substeps (ticks of solver_max_step plus model breakpoints) one fmi2DoStep may take: a
/// longer step is refused, so every call returns within a bound the user can compute.
pub const MAX_SUBSTEPS_PER_STEP: f64 = 1e6;

/// The most state events located inside one substep. Beyond it (an indicator that chatters, as
/// non-physical parameters can make it) the substep runs to its end and the discrete logic runs
/// there, so that a step costs at most this many locations per substep.
pub const MAX_STATE_EVENTS_PER_SUBSTEP: usize = 8;

/// The most dopri5 trial steps in one substep: a bound on the time of a call where non-physical
/// parameters make the dynamics so stiff that the error control shrinks the steps without end.
pub const MAX_DOPRI5_TRIALS_PER_SUBSTEP: usize = 10_000;

/// Floor of solver_max_step [s].
pub const MIN_SOLVER_STEP: f64 = 1e-6;

/// Relative tolerance for matching the master's communication point with the instance time.
const TIME_TOLERANCE: f64 = 1e-9;

fn close_in_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= TIME_TOLERANCE * clock::scale(a, b)
}

impl<M: Model> Instance<M> {
    pub fn new(info: Arc<ModelInfo<M>>, kind: Kind, logger: Logger, resources: Option<PathBuf>) -> Self {
        let data = Snapshot::at_start(&info);
        Instance {
            kind,
            logger,
            resources,
            stop_time: None,
            start_time: 0.0,
            data,
            outputs_valid: false,
            breakpoints: Cell::new(None),
            snapped: Cell::new(None),
            counted: Cell::new(None),
            derivatives_valid: false,
            derivatives_at: f64::NAN,
            offer_first_stage: true,
            first_stage_offered: false,
            rk4: Rk4::new(M::STATES),
            linear_rk4: LinearRk4::new(if M::LINEAR { M::STATES } else { 0 }),
            dopri5: Dopri5::new(M::STATES),
            x_before_substep: vec![0.0; M::STATES],
            x_trial: vec![0.0; M::STATES],
            indicators: vec![0.0; M::EVENT_INDICATORS],
            indicators_now: vec![0.0; M::EVENT_INDICATORS],
            indicators_before: vec![0.0; M::EVENT_INDICATORS],
            indicators_after: vec![0.0; M::EVENT_INDICATORS],
            returned_strings: Vec::new(),
            read_plan: ReadPlan::with_capacity(info.interface.variables.len()),
            info,
        }
    }

    pub fn phase(&self) -> Phase {
        self.data.phase
    }

    /// Called whenever time, states, inputs, parameters or discrete state may have changed: outputs
    /// and breakpoints are derived afresh when next needed.
    pub(super) fn data_changed(&mut self) {
        self.states_changed();
        self.linear_rk4.forcing_changed();
        self.breakpoints.set(None);
        self.snapped.set(None);
    }

    /// Only the time or the continuous states changed: the outputs are stale, the breakpoints are
    /// not (they depend on parameters, inputs and discrete states alone).
    pub(super) fn states_changed(&mut self) {
        self.outputs_valid = false;
    }

    /// `Model::next_breakpoint(after)`, answered from the last query while the model is unchanged.
    pub(super) fn model_breakpoint(&self, after: f64) -> Option<f64> {
        if let Some(answer) = self.breakpoints.get().and_then(|memo| memo.answers(after)) {
            return answer;
        }
        let answer = self.data.model.next_breakpoint(after);
        self.breakpoints.set(Some(BreakpointMemo { after, answer }));
        answer
    }

    /// The stop time of fmi2SetupExperiment, if one was given.
    pub(super) fn stop_time(&self) -> Option<f64> {
        self.stop_time
    }

    pub fn set_fatal(&mut self) {
        self.data.phase = Phase::Fatal;
    }

    pub(super) fn event(&self, message: &str) {
        self.logger.log(Category::Events, message);
    }

    /// An event message built only if the Events category is logged (the hot path must not allocate).
    pub(super) fn event_with(&self, message: impl FnOnce() -> String) {
        if self.logger.is_enabled(Category::Events) {
            self.event(&message());
        }
    }

    /// Rejects the call unless the instance is in one of `allowed`.
    pub fn require(&self, allowed: &[Phase]) -> Outcome {
        if allowed.contains(&self.data.phase) {
            Ok(())
        } else {
            Err(format!("illegal call sequence: not allowed in phase {:?}", self.data.phase))
        }
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Outcome {
        self.require(&[Phase::Instantiated])?;
        if !start.is_finite() {
            return Err(format!("startTime {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!("stopTime {stop} must be finite and >= startTime {start}"));
            }
        }
        if let Some(tolerance) = tolerance {
            if !(tolerance.is_finite() && tolerance > 0.0) {
                return Err(format!("tolerance {tolerance} must be > 0"));
            }
            // A master's tolerance may tighten the model's own, never loosen it: a master that hands
            // its global default (often 1e-4) to every FMU would otherwise cost Vehicle7Dof, tuned
            // at 1e-11, most of its accuracy.
            let tolerance = tolerance.min(self.data.solver_tolerance);
            self.data.solver_tolerance = tolerance;
            self.event(&format!(
                "solver_tolerance is {tolerance} (used by solver = dopri5; a master's tolerance only tightens it)"
            ));
        }
        self.start_time = start;
        self.stop_time = stop;
        self.data.time = start;
        self.data.last_successful_time = start;
        self.data.discrete_time = start;
        Ok(())
    }

    /// Parameter checks, resources and derived parameters: run on entering and on leaving initialization.
    fn prepare(&mut self) -> Outcome {
        self.data.model.validate().map_err(|e| format!("invalid parameters: {e}"))?;
        self.data.model.load_resources(self.resources.as_deref())?;
        self.parameters_changed();
        self.data.model.initialize(&mut self.data.x);
        self.data_changed();
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.require(&[Phase::Instantiated])?;
        self.data.time = self.start_time;
        self.prepare()?;
        self.data.phase = Phase::InitializationMode;
        self.event("entered initialization mode");
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        self.require(&[Phase::InitializationMode])?;
        self.prepare()?;
        self.data.phase = match self.kind {
            Kind::CoSimulation => Phase::StepComplete,
            Kind::ModelExchange => Phase::EventMode,
        };
        self.data.discrete_time = self.data.time;
        self.remember_indicators(clock::just_after(self.data.time));
        self.refresh()?;
        self.event("initialization done");
        Ok(())
    }

    pub fn terminate(&mut self) -> Outcome {
        self.require(&[Phase::StepComplete, Phase::StepFailed, Phase::EventMode, Phase::ContinuousTimeMode])?;
        self.data.phase = Phase::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Outcome {
        self.require(NOT_FATAL)?;
        self.data = Snapshot::at_start(&self.info);
        self.linear_rk4.forget();
        self.stop_time = None;
        self.start_time = 0.0;
        self.data_changed();
        self.event("reset to start values");
        Ok(())
    }

    /// Derives what the parameters fix, in the model and in the closed-form RK4.
    fn parameters_changed(&mut self) {
        self.data.model.update_parameters();
        self.linear_rk4.forget();
    }

    /// Recomputes outputs after anything they depend on changed. Outputs are the values just after
    /// the communication point: at a kink of a built-in signal, its right limit.
    pub(super) fn refresh(&mut self) -> Outcome {
        if self.outputs_valid {
            return Ok(());
        }
        if self.data.phase == Phase::InitializationMode {
            // Parameters may still change in initialization mode: derive everything afresh.
            self.data.model.validate().map_err(|e| format!("invalid parameters: {e}"))?;
            self.data.model.update_parameters();
            self.data.model.initialize(&mut self.data.x);
        }
        let t = self.evaluation_time();
        if M::STATES > 0 && self.offer_first_stage {
            let model = &mut self.data.model;
            self.derivatives_valid = model.outputs_and_derivatives(t, &self.data.x, &mut self.data.dx);
            (self.derivatives_at, self.first_stage_offered) = (t, self.derivatives_valid);
        } else {
            // Without states there is no first stage to offer.
            self.data.model.outputs(t, &self.data.x);
            self.derivatives_valid = false;
        }
        self.outputs_valid = true;
        Ok(())
    }

    /// The time at which outputs and derivatives are evaluated: just after the current instant (the
    /// right limit at a kink), except in continuous-time mode before the event at a discrete instant
    /// has been handled, where the integrator approaches it from the left. That left limit lies more
    /// than the clock resolution before the instant, because models treat any time within it as the
    /// instant itself (`clock::same_instant`), so one ulp before would already read the right side.
    pub(super) fn evaluation_time(&self) -> f64 {
        let t = self.snap(self.data.time);
        if self.data.phase != Phase::ContinuousTimeMode || clock::same_instant(t, self.data.discrete_time) {
            clock::just_after(t)
        } else if self.is_breakpoint(t) {
            t - 2.0 * clock::resolution(t)
        } else {
            t
        }
    }

    /// The derivatives at the current state, for the der(...) variables and fmi2GetDerivatives.
    pub(super) fn refresh_derivatives(&mut self) -> Outcome {
        self.refresh()?;
        if !self.derivatives_valid {
            let t = self.evaluation_time();
            self.data.model.derivatives(t, &self.data.x, &mut self.data.dx);
            (self.derivatives_valid, self.derivatives_at) = (true, t);
        }
        Ok(())
    }

    fn spec(&self, vr: u32) -> Outcome<(usize, &VariableSpec)> {
        lookup(&self.info, vr)
    }

    fn check_type(spec: &VariableSpec, vr: u32, type_name: &str) -> Outcome {
        if spec.start.type_name() == type_name {
            Ok(())
        } else {
            Err(format!(
                "value reference {vr} ({}) is a {}, not a {type_name}",
                spec.name,
                spec.start.type_name()
            ))
        }
    }

    /// Reads values of one FMI type for the given value references.
    pub fn get(&mut self, vrs: &[u32], type_name: &str, mut out: impl FnMut(usize, Value)) -> Outcome {
        self.require(READABLE)?;
        for &vr in vrs {
            Self::check_type(self.spec(vr)?.1, vr, type_name)?;
        }
        self.refresh()?;
        for (i, &vr) in vrs.iter().enumerate() {
            let index = vr as usize;
            let spec = &self.info.interface.variables[index];
            if spec.derivative_of.is_some() {
                self.refresh_derivatives()?;
            }
            let spec = &self.info.interface.variables[index];
            let value = read(&self.info.access[index], spec, &mut self.data);
            if let Value::Real(v) = value {
                finite(spec, v, self.data.time)?;
            }
            out(i, value);
        }
        Ok(())
    }

    /// Fast path of fmi2GetReal: no Value boxing, inline fields read at their offset, and a list
    /// read before (the read plan) without looking its references up again. The derivatives are
    /// computed only if one is asked for: the first pass stops at the first `der(x)` while they are
    /// stale, and after computing them a second pass reads everything.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Outcome {
        self.require(READABLE)?;
        self.refresh()?;
        if let Some(offsets) = self.read_plan.offsets_of(vrs) {
            return Self::read_planned(&self.info, &self.data, offsets, vrs, values);
        }
        let outcome = match Self::read_reals(&self.info, &mut self.data, self.derivatives_valid, vrs, values)
        {
            Some(outcome) => outcome,
            None => {
                self.refresh_derivatives()?;
                // With the derivatives fresh, the pass runs to its end.
                Self::read_reals(&self.info, &mut self.data, true, vrs, values).unwrap_or(Ok(()))
            }
        };
        if outcome.is_ok() {
            self.read_plan.learn(vrs, &self.info.inline_offsets);
        }
        outcome
    }

    /// fmi2GetReal of a list the read plan has `offsets` for: every value inline.
    fn read_planned(
        info: &ModelInfo<M>,
        data: &Snapshot<M>,
        offsets: &[u32],
        vrs: &[u32],
        values: &mut [f64],
    ) -> Outcome {
        let count = offsets.len().min(values.len());
        let read = &mut values[..count];
        for (&offset, value) in offsets.iter().zip(read.iter_mut()) {
            *value = inline_real(data, offset as usize);
        }
        // Checked after, over contiguous values: a loop the compiler vectorizes.
        let carried = read.iter().fold(0, |carried, &value| carried | finite_carry(value));
        if finite_carries(carried) {
            return Ok(());
        }
        Self::first_not_finite(info, vrs, values, data.time).unwrap_or(Ok(()))
    }

    /// One pass of fmi2GetReal over `vrs`; None if it met a derivative while they are stale.
    /// Values are gathered first and checked for finiteness after, in a loop without branches.
    /// The table and the snapshot come as two arguments, so the compiler knows they do not alias.
    fn read_reals(
        info: &ModelInfo<M>,
        data: &mut Snapshot<M>,
        derivatives_fresh: bool,
        vrs: &[u32],
        values: &mut [f64],
    ) -> Option<Outcome> {
        let mut carried = 0;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            let offset = info.inline_offsets.get(vr as usize).copied().unwrap_or(NOT_INLINE);
            *value = if offset == NOT_INLINE {
                match Self::real_elsewhere(info, data, derivatives_fresh, vr) {
                    Ok(read) => read,
                    Err(stop) => return stop,
                }
            } else {
                inline_real(data, offset as usize)
            };
            carried |= finite_carry(*value);
        }
        if finite_carries(carried) {
            return Some(Ok(()));
        }
        Self::first_not_finite(info, vrs, values, data.time)
    }

    /// The refusal of the first of `vrs` whose value read is not finite.
    #[cold]
    fn first_not_finite(info: &ModelInfo<M>, vrs: &[u32], values: &[f64], t: f64) -> Option<Outcome> {
        let read = &values[..vrs.len().min(values.len())];
        let first_not_finite = vrs.iter().zip(read).find(|(_, value)| !value.is_finite());
        first_not_finite.map(|(&vr, &value)| Self::real_refusal(info, vr, Some(value), t))
    }

    /// A Real that [`ModelInfo::inline_offsets`] does not place: a state, a derivative or a computed
    /// accessor. Err is what [`Self::read_reals`] returns instead: None while the derivatives are
    /// stale, else the refusal of a variable that is not a Real.
    #[cold]
    fn real_elsewhere(
        info: &ModelInfo<M>,
        data: &mut Snapshot<M>,
        derivatives_fresh: bool,
        vr: u32,
    ) -> Result<f64, Option<Outcome>> {
        let index = vr as usize;
        match info.real_slots.get(index) {
            // Only an offset beyond u32, which no snapshot reaches, leaves the inline table.
            Some(&RealSlot::Inline(offset)) => Ok(inline_real(data, offset)),
            Some(&RealSlot::State(i)) => Ok(data.x[i]),
            Some(RealSlot::Derivative) if !derivatives_fresh => Err(None),
            Some(RealSlot::Derivative | RealSlot::Accessor) => match info.access.get(index) {
                Some(Access::Real(field)) => Ok(*field(data)),
                _ => Err(Some(Self::real_refusal(info, vr, None, data.time))),
            },
            _ => Err(Some(Self::real_refusal(info, vr, None, data.time))),
        }
    }

    /// Why fmi2GetReal cannot return variable `vr`, whose value is `read` if it is a Real.
    fn real_refusal(info: &ModelInfo<M>, vr: u32, read: Option<f64>, t: f64) -> Outcome {
        let (_, spec) = lookup(info, vr)?;
        match read {
            Some(read) => finite(spec, read, t).map(drop),
            None => Self::check_type(spec, vr, "Real"),
        }
    }

    /// Why this variable may not be set now, if it may not.
    fn settable(&self, spec: &VariableSpec) -> Outcome {
        let phase = self.data.phase;
        let before_steps = matches!(phase, Phase::Instantiated | Phase::InitializationMode);
        // Tunable parameters change between steps (co-simulation) or at events (model exchange).
        let between_steps = matches!(phase, Phase::StepComplete | Phase::EventMode);
        // In continuous-time mode only continuous Real inputs may change (FMI 2.0 §3.2.3): a discrete
        // input changes at an event.
        let continuous_input =
            spec.variability == Variability::Continuous && spec.start.type_name() == "Real";
        match spec.causality {
            Causality::Input if before_steps || between_steps => Ok(()),
            Causality::Input if phase == Phase::ContinuousTimeMode && continuous_input => Ok(()),
            Causality::Input if phase == Phase::ContinuousTimeMode => Err(format!(
                "illegal call sequence: {} is a discrete input; set it in event mode, not in continuous-time mode",
                spec.name
            )),
            Causality::Parameter if before_steps => Ok(()),
            Causality::Parameter if between_steps && spec.variability == Variability::Tunable => Ok(()),
            Causality::Parameter if between_steps => {
                Err(format!("{} is a fixed parameter: set it before fmi2ExitInitializationMode", spec.name))
            }
            Causality::Input | Causality::Parameter => {
                Err(format!("illegal call sequence: {} cannot be set in phase {phase:?}", spec.name))
            }
            other => Err(format!("{} is {other:?} and cannot be set", spec.name)),
        }
    }

    /// Sets values atomically: every value is checked first, and a rejected call changes nothing.
    pub fn set(&mut self, vrs: &[u32], type_name: &str, values: impl Fn(usize) -> Value) -> Outcome {
        self.require(&[
            Phase::Instantiated,
            Phase::InitializationMode,
            Phase::StepComplete,
            Phase::EventMode,
            Phase::ContinuousTimeMode,
        ])?;
        let mut tunable_changed = false;
        for (i, &vr) in vrs.iter().enumerate() {
            let (_, spec) = self.spec(vr)?;
            Self::check_type(spec, vr, type_name)?;
            self.settable(spec)?;
            let value = values(i);
            match (&value, &spec.start) {
                (Value::Real(v), _) => {
                    if let Some(problem) = spec.range.violation(*v) {
                        return Err(format!("{} = {v:?} rejected: {problem}", spec.name));
                    }
                }
                (Value::Integer(v), Value::Enumeration { kind, .. })
                    if !(1..=kind.items.len() as i32).contains(v) =>
                {
                    return Err(format!(
                        "{} = {v} rejected: {} has values 1..={}",
                        spec.name,
                        kind.name,
                        kind.items.len()
                    ));
                }
                _ => {}
            }
            tunable_changed |= spec.causality == Causality::Parameter
                && matches!(self.data.phase, Phase::StepComplete | Phase::EventMode);
        }
        let previous = tunable_changed.then(|| self.data.model.clone());
        for (i, &vr) in vrs.iter().enumerate() {
            write(&self.info.access[vr as usize], &mut self.data, &values(i));
        }
        if let Some(previous) = previous {
            if let Err(problem) = self.data.model.validate() {
                self.data.model = previous;
                return Err(format!("invalid parameters: {problem}; nothing was changed"));
            }
            self.parameters_changed();
            self.event("tunable parameters changed");
        }
        self.data_changed();
        Ok(())
    }

    /// Keeps the strings alive and hands out their pointers.
    pub fn hold_strings(&mut self, strings: Vec<CString>) -> &[CString] {
        self.returned_strings = strings;
        &self.returned_strings
    }

    /// Rejects a Co-Simulation call on a Model Exchange instance, then checks the phase.
    fn require_co_simulation(&self, allowed: &[Phase]) -> Outcome {
        if self.kind != Kind::CoSimulation {
            return Err(
                "a Co-Simulation function, but the instance was instantiated for Model Exchange".into()
            );
        }
        self.require(allowed)
    }

    pub fn do_step(&mut self, current: f64, h: f64) -> Outcome<StepResult> {
        self.require_co_simulation(&[Phase::StepComplete])?;
        let start = self.data.time;
        let steady = self.steady_step(current, h);
        let (end, result, at_breakpoint) = match steady {
            Some((snap, count, _)) => {
                self.snapped.set(Some(snap));
                if M::STATES > 0 {
                    self.counted.set(Some(count));
                }
                (snap.instant, StepResult::Complete, false)
            }
            None => self.step_end(current, h)?,
        };
        let input_event = self.input_event(start);
        if at_breakpoint {
            self.data.model.sample_inputs(start);
            self.data_changed();
        }
        let run = steady.filter(|_| !input_event).map(|(_, _, run)| run);
        self.integrate(start, end, run)?;
        self.data.time = end;
        self.data.last_successful_time = end;
        if result == StepResult::Discard {
            self.data.terminated = true;
            self.data.phase = Phase::StepFailed;
            self.logger
                .log(Category::Warning, &format!("stop time {end} reached inside the step; stopped there"));
        }
        Ok(result)
    }

    /// The end of a step from `current` over `h` that is not steady, how it ends, and whether its
    /// start is a model breakpoint; Err if the step cannot be taken.
    fn step_end(&self, current: f64, h: f64) -> Outcome<(f64, StepResult, bool)> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("communicationStepSize {h} must be > 0"));
        }
        if !(current.is_finite() && close_in_time(current, self.data.time)) {
            return Err(format!(
                "currentCommunicationPoint {current} is not the end of the previous step ({})",
                self.data.time
            ));
        }
        let start = self.data.time;
        // Queried in time order, so that one answer of the breakpoint memo serves the whole step.
        let at_breakpoint = self.is_breakpoint(start);
        let (end, result) = match self.stop_time {
            Some(stop) if current + h > stop && !clock::same_instant(current + h, stop) => {
                (stop, StepResult::Discard)
            }
            Some(stop) if clock::same_instant(current + h, stop) => (stop, StepResult::Complete),
            _ => (self.snap(current + h), StepResult::Complete),
        };
        self.check_step_bounds(start, end, h)?;
        Ok((end, result, at_breakpoint))
    }

    /// The clock on which substeps end and discrete logic runs: ticks at k * solver_max_step.
    pub(super) fn substep_clock(&self) -> Clock {
        Clock { origin: 0.0, period: self.data.solver_max_step }
    }

    /// `t` replaced by the model breakpoint or substep tick it is the same instant as, if any: a
    /// breakpoint before a tick, and a tick that is the same instant as a breakpoint by that
    /// breakpoint. So the instant found is its own snap, and one answer serves both.
    pub(super) fn snap(&self, t: f64) -> f64 {
        if let Some(memo) = self.snapped.get().filter(|memo| t == memo.time || t == memo.instant) {
            return memo.instant;
        }
        let (instant, count) = self.snap_afresh(t);
        self.snapped.set(Some(SnapMemo { time: t, instant }));
        if let Some(count) = count {
            self.counted.set(Some(ClockCount { time: instant, period: self.data.solver_max_step, count }));
        }
        instant
    }

    /// The snap of `t`, and the count of the substep clock there if it is no breakpoint.
    fn snap_afresh(&self, t: f64) -> (f64, Option<i64>) {
        // The one breakpoint that can be the same instant as `t` or as a tick that is.
        let breakpoint = self.breakpoint_near(t);
        let breakpoint_same_as = |instant: f64| breakpoint.filter(|&b| clock::same_instant(b, instant));
        if let Some(b) = breakpoint_same_as(t) {
            return (b, None);
        }
        if M::STATES == 0 {
            return (t, None);
        }
        let clock = self.substep_clock();
        let count = clock.count(t);
        let tick = clock.tick(count);
        if !clock::same_instant(t, tick) {
            return (t, Some(count));
        }
        breakpoint_same_as(tick).map_or((tick, Some(count)), |b| (b, None))
    }

    /// Whether `t` is a model breakpoint.
    pub(super) fn is_breakpoint(&self, t: f64) -> bool {
        self.breakpoint_at(t).is_some()
    }

    /// The model breakpoint that is the same instant as `t`, if any.
    fn breakpoint_at(&self, t: f64) -> Option<f64> {
        self.breakpoint_near(t).filter(|&b| clock::same_instant(b, t))
    }

    /// The first model breakpoint from two resolutions before `t` on.
    fn breakpoint_near(&self, t: f64) -> Option<f64> {
        self.model_breakpoint(t - 2.0 * clock::resolution(t))
    }

    /// Refuses a step whose substeps could not be counted or would take longer than the documented bound.
    fn check_step_bounds(&self, start: f64, end: f64, h: f64) -> Outcome {
        if end <= start {
            return Err(format!(
                "communicationStepSize {h} s does not advance the time {start} s (below its resolution)"
            ));
        }
        if M::STATES == 0 {
            return Ok(());
        }
        let max_step = self.data.solver_max_step;
        if clock::resolution(end) * 4.0 > max_step {
            return Err(format!(
                "at t = {end} s the time resolution ({:e} s) no longer resolves solver_max_step = {max_step} s",
                clock::resolution(end)
            ));
        }
        // ceil(q) > N exactly when q > N for a whole N; ceil (a libm call) only for the message.
        if (end - start) / max_step > MAX_SUBSTEPS_PER_STEP {
            let substeps = ((end - start) / max_step).ceil();
            return Err(format!(
                "communicationStepSize {h} s needs {substeps:e} substeps of solver_max_step = {max_step} s; \
                 at most {MAX_SUBSTEPS_PER_STEP:e} per fmi2DoStep: use shorter communication steps or a longer solver_max_step"
            ));
        }
        Ok(())
    }

    /// The first model breakpoint after `t` that is not the same instant as `t`.
    pub(super) fn next_breakpoint(&self, t: f64) -> f64 {
        let after = t + clock::resolution(t);
        self.model_breakpoint(after).filter(|&b| b > t && !clock::same_instant(b, t)).unwrap_or(f64::INFINITY)
    }

    /// Integrates from `start` to `end` in substeps that end at every tick of the substep clock, every
    /// model breakpoint, every sign change of an event indicator and at `end`; the model's discrete
    /// logic runs at the breakpoints and sign changes.
    /// Models without continuous states skip the ticks and only visit their breakpoints.
    /// A steady step passes its substep ends in `run`: they hold until the discrete logic runs.
    fn integrate(&mut self, start: f64, end: f64, mut run: Option<TickRun>) -> Outcome {
        // Whether the outputs were read at this point with nothing changed since (`states_changed`
        // forgets it): then the first substep may take its first stage from them.
        let outputs_read = self.outputs_valid;
        self.states_changed();
        if M::STATES == 0 && run.is_some() {
            // Without states and with no breakpoint before the end, nothing happens until then.
            return Ok(());
        }
        let clock = self.substep_clock();
        let mut t = start;
        let mut visited = 0.0;
        // State events located in the substep that ends at `substep_end`.
        let (mut substep_end, mut located) = (f64::NAN, 0);
        while t < end {
            // On a run no breakpoint lies before the end: infinity gives the same substep.
            let planned = run.as_mut().and_then(|run| run.tick_after::<M>(t, &clock));
            let (tick, breakpoint) = match planned {
                Some(tick) => (tick, f64::INFINITY),
                None => {
                    let tick = if M::STATES > 0 { clock.next_after(t) } else { f64::INFINITY };
                    (tick, self.next_breakpoint(t))
                }
            };
            let instant = tick.min(breakpoint);
            let next = if instant >= end || clock::same_instant(instant, end) { end } else { instant };
            if next != substep_end {
                (substep_end, located) = (next, 0);
            }
            let next = self.stiff_substep_end(t, next);
            // (No time is the same instant as infinity, "no breakpoint": asked first, as the cheaper.)
            let discrete = breakpoint != f64::INFINITY && clock::same_instant(next, breakpoint);
            if next <= t {
                return self.stalled(t);
            }
            visited += 1.0;
            if visited > MAX_SUBSTEPS_PER_STEP {
                return self.too_many_substeps(t);
            }
            let locate = located < MAX_STATE_EVENTS_PER_SUBSTEP;
            let first_of_step = (t == start).then_some(outputs_read);
            let crossing =
                if M::STATES > 0 { self.integrate_substep(t, next, locate, first_of_step)? } else { None };
            if M::STATES > 0 {
                self.data.model.completed_step(crossing.unwrap_or(next), &self.data.x);
            }
            if let Some(at) = crossing.filter(|&at| !clock::same_instant(at, next)) {
                located += 1;
                if located == MAX_STATE_EVENTS_PER_SUBSTEP {
                    self.chattering(t, next);
                }
                self.discrete_logic(at, false);
                self.state_event(at);
                (t, run) = (at, None);
                continue;
            }
            // A crossing within the resolution of `next` is `next` (the state differs by < 1e-12 s).
            if discrete || crossing.is_some() {
                self.discrete_logic(next, discrete && next < end);
                run = None;
            }
            t = next;
        }
        Ok(())
    }

    /// For the first substep of a step from `start` that evaluates its stages: whether `data.dx`
    /// holds its first stage, the derivatives that the outputs read at this point (`outputs_read`)
    /// computed on the way. Decides whether the next output evaluation offers them again.
    fn first_stage_known(&mut self, start: f64, outputs_read: bool) -> bool {
        let known = outputs_read && self.derivatives_valid && self.derivatives_at == clock::just_after(start);
        if self.first_stage_offered {
            // Offered: offered again if they served this step.
            (self.offer_first_stage, self.first_stage_offered) = (known, false);
        } else if outputs_read {
            // Read without them, and nothing changed since: they would have served.
            self.offer_first_stage = true;
        }
        known
    }

    /// For the first substep of a step that needs no stages (RK4 in closed form): the outputs' next
    /// evaluation does not offer their derivatives.
    fn first_stage_unused(&mut self) {
        (self.offer_first_stage, self.first_stage_offered) = (false, false);
    }

    // The messages of `integrate`, out of line: their formatting would otherwise be set up before
    // its loop on every step.

    #[cold]
    #[inline(never)]
    fn stalled(&mut self, t: f64) -> Outcome {
        self.fail_at(t, format!("the substep at t = {t} s does not advance the time"))
    }

    #[cold]
    #[inline(never)]
    fn too_many_substeps(&mut self, t: f64) -> Outcome {
        self.fail_at(
            t,
            format!("more than {MAX_SUBSTEPS_PER_STEP:e} substeps and breakpoints in one fmi2DoStep"),
        )
    }

    #[cold]
    #[inline(never)]
    fn chattering(&self, t: f64, next: f64) {
        self.logger.log(
            Category::Warning,
            &format!(
                "{MAX_STATE_EVENTS_PER_SUBSTEP} state events between {t} s and {next} s (chattering): the discrete logic runs at {next} s for the rest of this substep"
            ),
        );
    }

    #[inline(never)]
    fn state_event(&self, at: f64) {
        self.event_with(|| format!("state event at t = {at} s"));
    }

    /// The end of an RK4 substep from `t` towards `next` that resolves the model's stiffness at `t`.
    /// dopri5 controls its own steps: the model is not asked.
    fn stiff_substep_end(&self, t: f64, next: f64) -> f64 {
        if self.data.solver != Method::Rk4 {
            return next;
        }
        let rate = self.data.model.stiffness(t, &self.data.x[..M::STATES]);
        rate.map_or(next, |rate| stiff_substep_end(t, next, rate))
    }

    /// One substep (no longer than solver_max_step, without a breakpoint inside) with the chosen
    /// method; it ends early at the first sign change of an event indicator, whose time it returns.
    /// With `locate` false a sign change is not located: the substep ends at `end` as a crossing.
    /// `first_of_step`: Some for the first substep of a step, with whether the outputs were read
    /// at its start (see `first_stage_known`).
    fn integrate_substep(
        &mut self,
        start: f64,
        end: f64,
        locate: bool,
        first_of_step: Option<bool>,
    ) -> Outcome<Option<f64>> {
        match self.data.solver {
            Method::Rk4 => {
                self.x_before_substep[..M::STATES].copy_from_slice(&self.data.x[..M::STATES]);
                if self.closed_form_substep(start, end) {
                    if first_of_step.is_some() {
                        self.first_stage_unused();
                    }
                } else {
                    let known = first_of_step.is_some_and(|read| self.first_stage_known(start, read));
                    let model = &self.data.model;
                    let x = &mut self.data.x[..M::STATES];
                    let first_stage = Self::first_stage(known, &self.data.dx);
                    self.rk4.step(|t, x, dx| model.derivatives(t, x, dx), start, end - start, x, first_stage);
                }
                self.check_finite(start, end)?;
                Ok(self.locate_crossing(start, end, locate))
            }
            Method::Dopri5 => {
                let known = first_of_step.is_some_and(|read| self.first_stage_known(start, read));
                self.dopri5_substep(start, end, locate, known)
            }
        }
    }

    /// An RK4 substep of one solver_max_step of a linear model whose forcing is held, in closed
    /// form (`solver::LinearRk4`); false if it is none, and the state is untouched.
    fn closed_form_substep(&mut self, start: f64, end: f64) -> bool {
        let model = &self.data.model;
        let period = self.data.solver_max_step;
        M::LINEAR
            && model.forcing_held(start, end)
            && clock::same_instant(start + period, end)
            && self.linear_rk4.step(
                period,
                &mut self.data.x[..M::STATES],
                |x, dx| model.unforced_derivatives(x, dx),
                |zero, forcing| model.derivatives(clock::just_after(start), zero, forcing),
            )
    }

    /// The first stage of a substep: `dx` if it holds it, else evaluated.
    fn first_stage(known: bool, dx: &[f64]) -> FirstStage<'_> {
        if known {
            FirstStage::Given(dx)
        } else {
            FirstStage::Evaluate
        }
    }

    /// Error-controlled Dormand–Prince trials over one substep, starting with the whole substep, so
    /// that the result depends only on the FMU state; each accepted trial is checked for a crossing.
    /// The first trial's first stage is `data.dx` with `first_stage_known`; a rejected trial's holds
    /// for the next, which starts from the same point.
    #[inline(never)]
    fn dopri5_substep(
        &mut self,
        start: f64,
        end: f64,
        locate: bool,
        first_stage_known: bool,
    ) -> Outcome<Option<f64>> {
        // Whether the next trial's first stage is `data.dx`, or the last trial's.
        let (mut given, mut kept) = (first_stage_known, false);
        let mut t = start;
        let mut dt = end - start;
        // A sign change seen but not located: handled at the substep's end.
        let mut unlocated = false;
        let mut trials = 0;
        while t < end {
            trials += 1;
            if trials > MAX_DOPRI5_TRIALS_PER_SUBSTEP {
                return self
                    .fail_at(
                        t,
                        format!(
                            "dopri5 needed more than {MAX_DOPRI5_TRIALS_PER_SUBSTEP} steps between {start} s and {end} s \
                             (too stiff at solver_tolerance = {:e}: check the parameters, or use solver = rk4 with a shorter solver_max_step)",
                            self.data.solver_tolerance
                        ),
                    )
                    .map(|()| None);
            }
            let last = dt >= end - t;
            let t_next = if last { end } else { t + dt };
            let model = &self.data.model;
            let first_stage = if kept { FirstStage::Kept } else { Self::first_stage(given, &self.data.dx) };
            let error = self.dopri5.try_step(
                |t, x, dx| model.derivatives(t, x, dx),
                (t, &self.data.x),
                first_stage,
                t_next - t,
                &mut self.x_trial,
                self.data.solver_tolerance,
            );
            let tried = t_next - t;
            (given, kept) = (false, error > 1.0);
            if error <= 1.0 {
                self.x_before_substep.copy_from_slice(&self.data.x);
                self.data.x.copy_from_slice(&self.x_trial);
                self.check_finite(t, t_next)?;
                match self.locate_crossing(t, t_next, locate) {
                    Some(crossing) if locate => return Ok(Some(crossing)),
                    Some(_) => unlocated = true,
                    None => {}
                }
                t = t_next;
            } else if tried <= 1e-12 * t.abs().max(1.0) {
                return self
                    .fail_at(t, format!("dopri5 step size fell to {tried:e} s (non-finite or too stiff)"))
                    .map(|()| None);
            }
            dt = (tried * step_factor(error)).min(end - start);
        }
        Ok(unlocated.then_some(end))
    }

    /// After a substep from `t` to `t_next`: a non-finite state is an error (the state before the
    /// substep is kept).
    fn check_finite(&mut self, t: f64, t_next: f64) -> Outcome {
        let carried = self.data.x[..M::STATES].iter().fold(0, |carried, &v| carried | finite_carry(v));
        if finite_carries(carried) {
            Ok(())
        } else {
            self.state_not_finite(t, t_next)
        }
    }

    #[cold]
    #[inline(never)]
    fn state_not_finite(&mut self, t: f64, t_next: f64) -> Outcome {
        let i = self.data.x.iter().position(|v| !v.is_finite()).unwrap_or_default();
        self.data.x.copy_from_slice(&self.x_before_substep);
        self.fail_at(t, format!("state {i} became non-finite before t = {t_next} s"))
    }

    /// Stops a failed integration at `t` with the state there: the Error phase, from which
    /// fmi2Reset or fmi2SetFMUstate recover.
    pub(super) fn fail_at(&mut self, t: f64, problem: String) -> Outcome {
        self.data.time = t;
        self.data.last_successful_time = t;
        self.data.phase = Phase::Error;
        Err(format!("{problem}; the state at t = {t} s is kept"))
    }

    fn require_status_phase(&self) -> Outcome {
        self.require_co_simulation(&[Phase::StepComplete, Phase::StepFailed, Phase::Terminated, Phase::Error])
    }

    pub fn last_successful_time(&self) -> Outcome<f64> {
        self.require_status_phase()?;
        Ok(self.data.last_successful_time)
    }

    pub fn terminated(&self) -> Outcome<bool> {
        self.require_status_phase()?;
        Ok(self.data.terminated)
    }

    pub fn get_state(&self) -> Outcome<Snapshot<M>> {
        self.require(NOT_FATAL)?;
        Ok(self.data.clone())
    }

    /// A snapshot from serialized bytes, with resources and derived parameters rebuilt from the
    /// parameters the bytes hold (the instance may never have been initialized).
    pub fn deserialize_state(&self, bytes: &[u8]) -> Outcome<Snapshot<M>> {
        let mut snapshot = super::serial::deserialize(&self.info, &self.data, bytes)?;
        snapshot.model.load_resources(self.resources.as_deref())?;
        snapshot.model.update_parameters();
        Ok(snapshot)
    }

    /// Restores a snapshot; one taken in a phase of the other interface (a Co-Simulation step or a
    /// Model Exchange mode) would leave no legal call, so it is refused.
    pub fn set_state(&mut self, snapshot: &Snapshot<M>) -> Outcome {
        self.require(NOT_FATAL)?;
        let model_exchange_phase = matches!(snapshot.phase, Phase::EventMode | Phase::ContinuousTimeMode);
        let co_simulation_phase = matches!(snapshot.phase, Phase::StepComplete | Phase::StepFailed);
        if (self.kind == Kind::CoSimulation && model_exchange_phase)
            || (self.kind == Kind::ModelExchange && co_simulation_phase)
        {
            return Err(format!(
                "the FMU state is in phase {:?}, which a {:?} instance does not have",
                snapshot.phase, self.kind
            ));
        }
        self.data.clone_from(snapshot);
        self.linear_rk4.forget();
        self.data_changed();
        self.remember_indicators(clock::just_after(self.data.time));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::types::fmi2CallbackFunctions;
    use crate::model::{Experiment, StateVariable};

    /// The integer test agrees with f64::is_finite at the edges of every class (largest finite,
    /// smallest subnormal, signed zeros and infinities, NaNs with payloads), alone and among others.
    #[test]
    fn all_finite_is_is_finite_over_every_value() {
        let all_finite =
            |values: &[f64]| finite_carries(values.iter().fold(0, |any, &v| any | finite_carry(v)));
        let edges = [
            0.0,
            -0.0,
            f64::MIN_POSITIVE,
            f64::from_bits(1),
            -f64::from_bits(1),
            f64::MAX,
            f64::MIN,
            1.5,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
            f64::from_bits(0x7ff0_0000_0000_0001),
            f64::from_bits(0xfff8_0000_dead_beef),
        ];
        assert!(all_finite(&[]));
        for &v in &edges {
            assert_eq!(all_finite(&[v]), v.is_finite(), "{v:e} ({:#x})", v.to_bits());
            let mut many = vec![1.0; 9];
            many[4] = v;
            assert_eq!(all_finite(&many), v.is_finite(), "{v:e} among others");
        }
    }

    /// x' = rate · x from x(0) = 1, and an output `scaled` = scale · x that a large scale overflows
    /// once x > 1; it reports the stiffness its parameter `stiffness` gives.
    #[derive(Debug, Clone, Default)]
    struct Growth {
        rate: f64,
        stiffness: f64,
        scale: f64,
        scaled: f64,
        /// A breakpoint [s] if positive.
        breakpoint: f64,
        /// An input that nothing reads: setting it is what a master's fmi2SetReal between steps does.
        unread: f64,
        /// Calls of discrete_update: at the breakpoint (the model has no event indicators).
        discrete_updates: i32,
        /// Calls of derivatives.
        evaluations: Cell<u32>,
    }

    impl Model for Growth {
        const IDENTIFIER: &'static str = "Growth";
        const DESCRIPTION: &'static str = "x' = x";
        const DOCUMENTATION: &'static str = "";
        const PARAMETER_SOURCE: &'static str = "";
        const STATES: usize = 1;
        const STATE_VARIABLES: &'static [StateVariable] = &[crate::state_variable!("x", "m", "m/s", "")];
        const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 };

        fn variables() -> Vec<Variable<Self>> {
            vec![
                Variable::parameter("rate", 1.0, |m: &mut Growth| &mut m.rate),
                Variable::parameter("stiffness", 0.0, |m: &mut Growth| &mut m.stiffness),
                Variable::parameter("scale", 1.0, |m: &mut Growth| &mut m.scale),
                Variable::parameter("breakpoint", 0.0, |m: &mut Growth| &mut m.breakpoint),
                Variable::input("unread", 0.0, |m: &mut Growth| &mut m.unread),
                Variable::output("scaled", |m: &mut Growth| &mut m.scaled),
                Variable::local("discrete_updates", |m: &mut Growth| &mut m.discrete_updates),
            ]
        }

        fn initialize(&mut self, x: &mut [f64]) {
            x[0] = 1.0;
        }

        fn derivatives(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
            self.evaluations.set(self.evaluations.get() + 1);
            dx[0] = self.rate * x[0];
        }

        fn stiffness(&self, _t: f64, _x: &[f64]) -> Option<f64> {
            Some(self.stiffness)
        }

        fn next_breakpoint(&self, t: f64) -> Option<f64> {
            (self.breakpoint > t).then_some(self.breakpoint)
        }

        fn outputs(&mut self, _t: f64, x: &[f64]) {
            self.scaled = self.scale * x[0];
        }

        fn outputs_and_derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> bool {
            self.outputs(t, x);
            dx[0] = self.rate * x[0];
            true
        }

        fn discrete_update(&mut self, _t: f64, _x: &mut [f64]) {
            self.discrete_updates += 1;
        }
    }

    /// The derivatives that the outputs read after a step give on the way are the next step's first
    /// stage: RK4 evaluates the model 3 times per substep instead of 4 (dopri5 6 instead of 7), with
    /// the same states bit for bit as an instance whose outputs are never read. An input set between
    /// the reading and the step makes that step evaluate its first stage, and the next one too: the
    /// offer is withdrawn once it was wasted, and renewed after a reading that nothing changed.
    #[test]
    fn outputs_read_after_a_step_give_the_next_first_stage() {
        for (solver, evaluations_per_step) in [(1, 4), (2, 7)] {
            let parameters = [("rate", -3.0)];
            let (mut reading, vr) = initialized_with(&parameters);
            let (mut blind, _) = initialized_with(&parameters);
            for instance in [&mut reading, &mut blind] {
                instance.data.solver = if solver == 1 { Method::Rk4 } else { Method::Dopri5 };
            }
            let mut t = 0.0;
            for step in 0..20 {
                let (input_set, input_set_before) = (step % 5 == 4, step % 5 == 0);
                if input_set {
                    reading.set(&[vr("unread")], "Real", |_| Value::Real(1.0)).unwrap();
                }
                let before = reading.data.model.evaluations.get();
                reading.do_step(t, 1e-3).unwrap();
                blind.do_step(t, 1e-3).unwrap();
                let evaluations = reading.data.model.evaluations.get() - before;
                // Step 0 starts at what Growth calls a breakpoint (it answers 0 before t = 0), where the
                // inputs are sampled anew, which wastes the offer of the outputs read at initialization.
                if step > 1 {
                    let expected = evaluations_per_step - u32::from(!input_set && !input_set_before);
                    assert_eq!(evaluations, expected, "solver {solver}, step {step}");
                }
                let mut read = [0.0];
                reading.get_real(&[vr("scaled")], &mut read).unwrap();
                assert_eq!(reading.data.x[0].to_bits(), blind.data.x[0].to_bits(), "step {step}");
                t += 1e-3;
            }
            assert!((reading.data.x[0] - (-3.0 * t).exp()).abs() < 1e-12);
        }
    }

    /// Model Exchange: fmi2GetDerivatives takes the derivatives that the outputs computed on the way,
    /// without evaluating the model's `derivatives` a second time, and they are x' = rate · x.
    #[test]
    fn model_exchange_derivatives_come_with_the_outputs() {
        let (mut me, _) = initialized_as::<Growth>(Kind::ModelExchange, &[("rate", -3.0)], None);
        me.enter_continuous_time_mode().unwrap();
        for (i, x) in [0.5, 2.0, -1.0].into_iter().enumerate() {
            me.set_time(0.1 * (i + 1) as f64).unwrap();
            me.set_continuous_states(&[x]).unwrap();
            let before = me.data.model.evaluations.get();
            let mut dx = [0.0];
            me.get_derivatives(&mut dx).unwrap();
            assert_eq!(dx[0], -3.0 * x);
            assert_eq!(me.data.model.evaluations.get(), before, "at x = {x}");
        }
    }

    fn initialized(scale: f64) -> (Instance<Growth>, impl Fn(&str) -> u32) {
        initialized_with(&[("scale", scale)])
    }

    fn initialized_with(parameters: &[(&str, f64)]) -> (Instance<Growth>, impl Fn(&str) -> u32) {
        initialized_until(parameters, None)
    }

    fn initialized_until<T: Model>(
        parameters: &[(&str, f64)],
        stop: Option<f64>,
    ) -> (Instance<T>, impl Fn(&str) -> u32) {
        initialized_as(Kind::CoSimulation, parameters, stop)
    }

    fn initialized_as<T: Model>(
        kind: Kind,
        parameters: &[(&str, f64)],
        stop: Option<f64>,
    ) -> (Instance<T>, impl Fn(&str) -> u32) {
        let info = Arc::new(ModelInfo::<T>::new());
        let names: Vec<&'static str> = info.interface.variables.iter().map(|v| v.name).collect();
        let reference = move |name: &str| names.iter().position(|n| *n == name).unwrap() as u32;
        let callbacks = fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        let logger = Logger::new(&callbacks, c"test".into(), false);
        let mut instance = Instance::new(info, kind, logger, None);
        for &(name, value) in parameters {
            instance.set(&[reference(name)], "Real", |_| Value::Real(value)).unwrap();
        }
        instance.setup_experiment(None, 0.0, stop).unwrap();
        instance.enter_initialization_mode().unwrap();
        instance.exit_initialization_mode().unwrap();
        (instance, reference)
    }

    /// Outputs and derivatives in one call, in either order: the derivatives are computed for the
    /// second pass. Expected values from the model's equations: der(x) = x, scaled = 2 x, and
    /// x(0.1) = e^0.1 (the closed form of x' = x; RK4's error at these substeps is far below 1e-6).
    #[test]
    fn get_real_reads_outputs_and_derivatives_together() {
        let (mut instance, vr) = initialized(2.0);
        instance.do_step(0.0, 0.1).unwrap();
        let mut values = [0.0; 3];
        instance.get_real(&[vr("scaled"), vr("der(x)"), vr("x")], &mut values).unwrap();
        assert!((values[2] - 0.1f64.exp()).abs() < 1e-6, "{values:?}");
        assert!(values[0] == 2.0 * values[2] && values[1] == values[2], "{values:?}");
        instance.do_step(0.1, 0.1).unwrap();
        instance.get_real(&[vr("der(x)"), vr("scaled")], &mut values[..2]).unwrap();
        assert_eq!(values[1], 2.0 * values[0]);
    }

    /// A non-finite output is refused with its name (scale = f64::MAX times x(0.1) = e^0.1 > 1
    /// overflows); an unknown reference and a non-Real are refused.
    #[test]
    fn get_real_refuses_what_it_cannot_return() {
        let (mut instance, vr) = initialized(f64::MAX);
        let mut values = [0.0; 2];
        instance.get_real(&[vr("x")], &mut values[..1]).unwrap();
        instance.do_step(0.0, 0.1).unwrap();
        let error = instance.get_real(&[vr("x"), vr("scaled")], &mut values).unwrap_err();
        assert!(error.starts_with("scaled is inf at t = 0.1 s"), "{error}");
        let error = instance.get_real(&[vr("x"), 9999], &mut values).unwrap_err();
        assert!(error.contains("9999"), "{error}");
        let solver = vr("solver");
        let error = instance.get_real(&[solver], &mut values[..1]).unwrap_err();
        assert!(error.contains("not a Real"), "{error}");
    }

    /// A list read again (through the read plan) gives the values of now, and refuses a non-finite
    /// one by name: scaled = f64::MAX times x, x(0) = 1 and x(0.1) = e^0.1 > 1.
    #[test]
    fn get_real_reads_a_list_again_at_its_offsets() {
        let (mut instance, vr) = initialized(f64::MAX);
        let mut value = [0.0];
        for _ in 0..2 {
            instance.get_real(&[vr("scaled")], &mut value).unwrap();
            assert_eq!(value, [f64::MAX]);
        }
        instance.do_step(0.0, 0.1).unwrap();
        let error = instance.get_real(&[vr("scaled")], &mut value).unwrap_err();
        assert!(error.starts_with("scaled is inf at t = 0.1 s"), "{error}");
    }

    /// A model without states whose discrete logic runs at `breakpoint` (if positive); its output
    /// `evaluated_at` is the time its outputs were evaluated at; `unread` is an input nothing reads.
    #[derive(Debug, Clone, Default)]
    struct Sampled {
        breakpoint: f64,
        unread: f64,
        evaluated_at: f64,
        discrete_updates: i32,
    }

    impl Model for Sampled {
        const IDENTIFIER: &'static str = "Sampled";
        const DESCRIPTION: &'static str = "discrete logic at a breakpoint";
        const DOCUMENTATION: &'static str = "";
        const PARAMETER_SOURCE: &'static str = "";
        const STATES: usize = 0;
        const STATE_VARIABLES: &'static [StateVariable] = &[];
        const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 };

        fn variables() -> Vec<Variable<Self>> {
            vec![
                Variable::parameter("breakpoint", 0.0, |m: &mut Sampled| &mut m.breakpoint),
                Variable::input("unread", 0.0, |m: &mut Sampled| &mut m.unread),
                Variable::output("evaluated_at", |m: &mut Sampled| &mut m.evaluated_at),
                Variable::local("discrete_updates", |m: &mut Sampled| &mut m.discrete_updates),
            ]
        }

        fn derivatives(&self, _t: f64, _x: &[f64], _dx: &mut [f64]) {}

        fn next_breakpoint(&self, t: f64) -> Option<f64> {
            (self.breakpoint > t).then_some(self.breakpoint)
        }

        fn outputs(&mut self, t: f64, _x: &[f64]) {
            self.evaluated_at = t;
        }

        fn discrete_update(&mut self, _t: f64, _x: &mut [f64]) {
            self.discrete_updates += 1;
        }
    }

    /// Steps of `h` from 0 (communication points multiples of h, or `accumulated` sums of it, ulps
    /// off) until the stop time 0.2 s, through the steady path and through the general path, which
    /// is the reference: the memos the steady path needs are forgotten before each of its steps.
    /// Every other step sets the input `unread` first on both, as a master's fmi2SetReal would.
    /// Times, states, the output `output` as read after each step, the discrete updates (`updates`)
    /// and the step results must agree bit for bit, the output must be its closed form at the
    /// step's end (`closed_form(time, output)`), the discrete logic must run once (at the model's
    /// breakpoint, 50.5 ms, off the substep clock), and where `mostly_steady` the steady path must
    /// be taken for most steps.
    fn assert_steady_steps_are_general<T: Model>(
        parameters: &[(&str, f64)],
        output: &str,
        closed_form: fn(f64, f64) -> bool,
        updates: fn(&T) -> i32,
        cases: &[(f64, bool, bool)],
    ) {
        for &(h, accumulated, mostly_steady) in cases {
            let (mut steady, vr) = initialized_until::<T>(parameters, Some(0.2));
            let (mut general, _) = initialized_until::<T>(parameters, Some(0.2));
            let (mut current, mut steps, mut taken) = (0.0, 0u32, 0u32);
            loop {
                if steps % 2 == 1 {
                    for instance in [&mut steady, &mut general] {
                        instance.set(&[vr("unread")], "Real", |_| Value::Real(f64::from(steps))).unwrap();
                    }
                }
                taken += u32::from(steady.steady_step(current, h).is_some());
                general.counted.set(None);
                general.data_changed();
                let result = steady.do_step(current, h);
                assert_eq!(result, general.do_step(current, h), "h = {h} at {current}");
                let bits = |instance: &mut Instance<T>| {
                    let mut read = [0.0];
                    instance.get_real(&[vr(output)], &mut read).unwrap();
                    let data = &instance.data;
                    (
                        data.time.to_bits(),
                        data.x.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                        read[0].to_bits(),
                    )
                };
                let (time, _, read) = bits(&mut steady);
                let (time, read) = (f64::from_bits(time), f64::from_bits(read));
                assert!(closed_form(time, read), "h = {h}: {output} = {read} at {time}");
                assert_eq!(bits(&mut steady), bits(&mut general), "h = {h} at {current}");
                let (a, b) = (updates(&steady.data.model), updates(&general.data.model));
                assert_eq!(a, b, "h = {h} at {current}");
                steps += 1;
                if result != Ok(StepResult::Complete) {
                    break;
                }
                current = if accumulated { current + h } else { f64::from(steps) * h };
            }
            assert_eq!(updates(&steady.data.model), 1, "h = {h}: the breakpoint");
            assert!(!mostly_steady || 2 * taken > steps, "h = {h}: {taken} of {steps} steps steady");
        }
    }

    /// The steady path (`steady.rs`) is the general path for a model with states, for steps that
    /// are whole multiples of solver_max_step (1 ms), below it and in between; it must be taken
    /// for most steps where the step is a multiple of the clock's period or below it. Closed form:
    /// x' = x from 1 gives scaled = x = e^t (RK4 at substeps ≤ 1 ms is within 1e-12 of it over 0.2 s).
    #[test]
    fn steady_steps_are_the_general_steps() {
        assert_steady_steps_are_general::<Growth>(
            &[("breakpoint", 0.0505), ("solver_max_step", 1e-3)],
            "scaled",
            |t, scaled| (scaled - t.exp()).abs() <= 1e-12 * t.exp(),
            |m| m.discrete_updates,
            &[
                (1e-3, false, true),
                (1e-3, true, true),
                (1e-2, false, true),
                (1e-2, true, true),
                (3e-4, false, true),
                (1.5e-3, false, false),
                (0.03, false, false),
            ],
        );
    }

    /// The same for a model without states, which has no substep clock: every step away from the
    /// breakpoint and the stop time is steady, and skips the substep loop. Closed form: outputs are
    /// evaluated just after the step's end (the right limit, `Instance::evaluation_time`).
    #[test]
    fn steady_steps_without_states_are_the_general_steps() {
        let cases = [1e-3, 3e-4, 1.5e-3, 1e-2, 0.03].map(|h| [(h, false, true), (h, true, true)]);
        assert_steady_steps_are_general::<Sampled>(
            &[("breakpoint", 0.0505)],
            "evaluated_at",
            |t, evaluated_at| evaluated_at == t.next_up(),
            |m| m.discrete_updates,
            cases.as_flattened(),
        );
    }

    /// Without a breakpoint ahead ("none" is an infinite time) no substep end is a discrete instant.
    #[test]
    fn substeps_without_breakpoints_run_no_discrete_logic() {
        let (mut instance, _) = initialized(1.0);
        for k in 0..10 {
            instance.do_step(f64::from(k) * 0.1, 0.1).unwrap();
        }
        assert_eq!(instance.data.model.discrete_updates, 0);
    }

    /// x' = −10⁴ x over 10 ms in 1 ms substeps: RK4's amplification at λh = −10 is
    /// 1 − 10 + 50 − 166.7 + 416.7 ≈ 291 per substep (the closed form decays as e^(−10⁴ t)). With the
    /// rate reported as the stiffness each substep is split into ⌈10 / STIFF_RATE_STEP⌉ parts,
    /// whose amplification lies in (0, 1): x decays at every step.
    #[test]
    fn a_reported_stiffness_splits_rk4_substeps() {
        let final_x = |stiffness: f64| {
            let (mut instance, vr) = initialized_with(&[("rate", -1e4), ("stiffness", stiffness)]);
            let mut x = [1.0];
            for k in 0..10 {
                let before = x[0];
                instance.do_step(f64::from(k) * 1e-3, 1e-3).unwrap();
                instance.get_real(&[vr("x")], &mut x).unwrap();
                assert!(stiffness == 0.0 || (0.0 < x[0] && x[0] < before), "{x:?} after {before}");
            }
            x[0]
        };
        assert!(final_x(0.0) > 1e20, "RK4 at λh = -10 is unstable");
        let split = final_x(1e4);
        assert!(0.0 < split && split < 1e-30, "{split}");
    }
}
