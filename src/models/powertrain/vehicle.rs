//! Vehicle with engine, torque converter and 4-speed automatic gearbox (book §4.4 and ch. 10; the
//! MathWorks `sldemo_autotrans` model, reference sheet §7.1), in SI:
//!
//! ```text
//! I_e ω_e'  = T_e(throttle, ω_e) − T_i                 engine + impeller, ω_e held in [ω_min, ω_max]
//! T_i = (ω_e / K(SR))²,  T_t = TR(SR) T_i,  SR = ω_t / ω_e,  ω_t = N_g N_fd v / r
//! T_out = N_g T_t,  T_drive = N_fd T_out
//! m v'      = (T_drive − T_brake s(v)) / r − F_roll − ½ ρ C_d A v|v| − m g sin(grade)
//! ```
//!
//! with s(v) = tanh(4 v / v_thr) the smooth sign that also shapes the rolling resistance.

use super::driveline::{ShiftSpeeds, ShiftState, Tables, GEARS, TABLE_FILES};
use super::tables::Location;
use crate::model::{Experiment, Lens, Model, Reads, StateVariable, Variable};
use crate::models::held::Held;
use crate::models::limits;
use crate::models::ranges::{Limits, Within, INERTIA, LENGTH, MASS, MAX_SPEED};
use crate::tire::smooth_sign;
use crate::units::STANDARD_GRAVITY;
use crate::units::{FOOT, MILE_PER_HOUR, POUND_FORCE, POUND_FORCE_FOOT, RPM};
use std::cell::Cell;
use std::path::Path;
use std::sync::Arc;

/// Benchmark vehicle inertia Iv [lbf·ft per rpm/s] at the wheel, and engine + impeller inertia Iei.
const VEHICLE_INERTIA_US: f64 = 12.094_147_857_312_47;
const ENGINE_INERTIA_US: f64 = 0.021_991_488_283_555_9;
/// Iv as a mass at the wheel radius Rw = 1 ft [kg]: kg m² = (lbf·ft per rpm/s) · POUND_FORCE_FOOT / RPM.
const VEHICLE_MASS: f64 = VEHICLE_INERTIA_US * POUND_FORCE_FOOT / RPM / (FOOT * FOOT);
/// Engine speeds the parameters accept [rad/s] (about 10 to 95 000 rpm): the speed ratio divides by
/// the engine speed, held at least at min_engine_speed.
const ENGINE_SPEED_RANGE: Limits = Limits { min: 1.0, max: 1e4 };
/// Standard sea-level air density [kg/m³] (ISA).
const AIR_DENSITY: f64 = 1.225;
/// The benchmark's aerodynamic load 0.02 lbf/mph² as c_d A [m²] at AIR_DENSITY, and an assumed frontal
/// area [m²] (only the product matters).
const DRAG_AREA: f64 = 2.0 * 0.02 * POUND_FORCE / (MILE_PER_HOUR * MILE_PER_HOUR) / AIR_DENSITY;
const FRONTAL_AREA: f64 = 2.0;

// Indices into the state vector.
const ENGINE_SPEED: usize = 0;
const VEHICLE_SPEED: usize = 1;
const DISTANCE: usize = 2;
/// Number of continuous states of the powertrain (for models that contain one).
pub const POWERTRAIN_STATES: usize = 3;
/// The powertrain's states [ω_e, v, s]: the engine_speed, vehicle_speed and distance outputs.
pub const POWERTRAIN_STATE_VARIABLES: [StateVariable; POWERTRAIN_STATES] = [
    crate::state_variable!(
        "engine_speed",
        "rad/s",
        "rad/s2",
        "Engine (and impeller) speed, held between min_engine_speed and max_engine_speed"
    ),
    crate::state_variable!("vehicle_speed", "m/s", "m/s2", "Vehicle speed v, forward positive"),
    crate::state_variable!(
        "distance",
        "m",
        "m/s",
        "Distance travelled since the start, the integral of the vehicle speed"
    ),
];

/// Accelerator and brake pedal positions [1], 0..1.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Pedals {
    pub throttle: f64,
    pub brake: f64,
}

