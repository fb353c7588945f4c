//! What Bicycle2Dof and YawRoll3Dof share: the single-track (bicycle) vehicle in the road plane with its
//! axle tires, speed, steering, disturbances and steady-state handling characteristics.
//!
//! # Signs (ISO 8855, the same as the tire library)
//!
//! x forward, y left, yaw and steer angles left positive. The slip angle of an axle is the ISO one,
//! `α = atan(v_cy / v_cx) − δ` with the velocity (v_cx, v_cy) of the axle centre in body axes; the
//! linear tires use its small-angle form `α = v_cy / V − δ` and `Fy = −C α`. Rajamani and Gillespie write
//! `α_R = δ − v_cy / V = −α` and `Fy = +C α_R`: the equations of motion are the same.
//!
//! ```text
//! α_f = (v_y + l_f r)/V − δ        α_r = (v_y − l_r r)/V          F_yf = −C_f α_f    F_yr = −C_r α_r
//! ΣF_y = F_yf + F_yr + Y + Y_w      ΣM_z = l_f F_yf − l_r F_yr + l_s Y + l_w Y_w
//! ```
//!
//! C_f and C_r are **per axle** (both tires). With a nonlinear tire model of the tire library
//! ([`AxleTireModel`]) each axle carries two library tires with the exact slip angle
//! `atan2(v_cy, V) − δ`; their force is turned into body axes by cos δ at the front.
//!
//! Y is the side-force disturbance acting l_s ahead of the CG, Y_w the aerodynamic side force of a
//! side wind acting l_w ahead of the CG (Abe ch. 4): `Y_w = ½ ρ S (V² + v_w²) c_Yβ β_w`, with the
//! aerodynamic yaw angle `β_w = atan2(v_w, V)`. Abe's exercise gives a constant c_y = 0.96 for its one
//! gust; written as a slope per radian of β_w it vanishes without wind and changes sign with it.

use super::path::Path;
use super::steering::Steering;
use crate::fmi_enum;
use crate::model::{Lens, StateVariable, Variable};
use crate::models::held::Held;
use crate::models::ranges::{Within, CORNERING_STIFFNESS, INERTIA, LENGTH, MASS, MAX_SPEED};
use crate::tire::{iso_slip_angle, Dugoff, MagicFormula, TireInput, TireModel, TireModelKind};
use crate::units::STANDARD_GRAVITY;

fmi_enum! {
    /// Where the forward speed comes from.
    #[derive(Default)]
    pub enum SpeedSource: "SpeedSource" {
        #[default]
        Parameter = "parameter", "the tunable parameter vehicle_speed",
        Input = "input", "the input longitudinal_speed, held over each communication step",
    }
}

fmi_enum! {
    /// The sign of the understeer gradient: which of the characteristic and critical speeds exists.
    #[derive(Default)]
    pub enum SteerCharacteristic: "SteerCharacteristic" {
        #[default]
        Understeer = "understeer", "K > 0: a characteristic speed sqrt(L/K), no critical speed (stable at every speed)",
        Neutral = "neutral", "K = 0 (or so small that sqrt(L/|K|) overflows): neither speed exists",
        Oversteer = "oversteer", "K < 0: a critical speed sqrt(-L/K) above which the car is unstable, no characteristic speed",
    }
}

fmi_enum! {
    /// The lateral tire force model of both axles.
    #[derive(Default)]
    pub enum AxleTireModel: "AxleTireModel" {
        #[default]
        Linear = "linear", "linear tires: F_y = -C alpha per axle with the small-angle slip angle (the textbook model)",
        Dugoff = "dugoff", "Dugoff tire of the tire library, cornering stiffness C/2 per tire, saturating at friction_coefficient times the tire load",
        MagicFormula = "magic_formula", "Magic Formula tire of the tire library (Pacejka Table A3.1, made symmetric), cornering stiffness C/2 per tire at the static load",
    }
}

