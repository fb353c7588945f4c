//! Yaw-roll model (book §3.5; reference sheet §4.5): the single-track vehicle plus roll of the sprung
//! mass about the roll axis, with the lateral load transfer of each axle.
//!
//! States v_y (of the roll-axis point below the sprung CG), r, roll angle φ (> 0 lifts the left side,
//! ISO 8855), roll rate p, and the path. h is the height of the sprung CG above the roll axis,
//! J = I_xs + m_s h² the sprung-mass roll inertia about the roll axis, k_φ = k_φf + k_φr, c_φ = c_φf + c_φr:
//!
//! ```text
//! m a_y − m_s h φ'' = ΣF_y                                  a_y = v_y' + V r
//! J φ''  − m_s h a_y = (m_s g h − k_φ) φ − c_φ p
//! I_z r'             = ΣM_z
//! ```
//!
//! Lateral load transfer of an axle (to the left tire, ISO y; moment balance of the axle about its
//! ground line, with the roll-centre and unsprung terms at their steady-state value a_y = V r):
//!
//! ```text
//! ΔF_zf = −[k_φf φ + c_φf p + (h_rf (m l_r/L − m_uf) + h_u m_uf) V r] / t_f
//! ```
//!
//! and likewise at the rear with l_f, m_ur, h_rr, t_r. The tire loads are F_z,static/2 ± ΔF_z (≥ 0).

use super::path::Path;
use super::single_track::{
    PlanarForces, SingleTrack, TireLoads, VehicleDefaults, LATERAL_MOTION_DEPENDENCIES, LATERAL_MOTION_STATES,
};
use crate::model::{Experiment, Lens, Model, Reads, StateVariable, Variable};
use crate::models::join_states;
use crate::models::ranges::{Within, INERTIA, LENGTH, MASS, TORSIONAL_STIFFNESS};
use crate::units::STANDARD_GRAVITY;

/// Roll parameters of one axle.
#[derive(Debug, Clone, Default)]
struct RollAxle {
    /// m_u [kg], the axle's unsprung mass.
    unsprung_mass: f64,
    /// h_rc [m] above the ground.
    roll_center_height: f64,
    /// k_φ [N m/rad].
    roll_stiffness: f64,
    /// c_φ [N m s/rad].
    roll_damping: f64,
    /// t [m].
    track: f64,
    /// Derived: h_rc (m share − m_u) + h_u m_u [kg m], the load-transfer moment per unit of
    /// lateral acceleration through the roll centre and the unsprung mass.
    geometric_transfer: f64,
    /// ΔF_z [N] (output).
    load_transfer: f64,
    /// F_z left, right [N] (outputs).
    tire_loads: [f64; 2],
}

