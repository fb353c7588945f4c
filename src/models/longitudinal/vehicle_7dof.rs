//! Planar vehicle with seven degrees of freedom (book §4.3; reference sheet §6.2): longitudinal and
//! lateral velocity and yaw rate of the body, plus the spin of four wheels; quasi-static load transfer.
//!
//! Corners i = FL, FR, RL, RR at (x_i, y_i) = (lf, ±t_f/2), (−lr, ±t_r/2) from the CG (y left positive);
//! the front wheels steer by δ. Tire forces (Fx_i, Fy_i, Mz_i) act in wheel axes, rotated by δ_i into
//! body axes (Fx_b, Fy_b):
//!
//! ```text
//! m (vx' − vy r) = Σ Fx_b,i − F_aero             a_x = vx' − vy r
//! m (vy' + vx r) = Σ Fy_b,i                      a_y = vy' + vx r
//! Iz r'          = Σ (x_i Fy_b,i − y_i Fx_b,i) + Σ Mz_i
//! I_w ω_i'       = T_drive,i − T_b,i sgn ω_i − r_e Fx_i + r_e F_rr,i
//! Fz_i           = m g l_other/(2L) ∓ m h a_x/(2L) ∓ m h a_y (l_other/L)/t_axle     (front −, left −)
//! ```
//!
//! The loads depend on the accelerations they produce: the pair (a_x, a_y) is solved in every
//! evaluation by Newton steps (each tire's slope dF/dFz) from a start carried from substep to
//! substep, without a convergence test (see [`REFINED_STEP`]).

use super::brake::TestBrake;
use super::road_load::{Aerodynamics, TireSetup, VehicleTire};
use super::wheel::{Standstill, Wheel, WheelBrake};
use crate::model::{Experiment, Lens, Model, Reads, StateVariable, Variable};
use crate::models::handling::{Path, Steering, LATERAL_MOTION_STATES};
use crate::models::join_states;
use crate::solver::Method;
use crate::tire::{ContactForces, LoadedForces, PreparedSlip, TireForces, TireInput};
use crate::units::STANDARD_GRAVITY;

const VX: usize = 0;
const VY: usize = 1;
const YAW_RATE: usize = 2;
/// First of the four wheel speeds FL, FR, RL, RR.
const WHEELS: usize = 3;
const PATH: std::ops::Range<usize> = 7..10;
/// Distance, stopping time, stopping distance.
const TRIP: std::ops::Range<usize> = 10..13;

/// The four names `<name>_fl`, `<name>_fr`, `<name>_rl`, `<name>_rr`.
macro_rules! per_wheel {
    ($name:literal) => {
        [concat!($name, "_fl"), concat!($name, "_fr"), concat!($name, "_rl"), concat!($name, "_rr")]
    };
}

/// The longitudinal velocity state v_x: the longitudinal_speed output.
const LONGITUDINAL_STATE: StateVariable = crate::state_variable!(
    "longitudinal_speed",
    "m/s",
    "m/s2",
    "Longitudinal velocity v_x of the CG in body axes, forward positive (ISO 8855)"
);

/// The wheel spins ω_FL .. ω_RR: the wheel_speed_fl .. wheel_speed_rr outputs.
const WHEEL_STATES: [StateVariable; 4] = [
    crate::state_variable!(
        "wheel_speed_fl",
        "rad/s",
        "rad/s2",
        "Front left wheel angular speed, positive rolling forward"
    ),
    crate::state_variable!(
        "wheel_speed_fr",
        "rad/s",
        "rad/s2",
        "Front right wheel angular speed, positive rolling forward"
    ),
    crate::state_variable!(
        "wheel_speed_rl",
        "rad/s",
        "rad/s2",
        "Rear left wheel angular speed, positive rolling forward"
    ),
    crate::state_variable!(
        "wheel_speed_rr",
        "rad/s",
        "rad/s2",
        "Rear right wheel angular speed, positive rolling forward"
    ),
];

const FRICTION_INPUTS: [&str; 4] = per_wheel!("friction_scale");
/// Inputs that reach the tire forces without integration: the steering (slip angles) and every wheel's
/// friction (through the load transfer).
const FORCE_INPUTS: [&str; 6] = [
    Steering::INPUTS[0],
    Steering::INPUTS[1],
    FRICTION_INPUTS[0],
    FRICTION_INPUTS[1],
    FRICTION_INPUTS[2],
    FRICTION_INPUTS[3],
];

/// The load transfer's Newton iteration never stops on a convergence test: a test flips its count of
/// steps on a last-bit difference of the forces (glibc's and Windows' libm differ there) and so moves
/// the result by up to its tolerance. Every solve takes one step from the start carried over from the
/// last substep end; from a start Δa [m/s²] off the solution that leaves about c Δa², c ≈ 4e-4 s²/m
/// for the shipped Magic Formula sets (the load sensitivity's curvature times the load transfer per
/// m/s²): ~1e-10 m/s² for the ~1e-3 m/s² the accelerations change in a 0.1 ms substep. Where the
/// step that would follow is longer than this [m/s²] (a start far off: brake application, Model
/// Exchange's longer steps, the first instant), further steps are blended in by a weight that rises
/// smoothly (C¹) from 0 at this length to 1 at twice it, so the result stays a smooth function of
/// the inputs and is solved to about this, as a 1e-9 m/s² tolerance did.
const REFINED_STEP: f64 = 1e-9;
/// Steps beyond the first at most (from an unusable start; 1 or 2 from any start the model sees).
const MAX_REFINEMENTS: usize = 8;
/// Newton steps at each substep end, and after the discrete logic changed the state, from the old
/// start to the next one (a fixed count: the start is a smooth function of the inputs too).
const SETTLE_STEPS: usize = 1;

/// One corner: its inputs, brake state and outputs.
#[derive(Debug, Clone, Default)]
struct Corner {
    drive_torque: f64,
    brake_torque: f64,
    friction_scale: f64,
    brake: WheelBrake,
    wheel_speed: f64,
    slip: f64,
    slip_angle: f64,
    longitudinal_force: f64,
    lateral_force: f64,
    aligning_moment: f64,
    load: f64,
}

