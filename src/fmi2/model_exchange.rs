//! The Model Exchange mode of an instance: the master integrates the continuous states, the FMU
//! takes its discrete decisions in event mode.
//!
//! Discrete logic runs at the same instants as in Co-Simulation, by the same rules: at every model
//! breakpoint (kinks of built-in signals, sample instants, the end of a shift delay), a time event
//! (`nextEventTime`); and wherever an event indicator changes sign (a state event, `events.rs`),
//! which the importer locates with fmi2GetEventIndicators.

use super::instance::{Instance, Kind, Outcome, Phase, READABLE};
use crate::clock;
use crate::model::Model;

/// What fmi2NewDiscreteStates reports (the fields of fmi2EventInfo).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventInfo {
    pub values_of_continuous_states_changed: bool,
    pub next_event_time: Option<f64>,
}

/// Where fmi2GetDerivatives is allowed (FMI 2.0 §3.2.3; not in initialization mode, where the
/// states are not yet fixed).
const DERIVATIVES_READABLE: &[Phase] =
    &[Phase::EventMode, Phase::ContinuousTimeMode, Phase::Terminated, Phase::Error];

/// Where fmi2GetNominalsOfContinuousStates is allowed (FMI 2.0 §3.2.3): also right after
/// fmi2Instantiate, so that a master can set up its solver before initialization.
const NOMINALS_READABLE: &[Phase] =
    &[Phase::Instantiated, Phase::EventMode, Phase::ContinuousTimeMode, Phase::Terminated, Phase::Error];

impl<M: Model> Instance<M> {
    /// Rejects a Model Exchange call on a Co-Simulation instance, then checks the phase.
    fn require_model_exchange(&self, allowed: &[Phase]) -> Outcome {
        if self.kind != Kind::ModelExchange {
            return Err(
                "a Model Exchange function, but the instance was instantiated for Co-Simulation".into()
            );
        }
        self.require(allowed)
    }

    /// From continuous-time mode, or again in event mode (FMI 2.0 §3.2.3 allows both).
    pub fn enter_event_mode(&mut self) -> Outcome {
        self.require_model_exchange(&[Phase::EventMode, Phase::ContinuousTimeMode])?;
        self.data.phase = Phase::EventMode;
        self.data_changed();
        Ok(())
    }

    pub fn enter_continuous_time_mode(&mut self) -> Outcome {
        self.require_model_exchange(&[Phase::EventMode])?;
        self.data.phase = Phase::ContinuousTimeMode;
        self.data_changed();
        Ok(())
    }

    /// Runs the discrete logic if the current time is one of its instants (once per instant) or an
    /// event indicator changed sign since the last event or completed integrator step, and reports
    /// the next time event.
    pub fn new_discrete_states(&mut self) -> Outcome<EventInfo> {
        self.require_model_exchange(&[Phase::EventMode])?;
        let t = self.snap(self.data.time);
        let mut changed = false;
        let at_breakpoint = self.is_breakpoint(t);
        let time_event = at_breakpoint && !clock::same_instant(t, self.data.discrete_time);
        if time_event || self.indicators_crossed(clock::just_after(t)) {
            self.x_before_substep.copy_from_slice(&self.data.x);
            self.discrete_logic(t, at_breakpoint);
            changed = self.data.x != self.x_before_substep;
            if changed {
                self.event_with(|| format!("discrete event at t = {t} s changed the continuous states"));
            }
        } else {
            self.remember_indicators(clock::just_after(t));
        }
        Ok(EventInfo {
            values_of_continuous_states_changed: changed,
            next_event_time: self.next_event_time(t),
        })
    }

    /// The first discrete instant after `t`, if there is one.
    fn next_event_time(&self, t: f64) -> Option<f64> {
        Some(self.next_breakpoint(t)).filter(|next| next.is_finite())
    }

    pub fn set_time(&mut self, t: f64) -> Outcome {
        self.require_model_exchange(&[Phase::EventMode, Phase::ContinuousTimeMode])?;
        if !t.is_finite() {
            return Err(format!("time {t} is not finite"));
        }
        self.data.time = t;
        self.data.last_successful_time = t;
        self.states_changed();
        Ok(())
    }

    fn check_state_count(n: usize) -> Outcome {
        if n == M::STATES {
            Ok(())
        } else {
            Err(format!("nx = {n}, but {} has {} continuous states", M::IDENTIFIER, M::STATES))
        }
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Outcome {
        self.require_model_exchange(&[Phase::ContinuousTimeMode])?;
        Self::check_state_count(x.len())?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!("state {} = {} is not finite", M::STATE_VARIABLES[i].name, x[i]));
        }
        self.data.x.copy_from_slice(x);
        self.states_changed();
        Ok(())
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Outcome {
        self.require_model_exchange(READABLE)?;
        Self::check_state_count(x.len())?;
        self.refresh_derivatives()?;
        x.copy_from_slice(&self.data.x);
        Ok(())
    }

    /// The derivatives at the current time and state; a non-finite one is refused, naming it.
    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Outcome {
        self.require_model_exchange(DERIVATIVES_READABLE)?;
        Self::check_state_count(dx.len())?;
        self.refresh_derivatives()?;
        if let Some(i) = self.data.dx.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "{} is {} at t = {} s: a parameter, input or state lies outside what the model can represent",
                M::STATE_VARIABLES[i].derivative_name,
                self.data.dx[i],
                self.data.time
            ));
        }
        dx.copy_from_slice(&self.data.dx);
        Ok(())
    }

    /// Nominal magnitudes of the states (`StateVariable::nominal`), constant.
    pub fn get_nominals(&mut self, nominals: &mut [f64]) -> Outcome {
        self.require_model_exchange(NOMINALS_READABLE)?;
        Self::check_state_count(nominals.len())?;
        for (nominal, state) in nominals.iter_mut().zip(M::STATE_VARIABLES) {
            *nominal = state.nominal;
        }
        Ok(())
    }

    /// The event indicators at the current time and state; a non-finite one is refused.
    pub fn get_event_indicators(&mut self, indicators: &mut [f64]) -> Outcome {
        self.require_model_exchange(READABLE)?;
        if indicators.len() != M::EVENT_INDICATORS {
            return Err(format!(
                "ni = {}, but {} has {} event indicators",
                indicators.len(),
                M::IDENTIFIER,
                M::EVENT_INDICATORS
            ));
        }
        self.refresh()?;
        self.evaluate_indicators(self.evaluation_time());
        if let Some(i) = self.indicators_now.iter().position(|z| !z.is_finite()) {
            return Err(format!(
                "event indicator {i} is {} at t = {} s",
                self.indicators_now[i], self.data.time
            ));
        }
        indicators.copy_from_slice(&self.indicators_now);
        Ok(())
    }

    /// Whether an event indicator changed sign during the step just completed, which the importer
    /// did not locate (an importer without root finding): it must then enter event mode, where the
    /// change is handled. Otherwise the indicators now are the reference for the next step.
    pub fn completed_integrator_step(&mut self) -> Outcome<bool> {
        self.require_model_exchange(&[Phase::ContinuousTimeMode])?;
        self.data.model.completed_step(self.data.time, &self.data.x);
        self.data_changed();
        if self.indicators_crossed(self.evaluation_time()) {
            return Ok(true);
        }
        std::mem::swap(&mut self.indicators, &mut self.indicators_now);
        Ok(false)
    }
}
