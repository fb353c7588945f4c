//! Adaptive cruise control (book ch. 10; reference sheet §9): a speed PID whose reference is the set
//! speed, or, behind a leader, the speed that restores the constant-time-gap spacing
//!
//! ```text
//! desired gap     L_des = l0 + h v
//! gap speed       v_gap = v_L + λ (gap − L_des)
//! reference       v_ref = min(v_set, v_gap)   (v_gap only with a leader present: gap control)
//! command         u = PID(v_ref − v) in [−max_brake, max_throttle];  throttle = max(u, 0), brake = max(−u, 0)
//! ```
//!
//! In steady state behind a leader at constant speed, the integral action makes v = v_ref = v_L, so
//! gap = L_des = l0 + h v_L. The controller samples every 1/rate seconds and publishes the commands
//! computed from a sample one period later (logical execution time), so its outputs never depend on
//! its inputs at the same instant.

use super::pid::Pid;
use crate::clock::Clock;
use crate::fmi_enum;
use crate::model::{Experiment, Lens, Model, Variable};

fmi_enum! {
    /// What the controller regulates.
    #[derive(Default)]
    pub enum AccMode: "AccMode" {
        #[default]
        SpeedControl = "speed_control", "cruise: hold the set speed",
        GapControl = "gap_control", "follow the leader at the desired gap",
    }
}

/// What the controller measures at a sample.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Measurement {
    /// Ego vehicle speed [m/s].
    pub vehicle_speed: f64,
    /// Distance from the ego's front to the leader's rear [m].
    pub gap: f64,
    /// Leader speed [m/s].
    pub leader_speed: f64,
    /// A leader is in the lane ahead.
    pub leader_present: bool,
}

/// What the controller commands.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Command {
    /// Throttle command [1], 0..max_throttle.
    pub throttle: f64,
    /// Brake command [1], 0..max_brake; zero whenever the throttle is not.
    pub brake: f64,
    pub mode: AccMode,
    /// The speed the PID regulates to [m/s].
    pub speed_reference: f64,
    /// Desired gap l0 + h v [m].
    pub desired_gap: f64,
}

/// The controller: spacing policy, PID and sampling.
#[derive(Debug, Clone, Default)]
pub struct AccController {
    /// Samples per second [Hz].
    rate: f64,
    /// Standstill distance l0 [m].
    standstill_distance: f64,
    /// λ [1/s]: speed added per metre of gap beyond the desired gap.
    gap_gain: f64,
    pid: Pid,
    /// Output limits [1].
    max_throttle: f64,
    max_brake: f64,
    /// Inputs.
    measurement: Measurement,
    set_speed: f64,
    time_gap: f64,
    /// Number of the last sample taken (0: none yet); sample k is taken at k / rate.
    last_sample: i32,
    /// Computed at the last sample, published at the next one.
    pending: Command,
    /// Published outputs.
    pub command: Command,
}

impl AccController {
    fn period(&self) -> f64 {
        1.0 / self.rate
    }

    /// The sample clock: sample k at k / controller_rate, counted, never accumulated.
    fn clock(&self) -> Clock {
        Clock { origin: 0.0, period: self.period() }
    }

    /// The first sample instant after `t` [s].
    pub fn next_sample_after(&self, t: f64) -> f64 {
        self.clock().next_after(t)
    }

    /// The spacing policy and the PID at one sample, from `measurement`.
    fn compute(&mut self) -> Command {
        let m = &self.measurement;
        let v = m.vehicle_speed;
        let desired_gap = self.standstill_distance + self.time_gap * v;
        let gap_speed = (m.leader_speed + self.gap_gain * (m.gap - desired_gap)).max(0.0);
        let (mode, speed_reference) = if m.leader_present && gap_speed < self.set_speed {
            (AccMode::GapControl, gap_speed)
        } else {
            (AccMode::SpeedControl, self.set_speed)
        };
        let u = self.pid.update(speed_reference, v, self.period());
        Command { throttle: u.max(0.0), brake: (-u).max(0.0), mode, speed_reference, desired_gap }
    }

