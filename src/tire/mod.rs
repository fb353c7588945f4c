//! Tire force models (book chapter 5), shared by the tire FMUs and the vehicle models.
//!
//! Every model answers the same question: given the [`TireInput`] of one wheel (vertical load, slips,
//! camber, road friction, speed), which forces does the road exert on the tire? A vehicle model holds a
//! [`Tire`] (a [`TireModelKind`] plus [`RollingResistance`]) and calls [`Tire::forces`]:
//!
//! ```
//! use vdfmu::tire::{MagicFormula, Tire, TireInput, TireModelKind};
//! let tire = Tire::new(TireModelKind::MagicFormula(Box::new(MagicFormula::table_a3_1())));
//! let input = TireInput { vertical_load: 4000.0, slip_angle: 0.05, ..TireInput::default() };
//! let forces = tire.forces(&input);
//! assert!(forces.lateral < 0.0); // ISO: a positive slip angle gives a negative side force
//! ```
//!
//! # Conventions (ISO 8855, as Pacejka and CommonRoad; reference sheet §1)
//!
//! - **Axes:** x forward along the wheel heading, y to the left, z up. Forces act from the road on the tire
//!   at the contact centre, expressed in these wheel axes.
//! - **Slip angle** α = atan(v_cy / |v_cx|) [rad], with (v_cx, v_cy) the velocity of the wheel centre in
//!   wheel axes ([`iso_slip_angle`]). α > 0 when the wheel moves to the left of where it points, and gives
//!   a side force Fy < 0. Rajamani and Gillespie use the opposite sign: α_iso = −α_Rajamani, so their
//!   `Fy = C_alpha alpha` becomes `Fy = −C_alpha alpha` here.
//! - **Longitudinal slip** κ = (ω r_e − v_cx) / |v_cx| [1] ([`iso_longitudinal_slip`]): 0 rolling freely,
//!   positive driving, −1 locked. Braking-positive slips (CommonRoad's s, the MathWorks ABS example's
//!   1 − ω_w/ω_v) are −κ. Rajamani's traction slip (rω − V)/(rω) equals κ/(1 + κ).
//! - **Camber** γ [rad]: the ISO inclination angle, a rotation of the wheel plane about x. γ > 0 tilts the
//!   top of the wheel to the right (towards −y); the camber thrust then pushes towards −y.
//! - **Outputs:** Fx > 0 forward (driving), Fy > 0 to the left, Mz > 0 turning the wheel to the left
//!   (counter-clockwise seen from above). A side force acting a pneumatic trail t behind the contact
//!   centre gives Mz = −t·Fy ([`trail_moment`]), an aligning moment for either sign of α.
//! - **Rolling resistance** is a separate force along x ([`RollingResistance`]), opposing the speed; it is
//!   not part of Fx, which is the slip force only. A wheel model adds it to Fx (or applies it as the moment
//!   `r_e * rolling_resistance` on the wheel).
//!
//! All quantities are SI. The Calspan data set is published in US units and converted once, at
//! [`Calspan::szostak_1988`].

mod calspan;
mod dugoff;
mod linear;
mod lookup;
mod magic_formula;
mod rolling_resistance;
#[cfg(test)]
mod test_support;

pub use calspan::Calspan;
pub use dugoff::Dugoff;
pub use linear::Linear;
pub use lookup::{LookupTable, LookupTire, SlipCurves, DEFAULT_TABLE_CSV, DEFAULT_TABLE_NAME};
pub use magic_formula::{
    CorneringStiffnessForm, MagicFormula, MagicFormulaCoefficients, MagicFormulaLoaded, MagicFormulaSlip,
};
pub use rolling_resistance::{smooth_sign, RollingResistance};

/// The state of one wheel that the tire forces depend on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TireInput {
    /// Vertical load Fz [N], ≥ 0 (a wheel off the ground has 0 and produces no force).
    pub vertical_load: f64,
    /// Longitudinal slip κ [1]: (ω r_e − v_cx)/|v_cx|, > 0 driving, −1 locked.
    pub longitudinal_slip: f64,
    /// ISO slip angle α [rad]: atan(v_cy/|v_cx|); α > 0 gives Fy < 0.
    pub slip_angle: f64,
    /// Inclination (camber) angle γ [rad]; γ > 0 tilts the wheel top towards −y.
    pub camber: f64,
    /// Road friction coefficient μ [1], ≥ 0 (1 ≈ dry asphalt).
    pub friction: f64,
    /// Forward speed of the wheel centre v_cx [m/s] (negative when reversing).
    pub speed: f64,
}

