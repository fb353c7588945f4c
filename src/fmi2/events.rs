//! State events, one rule for both interfaces: the model's discrete logic runs wherever the sign
//! (-, 0 or +) of one of its event indicators changes (`Model::event_indicators`).
//!
//! Co-Simulation checks the indicators after every accepted integration step and locates the first
//! sign change on the step to the clock resolution (regula falsi with bisection as its safeguard),
//! integrating again from its start; the step then ends there and `discrete_update` runs. Model
//! Exchange hands the indicators to the importer's root finder; fmi2NewDiscreteStates sees the change against the indicators remembered
//! at the last event or completed integrator step and runs the same `discrete_update`. Inputs set
//! between steps can change a sign too: Co-Simulation checks at the start of each fmi2DoStep.

use super::instance::Instance;
use crate::clock;
use crate::model::Model;
use crate::solver::{FirstStage, Method};

/// The sign class of an indicator: -1, 0 or +1 (NaN, which no model should produce, counts as 0).
fn sign(z: f64) -> i8 {
    if z > 0.0 {
        1
    } else if z < 0.0 {
        -1
    } else {
        0
    }
}

/// Whether any indicator changed its sign class from `before` to `after`.
pub fn crossed(before: &[f64], after: &[f64]) -> bool {
    before.iter().zip(after).any(|(&a, &b)| sign(a) != sign(b))
}

/// The earliest root, by linear interpolation between the values `low` at time `before` and `high`
/// at `after`, of the indicators whose sign class at `after` differs from `reference`'s; None if
/// no interpolation gives a time (non-finite values).
fn earliest_secant_root(
    (before, low): (f64, &[f64]),
    (after, high): (f64, &[f64]),
    reference: &[f64],
) -> Option<f64> {
    let mut earliest: Option<f64> = None;
    for ((&z_low, &z_high), &z_reference) in low.iter().zip(high).zip(reference) {
        if sign(z_high) == sign(z_reference) {
            continue;
        }
        let root = before + (after - before) * (z_low / (z_low - z_high));
        if root.is_finite() && earliest.is_none_or(|t| root < t) {
            earliest = Some(root);
        }
    }
    earliest
}

impl<M: Model> Instance<M> {
    /// The indicators at time `t` and the current state, in `indicators_now`.
    pub(super) fn evaluate_indicators(&mut self, t: f64) {
        self.data.model.event_indicators(t, &self.data.x, &mut self.indicators_now);
    }

    /// Remembers the indicators at `t` as the reference for the next sign change.
    pub(super) fn remember_indicators(&mut self, t: f64) {
        if M::EVENT_INDICATORS > 0 {
            self.data.model.event_indicators(t, &self.data.x, &mut self.indicators);
        }
    }

    /// The model's discrete logic at the instant `t` (a breakpoint or a sign change), in both
    /// interfaces: `discrete_update`, then, at a breakpoint whose inputs are set (`sample`),
    /// `sample_inputs`; the indicators just after `t` become the reference for the next change.
    pub(super) fn discrete_logic(&mut self, t: f64, sample: bool) {
        self.data.model.discrete_update(t, &mut self.data.x);
        if sample {
            self.data.model.sample_inputs(t);
        }
        self.data.discrete_time = t;
        self.data_changed();
        self.remember_indicators(clock::just_after(t));
    }

    /// Whether an indicator at `t` has a sign other than the remembered one.
    pub(super) fn indicators_crossed(&mut self, t: f64) -> bool {
        if M::EVENT_INDICATORS == 0 {
            return false;
        }
        self.evaluate_indicators(t);
        crossed(&self.indicators, &self.indicators_now)
    }

    /// Runs the discrete logic at `t` if inputs set since the last step changed an indicator's sign,
    /// and says whether it did; otherwise the indicators just evaluated become the reference.
    pub(super) fn input_event(&mut self, t: f64) -> bool {
        let crossed = self.indicators_crossed(clock::just_after(t));
        if crossed {
            self.discrete_logic(t, false);
            self.event_with(|| format!("state event at t = {t} s from changed inputs"));
        } else {
            std::mem::swap(&mut self.indicators, &mut self.indicators_now);
        }
        crossed
    }

