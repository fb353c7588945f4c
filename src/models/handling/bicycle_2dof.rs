//! 2DOF lateral (bicycle) model of the handling system with disturbances (book §3.3–3.4, 3.6; Rajamani
//! §2.3, Abe ch. 3–4): lateral velocity and yaw rate at constant forward speed, plus the path.
//!
//! ```text
//! m (v_y' + V r) = F_yf + F_yr + Y + Y_w
//! I_z r'         = l_f F_yf − l_r F_yr + l_s Y + l_w Y_w
//! ```
//!
//! Axle forces, slip angles (ISO sign) and disturbances are those of [`SingleTrack`].

use super::path::Path;
use super::single_track::{
    PlanarForces, SingleTrack, VehicleDefaults, LATERAL_MOTION_DEPENDENCIES, LATERAL_MOTION_STATES,
};
use crate::model::{Experiment, Model, Reads, StateVariable, Variable};
use crate::models::join_states;

#[derive(Debug, Clone, Default)]
pub struct Bicycle2Dof {
    vehicle: SingleTrack,
}

impl Bicycle2Dof {
    fn vehicle(&mut self) -> &mut SingleTrack {
        &mut self.vehicle
    }

    /// The forces at time `t` [s] and state x = [v_y, r, path], on the static tire loads.
    fn forces(&self, t: f64, x: &[f64]) -> PlanarForces {
        self.vehicle.forces(t, x[0], x[1], &self.vehicle.static_tire_loads())
    }

    /// The outputs at (t, x), and in `derivatives` (if Some) dx/dt there, from the same forces.
    fn outputs_at(&mut self, t: f64, x: &[f64], derivatives: Option<&mut [f64]>) {
        let f = self.forces(t, x);
        if let Some(dx) = derivatives {
            self.write_derivatives(x, &f, dx);
        }
        self.vehicle.record(&f, x[0], x[1], &x[2..5], f.lateral / self.vehicle.mass);
    }

    /// dx of the states x under the forces `f`.
    #[inline(always)]
    fn write_derivatives(&self, x: &[f64], f: &PlanarForces, dx: &mut [f64]) {
        let (vy, r) = (x[0], x[1]);
        dx[0] = f.lateral / self.vehicle.mass - f.speed * r;
        dx[1] = f.yaw_moment / self.vehicle.yaw_inertia;
        dx[2..5].copy_from_slice(&self.vehicle.path_rates(&x[2..5], vy, r));
    }
}