impl Default for TireInput {
    /// A free-rolling wheel under 4000 N on a dry road at 20 m/s.
    fn default() -> Self {
        TireInput {
            vertical_load: 4000.0,
            longitudinal_slip: 0.0,
            slip_angle: 0.0,
            camber: 0.0,
            friction: 1.0,
            speed: 20.0,
        }
    }
}

/// The slip-dependent forces in the contact patch, in wheel axes (ISO signs).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactForces {
    /// Fx [N], > 0 forward.
    pub longitudinal: f64,
    /// Fy [N], > 0 to the left.
    pub lateral: f64,
    /// Mz [N m], > 0 turning the wheel to the left.
    pub aligning_moment: f64,
}

/// Everything the road exerts on the tire: the contact forces plus rolling resistance.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TireForces {
    /// Fx [N] from longitudinal slip, > 0 forward (rolling resistance not included).
    pub longitudinal: f64,
    /// Fy [N], > 0 to the left.
    pub lateral: f64,
    /// Mz [N m], > 0 turning the wheel to the left.
    pub aligning_moment: f64,
    /// Rolling-resistance force along x [N], opposing the speed (< 0 when rolling forward).
    pub rolling_resistance: f64,
}

/// The inputs a force can depend on (to declare output dependencies exactly).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TireQuantity {
    VerticalLoad,
    LongitudinalSlip,
    SlipAngle,
    Camber,
    Friction,
    Speed,
}

/// Which inputs each contact force of a model uses (structurally, whatever the parameter values).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ForceDependencies {
    pub longitudinal: &'static [TireQuantity],
    pub lateral: &'static [TireQuantity],
    pub aligning_moment: &'static [TireQuantity],
}

impl ForceDependencies {
    /// All three forces depend on the same inputs.
    pub const fn all(inputs: &'static [TireQuantity]) -> Self {
        ForceDependencies { longitudinal: inputs, lateral: inputs, aligning_moment: inputs }
    }
}

/// A tire model: contact forces from the wheel state.
pub trait TireModel {
    /// Fx, Fy, Mz for `input` (ISO signs, SI units).
    fn contact_forces(&self, input: &TireInput) -> ContactForces;

    /// Fx alone [N], for a model without side forces (a quarter vehicle); a tire model whose Fx
    /// needs none of the other forces' work computes only it.
    fn longitudinal_force(&self, input: &TireInput) -> f64 {
        self.contact_forces(input).longitudinal
    }

    /// Which inputs each force uses.
    fn dependencies(&self) -> ForceDependencies;

    /// An event indicator that changes sign exactly where the forces have a kink in the slips (a
    /// table's nodes; kinks in the load are not marked), so that a vehicle model's integrator stops
    /// there; 1 (no event) for the smooth models.
    fn kink_indicator(&self, _input: &TireInput) -> f64 {
        1.0
    }
}

/// −1, 0 or 1 (unlike `f64::signum`, 0 for ±0).
pub(crate) fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Aligning moment [N m] of a side force `lateral` [N] acting `trail` [m] behind the contact centre.
pub fn trail_moment(trail: f64, lateral: f64) -> f64 {
    -trail * lateral
}

/// ISO slip angle [rad] from the wheel-centre velocity in wheel axes [m/s]. Below `min_speed` [m/s] the
/// forward speed is replaced by `min_speed` (> 0), so a wheel at rest has a finite slip angle.
pub fn iso_slip_angle(longitudinal_velocity: f64, lateral_velocity: f64, min_speed: f64) -> f64 {
    lateral_velocity.atan2(longitudinal_velocity.abs().max(min_speed))
}

/// ISO longitudinal slip [1] from the rolling speed ω r_e [m/s] and the forward speed of the wheel centre
/// [m/s]; below `min_speed` [m/s] (> 0) the speed in the denominator is replaced by `min_speed`.
pub fn iso_longitudinal_slip(rolling_speed: f64, longitudinal_velocity: f64, min_speed: f64) -> f64 {
    (rolling_speed - longitudinal_velocity) / longitudinal_velocity.abs().max(min_speed)
}

/// The tire models a vehicle model can choose from.
#[derive(Debug, Clone)]
pub enum TireModelKind {
    Linear(Linear),
    Dugoff(Dugoff),
    MagicFormula(Box<MagicFormula>),
    Calspan(Calspan),
    Lookup(LookupTire),
}

impl Default for TireModelKind {
    fn default() -> Self {
        TireModelKind::MagicFormula(Box::default())
    }
}