/// The automatic-transmission vehicle: parameters, inputs and outputs.
#[derive(Debug, Clone, Default)]
pub struct Powertrain {
    /// Equivalent mass [kg]: the vehicle plus the rotating inertia of wheels and driveline.
    vehicle_mass: f64,
    wheel_radius: f64,
    final_drive_ratio: f64,
    gear_ratios: [f64; GEARS],
    /// Engine plus impeller [kg m²].
    engine_inertia: f64,
    /// Engine speed limits and start value [rad/s].
    min_engine_speed: f64,
    max_engine_speed: f64,
    initial_engine_speed: f64,
    initial_speed: f64,
    /// How long the schedule must ask for a shift before it happens [s].
    shift_delay: f64,
    rolling_resistance_coefficient: f64,
    /// Speed scale v_thr [m/s] of the smooth sign tanh(4 v / v_thr) of rolling resistance and brake.
    low_speed_threshold: f64,
    air_density: f64,
    drag_coefficient: f64,
    frontal_area: f64,
    max_brake_torque: f64,
    /// Table files that replace the shipped ones ("" = shipped), in the order of TABLE_FILES.
    table_files: [String; 4],
    tables: Arc<Tables>,
    /// −½ ρ c_d A [kg/m]: the aerodynamic drag is this times v|v|.
    drag_factor: f64,
    /// The gearbox's discrete state (table locals, so FMU state save/restore captures it).
    shift: ShiftState,
    /// The engine speed held at a limit (discrete state): 1 at max_engine_speed, -1 at
    /// min_engine_speed, 0 free.
    engine_limit: i32,
    /// Inputs: accelerator pedal and brake pedal [1], road grade [rad] (uphill positive).
    throttle: f64,
    brake: f64,
    road_grade: f64,
    // Memos (compared bit for bit) of values that change only with held inputs, the gear or the
    // state; `update_parameters` empties them, as they also depend on parameters and tables.
    /// Rolling resistance and grade force, held with the road grade.
    road_loads: Held<1, RoadLoads>,
    /// The engine map's throttle row, held with the throttle.
    engine_torque_row: Held<1, Location>,
    /// The engaged gear's shift speeds at the throttle, keyed by (gear, throttle).
    shift_speeds: Held<2, ShiftSpeeds>,
    /// The last operating point, keyed by (engine speed, vehicle speed, throttle, brake, road grade,
    /// gear): the end state of a step is evaluated by the discrete update, the outputs and the next
    /// step's first RK4 stage, once for all three.
    operating_point: Held<6, Outputs>,
    /// The intervals the last look-ups found on the converter's speed-ratio axis and the engine map's
    /// speed axis, where the next ones look first: the speeds move little between RK4 stages.
    speed_ratio_interval: Cell<usize>,
    engine_speed_interval: Cell<usize>,
    /// Built-in throttle step added to the throttle input from test_throttle_start on.
    test_throttle: f64,
    test_throttle_start: f64,
    out: Outputs,
}

/// The road loads that depend only on the road grade and parameters [N].
#[derive(Debug, Clone, Copy)]
struct RoadLoads {
    /// Rolling resistance −f_r m g cos(grade) before the smooth sign of the speed.
    rolling: f64,
    /// Grade force −m g sin(grade).
    grade: f64,
}

#[derive(Debug, Clone, Copy, Default)]
struct Outputs {
    throttle: f64,
    engine_speed: f64,
    engine_torque: f64,
    impeller_torque: f64,
    turbine_torque: f64,
    output_shaft_torque: f64,
    drive_torque: f64,
    applied_brake_torque: f64,
    speed_ratio: f64,
    vehicle_speed: f64,
    longitudinal_acceleration: f64,
    distance: f64,
}

impl Powertrain {
    /// Vehicle speed [m/s] in the state `x`.
    pub fn vehicle_speed(x: &[f64]) -> f64 {
        x[VEHICLE_SPEED]
    }

    /// Distance travelled [m] in the state `x`.
    pub fn distance(x: &[f64]) -> f64 {
        x[DISTANCE]
    }

    /// The driver's pedals at time `t` [s]: the throttle input plus the built-in step (limited to
    /// 0..1) and the brake input.
    fn driver_pedals(&self, t: f64) -> Pedals {
        let step = if t >= self.test_throttle_start { self.test_throttle } else { 0.0 };
        Pedals { throttle: (self.throttle + step).clamp(0.0, 1.0), brake: self.brake }
    }

