//! A spinning wheel with a friction brake that holds it at rest, and the standstill of the whole vehicle.
//!
//! Spin: `I ω' = T_free − T_b sgn(ω)`, where `T_free = T_drive − r_e Fx + r_e F_rr` is every torque on
//! the wheel except the brake (drive, tire force, rolling-resistance moment) and `T_b ≥ 0` is the brake
//! torque. The brake is Coulomb friction: while the wheel turns it opposes the spin with the full `T_b`;
//! at rest it holds the wheel as long as `|T_free| ≤ T_b`. `sgn(ω)` is the spin direction at the start of
//! the substep, so the right-hand side is smooth inside a substep. A model either locates the instant the
//! spin reaches zero as a state event (`WheelBrake::indicator`) or catches it after the substep; the
//! wheel is then locked exactly at ω = 0 if the brake can hold it.

use crate::model::{Lens, StateVariable, Variable};
use crate::tire::sign;

/// The discrete state of one wheel's brake (locals of the variable table, so FMU states keep them).
#[derive(Debug, Clone, Default)]
pub struct WheelBrake {
    /// Held at ω = 0 by the brake.
    pub locked: bool,
    /// Spin direction during the current substep: 1 forward, −1 backward, 0 not yet known.
    pub direction: i32,
}

impl WheelBrake {
    /// Whether the wheel is at rest: locked, or not yet moved from an initial ω = 0.
    fn at_rest(&self, omega: f64) -> bool {
        self.locked || (self.direction == 0 && omega == 0.0)
    }

    /// Whether the brake holds the wheel at rest with free torque `free_torque` and brake torque
    /// `brake_torque` [N m].
    pub fn holds(&self, omega: f64, free_torque: f64, brake_torque: f64) -> bool {
        self.at_rest(omega) && free_torque.abs() <= brake_torque
    }

    /// The spin direction of a wheel starting at `omega` [rad/s] (before its first substep or event).
    pub fn start(&mut self, omega: f64) {
        self.direction = sign(omega) as i32;
    }

    /// Event indicator: while the wheel is at rest the brake's margin T_b − |T_free| [N m] (it breaks
    /// away at 0 or below), with (T_free, T_b) from `torques`, called only then; while it turns, ω
    /// [rad/s] in its direction of spin (it reaches rest at 0). Every indicator here switches where it
    /// reaches 0 from above (FMI 2.0's domains z > 0 and z <= 0), and the decisions follow that rule.
    pub fn indicator(&self, omega: f64, torques: impl FnOnce() -> (f64, f64)) -> f64 {
        if self.at_rest(omega) {
            let (free_torque, brake_torque) = torques();
            brake_torque - free_torque.abs()
        } else if self.direction != 0 {
            omega * f64::from(self.direction)
        } else {
            omega.abs()
        }
    }

    /// ω' [rad/s²] of a wheel of spin inertia `inertia` [kg m²] at spin `omega` [rad/s].
    pub fn spin_acceleration(&self, inertia: f64, omega: f64, free_torque: f64, brake_torque: f64) -> f64 {
        if self.holds(omega, free_torque, brake_torque) {
            return 0.0;
        }
        let direction = if self.at_rest(omega) {
            sign(free_torque)
        } else if self.direction != 0 {
            f64::from(self.direction)
        } else {
            sign(omega)
        };
        (free_torque - brake_torque * direction) / inertia
    }

    /// After a substep: locks a wheel whose spin reached or crossed zero if the brake can hold it, and
    /// releases a locked wheel the brake no longer holds; a wheel that reached zero but cannot be held
    /// restarts from exactly 0 in the direction of the other torques. May set `omega` to exactly 0.
    pub fn update(&mut self, omega: &mut f64, free_torque: f64, brake_torque: f64) {
        // Strict, as the indicator's crossing: a margin of exactly 0 no longer holds.
        let can_hold = free_torque.abs() < brake_torque;
        if self.locked || (self.direction == 0 && *omega == 0.0) {
            // At rest when the substep began: stays held, or has broken away (the substep let it move).
            if can_hold {
                self.lock(omega);
            } else {
                self.locked = false;
                self.direction = sign(if *omega != 0.0 { *omega } else { free_torque }) as i32;
            }
        } else if self.direction == 0 {
            // The first substep of a wheel that started turning.
            self.direction = sign(*omega) as i32;
        } else if *omega * f64::from(self.direction) <= 0.0 {
            // Spun down to or through zero.
            if can_hold {
                self.lock(omega);
            } else {
                // The brake cannot stop the wheel: it passes through rest and turns the way the other
                // torques drive it.
                *omega = 0.0;
                self.direction = sign(free_torque) as i32;
            }
        }
    }

