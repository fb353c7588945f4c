//! Longitudinal model with two degrees of freedom (book §4.2 and the braking part of chapter 10;
//! reference sheet §6.1, §6.5): a quarter vehicle on one spinning wheel, with brake hydraulics and ABS.
//!
//! ```text
//! m v'      = Fx − F_aero − m g sin θ                       F_aero = ½ ρ c_d A (v + v_w)|v + v_w|
//! I_w ω'    = T_drive − T_b sgn ω − r Fx + r F_rr             Fx = tire(κ, Fz, μ),  Fz = f m g cos θ
//! κ         = (r ω − v) / max(|v|, v_low)                    F_rr = −f_r(v) Fz tanh(4 v / v_low)
//! s'        = v                                              T_b = K_f p + T_brake,input
//! ```
//!
//! with the brake pressure p from the ABS hydraulics of `brake.rs`, the brake as Coulomb friction that
//! locks the wheel at rest and the standstill logic of `wheel.rs`. The wheel carries the share f of the
//! weight of the mass m it decelerates: f = 1 for the quarter vehicle (default); f = 1/4 is the MathWorks
//! example's configuration (its "Weight" gain m g/4 and "−1/m" gain), which the book's Fig 10.24–10.27
//! show: one wheel's force decelerates the whole vehicle, so the stops are several hundred feet long.

use super::brake::{braking_slip, AbsBrake, TestBrake};
use super::road_load::{Aerodynamics, TireSetup};
use super::wheel::{Standstill, Wheel, WheelBrake};
use crate::model::{Experiment, Model, Reads, StateVariable, Variable};
use crate::models::held::HeldSinCos;
use crate::models::join_states;
use crate::units::STANDARD_GRAVITY;
use crate::units::{FOOT, POUND_FORCE_FOOT, PSI, SLUG};

/// The vehicle's states [v, ω]: the vehicle_speed and wheel_speed outputs.
const MOTION_STATES: [StateVariable; 2] = [
    crate::state_variable!("vehicle_speed", "m/s", "m/s2", "Vehicle speed v, forward positive"),
    crate::state_variable!(
        "wheel_speed",
        "rad/s",
        "rad/s2",
        "Wheel angular speed omega, positive rolling forward"
    ),
];

/// State indices.
const SPEED: usize = 0;
const WHEEL_SPEED: usize = 1;
const VALVE_LAG: usize = 2;
const PRESSURE: usize = 3;
/// Distance, stopping time, stopping distance.
const TRIP: std::ops::Range<usize> = 4..7;

#[derive(Debug, Clone, Default)]
pub struct Longitudinal2Dof {
    /// Mass the wheel's force decelerates [kg].
    mass: f64,
    /// Share f of the weight m g that the wheel carries [1].
    load_share: f64,
    wheel: Wheel,
    /// Vehicle speed at the start [m/s].
    initial_speed: f64,
    /// Braking slip of the wheel at the start [1]: 0 rolling freely, 1 locked.
    initial_wheel_slip: f64,
    tire: TireSetup,
    aero: Aerodynamics,
    abs: AbsBrake,
    test_brake: TestBrake,
    // inputs
    drive_torque: f64,
    brake_torque: f64,
    brake_pressure: f64,
    /// Road grade θ [rad], uphill positive.
    road_grade: f64,
    road_grade_trig: HeldSinCos,
    head_wind: f64,
    friction_scale: f64,
    // discrete states
    wheel_brake: WheelBrake,
    standstill: Standstill,
    // outputs
    vehicle_speed: f64,
    wheel_speed: f64,
    longitudinal_slip: f64,
    tire_force: f64,
    wheel_load: f64,
    rolling_resistance: f64,
    aerodynamic_drag: f64,
    longitudinal_acceleration: f64,
    deceleration: f64,
    applied_brake_torque: f64,
    applied_brake_pressure: f64,
}