    /// Takes the sample due at the sample instant `t` [s] from the current measurement.
    fn sample(&mut self, t: f64) {
        self.pending = self.compute();
        self.last_sample = self.clock().count(t).clamp(0, i64::from(i32::MAX)) as i32;
    }

    fn release(&mut self) {
        self.command = self.pending.clone();
    }

    /// For a model that measures the vehicle itself (AccVehicle), at an instant `t` [s] with the
    /// measurement taken from its states: at a sample instant, publishes the commands of the previous
    /// sample and takes the new one; once per sample instant (the discrete logic may run again at
    /// an instant, for a state event within the clock resolution of it).
    pub fn sample_with(&mut self, t: f64, measure: impl FnOnce() -> Measurement) {
        let clock = self.clock();
        if clock.is_tick(t) && clock.count(t) > i64::from(self.last_sample) {
            self.release();
            self.measurement = measure();
            self.sample(t);
        }
    }

    fn controller(&mut self) -> &mut AccController {
        self
    }

    fn pid(&mut self) -> &mut Pid {
        &mut self.pid
    }

    /// The driver's settings (set speed and time gap), inputs of every model with an ACC.
    pub fn setting_variables<M: 'static>(outer: impl Lens<M, AccController>) -> Vec<Variable<M>> {
        let variables: Vec<Variable<AccController>> = vec![
            Variable::input("set_speed", 70.0 / 3.6, |c: &mut Self| &mut c.set_speed)
                .unit("m/s")
                .display("km/h")
                .non_negative()
                .describe("Set speed of the cruise control (the book's 70 km/h)"),
            Variable::input("time_gap", 1.5, |c: &mut Self| &mut c.time_gap).unit("s").min(0.1).describe(
                "Time gap h of the constant-time-gap spacing policy: desired gap = standstill_distance + h v",
            ),
        ];
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }

    /// Parameters, sampled state and outputs.
    pub fn controller_variables<M: 'static>(outer: impl Lens<M, AccController>) -> Vec<Variable<M>> {
        let mut variables: Vec<Variable<AccController>> = vec![
            Variable::parameter("speed_gain", 0.5, |c: &mut Self| &mut c.pid.proportional_gain)
                .unit("s/m")
                .non_negative()
                .describe("PID proportional gain Kp: command per m/s of speed error"),
            Variable::parameter("integral_gain", 0.1, |c: &mut Self| &mut c.pid.integral_gain)
                .unit("1/m")
                .non_negative()
                .describe("PID integral gain Ki: command per metre of integrated speed error"),
            Variable::parameter("derivative_gain", 0.0, |c: &mut Self| &mut c.pid.derivative_gain)
                .unit("s2/m")
                .non_negative()
                .describe("PID derivative gain Kd on the measured speed: command per m/s2 of acceleration"),
            Variable::parameter("max_throttle", 1.0, |c: &mut Self| &mut c.max_throttle)
                .unit("1")
                .display("%")
                .min(0.0)
                .max(1.0)
                .describe("Upper output limit: largest throttle command"),
            Variable::parameter("max_brake", 1.0, |c: &mut Self| &mut c.max_brake)
                .unit("1")
                .display("%")
                .min(0.0)
                .max(1.0)
                .describe("Lower output limit: largest brake command"),
            Variable::parameter("gap_gain", 0.4, |c: &mut Self| &mut c.gap_gain)
                .unit("1/s")
                .non_negative()
                .describe("Spacing gain lambda: the gap speed is leader speed + lambda (gap - desired gap)"),
            Variable::parameter("standstill_distance", 5.0, |c: &mut Self| &mut c.standstill_distance)
                .unit("m")
                .non_negative()
                .describe("Standstill distance l0 of the spacing policy"),
            Variable::parameter("controller_rate", 50.0, |c: &mut Self| &mut c.rate)
                .unit("Hz")
                .positive()
                .describe(
                    "Samples per second; commands computed from a sample are published one period later",
                ),
            Variable::output("throttle", |c: &mut Self| &mut c.command.throttle)
                .unit("1")
                .display("%")
                .describe("Throttle command, 0..1"),
            Variable::output("brake", |c: &mut Self| &mut c.command.brake)
                .unit("1")
                .display("%")
                .describe("Brake command, 0..1; never above 0 together with the throttle"),
            Variable::output("mode", |c: &mut Self| &mut c.command.mode)
                .describe("Speed control (no leader, or the leader is faster) or gap control"),
            Variable::output("speed_reference", |c: &mut Self| &mut c.command.speed_reference)
                .unit("m/s")
                .display("km/h")
                .describe("Speed the PID regulates to: the set speed, or the gap speed in gap control"),
            Variable::output("desired_gap", |c: &mut Self| &mut c.command.desired_gap)
                .unit("m")
                .describe("Desired gap standstill_distance + time_gap * vehicle speed at the sample"),
            Variable::local("last_sample", |c: &mut Self| &mut c.last_sample)
                .describe("Number of the last sample taken; sample k is taken at k / controller_rate"),
            Variable::local("pending_throttle", |c: &mut Self| &mut c.pending.throttle)
                .unit("1")
                .describe("Throttle command computed at the last sample, published at the next"),
            Variable::local("pending_brake", |c: &mut Self| &mut c.pending.brake)
                .unit("1")
                .describe("Brake command computed at the last sample, published at the next"),
            Variable::local("pending_mode", |c: &mut Self| &mut c.pending.mode)
                .describe("Mode computed at the last sample, published at the next"),
            Variable::local("pending_speed_reference", |c: &mut Self| &mut c.pending.speed_reference)
                .unit("m/s")
                .describe("Speed reference computed at the last sample, published at the next"),
            Variable::local("pending_desired_gap", |c: &mut Self| &mut c.pending.desired_gap)
                .unit("m")
                .describe("Desired gap computed at the last sample, published at the next"),
        ];
        variables.extend(Pid::state_variables(
            Self::pid,
            "m/s",
            ["pid_integral", "pid_previous_speed", "pid_primed"],
        ));
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }

    /// What the controller measures, as inputs.
    fn measurement_variables() -> Vec<Variable<AccController>> {
        vec![
            Variable::input("vehicle_speed", 68.0 / 3.6, |c: &mut Self| &mut c.measurement.vehicle_speed)
                .unit("m/s")
                .display("km/h")
                .describe("Ego vehicle speed"),
            Variable::input("gap", 100.0, |c: &mut Self| &mut c.measurement.gap)
                .unit("m")
                .describe("Distance from the ego vehicle's front to the leader's rear; ignored while leader_present is false (any value, e.g. a sensor's no-target reading, may be given then)"),
            Variable::input("leader_speed", 50.0 / 3.6, |c: &mut Self| &mut c.measurement.leader_speed)
                .unit("m/s")
                .display("km/h")
                .describe("Speed of the leader"),
            Variable::input("leader_present", false, |c: &mut Self| &mut c.measurement.leader_present)
                .describe("A leader is detected in the lane ahead (gap and leader_speed are valid)"),
        ]
    }
}