impl Corner {
    /// The variables of corner `i` (0 FL, 1 FR, 2 RL, 3 RR).
    fn variables<M: 'static>(outer: impl Lens<M, Corner>, i: usize) -> Vec<Variable<M>> {
        let steered: &[&'static str] = if i < 2 { &Steering::INPUTS } else { &[] };
        let mut variables: Vec<Variable<Corner>> = vec![
            Variable::input(per_wheel!("drive_torque")[i], 0.0, |c: &mut Corner| &mut c.drive_torque)
                .unit("N.m")
                .describe("Drive torque on this wheel, added to its share of drive_torque"),
            Variable::input(per_wheel!("brake_torque")[i], 0.0, |c: &mut Corner| &mut c.brake_torque)
                .unit("N.m")
                .non_negative()
                .describe("Brake torque on this wheel, added to its share of brake_torque"),
            Variable::input(FRICTION_INPUTS[i], 1.0, |c: &mut Corner| &mut c.friction_scale)
                .unit("1")
                .non_negative()
                .describe("Factor on friction_coefficient under this wheel (split or changing surfaces)"),
            Variable::output(per_wheel!("wheel_speed")[i], |c: &mut Corner| &mut c.wheel_speed)
                .unit("rad/s")
                .display("rpm")
                .describe("Wheel angular speed"),
            Variable::output(per_wheel!("longitudinal_slip")[i], |c: &mut Corner| &mut c.slip)
                .unit("1")
                .display("%")
                .depends_on(steered)
                .describe("ISO longitudinal slip (r omega - v_cx)/max(|v_cx|, low_speed_threshold) in wheel axes: 0 rolling, -1 locked"),
            Variable::output(per_wheel!("slip_angle")[i], |c: &mut Corner| &mut c.slip_angle)
                .unit("rad")
                .display("deg")
                .depends_on(steered)
                .describe("ISO slip angle atan(v_cy/max(|v_cx|, low_speed_threshold)) in wheel axes; positive gives a negative side force"),
            Variable::output(per_wheel!("longitudinal_tire_force")[i], |c: &mut Corner| &mut c.longitudinal_force)
                .unit("N")
                .depends_on(&FORCE_INPUTS)
                .describe("Tire force along the wheel heading, forward positive"),
            Variable::output(per_wheel!("lateral_tire_force")[i], |c: &mut Corner| &mut c.lateral_force)
                .unit("N")
                .depends_on(&FORCE_INPUTS)
                .describe("Tire force across the wheel heading, left positive"),
            Variable::output(per_wheel!("aligning_moment")[i], |c: &mut Corner| &mut c.aligning_moment)
                .unit("N.m")
                .depends_on(&FORCE_INPUTS)
                .describe("Tire aligning moment about the vertical axis, left positive"),
            Variable::output(per_wheel!("wheel_load")[i], |c: &mut Corner| &mut c.load)
                .unit("N")
                .depends_on(&FORCE_INPUTS)
                .describe("Vertical tire load: static share plus quasi-static longitudinal and lateral load transfer (0 if the wheel lifts)"),
        ];
        variables.extend(WheelBrake::variables(
            |c: &mut Corner| &mut c.brake,
            [per_wheel!("wheel_locked")[i], per_wheel!("wheel_spin_direction")[i]],
        ));
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

#[derive(Debug, Clone, Default)]
pub struct Vehicle7Dof {
    mass: f64,
    yaw_inertia: f64,
    cg_to_front_axle: f64,
    cg_to_rear_axle: f64,
    cg_height: f64,
    front_track: f64,
    rear_track: f64,
    wheel: Wheel,
    /// Share of drive_torque on the front axle [1] (each axle's share split equally: open differential).
    drive_front_share: f64,
    /// Share of brake_torque on the front axle [1].
    brake_front_share: f64,
    initial_speed: f64,
    tire: TireSetup,
    aero: Aerodynamics,
    steering: Steering,
    test_brake: TestBrake,
    drive_torque: f64,
    brake_torque: f64,
    corners: [Corner; 4],
    standstill: Standstill,
    /// Accelerations (a_x, a_y) [m/s²] where every load-transfer solve starts: the settled solution
    /// of the last substep end (part of the FMU state, as the results depend on it by ~c Δa²).
    load_transfer_start: [f64; 2],
    /// The forces at `load_transfer_start` and their key, from the settle that chose that start: the
    /// first evaluation of every solve from it at that instant and state.
    start_forces: Option<(MotionKey, PlanarForces)>,
    /// The last motion computed and its key: the discrete update at a substep's end, the first stage of
    /// the next substep and the outputs at a communication point all ask for the same motion.
    last_motion: std::cell::Cell<Option<(MotionKey, Motion)>>,
    path: Path,
    longitudinal_speed: f64,
    lateral_velocity: f64,
    vehicle_speed: f64,
    yaw_rate: f64,
    sideslip_angle: f64,
    longitudinal_acceleration: f64,
    lateral_acceleration: f64,
    yaw_acceleration: f64,
    aerodynamic_drag: f64,
}

/// One wheel at one instant: position (x_i, y_i) from the CG [m], steer sine and cosine, the tire input
/// without its load, and the tire's preparation of those slips.
struct WheelKinematics {
    position: (f64, f64),
    sin: f64,
    cos: f64,
    input: TireInput,
    prepared: PreparedSlip,
}

/// Loads [N] of assumed accelerations (a_x, a_y) [m/s²], the tire forces under them and the
/// accelerations they produce.
#[derive(Debug, Clone, Copy)]
struct PlanarForces {
    loads: [f64; 4],
    assumed: [f64; 2],
    tires: [LoadedForces; 4],
    /// Each tire's dF/dFz in body axes [1].
    load_slopes: [[f64; 2]; 4],
    acceleration: [f64; 2],
}

/// Everything a [`Motion`] depends on besides the parameters, bit for bit: road-wheel angle, drive and
/// brake torques, friction scales and road friction, the seven velocity states and the start of the
/// load-transfer iteration.
type MotionKey = [u64; 23];

/// Forces, torques and accelerations at one instant.
#[derive(Debug, Default, Clone, Copy)]
struct Motion {
    steer: f64,
    slips: [f64; 4],
    slip_angles: [f64; 4],
    loads: [f64; 4],
    tires: [TireForces; 4],
    /// a_x, a_y [m/s²] and r' [rad/s²].
    acceleration: [f64; 2],
    yaw_acceleration: f64,
    /// Applied brake and wheel torques except the brake [N m].
    brakes: [f64; 4],
    free_torques: [f64; 4],
}

impl Motion {
    /// Every quantity of `self` moved by `weight` [1] towards `other`'s (the steer, the slips and the
    /// applied torques are the same in both): the balances of forces, moments and loads are linear in
    /// them, so a blend keeps them.
    fn blend(&self, other: &Motion, weight: f64) -> Motion {
        let lerp = |a: f64, b: f64| a + weight * (b - a);
        let each = |a: &[f64; 4], b: &[f64; 4]| std::array::from_fn(|i| lerp(a[i], b[i]));
        let tires = std::array::from_fn(|i| {
            let (a, b) = (&self.tires[i], &other.tires[i]);
            TireForces {
                longitudinal: lerp(a.longitudinal, b.longitudinal),
                lateral: lerp(a.lateral, b.lateral),
                aligning_moment: lerp(a.aligning_moment, b.aligning_moment),
                rolling_resistance: lerp(a.rolling_resistance, b.rolling_resistance),
            }
        });
        Motion {
            loads: each(&self.loads, &other.loads),
            tires,
            acceleration: [
                lerp(self.acceleration[0], other.acceleration[0]),
                lerp(self.acceleration[1], other.acceleration[1]),
            ],
            yaw_acceleration: lerp(self.yaw_acceleration, other.yaw_acceleration),
            free_torques: each(&self.free_torques, &other.free_torques),
            ..*self
        }
    }
}

impl Vehicle7Dof {
    fn wheelbase(&self) -> f64 {
        self.cg_to_front_axle + self.cg_to_rear_axle
    }

    /// (x_i, y_i) of corner i from the CG [m].
    fn position(&self, i: usize) -> (f64, f64) {
        let x = if i < 2 { self.cg_to_front_axle } else { -self.cg_to_rear_axle };
        let track = if i < 2 { self.front_track } else { self.rear_track };
        (x, if i % 2 == 0 { 0.5 * track } else { -0.5 * track })
    }

    /// dFz_i/d(a_x, a_y) [kg] of corner i: the quasi-static load transfer per unit acceleration.
    fn load_transfer(&self, i: usize) -> [f64; 2] {
        let (m, h, l) = (self.mass, self.cg_height, self.wheelbase());
        let (other_axle, track) = if i < 2 {
            (self.cg_to_rear_axle, self.front_track)
        } else {
            (self.cg_to_front_axle, self.rear_track)
        };
        let (front, left) = (i < 2, i % 2 == 0);
        [
            if front { -1.0 } else { 1.0 } * m * h / (2.0 * l),
            if left { -1.0 } else { 1.0 } * m * h * other_axle / (l * track),
        ]
    }

    /// Quasi-static wheel loads [N] at accelerations (a_x, a_y) [m/s²].
    fn loads(&self, [ax, ay]: [f64; 2]) -> [f64; 4] {
        let (m, h, l) = (self.mass, self.cg_height, self.wheelbase());
        std::array::from_fn(|i| {
            let (other_axle, track) = if i < 2 {
                (self.cg_to_rear_axle, self.front_track)
            } else {
                (self.cg_to_front_axle, self.rear_track)
            };
            let (front, left) = (i < 2, i % 2 == 0);
            let longitudinal = if front { -1.0 } else { 1.0 } * m * h * ax / (2.0 * l);
            let lateral = if left { -1.0 } else { 1.0 } * m * h * ay * other_axle / (l * track);
            (m * STANDARD_GRAVITY * other_axle / (2.0 * l) + longitudinal + lateral).max(0.0)
        })
    }

    /// Drive and brake torque of corner i at time `t` [N m].
    fn torques(&self, t: f64, i: usize) -> (f64, f64) {
        let front = i < 2;
        let share = |front_share: f64| 0.5 * if front { front_share } else { 1.0 - front_share };
        let corner = &self.corners[i];
        let drive = share(self.drive_front_share) * self.drive_torque + corner.drive_torque;
        let brake =
            share(self.brake_front_share) * (self.brake_torque + self.test_brake.at(t)) + corner.brake_torque;
        (drive, brake)
    }

    /// Each wheel's tire input at state `x` (slips in wheel axes, no load yet) and the (sine, cosine)
    /// of the steer angle that turns the wheel axes from the body's.
    fn wheel_inputs(&self, steer: f64, x: &[f64]) -> [(TireInput, (f64, f64)); 4] {
        let steered = steer.sin_cos();
        std::array::from_fn(|i| {
            let (sin, cos) = if i < 2 { steered } else { (0.0, 1.0) };
            let (wheel_forward, wheel_lateral) = self.wheel_centre_velocity(i, (sin, cos), x);
            let slip = self.tire.longitudinal_slip(x[WHEELS + i] * self.wheel.radius, wheel_forward);
            let slip_angle = self.tire.slip_angle(wheel_forward, wheel_lateral);
            let input = self.tire.input(0.0, slip, slip_angle, wheel_forward, self.corners[i].friction_scale);
            (input, (sin, cos))
        })
    }

    /// Forward and lateral velocity [m/s] of corner i's wheel centre in wheel axes, turned by the
    /// steer angle's (sine, cosine) from the body's.
    fn wheel_centre_velocity(&self, i: usize, (sin, cos): (f64, f64), x: &[f64]) -> (f64, f64) {
        let (xi, yi) = self.position(i);
        let (u, v) = (x[VX] - yi * x[YAW_RATE], x[VY] + xi * x[YAW_RATE]);
        (u * cos + v * sin, -u * sin + v * cos)
    }

    /// The wheels at state `x`: kinematics, slips and the tire's load-independent preparation.
    fn wheels(&self, steer: f64, x: &[f64]) -> [WheelKinematics; 4] {
        let inputs = self.wheel_inputs(steer, x);
        std::array::from_fn(|i| {
            let (input, (sin, cos)) = inputs[i];
            let prepared = self.tire.tire.model.prepare(&input);
            WheelKinematics { position: self.position(i), sin, cos, input, prepared }
        })
    }

    /// Tire forces at the loads of assumed accelerations `assumed`, their load slopes, and the
    /// accelerations (a_x, a_y) [m/s²] they produce.
    fn planar_forces(&self, wheels: &[WheelKinematics; 4], drag: f64, assumed: [f64; 2]) -> PlanarForces {
        let model = &self.tire.tire.model;
        let mut forces = PlanarForces {
            loads: self.loads(assumed),
            assumed,
            tires: [LoadedForces::Contact(ContactForces::default()); 4],
            load_slopes: [[0.0; 2]; 4],
            acceleration: [0.0; 2],
        };
        let (mut force_x, mut force_y) = (-drag, 0.0);
        // Filled in place: the Magic Formula's evaluations are large enough that moving them costs.
        for (i, w) in wheels.iter().enumerate() {
            let to_body = |(fx, fy): (f64, f64)| [fx * w.cos - fy * w.sin, fx * w.sin + fy * w.cos];
            let input = TireInput { vertical_load: forces.loads[i], ..w.input };
            forces.tires[i] = model.at_load(&w.prepared, &input);
            let loaded = &forces.tires[i];
            let [fx, fy] = to_body(loaded.planar());
            forces.load_slopes[i] = to_body(model.load_slopes(&w.prepared, &input, loaded));
            force_x += fx;
            force_y += fy;
        }
        forces.acceleration = [force_x / self.mass, force_y / self.mass];
        forces
    }

    /// Everything the motion at time `t` and state `x` depends on besides the parameters, with the
    /// current start of the load transfer.
    fn motion_key(&self, t: f64, x: &[f64]) -> MotionKey {
        let mut key = [0.0; 23];
        key[0] = self.steering.at(t);
        for i in 0..4 {
            (key[1 + 2 * i], key[2 + 2 * i]) = self.torques(t, i);
            key[9 + i] = self.corners[i].friction_scale;
        }
        key[13] = self.tire.friction;
        key[14..21].copy_from_slice(&x[VX..WHEELS + 4]);
        key[21..23].copy_from_slice(&self.load_transfer_start);
        key.map(f64::to_bits)
    }

    /// The motion at time `t` and state `x` from the current start of the load transfer, kept: the
    /// substep end computes it for the discrete update, the next substep's first stage and the
    /// outputs.
    fn motion(&self, t: f64, x: &[f64]) -> Motion {
        let key = self.motion_key(t, x);
        if let Some((last, motion)) = self.last_motion.get() {
            if last == key {
                return motion;
            }
        }
        let steer = self.steering.at(t);
        self.solve_motion(key, t, steer, &self.wheels(steer, x), self.aero.drag(x[VX], 0.0))
    }

    /// [`Self::motion`] computed and kept under `key`: one Newton step of the load transfer from the
    /// start, refined by [`Self::refined`].
    fn solve_motion(
        &self,
        key: MotionKey,
        t: f64,
        steer: f64,
        wheels: &[WheelKinematics; 4],
        drag: f64,
    ) -> Motion {
        let forces = self.load_transfer_steps(key, wheels, drag, 1);
        let motion = self.refined(t, steer, wheels, drag, &forces, MAX_REFINEMENTS);
        self.last_motion.set(Some((key, motion)));
        motion
    }

    /// The motion of `forces`, blended with that of the next Newton step (itself refined, up to
    /// `refinements` deep) by the weight of [`REFINED_STEP`] for the length of that step.
    fn refined(
        &self,
        t: f64,
        steer: f64,
        wheels: &[WheelKinematics; 4],
        drag: f64,
        forces: &PlanarForces,
        refinements: usize,
    ) -> Motion {
        let step = self.newton_step(forces);
        // max(|Δa_x|, |Δa_y|) rather than a hypot, which is a libm call.
        let u = step[0].abs().max(step[1].abs()) / REFINED_STEP - 1.0;
        if u <= 0.0 || refinements == 0 {
            return self.complete(t, steer, wheels, forces);
        }
        let next =
            self.planar_forces(wheels, drag, [forces.assumed[0] + step[0], forces.assumed[1] + step[1]]);
        let deeper = self.refined(t, steer, wheels, drag, &next, refinements - 1);
        if u >= 1.0 {
            deeper
        } else {
            self.complete(t, steer, wheels, forces).blend(&deeper, u * u * (3.0 - 2.0 * u))
        }
    }

    /// Moves the start of the load transfer [`SETTLE_STEPS`] Newton steps on at time `t` and state
    /// `x`, keeps the forces there as the first evaluation of every solve from it, and solves the
    /// motion from it, which the discrete update, the next substep's first stage and the outputs then
    /// find kept.
    fn settle(&mut self, t: f64, x: &[f64]) {
        let steer = self.steering.at(t);
        let wheels = self.wheels(steer, x);
        let drag = self.aero.drag(x[VX], 0.0);
        let forces = self.load_transfer_steps(self.motion_key(t, x), &wheels, drag, SETTLE_STEPS);
        self.load_transfer_start = forces.assumed;
        let key = self.motion_key(t, x);
        self.start_forces = Some((key, forces));
        self.solve_motion(key, t, steer, &wheels, drag);
    }

    /// The forces after `steps` Newton steps on the root of g(a) = A(a) − a from the start, A being
    /// the accelerations that the loads of assumed accelerations a produce; `key` is that of the
    /// motion, for the forces at the start kept by [`Self::settle`]. A is linear in each tire's force
    /// and the loads are linear in a, so dA/da = (1/m) Σ dF_i/dFz_i ⊗ dFz_i/da needs one load slope
    /// per tire. Only Fx and Fy enter A: the aligning moments are completed at the steps a motion uses.
    fn load_transfer_steps(
        &self,
        key: MotionKey,
        wheels: &[WheelKinematics; 4],
        drag: f64,
        steps: usize,
    ) -> PlanarForces {
        let mut forces = match self.start_forces {
            Some((start_key, forces)) if start_key == key => forces,
            _ => self.planar_forces(wheels, drag, self.load_transfer_start),
        };
        for _ in 0..steps {
            let step = self.newton_step(&forces);
            forces =
                self.planar_forces(wheels, drag, [forces.assumed[0] + step[0], forces.assumed[1] + step[1]]);
        }
        forces
    }

    /// The Newton step [m/s²] on g(a) = A(a) − a from the accelerations `forces` assumed, with
    /// dg/da = (1/m) Σ slope_i ⊗ dFz_i/da − I; a lifted wheel's load does not follow a.
    fn newton_step(&self, forces: &PlanarForces) -> [f64; 2] {
        let g = [forces.acceleration[0] - forces.assumed[0], forces.acceleration[1] - forces.assumed[1]];
        let mut jacobian = [-1.0, 0.0, 0.0, -1.0]; // row-major
        for (i, slope) in forces.load_slopes.iter().enumerate() {
            if forces.loads[i] > 0.0 {
                let transfer = self.load_transfer(i);
                jacobian[0] += slope[0] * transfer[0] / self.mass;
                jacobian[1] += slope[0] * transfer[1] / self.mass;
                jacobian[2] += slope[1] * transfer[0] / self.mass;
                jacobian[3] += slope[1] * transfer[1] / self.mass;
            }
        }
        let det = jacobian[0] * jacobian[3] - jacobian[1] * jacobian[2];
        if det.abs() > 1e-12 {
            [
                -(jacobian[3] * g[0] - jacobian[1] * g[1]) / det,
                -(-jacobian[2] * g[0] + jacobian[0] * g[1]) / det,
            ]
        } else {
            g
        }
    }

    /// Aligning moments, rolling resistance, the yaw acceleration and the wheel torques of a solution.
    fn complete(&self, t: f64, steer: f64, wheels: &[WheelKinematics; 4], forces: &PlanarForces) -> Motion {
        let mut motion =
            Motion { steer, loads: forces.loads, acceleration: forces.acceleration, ..Motion::default() };
        let mut moment = 0.0;
        for (i, w) in wheels.iter().enumerate() {
            let contact = self.tire.tire.model.complete(&w.prepared, &forces.tires[i]);
            let load = forces.loads[i].max(0.0);
            let tire = TireForces {
                longitudinal: contact.longitudinal,
                lateral: contact.lateral,
                aligning_moment: contact.aligning_moment,
                rolling_resistance: self.tire.tire.rolling_resistance.force(load, w.input.speed),
            };
            let (xi, yi) = w.position;
            let (fx, fy) = (
                tire.longitudinal * w.cos - tire.lateral * w.sin,
                tire.longitudinal * w.sin + tire.lateral * w.cos,
            );
            moment += xi * fy - yi * fx + tire.aligning_moment;
            let (drive, brake) = self.torques(t, i);
            motion.free_torques[i] =
                drive - self.wheel.radius * (tire.longitudinal - tire.rolling_resistance);
            motion.brakes[i] = brake;
            (motion.slips[i], motion.slip_angles[i], motion.tires[i]) =
                (w.input.longitudinal_slip, w.input.slip_angle, tire);
        }
        motion.yaw_acceleration = moment / self.yaw_inertia;
        motion
    }

    /// Every brake holds its wheel at rest against its drive torque (at rest the tires carry no force).
    fn held_at_rest(&self, t: f64) -> bool {
        self.hold_margin(t) > 0.0
    }

    /// The smallest margin by which a brake holds its wheel at rest, brake − |drive| [N m].
    fn hold_margin(&self, t: f64) -> f64 {
        (0..4)
            .map(|i| {
                let (drive, brake) = self.torques(t, i);
                brake - drive.abs()
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The speeds [m/s] that must all fall below the stop speed for the vehicle to come to rest:
    /// the body's, the yaw motion's at the farthest wheel, and each wheel's rolling speed.
    fn standstill_speeds(&self, x: &[f64]) -> [f64; 6] {
        let reach =
            self.cg_to_front_axle.max(self.cg_to_rear_axle).hypot(self.front_track.max(self.rear_track));
        let mut speeds = [x[VX].hypot(x[VY]), x[YAW_RATE] * reach, 0.0, 0.0, 0.0, 0.0];
        for i in 0..4 {
            speeds[2 + i] = x[WHEELS + i] * self.wheel.radius;
        }
        speeds
    }

    /// A brake is applied.
    fn braking(&self, t: f64) -> bool {
        (0..4).any(|i| self.torques(t, i).1 > 0.0)
    }

    fn at_zero(x: &[f64]) -> bool {
        x[VX..WHEELS + 4].iter().all(|&v| v == 0.0)
    }
}

/// The velocity states (`Model::DERIVATIVE_DEPENDENCIES`).
const VELOCITIES: &[&str] = &[
    "longitudinal_speed",
    "lateral_velocity",
    "yaw_rate",
    "wheel_speed_fl",
    "wheel_speed_fr",
    "wheel_speed_rl",
    "wheel_speed_rr",
];
/// The torque inputs: a brake applied, the brakes holding, the wheels' spin.
const TORQUES: &[&str] = &[
    "drive_torque",
    "brake_torque",
    "drive_torque_fl",
    "brake_torque_fl",
    "drive_torque_fr",
    "brake_torque_fr",
    "drive_torque_rl",
    "brake_torque_rl",
    "drive_torque_rr",
    "brake_torque_rr",
];
/// What the slips and the tire forces read besides the velocities.
const STEERING_AND_FRICTION: &[&str] = &[
    "steer_angle",
    "handwheel_angle",
    "friction_scale_fl",
    "friction_scale_fr",
    "friction_scale_rl",
    "friction_scale_rr",
];
/// What the body's and the wheels' accelerations read: every velocity state and every input.
const MOTION_READS: Reads = &[VELOCITIES, STEERING_AND_FRICTION, TORQUES];
/// What the rates of the stopping time and distance read: the velocities (at rest exactly) and the
/// torques (a brake applied, the brakes holding).
const TRIP_READS: Reads = &[VELOCITIES, TORQUES];

impl Model for Vehicle7Dof {
    const IDENTIFIER: &'static str = "Vehicle7Dof";
    const DESCRIPTION: &'static str =
        "Planar vehicle, 7 DOF (vx, vy, yaw rate, four wheel spins) with quasi-static load transfer";
    const DOCUMENTATION: &'static str = "The vehicle in the road plane (book section 4.3, the 7DOF model of the UTeM/UTM literature): body states longitudinal velocity vx, lateral velocity vy and yaw rate r in body axes (ISO 8855: x forward, y left, yaw left positive), the spin speeds of the four wheels FL, FR, RL, RR, and the path X, Y, yaw angle, distance, and time and distance since the brake was applied.

Body: m (vx' - vy r) = sum Fx_b - F_aero, m (vy' + vx r) = sum Fy_b, Iz r' = sum (x_i Fy_b,i - y_i Fx_b,i) + sum Mz_i, with the tire forces rotated from wheel into body axes by the steer angle of the front wheels (parallel steering: both front wheels turn by the road-wheel angle). Wheels: I_w omega_i' = T_drive,i - T_b,i sgn(omega_i) - r Fx_i + r F_rr,i, rolling resistance as a moment on the wheel. The slips are computed in wheel axes from the wheel-centre velocity (vx - y_i r, vy + x_i r): kappa = (r omega - v_cx)/max(|v_cx|, low_speed_threshold), alpha = atan(v_cy/max(|v_cx|, low_speed_threshold)) (ISO signs); the tire model (tire_model) and its rolling resistance come from the tire library, on a road of friction friction_coefficient times each wheel's friction_scale.

Loads: static m g l_r/(2L) per front wheel and m g l_f/(2L) per rear wheel, minus/plus m h a_x/(2L) front/rear (longitudinal transfer) and minus/plus m h a_y (l_other/L)/t_axle on the left/right wheels (lateral transfer, rigid body without roll centres), with a_x = vx' - vy r and a_y = vy' + vx r. Because the loads change the forces that cause the accelerations, each evaluation solves for consistent accelerations by Newton's method (with each tire's force-load slope: the Magic Formula's own derivative, a difference quotient for the other tire models) from a start that a step at the end of every substep moves to that instant's solution: one step, and where the step after it would be longer than 1e-9 m/s^2 further steps blended in with a weight rising smoothly from 0 at 1e-9 to 1 at 2e-9 m/s^2. There is no convergence test, so the results are smooth functions of the states and inputs (a test would switch its number of steps on last-bit differences between platforms). A wheel that would get a negative load is lifted (load 0).

Drive and brakes: drive_torque goes to the axles in the ratio drive_torque_front_share (CommonRoad's T_se) and through an open differential, half to each wheel of an axle; brake_torque is split by brake_torque_front_share (T_sb), half per wheel; the per-wheel inputs are added. Each brake is Coulomb friction that locks its wheel at rest while it can hold it. Low speed: the slips are regularised below low_speed_threshold; when the vehicle's speed, yaw motion and every wheel's rolling speed fall below 1/100 of that threshold (the creep speed that the zero-slip force offsets of a Magic Formula set leave is smaller) and every brake holds its wheel against its drive torque, the vehicle is at rest exactly and stays there until a drive torque exceeds its brake. Each wheel locking or breaking away, the standstill and the brake being applied or released are state events, the sign changes of six event indicators. Eight more mark where a tire force has a kink in time, so that no integrator steps across one (they change nothing): each wheel's slips passing a node of a look-up table tire (none for the smooth tire models) and each wheel's forward speed passing low_speed_threshold (where the slips' max(|v_cx|, v_low) switches). All are located inside the integration step in Co-Simulation (to 1e-12 s) and by the importer's root finder in Model Exchange.

Built-in manoeuvre: a step steer (test_steer, the handling models' steering) at test_steer_start and a brake application (test_brake_torque, split as brake_torque) at test_brake_start, from initial_speed: braking in a turn down to standstill. Set test_steer = external and test_brake = false when a driver or controller drives the inputs.";
    const PARAMETER_SOURCE: &'static str = "CommonRoad vehicle 2 (BMW 320i): M. Althoff, G. Würsching, CommonRoad: Vehicle Models (2020), Tab. 6 (reference sheet section 5): total mass, yaw inertia, CG position and height, track widths, wheel radius and spin inertia, brake split T_sb = 0.66 and drive split T_se = 0 (rear-wheel drive). Tire: Magic Formula with Pacejka's Table A3.1 coefficients (205/60R15, a tire of this car's size; reference sheet section 8.5 a), the complete set with aligning moment (the CommonRoad tire set, tire_model = magic_formula_commonroad, has none). Rolling resistance: the tire library's Wong form 0.01 (1 + V/(160 km/h)). No aerodynamic drag (the data set has none).";
    const STATES: usize = 13;
    /// Each wheel's lock and release, standstill, brake applied or released; each wheel's tire-force
    /// kinks (a table's nodes, |v_cx| = v_low), which switch nothing.
    const EVENT_INDICATORS: usize = 14;
    const STATE_VARIABLES: &'static [StateVariable] = &join_states::<13>(&[
        &[LONGITUDINAL_STATE],
        &LATERAL_MOTION_STATES,
        &WHEEL_STATES,
        &Path::STATES,
        &Standstill::TRIP_STATES,
    ]);
    /// The body and the wheels read the slips (velocities, steering, friction) and the torques,
    /// which also decide whether the brakes hold the vehicle at rest; the path turns (v_x, v_y) by
    /// ψ; the distance reads the speed; the stopping time and distance whether a brake is applied
    /// and the vehicle is not held.
    const DERIVATIVE_DEPENDENCIES: Option<&'static [Reads]> = Some(&[
        MOTION_READS,
        MOTION_READS,
        MOTION_READS,
        MOTION_READS,
        MOTION_READS,
        MOTION_READS,
        MOTION_READS,
        &[Path::RATE_DEPENDENCIES[0]],
        &[Path::RATE_DEPENDENCIES[1]],
        &[Path::RATE_DEPENDENCIES[2]],
        &[&["longitudinal_speed", "lateral_velocity"]],
        TRIP_READS,
        TRIP_READS,
    ]);
    /// dopri5 at 1e-11 by measurement (README, Benchmark): over the default experiment within
    /// 3.8e-10 of each output's range of a dopri5 run at 1e-13, against 2.8e-8 for RK4 at 0.2 ms
    /// substeps (the former default), in 47 % of its instructions; RK4 needs 0.2 ms wherever a
    /// brake or steer step excites the wheels' spin, dopri5 only there. At 1e-10 its local error
    /// shows in the derivatives of the outputs at 1e-7 m/s².
    const MAX_STEP: f64 = 1e-3;
    const SOLVER: Method = Method::Dopri5;
    const SOLVER_TOLERANCE: f64 = 1e-11;
    const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 8.0, step_size: 1e-3 };

    fn variables() -> Vec<Variable<Self>> {
        let mut variables = vec![
            Variable::parameter("vehicle_mass", 1093.2952, |m: &mut Self| &mut m.mass)
                .unit("kg")
                .positive()
                .describe("Total vehicle mass"),
            Variable::parameter("yaw_inertia", 1791.6, |m: &mut Self| &mut m.yaw_inertia)
                .unit("kg.m2")
                .positive()
                .describe("Yaw moment of inertia Iz about the CG"),
            Variable::parameter("cg_to_front_axle", 1.156196, |m: &mut Self| &mut m.cg_to_front_axle)
                .unit("m")
                .positive()
                .describe("Distance lf from the CG to the front axle"),
            Variable::parameter("cg_to_rear_axle", 1.422717, |m: &mut Self| &mut m.cg_to_rear_axle)
                .unit("m")
                .positive()
                .describe("Distance lr from the CG to the rear axle"),
            Variable::parameter("cg_height", 0.574869, |m: &mut Self| &mut m.cg_height)
                .unit("m")
                .non_negative()
                .describe("Height h of the CG above the ground (0: no load transfer)"),
            Variable::parameter("front_track_width", 1.38684, |m: &mut Self| &mut m.front_track)
                .unit("m")
                .positive()
                .describe("Front track width t_f"),
            Variable::parameter("rear_track_width", 1.36398, |m: &mut Self| &mut m.rear_track)
                .unit("m")
                .positive()
                .describe("Rear track width t_r"),
            Variable::parameter("wheel_radius", 0.344, |m: &mut Self| &mut m.wheel.radius)
                .unit("m")
                .positive()
                .describe("Effective rolling radius r of every wheel"),
            Variable::parameter("wheel_inertia", 1.7, |m: &mut Self| &mut m.wheel.inertia)
                .unit("kg.m2")
                .positive()
                .describe("Spin inertia I_w of each wheel"),
            Variable::parameter("drive_torque_front_share", 0.0, |m: &mut Self| &mut m.drive_front_share)
                .unit("1")
                .min(0.0)
                .max(1.0)
                .describe("Share of drive_torque on the front axle (0 rear-wheel drive, 1 front-wheel drive); each axle's share is split equally by an open differential"),
            Variable::parameter("brake_torque_front_share", 0.66, |m: &mut Self| &mut m.brake_front_share)
                .unit("1")
                .min(0.0)
                .max(1.0)
                .describe("Share of brake_torque on the front axle, half per wheel"),
            Variable::parameter("initial_speed", 20.0, |m: &mut Self| &mut m.initial_speed)
                .unit("m/s")
                .display("km/h")
                .non_negative()
                .describe("Forward speed at the start time, wheels rolling freely"),
        ];
        let tire_defaults = TireSetup {
            choice: VehicleTire::MagicFormula,
            rolling_resistance: crate::tire::RollingResistance::default(),
            low_speed: 1.0,
            ..TireSetup::default()
        };
        variables.extend(TireSetup::variables(|m: &mut Self| &mut m.tire, &tire_defaults));
        variables.extend(Aerodynamics::variables(|m: &mut Self| &mut m.aero, (0.0, 0.0)));
        variables.extend(Steering::variables(|m: &mut Self| &mut m.steering, 0.03));
        variables.extend(TestBrake::variables(
            |m: &mut Self| &mut m.test_brake,
            (
                "test_brake_torque",
                "N.m",
                "",
                1850.0,
                "Total brake torque of the built-in brake application (split as brake_torque; about 0.5 g)",
            ),
            3.0,
        ));
        variables.extend([
            Variable::input("drive_torque", 0.0, |m: &mut Self| &mut m.drive_torque)
                .unit("N.m")
                .describe("Drive torque from the powertrain, split to the axles by drive_torque_front_share and by open differentials to the wheels"),
            Variable::input("brake_torque", 0.0, |m: &mut Self| &mut m.brake_torque)
                .unit("N.m")
                .non_negative()
                .describe("Total brake torque, split by brake_torque_front_share, half per wheel of an axle"),
        ]);
        for i in 0..4 {
            variables.extend(Corner::variables(move |m: &mut Self| &mut m.corners[i], i));
        }
        variables.extend(Path::variables(|m: &mut Self| &mut m.path));
        let forces: &[&'static str] = &FORCE_INPUTS;
        variables.extend([
            Variable::output("longitudinal_speed", |m: &mut Self| &mut m.longitudinal_speed)
                .unit("m/s")
                .display("km/h")
                .describe("Longitudinal velocity vx of the CG in body axes"),
            Variable::output("lateral_velocity", |m: &mut Self| &mut m.lateral_velocity)
                .unit("m/s")
                .describe("Lateral velocity vy of the CG in body axes, left positive"),
            Variable::output("vehicle_speed", |m: &mut Self| &mut m.vehicle_speed)
                .unit("m/s")
                .display("km/h")
                .describe("Speed of the CG, sqrt(vx^2 + vy^2)"),
            Variable::output("yaw_rate", |m: &mut Self| &mut m.yaw_rate)
                .unit("rad/s")
                .display("deg/s")
                .describe("Yaw rate r, left positive"),
            Variable::output("sideslip_angle", |m: &mut Self| &mut m.sideslip_angle)
                .unit("rad")
                .display("deg")
                .describe("Vehicle sideslip angle atan(vy/max(|vx|, low_speed_threshold)) at the CG"),
            Variable::output("longitudinal_acceleration", |m: &mut Self| &mut m.longitudinal_acceleration)
                .unit("m/s2")
                .display("g")
                .depends_on(forces)
                .describe("Longitudinal acceleration a_x = vx' - vy r of the CG in body axes"),
            Variable::output("lateral_acceleration", |m: &mut Self| &mut m.lateral_acceleration)
                .unit("m/s2")
                .display("g")
                .depends_on(forces)
                .describe("Lateral acceleration a_y = vy' + vx r of the CG in body axes, left positive"),
            Variable::output("yaw_acceleration", |m: &mut Self| &mut m.yaw_acceleration)
                .unit("rad/s2")
                .display("deg/s2")
                .depends_on(forces)
                .describe("Yaw acceleration r'"),
            Variable::output("aerodynamic_drag", |m: &mut Self| &mut m.aerodynamic_drag)
                .unit("N")
                .describe("Aerodynamic drag force along -x"),
            Variable::local("load_transfer_start_longitudinal", |m: &mut Self| &mut m.load_transfer_start[0])
                .unit("m/s2")
                .describe("Longitudinal acceleration of the previous substep, where the load-transfer iteration starts (discrete state)"),
            Variable::local("load_transfer_start_lateral", |m: &mut Self| &mut m.load_transfer_start[1])
                .unit("m/s2")
                .describe("Lateral acceleration of the previous substep, where the load-transfer iteration starts (discrete state)"),
        ]);
        variables.extend(Standstill::variables(|m: &mut Self| &mut m.standstill));
        variables
    }

    fn update_parameters(&mut self) {
        self.tire.update();
        self.start_forces = None;
        self.last_motion.set(None);
    }

    fn initialize(&mut self, x: &mut [f64]) {
        x.fill(0.0);
        x[VX] = self.initial_speed;
        x[WHEELS..WHEELS + 4].fill(self.initial_speed / self.wheel.radius);
        for i in 0..4 {
            self.corners[i].brake.start(x[WHEELS + i]);
        }
    }

    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        [self.steering.next_breakpoint(t), self.test_brake.next_breakpoint(t)]
            .into_iter()
            .flatten()
            .reduce(f64::min)
    }

    fn derivatives(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        let (vx, vy, r) = (x[VX], x[VY], x[YAW_RATE]);
        let held = self.standstill.holds(Self::at_zero(x), self.held_at_rest(t));
        let motion = if held { Motion::default() } else { self.motion(t, x) };
        if held {
            dx[VX..WHEELS + 4].fill(0.0);
        } else {
            let [ax, ay] = motion.acceleration;
            dx[VX] = ax + vy * r;
            dx[VY] = ay - vx * r;
            dx[YAW_RATE] = motion.yaw_acceleration;
            for i in 0..4 {
                dx[WHEELS + i] = self.corners[i].brake.spin_acceleration(
                    self.wheel.inertia,
                    x[WHEELS + i],
                    motion.free_torques[i],
                    motion.brakes[i],
                );
            }
        }
        dx[PATH].copy_from_slice(&self.path.rates(x[PATH.start + 2], vx, vy, r));
        dx[TRIP].copy_from_slice(&Standstill::trip_rates(self.braking(t), held, vx.hypot(vy)));
    }

    fn event_indicators(&self, t: f64, x: &[f64], z: &mut [f64]) {
        let held = self.standstill.holds(Self::at_zero(x), self.held_at_rest(t));
        // The free torques of a wheel at rest: at standstill the drive torque alone (the tires carry
        // no force), while moving the tire's torque too (computed only when a wheel is at rest).
        let motion = std::cell::OnceCell::new();
        for i in 0..4 {
            z[i] = self.corners[i].brake.indicator(x[WHEELS + i], || {
                if held {
                    self.torques(t, i)
                } else {
                    let motion: &Motion = motion.get_or_init(|| self.motion(t, x));
                    (motion.free_torques[i], motion.brakes[i])
                }
            });
        }
        z[4] =
            self.standstill.indicator(&self.standstill_speeds(x), self.tire.low_speed, self.hold_margin(t));
        z[5] = if self.braking(t) { 1.0 } else { -1.0 };
        // The slips alone: the tire's preparation is for forces.
        for (i, (input, _)) in self.wheel_inputs(self.steering.at(t), x).iter().enumerate() {
            [z[6 + i], z[10 + i]] = self.tire.kink_indicators(input);
        }
    }

    /// The fastest wheel-spin decay rate r_e² K_κ / (I_w max(|v_cx|, v_low)) [1/s]: the slip
    /// κ = (r_e ω − v_cx) / max(|v_cx|, v_low) makes the spin stiff at low speed (for the default car
    /// about 500 /s at 17 m/s, 9000 /s at v_low and below). K_κ bounds the tire's slip stiffness at
    /// the wheel's load under the load transfer's start; the body's own rates are far slower.
    fn stiffness(&self, t: f64, x: &[f64]) -> Option<f64> {
        if self.standstill.holds(Self::at_zero(x), self.held_at_rest(t)) {
            return Some(0.0);
        }
        let loads = self.loads(self.load_transfer_start);
        let steered = self.steering.at(t).sin_cos();
        let per_load_and_speed =
            self.wheel.radius * self.wheel.radius * self.tire.slip_stiffness_per_load / self.wheel.inertia;
        (0..4)
            .map(|i| {
                let steer = if i < 2 { steered } else { (0.0, 1.0) };
                let forward = self.wheel_centre_velocity(i, steer, x).0;
                // The slope was sampled at the road friction. A look-up tire's slope grows with μ,
                // so a wheel with a larger friction scale scales it up; a smaller scale keeps the
                // road's bound (an overestimate, which only costs substeps).
                let friction_scale = self.corners[i].friction_scale.max(1.0);
                per_load_and_speed * loads[i] * friction_scale / forward.abs().max(self.tire.low_speed)
            })
            .reduce(f64::max)
    }

    /// The start of the load transfer follows the motion from substep to substep.
    fn completed_step(&mut self, t: f64, x: &[f64]) {
        if !self.standstill.holds(Self::at_zero(x), self.held_at_rest(t)) {
            self.settle(t, x);
        }
    }

    fn discrete_update(&mut self, t: f64, x: &mut [f64]) {
        let held_at_rest = self.held_at_rest(t);
        Standstill::reset_stopping(self.braking(t), &mut x[TRIP]);
        if !self.standstill.holds(Self::at_zero(x), held_at_rest) {
            let motion = self.motion(t, x);
            for i in 0..4 {
                self.corners[i].brake.update(&mut x[WHEELS + i], motion.free_torques[i], motion.brakes[i]);
            }
            // Settled again after the discrete changes (a wheel locked, a built-in input stepped),
            // which can move the accelerations by m/s², so that the next substep starts close.
            self.settle(t, x);
        }
        let low = self.tire.low_speed;
        let slow = self.standstill_speeds(x).iter().all(|&speed| Standstill::slow(speed, low));
        if self.standstill.update(slow, held_at_rest) {
            x[VX..WHEELS].fill(0.0);
            for i in 0..4 {
                self.corners[i].brake.lock(&mut x[WHEELS + i]);
            }
            self.load_transfer_start = [0.0; 2];
        }
    }

    fn outputs(&mut self, t: f64, x: &[f64]) {
        // From the states alone (no holding check), so that the outputs feed no torque input through.
        // At rest static friction holds the vehicle: no slip forces, static loads.
        let at_rest = self.standstill.stopped || Self::at_zero(x);
        let motion = if at_rest {
            Motion { steer: self.steering.at(t), loads: self.loads([0.0; 2]), ..Motion::default() }
        } else {
            self.motion(t, x)
        };
        let (vx, vy) = (x[VX], x[VY]);
        for (i, corner) in self.corners.iter_mut().enumerate() {
            corner.wheel_speed = x[WHEELS + i];
            corner.slip = motion.slips[i];
            corner.slip_angle = motion.slip_angles[i];
            corner.longitudinal_force = motion.tires[i].longitudinal;
            corner.lateral_force = motion.tires[i].lateral;
            corner.aligning_moment = motion.tires[i].aligning_moment;
            corner.load = motion.loads[i];
        }
        self.path.record(&x[PATH]);
        self.steering.road_wheel_angle = motion.steer;
        self.longitudinal_speed = vx;
        self.lateral_velocity = vy;
        self.vehicle_speed = vx.hypot(vy);
        self.yaw_rate = x[YAW_RATE];
        self.sideslip_angle = vy.atan2(vx.abs().max(self.tire.low_speed));
        [self.longitudinal_acceleration, self.lateral_acceleration] = motion.acceleration;
        self.yaw_acceleration = motion.yaw_acceleration;
        self.aerodynamic_drag = self.aero.drag(vx, 0.0);
        self.standstill.record(at_rest, &x[TRIP]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::instance::{write, Kind};
    use crate::fmi2::logger::Logger;
    use crate::fmi2::types::fmi2CallbackFunctions;
    use crate::fmi2::{Instance, ModelInfo, Snapshot};
    use crate::model::{Causality, Value};
    use std::ffi::CString;
    use std::sync::Arc;

    /// The default experiment at 3.5 s (steered, braking in the turn): its state.
    fn braking_in_a_turn() -> (Arc<ModelInfo<Vehicle7Dof>>, Snapshot<Vehicle7Dof>) {
        let info = Arc::new(ModelInfo::<Vehicle7Dof>::new());
        let callbacks = fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        let logger = Logger::new(&callbacks, CString::new("test").unwrap(), false);
        let mut instance = Instance::new(Arc::clone(&info), Kind::CoSimulation, logger, None);
        instance.setup_experiment(None, 0.0, None).unwrap();
        instance.enter_initialization_mode().unwrap();
        instance.exit_initialization_mode().unwrap();
        instance.do_step(0.0, 3.5).unwrap();
        let snapshot = instance.get_state().unwrap();
        (info, snapshot)
    }

    fn bits(m: &Motion) -> Vec<u64> {
        let tires =
            m.tires.iter().flat_map(|f| [f.longitudinal, f.lateral, f.aligning_moment, f.rolling_resistance]);
        [m.steer, m.yaw_acceleration]
            .into_iter()
            .chain(m.slips)
            .chain(m.slip_angles)
            .chain(m.loads)
            .chain(tires)
            .chain(m.acceleration)
            .chain(m.brakes)
            .chain(m.free_torques)
            .map(f64::to_bits)
            .collect()
    }

    /// The model without its kept forces and motions, as a restored FMU state starts.
    fn fresh(model: &Vehicle7Dof) -> Vehicle7Dof {
        let mut fresh = model.clone();
        fresh.update_parameters();
        fresh
    }

    /// The solution is consistent: the loads are the quasi-static ones of the accelerations it returns,
    /// within 1e-9 m/s² times the load transfer per m/s² (m h/(2L) ≈ 120 kg here, plus the lateral
    /// share), and the kept motion, from the forces the substep end kept, is the one a fresh solve
    /// gives, bit for bit.
    #[test]
    fn load_transfer_is_consistent_and_kept_motion_is_fresh() {
        let (_, snapshot) = braking_in_a_turn();
        let (model, x, t) = (&snapshot.model, &snapshot.x, snapshot.time);
        assert!(model.start_forces.is_some(), "the substep end keeps the forces at the new start");
        let motion = model.motion(t, x);
        assert!(
            motion.acceleration[0] < -3.0 && motion.acceleration[1].abs() > 1.0,
            "{:?}",
            motion.acceleration
        );
        let expected = model.loads(motion.acceleration);
        for (load, expected) in motion.loads.iter().zip(expected) {
            assert!((load - expected).abs() <= 1e-9 * 1000.0, "{load} vs {expected}");
        }
        assert_eq!(bits(&model.motion(t, x)), bits(&fresh(model).motion(t, x)));
    }

    /// The solve is smooth in its start: moving the start by up to 1e-9 m/s² (where a convergence
    /// test's tolerance sat, whose count of steps a last bit could change) moves the accelerations by
    /// round-off only, as a fixed count of Newton steps leaves ~c Δa² of the start's distance Δa. The
    /// yaw acceleration's scale is that of the accelerations over the lever l_f [1/m] (the moments it
    /// sums are that large, its value in the turn smaller).
    #[test]
    fn load_transfer_is_smooth_in_its_start() {
        let (_, snapshot) = braking_in_a_turn();
        let (t, x, start) = (snapshot.time, &snapshot.x, snapshot.model.load_transfer_start);
        let reference = snapshot.model.motion(t, x);
        let scale = reference.acceleration[0].hypot(reference.acceleration[1]);
        for k in -10..=10 {
            let mut model = fresh(&snapshot.model);
            let shift = f64::from(k) * 1e-10;
            model.load_transfer_start = [start[0] + shift, start[1] - shift];
            let motion = model.motion(t, x);
            for (value, expected) in motion.acceleration.iter().zip(reference.acceleration) {
                assert!(
                    (value - expected).abs() <= 1e-14 * scale,
                    "start moved by {shift:e}: {value} vs {expected}"
                );
            }
            let yaw = (motion.yaw_acceleration - reference.yaw_acceleration).abs();
            assert!(
                yaw <= 1e-14 * scale / model.cg_to_front_axle,
                "start moved by {shift:e}: r' moved {yaw:e}"
            );
        }
    }

    /// Starts far enough off that more steps are blended in (the step after the first one longer
    /// than 1e-9 m/s²: Δa ~ 1.6e-3 m/s²) leave no jump: over starts 1e-4 .. 1e-2 m/s² off, each 0.02 %
    /// farther than the last, the accelerations change by < 1e-11 m/s² (a count that a tolerance of
    /// 1e-9 m/s² switched would jump by ~2e-10 m/s²), and they are solved to 1e-9 m/s² throughout.
    #[test]
    fn refinement_is_continuous_in_the_start() {
        let (_, snapshot) = braking_in_a_turn();
        let (t, x, start) = (snapshot.time, &snapshot.x, snapshot.model.load_transfer_start);
        let solution = snapshot.model.motion(t, x).acceleration;
        let at = |offset: f64| {
            let mut model = fresh(&snapshot.model);
            model.load_transfer_start = [start[0] + offset, start[1] - offset];
            model.motion(t, x).acceleration
        };
        let (mut offset, mut last) = (1e-4, at(1e-4));
        while offset < 1e-2 {
            offset *= 1.0002;
            let next = at(offset);
            for k in 0..2 {
                let jump = (next[k] - last[k]).abs();
                assert!(jump < 1e-11, "start {offset:e} m/s2 off: a[{k}] moved {jump:e} m/s2");
                assert!((next[k] - solution[k]).abs() <= 1e-9, "start {offset:e} m/s2 off: {next:?}");
            }
            last = next;
        }
    }

    /// Every input is in the key of the kept motion: after changing any of the 16 Real inputs (each
    /// changes the motion) the kept motion is the fresh one.
    #[test]
    fn changing_any_input_solves_afresh() {
        let (info, mut snapshot) = braking_in_a_turn();
        let t = snapshot.time;
        let before = bits(&snapshot.model.motion(t, &snapshot.x));
        let (mut inputs, mut changed) = (0, 0);
        for (spec, access) in info.interface.variables.iter().zip(&info.access) {
            let (Causality::Input, Value::Real(start)) = (spec.causality, &spec.start) else { continue };
            let mut s = snapshot.clone();
            assert!(write(access, &mut s, &Value::Real(start + 0.1)));
            let kept = bits(&s.model.motion(t, &s.x));
            assert_eq!(kept, bits(&fresh(&s.model).motion(t, &s.x)), "{}", spec.name);
            inputs += 1;
            changed += usize::from(kept != before);
        }
        assert_eq!((inputs, changed), (16, 16), "every input changes the motion");
        snapshot.model.tire.friction = 0.9;
        let kept = bits(&snapshot.model.motion(t, &snapshot.x));
        assert_ne!(kept, before, "the road friction (a tunable parameter) is part of the key");
    }

    /// The stiffness is an upper estimate of the wheel spin's decay rate: at 3.5 s (19 m/s, braking
    /// in the turn) and with the speeds scaled down to 1.7 m/s and 0.25 m/s (below v_low), it lies
    /// between 1 and 2 times the largest −∂ω̇_i/∂ω_i, a central difference of the derivatives
    /// (measured 1.4, 1.4 and 1.7: the estimate takes the tire's steepest slope at any slip).
    #[test]
    fn stiffness_bounds_the_wheel_spin_decay() {
        let (_, snapshot) = braking_in_a_turn();
        for speed_scale in [1.0, 0.1, 0.015] {
            let model = fresh(&snapshot.model);
            let mut x = snapshot.x.clone();
            x[VX..WHEELS + 4].iter_mut().for_each(|v| *v *= speed_scale);
            let t = 3.5;
            let (mut plus, mut minus) = (vec![0.0; 13], vec![0.0; 13]);
            let mut fastest: f64 = 0.0;
            for i in 0..4 {
                let step = 1e-6 * x[WHEELS + i].abs().max(1.0);
                let mut moved = x.clone();
                moved[WHEELS + i] += step;
                model.derivatives(t, &moved, &mut plus);
                moved[WHEELS + i] -= 2.0 * step;
                model.derivatives(t, &moved, &mut minus);
                fastest = fastest.max(-(plus[WHEELS + i] - minus[WHEELS + i]) / (2.0 * step));
            }
            let estimate = model.stiffness(t, &x).unwrap();
            assert!(
                fastest <= estimate && estimate <= 2.0 * fastest,
                "speed x {speed_scale}: estimate {estimate} /s, decay {fastest} /s"
            );
        }
    }
}