    /// After an accepted step from `start` (state `x_before_substep`) to `end` (state `data.x`),
    /// inside one substep: if an indicator changed sign, the first time it did (with `locate`; else
    /// `end`), with `data.x` the state there (on the side past the crossing); otherwise None, and the
    /// indicators at `end` are remembered.
    pub(super) fn locate_crossing(&mut self, start: f64, end: f64, locate: bool) -> Option<f64> {
        if M::EVENT_INDICATORS == 0 {
            return None;
        }
        // Inside the substep, as the integrator evaluates it: just before its end.
        let inside = |t: f64| t.min(clock::just_before(end));
        if !self.indicators_crossed(inside(end)) {
            std::mem::swap(&mut self.indicators, &mut self.indicators_now);
            return None;
        }
        if !locate {
            return Some(end);
        }
        // Regula falsi with the Illinois rule (the value at an end that stays twice in a row is
        // halved), and a bisection after every interpolation that did not halve the bracket:
        // superlinear on the smooth indicators of an integration step, and at most twice the
        // trials of bisection where an indicator jumps.
        let (mut before, mut after) = (start, end);
        self.indicators_before.copy_from_slice(&self.indicators);
        self.indicators_after.copy_from_slice(&self.indicators_now);
        let mut last_interpolated_from = None;
        let mut last_moved_after = None;
        while after - before > clock::resolution(after) {
            let width = after - before;
            let bisect = last_interpolated_from.is_some_and(|last: f64| width > 0.5 * last);
            last_interpolated_from = (!bisect).then_some(width);
            let middle = if bisect {
                0.5 * (before + after)
            } else {
                let margin = 0.25 * clock::resolution(after);
                let secant = earliest_secant_root(
                    (before, &self.indicators_before),
                    (after, &self.indicators_after),
                    &self.indicators,
                );
                secant.map_or(0.5 * (before + after), |t| t.max(before + margin).min(after - margin))
            };
            self.step_from(start, middle);
            let moved_after = self.indicators_crossed(inside(middle));
            let (moved, stayed) = if moved_after {
                after = middle;
                (&mut self.indicators_after, &mut self.indicators_before)
            } else {
                before = middle;
                (&mut self.indicators_before, &mut self.indicators_after)
            };
            moved.copy_from_slice(&self.indicators_now);
            if last_moved_after == Some(moved_after) {
                stayed.iter_mut().for_each(|z| *z *= 0.5);
            }
            last_moved_after = Some(moved_after);
        }
        self.step_from(start, after);
        Some(after)
    }

    /// `data.x` integrated from `x_before_substep` at `start` to `t` in one step of the solver. The
    /// step just accepted started there too, so its first stage holds.
    fn step_from(&mut self, start: f64, t: f64) {
        let model = &self.data.model;
        let derivatives = |t: f64, x: &[f64], dx: &mut [f64]| model.derivatives(t, x, dx);
        match self.data.solver {
            Method::Rk4 => {
                let x = &mut self.data.x[..M::STATES];
                x.copy_from_slice(&self.x_before_substep[..M::STATES]);
                self.rk4.step(derivatives, start, t - start, x, FirstStage::Kept);
            }
            Method::Dopri5 => {
                let tolerance = self.data.solver_tolerance;
                self.dopri5.try_step(
                    derivatives,
                    (start, &self.x_before_substep),
                    FirstStage::Kept,
                    t - start,
                    &mut self.x_trial,
                    tolerance,
                );
                self.data.x.copy_from_slice(&self.x_trial);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::earliest_secant_root;

    /// Linear interpolation of each changed indicator between (1, z_low) and (2, z_high), by hand:
    /// 1 → −1 has its root at 1.5, −3 → 1 at 1 + 3/4, 0 → 2 at the start; an indicator that keeps its
    /// sign class is skipped, and a NaN gives no time.
    #[test]
    fn secant_root_is_the_earliest_over_the_changed_indicators() {
        let root = |low: &[f64], high: &[f64], reference: &[f64]| {
            earliest_secant_root((1.0, low), (2.0, high), reference)
        };
        assert_eq!(root(&[1.0, -3.0, 5.0], &[-1.0, 1.0, 4.0], &[1.0, -3.0, 5.0]), Some(1.5));
        assert_eq!(root(&[1.0, -3.0], &[2.0, 1.0], &[1.0, -3.0]), Some(1.75));
        assert_eq!(root(&[1.0, 0.0], &[-1.0, 2.0], &[1.0, 0.0]), Some(1.0));
        assert_eq!(root(&[1.0, 2.0], &[3.0, 4.0], &[1.0, 2.0]), None);
        assert_eq!(root(&[f64::NAN], &[-1.0], &[1.0]), None);
    }
}