/// The FMI names of one axle's roll variables.
struct AxleNames {
    unsprung_mass: &'static str,
    roll_center_height: &'static str,
    roll_stiffness: &'static str,
    roll_damping: &'static str,
    track: &'static str,
    load_transfer: &'static str,
    tire_loads: [&'static str; 2],
}

/// Roll of the sprung mass [φ, p]: the roll_angle and roll_rate outputs.
const ROLL_STATES: [StateVariable; 2] = [
    crate::state_variable!(
        "roll_angle",
        "rad",
        "rad/s",
        "Roll angle of the sprung mass about the roll axis, positive lifting the left side (ISO 8855)"
    ),
    crate::state_variable!(
        "roll_rate",
        "rad/s",
        "rad/s2",
        "Roll rate of the sprung mass, positive lifting the left side"
    ),
];

const FRONT: AxleNames = AxleNames {
    unsprung_mass: "front_unsprung_mass",
    roll_center_height: "front_roll_center_height",
    roll_stiffness: "front_roll_stiffness",
    roll_damping: "front_roll_damping",
    track: "front_track",
    load_transfer: "front_load_transfer",
    tire_loads: ["front_left_tire_load", "front_right_tire_load"],
};

const REAR: AxleNames = AxleNames {
    unsprung_mass: "rear_unsprung_mass",
    roll_center_height: "rear_roll_center_height",
    roll_stiffness: "rear_roll_stiffness",
    roll_damping: "rear_roll_damping",
    track: "rear_track",
    load_transfer: "rear_load_transfer",
    tire_loads: ["rear_left_tire_load", "rear_right_tire_load"],
};

impl RollAxle {
    /// The axle's parameters (start values from `defaults`) and outputs, for a model holding it at `outer`.
    fn variables<M: 'static>(
        outer: impl Lens<M, RollAxle>,
        names: &AxleNames,
        defaults: &RollAxle,
    ) -> Vec<Variable<M>> {
        let speed = ["longitudinal_speed"];
        let variables: Vec<Variable<RollAxle>> = vec![
            Variable::parameter(names.unsprung_mass, defaults.unsprung_mass, |a: &mut RollAxle| {
                &mut a.unsprung_mass
            })
            .unit("kg")
            .non_negative()
            .max(MASS.max)
            .describe("Unsprung mass of the axle (both wheels, brakes, part of the links); part of vehicle_mass"),
            Variable::parameter(names.roll_center_height, defaults.roll_center_height, |a: &mut RollAxle| {
                &mut a.roll_center_height
            })
            .unit("m")
            .min(-LENGTH.max)
            .max(LENGTH.max)
            .describe("Height of the axle's roll centre above the ground"),
            Variable::parameter(names.roll_stiffness, defaults.roll_stiffness, |a: &mut RollAxle| {
                &mut a.roll_stiffness
            })
            .unit("N.m/rad")
            .within(TORSIONAL_STIFFNESS)
            .describe("Roll stiffness of the axle's suspension (springs and anti-roll bar)"),
            Variable::parameter(names.roll_damping, defaults.roll_damping, |a: &mut RollAxle| &mut a.roll_damping)
                .unit("N.m.s/rad")
                .within(TORSIONAL_STIFFNESS)
                .describe("Roll damping of the axle's suspension"),
            Variable::parameter(names.track, defaults.track, |a: &mut RollAxle| &mut a.track)
                .unit("m")
                .within(LENGTH)
                .describe("Track width of the axle"),
            Variable::output(names.load_transfer, |a: &mut RollAxle| &mut a.load_transfer)
                .unit("N")
                .depends_on(&speed)
                .describe("Lateral load transfer of the axle: load moved to its left tire (negative in a left turn)"),
            Variable::output(names.tire_loads[0], |a: &mut RollAxle| &mut a.tire_loads[0])
                .unit("N")
                .depends_on(&speed)
                .describe("Vertical load of the axle's left tire: half the static axle load plus the load transfer, >= 0"),
            Variable::output(names.tire_loads[1], |a: &mut RollAxle| &mut a.tire_loads[1])
                .unit("N")
                .depends_on(&speed)
                .describe("Vertical load of the axle's right tire: half the static axle load minus the load transfer, >= 0"),
        ];
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

#[derive(Debug, Clone, Default)]
pub struct YawRoll3Dof {
    vehicle: SingleTrack,
    front: RollAxle,
    rear: RollAxle,
    /// I_xs [kg m²]: roll inertia of the sprung mass about its own CG.
    roll_inertia: f64,
    /// h_s [m]: sprung CG above the ground.
    sprung_mass_height: f64,
    /// h_u [m]: unsprung CGs above the ground (wheel centres).
    unsprung_mass_height: f64,
    /// Calculated: m_s = m − m_uf − m_ur [kg], h [m], φ/a_y in steady state [rad/(m/s²)].
    sprung_mass: f64,
    roll_arm: f64,
    roll_gradient: f64,
    /// Derived from the parameters at each change, for the equations of motion.
    roll: RollCoefficients,
    roll_angle: f64,
    roll_rate: f64,
    roll_acceleration: f64,
}

/// The parameter groups of the roll equations [SI], derived once per parameter change.
#[derive(Debug, Clone, Default)]
struct RollCoefficients {
    /// m_s g h − k_φ [N m/rad], k_φ of both axles: the roll moment per roll angle.
    restoring: f64,
    /// c_φ of both axles [N m s/rad].
    damping: f64,
    /// m_s h [kg m], the coupling of lateral and roll motion.
    coupling: f64,
    /// J = I_xs + m_s h² [kg m²].
    inertia: f64,
    /// m J − (m_s h)², the determinant of the coupled mass matrix.
    determinant: f64,
}

/// Accelerations at one instant.
struct Accelerations {
    lateral: f64,
    yaw: f64,
    roll: f64,
}

impl YawRoll3Dof {
    /// Sprung mass m_s [kg] and its height h above the roll axis [m], from the parameters.
    fn roll_geometry(&self) -> (f64, f64) {
        let (lf, lr) = (self.vehicle.cg_to_front_axle, self.vehicle.cg_to_rear_axle);
        let sprung_mass = self.vehicle.mass - self.front.unsprung_mass - self.rear.unsprung_mass;
        let roll_axis_height =
            (self.front.roll_center_height * lr + self.rear.roll_center_height * lf) / (lf + lr);
        (sprung_mass, self.sprung_mass_height - roll_axis_height)
    }

    fn vehicle(&mut self) -> &mut SingleTrack {
        &mut self.vehicle
    }

    /// The roll equations' parameter groups and each axle's geometric load transfer, from the
    /// sprung mass and roll arm.
    fn update_roll_coefficients(&mut self) {
        let (m, ms, h) = (self.vehicle.mass, self.sprung_mass, self.roll_arm);
        let roll_stiffness = self.front.roll_stiffness + self.rear.roll_stiffness;
        let inertia = self.roll_inertia + ms * h * h;
        self.roll = RollCoefficients {
            restoring: ms * STANDARD_GRAVITY * h - roll_stiffness,
            damping: self.front.roll_damping + self.rear.roll_damping,
            coupling: ms * h,
            inertia,
            determinant: m * inertia - (ms * h) * (ms * h),
        };
        let [front_share, rear_share] = self.vehicle.axle_shares();
        let unsprung_height = self.unsprung_mass_height;
        for (axle, share) in [(&mut self.front, front_share), (&mut self.rear, rear_share)] {
            let force_through_roll_center = share * m - axle.unsprung_mass;
            axle.geometric_transfer =
                axle.roll_center_height * force_through_roll_center + unsprung_height * axle.unsprung_mass;
        }
    }

    /// Tire loads for roll angle `phi` [rad], roll rate `p` [rad/s] and yaw rate `r` [rad/s].
    fn tire_loads(&self, phi: f64, p: f64, r: f64) -> TireLoads {
        let steady_lateral_acceleration = self.vehicle.speed.current() * r;
        let static_loads = self.vehicle.static_axle_loads();
        let transfer = |axle: &RollAxle| {
            let geometric = axle.geometric_transfer * steady_lateral_acceleration;
            -(axle.roll_stiffness * phi + axle.roll_damping * p + geometric) / axle.track
        };
        let front = transfer(&self.front);
        let rear = transfer(&self.rear);
        let split = |axle_load: f64, transfer: f64| {
            [(0.5 * axle_load + transfer).max(0.0), (0.5 * axle_load - transfer).max(0.0)]
        };
        [split(static_loads[0], front), split(static_loads[1], rear)]
    }

    /// The outputs at (t, x), and in `derivatives` (if Some) dx/dt there, from the same accelerations.
    fn outputs_at(&mut self, t: f64, x: &[f64], derivatives: Option<&mut [f64]>) {
        let (a, f, loads) = self.accelerations(t, x);
        if let Some(dx) = derivatives {
            self.write_derivatives(x, &a, &f, dx);
        }
        self.vehicle.record(&f, x[0], x[1], &x[4..7], a.lateral);
        self.roll_angle = x[2];
        self.roll_rate = x[3];
        self.roll_acceleration = a.roll;
        for (axle, loads) in [&mut self.front, &mut self.rear].into_iter().zip(loads) {
            axle.tire_loads = loads;
            axle.load_transfer = 0.5 * (loads[0] - loads[1]);
        }
    }

    /// dx of the states x under the accelerations `a` and forces `f`.
    #[inline(always)]
    fn write_derivatives(&self, x: &[f64], a: &Accelerations, f: &PlanarForces, dx: &mut [f64]) {
        dx[0] = a.lateral - f.speed * x[1];
        dx[1] = a.yaw;
        dx[2] = x[3];
        dx[3] = a.roll;
        dx[4..7].copy_from_slice(&self.vehicle.path_rates(&x[4..7], x[0], x[1]));
    }

    /// Accelerations, planar forces and tire loads at time `t` [s] and state `x`.
    fn accelerations(&self, t: f64, x: &[f64]) -> (Accelerations, PlanarForces, TireLoads) {
        let (vy, r, phi, p) = (x[0], x[1], x[2], x[3]);
        let loads = self.tire_loads(phi, p, r);
        let f = self.vehicle.forces(t, vy, r, &loads);
        let (m, c) = (self.vehicle.mass, &self.roll);
        let roll_moment = c.restoring * phi - c.damping * p;
        let a = Accelerations {
            lateral: (f.lateral * c.inertia + c.coupling * roll_moment) / c.determinant,
            yaw: f.yaw_moment / self.vehicle.yaw_inertia,
            roll: (m * roll_moment + c.coupling * f.lateral) / c.determinant,
        };
        (a, f, loads)
    }
}

/// CommonRoad vehicle 2 (BMW 320i, reference sheet §5): the per-wheel spring or damper rate `rate` at
/// track `track` gives the axle roll rate ½ rate track² (reference sheet §4.5, springs at the track).
fn roll_rate_of_axle(rate: f64, track: f64) -> f64 {
    0.5 * rate * track * track
}

/// The roll states, which the lateral, yaw and roll accelerations read besides the single track's
/// knowns (`Model::DERIVATIVE_DEPENDENCIES`).
const ROLL_MOTION: &[&str] = &["roll_angle", "roll_rate"];

impl Model for YawRoll3Dof {
    const IDENTIFIER: &'static str = "YawRoll3Dof";
    const DESCRIPTION: &'static str =
        "3DOF yaw-roll handling model: lateral velocity, yaw rate and sprung-mass roll, lateral load transfer per axle, path";
    const DOCUMENTATION: &'static str = "The single-track vehicle of Bicycle2Dof plus roll of the sprung mass about the roll axis (book 3.5, reference sheet 4.5). The total mass m is split into the sprung mass m_s and the unsprung masses of the axles; the roll axis joins the front and rear roll centres (heights h_rf, h_rr above the ground) and lies h = h_s - (h_rf l_r + h_rr l_f)/L below the sprung CG. Roll angle phi > 0 lifts the left side (ISO 8855), so the body rolls to phi > 0 in a left turn. States: lateral velocity v_y of the roll-axis point below the sprung CG, yaw rate r, roll angle phi, roll rate p, and the path.

Equations (linearised in phi): m a_y - m_s h phi'' = sum F_y, with a_y = v_y' + V r; (I_xs + m_s h^2) phi'' - m_s h a_y = (m_s g h - k_phi) phi - c_phi p, with the roll stiffness k_phi and damping c_phi summed over both axles; I_z r' = sum M_z. The tire forces, slip angles, disturbances and steering are those of Bicycle2Dof. In steady cornering the roll angle is phi = m_s h a_y/(k_phi - m_s g h) (calculated parameter roll_gradient = phi/a_y).

Lateral load transfer of each axle, from the moment balance of the axle about its ground line: Delta F_zf = -[k_phif phi + c_phif p + (h_rf (m l_r/L - m_uf) + h_u m_uf) V r]/t_f, likewise at the rear. The first two terms are the elastic transfer through the suspension; the third is the part through the roll centre plus the unsprung mass's own inertia, taken at its steady-state value a_y = V r (exact in steady cornering; it keeps the tire loads free of an algebraic loop with the tire forces). Delta F_z is the load moved to the left tire (negative in a left turn); the tire loads are half the static axle load plus or minus it, not below 0 (a lifted wheel). With a nonlinear tire model the axle side force is the sum of the forces of its two tires at their loads, so the load transfer reduces the axle's grip.

Steering, speed and disturbances as in Bicycle2Dof: the default experiment is the built-in step steer (set test_steer to external when a driver or a scenario file steers). Calculated parameters: the steady-state handling characteristics of the rigid single-track car as in Bicycle2Dof (the roll motion does not change them with linear tires; a characteristic or critical speed that does not exist reads 0, with steer_characteristic saying which exists), sprung mass, roll arm h and roll gradient.";
    const PARAMETER_SOURCE: &'static str = "CommonRoad vehicle 2, BMW 320i (Althoff and Wuersching, CommonRoad: Vehicle Models, 2020, Tab. 6; parameters_vehicle2 of gitlab.lrz.de/tum-cps/commonroad-vehicle-models): m = 1093.2952 kg, unsprung 63.7922 kg per axle, I_z = 1791.6 kg m^2, l_f = 1.156196 m, l_r = 1.422717 m, sprung roll inertia 207.265 kg m^2, sprung CG height 0.61373 m, roll axis at the ground (h_raf = h_rar = 0), tracks 1.38684 / 1.36398 m, wheel radius 0.344 m as the unsprung CG height; roll stiffness and damping per axle 0.5 k t^2 and 0.5 c t^2 from the per-wheel spring (24453.14 / 19635.50 N/m) and damper (1786.24 / 1649.08 N s/m) rates at the track. CommonRoad's tire data make every vehicle neutral steer (reference sheet 4.6), so the cornering stiffness is H1's 80 000 N/rad per tire (Rajamani, Vehicle Dynamics and Control, ch. 3): 160 000 N/rad per axle. Side-wind data and the choices speed 20 m/s, step steer 2 deg, steering ratio 16 as in Bicycle2Dof.";
    const STATES: usize = 7;
    const STATE_VARIABLES: &'static [StateVariable] =
        &join_states::<7>(&[&LATERAL_MOTION_STATES, &ROLL_STATES, &Path::STATES]);
    /// The lateral, yaw and roll motion read the single track's knowns and the roll (coupled through
    /// m_s h and, with a nonlinear tire, through the tire loads); the path as in Bicycle2Dof.
    const DERIVATIVE_DEPENDENCIES: Option<&'static [Reads]> = Some(&[
        &[LATERAL_MOTION_DEPENDENCIES, ROLL_MOTION],
        &[LATERAL_MOTION_DEPENDENCIES, ROLL_MOTION],
        &[&["roll_rate"]],
        &[LATERAL_MOTION_DEPENDENCIES, ROLL_MOTION],
        &[Path::RATE_DEPENDENCIES[0]],
        &[Path::RATE_DEPENDENCIES[1]],
        &[Path::RATE_DEPENDENCIES[2]],
    ]);
    const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 5.0, step_size: 1e-3 };

    fn variables() -> Vec<Variable<Self>> {
        let defaults = VehicleDefaults {
            mass: 1093.2952,
            yaw_inertia: 1791.6,
            cg_to_front_axle: 1.156196,
            cg_to_rear_axle: 1.422717,
            ..VehicleDefaults::rajamani_sedan()
        };
        let (front_track, rear_track) = (1.38684, 1.36398);
        let front = RollAxle {
            unsprung_mass: 63.7922,
            roll_center_height: 0.0,
            roll_stiffness: roll_rate_of_axle(24_453.14, front_track),
            roll_damping: roll_rate_of_axle(1786.24, front_track),
            track: front_track,
            ..RollAxle::default()
        };
        let rear = RollAxle {
            roll_stiffness: roll_rate_of_axle(19_635.50, rear_track),
            roll_damping: roll_rate_of_axle(1649.08, rear_track),
            track: rear_track,
            ..front.clone()
        };
        let lateral =
            ["steer_angle", "handwheel_angle", "side_force", "side_wind_speed", "longitudinal_speed"];
        let mut variables = SingleTrack::variables(Self::vehicle, &defaults);
        variables.extend(RollAxle::variables(|m: &mut Self| &mut m.front, &FRONT, &front));
        variables.extend(RollAxle::variables(|m: &mut Self| &mut m.rear, &REAR, &rear));
        variables.extend([
            Variable::parameter("roll_inertia", 207.265, |m: &mut Self| &mut m.roll_inertia)
                .unit("kg.m2")
                .within(INERTIA)
                .describe("Roll moment of inertia I_xs of the sprung mass about the longitudinal axis through its own CG"),
            Variable::parameter("sprung_mass_height", 0.61373, |m: &mut Self| &mut m.sprung_mass_height)
                .unit("m")
                .within(LENGTH)
                .describe("Height h_s of the sprung-mass CG above the ground"),
            Variable::parameter("unsprung_mass_height", 0.344, |m: &mut Self| &mut m.unsprung_mass_height)
                .unit("m")
                .non_negative()
                .max(LENGTH.max)
                .describe("Height h_u of the unsprung-mass CGs (wheel centres) above the ground"),
            Variable::output("roll_angle", |m: &mut Self| &mut m.roll_angle)
                .unit("rad")
                .display("deg")
                .describe("Roll angle phi of the sprung mass about the roll axis; > 0 lifts the left side (body leaning right, as in a left turn)"),
            Variable::output("roll_rate", |m: &mut Self| &mut m.roll_rate)
                .unit("rad/s")
                .display("deg/s")
                .describe("Roll rate p = phi'"),
            Variable::output("roll_acceleration", |m: &mut Self| &mut m.roll_acceleration)
                .unit("rad/s2")
                .display("deg/s2")
                .depends_on(&lateral)
                .describe("Roll acceleration phi''"),
            Variable::calculated("sprung_mass", |m: &mut Self| &mut m.sprung_mass)
                .unit("kg")
                .describe("Sprung mass m_s = vehicle_mass - front_unsprung_mass - rear_unsprung_mass"),
            Variable::calculated("roll_arm", |m: &mut Self| &mut m.roll_arm)
                .unit("m")
                .describe("Height h of the sprung CG above the roll axis: h_s - (h_rf l_r + h_rr l_f)/L"),
            Variable::calculated("roll_gradient", |m: &mut Self| &mut m.roll_gradient)
                .unit("rad/(m/s2)")
                .display("deg/g")
                .describe("Steady-state roll angle per lateral acceleration m_s h/(k_phi - m_s g h)"),
        ]);
        variables
    }

    fn validate(&self) -> Result<(), String> {
        self.vehicle.validate()?;
        let unsprung = self.front.unsprung_mass + self.rear.unsprung_mass;
        if unsprung >= self.vehicle.mass {
            return Err(format!(
                "front_unsprung_mass + rear_unsprung_mass = {unsprung} kg must be < vehicle_mass = {} kg",
                self.vehicle.mass
            ));
        }
        let (ms, h) = self.roll_geometry();
        let roll_stiffness = self.front.roll_stiffness + self.rear.roll_stiffness;
        if roll_stiffness <= ms * STANDARD_GRAVITY * h {
            return Err(format!(
                "front_roll_stiffness + rear_roll_stiffness = {roll_stiffness} N m/rad must exceed m_s g h = {} N m/rad, or the body falls over",
                ms * STANDARD_GRAVITY * h
            ));
        }
        Ok(())
    }

    fn update_parameters(&mut self) {
        self.vehicle.update_derived();
        (self.sprung_mass, self.roll_arm) = self.roll_geometry();
        self.update_roll_coefficients();
        // φ/a_y = m_s h / (k_φ − m_s g h), the restoring group negated (exactly).
        self.roll_gradient = self.roll.coupling / -self.roll.restoring;
    }

    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        self.vehicle.steering.next_breakpoint(t)
    }

    fn derivatives(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        let (a, f, _) = self.accelerations(t, x);
        self.write_derivatives(x, &a, &f, dx);
    }

    crate::models::outputs_with_derivatives!();
}
