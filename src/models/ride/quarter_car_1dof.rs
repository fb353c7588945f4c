//! Quarter car with one degree of freedom (book §2.2): the body on the suspension spring and damper,
//! rolling on a rigid tire.
//!
//! ```text
//! m z'' = −k (z − z_r) − c (z' − z_r')
//! ```

use super::corner::Corner;
use super::modes::{modes, not_finite, Mode};
use crate::model::{Experiment, Model, StateVariable, Variable};
use nalgebra::DMatrix;

#[derive(Debug, Clone, Default)]
pub struct QuarterCar1Dof {
    corner: Corner,
}

impl QuarterCar1Dof {
    fn corner(&mut self) -> &mut Corner {
        &mut self.corner
    }

    /// dx = [z', z''] of the state x on the road (height [m], rate [m/s]).
    fn write_derivatives(&self, x: &[f64], (road, road_rate): (f64, f64), dx: &mut [f64]) {
        let c = &self.corner;
        let (z, v) = (x[0], x[1]);
        dx[0] = v;
        dx[1] = c.suspension.force(z - road, v - road_rate) / c.sprung_mass;
    }

    /// The body mode of the parameters (None if it is not finite).
    fn body_mode(&self) -> Option<Mode> {
        let c = &self.corner;
        let matrix = |v: f64| DMatrix::from_element(1, 1, v);
        modes(&matrix(c.sprung_mass), &matrix(c.suspension.damping), &matrix(c.suspension.stiffness))
            .map(|found| found[0])
    }
}

impl Model for QuarterCar1Dof {
    const IDENTIFIER: &'static str = "QuarterCar1Dof";
    const DESCRIPTION: &'static str =
        "Quarter car, 1 DOF: body on suspension spring and damper over a rigid tire";
    const DOCUMENTATION: &'static str = "The simplest ride model: one corner's sprung mass m on a linear spring k and damper c whose lower end follows the road. The tire is taken as rigid. States are the body displacement z and velocity z', measured from static equilibrium, so gravity drops out and a flat road leaves the body at rest.

Equation of motion: m times the body acceleration equals minus k times the suspension travel (z minus the road height) minus c times the travel rate (z' minus the road rate). The road under the tire is the road_height input plus the built-in test road (a half-sine bump by default; set test_road to external to drive the road from another FMU).

Calculated parameters: the natural frequency sqrt(k/m)/(2 pi) and damping ratio c/(2 sqrt(k m)), from the eigenvalues of the state matrix.";
    const PARAMETER_SOURCE: &'static str = "Body mass 250 kg, spring 20000 N/m and damper 1000 N s/m: the quarter-car set of github.com/betts-jt/Mod_Sim_HalfCar (QuarterCarModel/SetCoefficients.m), without its tire.";
    const STATES: usize = 2;
    /// Linear springs and dampers, linear in the road input.
    const LINEAR: bool = true;
    const STATE_VARIABLES: &'static [StateVariable] = &Corner::BODY_STATES;
    const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 3.0, step_size: 1e-3 };

    fn variables() -> Vec<Variable<Self>> {
        Corner::variables(Self::corner, true)
    }

    fn validate(&self) -> Result<(), String> {
        self.body_mode()
            .map(|_| ())
            .ok_or_else(|| not_finite("sprung_mass, suspension_stiffness and suspension_damping"))
    }

    fn update_parameters(&mut self) {
        self.corner.road.update();
        if let Some(mode) = self.body_mode() {
            self.corner.body_mode = mode;
        }
    }

    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        self.corner.road.next_breakpoint(t)
    }

    fn derivatives(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        self.write_derivatives(x, self.corner.road.at(t), dx);
    }

    /// On a flat road at rest: the suspension force of the states alone.
    fn unforced_derivatives(&self, x: &[f64], dx: &mut [f64]) -> bool {
        self.write_derivatives(x, (0.0, 0.0), dx);
        true
    }

    fn forcing_held(&self, start: f64, end: f64) -> bool {
        self.corner.road.is_held_during(start, end)
    }

    fn outputs(&mut self, t: f64, x: &[f64]) {
        let c = &mut self.corner;
        let (road, road_rate) = c.road.at(t);
        c.road.total_height = road;
        c.record_body(x[0], x[1], x[0] - road, x[1] - road_rate);
    }
}
