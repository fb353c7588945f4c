//! Brake hydraulics with an anti-lock controller in the form of the MathWorks ABS example
//! (`sldemo_absbrake`, reference sheet §6.5), and the built-in full-brake manoeuvre.
//!
//! The example's controller is a bang-bang valve on the sign of (target slip − slip), passed through a
//! first-order hydraulic lag and integrated into the brake pressure, which is limited to [0, PBmax]:
//!
//! ```text
//! u  = +1 (build) if braking slip ≤ target slip, −1 (release) otherwise;  u = +1 with ABS off
//! T_B q' = u − q                      (hydraulic lag of the valve signal)
//! p'     = R q,   0 ≤ p ≤ p_cmd       (p_cmd: the driver's pressure, in the example PBmax)
//! T_b    = K_f p                      (brake torque on the wheel)
//! ```
//!
//! Here the valve is a sampled controller: u is decided from the slip at the instants k·T_s of a fixed
//! sample clock (the model ends its integration substeps there), so the valve timing does not depend on
//! the master's communication step. The integrator's limits are a discrete state: the pressure is held
//! at 0 or at the driver's pressure from the instant it reaches one (a state event located by the
//! integrator, `limit_indicator`) until the valve signal turns back; a driver command below the
//! pressure lowers it at once.

use crate::clock::Clock;
use crate::model::{Lens, StateVariable, Variable};
use crate::models::limits;

/// Brake hydraulics and ABS of one wheel.
#[derive(Debug, Clone, Default)]
pub struct AbsBrake {
    /// ABS on (tunable).
    pub enabled: bool,
    /// Braking slip 1 − r ω / v the controller holds [1].
    pub target_slip: f64,
    /// Hydraulic lag T_B [s].
    pub time_constant: f64,
    /// Pressure rate R of the modulator at full valve signal [Pa/s].
    pub pressure_rate: f64,
    /// Period T_s of the valve decision [s].
    pub sample_time: f64,
    /// Speed below which the ABS stops regulating and lets the wheel lock [m/s].
    pub minimum_speed: f64,
    /// K_f: brake torque per brake pressure [N m/Pa].
    pub gain: f64,
    /// Valve in release position since the last sample (discrete state).
    pub releasing: bool,
    /// ABS regulating in this brake application (discrete state, output).
    pub active: bool,
    /// The pressure integrator held at a limit (discrete state): 1 at the driver's pressure, -1 at 0,
    /// 0 free.
    pub limit: i32,
    /// The driver's pressure at which it is held at the upper limit [Pa] (discrete state).
    pub held_command: f64,
}

impl AbsBrake {
    /// The hydraulics states [q, p]. Neither is an output: applied_brake_pressure is p limited to >= 0.
    pub const STATES: [StateVariable; 2] = [
        crate::state_variable!("lagged_valve_signal", "1", "1/s", "Valve signal after the hydraulic lag brake_time_constant, q: tends to +1 while the valve builds pressure, to -1 while the ABS releases; the pressure changes at brake_pressure_rate times q"),
        crate::state_variable!("modulated_brake_pressure", "Pa", "Pa/s", "Brake pressure p integrated by the modulator, limited to [0, driver pressure] after every integration step; applied_brake_pressure reports it, never below 0", nominal = 1e6),
    ];

    /// Valve signal u: +1 build, −1 release.
    fn valve(&self) -> f64 {
        if self.enabled && self.releasing {
            -1.0
        } else {
            1.0
        }
    }

    /// d/dt of (valve lag q [1], pressure p [Pa]): the integrator stands still while held at a limit.
    pub fn rates(&self, lag: f64) -> (f64, f64) {
        let lag_rate = (self.valve() - lag) / self.time_constant;
        (lag_rate, if self.limit == 0 { self.pressure_rate * lag } else { 0.0 })
    }