/// The library tire of an axle for `model`, with cornering stiffness `stiffness` / 2 per tire at the
/// static tire load `tire_load` [N]; None for the model's own linear tires.
///
/// The Magic Formula set is Pacejka's Table A3.1 without the shifts at zero slip angle (pHy1, pHy2,
/// pVy1, pVy2) and the sign-dependent curvature pEy3, so that left and right turns are alike and a
/// straight-running car has no side force; pKy1 is scaled to the vehicle's cornering stiffness.
fn library_tire(model: AxleTireModel, stiffness: f64, tire_load: f64) -> Option<TireModelKind> {
    let per_tire = 0.5 * stiffness;
    match model {
        AxleTireModel::Linear => None,
        AxleTireModel::Dugoff => {
            Some(TireModelKind::Dugoff(Dugoff { cornering_stiffness: per_tire, ..Dugoff::default() }))
        }
        AxleTireModel::MagicFormula => {
            let mut tire = MagicFormula::table_a3_1();
            let c = &mut tire.coefficients;
            (c.p_hy1, c.p_hy2, c.p_vy1, c.p_vy2, c.p_ey3) = (0.0, 0.0, 0.0, 0.0, 0.0);
            let own_stiffness = tire.cornering_stiffness(tire_load, 0.0).abs();
            tire.coefficients.p_ky1 *= per_tire / own_stiffness;
            Some(TireModelKind::MagicFormula(Box::new(tire)))
        }
    }
}

/// The steady-state handling characteristics of the linear single-track model (reference sheet §4.3),
/// C_f and C_r per axle, L = l_f + l_r.
#[derive(Debug, Clone, Default)]
pub struct SteadyState {
    /// K = (m/L)(l_r/C_f − l_f/C_r) [rad/(m/s²)], > 0 understeer.
    pub understeer_gradient: f64,
    /// Understeer, neutral or oversteer: which of the two speeds below exists.
    pub steer_characteristic: SteerCharacteristic,
    /// sqrt(L/K) for an understeering car, else 0 (none) [m/s].
    pub characteristic_speed: f64,
    /// sqrt(−L/K) for an oversteering car, else 0 (none) [m/s].
    pub critical_speed: f64,
    /// r/δ = V/(L + K V²) [1/s].
    pub yaw_rate_gain: f64,
    /// β/δ = (l_r/L − m l_f V²/(C_r L²))/(1 + K V²/L) [1].
    pub sideslip_gain: f64,
    /// a_y/δ = V²/(L + K V²) [m/s² per rad].
    pub lateral_acceleration_gain: f64,
    /// (l_r C_r − l_f C_f)/(L (C_f + C_r)) [1], > 0 understeer.
    pub static_margin: f64,
    /// Distance of the neutral steer point behind the CG, (l_r C_r − l_f C_f)/(C_f + C_r) [m].
    pub neutral_steer_point: f64,
    /// 1 + K V²/L > 0: the free motion at speed V decays.
    pub directionally_stable: bool,
}

impl SteadyState {
    /// The characteristics of `vehicle` at its parameter speed. Every value is finite for parameters
    /// within their ranges: a speed that does not exist is 0 (with `steer_characteristic` saying
    /// why), and the gains, unbounded at the critical speed itself, are 0 there.
    pub fn of(vehicle: &SingleTrack) -> Self {
        let (m, lf, lr) = (vehicle.mass, vehicle.cg_to_front_axle, vehicle.cg_to_rear_axle);
        let (cf, cr) = (vehicle.front_cornering_stiffness, vehicle.rear_cornering_stiffness);
        let speed = vehicle.speed.parameter;
        let wheelbase = lf + lr;
        let k = m / wheelbase * (lr / cf - lf / cr);
        let speed_squared = (wheelbase / k).abs();
        let steer_characteristic = match k {
            _ if k == 0.0 || !speed_squared.is_finite() => SteerCharacteristic::Neutral,
            _ if k > 0.0 => SteerCharacteristic::Understeer,
            _ => SteerCharacteristic::Oversteer,
        };
        let speed_if = |kind: SteerCharacteristic| {
            if steer_characteristic == kind {
                speed_squared.sqrt()
            } else {
                0.0
            }
        };
        let steer_per_curvature = wheelbase + k * speed * speed;
        let gain = |value: f64| if value.is_finite() { value } else { 0.0 };
        SteadyState {
            understeer_gradient: k,
            steer_characteristic,
            characteristic_speed: speed_if(SteerCharacteristic::Understeer),
            critical_speed: speed_if(SteerCharacteristic::Oversteer),
            yaw_rate_gain: gain(speed / steer_per_curvature),
            sideslip_gain: gain(
                (lr / wheelbase - m * lf * speed * speed / (cr * wheelbase * wheelbase))
                    / (steer_per_curvature / wheelbase),
            ),
            lateral_acceleration_gain: gain(speed * speed / steer_per_curvature),
            static_margin: (lr * cr - lf * cf) / (wheelbase * (cf + cr)),
            neutral_steer_point: (lr * cr - lf * cf) / (cf + cr),
            directionally_stable: steer_per_curvature > 0.0,
        }
    }
}