    /// Turbine speed [rad/s] when the car drives at `speed` [m/s] in `gear`.
    fn turbine_speed(&self, gear: usize, speed: f64) -> f64 {
        self.gear_ratios[gear - 1] * self.final_drive_ratio * speed / self.wheel_radius
    }

    /// Rolling resistance (before the smooth sign) and grade force [N] at the road grade input.
    fn road_loads(&self) -> RoadLoads {
        self.road_loads.of([self.road_grade], |[angle]| {
            let (sin, cos) = angle.sin_cos();
            let weight = self.vehicle_mass * STANDARD_GRAVITY;
            RoadLoads { rolling: -self.rolling_resistance_coefficient * (weight * cos), grade: -weight * sin }
        })
    }

    /// The engaged gear's shift speeds [m/s] at `throttle` [1].
    fn shift_speeds(&self, throttle: f64) -> ShiftSpeeds {
        let gear = self.shift.gear();
        self.shift_speeds
            .of([gear as f64, throttle], |[_, throttle]| self.tables.shift_speeds(gear, throttle))
    }

    /// Every torque, force and acceleration in state `x` with the pedals at `pedals`, evaluated
    /// once per state and pedals.
    fn operating_point(&self, x: &[f64], pedals: Pedals) -> Outputs {
        let (engine_speed, speed) = (x[ENGINE_SPEED], x[VEHICLE_SPEED]);
        let key =
            [engine_speed, speed, pedals.throttle, pedals.brake, self.road_grade, self.shift.gear as f64];
        let at = self.operating_point.of(key, |_| self.evaluate_operating_point(engine_speed, speed, pedals));
        Outputs { distance: x[DISTANCE], ..at }
    }

    /// [`Self::operating_point`] computed afresh (without the distance, which no force depends on).
    fn evaluate_operating_point(&self, engine_speed: f64, speed: f64, pedals: Pedals) -> Outputs {
        let gear = self.shift.gear();
        let throttle = pedals.throttle;
        let speed_ratio = self.turbine_speed(gear, speed) / engine_speed;
        let converter = self.tables.converter(engine_speed, speed_ratio, &self.speed_ratio_interval);
        let output_shaft_torque = self.gear_ratios[gear - 1] * converter.turbine;
        let drive_torque = self.final_drive_ratio * output_shaft_torque;
        // The smooth sign of the speed, shared by the brake and the rolling resistance.
        let direction = smooth_sign(speed, self.low_speed_threshold);
        let brake_torque = pedals.brake * self.max_brake_torque * direction;
        let loads = self.road_loads();
        let aero = self.drag_factor * speed * speed.abs();
        let engine_map = &self.tables.engine_torque;
        let throttle_row = self.engine_torque_row.of([throttle], |[throttle]| engine_map.row(throttle));
        Outputs {
            throttle,
            engine_speed,
            engine_torque: engine_map.eval_in_row(throttle_row, engine_speed, &self.engine_speed_interval),
            impeller_torque: converter.impeller,
            turbine_torque: converter.turbine,
            output_shaft_torque,
            drive_torque,
            applied_brake_torque: brake_torque,
            speed_ratio,
            vehicle_speed: speed,
            longitudinal_acceleration: ((drive_torque - brake_torque) / self.wheel_radius
                + loads.rolling * direction
                + aero
                + loads.grade)
                / self.vehicle_mass,
            distance: 0.0,
        }
    }

    /// `engine_speed` [rad/s] held between the limits. Not `clamp`, which panics if the limits cross:
    /// `validate` refuses such limits, and this stays panic-free on any path that might skip it.
    fn engine_speed_within_limits(&self, engine_speed: f64) -> f64 {
        engine_speed.max(self.min_engine_speed).min(self.max_engine_speed)
    }

    /// The rate [rad/s²] the engine and impeller torques give the engine speed.
    fn engine_torque_rate(&self, op: &Outputs) -> f64 {
        (op.engine_torque - op.impeller_torque) / self.engine_inertia
    }

    /// The engine speed's rate [rad/s²]: zero while held at a speed limit.
    fn engine_acceleration(&self, op: &Outputs) -> f64 {
        if self.engine_limit == 0 {
            self.engine_torque_rate(op)
        } else {
            0.0
        }
    }