impl Model for Bicycle2Dof {
    const IDENTIFIER: &'static str = "Bicycle2Dof";
    const DESCRIPTION: &'static str =
        "2DOF bicycle handling model: lateral velocity and yaw rate at constant speed, side-force and side-wind disturbances, path";
    const DOCUMENTATION: &'static str = "The single-track (bicycle) model of the handling system: both wheels of an axle are lumped into one, the forward speed V is constant, and the states are the lateral velocity v_y of the CG and the yaw rate r (book 3.3 to 3.6, Rajamani 2.3, Abe chapters 3 and 4), plus the earth-fixed path X, Y and yaw angle psi.

Equations: m (v_y' + V r) = F_yf + F_yr + Y + Y_w and I_z r' = l_f F_yf - l_r F_yr + l_s Y + l_w Y_w. With the default linear tires the axle side forces are F_yf = -C_f alpha_f and F_yr = -C_r alpha_r with the ISO slip angles alpha_f = (v_y + l_f r)/V - delta and alpha_r = (v_y - l_r r)/V; C_f and C_r are per axle (twice the per-tire value). Rajamani writes the slip angle with the opposite sign (alpha_R = delta - (v_y + l_f r)/V, F_y = +C alpha_R): the equations are the same. All signs follow ISO 8855: y and the steer angle left positive, a positive steer angle turns the car to the left.

Nonlinear tires: tire_model = dugoff or magic_formula replaces the linear axle forces by the tire library's model for each of the two tires of an axle, each carrying half the static axle load (m g l_r/L at the front, m g l_f/L at the rear), on a road of friction_coefficient. Their cornering stiffness at that load is C/2 per tire, so at small slip they match the linear model; the slip angles are then the exact atan2((v_y + l_f r), V) - delta and atan2((v_y - l_r r), V), and the front force is turned into body axes by cos(delta). The side forces saturate at the friction limit, so the lateral acceleration stays below friction_coefficient times g.

Disturbances (Abe chapter 4): a side force Y (input side_force) acting side_force_distance ahead of the CG, and a side wind of speed v_w across the car (input side_wind_speed) producing Y_w = 0.5 rho S (V^2 + v_w^2) c_Ybeta beta_w with the aerodynamic yaw angle beta_w = atan2(v_w, V), acting side_wind_distance ahead of the CG.

Steering: the front road-wheel angle is steer_angle + handwheel_angle/steering_ratio plus the built-in step steer (test_steer). The default experiment is that step steer: set test_steer to external when a driver model, a controller or a scenario file drives steer_angle. Speed: the tunable parameter vehicle_speed, or with speed_source = input the input longitudinal_speed, held over each communication step. Slip angles divide by max(V, minimum_speed), so the model stays finite at standstill.

Calculated parameters (steady-state handling, reference sheet 4.3; they follow vehicle_speed when it is changed): understeer gradient K = (m/L)(l_r/C_f - l_f/C_r) and steer_characteristic (understeer, neutral or oversteer, from the sign of K), characteristic speed sqrt(L/K) of an understeering car and critical speed sqrt(-L/K) of an oversteering one (a speed that does not exist reads 0, never infinity: an understeering car has critical_speed = 0, meaning none, and is stable at every speed), the yaw-rate, sideslip and lateral-acceleration gains at vehicle_speed, static margin and neutral steer point, and whether the car is directionally stable at vehicle_speed. At the critical speed itself the three gains are unbounded and read 0. Above the critical speed the linear model diverges exponentially; the FMU keeps integrating and reports directionally_stable = false (a state that overflows is reported as fmi2Error).";
    const PARAMETER_SOURCE: &'static str = "H1, Rajamani sedan (R. Rajamani, Vehicle Dynamics and Control, ch. 3, p. 52): m = 1573 kg, I_z = 2873 kg m^2, l_f = 1.1 m, l_r = 1.58 m, cornering stiffness 80 000 N/rad per tire, i.e. C_f = C_r = 160 000 N/rad per axle. Side wind (Abe, Vehicle Handling Dynamics, ch. 4 exercise as in github.com/ansonxu1998/Vehicle-Handling-Dynamics twoDOFmodel_side_wind_gust_Param.m): rho = 1.29 kg/m^3, S = 1.5 m^2, l_w = -0.30 m, c_y = 0.96 at v_w = 25 m/s and V = 40 m/s, stored as the slope 0.96/atan2(25, 40) per radian of aerodynamic yaw angle. Speed 20 m/s, step steer 2 deg, steering ratio 16 and minimum_speed 1 m/s are choices of this FMU, not data of the sets.";
    const STATES: usize = 5;
    const STATE_VARIABLES: &'static [StateVariable] =
        &join_states::<5>(&[&LATERAL_MOTION_STATES, &Path::STATES]);
    /// The lateral and yaw motion read the tire slips (v_y, r, V, steering) and the side force and
    /// wind; the path turns (V, v_y) by ψ.
    const DERIVATIVE_DEPENDENCIES: Option<&'static [Reads]> = Some(&[
        &[LATERAL_MOTION_DEPENDENCIES],
        &[LATERAL_MOTION_DEPENDENCIES],
        &[Path::RATE_DEPENDENCIES[0]],
        &[Path::RATE_DEPENDENCIES[1]],
        &[Path::RATE_DEPENDENCIES[2]],
    ]);
    const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 5.0, step_size: 1e-3 };

    fn variables() -> Vec<Variable<Self>> {
        SingleTrack::variables(Self::vehicle, &VehicleDefaults::rajamani_sedan())
    }

    fn validate(&self) -> Result<(), String> {
        self.vehicle.validate()
    }

    fn update_parameters(&mut self) {
        self.vehicle.update_derived();
    }

    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        self.vehicle.steering.next_breakpoint(t)
    }

    fn derivatives(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        self.write_derivatives(x, &self.forces(t, x), dx);
    }

    crate::models::outputs_with_derivatives!();
}