/// The load, slip, brake and holding at one instant: all but the tire forces, which cost a table
/// look-up and a tanh and which the event indicators need only while the wheel is at rest.
struct Conditions {
    /// Fz [N].
    load: f64,
    /// κ [1].
    slip: f64,
    /// m g sin θ [N].
    grade: f64,
    /// Driver's brake pressure [Pa].
    commanded_pressure: f64,
    /// The driver brakes (pressure or torque).
    braking: bool,
    /// Applied brake torque T_b [N m].
    brake: f64,
    /// How far the brake and the tire are from failing to hold the vehicle at rest against drive
    /// torque, grade and wind [N m, N]: > 0 exactly when they hold it.
    hold_margin: f64,
    held_at_rest: bool,
}

/// Every force and torque at one instant.
struct Balance {
    conditions: Conditions,
    /// Fx [N].
    tire: f64,
    /// F_rr [N], < 0 rolling forward.
    rolling: f64,
    drag: f64,
    /// Wheel torque except the brake [N m].
    free_torque: f64,
}

impl Longitudinal2Dof {
    /// Evaluated about 14 times per step (stages, indicators, event location): inlined, which the
    /// compiler would not do, since each call's register moves cost about a quarter of its body
    /// (7 450 -> 6 993 instructions per step, measured).
    #[inline(always)]
    fn conditions(&self, t: f64, x: &[f64]) -> Conditions {
        let (v, omega, r) = (x[SPEED], x[WHEEL_SPEED], self.wheel.radius);
        let (sin, cos) = self.road_grade_trig.sin_cos(self.road_grade);
        let load = self.load_share * self.mass * STANDARD_GRAVITY * cos;
        let grade = self.mass * STANDARD_GRAVITY * sin;
        let commanded_pressure = self.brake_pressure + self.test_brake.at(t);
        let brake = self.abs.torque(x[PRESSURE]) + self.brake_torque;
        // At rest the tire must carry the wind and grade forces; the brake holds the wheel against them.
        let holding_force = self.aero.drag(0.0, self.head_wind) + grade;
        let hold_margin = (self.tire.static_friction_force(load, self.friction_scale) - holding_force.abs())
            .min(brake - (self.drive_torque - r * holding_force).abs());
        Conditions {
            load,
            slip: self.tire.longitudinal_slip(omega * r, v),
            grade,
            commanded_pressure,
            braking: commanded_pressure > 0.0 || self.brake_torque > 0.0,
            brake,
            hold_margin,
            held_at_rest: hold_margin > 0.0,
        }
    }

    /// Fx and F_rr [N] under `conditions` at vehicle speed `v` [m/s].
    fn tire_forces(&self, conditions: &Conditions, v: f64) -> (f64, f64) {
        self.tire.longitudinal_forces(conditions.load, conditions.slip, v, self.friction_scale)
    }

    /// The forces and torques under `conditions` at vehicle speed `v` [m/s].
    fn with_forces(&self, conditions: Conditions, v: f64) -> Balance {
        let (tire, rolling) = self.tire_forces(&conditions, v);
        Balance {
            conditions,
            tire,
            rolling,
            drag: self.aero.drag(v, self.head_wind),
            free_torque: self.free_torque(tire, rolling),
        }
    }

    /// The outputs at (t, x), and in `derivatives` (if Some) dx/dt there, from the same forces.
    fn outputs_at(&mut self, t: f64, x: &[f64], derivatives: Option<&mut [f64]>) {
        let b = self.balance(t, x);
        if let Some(dx) = derivatives {
            let held = self.standstill.holds(Self::at_zero(x), b.conditions.held_at_rest);
            self.write_derivatives(x, b.conditions.braking, (!held).then_some(&b), dx);
        }
        let c = &b.conditions;
        // From the states alone (no holding check), so that the outputs feed no input through.
        let at_rest = self.standstill.stopped || Self::at_zero(x);
        self.vehicle_speed = x[SPEED];
        self.wheel_speed = x[WHEEL_SPEED];
        self.longitudinal_slip = c.slip;
        self.tire_force = if at_rest { 0.0 } else { b.tire };
        self.wheel_load = c.load;
        self.rolling_resistance = b.rolling;
        self.aerodynamic_drag = b.drag;
        self.longitudinal_acceleration = if at_rest { 0.0 } else { self.acceleration(&b) };
        self.deceleration = -self.longitudinal_acceleration;
        self.applied_brake_torque = c.brake;
        self.applied_brake_pressure = x[PRESSURE].max(0.0);
        self.standstill.record(at_rest, &x[TRIP]);
    }