/// Forward speed: a parameter or a held input, regularised in the slip angles.
#[derive(Debug, Clone, Default)]
pub struct Speed {
    /// V [m/s] when `source` is the parameter; also the speed of the steady-state characteristics.
    pub parameter: f64,
    pub source: SpeedSource,
    /// V [m/s] when `source` is the input.
    pub input: f64,
    /// Slip angles divide by max(V, minimum) [m/s].
    pub minimum: f64,
}

impl Speed {
    /// The forward speed V in use [m/s].
    pub fn current(&self) -> f64 {
        match self.source {
            SpeedSource::Parameter => self.parameter,
            SpeedSource::Input => self.input,
        }
    }
}

/// Side-force and side-wind disturbances (Abe ch. 4).
#[derive(Debug, Clone, Default)]
pub struct Disturbance {
    /// Y [N], to the left (input).
    pub side_force: f64,
    /// l_s [m]: where Y acts, ahead of the CG.
    pub side_force_distance: f64,
    /// v_w [m/s]: lateral wind velocity, towards +y (a wind from the right) (input).
    pub side_wind_speed: f64,
    /// ρ [kg/m³].
    pub air_density: f64,
    /// S [m²]: reference area of the side-force coefficient.
    pub reference_area: f64,
    /// c_Yβ [1/rad]: side-force coefficient per radian of aerodynamic yaw angle.
    pub side_force_coefficient_slope: f64,
    /// l_w [m]: where Y_w acts (centre of pressure), ahead of the CG.
    pub side_wind_distance: f64,
    /// β_w for the wind speed and forward speed of the step (both held over it).
    aerodynamic_yaw_angle: Held<2, f64>,
}

impl Disturbance {
    /// Aerodynamic side force Y_w [N] at forward speed `speed` [m/s].
    pub fn wind_force(&self, speed: f64) -> f64 {
        let v_w = self.side_wind_speed;
        // Without wind atan2(v_w, V ≥ 0) is v_w itself (±0), and the test is cheaper than the memo's.
        let aerodynamic_yaw_angle = if v_w == 0.0 {
            v_w
        } else {
            self.aerodynamic_yaw_angle.of([v_w, speed], |[v_w, speed]| v_w.atan2(speed))
        };
        0.5 * self.air_density
            * self.reference_area
            * (speed * speed + v_w * v_w)
            * self.side_force_coefficient_slope
            * aerodynamic_yaw_angle
    }
}

/// Start values of the vehicle parameters of a model.
#[derive(Debug, Clone)]
pub struct VehicleDefaults {
    pub mass: f64,
    pub yaw_inertia: f64,
    pub cg_to_front_axle: f64,
    pub cg_to_rear_axle: f64,
    /// Per axle [N/rad].
    pub front_cornering_stiffness: f64,
    pub rear_cornering_stiffness: f64,
    /// Forward speed [m/s].
    pub speed: f64,
    /// Road-wheel angle of the built-in step steer [rad].
    pub step_steer: f64,
}

impl VehicleDefaults {
    /// H1, the Rajamani sedan (reference sheet §4.3): 80 000 N/rad per tire, so 160 000 N/rad per axle;
    /// 20 m/s and a 2 deg step steer.
    pub fn rajamani_sedan() -> Self {
        VehicleDefaults {
            mass: 1573.0,
            yaw_inertia: 2873.0,
            cg_to_front_axle: 1.1,
            cg_to_rear_axle: 1.58,
            front_cornering_stiffness: 2.0 * 80_000.0,
            rear_cornering_stiffness: 2.0 * 80_000.0,
            speed: 20.0,
            step_steer: 2f64.to_radians(),
        }
    }
}

/// Vertical loads of the four tires [N]: [front left, front right], [rear left, rear right].
pub type TireLoads = [[f64; 2]; 2];

/// Everything acting on the vehicle in the road plane at one instant.
#[derive(Debug, Clone, Copy, Default)]
pub struct PlanarForces {
    /// Road-wheel steer angle δ [rad].
    pub steer: f64,
    /// Forward speed V [m/s].
    pub speed: f64,
    /// ISO slip angles α_f, α_r [rad].
    pub front_slip_angle: f64,
    pub rear_slip_angle: f64,
    /// Axle side forces F_yf, F_yr [N], to the left.
    pub front: f64,
    pub rear: f64,
    /// Aerodynamic side force Y_w [N].
    pub wind: f64,
    /// ΣF_y [N].
    pub lateral: f64,
    /// ΣM_z about the CG [N m].
    pub yaw_moment: f64,
}

