//! The path of a vehicle in the plane: earth-fixed position of the reference point and yaw angle,
//! integrated from the body-fixed velocities (ISO 8855: X, Y earth-fixed with Y to the left of the
//! initial heading, yaw angle ψ from X to the vehicle x axis, left positive).

use crate::model::{Lens, StateVariable, Variable};
use crate::models::held::HeldSinCos;

/// Earth-fixed position and yaw angle, the last three states of every handling model.
#[derive(Debug, Clone, Default)]
pub struct Path {
    pub position_x: f64,
    pub position_y: f64,
    pub yaw_angle: f64,
    /// What `rates` keeps to compute sin and cos of the yaw angle (a cache, not model state).
    heading: HeadingTrig,
}

/// Yaw angles are split into a multiple of 1/GRID rad and a remainder below 1/GRID rad in size.
const GRID: f64 = 64.0;

/// Largest yaw angle [rad] split that way; beyond it (about 1.6·10⁸ turns) libm's
/// sin_cos is used.
const SPLIT_LIMIT: f64 = 1e9;

/// sin and cos of the yaw angle without a libm call per evaluation: ψ = k/GRID + δ with k whole
/// and |δ| < 1/GRID. sin and cos of k/GRID are kept for the last k (the heading changes by much
/// less than 1/GRID rad over a step), those of δ are their Taylor series, and the angle sum
/// combines them. A pure function of ψ: the kept values depend on k alone, so results do not
/// depend on which evaluations came before.
#[derive(Debug, Clone, Default)]
struct HeadingTrig {
    /// sin and cos of the last k/GRID.
    grid_point: HeldSinCos,
}

impl HeadingTrig {
    /// (sin ψ, cos ψ), within an ulp of 1 of libm's.
    fn sin_cos(&self, angle: f64) -> (f64, f64) {
        if angle.abs() > SPLIT_LIMIT {
            return angle.sin_cos();
        }
        // NaN splits into k = 0 and δ = NaN, and gives NaN like libm.
        let k = (angle * GRID) as i64;
        // Exact: k / GRID holds the bits of ψ above 1/GRID, δ the rest.
        let grid_angle = k as f64 / GRID;
        let d = angle - grid_angle;
        let (sin_k, cos_k) = self.grid_point.sin_cos(grid_angle);
        // Taylor series of sin δ and cos δ − 1 to δ⁷ and δ⁶; the rest is below 1e-19 at |δ| < 1/64.
        let d2 = d * d;
        let sin_d = d + d * d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 - d2 * (1.0 / 5040.0)));
        let cos_d_minus_1 = d2 * (-0.5 + d2 * (1.0 / 24.0 - d2 * (1.0 / 720.0)));
        // The angle sum, written as corrections to sin and cos of k/GRID (which they barely change).
        (sin_k + (cos_k * sin_d + sin_k * cos_d_minus_1), cos_k + (cos_k * cos_d_minus_1 - sin_k * sin_d))
    }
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
    pub fn rates(&self, yaw_angle: f64, forward: f64, lateral: f64, yaw_rate: f64) -> [f64; 3] {
        let (sin, cos) = self.heading.sin_cos(yaw_angle);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Against libm's sin_cos over ±20 turns, at the grid points, one ulp either side of them and
    /// between them: within one ulp of 1 (2.2e-16; measured 1.1e-16), about libm's own error.
    #[test]
    fn heading_sin_cos_is_libms_to_an_ulp() {
        let trig = HeadingTrig::default();
        let mut angles: Vec<f64> = (-8000..=8000).map(|k| k as f64 / GRID).collect();
        angles.extend(angles.clone().iter().flat_map(|&a| [a.next_down(), a.next_up()]));
        angles.extend((0..200_000).map(|i| -125.0 + i as f64 * 1.25e-3 + 3.1e-7));
        let mut worst: f64 = 0.0;
        for angle in angles {
            let ((sin, cos), (libm_sin, libm_cos)) = (trig.sin_cos(angle), angle.sin_cos());
            worst = worst.max((sin - libm_sin).abs()).max((cos - libm_cos).abs());
        }
        assert!(worst <= f64::EPSILON, "largest difference {worst:e}");
    }

    /// A pure function of the angle: the same bits whatever was evaluated before (the kept grid
    /// point differs), so a restored FMU state replays bit for bit.
    #[test]
    fn heading_sin_cos_does_not_depend_on_what_came_before() {
        for angle in [0.3, -2.7, 100.015625, 1e-300, 0.0] {
            let fresh = HeadingTrig::default().sin_cos(angle);
            let after_other = HeadingTrig::default();
            after_other.sin_cos(-angle + 5.0);
            assert_eq!(after_other.sin_cos(angle), fresh, "{angle}");
            assert_eq!(after_other.sin_cos(angle), fresh, "{angle}, kept");
        }
        let trig = HeadingTrig::default();
        assert!(trig.sin_cos(f64::NAN).0.is_nan() && trig.sin_cos(f64::INFINITY).1.is_nan());
        assert_eq!(trig.sin_cos(1e12), 1e12f64.sin_cos());
    }
}
