//! Lateral vehicle kinematic model (book §3.2; Rajamani §2.2): the bicycle without tire slip, for low
//! speeds. The velocity of each axle points along its wheel, so the path follows from the steer angles
//! alone.
//!
//! ```text
//! β  = atan((l_f tan δ_r + l_r tan δ_f) / L)        (sideslip at the CG)
//! ψ' = V cos β (tan δ_f − tan δ_r) / L
//! X' = V cos(ψ + β),   Y' = V sin(ψ + β)
//! ```

use super::path::Path;
use super::steering::Steering;
use crate::model::{Experiment, Model, Reads, StateVariable, Variable};
use crate::models::held::Held;

#[derive(Debug, Clone, Default)]
pub struct KinematicBicycle {
    /// l_f, l_r [m].
    cg_to_front_axle: f64,
    cg_to_rear_axle: f64,
    /// V [m/s] at the CG (input), negative when reversing.
    vehicle_speed: f64,
    steering: Steering,
    /// δ_r [rad] (input), left positive.
    rear_steer_angle: f64,
    /// |R| reported for straight driving [m].
    turn_radius_limit: f64,
    path: Path,
    sideslip_angle: f64,
    yaw_rate: f64,
    path_curvature: f64,
    turn_radius: f64,
    /// The geometry of the last steer angles and axle distances: steering inputs are held over a
    /// step, so its four RK4 stages share one tan, atan and sin_cos.
    geometry: Held<4, Geometry>,
}

/// What the steer angles and axle distances give the motion.
#[derive(Debug, Clone, Copy)]
struct Geometry {
    sideslip_angle: f64,
    /// (sin β, cos β).
    sideslip_sin_cos: (f64, f64),
    /// κ = ψ'/V [1/m].
    curvature: f64,
}

impl Geometry {
    /// For front and rear steer angles δ_f, δ_r [rad] and axle distances l_f, l_r [m].
    fn of([front_steer, rear_steer, lf, lr]: [f64; 4]) -> Self {
        let (front, rear) = (front_steer.tan(), rear_steer.tan());
        let sideslip_angle = ((lf * rear + lr * front) / (lf + lr)).atan();
        let sideslip_sin_cos = sideslip_angle.sin_cos();
        Geometry {
            sideslip_angle,
            sideslip_sin_cos,
            curvature: sideslip_sin_cos.1 * (front - rear) / (lf + lr),
        }
    }
}

/// The motion at one instant: the front steer angle and its geometry.
struct Motion {
    steer: f64,
    geometry: Geometry,
}

impl KinematicBicycle {
    fn steering(&mut self) -> &mut Steering {
        &mut self.steering
    }

    fn path(&mut self) -> &mut Path {
        &mut self.path
    }

    /// The outputs at (t, x), and in `derivatives` (if Some) dx/dt there, from the same motion.
    fn outputs_at(&mut self, t: f64, x: &[f64], derivatives: Option<&mut [f64]>) {
        let motion = self.motion(t);
        if let Some(dx) = derivatives {
            self.write_derivatives(x, &motion.geometry, dx);
        }
        let Motion { steer, geometry: Geometry { sideslip_angle, curvature, .. } } = motion;
        let limit = self.turn_radius_limit;
        self.steering.road_wheel_angle = steer;
        self.sideslip_angle = sideslip_angle;
        self.path_curvature = curvature;
        self.yaw_rate = self.vehicle_speed * curvature;
        self.turn_radius =
            if curvature.abs() * limit > 1.0 { 1.0 / curvature } else { limit.copysign(curvature) };
        self.path.record(x);
    }

    /// dx of the path states x on the `geometry` at the vehicle speed.
    #[inline(always)]
    fn write_derivatives(&self, x: &[f64], geometry: &Geometry, dx: &mut [f64]) {
        let Geometry { sideslip_sin_cos: (sin, cos), curvature, .. } = *geometry;
        let speed = self.vehicle_speed;
        dx.copy_from_slice(&self.path.rates(x[2], speed * cos, speed * sin, speed * curvature));
    }

    fn motion(&self, t: f64) -> Motion {
        let steer = self.steering.at(t);
        let args = [steer, self.rear_steer_angle, self.cg_to_front_axle, self.cg_to_rear_axle];
        Motion { steer, geometry: self.geometry.of(args, Geometry::of) }
    }
}

/// What the course angle and the curvature read (`Model::DERIVATIVE_DEPENDENCIES`).
const STEERING_AND_SPEED: &[&str] = &["vehicle_speed", "steer_angle", "handwheel_angle", "rear_steer_angle"];