    /// Event indicator of the limits at valve lag `lag` [1], pressure `pressure` and driver pressure
    /// `commanded` [Pa]: while free it reaches 0 with the pressure at 0 or at `commanded`; while held
    /// at a limit it is the lag in the direction that holds it there, which turns negative when the
    /// valve signal turns back, and -1 once the driver's pressure differs from the one it is held at.
    /// (Never identically zero while held: root finders ignore an indicator that sits at zero.)
    pub fn limit_indicator(&self, lag: f64, pressure: f64, commanded: f64) -> f64 {
        if self.limit == 1 && commanded != self.held_command {
            -1.0
        } else {
            limits::limit_indicator(self.limit, pressure, 0.0, commanded, lag)
        }
    }

    /// Keeps the pressure within 0 and `commanded` [Pa] and holds it at the limit it has reached
    /// while the valve lag `lag` [1] drives it further.
    fn hold_at_limits(&mut self, lag: f64, pressure: &mut f64, commanded: f64) {
        self.held_command = commanded;
        self.limit = limits::held_limit(pressure, 0.0, commanded, lag);
    }

    /// Brake torque [N m] of pressure `pressure` [Pa].
    pub fn torque(&self, pressure: f64) -> f64 {
        self.gain * pressure.max(0.0)
    }

    /// The valve's sample clock: instants k T_s, counted in integers.
    fn clock(&self) -> Clock {
        Clock { origin: 0.0, period: self.sample_time }
    }

    /// The next sample instant after `t` [s]. None with ABS off, and while the vehicle is held at
    /// rest (`at_rest`, speed exactly 0) below the speed from which the ABS regulates: a decision
    /// there cannot move the valve (`update` does not regulate), and leaving rest is a state event
    /// after which the samples resume on the same clock. A standstill then costs no time events in
    /// Model Exchange and no discrete instants in Co-Simulation.
    pub fn next_sample(&self, t: f64, at_rest: bool) -> Option<f64> {
        let idle = at_rest && self.minimum_speed > 0.0;
        (self.enabled && !idle).then(|| self.clock().next_after(t))
    }

    fn is_sample(&self, t: f64) -> bool {
        self.clock().is_tick(t)
    }

    /// The discrete logic at `t` [s]: at a sample instant the valve follows the braking slip
    /// `braking_slip` [1] at vehicle speed `speed` [m/s] (0 at rest) while the driver brakes with
    /// `commanded` [Pa]; the pressure is kept within its limits (`hold_at_limits`) at valve lag `lag`.
    pub fn update(
        &mut self,
        t: f64,
        braking_slip: f64,
        speed: f64,
        commanded: f64,
        lag: f64,
        pressure: &mut f64,
    ) {
        self.hold_at_limits(lag, pressure, commanded);
        let regulating = self.enabled && commanded > 0.0 && speed >= self.minimum_speed;
        if !regulating {
            self.releasing = false;
            self.active = false;
        } else if self.is_sample(t) {
            self.releasing = braking_slip > self.target_slip;
            self.active |= self.releasing;
        }
    }