    /// Keeps the engine speed within its limits and holds it at the limit it has reached while the
    /// torques push it further.
    fn hold_engine_speed(&mut self, x: &mut [f64], pedals: Pedals) {
        x[ENGINE_SPEED] = self.engine_speed_within_limits(x[ENGINE_SPEED]);
        let rate = self.engine_torque_rate(&self.operating_point(x, pedals));
        let (min, max) = (self.min_engine_speed, self.max_engine_speed);
        self.engine_limit = limits::held_limit(&mut x[ENGINE_SPEED], min, max, rate);
    }

    /// The event indicators in state `x` with the pedals at `pedals`: [engine-speed limits, shift
    /// schedule]. The first reaches 0 where the free engine speed reaches a limit, and turns negative
    /// where the torques of an engine held at a limit turn back; the second is the distance of the
    /// vehicle speed to the engaged gear's up- and downshift speeds, negative while the schedule asks
    /// for a shift.
    pub fn indicators(&self, x: &[f64], pedals: Pedals, z: &mut [f64]) {
        // The torque rate matters only while held: computed only then.
        let rate = if self.engine_limit == 0 {
            0.0
        } else {
            self.engine_torque_rate(&self.operating_point(x, pedals))
        };
        let (min, max) = (self.min_engine_speed, self.max_engine_speed);
        z[0] = limits::limit_indicator(self.engine_limit, x[ENGINE_SPEED], min, max, rate);
        z[1] = self.shift_speeds(pedals.throttle).margin(x[VEHICLE_SPEED]);
    }

    fn out(&mut self) -> &mut Outputs {
        &mut self.out
    }

    /// dx/dt in state `x` with the pedals at `pedals`.
    pub fn rates(&self, x: &[f64], pedals: Pedals, dx: &mut [f64]) {
        self.write_rates(x, &self.operating_point(x, pedals), dx);
    }

    /// dx/dt in state `x` at its operating point `op`.
    #[inline(always)]
    fn write_rates(&self, x: &[f64], op: &Outputs, dx: &mut [f64]) {
        dx[ENGINE_SPEED] = self.engine_acceleration(op);
        dx[VEHICLE_SPEED] = op.longitudinal_acceleration;
        dx[DISTANCE] = x[VEHICLE_SPEED];
    }

    /// Computes the outputs in state `x` with the pedals at `pedals`, and writes dx/dt there to
    /// `derivatives` if Some.
    pub fn record(&mut self, x: &[f64], pedals: Pedals, derivatives: Option<&mut [f64]>) {
        self.out = self.operating_point(x, pedals);
        if let Some(dx) = derivatives {
            self.write_rates(x, &self.out, dx);
        }
    }

    fn outputs_at(&mut self, t: f64, x: &[f64], derivatives: Option<&mut [f64]>) {
        self.record(x, self.driver_pedals(t), derivatives);
    }

    /// The discrete part at an instant `t` [s] (a breakpoint or a sign change of an event
    /// indicator): the engine-speed limits and the shift logic at the throttle of `pedals`.
    pub fn shift(&mut self, t: f64, x: &mut [f64], pedals: Pedals) {
        self.hold_engine_speed(x, pedals);
        let request = self.shift_speeds(pedals.throttle).request(x[VEHICLE_SPEED]);
        self.shift.update(t, request, self.shift_delay);
    }

