//! Quarter car with two degrees of freedom (book §2.3): sprung and unsprung masses, suspension spring
//! and damper, tire spring and optional tire damping.
//!
//! ```text
//! m_s z_s'' = −k_s (z_s − z_u) − c_s (z_s' − z_u')
//! m_u z_u'' =  k_s (z_s − z_u) + c_s (z_s' − z_u') − k_t (z_u − z_r) − c_t (z_u' − z_r')
//! ```

use super::corner::{Corner, Suspension};
use super::modes::{modes, not_finite, Mode};
use crate::model::{Experiment, Model, StateVariable, Variable};
use crate::models::join_states;
use crate::models::ranges::{Within, DAMPING, MASS, STIFFNESS};
use crate::units::STANDARD_GRAVITY;
use nalgebra::{DMatrix, Matrix2};

#[derive(Debug, Clone, Default)]
pub struct QuarterCar2Dof {
    corner: Corner,
    /// Wheel, tire, brake and half the suspension links [kg].
    unsprung_mass: f64,
    /// The tire as a spring and damper between wheel centre and road.
    tire: Suspension,
    wheel_displacement: f64,
    wheel_velocity: f64,
    wheel_acceleration: f64,
    /// Wheel minus road [m]: negative when the tire is compressed further.
    tire_deflection: f64,
    /// Tire load minus its static value [N]: positive for more load.
    dynamic_tire_load: f64,
    /// Static plus dynamic tire load [N]; negative would mean lift-off (not modelled).
    tire_load: f64,
    wheel_hop: Mode,
}

/// The wheel's states [z_u, z_u'] from static equilibrium: the wheel_displacement and wheel_velocity outputs.
const WHEEL_STATES: [StateVariable; 2] = [
    crate::state_variable!(
        "wheel_displacement",
        "m",
        "m/s",
        "Wheel vertical displacement from static equilibrium, up positive"
    ),
    crate::state_variable!("wheel_velocity", "m/s", "m/s2", "Wheel vertical velocity, up positive"),
];

/// The forces acting at one instant [N].
struct Forces {
    /// On the body from the suspension, up positive.
    suspension: f64,
    /// On the wheel from the tire beyond its static load, up positive.
    tire: f64,
}

impl QuarterCar2Dof {
    fn corner(&mut self) -> &mut Corner {
        &mut self.corner
    }

    /// Body and wheel-hop modes of the parameters (None if they are not finite).
    fn modes(&self) -> Option<(Mode, Mode)> {
        let (s, t) = (&self.corner.suspension, &self.tire);
        let mass = Matrix2::new(self.corner.sprung_mass, 0.0, 0.0, self.unsprung_mass);
        let damping = Matrix2::new(s.damping, -s.damping, -s.damping, s.damping + t.damping);
        let stiffness = Matrix2::new(s.stiffness, -s.stiffness, -s.stiffness, s.stiffness + t.stiffness);
        let dynamic = |m: Matrix2<f64>| DMatrix::from_column_slice(2, 2, m.as_slice());
        let found = modes(&dynamic(mass), &dynamic(damping), &dynamic(stiffness))?;
        Some((found[0], found[1]))
    }

    /// Suspension and tire forces for states [z_s, z_s', z_u, z_u'] and road (height, rate).
    fn forces(&self, x: &[f64], (road, road_rate): (f64, f64)) -> Forces {
        let (zs, vs, zu, vu) = (x[0], x[1], x[2], x[3]);
        Forces {
            suspension: self.corner.suspension.force(zs - zu, vs - vu),
            tire: self.tire.force(zu - road, vu - road_rate),
        }
    }

    /// The outputs at (t, x), and in `derivatives` (if Some) dx/dt there, from the same forces.
    fn outputs_at(&mut self, t: f64, x: &[f64], derivatives: Option<&mut [f64]>) {
        let road = self.corner.road.at(t);
        let f = self.forces(x, road);
        if let Some(dx) = derivatives {
            self.write_derivatives(x, &f, dx);
        }
        self.corner.road.total_height = road.0;
        self.corner.record_body(x[0], x[1], x[0] - x[2], x[1] - x[3]);
        self.wheel_displacement = x[2];
        self.wheel_velocity = x[3];
        self.wheel_acceleration = (f.tire - f.suspension) / self.unsprung_mass;
        self.tire_deflection = x[2] - road.0;
        self.dynamic_tire_load = f.tire;
        self.tire_load = (self.corner.sprung_mass + self.unsprung_mass) * STANDARD_GRAVITY + f.tire;
    }

    /// dx = [z_s', z_s'', z_u', z_u''] of the states x under the forces `f`.
    #[inline(always)]
    fn write_derivatives(&self, x: &[f64], f: &Forces, dx: &mut [f64]) {
        dx[0] = x[1];
        dx[1] = f.suspension / self.corner.sprung_mass;
        dx[2] = x[3];
        dx[3] = (f.tire - f.suspension) / self.unsprung_mass;
    }
}

