//! What the longitudinal vehicle models share: the tire chosen from the tire library with its rolling
//! resistance and road friction, aerodynamic drag, and the low-speed regularisation of the slips.
//!
//! Low speed: the slips divide by the wheel's forward speed. Below `low_speed_threshold` v_low that
//! speed is replaced by v_low (κ = (ω r − v)/max(|v|, v_low), α = atan(v_y / max(|v_x|, v_low))), so the
//! tire forces become viscous in the slip velocity and stay finite at standstill; the rolling resistance
//! changes sign smoothly as tanh(4 v / v_low).

use crate::fmi_enum;
use crate::model::{Lens, Variable};
use crate::tire::{
    Calspan, Dugoff, Linear, LookupTable, LookupTire, MagicFormula, RollingResistance, SlipCurves, Tire,
    TireInput, TireModel, TireModelKind,
};
use std::sync::Arc;

fmi_enum! {
    /// The tire model of a vehicle, each with its parameter set from the tire library.
    pub enum VehicleTire: "VehicleTire" {
        MuSlipCurve = "mu_slip_curve", "Fx = mu(slip) Fz from the mu-slip table of the MathWorks ABS example (sldemo_absdata); no side force",
        MagicFormula = "magic_formula", "Magic Formula with Pacejka's Table A3.1 coefficients (205/60R15)",
        MagicFormulaCommonRoad = "magic_formula_commonroad", "Magic Formula with the CommonRoad tire set",
        Dugoff = "dugoff", "Dugoff tire with the tire library's default stiffnesses",
        Calspan = "calspan", "Calspan (STI) tire with the Szostak 1988 data set",
        Linear = "linear", "Linear tire with the tire library's default stiffnesses (no saturation)",
        LookupTable = "lookup_table", "Look-up table shipped with the tire library (the odd part of Table A3.1 at pure slip)",
    }
}

/// Braking slip [1] and friction coefficient [1] of the MathWorks ABS example (reference sheet §6.5).
pub const ABS_EXAMPLE_MU_SLIP: [(f64, f64); 21] = [
    (0.0, 0.0),
    (0.05, 0.4),
    (0.1, 0.8),
    (0.15, 0.97),
    (0.2, 1.0),
    (0.25, 0.98),
    (0.3, 0.96),
    (0.35, 0.94),
    (0.4, 0.92),
    (0.45, 0.9),
    (0.5, 0.88),
    (0.55, 0.855),
    (0.6, 0.83),
    (0.65, 0.81),
    (0.7, 0.79),
    (0.75, 0.77),
    (0.8, 0.75),
    (0.85, 0.73),
    (0.9, 0.72),
    (0.95, 0.71),
    (1.0, 0.7),
];

/// The ABS example's mu-slip curve as a look-up table of the tire library: Fx = −μ(−κ) Fz when braking,
/// mirrored for driving, held at μ(1) beyond |κ| = 1; no side force. Two load nodes with forces
/// proportional to the load make the bilinear table exactly μ Fz at every load. Built per instance:
/// a process-wide cache would outlive the unloaded library.
fn mu_slip_table() -> Arc<LookupTable> {
    let loads = vec![1000.0, 10_000.0];
    let braking = ABS_EXAMPLE_MU_SLIP.iter().rev().map(|&(s, mu)| (-s, -mu));
    let driving = ABS_EXAMPLE_MU_SLIP.iter().skip(1).copied();
    let (slips, values) =
        braking.chain(driving).map(|(kappa, mu)| (kappa, loads.iter().map(|fz| mu * fz).collect())).unzip();
    let no_side_force = SlipCurves::new(vec![-1.0, 1.0], vec![vec![0.0; 2]; 2]);
    Arc::new(LookupTable {
        loads,
        longitudinal_force: SlipCurves::new(slips, values),
        lateral_force: no_side_force,
        aligning_moment: None,
    })
}

impl VehicleTire {
    /// The tire library's model for this choice.
    pub fn model(self) -> TireModelKind {
        match self {
            VehicleTire::MuSlipCurve => {
                TireModelKind::Lookup(LookupTire { table: mu_slip_table(), ..LookupTire::default() })
            }
            VehicleTire::MagicFormula => TireModelKind::MagicFormula(Box::default()),
            VehicleTire::MagicFormulaCommonRoad => {
                TireModelKind::MagicFormula(Box::new(MagicFormula::commonroad()))
            }
            VehicleTire::Dugoff => TireModelKind::Dugoff(Dugoff::default()),
            VehicleTire::Calspan => TireModelKind::Calspan(Calspan::default()),
            VehicleTire::Linear => TireModelKind::Linear(Linear::default()),
            VehicleTire::LookupTable => TireModelKind::Lookup(LookupTire::default()),
        }
    }
}