    /// Parameters, the road-grade input and every output except the throttle: what a model that drives
    /// the throttle and brake itself (AccVehicle) exposes of the powertrain held at `outer`.
    pub fn vehicle_variables<M: 'static>(outer: impl Lens<M, Powertrain>) -> Vec<Variable<M>> {
        let gear_ratio = |k: usize, name: &'static str, start: f64, describe: &'static str| {
            Variable::parameter(name, start, move |p: &mut Powertrain| &mut p.gear_ratios[k])
                .unit("1")
                .positive()
                .describe(describe)
        };
        let table_file = |k: usize, name: &'static str, describe: &'static str| {
            Variable::parameter(name, String::new(), move |p: &mut Powertrain| &mut p.table_files[k])
                .describe(describe)
        };
        let o = Self::out;
        let variables: Vec<Variable<Powertrain>> = vec![
            Variable::parameter("vehicle_mass", VEHICLE_MASS, |p: &mut Self| &mut p.vehicle_mass)
                .unit("kg")
                .within(MASS)
                .describe("Equivalent vehicle mass: the benchmark's vehicle inertia at the wheel radius, including wheels and driveline; also used for weight and grade force"),
            Variable::parameter("wheel_radius", FOOT, |p: &mut Self| &mut p.wheel_radius)
                .unit("m")
                .display("mm")
                .within(LENGTH)
                .describe("Rolling radius of the driven wheels"),
            Variable::parameter("final_drive_ratio", 3.23, |p: &mut Self| &mut p.final_drive_ratio)
                .unit("1")
                .positive()
                .describe("Final drive (differential) ratio: gearbox output speed / wheel speed"),
            gear_ratio(0, "gear_ratio_1", 2.393, "Gearbox ratio in 1st gear: turbine speed / output shaft speed"),
            gear_ratio(1, "gear_ratio_2", 1.450, "Gearbox ratio in 2nd gear"),
            gear_ratio(2, "gear_ratio_3", 1.000, "Gearbox ratio in 3rd gear"),
            gear_ratio(3, "gear_ratio_4", 0.677, "Gearbox ratio in 4th gear (0.677; 0.667 is a circulating transcription error)"),
            Variable::parameter("engine_inertia", ENGINE_INERTIA_US * POUND_FORCE_FOOT / RPM, |p: &mut Self| &mut p.engine_inertia)
                .unit("kg.m2")
                .within(INERTIA)
                .describe("Moment of inertia of engine and torque-converter impeller"),
            Variable::parameter("min_engine_speed", 600.0 * RPM, |p: &mut Self| &mut p.min_engine_speed)
                .unit("rad/s")
                .display("rpm")
                .within(ENGINE_SPEED_RANGE)
                .describe("Lower limit of the engine speed (the engine speed integrator saturates here)"),
            Variable::parameter("max_engine_speed", 6000.0 * RPM, |p: &mut Self| &mut p.max_engine_speed)
                .unit("rad/s")
                .display("rpm")
                .within(ENGINE_SPEED_RANGE)
                .describe("Upper limit of the engine speed (the engine speed integrator saturates here)"),
            Variable::parameter("initial_engine_speed", 1000.0 * RPM, |p: &mut Self| &mut p.initial_engine_speed)
                .unit("rad/s")
                .display("rpm")
                .within(ENGINE_SPEED_RANGE)
                .describe("Engine speed at the start; raised to the turbine speed if the car starts rolling faster, and held within the limits"),
            Variable::parameter("initial_speed", 0.0, |p: &mut Self| &mut p.initial_speed)
                .unit("m/s")
                .display("km/h")
                .non_negative()
                .max(MAX_SPEED)
                .describe("Vehicle speed at the start; the starting gear follows from the upshift schedule"),
            Variable::parameter("shift_delay", 0.08, |p: &mut Self| &mut p.shift_delay)
                .unit("s")
                .non_negative()
                .describe("The schedule must ask for a shift this long without interruption before the gearbox shifts (debounce)"),
            Variable::parameter("rolling_resistance_coefficient", 40.0 * POUND_FORCE / (VEHICLE_MASS * STANDARD_GRAVITY), |p: &mut Self| {
                &mut p.rolling_resistance_coefficient
            })
            .unit("1")
            .non_negative()
            .describe("Constant rolling-resistance coefficient f_r: F_roll = f_r m g cos(grade)"),
            Variable::parameter("low_speed_threshold", 0.1, |p: &mut Self| &mut p.low_speed_threshold)
                .unit("m/s")
                .display("km/h")
                .positive()
                .describe("Speed scale v_thr of tanh(4 v / v_thr), the smooth sign with which rolling resistance and brake oppose the motion (so they never push the car backwards)"),
            Variable::parameter("air_density", AIR_DENSITY, |p: &mut Self| &mut p.air_density)
                .unit("kg/m3")
                .non_negative()
                .describe("Air density rho"),
            Variable::parameter("drag_coefficient", DRAG_AREA / FRONTAL_AREA, |p: &mut Self| &mut p.drag_coefficient)
                .unit("1")
                .non_negative()
                .describe("Aerodynamic drag coefficient c_d: F_aero = 1/2 rho c_d A v|v|"),
            Variable::parameter("frontal_area", FRONTAL_AREA, |p: &mut Self| &mut p.frontal_area)
                .unit("m2")
                .non_negative()
                .describe("Frontal area A the drag coefficient refers to"),
            Variable::parameter("max_brake_torque", 4000.0, |p: &mut Self| &mut p.max_brake_torque)
                .unit("N.m")
                .non_negative()
                .describe("Brake torque at all wheels together at brake = 1"),
            table_file(0, "engine_torque_table", "CSV file with the engine torque map; empty: resources/engine_torque.csv"),
            table_file(1, "torque_converter_table", "CSV file with the torque converter tables; empty: resources/torque_converter.csv"),
            table_file(2, "upshift_table", "CSV file with the upshift schedule; empty: resources/upshift_schedule.csv"),
            table_file(3, "downshift_table", "CSV file with the downshift schedule; empty: resources/downshift_schedule.csv"),
            Variable::input("road_grade", 0.0, |p: &mut Self| &mut p.road_grade)
                .unit("rad")
                .display("deg")
                .min(-0.5)
                .max(0.5)
                .describe("Road grade angle, uphill positive"),
            Variable::output("engine_speed", move |p: &mut Self| &mut o(p).engine_speed)
                .unit("rad/s")
                .display("rpm")
                .describe("Engine (and impeller) speed"),
            Variable::output("engine_torque", move |p: &mut Self| &mut o(p).engine_torque)
                .unit("N.m")
                .depends_on(&["throttle"])
                .describe("Engine torque from the map at the throttle and engine speed"),
            Variable::output("impeller_torque", move |p: &mut Self| &mut o(p).impeller_torque)
                .unit("N.m")
                .describe("Torque the torque converter takes from the engine: (engine speed / K)^2"),
            Variable::output("turbine_torque", move |p: &mut Self| &mut o(p).turbine_torque)
                .unit("N.m")
                .describe("Torque converter output (turbine) torque: torque ratio times impeller torque"),
            Variable::output("output_shaft_torque", move |p: &mut Self| &mut o(p).output_shaft_torque)
                .unit("N.m")
                .describe("Gearbox output shaft torque: gear ratio times turbine torque"),
            Variable::output("drive_torque", move |p: &mut Self| &mut o(p).drive_torque)
                .unit("N.m")
                .describe("Drive torque at the wheels: final drive ratio times output shaft torque"),
            Variable::output("applied_brake_torque", move |p: &mut Self| &mut o(p).applied_brake_torque)
                .unit("N.m")
                .depends_on(&["brake"])
                .describe("Brake torque acting against the motion: brake * max_brake_torque * tanh(4 v / v_thr)"),
            Variable::output("speed_ratio", move |p: &mut Self| &mut o(p).speed_ratio)
                .unit("1")
                .describe("Torque converter speed ratio: turbine speed / engine speed"),
            Variable::output("gear", |p: &mut Self| &mut p.shift.gear).describe("Engaged gear, 1 to 4"),
            Variable::output("vehicle_speed", move |p: &mut Self| &mut o(p).vehicle_speed)
                .unit("m/s")
                .display("km/h")
                .describe("Vehicle speed"),
            Variable::output("longitudinal_acceleration", move |p: &mut Self| &mut o(p).longitudinal_acceleration)
                .unit("m/s2")
                .display("g")
                .depends_on(&["brake", "road_grade"])
                .describe("Vehicle acceleration v', forward positive"),
            Variable::output("distance", move |p: &mut Self| &mut o(p).distance)
                .unit("m")
                .describe("Distance travelled since the start"),
            Variable::local("shift_request", |p: &mut Self| &mut p.shift.request)
                .describe("Shift the schedule asks for and the gearbox waits out: +1 up, -1 down, 0 none"),
            Variable::local("shift_requested_at", |p: &mut Self| &mut p.shift.requested_at)
                .discrete()
                .unit("s")
                .describe("Time at which shift_request was first asked for"),
            Variable::local("engine_speed_limit", |p: &mut Self| &mut p.engine_limit)
                .describe("Engine speed held at a limit (discrete state): 1 at max_engine_speed, -1 at min_engine_speed, 0 free"),
        ];
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }

    /// The driver's inputs (throttle and brake pedal), the built-in throttle step and the total throttle.
    fn driver_variables() -> Vec<Variable<Powertrain>> {
        vec![
            Variable::input("throttle", 0.0, |p: &mut Self| &mut p.throttle)
                .unit("1")
                .display("%")
                .min(0.0)
                .max(1.0)
                .describe("Accelerator pedal, 0 to 1 (added to the built-in test_throttle step)"),
            Variable::input("brake", 0.0, |p: &mut Self| &mut p.brake)
                .unit("1")
                .display("%")
                .min(0.0)
                .max(1.0)
                .describe("Brake pedal, 0 to 1 of max_brake_torque"),
            Variable::parameter("test_throttle", 0.6, |p: &mut Self| &mut p.test_throttle)
                .unit("1")
                .display("%")
                .min(0.0)
                .max(1.0)
                .describe("Built-in throttle step added to the throttle input from test_throttle_start on; set 0 when a master drives the throttle"),
            Variable::parameter("test_throttle_start", 0.0, |p: &mut Self| &mut p.test_throttle_start)
                .unit("s")
                .describe("Time of the built-in throttle step"),
            Variable::output("throttle_total", |p: &mut Self| &mut p.out.throttle)
                .unit("1")
                .display("%")
                .depends_on(&["throttle"])
                .describe("Throttle acting on the engine: throttle input plus test step, limited to 0..1"),
        ]
    }
}

