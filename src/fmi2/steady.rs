//! The steady step: a co-simulation step from where the last one ended, with no model breakpoint
//! and no stop time near, that either ends at a tick of the substep clock a whole number of periods
//! on or before the next tick. Its end and its substep ends then follow from the count of the clock
//! at its start, and only the first breakpoint is asked for. `fmi2DoStep` takes this path for
//! nearly every step of a fixed-step master whose step is a multiple of solver_max_step or below it,
//! inputs set between steps or not; any other step takes the general one (`Instance::step_end`),
//! which reaches the same ends.

use super::instance::{ClockCount, Instance, SnapMemo, MAX_SUBSTEPS_PER_STEP};
use crate::clock::{self, Clock};
use crate::model::Model;

/// The substep ends of a steady step: tick `next` of the substep clock follows time `at`. Valid
/// while the discrete logic has not run, as no model breakpoint lies before the step's end.
#[derive(Debug, Clone, Copy)]
pub(super) struct TickRun {
    at: f64,
    next: i64,
}

impl TickRun {
    /// The tick after `t` if `t` is where the run stands (for a model without states, which has
    /// no ticks, infinity).
    pub(super) fn tick_after<M: Model>(&mut self, t: f64, clock: &Clock) -> Option<f64> {
        if t != self.at {
            return None;
        }
        let tick = if M::STATES > 0 { clock.tick(self.next) } else { f64::INFINITY };
        (self.at, self.next) = (tick, self.next + 1);
        Some(tick)
    }
}

impl<M: Model> Instance<M> {
    /// If the step from `current` over `h` is steady: the snap of its end (what the general path
    /// would remember, `instant` is the end), the clock's count there, and its substep ends. It asks
    /// for the first breakpoint as the general path would first do.
    pub(super) fn steady_step(&self, current: f64, h: f64) -> Option<(SnapMemo, ClockCount, TickRun)> {
        let start = self.data.time;
        // The same instant: stricter than the general path's tolerance for the communication point.
        let from_start = current == start || clock::same_instant(current, start);
        if !(from_start && h > 0.0 && h.is_finite() && start >= 0.0) {
            return None;
        }
        let requested = current + h;
        let period = self.data.solver_max_step;
        let (end, count, next) = if M::STATES > 0 {
            let counted = self.counted.get().filter(|c| c.time == start && c.period == period)?;
            let (end, count) = self.steady_end(start, requested, h, counted.count)?;
            (end, count, counted.count + 1)
        } else {
            (requested > start).then_some((requested, 0, 0))?
        };
        let stop_near =
            self.stop_time().is_some_and(|stop| requested > stop || clock::same_instant(requested, stop));
        if stop_near {
            return None;
        }
        // The general path's first query; its later ones in this step would get the same answer from
        // the memo, which no breakpoint before two resolutions past the end (so none the same
        // instant as the end either) leaves unused.
        let breakpoint = self.model_breakpoint(start - 2.0 * clock::resolution(start));
        if breakpoint.is_some_and(|b| b <= end + 2.0 * clock::resolution(end)) {
            return None;
        }
        let counted = ClockCount { time: end, period, count };
        Some((SnapMemo { time: requested, instant: end }, counted, TickRun { at: start, next }))
    }

    /// For a model with states: the end of a step from `start`, which is counted as tick `from` of
    /// the substep clock, to `requested` over `h`, and the count there, if it is found without
    /// counting: the end is the same instant as the tick that `h` in whole periods leads to (the
    /// end is that tick), or the next tick is not reached (the end is `requested`).
    fn steady_end(&self, start: f64, requested: f64, h: f64, from: i64) -> Option<(f64, i64)> {
        let clock = self.substep_clock();
        let ticks = (h / clock.period + 0.5) as i64;
        let whole = clock.tick(from + ticks);
        let (end, count) = if ticks >= 1 && clock::same_instant(requested, whole) {
            // At least the next tick on, which `start` (counted as tick `from`) lies before.
            ((ticks as f64) <= MAX_SUBSTEPS_PER_STEP / 2.0).then_some((whole, from + ticks))?
        } else {
            let next_tick = clock.tick(from + 1);
            let before_next = requested < next_tick - 2.0 * clock::resolution(next_tick);
            (before_next && !clock::same_instant(requested, start)).then_some((requested, from))?
        };
        (clock::resolution(end) * 4.0 <= clock.period).then_some((end, count))
    }
}