/// `$call` with `$model` bound to the model inside the [`TireModelKind`] `$kind`.
macro_rules! on_model {
    ($kind:expr, $model:ident => $call:expr) => {
        match $kind {
            TireModelKind::Linear($model) => $call,
            TireModelKind::Dugoff($model) => $call,
            TireModelKind::MagicFormula($model) => $call,
            TireModelKind::Calspan($model) => $call,
            TireModelKind::Lookup($model) => $call,
        }
    };
}

impl TireModel for TireModelKind {
    fn contact_forces(&self, input: &TireInput) -> ContactForces {
        on_model!(self, m => m.contact_forces(input))
    }

    fn longitudinal_force(&self, input: &TireInput) -> f64 {
        on_model!(self, m => m.longitudinal_force(input))
    }

    fn dependencies(&self) -> ForceDependencies {
        on_model!(self, m => m.dependencies())
    }

    fn kink_indicator(&self, input: &TireInput) -> f64 {
        on_model!(self, m => m.kink_indicator(input))
    }
}

/// A wheel's slips prepared once for force evaluations at several loads (a vehicle model solving for
/// its load transfer): the Magic Formula's load-independent parts; the other models evaluate afresh.
#[derive(Debug, Clone, Copy)]
pub enum PreparedSlip {
    MagicFormula(MagicFormulaSlip),
    Other,
}

/// Fx and Fy at one load, with what the model needs to complete Mz at that load.
#[derive(Debug, Clone, Copy)]
pub enum LoadedForces {
    MagicFormula(MagicFormulaLoaded),
    Contact(ContactForces),
}

impl LoadedForces {
    /// (Fx, Fy) [N].
    pub fn planar(&self) -> (f64, f64) {
        match self {
            LoadedForces::MagicFormula(l) => (l.longitudinal, l.lateral),
            LoadedForces::Contact(c) => (c.longitudinal, c.lateral),
        }
    }
}

impl TireModelKind {
    /// The load-independent part of an evaluation at `input` (its vertical load is not used).
    pub fn prepare(&self, input: &TireInput) -> PreparedSlip {
        match self {
            TireModelKind::MagicFormula(m) => {
                PreparedSlip::MagicFormula(m.slip(input.longitudinal_slip, input.slip_angle, input.camber))
            }
            _ => PreparedSlip::Other,
        }
    }

    /// Fx, Fy at `input` (its slips those `prepared` was made from); Mz follows from [`Self::complete`].
    pub fn at_load(&self, prepared: &PreparedSlip, input: &TireInput) -> LoadedForces {
        match (self, prepared) {
            (TireModelKind::MagicFormula(m), PreparedSlip::MagicFormula(slip)) => {
                let friction_scale = input.friction / m.reference_friction;
                if input.vertical_load <= 0.0 || friction_scale <= 0.0 {
                    LoadedForces::Contact(ContactForces::default())
                } else {
                    LoadedForces::MagicFormula(m.at_load(slip, input.vertical_load, friction_scale))
                }
            }
            _ => LoadedForces::Contact(self.contact_forces(input)),
        }
    }

    /// dFx/dFz, dFy/dFz [1] at `input`, whose [`Self::at_load`] is `loaded`, for a vehicle model's
    /// Newton iteration on its loads: the Magic Formula's own derivative; for the other models a
    /// forward difference over 1e-6 of the load, one more evaluation of these cheap models (exact
    /// inside a look-up table's load interval, within ~1e-6 of the smooth load dependence of the
    /// others). 0 at no load.
    pub fn load_slopes(
        &self,
        prepared: &PreparedSlip,
        input: &TireInput,
        loaded: &LoadedForces,
    ) -> (f64, f64) {
        match loaded {
            LoadedForces::MagicFormula(l) => (l.longitudinal_load_slope, l.lateral_load_slope),
            LoadedForces::Contact(_) if input.vertical_load <= 0.0 => (0.0, 0.0),
            LoadedForces::Contact(c) => {
                let load = input.vertical_load * (1.0 + 1e-6);
                let (fx, fy) = self.at_load(prepared, &TireInput { vertical_load: load, ..*input }).planar();
                let step = load - input.vertical_load;
                ((fx - c.longitudinal) / step, (fy - c.lateral) / step)
            }
        }
    }

    /// All contact forces of an evaluation at one load: the same as [`TireModel::contact_forces`].
    pub fn complete(&self, prepared: &PreparedSlip, loaded: &LoadedForces) -> ContactForces {
        match (loaded, self, prepared) {
            (LoadedForces::Contact(c), _, _) => *c,
            (
                LoadedForces::MagicFormula(l),
                TireModelKind::MagicFormula(m),
                PreparedSlip::MagicFormula(slip),
            ) => ContactForces {
                longitudinal: l.longitudinal,
                lateral: l.lateral,
                aligning_moment: m.aligning_moment(slip, l),
            },
            // Not reached: only a Magic Formula model with its own prepared slip makes this evaluation.
            (LoadedForces::MagicFormula(l), _, _) => {
                ContactForces { longitudinal: l.longitudinal, lateral: l.lateral, aligning_moment: 0.0 }
            }
        }
    }
}