impl Model for Powertrain {
    const IDENTIFIER: &'static str = "Powertrain";
    const DESCRIPTION: &'static str =
        "Vehicle with engine map, torque converter, 4-speed automatic gearbox with shift schedule, final drive, road load and brake";
    const DOCUMENTATION: &'static str = "The automatic-transmission vehicle of the book's powertrain chapter, as in the MathWorks sldemo_autotrans model (the ARCH-COMP AT benchmark), in SI units. States: engine speed, vehicle speed and distance; the gearbox's discrete state (gear, pending shift and the time it was first asked for) is kept in table variables.

Engine: the engine inertia (with the impeller) times the engine's angular acceleration equals the engine torque from the map over throttle and engine speed minus the impeller torque. The engine speed is held between min_engine_speed and max_engine_speed (600 and 6000 rpm): the integrator saturates there. Torque converter: the speed ratio SR is turbine speed over engine speed; the impeller torque is (engine speed / K(SR))^2 with the capacity factor K, and the turbine torque is the torque ratio TR(SR) times the impeller torque. Gearbox: the output shaft torque is the gear ratio times the turbine torque and the turbine turns at gear ratio times output shaft speed; the final drive multiplies once more. Vehicle: the equivalent mass times the acceleration equals drive torque minus brake torque over the wheel radius, minus rolling resistance f_r m g cos(grade), aerodynamic drag 1/2 rho C_d A v|v| and the grade force m g sin(grade). Rolling resistance and brake oppose the motion through the smooth sign tanh(4 v / v_thr) (v_thr = low_speed_threshold), so neither pushes the car backwards; held by the brake against the converter's creep torque the car creeps at a small fraction of v_thr. No division by a speed that can be zero: the engine speed is at least min_engine_speed.

Tables: engine torque, capacity factor and torque ratio, and the shift schedules are CSV files in resources/ (engine_torque.csv, torque_converter.csv, upshift_schedule.csv, downshift_schedule.csv), written in the source's US units with the unit of every value in brackets; they are converted to SI when read. Between breakpoints the tables interpolate linearly; beyond them they extrapolate linearly, as Simulink's lookup tables do by default. The string parameters engine_torque_table, torque_converter_table, upshift_table and downshift_table name replacement files in the same format.

Shift logic (the sldemo_autotrans Stateflow chart): out of gear g the gearbox asks to shift up when the vehicle speed exceeds the upshift speed of g at the current throttle and to shift down when it is below the downshift speed; a shift happens once it has been asked for without interruption for shift_delay (0.08 s), then the thresholds of the new gear apply. The request changes where the vehicle speed crosses a shift speed, a state event (event indicator) located inside the integration step in Co-Simulation (to 1e-12 s) and by the importer's root finder in Model Exchange; the delay runs from that instant, and its end is a breakpoint, so the shift happens exactly then. The engine speed is held at min_engine_speed or max_engine_speed from the instant it reaches one (another state event) until the torques turn back. Because these instants do not depend on the communication points, the gear history does not depend on the communication step. The tables are refused unless every upshift speed lies above the downshift speed back into that gear at every throttle (hysteresis), so the gearbox never hunts at a constant speed and throttle. The starting gear follows from the upshift schedule at the initial speed.

Built-in test: test_throttle (60 %) is added to the throttle input from test_throttle_start (0 s) on: the default experiment is the book's throttle step with the 1-2, 2-3 and 3-4 upshifts. Set test_throttle = 0 when a master drives the throttle.";
    const PARAMETER_SOURCE: &'static str = "MathWorks sldemo_autotrans example = ARCH-COMP AT benchmark (reference sheet section 7.1; tables also in github.com/ismailbennani/zlscheck arch/arch20/models/at): engine map, converter K and TR, shift schedules, gear ratios 2.393/1.450/1.000/0.677, final drive 3.23, Iei = 0.0219914882835559 lbf.ft/(rpm/s), Iv = 12.09414785731247 lbf.ft/(rpm/s) at Rw = 1 ft (as an equivalent mass), load 40 lbf + 0.02 lbf/mph^2 (as f_r, and as c_d A with rho = 1.225 kg/m3 and an assumed frontal area of 2 m2), engine speed 600..6000 rpm starting at 1000 rpm, shift delay 0.08 s. Assumed: max_brake_torque 4000 N.m (about 0.8 g on this vehicle; the benchmark's brake range 0..325 lbf.ft is a test-input range, not a brake capacity).";
    const STATES: usize = POWERTRAIN_STATES;
    /// Engine-speed limits, shift schedule.
    const EVENT_INDICATORS: usize = 2;
    const STATE_VARIABLES: &'static [StateVariable] = &POWERTRAIN_STATE_VARIABLES;
    /// The engine reads its torque map (throttle) and the converter (both speeds); the vehicle the
    /// converter, the brake and the road loads (grade); the distance the speed.
    const DERIVATIVE_DEPENDENCIES: Option<&'static [Reads]> = Some(&[
        &[&["engine_speed", "vehicle_speed", "throttle"]],
        &[&["engine_speed", "vehicle_speed", "brake", "road_grade"]],
        &[&["vehicle_speed"]],
    ]);
    const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 30.0, step_size: 0.01 };
    const RESOURCES: &'static [(&'static str, &'static [u8])] = &TABLE_FILES;

    fn variables() -> Vec<Variable<Self>> {
        let mut variables = Self::driver_variables();
        variables.extend(Self::vehicle_variables(|p: &mut Self| p));
        variables
    }

    fn validate(&self) -> Result<(), String> {
        if self.min_engine_speed >= self.max_engine_speed {
            return Err(format!(
                "min_engine_speed {} rad/s must be below max_engine_speed {} rad/s",
                self.min_engine_speed, self.max_engine_speed
            ));
        }
        Ok(())
    }

    fn load_resources(&mut self, resources: Option<&Path>) -> Result<(), String> {
        self.tables = Arc::new(Tables::load(&self.table_files, resources)?);
        Ok(())
    }

    /// The drag factor, and the memos emptied: their values depend on parameters and tables.
    fn update_parameters(&mut self) {
        self.drag_factor = -0.5 * self.air_density * self.drag_coefficient * self.frontal_area;
        self.road_loads = Held::default();
        self.engine_torque_row = Held::default();
        self.shift_speeds = Held::default();
        self.operating_point = Held::default();
    }

    fn initialize(&mut self, x: &mut [f64]) {
        let speed = self.initial_speed;
        let gear = self.tables.starting_gear(speed, self.driver_pedals(0.0).throttle);
        let engine_speed = self.initial_engine_speed.max(self.turbine_speed(gear, speed));
        x[ENGINE_SPEED] = engine_speed;
        x[VEHICLE_SPEED] = speed;
        x[DISTANCE] = 0.0;
        self.shift = ShiftState::engaged(gear);
        self.hold_engine_speed(x, self.driver_pedals(0.0));
    }

    /// The end of a pending shift delay, and the built-in throttle step.
    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        let step = (self.test_throttle != 0.0).then_some(self.test_throttle_start);
        [self.shift.due(self.shift_delay), step].into_iter().flatten().filter(|&b| b > t).reduce(f64::min)
    }

    fn derivatives(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        self.rates(x, self.driver_pedals(t), dx);
    }

    fn event_indicators(&self, t: f64, x: &[f64], z: &mut [f64]) {
        self.indicators(x, self.driver_pedals(t), z);
    }

    crate::models::outputs_with_derivatives!();

    fn discrete_update(&mut self, t: f64, x: &mut [f64]) {
        self.shift(t, x, self.driver_pedals(t));
    }
}