impl Model for AccController {
    const IDENTIFIER: &'static str = "AccController";
    const DESCRIPTION: &'static str =
        "Adaptive cruise control: constant-time-gap spacing policy and sampled speed PID, throttle and brake commands";
    const DOCUMENTATION: &'static str = "The adaptive cruise controller of the book's chapter 10, to put in front of any longitudinal vehicle FMU (e.g. Powertrain with test_throttle = 0): connect its throttle and brake outputs to the vehicle's throttle and brake inputs and the vehicle's speed to vehicle_speed; a sensor or a leader model provides gap, leader_speed and leader_present.

Spacing policy (constant time gap, Rajamani ch. 5-6): the desired gap is the standstill distance l0 plus the time gap h times the ego speed. The gap speed is the leader speed plus lambda (gap_gain) times the gap beyond the desired gap: driving at it closes the spacing error at the rate lambda. With a leader present and the gap speed below the set speed the controller is in gap control and regulates the speed to the gap speed; otherwise it is in speed control and regulates to the set speed (so the reference is the minimum of both, and switching between them is bumpless). Because the PID has integral action, the ego speed settles at the reference without error: at the set speed without a leader, and behind a leader at constant speed at the leader speed with the gap at l0 + h times the leader speed.

PID: u = Kp e + Ki times the sum of e T minus Kd times the measured acceleration (derivative on the measurement, so a jump of the reference gives no derivative kick), limited to -max_brake..max_throttle, with anti-windup by conditional integration (the integral only changes while the output is within its limits or the error drives it back inside). u > 0 is the throttle command and -u the brake command, so throttle and brake are never both above zero.

Sampling: the controller samples its inputs at k / controller_rate (k = 1, 2, ...) and publishes the commands computed from sample k at sample k + 1 (logical execution time, a one-period computation delay as in an ECU). Its outputs therefore depend on its inputs only through the sampled state: the modelDescription declares dependencies=\"\" for every output, and a master sees no algebraic loop with the vehicle. Until the first commands are published (two periods after the start) the commands are 0. A sample reads the inputs valid from its instant on, i.e. the values the master set at the last communication point at or before it: the FMU takes it at the first instant after t_k that is distinct from t_k (2e-12 s later, relative to t_k beyond 1 s), where the inputs set at a communication point t_k already hold, whatever the communication step.

Default experiment: the open-loop response to the default inputs (ego at 68 km/h, set speed 70 km/h, no leader): the proportional step, the integral ramp, and the throttle limit with the integral held.";
    const PARAMETER_SOURCE: &'static str = "Set speed 70 km/h (the book, ch. 10); constant-time-gap policy with time gap 1.5 s and standstill distance 5 m (within the typical h = 1-2 s, l0 = 2-5 m of Rajamani, Vehicle Dynamics and Control, ch. 5-6; reference sheet section 9). The book's PID gains are not public: Kp = 0.5 s/m, Ki = 0.1 1/m, Kd = 0, lambda = 0.4 1/s and 50 Hz were chosen for the Powertrain (sldemo_autotrans) vehicle.";
    const STATES: usize = 0;
    const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 20.0, step_size: 0.02 };

    fn variables() -> Vec<Variable<Self>> {
        let mut variables = Self::measurement_variables();
        variables.extend(Self::setting_variables(Self::controller));
        variables.extend(Self::controller_variables(Self::controller));
        variables
    }

    fn update_parameters(&mut self) {
        self.pid.output_min = -self.max_brake;
        self.pid.output_max = self.max_throttle;
    }

    /// The sample instants t_k = k / controller_rate.
    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        Some(self.next_sample_after(t))
    }

    fn derivatives(&self, _t: f64, _x: &[f64], _dx: &mut [f64]) {}

    fn outputs(&mut self, _t: f64, _x: &[f64]) {}

    /// The commands of the previous sample are published at the sample instant t_k, so that the
    /// outputs at t_k show them.
    fn discrete_update(&mut self, t: f64, _x: &mut [f64]) {
        if self.clock().is_tick(t) {
            self.release();
        }
    }

    /// The sample due at t_k reads the inputs the master set for the step that starts at t_k. Only
    /// samples after the last one taken: sample numbers start at 1 (none at the start time 0), and
    /// an instant is never sampled twice.
    fn sample_inputs(&mut self, t: f64) {
        let clock = self.clock();
        if clock.is_tick(t) && clock.count(t) > i64::from(self.last_sample) {
            self.sample(t);
        }
    }
}