    /// dx of the states x under the forces `balance`, None while the vehicle is held at rest.
    #[inline(always)]
    fn write_derivatives(&self, x: &[f64], braking: bool, balance: Option<&Balance>, dx: &mut [f64]) {
        match balance {
            None => {
                dx[SPEED] = 0.0;
                dx[WHEEL_SPEED] = 0.0;
            }
            Some(b) => {
                dx[SPEED] = self.acceleration(b);
                dx[WHEEL_SPEED] = self.wheel_brake.spin_acceleration(
                    self.wheel.inertia,
                    x[WHEEL_SPEED],
                    b.free_torque,
                    b.conditions.brake,
                );
            }
        }
        (dx[VALVE_LAG], dx[PRESSURE]) = self.abs.rates(x[VALVE_LAG]);
        dx[TRIP].copy_from_slice(&Standstill::trip_rates(braking, balance.is_none(), x[SPEED]));
    }

    fn balance(&self, t: f64, x: &[f64]) -> Balance {
        self.with_forces(self.conditions(t, x), x[SPEED])
    }

    /// Wheel torque except the brake [N m] from the tire force and rolling resistance [N].
    fn free_torque(&self, tire: f64, rolling: f64) -> f64 {
        let r = self.wheel.radius;
        self.drive_torque - r * tire + r * rolling
    }

    /// Exactly zero velocities (a start from rest).
    fn at_zero(x: &[f64]) -> bool {
        x[SPEED] == 0.0 && x[WHEEL_SPEED] == 0.0
    }

    fn acceleration(&self, b: &Balance) -> f64 {
        (b.tire - b.drag - b.conditions.grade) / self.mass
    }
}

/// What the vehicle's and the wheel's accelerations read, and with the driver's brake pressure the
/// rates of the stopping time and distance (`Model::DERIVATIVE_DEPENDENCIES`).
const MOTION_READS: &[&str] = &[
    "vehicle_speed",
    "wheel_speed",
    "modulated_brake_pressure",
    "drive_torque",
    "brake_torque",
    "road_grade",
    "head_wind",
    "friction_scale",
];