/// Tire choice, rolling resistance, road friction and the low-speed threshold of a vehicle model.
#[derive(Debug, Clone)]
pub struct TireSetup {
    pub choice: VehicleTire,
    /// Rolling-resistance coefficients (its threshold speed follows `low_speed`).
    pub rolling_resistance: RollingResistance,
    /// Road friction coefficient μ of the surface [1] (parameter).
    pub friction: f64,
    /// v_low [m/s]: speed below which the slips are regularised.
    pub low_speed: f64,
    /// The tire built from the above in `update`.
    pub tire: Tire,
    /// The tire's largest longitudinal slip stiffness per unit load, max |dFx/dκ| / Fz [1], sampled
    /// in `update` (see [`Self::sampled_slip_stiffness_per_load`]): a bound for the stiffness of the
    /// wheel spin, which the slip makes stiff at low speed.
    pub slip_stiffness_per_load: f64,
}

impl Default for TireSetup {
    fn default() -> Self {
        TireSetup {
            choice: VehicleTire::MuSlipCurve,
            rolling_resistance: RollingResistance::constant(0.0),
            friction: 1.0,
            low_speed: 0.5,
            tire: Tire::default(),
            slip_stiffness_per_load: 0.0,
        }
    }
}

impl TireSetup {
    /// Builds the tire from the parameters.
    pub fn update(&mut self) {
        self.tire = Tire {
            model: self.choice.model(),
            rolling_resistance: RollingResistance {
                threshold_speed: self.low_speed,
                ..self.rolling_resistance.clone()
            },
        };
        self.slip_stiffness_per_load = self.sampled_slip_stiffness_per_load();
    }

    /// max |ΔFx/Δκ| / Fz over the slips |κ| ≤ 0.05 (where the tires in the library are steepest) in
    /// steps of 0.005 and the loads 1, 2, 4, 6 and 8 kN, at the road friction, without slip angle.
    fn sampled_slip_stiffness_per_load(&self) -> f64 {
        const SLIP_STEP: f64 = 0.005;
        let force = |load: f64, slip: f64| self.longitudinal_forces(load, slip, 10.0, 1.0).0;
        let mut largest: f64 = 0.0;
        for load in [1e3, 2e3, 4e3, 6e3, 8e3] {
            for k in -10..10 {
                let slip = f64::from(k) * SLIP_STEP;
                let slope = (force(load, slip + SLIP_STEP) - force(load, slip)) / SLIP_STEP;
                largest = largest.max(slope.abs() / load);
            }
        }
        largest
    }

    /// ISO longitudinal slip κ [1], regularised below the low-speed threshold.
    pub fn longitudinal_slip(&self, rolling_speed: f64, forward_speed: f64) -> f64 {
        crate::tire::iso_longitudinal_slip(rolling_speed, forward_speed, self.low_speed)
    }

    /// ISO slip angle α [rad], regularised below the low-speed threshold.
    pub fn slip_angle(&self, forward_speed: f64, lateral_speed: f64) -> f64 {
        crate::tire::iso_slip_angle(forward_speed, lateral_speed, self.low_speed)
    }

    /// Fx and the rolling resistance [N] without slip angle, for load `load` [N], slip κ, wheel-centre
    /// forward speed `speed` [m/s] and friction scale `friction_scale` [1] (the road friction is
    /// friction_coefficient times the scale).
    pub fn longitudinal_forces(&self, load: f64, slip: f64, speed: f64, friction_scale: f64) -> (f64, f64) {
        self.tire.longitudinal_forces(&self.input(load, slip, 0.0, speed, friction_scale))
    }

    /// The tire input for these quantities and slip angle α [rad].
    pub fn input(&self, load: f64, slip: f64, slip_angle: f64, speed: f64, friction_scale: f64) -> TireInput {
        TireInput {
            vertical_load: load.max(0.0),
            longitudinal_slip: slip,
            slip_angle,
            camber: 0.0,
            friction: self.friction * friction_scale,
            speed,
        }
    }

    /// Event indicators of the kinks of the forces at `input` (from [`Self::input`]) in time: the
    /// tire's own (a table's nodes, [`TireModel::kink_indicator`]) and the slips' regularisation,
    /// whose max(|v|, v_low) switches where the wheel's forward speed passes v_low.
    pub fn kink_indicators(&self, input: &TireInput) -> [f64; 2] {
        [self.tire.model.kink_indicator(input), input.speed.abs() - self.low_speed]
    }