impl Model for KinematicBicycle {
    const IDENTIFIER: &'static str = "KinematicBicycle";
    const DESCRIPTION: &'static str =
        "Kinematic bicycle (lateral vehicle kinematic model): path from speed and front/rear steer angles, no tire slip";
    const DOCUMENTATION: &'static str = "The lateral vehicle kinematic model (book 3.2, Rajamani 2.2): both wheels of an axle are lumped into one and every wheel rolls without slip, so the velocity of each axle points along its wheel. This holds at low speed (lateral acceleration well below about 0.5 g); at higher speed use Bicycle2Dof. The reference point is the CG, l_f behind the front axle and l_r ahead of the rear axle, L = l_f + l_r.

Equations: sideslip at the CG beta = atan((l_f tan delta_r + l_r tan delta_f)/L); yaw rate psi' = V cos(beta) (tan delta_f - tan delta_r)/L; path X' = V cos(psi + beta), Y' = V sin(psi + beta). V is the speed of the CG (input vehicle_speed; negative reverses). The path curvature is kappa = cos(beta)(tan delta_f - tan delta_r)/L and the turn radius R = 1/kappa (L/(cos(beta) tan(delta_f)) without rear steer); where the radius would exceed turn_radius_limit (driving straight), turn_radius reports that limit with the sign of the curvature. Signs follow ISO 8855: y, steer and yaw angles left positive; a positive rear steer angle turns the rear wheels to the left (both axles steered equally to the same side move the car sideways without yawing).

Steering: the front road-wheel angle is steer_angle + handwheel_angle/steering_ratio plus the built-in step steer (test_steer), which makes the default experiment a step into a circle. Set test_steer to external when a driver model, a controller or a scenario file steers.";
    const PARAMETER_SOURCE: &'static str = "H1, Rajamani sedan (R. Rajamani, Vehicle Dynamics and Control, ch. 3, p. 52): l_f = 1.1 m, l_r = 1.58 m. Speed 10 m/s, step steer 10 deg, steering ratio 16 and turn_radius_limit 10 km are choices of this FMU.";
    const STATES: usize = 3;
    const STATE_VARIABLES: &'static [StateVariable] = &Path::STATES;
    /// X' and Y' turn the speed along the course angle by the yaw angle; ψ' = V κ; the sideslip and the
    /// curvature follow from the steering.
    const DERIVATIVE_DEPENDENCIES: Option<&'static [Reads]> = Some(&[
        &[&["yaw_angle"], STEERING_AND_SPEED],
        &[&["yaw_angle"], STEERING_AND_SPEED],
        &[STEERING_AND_SPEED],
    ]);
    const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 10.0, step_size: 1e-2 };

    fn variables() -> Vec<Variable<Self>> {
        let steer_inputs = ["steer_angle", "handwheel_angle", "rear_steer_angle"];
        let all_inputs = ["steer_angle", "handwheel_angle", "rear_steer_angle", "vehicle_speed"];
        let mut variables = vec![
            Variable::parameter("cg_to_front_axle", 1.1, |m: &mut Self| &mut m.cg_to_front_axle)
                .unit("m")
                .positive()
                .describe("Distance l_f from the CG forward to the front axle"),
            Variable::parameter("cg_to_rear_axle", 1.58, |m: &mut Self| &mut m.cg_to_rear_axle)
                .unit("m")
                .positive()
                .describe("Distance l_r from the CG back to the rear axle"),
            Variable::input("vehicle_speed", 10.0, |m: &mut Self| &mut m.vehicle_speed)
                .unit("m/s")
                .display("km/h")
                .describe("Speed V of the CG along its path (negative: reversing)"),
            Variable::input("rear_steer_angle", 0.0, |m: &mut Self| &mut m.rear_steer_angle)
                .unit("rad")
                .display("deg")
                .describe("Rear road-wheel steer angle, left positive (0 for a front-steered car)"),
            Variable::parameter("turn_radius_limit", 10_000.0, |m: &mut Self| &mut m.turn_radius_limit)
                .unit("m")
                .positive()
                .describe("Largest turn_radius reported: the value for straight driving, where the radius is infinite"),
            Variable::output("sideslip_angle", |m: &mut Self| &mut m.sideslip_angle)
                .unit("rad")
                .display("deg")
                .depends_on(&steer_inputs)
                .describe("Sideslip angle beta at the CG: angle from the vehicle x axis to the velocity of the CG"),
            Variable::output("yaw_rate", |m: &mut Self| &mut m.yaw_rate)
                .unit("rad/s")
                .display("deg/s")
                .depends_on(&all_inputs)
                .describe("Yaw rate psi' = V cos(beta)(tan delta_f - tan delta_r)/L, left positive"),
            Variable::output("path_curvature", |m: &mut Self| &mut m.path_curvature)
                .unit("1/m")
                .depends_on(&steer_inputs)
                .describe("Curvature of the CG path cos(beta)(tan delta_f - tan delta_r)/L, positive turning left"),
            Variable::output("turn_radius", |m: &mut Self| &mut m.turn_radius)
                .unit("m")
                .depends_on(&steer_inputs)
                .describe("Radius of the CG path 1/path_curvature, positive turning left, limited to +-turn_radius_limit (driving straight: the limit)"),
        ];
        variables.extend(Steering::variables(Self::steering, 10f64.to_radians()));
        variables.extend(Path::variables(Self::path));
        variables
    }

    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        self.steering.next_breakpoint(t)
    }

    fn derivatives(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        self.write_derivatives(x, &self.motion(t).geometry, dx);
    }

    crate::models::outputs_with_derivatives!();
}