/// The single-track vehicle: parameters, inputs, characteristics and the planar outputs.
#[derive(Debug, Clone, Default)]
pub struct SingleTrack {
    /// m [kg], total.
    pub mass: f64,
    /// I_z [kg m²] about the CG.
    pub yaw_inertia: f64,
    /// l_f, l_r [m].
    pub cg_to_front_axle: f64,
    pub cg_to_rear_axle: f64,
    /// C_f, C_r [N/rad], per axle.
    pub front_cornering_stiffness: f64,
    pub rear_cornering_stiffness: f64,
    pub tire_model: AxleTireModel,
    /// μ [1] of the road, for the library tires.
    pub friction_coefficient: f64,
    /// The library tires of the front and rear axle (derived from the parameters; None: linear).
    pub tires: [Option<TireModelKind>; 2],
    /// Static axle loads [front, rear] [N] and the axles' shares l_r/L, l_f/L [1] of a force at the
    /// CG (derived from the parameters).
    static_loads: [f64; 2],
    axle_shares: [f64; 2],
    pub speed: Speed,
    pub steering: Steering,
    pub disturbance: Disturbance,
    pub steady_state: SteadyState,
    pub path: Path,
    pub yaw_rate: f64,
    pub lateral_velocity: f64,
    pub sideslip_angle: f64,
    pub lateral_acceleration: f64,
    pub front_slip_angle: f64,
    pub rear_slip_angle: f64,
    pub front_lateral_force: f64,
    pub rear_lateral_force: f64,
    pub aerodynamic_side_force: f64,
}

/// The body's planar velocity states [v_y, r] of the handling models with tire slip: the
/// lateral_velocity and yaw_rate outputs.
pub const LATERAL_MOTION_STATES: [StateVariable; 2] = [
    crate::state_variable!(
        "lateral_velocity",
        "m/s",
        "m/s2",
        "Lateral velocity v_y of the vehicle reference point in body axes, left positive (ISO 8855)"
    ),
    crate::state_variable!(
        "yaw_rate",
        "rad/s",
        "rad/s2",
        "Yaw rate r about the vertical axis, left positive (ISO 8855)"
    ),
];

/// What the lateral and yaw accelerations of the single track read: its velocity states, the forward
/// speed input (when speed_source = input), the side force and wind, and the steering.
pub const LATERAL_MOTION_DEPENDENCIES: &[&str] = &[
    "lateral_velocity",
    "yaw_rate",
    "longitudinal_speed",
    "side_force",
    "side_wind_speed",
    "steer_angle",
    "handwheel_angle",
];

impl SingleTrack {
    pub fn wheelbase(&self) -> f64 {
        self.cg_to_front_axle + self.cg_to_rear_axle
    }

    /// Static axle loads [front, rear] [N] of the total mass: m g l_r/L and m g l_f/L.
    pub fn static_axle_loads(&self) -> [f64; 2] {
        self.static_loads
    }

    /// The shares [front, rear] [1] of a force at the CG that the axles carry: l_r/L and l_f/L.
    pub fn axle_shares(&self) -> [f64; 2] {
        self.axle_shares
    }

    /// Each axle's static load shared equally by its two tires.
    pub fn static_tire_loads(&self) -> TireLoads {
        self.static_axle_loads().map(|axle| [0.5 * axle; 2])
    }

    /// Everything the single track derives from its parameters: the steady-state characteristics,
    /// the static loads and axle shares, and the library tires (call after any parameter change).
    pub fn update_derived(&mut self) {
        self.steady_state = SteadyState::of(self);
        let weight = self.mass * STANDARD_GRAVITY;
        let wheelbase = self.wheelbase();
        self.static_loads =
            [weight * self.cg_to_rear_axle / wheelbase, weight * self.cg_to_front_axle / wheelbase];
        self.axle_shares = [self.cg_to_rear_axle / wheelbase, self.cg_to_front_axle / wheelbase];
        let loads = self.static_loads;
        let stiffness = [self.front_cornering_stiffness, self.rear_cornering_stiffness];
        self.tires = [0, 1].map(|axle| library_tire(self.tire_model, stiffness[axle], 0.5 * loads[axle]));
    }