    /// Largest force [N] the tire transmits at rest under `load` [N]: μ Fz.
    pub fn static_friction_force(&self, load: f64, friction_scale: f64) -> f64 {
        self.friction * friction_scale * load.max(0.0)
    }

    /// The tire parameters; `defaults` gives the model's default choice, coefficients and threshold.
    pub fn variables<M: 'static>(outer: impl Lens<M, TireSetup>, defaults: &TireSetup) -> Vec<Variable<M>> {
        let variables: Vec<Variable<TireSetup>> = vec![
            Variable::parameter("tire_model", defaults.choice, |s: &mut TireSetup| &mut s.choice)
                .describe("Tire model from the tire library, each with its published parameter set"),
            Variable::parameter("friction_coefficient", defaults.friction, |s: &mut TireSetup| &mut s.friction)
                .unit("1")
                .non_negative()
                .tunable()
                .describe("Road friction coefficient f of the surface relative to the tire data's reference road (1: as measured), times the friction_scale input. Look-up-table tires (mu_slip_curve, lookup_table) apply it by Pacejka's similarity method, one rule for every f: F(kappa) = f F_table(kappa/f), so the peak force scales with f while the slip stiffness stays. The table is held beyond its last slip node (|kappa| = 1), hence f < 1 gives f mu(1) Fz from |kappa| = f on, and f > 1 stretches the curve so a locked wheel reads f mu(1/f) Fz. The other tire models use it as their road friction mu"),
            Variable::parameter("low_speed_threshold", defaults.low_speed, |s: &mut TireSetup| &mut s.low_speed)
                .unit("m/s")
                .display("km/h")
                .positive()
                .describe("Slip regularisation: below this speed the slips divide by it instead of the wheel speed, and rolling resistance fades as tanh(4 v / threshold)"),
        ];
        let mut variables: Vec<Variable<M>> = variables.into_iter().map(|v| v.lift(outer.clone())).collect();
        variables.extend(RollingResistance::coefficient_variables(
            move |m: &mut M| &mut outer(m).rolling_resistance,
            &defaults.rolling_resistance,
        ));
        variables
    }
}

/// Aerodynamic drag F = ½ ρ c_d A v_rel |v_rel| with v_rel = v + head wind.
#[derive(Debug, Clone, Default)]
pub struct Aerodynamics {
    pub drag_coefficient: f64,
    /// Frontal area A [m²].
    pub frontal_area: f64,
    /// Air density ρ [kg/m³].
    pub air_density: f64,
}

impl Aerodynamics {
    /// Drag force [N] against the direction of travel at speed `speed` [m/s] into a head wind
    /// `head_wind` [m/s] (positive against the vehicle).
    pub fn drag(&self, speed: f64, head_wind: f64) -> f64 {
        let relative = speed + head_wind;
        0.5 * self.air_density * self.drag_coefficient * self.frontal_area * relative * relative.abs()
    }

