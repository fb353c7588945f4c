//! The path of a vehicle in the plane: earth-fixed position of the reference point and yaw angle,
//! integrated from the body-fixed velocities (ISO 8855: X, Y earth-fixed with Y to the left of the
//! initial heading, yaw angle ψ from X to the vehicle x axis, left positive).

use crate::model::{Lens, StateVariable, Variable};

/// Earth-fixed position and yaw angle, the last three states of every handling model.
#[derive(Debug, Clone, Default)]
pub struct Path {
    pub position_x: f64,
    pub position_y: f64,
    pub yaw_angle: f64,
}

impl Path {
    /// The path states [X, Y, ψ]: the position_x, position_y and yaw_angle outputs.
    pub const STATES: [StateVariable; 3] = [
        crate::state_variable!("position_x", "m", "m/s", "Earth-fixed X position of the vehicle reference point (CG) from its start, along the initial heading"),
        crate::state_variable!("position_y", "m", "m/s", "Earth-fixed Y position of the vehicle reference point (CG) from its start, to the left of the initial heading"),
        crate::state_variable!("yaw_angle", "rad", "rad/s", "Yaw angle from the earth-fixed X axis to the vehicle x axis, left positive (not wrapped)"),
    ];

    /// What [`Path::rates`] reads, for a vehicle whose forward speed, lateral velocity and yaw rate
    /// are named longitudinal_speed, lateral_velocity and yaw_rate (states or inputs):
    /// [X', Y', ψ'] (`Model::DERIVATIVE_DEPENDENCIES`).
    pub const RATE_DEPENDENCIES: [&'static [&'static str]; 3] = [
        &["yaw_angle", "longitudinal_speed", "lateral_velocity"],
        &["yaw_angle", "longitudinal_speed", "lateral_velocity"],
        &["yaw_rate"],
    ];

    /// d/dt (X, Y, ψ) for yaw angle ψ [rad], body velocities u forward and v to the left [m/s] and yaw
    /// rate r [rad/s]: X' = u cos ψ − v sin ψ, Y' = u sin ψ + v cos ψ, ψ' = r.
    pub fn rates(yaw_angle: f64, forward: f64, lateral: f64, yaw_rate: f64) -> [f64; 3] {
        let (sin, cos) = yaw_angle.sin_cos();
        [forward * cos - lateral * sin, forward * sin + lateral * cos, yaw_rate]
    }

    /// Stores the path outputs from the path states [X, Y, ψ].
    pub fn record(&mut self, states: &[f64]) {
        self.position_x = states[0];
        self.position_y = states[1];
        self.yaw_angle = states[2];
    }

    /// The path outputs, for a model holding its path at `outer`.
    pub fn variables<M: 'static>(outer: impl Lens<M, Path>) -> Vec<Variable<M>> {
        let variables: Vec<Variable<Path>> = vec![
            Variable::output("position_x", |p: &mut Path| &mut p.position_x)
                .unit("m")
                .describe("Earth-fixed X position of the vehicle reference point (CG); X points along the initial heading"),
            Variable::output("position_y", |p: &mut Path| &mut p.position_y)
                .unit("m")
                .describe("Earth-fixed Y position of the vehicle reference point (CG); Y points to the left of the initial heading"),
            Variable::output("yaw_angle", |p: &mut Path| &mut p.yaw_angle)
                .unit("rad")
                .display("deg")
                .describe("Heading: yaw angle from the earth-fixed X axis to the vehicle x axis, left positive (not wrapped)"),
        ];
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}