    /// Holds the wheel at exactly ω = 0.
    pub fn lock(&mut self, omega: &mut f64) {
        *omega = 0.0;
        self.locked = true;
        self.direction = 0;
    }

    /// The two locals, named `names` = [locked flag, spin direction].
    pub fn variables<M: 'static>(
        outer: impl Lens<M, WheelBrake>,
        names: [&'static str; 2],
    ) -> Vec<Variable<M>> {
        let variables: Vec<Variable<WheelBrake>> = vec![
            Variable::local(names[0], |b: &mut WheelBrake| &mut b.locked)
                .describe("Wheel held at rest by its brake (discrete state)"),
            Variable::local(names[1], |b: &mut WheelBrake| &mut b.direction)
                .describe("Spin direction used for the brake torque in the current substep: 1, -1, or 0 before the first (discrete state)"),
        ];
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

/// A wheel: rolling radius and spin inertia.
#[derive(Debug, Clone, Default)]
pub struct Wheel {
    /// Effective rolling radius r_e [m].
    pub radius: f64,
    /// Spin inertia of wheel, tire, brake disc and the driveline share [kg m²].
    pub inertia: f64,
}

/// Speed below which a vehicle whose brakes can hold it comes to rest, as a fraction of the low-speed
/// threshold of the slip regularisation.
pub const STOP_SPEED_FRACTION: f64 = 1e-2;

/// Whether the vehicle is at rest (a local of the variable table).
///
/// A vehicle comes to rest after a substep in which its speed and every wheel's rolling speed fell below
/// `STOP_SPEED_FRACTION` times the low-speed threshold, if it can be held there: every brake holds its
/// wheel against the torques acting at rest (drive torque, the tire force that carries grade and wind)
/// and the tires can carry the external force. Its velocities are then set to exactly zero and its
/// wheels locked; it stays at rest, with all velocity derivatives zero, until that holding fails.
///
/// It also keeps the trip: three continuous states [distance, stopping time, stopping distance], the
/// last two counting from the brake application, frozen at rest and reset when the brake is released.
#[derive(Debug, Clone, Default)]
pub struct Standstill {
    /// Discrete state: the vehicle came to rest.
    pub stopped: bool,
    /// Outputs.
    at_rest: bool,
    distance: f64,
    stopping_time: f64,
    stopping_distance: f64,
}

impl Standstill {
    /// The trip states [distance, stopping time, stopping distance]: the outputs of the same names.
    pub const TRIP_STATES: [StateVariable; 3] = [
        crate::state_variable!(
            "distance",
            "m",
            "m/s",
            "Distance travelled since the start (path length: it grows with the speed's magnitude)"
        ),
        crate::state_variable!(
            "stopping_time",
            "s",
            "1",
            "Time from the brake application while the vehicle moves; 0 while not braking"
        ),
        crate::state_variable!(
            "stopping_distance",
            "m",
            "m/s",
            "Distance travelled since the brake was applied; 0 while not braking"
        ),
    ];

    /// Whether the body is held at rest now: it has stopped or sits at exactly zero velocity
    /// (`at_zero`), and `held_at_rest`.
    pub fn holds(&self, at_zero: bool, held_at_rest: bool) -> bool {
        (self.stopped || at_zero) && held_at_rest
    }

    /// Event indicator: while moving, the largest of the speeds `speeds` [m/s] above the stop speed for
    /// the low-speed threshold `low_speed` and the holding deficit −`hold_margin` (the vehicle comes to
    /// rest where it turns negative); at rest `hold_margin` (it starts where that turns negative).
    /// `hold_margin` is > 0 exactly when the vehicle can be held at rest.
    pub fn indicator(&self, speeds: &[f64], low_speed: f64, hold_margin: f64) -> f64 {
        if self.stopped {
            hold_margin
        } else {
            let stop = STOP_SPEED_FRACTION * low_speed;
            speeds.iter().fold(-hold_margin, |z, speed| z.max(speed.abs() - stop))
        }
    }

    /// After a substep, with `slow` (speeds below the stop speed) and `held_at_rest`: returns whether the
    /// vehicle is at rest, in which case the model sets its velocities to zero and locks its wheels.
    pub fn update(&mut self, slow: bool, held_at_rest: bool) -> bool {
        self.stopped = held_at_rest && (self.stopped || slow);
        self.stopped
    }

    /// Whether a speed [m/s] is below the stop speed for the low-speed threshold `low_speed` [m/s].
    pub fn slow(speed: f64, low_speed: f64) -> bool {
        speed.abs() <= STOP_SPEED_FRACTION * low_speed
    }

    /// d/dt of the trip states at `speed` [m/s] while `braking`, `at_rest` when held at rest.
    pub fn trip_rates(braking: bool, at_rest: bool, speed: f64) -> [f64; 3] {
        let speed = speed.abs();
        if braking && !at_rest {
            [speed, 1.0, speed]
        } else {
            [speed, 0.0, 0.0]
        }
    }

    /// After a substep: the stopping time and distance restart from zero when the brake is released.
    pub fn reset_stopping(braking: bool, trip: &mut [f64]) {
        if !braking {
            trip[1..].fill(0.0);
        }
    }

    /// Stores the outputs: at rest (from the states alone), and the trip states.
    pub fn record(&mut self, at_rest: bool, trip: &[f64]) {
        self.at_rest = at_rest;
        (self.distance, self.stopping_time, self.stopping_distance) = (trip[0], trip[1], trip[2]);
    }

    /// The trip outputs, the at-rest flag and the discrete state.
    pub fn variables<M: 'static>(outer: impl Lens<M, Standstill>) -> Vec<Variable<M>> {
        let variables: Vec<Variable<Standstill>> = vec![
            Variable::output("distance", |s: &mut Standstill| &mut s.distance)
                .unit("m")
                .describe("Distance travelled since the start"),
            Variable::output("stopping_distance", |s: &mut Standstill| &mut s.stopping_distance)
                .unit("m")
                .describe("Distance travelled since the brake was applied; constant once the vehicle is at rest, 0 while not braking"),
            Variable::output("stopping_time", |s: &mut Standstill| &mut s.stopping_time)
                .unit("s")
                .describe("Time from the brake application until the vehicle came to rest (counting while it moves); 0 while not braking"),
            Variable::output("vehicle_stopped", |s: &mut Standstill| &mut s.at_rest)
                .describe("The vehicle is at rest: it came to rest and its brakes hold it, or it sits at exactly zero velocity"),
            Variable::local("standstill", |s: &mut Standstill| &mut s.stopped)
                .describe("Vehicle held at rest (discrete state; vehicle_stopped reports it)"),
        ];
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A braked wheel spinning down is locked exactly at zero; more drive torque than brake releases it.
    #[test]
    fn brake_locks_and_releases() {
        let mut brake = WheelBrake::default();
        let mut omega = 1.0;
        brake.update(&mut omega, 0.0, 100.0);
        assert_eq!((brake.locked, brake.direction), (false, 1));
        assert_eq!(brake.spin_acceleration(2.0, omega, 10.0, 100.0), -45.0);
        omega = -1e-3;
        brake.update(&mut omega, 10.0, 100.0);
        assert_eq!((brake.locked, omega), (true, 0.0));
        assert_eq!(brake.spin_acceleration(2.0, omega, 50.0, 100.0), 0.0);
        assert_eq!(brake.spin_acceleration(2.0, omega, 150.0, 100.0), 25.0);
        brake.update(&mut omega, 150.0, 100.0);
        assert_eq!((brake.locked, brake.direction), (false, 1));
        // spinning backwards through zero while the road drives it forwards harder than the brake holds
        let mut brake = WheelBrake { locked: false, direction: -1 };
        omega = 1e-4;
        brake.update(&mut omega, 150.0, 100.0);
        assert_eq!((brake.locked, brake.direction, omega), (false, 1, 0.0));
    }

    /// A wheel starting at rest with no brake and no torque stays at rest; with torque it moves.
    #[test]
    fn wheel_at_rest_starts_under_torque() {
        let brake = WheelBrake::default();
        assert_eq!(brake.spin_acceleration(2.0, 0.0, 0.0, 0.0), 0.0);
        assert_eq!(brake.spin_acceleration(2.0, 0.0, 4.0, 0.0), 2.0);
        assert_eq!(brake.spin_acceleration(2.0, 0.0, 4.0, 3.0), 0.5);
    }
}