    /// The ABS and hydraulics parameters, the discrete valve state and the ABS-active flag.
    pub fn variables<M: 'static>(outer: impl Lens<M, AbsBrake>, defaults: &AbsBrake) -> Vec<Variable<M>> {
        let variables: Vec<Variable<AbsBrake>> = vec![
            Variable::parameter("abs_enabled", defaults.enabled, |b: &mut AbsBrake| &mut b.enabled)
                .tunable()
                .describe("Anti-lock braking on; false: the pressure builds to the driver's command and the wheel may lock"),
            Variable::parameter("abs_target_slip", defaults.target_slip, |b: &mut AbsBrake| &mut b.target_slip)
                .unit("1")
                .min(0.0)
                .max(1.0)
                .describe("Braking slip 1 - r omega / v that the ABS holds: it releases pressure above, builds below"),
            Variable::parameter("brake_time_constant", defaults.time_constant, |b: &mut AbsBrake| &mut b.time_constant)
                .unit("s")
                .display("ms")
                .positive()
                .describe("Hydraulic lag T_B: first-order lag between the valve signal and the pressure rate"),
            Variable::parameter("brake_pressure_rate", defaults.pressure_rate, |b: &mut AbsBrake| &mut b.pressure_rate)
                .unit("Pa/s")
                .display("bar/s")
                .positive()
                .describe("Rate at which the modulator builds or releases brake pressure at full valve signal"),
            Variable::parameter("abs_sample_time", defaults.sample_time, |b: &mut AbsBrake| &mut b.sample_time)
                .unit("s")
                .display("ms")
                .positive()
                .describe("Period of the ABS valve decision; substeps end on its sample instants, so results do not depend on the communication step"),
            Variable::parameter("abs_minimum_speed", defaults.minimum_speed, |b: &mut AbsBrake| &mut b.minimum_speed)
                .unit("m/s")
                .display("km/h")
                .non_negative()
                .describe("Below this vehicle speed the ABS stops regulating and the brake may lock the wheel (as production ABS does near standstill)"),
            Variable::parameter("brake_gain", defaults.gain, |b: &mut AbsBrake| &mut b.gain)
                .unit("N.m/Pa")
                .positive()
                .describe("Brake torque per brake pressure K_f (piston area times effective disc radius times pad friction)"),
            Variable::local("abs_releasing", |b: &mut AbsBrake| &mut b.releasing)
                .describe("ABS valve in release position since the last sample (discrete state)"),
            Variable::local("brake_pressure_limit", |b: &mut AbsBrake| &mut b.limit)
                .describe("Brake pressure held at a limit (discrete state): 1 at the driver's pressure, -1 at 0, 0 free"),
            Variable::local("brake_pressure_held_command", |b: &mut AbsBrake| &mut b.held_command)
                .discrete()
                .unit("Pa")
                .display("bar")
                .describe("Driver's pressure at the last update of the pressure limits (discrete state): the pressure is held at it while brake_pressure_limit = 1"),
            Variable::output("abs_active", |b: &mut AbsBrake| &mut b.active)
                .describe("ABS regulating: it has released pressure in this brake application and the vehicle is faster than abs_minimum_speed"),
        ];
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

/// The built-in brake manoeuvre: a constant brake level from a start time, added to the brake inputs.
#[derive(Debug, Clone, Default)]
pub struct TestBrake {
    pub enabled: bool,
    /// Brake level of the manoeuvre (pressure [Pa] or torque [N m], as the model declares it).
    pub level: f64,
    /// Start time [s].
    pub start: f64,
}

impl TestBrake {
    /// The brake level the manoeuvre adds at time `t` [s].
    pub fn at(&self, t: f64) -> f64 {
        if self.enabled && t >= self.start {
            self.level
        } else {
            0.0
        }
    }

    /// The start of the manoeuvre, if it lies after `t` [s].
    pub fn next_breakpoint(&self, t: f64) -> Option<f64> {
        (self.enabled && self.start > t).then_some(self.start)
    }