impl Model for QuarterCar2Dof {
    const IDENTIFIER: &'static str = "QuarterCar2Dof";
    const DESCRIPTION: &'static str =
        "Quarter car, 2 DOF: sprung and unsprung masses, suspension and tire springs and dampers";
    const DOCUMENTATION: &'static str = "One corner of the car with body (sprung mass m_s) and wheel (unsprung mass m_u). The suspension spring k_s and damper c_s act between body and wheel; the tire is a spring k_t with optional damping c_t between wheel and road. States are body and wheel displacement and velocity from static equilibrium, so gravity drops out and a flat road leaves the car at rest.

Body: m_s times its acceleration equals the suspension force, minus k_s times the suspension travel (z_s minus z_u) minus c_s times its rate. Wheel: m_u times its acceleration equals minus that suspension force plus the tire force, minus k_t times the tire deflection (z_u minus the road height) minus c_t times its rate. The dynamic tire load is the tire force beyond the static load (m_s + m_u) g; tire_load adds the static load, and a negative value would mean the wheel leaves the road, which this linear model does not represent.

The road under the tire is the road_height input plus the built-in test road (a half-sine bump by default; set test_road to external to drive the road from another FMU). Calculated parameters: natural frequency and damping ratio of the body and wheel-hop modes, from the eigenvalues of the 4x4 state matrix.";
    const PARAMETER_SOURCE: &'static str = "m_s = 250 kg, m_u = 20 kg, k_s = 20000 N/m, c_s = 1000 N s/m, k_t = 140000 N/m: the quarter-car set of github.com/betts-jt/Mod_Sim_HalfCar (QuarterCarModel/SetCoefficients.m); tire damping 0 (the set has none).";
    const STATES: usize = 4;
    /// Linear springs and dampers, linear in the road input.
    const LINEAR: bool = true;
    const STATE_VARIABLES: &'static [StateVariable] =
        &join_states::<4>(&[&Corner::BODY_STATES, &WHEEL_STATES]);
    const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 3.0, step_size: 1e-3 };

    fn variables() -> Vec<Variable<Self>> {
        let mut variables = Corner::variables(Self::corner, false);
        variables.extend([
            Variable::parameter("unsprung_mass", 20.0, |m: &mut Self| &mut m.unsprung_mass)
                .unit("kg")
                .within(MASS)
                .describe("Unsprung mass: wheel, tire, brake and part of the suspension links"),
            Variable::parameter("tire_stiffness", 140_000.0, |m: &mut Self| &mut m.tire.stiffness)
                .unit("N/m")
                .display("N/mm")
                .within(STIFFNESS)
                .describe("Tire vertical stiffness"),
            Variable::parameter("tire_damping", 0.0, |m: &mut Self| &mut m.tire.damping)
                .unit("N.s/m")
                .within(DAMPING)
                .describe("Tire vertical damping (often neglected: 0)"),
            Variable::output("wheel_displacement", |m: &mut Self| &mut m.wheel_displacement)
                .unit("m")
                .display("mm")
                .describe("Wheel vertical displacement from static equilibrium, up positive"),
            Variable::output("wheel_velocity", |m: &mut Self| &mut m.wheel_velocity)
                .unit("m/s")
                .describe("Wheel vertical velocity, up positive"),
            Variable::output("wheel_acceleration", |m: &mut Self| &mut m.wheel_acceleration)
                .unit("m/s2")
                .depends_on(&["road_height", "road_height_rate"])
                .describe("Wheel vertical acceleration, up positive"),
            Variable::output("tire_deflection", |m: &mut Self| &mut m.tire_deflection)
                .unit("m")
                .display("mm")
                .depends_on(&["road_height"])
                .describe("Wheel minus road height from static equilibrium: negative when the tire is compressed further"),
            Variable::output("dynamic_tire_load", |m: &mut Self| &mut m.dynamic_tire_load)
                .unit("N")
                .depends_on(&["road_height", "road_height_rate"])
                .describe("Tire vertical load minus its static value, positive for more load (road holding)"),
            Variable::output("tire_load", |m: &mut Self| &mut m.tire_load)
                .unit("N")
                .depends_on(&["road_height", "road_height_rate"])
                .describe("Tire vertical load: static (m_s + m_u) g plus dynamic_tire_load; below 0 the wheel would lift off"),
            Variable::calculated("wheel_hop_frequency", |m: &mut Self| &mut m.wheel_hop.frequency)
                .unit("Hz")
                .tunable()
                .describe("Natural frequency |lambda|/(2 pi) of the wheel-hop mode of the damped system"),
            Variable::calculated("wheel_hop_damping_ratio", |m: &mut Self| &mut m.wheel_hop.damping_ratio)
                .unit("1")
                .tunable()
                .describe("Damping ratio -Re(lambda)/|lambda| of the wheel-hop mode"),
        ]);
        variables
    }

    fn validate(&self) -> Result<(), String> {
        self.modes().map(|_| ()).ok_or_else(|| not_finite("the masses, springs and dampers"))
    }

    fn update_parameters(&mut self) {
        self.corner.road.update();
        if let Some((body, wheel)) = self.modes() {
            (self.corner.body_mode, self.wheel_hop) = (body, wheel);
        }
    }

    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        self.corner.road.next_breakpoint(t)
    }

    fn derivatives(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        self.write_derivatives(x, &self.forces(x, self.corner.road.at(t)), dx);
    }

    /// On a flat road at rest: the forces of the states alone.
    fn unforced_derivatives(&self, x: &[f64], dx: &mut [f64]) -> bool {
        self.write_derivatives(x, &self.forces(x, (0.0, 0.0)), dx);
        true
    }

    fn forcing_held(&self, start: f64, end: f64) -> bool {
        self.corner.road.is_held_during(start, end)
    }

    crate::models::outputs_with_derivatives!();
}