    /// ISO slip angle [rad] of an axle whose centre moves at `lateral_velocity` [m/s] (body y) while the
    /// car moves forward at `speed` [m/s], steered by `steer` [rad]: small-angle for the linear tires,
    /// exact atan2 for the library tires.
    fn slip_angle(&self, lateral_velocity: f64, speed: f64, steer: f64) -> f64 {
        match self.tire_model {
            AxleTireModel::Linear => lateral_velocity / speed.max(self.speed.minimum) - steer,
            _ => iso_slip_angle(speed, lateral_velocity, self.speed.minimum) - steer,
        }
    }

    /// Side force [N] in body axes of axle `axle` (0 front, 1 rear) steered by `steer` [rad], at slip
    /// angle `slip_angle` [rad], speed `speed` [m/s] and tire loads `loads` [N]: −C α for the linear
    /// tires, else the sum of the library forces of its two tires turned by the steer angle.
    fn axle_force(&self, axle: usize, steer: f64, slip_angle: f64, speed: f64, loads: [f64; 2]) -> f64 {
        match &self.tires[axle] {
            None => {
                let stiffness = [self.front_cornering_stiffness, self.rear_cornering_stiffness][axle];
                -stiffness * slip_angle
            }
            Some(tire) => {
                let force = |vertical_load: f64| {
                    let input = TireInput {
                        vertical_load,
                        longitudinal_slip: 0.0,
                        slip_angle,
                        camber: 0.0,
                        friction: self.friction_coefficient,
                        speed,
                    };
                    tire.contact_forces(&input).lateral
                };
                (force(loads[0]) + force(loads[1])) * steer.cos()
            }
        }
    }

    /// Forces and moments at time `t` [s] for lateral velocity `vy` [m/s], yaw rate `r` [rad/s] and tire loads.
    pub fn forces(&self, t: f64, vy: f64, r: f64, loads: &TireLoads) -> PlanarForces {
        let (lf, lr) = (self.cg_to_front_axle, self.cg_to_rear_axle);
        let steer = self.steering.at(t);
        let speed = self.speed.current();
        let front_slip_angle = self.slip_angle(vy + lf * r, speed, steer);
        let rear_slip_angle = self.slip_angle(vy - lr * r, speed, 0.0);
        let front = self.axle_force(0, steer, front_slip_angle, speed, loads[0]);
        let rear = self.axle_force(1, 0.0, rear_slip_angle, speed, loads[1]);
        let d = &self.disturbance;
        let wind = d.wind_force(speed);
        PlanarForces {
            steer,
            speed,
            front_slip_angle,
            rear_slip_angle,
            front,
            rear,
            wind,
            lateral: front + rear + d.side_force + wind,
            yaw_moment: lf * front - lr * rear
                + d.side_force_distance * d.side_force
                + d.side_wind_distance * wind,
        }
    }

    /// Stores the planar outputs for states vy, r, the path states and the lateral acceleration [m/s²].
    pub fn record(&mut self, f: &PlanarForces, vy: f64, r: f64, path: &[f64], lateral_acceleration: f64) {
        self.steering.road_wheel_angle = f.steer;
        self.lateral_velocity = vy;
        self.yaw_rate = r;
        self.sideslip_angle = vy.atan2(f.speed);
        self.lateral_acceleration = lateral_acceleration;
        self.front_slip_angle = f.front_slip_angle;
        self.rear_slip_angle = f.rear_slip_angle;
        self.front_lateral_force = f.front;
        self.rear_lateral_force = f.rear;
        self.aerodynamic_side_force = f.wind;
        self.path.record(path);
    }

    /// Rates of the path states [X, Y, ψ] for lateral velocity `vy` and yaw rate `r`.
    pub fn path_rates(&self, path: &[f64], vy: f64, r: f64) -> [f64; 3] {
        self.path.rates(path[2], self.speed.current(), vy, r)
    }

    /// Checks that involve several parameters.
    pub fn validate(&self) -> Result<(), String> {
        if self.speed.minimum <= 0.0 {
            return Err(format!("minimum_speed = {} must be > 0", self.speed.minimum));
        }
        Ok(())
    }