impl Model for Longitudinal2Dof {
    const IDENTIFIER: &'static str = "Longitudinal2Dof";
    const DESCRIPTION: &'static str =
        "Longitudinal quarter vehicle, 2 DOF (speed, wheel spin) with brake hydraulics and ABS";
    const DOCUMENTATION: &'static str = "A quarter vehicle of mass m on one wheel of radius r and spin inertia I_w (book section 4.2; the single-wheel model of the MathWorks ABS example). States: vehicle speed v, wheel speed omega, distance, the ABS valve lag, the brake pressure, and time and distance since the brake was applied.

Vehicle: m v' = Fx - F_aero - m g sin(grade), with F_aero = 1/2 rho c_d A (v + head_wind)|v + head_wind| and the wheel load Fz = f m g cos(grade), f = wheel_load_share. With f = 1 (default) the wheel carries the mass it brakes, a quarter vehicle. With f = 0.25 it is the configuration of the MathWorks example sldemo_absbrake and of the book's Fig 10.24-10.27: the wheel carries W = m g/4 (the example's Weight gain m*g/4) and its force decelerates the whole vehicle mass m (the example's gain -1/m), so the deceleration is at most mu g/4 and the stops are several hundred feet long (the parameter set scripts/scenarios/book_fig_10_25_abs.json). Wheel: I_w omega' = drive_torque - T_b sgn(omega) - r Fx + r F_rr, where Fx is the tire library's force for the longitudinal slip kappa = (r omega - v)/max(|v|, low_speed_threshold) (ISO: 0 rolling freely, -1 locked) on a road of friction f_road = friction_coefficient times friction_scale, and F_rr = -f_r Fz tanh(4 v/low_speed_threshold) the rolling resistance, acting as a moment on the wheel (a locked, sliding wheel has none). The brake is Coulomb friction: it opposes the spin with the applied torque T_b, and at rest holds the wheel while the other torques are smaller; the wheel is then locked at exactly omega = 0. Road friction: the default mu-slip curve is a look-up table measured on the reference road (f_road = 1), and f_road scales it by Pacejka's similarity method, one rule for every f: Fx(kappa) = f mu(kappa/f) Fz. The peak force scales with f, the initial slope (slip stiffness) stays, and the peak moves to f times its slip (0.2 f). Because the table is held at mu(1) beyond |kappa| = 1, for f < 1 the force is f mu(1) Fz from |kappa| = f on (on ice the locked wheel reaches its sliding value sooner), and for f > 1 a locked wheel reads f mu(1/f) Fz (e.g. 1.76 Fz for f = 2). Scaling the slip axis with the force keeps the tire's slip stiffness independent of the road.

Low speed: below low_speed_threshold the slip divides by the threshold instead of the speed, so the tire force is finite at standstill and acts like a damper. A vehicle whose speed and wheel speed fall below 1/100 of the threshold while its brake can hold it (against drive torque, grade and wind, with the tire carrying at most mu Fz) is at rest: speeds are set to exactly zero and stay there until the holding fails, for example when the drive torque exceeds the brake torque; it then starts smoothly, the tire force growing with the wheel's slip velocity.

Brakes: the applied brake torque is T_b = brake_gain p + brake_torque. The brake_torque input acts directly (a brake model outside this FMU); the driver's brake_pressure input (plus the built-in test brake) goes through the hydraulics and the ABS in the form of the MathWorks example: a valve signal u = +1 (build) or -1 (release) passes a first-order lag brake_time_constant and is integrated at brake_pressure_rate into the pressure p, limited to [0, driver pressure]. With abs_enabled the valve releases when the braking slip 1 - r omega/v exceeds abs_target_slip and builds below; it decides at the instants of a fixed sample clock (abs_sample_time), where the integration substeps end, so results do not depend on the communication step. Without ABS the valve always builds and the wheel locks under a full brake.

Events: the pressure reaching 0 or the driver's pressure, the wheel spinning down to rest or breaking away, the vehicle coming to rest or starting, and the brake being applied or released are state events, the sign changes of four event indicators. Two more mark where the tire force has a kink in time, so that no integrator steps across one: the slip passing a node of the mu-slip table (where its slope changes) and the speed passing low_speed_threshold (where the slip's max(|v|, v_low) switches); they change nothing. Co-Simulation locates each inside its integration step to 1e-12 s; Model Exchange hands the indicators to the importer's root finder. The ABS valve decides on its sample clock (time events in Model Exchange).

