//! Rolling resistance (reference sheet §6.3): a force along x opposing the motion,
//!
//! ```text
//! F_rr = −(f0 + f1 |V| + f2 V²) Fz tanh(4 V / v_thr)
//! ```
//!
//! The polynomial covers the constant form (f1 = f2 = 0), Wong's and Gillespie's linear form
//! f0 (1 + V/V1) (f1 = f0/V1) and the quadratic form a + b V² (f2 = b). The tanh replaces sgn(V) so that
//! the force passes smoothly through zero at standstill (the MathWorks "Rolling Resistance" block form);
//! above a few v_thr it is the full force. v_thr = 0 gives the plain sgn(V).

use crate::model::{Lens, Variable};
#[derive(Debug, Clone, PartialEq)]
pub struct RollingResistance {
    /// f0 [1]: coefficient at zero speed.
    pub coefficient: f64,
    /// f1 [s/m]: growth of the coefficient per m/s.
    pub speed_coefficient: f64,
    /// f2 [s²/m²]: growth of the coefficient per (m/s)².
    pub speed_squared_coefficient: f64,
    /// v_thr [m/s], ≥ 0: speed scale of the smooth sign change at standstill.
    pub threshold_speed: f64,
}

impl Default for RollingResistance {
    /// Wong's form for passenger-car tires on concrete, f_r = 0.01 (1 + V/(160 km/h)) (Wong, *Theory of
    /// Ground Vehicles*, eq. 1.4; the sheet marks its coefficients [verify]); v_thr = 0.1 m/s.
    fn default() -> Self {
        RollingResistance::speed_dependent(0.01, 160.0 / 3.6)
    }
}

impl RollingResistance {
    /// Constant coefficient `coefficient` [1].
    pub fn constant(coefficient: f64) -> Self {
        RollingResistance {
            coefficient,
            speed_coefficient: 0.0,
            speed_squared_coefficient: 0.0,
            threshold_speed: 0.1,
        }
    }

    /// f0 (1 + |V|/reference_speed), reference_speed [m/s] > 0.
    pub fn speed_dependent(coefficient: f64, reference_speed: f64) -> Self {
        RollingResistance { speed_coefficient: coefficient / reference_speed, ..Self::constant(coefficient) }
    }

    /// The rolling-resistance coefficient at `speed` [m/s].
    pub fn coefficient_at(&self, speed: f64) -> f64 {
        self.coefficient
            + self.speed_coefficient * speed.abs()
            + self.speed_squared_coefficient * speed * speed
    }

    /// Force along x [N] on a tire under `vertical_load` [N] rolling at `speed` [m/s].
    pub fn force(&self, vertical_load: f64, speed: f64) -> f64 {
        -self.coefficient_at(speed) * vertical_load * smooth_sign(speed, self.threshold_speed)
    }
}

/// The smooth sign tanh(4 V / v_thr) of `speed` V [m/s], with which rolling resistance (and a
/// brake) opposes the motion without pushing backwards at rest; sgn(V) for v_thr = 0 [m/s].
pub fn smooth_sign(speed: f64, threshold_speed: f64) -> f64 {
    if threshold_speed > 0.0 {
        (4.0 * speed / threshold_speed).tanh()
    } else {
        super::sign(speed)
    }
}

impl RollingResistance {
    /// The coefficients f0, f1, f2 as parameters of a model that holds its rolling resistance at `outer`.
    pub fn coefficient_variables<M: 'static>(
        outer: impl Lens<M, RollingResistance>,
        defaults: &RollingResistance,
    ) -> Vec<Variable<M>> {
        type R = RollingResistance;
        let own: Vec<Variable<R>> = vec![
            Variable::parameter("rolling_resistance_coefficient", defaults.coefficient, |r: &mut R| {
                &mut r.coefficient
            })
            .unit("1")
            .non_negative()
            .describe(
                "Rolling-resistance coefficient f0 at zero speed: f_r = f0 + f1 |V| + f2 V^2, force f_r Fz",
            ),
            Variable::parameter(
                "rolling_resistance_speed_coefficient",
                defaults.speed_coefficient,
                |r: &mut R| &mut r.speed_coefficient,
            )
            .unit("s/m")
            .non_negative()
            .describe("Growth f1 of the coefficient with |V| (Wong: f0/(160 km/h)); 0 for the constant form"),
            Variable::parameter(
                "rolling_resistance_speed_squared_coefficient",
                defaults.speed_squared_coefficient,
                |r: &mut R| &mut r.speed_squared_coefficient,
            )
            .unit("s2/m2")
            .non_negative()
            .describe("Growth f2 of the coefficient with V^2 (quadratic forms); 0 by default"),
        ];
        own.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed forms: constant f0 Fz; Wong's 0.01 (1 + V/160 km/h) at 80 km/h is 0.015; odd in speed, 0 at rest.
    #[test]
    fn constant_and_speed_dependent_forms() {
        let constant = RollingResistance::constant(0.012);
        assert_eq!(constant.force(4000.0, 30.0), -48.0);
        let wong = RollingResistance::default();
        assert!((wong.coefficient_at(80.0 / 3.6) - 0.015).abs() < 1e-15);
        assert!((wong.force(4000.0, 80.0 / 3.6) + 60.0).abs() < 1e-9);
        assert_eq!(wong.force(4000.0, 0.0), 0.0);
        assert_eq!(wong.force(4000.0, -10.0), -wong.force(4000.0, 10.0));
        let sharp = RollingResistance { threshold_speed: 0.0, ..constant };
        assert_eq!((sharp.force(1000.0, 0.0), sharp.force(1000.0, -1e-9)), (0.0, 12.0));
    }
}