    /// The shared variables with start values `defaults`, for a model holding the vehicle at `outer`.
    pub fn variables<M: 'static>(
        outer: impl Lens<M, SingleTrack>,
        defaults: &VehicleDefaults,
    ) -> Vec<Variable<M>> {
        let steer = Steering::INPUTS;
        let all = ["steer_angle", "handwheel_angle", "side_force", "side_wind_speed", "longitudinal_speed"];
        let own: Vec<Variable<SingleTrack>> = vec![
            Variable::parameter("vehicle_mass", defaults.mass, |v: &mut SingleTrack| &mut v.mass)
                .unit("kg")
                .within(MASS)
                .describe("Total vehicle mass m"),
            Variable::parameter("yaw_inertia", defaults.yaw_inertia, |v: &mut SingleTrack| &mut v.yaw_inertia)
                .unit("kg.m2")
                .within(INERTIA)
                .describe("Yaw moment of inertia I_z of the whole vehicle about the vertical axis through the CG"),
            Variable::parameter("cg_to_front_axle", defaults.cg_to_front_axle, |v: &mut SingleTrack| &mut v.cg_to_front_axle)
                .unit("m")
                .within(LENGTH)
                .describe("Distance l_f from the CG forward to the front axle"),
            Variable::parameter("cg_to_rear_axle", defaults.cg_to_rear_axle, |v: &mut SingleTrack| &mut v.cg_to_rear_axle)
                .unit("m")
                .within(LENGTH)
                .describe("Distance l_r from the CG back to the rear axle"),
            Variable::parameter("front_cornering_stiffness", defaults.front_cornering_stiffness, |v: &mut SingleTrack| {
                &mut v.front_cornering_stiffness
            })
            .unit("N/rad")
            .within(CORNERING_STIFFNESS)
            .describe("Cornering stiffness C_f of the front AXLE (both tires): side force per radian of slip angle"),
            Variable::parameter("rear_cornering_stiffness", defaults.rear_cornering_stiffness, |v: &mut SingleTrack| {
                &mut v.rear_cornering_stiffness
            })
            .unit("N/rad")
            .within(CORNERING_STIFFNESS)
            .describe("Cornering stiffness C_r of the rear AXLE (both tires): side force per radian of slip angle"),
            Variable::parameter("tire_model", AxleTireModel::Linear, |v: &mut SingleTrack| &mut v.tire_model)
                .describe("Lateral tire model of both axles: the linear tires of the textbook model, or a nonlinear tire of the tire library"),
            Variable::parameter("friction_coefficient", 1.0, |v: &mut SingleTrack| &mut v.friction_coefficient)
                .unit("1")
                .non_negative()
                .tunable()
                .describe("Road friction coefficient mu of the nonlinear tire models (the linear tires do not saturate)"),
            Variable::parameter("vehicle_speed", defaults.speed, |v: &mut SingleTrack| &mut v.speed.parameter)
                .unit("m/s")
                .display("km/h")
                .positive()
                .max(MAX_SPEED)
                .tunable()
                .describe("Constant forward speed V when speed_source = parameter; the steady-state characteristics are computed at this speed"),
            Variable::parameter("speed_source", SpeedSource::Parameter, |v: &mut SingleTrack| &mut v.speed.source)
                .describe("Forward speed from the parameter vehicle_speed or from the input longitudinal_speed"),
            Variable::input("longitudinal_speed", defaults.speed, |v: &mut SingleTrack| &mut v.speed.input)
                .unit("m/s")
                .display("km/h")
                .non_negative()
                .max(MAX_SPEED)
                .describe("Forward speed V from a longitudinal model when speed_source = input; held constant over each communication step"),
            Variable::parameter("minimum_speed", 1.0, |v: &mut SingleTrack| &mut v.speed.minimum)
                .unit("m/s")
                .positive()
                .max(MAX_SPEED)
                .describe("Regularisation: slip angles divide by max(V, minimum_speed), so the model stays finite at standstill (it is meant for V well above this)"),
            Variable::input("side_force", 0.0, |v: &mut SingleTrack| &mut v.disturbance.side_force)
                .unit("N")
                .describe("Side-force disturbance Y acting side_force_distance ahead of the CG, to the left positive"),
            Variable::parameter("side_force_distance", 0.0, |v: &mut SingleTrack| {
                &mut v.disturbance.side_force_distance
            })
            .unit("m")
            .describe("Distance l_s of the side-force disturbance ahead of the CG (negative: behind)"),
            Variable::input("side_wind_speed", 0.0, |v: &mut SingleTrack| &mut v.disturbance.side_wind_speed)
                .unit("m/s")
                .min(-MAX_SPEED)
                .max(MAX_SPEED)
                .describe("Side-wind velocity across the car, positive blowing towards the left (a wind from the right)"),
            Variable::parameter("air_density", 1.29, |v: &mut SingleTrack| &mut v.disturbance.air_density)
                .unit("kg/m3")
                .positive()
                .describe("Air density rho of the aerodynamic side force"),
            Variable::parameter("aerodynamic_reference_area", 1.5, |v: &mut SingleTrack| {
                &mut v.disturbance.reference_area
            })
            .unit("m2")
            .positive()
            .describe("Reference area S of the side-force coefficient"),
            // Abe's exercise: c_y = 0.96 at a 25 m/s wind and V = 40 m/s, i.e. at beta_w = atan2(25, 40).
            Variable::parameter("side_force_coefficient_slope", 0.96 / 25.0_f64.atan2(40.0), |v: &mut SingleTrack| {
                &mut v.disturbance.side_force_coefficient_slope
            })
            .unit("1/rad")
            .non_negative()
            .describe("Side-force coefficient per radian of aerodynamic yaw angle atan2(side_wind_speed, V)"),
            Variable::parameter("side_wind_distance", -0.3, |v: &mut SingleTrack| {
                &mut v.disturbance.side_wind_distance
            })
            .unit("m")
            .describe("Distance l_w of the aerodynamic centre of pressure ahead of the CG (negative: behind)"),
            Variable::output("yaw_rate", |v: &mut SingleTrack| &mut v.yaw_rate)
                .unit("rad/s")
                .display("deg/s")
                .describe("Yaw rate r, left positive"),
            Variable::output("lateral_velocity", |v: &mut SingleTrack| &mut v.lateral_velocity)
                .unit("m/s")
                .describe("Lateral velocity v_y of the CG in body axes, left positive"),
            Variable::output("sideslip_angle", |v: &mut SingleTrack| &mut v.sideslip_angle)
                .unit("rad")
                .display("deg")
                .depends_on(&["longitudinal_speed"])
                .describe("Vehicle sideslip angle beta = atan2(v_y, V) at the CG"),
            Variable::output("lateral_acceleration", |v: &mut SingleTrack| &mut v.lateral_acceleration)
                .unit("m/s2")
                .display("g")
                .depends_on(&all)
                .describe("Lateral acceleration a_y = v_y' + V r of the CG (of the roll axis below it in YawRoll3Dof), left positive"),
            Variable::output("front_slip_angle", |v: &mut SingleTrack| &mut v.front_slip_angle)
                .unit("rad")
                .display("deg")
                .depends_on(&[steer[0], steer[1], "longitudinal_speed"])
                .describe("ISO slip angle of the front axle: positive when it moves to the left of where it points (then its side force is negative)"),
            Variable::output("rear_slip_angle", |v: &mut SingleTrack| &mut v.rear_slip_angle)
                .unit("rad")
                .display("deg")
                .depends_on(&["longitudinal_speed"])
                .describe("ISO slip angle of the rear axle"),
            Variable::output("front_lateral_force", |v: &mut SingleTrack| &mut v.front_lateral_force)
                .unit("N")
                .display("kN")
                .depends_on(&[steer[0], steer[1], "longitudinal_speed"])
                .describe("Side force of the front axle (both tires), to the left positive"),
            Variable::output("rear_lateral_force", |v: &mut SingleTrack| &mut v.rear_lateral_force)
                .unit("N")
                .display("kN")
                .depends_on(&["longitudinal_speed"])
                .describe("Side force of the rear axle (both tires), to the left positive"),
            Variable::output("aerodynamic_side_force", |v: &mut SingleTrack| &mut v.aerodynamic_side_force)
                .unit("N")
                .depends_on(&["side_wind_speed", "longitudinal_speed"])
                .describe("Side force Y_w of the side wind, to the left positive"),
            Variable::calculated("understeer_gradient", |v: &mut SingleTrack| &mut v.steady_state.understeer_gradient)
                .unit("rad/(m/s2)")
                .display("deg/g")
                .describe("Understeer gradient K = (m/L)(l_r/C_f - l_f/C_r): steer angle per lateral acceleration beyond Ackermann; > 0 understeer, < 0 oversteer"),
            Variable::calculated("characteristic_speed", |v: &mut SingleTrack| {
                &mut v.steady_state.characteristic_speed
            })
            .unit("m/s")
            .display("km/h")
            .describe("Characteristic speed sqrt(L/K) of an understeering car (yaw-rate gain at its maximum, steer twice Ackermann); 0 when there is none (steer_characteristic neutral or oversteer)"),
            Variable::calculated("critical_speed", |v: &mut SingleTrack| &mut v.steady_state.critical_speed)
                .unit("m/s")
                .display("km/h")
                .describe("Critical speed sqrt(-L/K) of an oversteering car, above which it is unstable; 0 when there is none (steer_characteristic understeer or neutral: stable at every speed)"),
            Variable::calculated("steer_characteristic", |v: &mut SingleTrack| &mut v.steady_state.steer_characteristic)
                .describe("Understeer (K > 0: characteristic speed defined), neutral (K = 0: neither speed) or oversteer (K < 0: critical speed defined), from the sign of the understeer gradient"),
            Variable::calculated("yaw_rate_gain", |v: &mut SingleTrack| &mut v.steady_state.yaw_rate_gain)
                .unit("1/s")
                .tunable()
                .describe("Steady-state yaw-rate gain r/delta = V/(L + K V^2) at vehicle_speed (meaningless when not directionally_stable; 0 at the critical speed itself, where it is unbounded)"),
            Variable::calculated("sideslip_gain", |v: &mut SingleTrack| &mut v.steady_state.sideslip_gain)
                .unit("1")
                .tunable()
                .describe("Steady-state sideslip gain beta/delta = (l_r/L - m l_f V^2/(C_r L^2))/(1 + K V^2/L) at vehicle_speed, beta = v_y/V (dimensionless; 0 at the critical speed itself, where it is unbounded)"),
            Variable::calculated("lateral_acceleration_gain", |v: &mut SingleTrack| {
                &mut v.steady_state.lateral_acceleration_gain
            })
            .unit("m/(s2.rad)")
            .tunable()
            .describe("Steady-state lateral-acceleration gain a_y/delta = V^2/(L + K V^2) at vehicle_speed (0 at the critical speed itself, where it is unbounded)"),
            Variable::calculated("static_margin", |v: &mut SingleTrack| &mut v.steady_state.static_margin)
                .unit("1")
                .describe("Static margin (l_r C_r - l_f C_f)/(L (C_f + C_r)): neutral steer point behind the CG per wheelbase; > 0 understeer (dimensionless)"),
            Variable::calculated("neutral_steer_point", |v: &mut SingleTrack| &mut v.steady_state.neutral_steer_point)
                .unit("m")
                .describe("Distance of the neutral steer point (where a side force causes no yaw) behind the CG: (l_r C_r - l_f C_f)/(C_f + C_r)"),
            Variable::calculated("directionally_stable", |v: &mut SingleTrack| {
                &mut v.steady_state.directionally_stable
            })
            .tunable()
            .describe("True if the linear model is stable at vehicle_speed (below the critical speed); false: the motion diverges"),
        ];
        let mut variables: Vec<Variable<M>> = own.into_iter().map(|v| v.lift(outer.clone())).collect();
        variables.extend(Steering::variables(
            {
                let outer = outer.clone();
                move |m: &mut M| &mut outer(m).steering
            },
            defaults.step_steer,
        ));
        variables.extend(Path::variables(move |m: &mut M| &mut outer(m).path));
        variables
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both library tires have the stated small-slip cornering stiffness at the static load, and are
    /// odd in the slip angle (no side force when running straight).
    #[test]
    fn library_tires_match_the_linear_stiffness_and_are_symmetric() {
        for model in [AxleTireModel::Dugoff, AxleTireModel::MagicFormula] {
            let tire = library_tire(model, 160_000.0, 3500.0).expect("a library tire");
            let force = |slip_angle: f64| {
                let input = TireInput { vertical_load: 3500.0, slip_angle, ..TireInput::default() };
                tire.contact_forces(&input).lateral
            };
            let slope = (force(1e-6) - force(-1e-6)) / 2e-6;
            assert!((slope / -80_000.0 - 1.0).abs() < 1e-6, "{model:?}: slope {slope}");
            assert_eq!(force(0.0), 0.0, "{model:?}");
            for alpha in [0.01, 0.05, 0.2] {
                assert!(
                    (force(alpha) + force(-alpha)).abs() < 1e-9 * force(alpha).abs(),
                    "{model:?} at {alpha}"
                );
            }
        }
    }
}