/// One tire: a force model plus rolling resistance.
#[derive(Debug, Clone, Default)]
pub struct Tire<M = TireModelKind> {
    pub model: M,
    pub rolling_resistance: RollingResistance,
}

impl<M: TireModel> Tire<M> {
    /// The model with the default (speed-dependent) rolling resistance.
    pub fn new(model: M) -> Self {
        Tire { model, rolling_resistance: RollingResistance::default() }
    }

    /// All forces on the tire for `input`.
    /// Fx and the rolling resistance [N] alone, for a model without side forces.
    pub fn longitudinal_forces(&self, input: &TireInput) -> (f64, f64) {
        let rolling_resistance = self.rolling_resistance.force(input.vertical_load, input.speed);
        (self.model.longitudinal_force(input), rolling_resistance)
    }

    pub fn forces(&self, input: &TireInput) -> TireForces {
        let contact = self.model.contact_forces(input);
        TireForces {
            longitudinal: contact.longitudinal,
            lateral: contact.lateral,
            aligning_moment: contact.aligning_moment,
            rolling_resistance: self.rolling_resistance.force(input.vertical_load, input.speed),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Slip definitions of §1: free rolling 0, locked −1, driving > 0; α > 0 when moving left.
    #[test]
    fn slip_helpers_follow_iso() {
        assert_eq!(iso_longitudinal_slip(20.0, 20.0, 0.1), 0.0);
        assert_eq!(iso_longitudinal_slip(0.0, 20.0, 0.1), -1.0);
        assert!(iso_longitudinal_slip(22.0, 20.0, 0.1) > 0.0);
        assert!((iso_slip_angle(20.0, 20.0, 0.1) - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
        assert!(iso_slip_angle(0.0, 1.0, 0.1).is_finite());
        assert!(iso_slip_angle(-20.0, 1.0, 0.1) > 0.0);
    }

    /// Every model's load slopes agree with central differences of its forces over ±1 N (the Magic
    /// Formula's are exact, the others' forward differences), at combined slip on a 4.5 kN load
    /// (inside an interval of the look-up table's loads), to 1e-4: a Newton step on the load transfer
    /// leaves about that share of the load-transfer gain (~0.2) times its start's distance.
    #[test]
    fn load_slopes_are_the_forces_derivatives_in_the_load() {
        let models = [
            ("linear", TireModelKind::Linear(Linear::default())),
            ("Dugoff", TireModelKind::Dugoff(Dugoff::default())),
            ("Magic Formula", TireModelKind::MagicFormula(Box::default())),
            ("Calspan", TireModelKind::Calspan(Calspan::default())),
            ("look-up table", TireModelKind::Lookup(LookupTire::default())),
        ];
        for (name, model) in models {
            let input = TireInput {
                vertical_load: 4500.0,
                longitudinal_slip: -0.05,
                slip_angle: 0.03,
                ..TireInput::default()
            };
            let prepared = model.prepare(&input);
            let at =
                |load: f64| model.at_load(&prepared, &TireInput { vertical_load: load, ..input }).planar();
            let slopes = model.load_slopes(&prepared, &input, &model.at_load(&prepared, &input));
            let (above, below) = (at(input.vertical_load + 1.0), at(input.vertical_load - 1.0));
            let central = ((above.0 - below.0) / 2.0, (above.1 - below.1) / 2.0);
            for (slope, central) in [(slopes.0, central.0), (slopes.1, central.1)] {
                assert!(
                    (slope - central).abs() <= 1e-4 * central.abs() + 1e-9,
                    "{name}: {slope} vs {central}"
                );
            }
        }
    }

    /// The enum forwards to the model it holds, and Tire adds the rolling resistance.
    #[test]
    fn tire_combines_model_and_rolling_resistance() {
        let linear = Linear::default();
        let tire = Tire::new(TireModelKind::Linear(linear.clone()));
        let input = TireInput { slip_angle: 0.01, ..TireInput::default() };
        let forces = tire.forces(&input);
        assert_eq!(forces.lateral, linear.contact_forces(&input).lateral);
        assert_eq!(forces.rolling_resistance, RollingResistance::default().force(4000.0, 20.0));
        assert!(forces.rolling_resistance < 0.0);
    }
}