    /// The three drag parameters with the model's defaults (c_d, A).
    pub fn variables<M: 'static>(
        outer: impl Lens<M, Aerodynamics>,
        defaults: (f64, f64),
    ) -> Vec<Variable<M>> {
        let variables: Vec<Variable<Aerodynamics>> = vec![
            Variable::parameter("drag_coefficient", defaults.0, |a: &mut Aerodynamics| {
                &mut a.drag_coefficient
            })
            .unit("1")
            .non_negative()
            .describe("Aerodynamic drag coefficient c_d"),
            Variable::parameter("frontal_area", defaults.1, |a: &mut Aerodynamics| &mut a.frontal_area)
                .unit("m2")
                .non_negative()
                .describe("Frontal area A the drag coefficient refers to"),
            Variable::parameter("air_density", 1.225, |a: &mut Aerodynamics| &mut a.air_density)
                .unit("kg/m3")
                .non_negative()
                .describe("Air density rho (ISA sea level, 15 degC: 1.225 kg/m3)"),
        ];
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fx computed alone is Fx of the full contact forces, bit for bit, for every vehicle tire, over
    /// slips from locked to spinning, loads inside and outside the tables' nodes, and three frictions.
    #[test]
    fn longitudinal_force_alone_is_that_of_the_contact_forces() {
        for &choice in VehicleTire::ALL {
            let model = choice.model();
            for k in -25..=25 {
                for (load, friction) in [(500.0, 1.0), (3000.0, 0.5), (9000.0, 1.2), (3000.0, 0.0)] {
                    let input = TireInput {
                        vertical_load: load,
                        longitudinal_slip: f64::from(k) * 0.04,
                        friction,
                        speed: 20.0,
                        ..TireInput::default()
                    };
                    let full = model.contact_forces(&input).longitudinal;
                    assert_eq!(
                        model.longitudinal_force(&input).to_bits(),
                        full.to_bits(),
                        "{choice:?} {input:?}"
                    );
                }
            }
        }
    }

    /// The mu-slip tire gives exactly −μ(s) Fz at and between the table's nodes, at any load.
    #[test]
    fn mu_slip_curve_is_the_example_table() {
        let model = VehicleTire::MuSlipCurve.model();
        let fx = |kappa: f64, fz: f64| {
            model
                .contact_forces(&TireInput {
                    vertical_load: fz,
                    longitudinal_slip: kappa,
                    ..TireInput::default()
                })
                .longitudinal
        };
        assert!((fx(-0.2, 1789.0) + 1789.0).abs() < 1e-9);
        assert!((fx(-1.0, 500.0) + 350.0).abs() < 1e-9);
        assert!((fx(-0.125, 2000.0) + 0.885 * 2000.0).abs() < 1e-9);
        assert!((fx(0.1, 20_000.0) - 0.8 * 20_000.0).abs() < 1e-9);
        assert_eq!(fx(-3.0, 1000.0), fx(-1.0, 1000.0));
    }

    /// The kink indicator of the mu-slip tire changes sign exactly at the nodes of the example's
    /// table (reference sheet §6.5) where the slope changes, mirrored for driving: braking slip 0.1
    /// (slope 8 to 3.4), 0.15 (to 0.6), 0.2 (to −0.4), 0.5 (to −0.5), 0.6 (to −0.4), 0.85 (to −0.2)
    /// and 1 (to 0, held beyond), and nowhere else (not at 0, where the mirrored curve keeps slope
    /// 8). On a road of friction 0.5 the kinks move to half the slip, as the forces do.
    #[test]
    fn kink_indicator_changes_sign_at_the_table_kinks_only() {
        let braking = [0.1, 0.15, 0.2, 0.5, 0.6, 0.85, 1.0];
        let expected: Vec<f64> = braking.iter().rev().map(|s| -s).chain(braking).collect();
        let mut setup = TireSetup { choice: VehicleTire::MuSlipCurve, ..TireSetup::default() };
        setup.update();
        for friction in [1.0, 0.5] {
            let z = |kappa: f64| setup.kink_indicators(&setup.input(3000.0, kappa, 0.0, 20.0, friction))[0];
            let step = 1e-4;
            let grid: Vec<f64> = (0..24_000).map(|k| -1.2 + step * (k as f64 + 0.5)).collect();
            let changes: Vec<f64> =
                grid.windows(2).filter(|w| z(w[0]) * z(w[1]) < 0.0).map(|w| w[0]).collect();
            assert_eq!(changes.len(), expected.len(), "friction {friction}: {changes:?}");
            for (found, node) in changes.iter().zip(&expected) {
                assert!((found + 0.5 * step - friction * node).abs() < step, "{found} vs {node}");
            }
        }
        assert_eq!(setup.kink_indicators(&setup.input(3000.0, 0.0, 0.0, 0.4, 1.0))[1], 0.4 - setup.low_speed);
    }

    /// friction_coefficient f acts by the similarity method, F(kappa) = f F_table(kappa/f), with the
    /// table held beyond |kappa| = 1 (values from the example's table, ABS_EXAMPLE_MU_SLIP): f = 0.5
    /// peaks at kappa = -0.1 with 0.5 Fz and reads 0.5 mu(1) = 0.35 from |kappa| = 0.5 on; f = 2
    /// peaks at kappa = -0.4 with 2 Fz, and a locked wheel reads 2 mu(0.5) = 1.76.
    #[test]
    fn friction_coefficient_scales_the_curve_by_similarity() {
        let model = VehicleTire::MuSlipCurve.model();
        let fx = |kappa: f64, friction: f64| {
            let input = TireInput {
                vertical_load: 1000.0,
                longitudinal_slip: kappa,
                friction,
                ..TireInput::default()
            };
            -model.contact_forces(&input).longitudinal / 1000.0
        };
        for (kappa, friction, mu) in
            [(-0.1, 0.5, 0.5), (-0.5, 0.5, 0.35), (-0.8, 0.5, 0.35), (-0.4, 2.0, 2.0), (-1.0, 2.0, 1.76)]
        {
            assert!(
                (fx(kappa, friction) - mu).abs() < 1e-12,
                "kappa {kappa}, f {friction}: {}",
                fx(kappa, friction)
            );
        }
    }
}