Built-in manoeuvre: test_brake applies test_brake_pressure (the example's PBmax) at test_brake_start, so the default experiment is the example's full brake from 88 ft/s with ABS; set abs_enabled = false to see the wheel lock and the longer stop, and test_brake = false when a driver or controller brakes. stopping_distance and stopping_time count from the brake application and stay constant once the vehicle is at rest; vehicle_stopped tells that it is.";
    const PARAMETER_SOURCE: &'static str = "MathWorks ABS example sldemo_absbrake, data file sldemo_absdata.m (reference sheet section 6.5; public copy github.com/heqiaoliu/Viral-Dark-Matter), converted from US units: v0 = 88 ft/s = 26.8224 m/s, Rr = 15/12 ft = 0.381 m, I = 5 slug ft^2 = 6.779 kg m^2, Kf = 1 lbf ft/psi = 1.966e-4 N m/Pa, PBmax = 1500 psi = 103.4 bar, TB = 0.01 s, the mu-slip table, desired slip 0.2. The example's wheel carries the weight W = m g/4 of its vehicle (m = 50 slug) but decelerates all of m; as a quarter vehicle (wheel_load_share = 1) this wheel carries and brakes m/4 = 12.5 slug = 182.4 kg. The example's own pressure rate is 100 psi/s (its Hydraulic Lag 100/(TB s + 1)), PBmax in 15 s, matched to its whole-vehicle mass on one wheel; the default brake_pressure_rate = 2000 bar/s (PBmax in 52 ms) is a full-brake build-up of a production brake, not from the example. The example's own configuration: scripts/scenarios/book_fig_10_25_abs.json. No aerodynamic drag or rolling resistance (the example has none); air density 1.225 kg/m^3 (ISA).";
    const STATES: usize = 7;
    /// Pressure limits, wheel lock and release, standstill, brake applied or released; the kinks of
    /// the tire force (the mu-slip table's nodes, |v| = v_low), which switch nothing.
    const EVENT_INDICATORS: usize = 6;
    const STATE_VARIABLES: &'static [StateVariable] =
        &join_states::<7>(&[&MOTION_STATES, &AbsBrake::STATES, &Standstill::TRIP_STATES]);
    /// The vehicle and the wheel read the tire (both speeds, grade, friction), the road loads (wind),
    /// the brake and drive torques, and the same for holding the vehicle at rest; the valve lag its
    /// own value, the pressure the lag; the distance the speed; the stopping time and distance whether
    /// the brake is applied (the driver's pressure, brake_torque) and the vehicle is not held.
    const DERIVATIVE_DEPENDENCIES: Option<&'static [Reads]> = Some(&[
        &[MOTION_READS],
        &[MOTION_READS],
        &[&["lagged_valve_signal"]],
        &[&["lagged_valve_signal"]],
        &[&["vehicle_speed"]],
        &[MOTION_READS, &["brake_pressure"]],
        &[MOTION_READS, &["brake_pressure"]],
    ]);
    const MAX_STEP: f64 = 5e-4;
    const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 5.0, step_size: 1e-3 };

    fn variables() -> Vec<Variable<Self>> {
        let mut variables = vec![
            Variable::parameter("vehicle_mass", 12.5 * SLUG, |m: &mut Self| &mut m.mass)
                .unit("kg")
                .positive()
                .describe("Mass m that the wheel's force decelerates: a quarter of the vehicle (with wheel_load_share = 1)"),
            Variable::parameter("wheel_load_share", 1.0, |m: &mut Self| &mut m.load_share)
                .unit("1")
                .positive()
                .max(1.0)
                .describe("Share f of the weight m g that the wheel carries, Fz = f m g cos(grade): 1 for a quarter vehicle; 0.25 for the MathWorks ABS example (book Fig 10.24-10.27), one wheel of four braking the whole vehicle"),
            Variable::parameter("wheel_radius", 15.0 / 12.0 * FOOT, |m: &mut Self| &mut m.wheel.radius)
                .unit("m")
                .positive()
                .describe("Effective rolling radius r of the wheel"),
            Variable::parameter("wheel_inertia", 5.0 * SLUG * FOOT * FOOT, |m: &mut Self| &mut m.wheel.inertia)
                .unit("kg.m2")
                .positive()
                .describe("Spin inertia I_w of wheel, tire, brake disc and the driveline share"),
            Variable::parameter("initial_speed", 88.0 * FOOT, |m: &mut Self| &mut m.initial_speed)
                .unit("m/s")
                .display("km/h")
                .non_negative()
                .describe("Vehicle speed at the start time"),
            Variable::parameter("initial_wheel_slip", 0.0, |m: &mut Self| &mut m.initial_wheel_slip)
                .unit("1")
                .min(0.0)
                .max(1.0)
                .describe("Braking slip of the wheel at the start: 0 rolling freely, 1 locked (wheel speed (1 - slip) v/r)"),
        ];
        let tire_defaults = TireSetup::default();
        variables.extend(TireSetup::variables(|m: &mut Self| &mut m.tire, &tire_defaults));
        variables.extend(Aerodynamics::variables(|m: &mut Self| &mut m.aero, (0.0, 0.0)));
        let abs_defaults = AbsBrake {
            enabled: true,
            target_slip: 0.2,
            time_constant: 0.01,
            pressure_rate: 2e8,
            sample_time: 1e-3,
            minimum_speed: 2.0,
            gain: POUND_FORCE_FOOT / PSI,
            ..AbsBrake::default()
        };
        variables.extend(AbsBrake::variables(|m: &mut Self| &mut m.abs, &abs_defaults));
        variables.extend(TestBrake::variables(
            |m: &mut Self| &mut m.test_brake,
            (
                "test_brake_pressure",
                "Pa",
                "bar",
                1500.0 * PSI,
                "Driver brake pressure of the built-in full brake (the example's PBmax)",
            ),
            0.0,
        ));
        variables.extend([
            Variable::input("drive_torque", 0.0, |m: &mut Self| &mut m.drive_torque)
                .unit("N.m")
                .describe("Drive torque on the wheel from the powertrain, forward positive"),
            Variable::input("brake_torque", 0.0, |m: &mut Self| &mut m.brake_torque)
                .unit("N.m")
                .non_negative()
                .describe("Brake torque applied directly (from a brake model outside this FMU), not modulated by the ABS"),
            Variable::input("brake_pressure", 0.0, |m: &mut Self| &mut m.brake_pressure)
                .unit("Pa")
                .display("bar")
                .non_negative()
                .describe("Driver's brake pressure; the hydraulics and the ABS apply at most this pressure (brake torque brake_gain times the applied pressure)"),
            Variable::input("road_grade", 0.0, |m: &mut Self| &mut m.road_grade)
                .unit("rad")
                .display("deg")
                .min(-1.5)
                .max(1.5)
                .describe("Road grade angle, uphill positive"),
            Variable::input("head_wind", 0.0, |m: &mut Self| &mut m.head_wind)
                .unit("m/s")
                .display("km/h")
                .describe("Wind speed against the direction of travel (negative: tail wind)"),
            Variable::input("friction_scale", 1.0, |m: &mut Self| &mut m.friction_scale)
                .unit("1")
                .non_negative()
                .describe("Factor on friction_coefficient for a changing surface (1: the surface of friction_coefficient)"),
            Variable::output("vehicle_speed", |m: &mut Self| &mut m.vehicle_speed)
                .unit("m/s")
                .display("km/h")
                .describe("Vehicle speed v"),
            Variable::output("wheel_speed", |m: &mut Self| &mut m.wheel_speed)
                .unit("rad/s")
                .display("rpm")
                .describe("Wheel angular speed omega"),
            Variable::output("longitudinal_slip", |m: &mut Self| &mut m.longitudinal_slip)
                .unit("1")
                .display("%")
                .describe("ISO longitudinal slip (r omega - v)/max(|v|, low_speed_threshold): 0 rolling freely, -1 locked; the ABS's braking slip is its negative"),
            Variable::output("longitudinal_tire_force", |m: &mut Self| &mut m.tire_force)
                .unit("N")
                .depends_on(&["road_grade", "friction_scale"])
                .describe("Longitudinal tire force Fx from slip, forward positive (braking negative); 0 at rest, where static friction holds"),
            Variable::output("wheel_load", |m: &mut Self| &mut m.wheel_load)
                .unit("N")
                .depends_on(&["road_grade"])
                .describe("Vertical load on the tire, wheel_load_share m g cos(grade)"),
            Variable::output("rolling_resistance_force", |m: &mut Self| &mut m.rolling_resistance)
                .unit("N")
                .depends_on(&["road_grade"])
                .describe("Rolling-resistance force F_rr, negative when rolling forward; acts as the moment r F_rr on the wheel"),
            Variable::output("aerodynamic_drag", |m: &mut Self| &mut m.aerodynamic_drag)
                .unit("N")
                .depends_on(&["head_wind"])
                .describe("Aerodynamic drag force, positive against the direction of travel"),
            Variable::output("longitudinal_acceleration", |m: &mut Self| &mut m.longitudinal_acceleration)
                .unit("m/s2")
                .display("g")
                .depends_on(&["road_grade", "head_wind", "friction_scale"])
                .describe("Vehicle acceleration v', forward positive"),
            Variable::output("deceleration", |m: &mut Self| &mut m.deceleration)
                .unit("m/s2")
                .display("g")
                .depends_on(&["road_grade", "head_wind", "friction_scale"])
                .describe("Vehicle deceleration -v', positive when braking"),
            Variable::output("applied_brake_torque", |m: &mut Self| &mut m.applied_brake_torque)
                .unit("N.m")
                .depends_on(&["brake_torque"])
                .describe("Brake torque actually applied: brake_gain times the applied pressure plus brake_torque"),
            Variable::output("applied_brake_pressure", |m: &mut Self| &mut m.applied_brake_pressure)
                .unit("Pa")
                .display("bar")
                .describe("Brake pressure after hydraulics and ABS"),
        ]);
        variables.extend(WheelBrake::variables(
            |m: &mut Self| &mut m.wheel_brake,
            ["wheel_locked", "wheel_spin_direction"],
        ));
        variables.extend(Standstill::variables(|m: &mut Self| &mut m.standstill));
        variables
    }

    fn update_parameters(&mut self) {
        self.tire.update();
    }

    fn initialize(&mut self, x: &mut [f64]) {
        x.fill(0.0);
        x[SPEED] = self.initial_speed;
        x[WHEEL_SPEED] = (1.0 - self.initial_wheel_slip) * self.initial_speed / self.wheel.radius;
        self.wheel_brake.start(x[WHEEL_SPEED]);
    }

    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        let samples = self.abs.next_sample(t, self.standstill.stopped);
        [self.test_brake.next_breakpoint(t), samples].into_iter().flatten().reduce(f64::min)
    }

    fn derivatives(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        let conditions = self.conditions(t, x);
        let braking = conditions.braking;
        let at_rest = self.standstill.holds(Self::at_zero(x), conditions.held_at_rest);
        let balance = (!at_rest).then(|| self.with_forces(conditions, x[SPEED]));
        self.write_derivatives(x, braking, balance.as_ref(), dx);
    }

    fn event_indicators(&self, t: f64, x: &[f64], z: &mut [f64]) {
        let c = self.conditions(t, x);
        z[0] = self.abs.limit_indicator(x[VALVE_LAG], x[PRESSURE], c.commanded_pressure);
        z[1] = self.wheel_brake.indicator(x[WHEEL_SPEED], || {
            let (tire, rolling) = self.tire_forces(&c, x[SPEED]);
            (self.free_torque(tire, rolling), c.brake)
        });
        let speeds = [x[SPEED], x[WHEEL_SPEED] * self.wheel.radius];
        z[2] = self.standstill.indicator(&speeds, self.tire.low_speed, c.hold_margin);
        z[3] = if c.braking { 1.0 } else { -1.0 };
        let tire = self.tire.input(c.load, c.slip, 0.0, x[SPEED], self.friction_scale);
        z[4..6].copy_from_slice(&self.tire.kink_indicators(&tire));
    }

    fn discrete_update(&mut self, t: f64, x: &mut [f64]) {
        let b = self.balance(t, x);
        let c = &b.conditions;
        self.wheel_brake.update(&mut x[WHEEL_SPEED], b.free_torque, c.brake);
        let low = self.tire.low_speed;
        let slow =
            Standstill::slow(x[SPEED], low) && Standstill::slow(x[WHEEL_SPEED] * self.wheel.radius, low);
        if self.standstill.update(slow, c.held_at_rest) {
            x[SPEED] = 0.0;
            self.wheel_brake.lock(&mut x[WHEEL_SPEED]);
        }
        let slip = self.tire.longitudinal_slip(x[WHEEL_SPEED] * self.wheel.radius, x[SPEED]);
        self.abs.update(
            t,
            braking_slip(slip),
            x[SPEED],
            c.commanded_pressure,
            x[VALVE_LAG],
            &mut x[PRESSURE],
        );
        Standstill::reset_stopping(c.braking, &mut x[TRIP]);
    }

    crate::models::outputs_with_derivatives!();
}