    /// `test_brake`, `test_brake_start` and the level parameter `level` = (name, unit, display unit or
    /// "", default, description).
    pub fn variables<M: 'static>(
        outer: impl Lens<M, TestBrake>,
        level: (&'static str, &'static str, &'static str, f64, &'static str),
        start: f64,
    ) -> Vec<Variable<M>> {
        let (name, unit, display, default, description) = level;
        let mut level = Variable::parameter(name, default, |b: &mut TestBrake| &mut b.level)
            .unit(unit)
            .non_negative()
            .describe(description);
        if !display.is_empty() {
            level = level.display(display);
        }
        let variables: Vec<Variable<TestBrake>> = vec![
            Variable::parameter("test_brake", true, |b: &mut TestBrake| &mut b.enabled)
                .describe("Built-in brake manoeuvre added to the brake inputs; set to false when a driver or controller brakes"),
            level,
            Variable::parameter("test_brake_start", start, |b: &mut TestBrake| &mut b.start)
                .unit("s")
                .describe("Time at which the built-in brake manoeuvre applies the brake"),
        ];
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

/// Braking slip 1 − r ω / v = −κ of ISO longitudinal slip κ, as the ABS example defines it.
pub fn braking_slip(longitudinal_slip: f64) -> f64 {
    -longitudinal_slip
}

#[cfg(test)]
mod tests {
    use super::*;

    fn abs() -> AbsBrake {
        AbsBrake {
            enabled: true,
            target_slip: 0.2,
            time_constant: 0.01,
            pressure_rate: 1e8,
            sample_time: 1e-3,
            minimum_speed: 1.0,
            gain: 2e-4,
            ..AbsBrake::default()
        }
    }

    /// The pressure integrator is held at the driver's command and at zero from the event at which it
    /// reaches one until the valve turns back; the lag follows the valve.
    #[test]
    fn pressure_is_limited() {
        let mut brake = abs();
        assert_eq!(brake.rates(0.5), (50.0, 5e7));
        assert!(brake.limit_indicator(0.5, 1e6, 2e6) > 0.0);
        assert_eq!(brake.limit_indicator(0.5, 2e6, 2e6), 0.0);
        let mut p = 2e6;
        brake.update(0.0005, 0.0, 10.0, 2e6, 0.5, &mut p);
        assert_eq!((brake.limit, brake.rates(0.5).1), (1, 0.0));
        assert_eq!(brake.limit_indicator(0.5, p, 2e6), 0.5);
        assert!(brake.limit_indicator(-0.1, p, 2e6) < 0.0, "the valve turns back");
        assert!(brake.limit_indicator(0.5, p, 3e6) < 0.0, "the driver brakes harder");
        assert!(brake.limit_indicator(0.5, p, 1e6) < 0.0, "the driver brakes less");
        brake.update(0.0006, 0.0, 10.0, 2e6, -0.1, &mut p);
        assert_eq!((brake.limit, brake.rates(-0.1).1), (0, -1e7));
        let mut p = 0.0;
        brake.update(0.0007, 0.0, 10.0, 2e6, -0.5, &mut p);
        assert_eq!((brake.limit, brake.rates(-0.5).1), (-1, 0.0));
        assert_eq!(brake.limit_indicator(-0.5, p, 2e6), 0.5);
        assert!(brake.limit_indicator(0.1, p, 2e6) < 0.0, "the valve builds again");
        let mut p = 3e6;
        brake.update(0.0008, 0.0, 10.0, 2e6, -0.5, &mut p);
        assert_eq!((p, brake.limit), (2e6, 0), "a lower command lowers the pressure at once");
    }

    /// Samples every T_s on an absolute clock; the valve releases above the target slip.
    #[test]
    fn valve_is_sampled() {
        let mut brake = abs();
        assert_eq!(brake.next_sample(0.0, false), Some(1e-3));
        assert!((brake.next_sample(0.0015, false).unwrap() - 2e-3).abs() < 1e-15);
        assert!((brake.next_sample(3e-3 - 1e-16, false).unwrap() - 4e-3).abs() < 1e-15);
        assert_eq!(brake.next_sample(0.0015, true), None, "no samples at rest below the minimum speed");
        brake.minimum_speed = 0.0;
        assert!(brake.next_sample(0.0015, true).is_some(), "regulating from rest on: sampled at rest too");
        brake.minimum_speed = abs().minimum_speed;
        let mut p = 1.0;
        brake.update(0.0005, 0.5, 10.0, 1e6, 1.0, &mut p);
        assert!(!brake.releasing);
        brake.update(0.002, 0.5, 10.0, 1e6, 1.0, &mut p);
        assert!(brake.releasing && brake.active);
        brake.update(0.003, 0.5, 0.5, 1e6, 1.0, &mut p);
        assert!(!brake.releasing && !brake.active);
        brake.update(0.004, 0.5, 10.0, 1e6, 1.0, &mut p);
        brake.update(0.0045, 0.0, 10.0, 0.0, 1.0, &mut p);
        assert!(!brake.releasing && !brake.active && p == 0.0);
    }
}
