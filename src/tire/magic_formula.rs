//! Magic Formula (Pacejka, *Tire and Vehicle Dynamics*, §4.3.2; reference sheet §8.3–§8.5): pure and
//! combined slip with load dependence, camber, and the aligning moment.
//!
//! Pure and combined Fx, Fy at γ = 0 are exactly the equations of the reference sheet §8.5 (MF 5.2 /
//! Pacejka 2002 form, slip angle α itself as argument, not tan α). Camber enters as in the book edition
//! that Table A3.1 belongs to (its pKy6/pKy7): γ* = sin γ,
//!
//! ```text
//! μy = (pDy1 + pDy2 dfz)(1 − pDy3 γ*²) λμ,         Ey = (pEy1 + pEy2 dfz)(1 + pEy5 γ*² − (pEy3 + pEy4 γ*) sgn αy)
//! Kyα = pKy1 Fz0 sin(pKy4 atan(Fz / ((pKy2 + pKy5 γ*²) Fz0))) (1 − pKy3 |γ*|)
//! Kyγ0 = Fz (pKy6 + pKy7 dfz),  SVyγ = Fz (pVy3 + pVy4 dfz) γ* λμ,  SVy = Fz (pVy1 + pVy2 dfz) λμ + SVyγ
//! SHy = pHy1 + pHy2 dfz + (Kyγ0 γ* − SVyγ)/Kyα,     SVyκ with (rVy1 + rVy2 dfz + rVy3 γ*)
//! ```
//!
//! so that dFy/dγ at α = 0 is Kyγ0. Fx has no camber terms (Table A3.1 has none). Aligning moment (book
//! eqs. 4.E31–4.E49, 4.E71–4.E78, turn slip and pressure terms left out, α in place of tan α):
//!
//! ```text
//! αt = α + SHt,  SHt = qHz1 + qHz2 dfz + (qHz3 + qHz4 dfz) γ*
//! Bt = (qBz1 + qBz2 dfz + qBz3 dfz²)(1 + qBz5 |γ*| + qBz6 γ*²)/λμ,   Ct = qCz1
//! Dt = Fz (R0/Fz0)(qDz1 + qDz2 dfz)(1 + qDz3 |γ*| + qDz4 γ*²)
//! Et = (qEz1 + qEz2 dfz + qEz3 dfz²)(1 + (qEz4 + qEz5 γ*)(2/π) atan(Bt Ct αt))
//! Br = qBz9/λμ + qBz10 By Cy,   Dr = Fz R0 [qDz6 + qDz7 dfz + (qDz8 + qDz9 dfz + (qDz10 + qDz11 dfz)|γ*|) γ*] λμ cos α
//! αr = α + SHy + SVy/Kyα;   αt,eq, αr,eq = sqrt(α{t,r}² + (Kxκ/Kyα)² κ²) sgn α{t,r}
//! t = Dt cos(Ct atan(Bt αt,eq − Et (Bt αt,eq − atan(Bt αt,eq)))) cos α,   Mzr = Dr cos(atan(Br αr,eq))
//! s = R0 (ssz1 + ssz2 Fy/Fz0 + (ssz3 + ssz4 dfz) γ*)
//! Mz = −t Fy' + Mzr + s Fx,   Fy' = Gyκ Fy0(γ = 0)
//! ```
//!
//! Road friction: λμ = μ / μ_ref scales the peaks (D), the vertical shifts, and Bt, Br, Dr, as Pacejka's
//! friction scaling factors λμx = λμy do; the slip stiffnesses stay. All other scaling factors are 1.
//! A wheel without load (Fz = 0) or on a road without friction (μ = 0) has no force. The model assumes
//! forward rolling (sgn V_cx = 1).

use super::{sign, ContactForces, ForceDependencies, TireInput, TireModel, TireQuantity};
use crate::fmi_enum;
use std::f64::consts::PI;

fmi_enum! {
    /// How the cornering stiffness depends on the load.
    #[derive(Default)]
    pub enum CorneringStiffnessForm: "CorneringStiffnessForm" {
        #[default]
        SineArctan = "sine_arctan", "Kya = pKy1 Fz0 sin(pKy4 atan(Fz/((pKy2 + pKy5 gamma^2) Fz0))) (1 - pKy3 |gamma|): Pacejka",
        ProportionalToLoad = "proportional_to_load", "Kya = pKy1 Fz (1 - pKy3 |gamma|): the CommonRoad simplification",
    }
}

/// Declares the coefficient struct once: field, FMI name, Table A3.1 value, meaning.
macro_rules! coefficients {
    ($( $field:ident = $name:literal, $a31:expr, $doc:literal; )+) => {
        /// The dimensionless Magic Formula coefficients (Pacejka's names; radians for angles).
        #[derive(Debug, Clone, PartialEq)]
        pub struct MagicFormulaCoefficients {
            $( #[doc = $doc] pub $field: f64, )+
        }

        impl MagicFormulaCoefficients {
            /// Every coefficient 0 (no force): the start for sets that give only some coefficients.
            pub const ZERO: Self = Self { $( $field: 0.0, )+ };

            /// Pacejka, *Tire and Vehicle Dynamics*, Appendix 3, Table A3.1 (205/60R15 91V, 2.2 bar, ISO
            /// signs), as listed on the reference sheet §8.5. Coefficients the list does not give are 0,
            /// among them the combined-slip curvatures rEx1, rEx2, rEy1, rEy2 (reference sheet §12).
            pub const TABLE_A3_1: Self = Self { $( $field: $a31, )+ };

            /// (FMI name, meaning, field) of every coefficient, in declaration order.
            #[allow(clippy::type_complexity)]
            pub fn fields() -> Vec<(&'static str, &'static str, for<'a> fn(&'a mut Self) -> &'a mut f64)> {
                vec![ $( ($name, $doc, |c: &mut Self| &mut c.$field), )+ ]
            }
        }
    };
}

coefficients! {
    p_cx1 = "pCx1", 1.685, "Shape factor Cx of the longitudinal force";
    p_dx1 = "pDx1", 1.210, "Longitudinal friction mu_x at Fz0";
    p_dx2 = "pDx2", -0.037, "Variation of mu_x with load";
    p_ex1 = "pEx1", 0.344, "Longitudinal curvature Ex at Fz0";
    p_ex2 = "pEx2", 0.095, "Variation of Ex with load";
    p_ex3 = "pEx3", -0.020, "Variation of Ex with load squared";
    p_ex4 = "pEx4", 0.0, "Factor of Ex while driving (times sgn of the shifted slip)";
    p_kx1 = "pKx1", 21.51, "Longitudinal slip stiffness Kx/Fz at Fz0";
    p_kx2 = "pKx2", -0.163, "Variation of Kx/Fz with load";
    p_kx3 = "pKx3", 0.245, "Exponent of the variation of Kx/Fz with load";
    p_hx1 = "pHx1", -0.002, "Horizontal shift SHx at Fz0";
    p_hx2 = "pHx2", 0.002, "Variation of SHx with load";
    p_vx1 = "pVx1", 0.0, "Vertical shift SVx/Fz at Fz0";
    p_vx2 = "pVx2", 0.0, "Variation of SVx/Fz with load";
    p_cy1 = "pCy1", 1.193, "Shape factor Cy of the lateral force";
    p_dy1 = "pDy1", -0.990, "Lateral friction mu_y at Fz0 (negative in ISO-sign sets)";
    p_dy2 = "pDy2", 0.145, "Variation of mu_y with load";
    p_dy3 = "pDy3", -11.23, "Variation of mu_y with camber squared";
    p_ey1 = "pEy1", -1.003, "Lateral curvature Ey at Fz0";
    p_ey2 = "pEy2", -0.537, "Variation of Ey with load";
    p_ey3 = "pEy3", -0.083, "Zero-order camber dependency of Ey (times sgn of the shifted slip angle)";
    p_ey4 = "pEy4", -4.787, "Variation of Ey with camber (times sgn of the shifted slip angle)";
    p_ey5 = "pEy5", 0.0, "Variation of Ey with camber squared";
    p_ky1 = "pKy1", -14.95, "Maximum cornering stiffness Kya/Fz0 (negative in ISO-sign sets)";
    p_ky2 = "pKy2", 2.130, "Load at which Kya reaches its maximum, per Fz0";
    p_ky3 = "pKy3", -0.028, "Variation of Kya with |camber|";
    p_ky4 = "pKy4", 2.0, "Curvature of the Kya(Fz) characteristic";
    p_ky5 = "pKy5", 0.0, "Variation of the Kya peak load with camber squared";
    p_ky6 = "pKy6", -0.92, "Camber stiffness Kyg0/Fz at Fz0";
    p_ky7 = "pKy7", -0.24, "Variation of Kyg0/Fz with load";
    p_hy1 = "pHy1", 0.003, "Horizontal shift SHy at Fz0";
    p_hy2 = "pHy2", -0.001, "Variation of SHy with load";
    p_vy1 = "pVy1", 0.045, "Vertical shift SVy/Fz at Fz0";
    p_vy2 = "pVy2", -0.024, "Variation of SVy/Fz with load";
    p_vy3 = "pVy3", -0.532, "Variation of SVy/Fz with camber";
    p_vy4 = "pVy4", 0.039, "Variation of SVy/Fz with camber and load";
    r_bx1 = "rBx1", 12.35, "Slope factor of the combined-slip reduction of Fx";
    r_bx2 = "rBx2", -10.77, "Variation of that slope with longitudinal slip";
    r_cx1 = "rCx1", 1.092, "Shape factor of the combined-slip reduction of Fx";
    r_ex1 = "rEx1", 0.0, "Curvature of the combined-slip reduction of Fx (not in the Table A3.1 list)";
    r_ex2 = "rEx2", 0.0, "Variation of that curvature with load (not in the Table A3.1 list)";
    r_hx1 = "rHx1", 0.007, "Shift of the combined-slip reduction of Fx";
    r_by1 = "rBy1", 6.461, "Slope factor of the combined-slip reduction of Fy";
    r_by2 = "rBy2", 4.196, "Variation of that slope with slip angle";
    r_by3 = "rBy3", -0.015, "Slip-angle shift in that slope";
    r_cy1 = "rCy1", 1.081, "Shape factor of the combined-slip reduction of Fy";
    r_ey1 = "rEy1", 0.0, "Curvature of the combined-slip reduction of Fy (not in the Table A3.1 list)";
    r_ey2 = "rEy2", 0.0, "Variation of that curvature with load (not in the Table A3.1 list)";
    r_hy1 = "rHy1", 0.009, "Shift of the combined-slip reduction of Fy";
    r_hy2 = "rHy2", 0.0, "Variation of that shift with load";
    r_vy1 = "rVy1", 0.053, "Longitudinal-slip-induced side force SVyk/(mu_y Fz) at Fz0";
    r_vy2 = "rVy2", -0.073, "Variation of SVyk/(mu_y Fz) with load";
    r_vy3 = "rVy3", 0.517, "Variation of SVyk/(mu_y Fz) with camber";
    r_vy4 = "rVy4", 35.44, "Variation of SVyk/(mu_y Fz) with slip angle";
    r_vy5 = "rVy5", 1.9, "Variation of SVyk/(mu_y Fz) with longitudinal slip";
    r_vy6 = "rVy6", -10.71, "Variation of SVyk/(mu_y Fz) with atan(longitudinal slip)";
    q_bz1 = "qBz1", 8.964, "Trail slope factor Bt at Fz0";
    q_bz2 = "qBz2", -1.106, "Variation of Bt with load";
    q_bz3 = "qBz3", -0.842, "Variation of Bt with load squared";
    q_bz5 = "qBz5", -0.227, "Variation of Bt with |camber|";
    q_bz6 = "qBz6", 0.0, "Variation of Bt with camber squared";
    q_bz9 = "qBz9", 18.47, "Slope factor Br of the residual moment";
    q_bz10 = "qBz10", 0.0, "Slope factor Br of the residual moment per By Cy";
    q_cz1 = "qCz1", 1.180, "Shape factor Ct of the pneumatic trail";
    q_dz1 = "qDz1", 0.100, "Peak trail Dt/R0 at Fz0";
    q_dz2 = "qDz2", -0.001, "Variation of the peak trail with load";
    q_dz3 = "qDz3", 0.007, "Variation of the peak trail with |camber|";
    q_dz4 = "qDz4", 13.05, "Variation of the peak trail with camber squared";
    q_dz6 = "qDz6", -0.008, "Peak residual moment Dr/(Fz R0) at Fz0";
    q_dz7 = "qDz7", 0.0, "Variation of the peak residual moment with load";
    q_dz8 = "qDz8", -0.296, "Variation of the peak residual moment with camber";
    q_dz9 = "qDz9", -0.009, "Variation of the peak residual moment with camber and load";
    q_dz10 = "qDz10", 0.0, "Variation of the peak residual moment with camber and |camber|";
    q_dz11 = "qDz11", 0.0, "Variation of the peak residual moment with camber, |camber| and load";
    q_ez1 = "qEz1", -1.609, "Trail curvature Et at Fz0";
    q_ez2 = "qEz2", -0.359, "Variation of Et with load";
    q_ez3 = "qEz3", 0.0, "Variation of Et with load squared";
    q_ez4 = "qEz4", 0.174, "Variation of Et with the sign of the trail slip angle";
    q_ez5 = "qEz5", -0.896, "Variation of Et with camber and the sign of the trail slip angle";
    q_hz1 = "qHz1", 0.007, "Trail horizontal shift SHt at Fz0";
    q_hz2 = "qHz2", -0.002, "Variation of SHt with load";
    q_hz3 = "qHz3", 0.147, "Variation of SHt with camber";
    q_hz4 = "qHz4", 0.004, "Variation of SHt with camber and load";
    s_sz1 = "ssz1", 0.043, "Moment arm s/R0 of Fx in Mz at Fz0";
    s_sz2 = "ssz2", 0.001, "Variation of s/R0 with Fy/Fz0";
    s_sz3 = "ssz3", 0.731, "Variation of s/R0 with camber";
    s_sz4 = "ssz4", -0.238, "Variation of s/R0 with camber and load";
}

impl MagicFormulaCoefficients {
    /// The CommonRoad tire set (reference sheet §8.5 b; CommonRoad states it comes from the ADAMS
    /// handbook). Its MF 5.2 camber shift p_hy3 becomes the camber stiffness pKy6 = p_ky1 p_hy3 + p_vy3 of
    /// the form used here, which gives exactly SHy = p_hy1 + p_hy3 γ* with the proportional cornering
    /// stiffness of [`MagicFormula::commonroad`]. p_dx3 is 0 in the set. No aligning-moment coefficients:
    /// Mz = 0. CommonRoad's slip s is −κ: the sign change is done by the slip definition of this library.
    pub fn commonroad() -> Self {
        let (p_ky1, p_hy3, p_vy3) = (-21.92, 0.031415, -0.32931);
        MagicFormulaCoefficients {
            p_cx1: 1.6411,
            p_dx1: 1.1739,
            p_ex1: 0.46403,
            p_kx1: 22.303,
            p_hx1: 0.0012297,
            p_vx1: -8.8098e-6,
            p_cy1: 1.3507,
            p_dy1: 1.0489,
            p_dy3: -2.8821,
            p_ey1: -0.0074722,
            p_ky1,
            p_ky6: p_ky1 * p_hy3 + p_vy3,
            p_hy1: 0.0026747,
            p_vy1: 0.037318,
            p_vy3,
            r_bx1: 13.276,
            r_bx2: -13.778,
            r_cx1: 1.2568,
            r_ex1: 0.65225,
            r_hx1: 0.0050722,
            r_by1: 7.1433,
            r_by2: 9.1916,
            r_by3: -0.027856,
            r_cy1: 1.0719,
            r_ey1: -0.27572,
            r_hy1: 5.7448e-6,
            r_vy1: -0.027825,
            r_vy3: -0.27568,
            r_vy4: 12.12,
            r_vy5: 1.9,
            r_vy6: -10.704,
            ..Self::ZERO
        }
    }
}

/// A Magic Formula tire: coefficients plus the reference quantities they are normalised with.
#[derive(Debug, Clone, PartialEq)]
pub struct MagicFormula {
    pub coefficients: MagicFormulaCoefficients,
    /// Nominal load Fz0 [N] (> 0): dfz = (Fz − Fz0)/Fz0.
    pub nominal_load: f64,
    /// Unloaded radius R0 [m] (> 0): scales the trail and the residual moment.
    pub unloaded_radius: f64,
    /// Friction coefficient μ_ref [1] (> 0) of the road the coefficients were fitted on.
    pub reference_friction: f64,
    pub cornering_stiffness_form: CorneringStiffnessForm,
}

impl Default for MagicFormula {
    fn default() -> Self {
        Self::table_a3_1()
    }
}

/// The parts of a Magic Formula evaluation that depend on the slips and the camber only, not on the
/// load or the road: computed once per wheel state, so that a vehicle model solving for its load
/// transfer evaluates only the load-dependent parts again.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MagicFormulaSlip {
    kappa: f64,
    alpha: f64,
    /// γ* = sin γ.
    g: f64,
    cos_alpha: f64,
    /// Slope factors of Gxα and Gyκ: rBx1 cos(atan(rBx2 κ)), rBy1 cos(atan(rBy2 (α − rBy3))).
    longitudinal_weight_slope: f64,
    lateral_weight_slope: f64,
    /// Gxα and Gyκ when they do not depend on the load (rEx2 = rEy2 = rHy2 = 0, as in every shipped set).
    weights: Option<(f64, f64)>,
    /// The load-free factor cos(atan(rVy4 α)) sin(rVy5 atan(rVy6 κ)) of SVyκ.
    slip_induced_shape: f64,
}

/// A Magic Formula evaluation at one load: Fx and Fy, and what Mz needs besides the slips.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MagicFormulaLoaded {
    fz: f64,
    dfz: f64,
    friction_scale: f64,
    longitudinal_stiffness: f64,
    lateral_weight: f64,
    pure: PureLateralForMoment,
    /// Combined-slip Fx, Fy [N].
    pub longitudinal: f64,
    pub lateral: f64,
    /// dFx/dFz, dFy/dFz [1] at these slips, for a vehicle model's Newton iteration on its loads. Exact
    /// where the combined-slip weights do not depend on the load (rEx2 = rEy2 = rHy2 = 0, as in every
    /// shipped set); otherwise their load dependence is left out.
    pub longitudinal_load_slope: f64,
    pub lateral_load_slope: f64,
}

/// A quantity and its derivative with respect to the vertical load Fz [its unit per N].
#[derive(Debug, Clone, Copy, PartialEq)]
struct Sloped {
    value: f64,
    slope: f64,
}

impl std::ops::Add for Sloped {
    type Output = Sloped;

    fn add(self, other: Sloped) -> Sloped {
        Sloped { value: self.value + other.value, slope: self.slope + other.slope }
    }
}

/// The pure-slip lateral force with its load slope, and what Fy and Mz need besides.
#[derive(Debug, Clone, Copy, PartialEq)]
struct PureLateral {
    force_slope: f64,
    /// μy [1] and its load slope [1/N].
    friction: Sloped,
    for_moment: PureLateralForMoment,
}

/// The part of [`PureLateral`] that Mz needs, kept in [`MagicFormulaLoaded`] (small enough to be moved
/// without a memcpy call: a vehicle model moves four per load-transfer step).
#[derive(Debug, Clone, Copy, PartialEq)]
struct PureLateralForMoment {
    /// Fy0 [N].
    force: f64,
    stiffness_factor: f64,
    cornering_stiffness: f64,
    horizontal_shift: f64,
    vertical_shift: f64,
}

/// C atan(B x − E (B x − atan(B x))), the argument of the Magic Formula's sine or cosine; E = 0 (a
/// common value of the combined-slip curvatures) skips the inner arctangent, with the same result.
fn magic_angle(b: f64, c: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    let curved = if e == 0.0 { bx } else { bx - e * (bx - bx.atan()) };
    c * curved.atan()
}

/// The Magic Formula y = D sin(C atan(B x − E (B x − atan(B x)))) and its load slope, from the slopes
/// of B, D, E and x (C does not depend on the load). The value is that of `D sin(magic_angle(..))`.
fn magic(b: Sloped, c: f64, d: Sloped, e: Sloped, x: Sloped) -> Sloped {
    let bx = b.value * x.value;
    let bx_slope = b.slope * x.value + b.value * x.slope;
    let (curved, curved_slope) = if e.value == 0.0 && e.slope == 0.0 {
        (bx, bx_slope)
    } else {
        let inner = bx.atan();
        let curved_slope = bx_slope * (1.0 - e.value + e.value / (1.0 + bx * bx)) - e.slope * (bx - inner);
        (if e.value == 0.0 { bx } else { bx - e.value * (bx - inner) }, curved_slope)
    };
    let angle = c * curved.atan();
    let angle_slope = c * curved_slope / (1.0 + curved * curved);
    let (sin, cos) = angle.sin_cos();
    Sloped { value: d.value * sin, slope: d.slope * sin + d.value * cos * angle_slope }
}

/// The combined-slip weighting cos(C atan(B x − E (B x − atan(B x)))).
fn weight(b: f64, c: f64, e: f64, x: f64) -> f64 {
    magic_angle(b, c, e, x).cos()
}

/// cos(atan x) = 1/√(1 + x²), without the two transcendental functions.
fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

/// B = K/(C D) and its load slope, or 0 where C D = 0 (then D = 0 and the force is 0 whatever B).
fn stiffness_factor(stiffness: Sloped, shape: f64, peak: Sloped) -> Sloped {
    let denominator = shape * peak.value;
    if denominator != 0.0 {
        let value = stiffness.value / denominator;
        Sloped { value, slope: (stiffness.slope - value * shape * peak.slope) / denominator }
    } else {
        Sloped { value: 0.0, slope: 0.0 }
    }
}

impl MagicFormula {
    /// Table A3.1 with Fz0 = 4000 N, R0 = 0.313 m, on a road of μ = 1.
    pub fn table_a3_1() -> Self {
        MagicFormula {
            coefficients: MagicFormulaCoefficients::TABLE_A3_1,
            nominal_load: 4000.0,
            unloaded_radius: 0.313,
            reference_friction: 1.0,
            cornering_stiffness_form: CorneringStiffnessForm::SineArctan,
        }
    }

    /// The CommonRoad set, with its cornering stiffness K_y = p_ky1 Fz (no dfz terms, so Fz0 only
    /// normalises; R0 is unused without Mz coefficients).
    pub fn commonroad() -> Self {
        MagicFormula {
            coefficients: MagicFormulaCoefficients::commonroad(),
            cornering_stiffness_form: CorneringStiffnessForm::ProportionalToLoad,
            ..Self::table_a3_1()
        }
    }

    /// Longitudinal slip stiffness Kxκ [N] at load `fz` [N].
    pub fn longitudinal_slip_stiffness(&self, fz: f64) -> f64 {
        let c = &self.coefficients;
        let dfz = (fz - self.nominal_load) / self.nominal_load;
        fz * (c.p_kx1 + c.p_kx2 * dfz) * (c.p_kx3 * dfz).exp()
    }

    /// Cornering stiffness Kyα [N/rad] (negative for ISO-sign sets) at load `fz` [N] and camber `camber` [rad].
    pub fn cornering_stiffness(&self, fz: f64, camber: f64) -> f64 {
        self.cornering_stiffness_at(fz, camber.sin()).value
    }

    /// Kyα [N/rad] and its load slope [1/rad] at load `fz` [N] and γ* = sin γ = `g`. sin(2 atan u) =
    /// 2u/(1 + u²) for the usual pKy4 = 2.
    fn cornering_stiffness_at(&self, fz: f64, g: f64) -> Sloped {
        let c = &self.coefficients;
        let camber_factor = 1.0 - c.p_ky3 * g.abs();
        match self.cornering_stiffness_form {
            CorneringStiffnessForm::SineArctan => {
                let fz0 = self.nominal_load;
                let u_per_load = 1.0 / ((c.p_ky2 + c.p_ky5 * g * g) * fz0);
                let u = fz / ((c.p_ky2 + c.p_ky5 * g * g) * fz0);
                let (shape, shape_slope) = if c.p_ky4 == 2.0 {
                    let v = 1.0 + u * u;
                    (2.0 * u / v, 2.0 * (1.0 - u * u) / (v * v) * u_per_load)
                } else {
                    let (sin, cos) = (c.p_ky4 * u.atan()).sin_cos();
                    (sin, cos * c.p_ky4 / (1.0 + u * u) * u_per_load)
                };
                Sloped {
                    value: c.p_ky1 * fz0 * shape * camber_factor,
                    slope: c.p_ky1 * fz0 * shape_slope * camber_factor,
                }
            }
            CorneringStiffnessForm::ProportionalToLoad => {
                Sloped { value: c.p_ky1 * fz * camber_factor, slope: c.p_ky1 * camber_factor }
            }
        }
    }

    /// The load-independent part of an evaluation at slip κ, slip angle α [rad] and camber γ [rad].
    pub fn slip(&self, kappa: f64, alpha: f64, camber: f64) -> MagicFormulaSlip {
        let c = &self.coefficients;
        let longitudinal_weight_slope = c.r_bx1 * cos_atan(c.r_bx2 * kappa);
        let lateral_weight_slope = c.r_by1 * cos_atan(c.r_by2 * (alpha - c.r_by3));
        let mut slip = MagicFormulaSlip {
            kappa,
            alpha,
            g: camber.sin(),
            cos_alpha: alpha.cos(),
            longitudinal_weight_slope,
            lateral_weight_slope,
            weights: None,
            slip_induced_shape: cos_atan(c.r_vy4 * alpha) * (c.r_vy5 * (c.r_vy6 * kappa).atan()).sin(),
        };
        if c.r_ex2 == 0.0 && c.r_ey2 == 0.0 && c.r_hy2 == 0.0 {
            slip.weights = Some(self.weights(&slip, 0.0));
        }
        slip
    }

    /// Gxα (reduction of Fx by the slip angle) and Gyκ (of Fy by the longitudinal slip) at `dfz`.
    fn weights(&self, s: &MagicFormulaSlip, dfz: f64) -> (f64, f64) {
        let c = &self.coefficients;
        let (bx, ex) = (s.longitudinal_weight_slope, c.r_ex1 + c.r_ex2 * dfz);
        let longitudinal = weight(bx, c.r_cx1, ex, s.alpha + c.r_hx1) / weight(bx, c.r_cx1, ex, c.r_hx1);
        let (by, ey, shift) = (s.lateral_weight_slope, c.r_ey1 + c.r_ey2 * dfz, c.r_hy1 + c.r_hy2 * dfz);
        let lateral = weight(by, c.r_cy1, ey, s.kappa + shift) / weight(by, c.r_cy1, ey, shift);
        (longitudinal, lateral)
    }

    /// Pure longitudinal force Fx0 [N] and its load slope, with the slip stiffness Kxκ [N] at this load.
    fn longitudinal_pure(
        &self,
        fz: f64,
        dfz: f64,
        kappa: f64,
        stiffness: Sloped,
        friction_scale: f64,
    ) -> Sloped {
        let c = &self.coefficients;
        // d dfz/dFz [1/N].
        let per_load = 1.0 / self.nominal_load;
        let shifted = Sloped { value: kappa + c.p_hx1 + c.p_hx2 * dfz, slope: c.p_hx2 * per_load };
        let friction = c.p_dx1 + c.p_dx2 * dfz;
        let peak = Sloped {
            value: friction * friction_scale * fz,
            slope: (c.p_dx2 * per_load * fz + friction) * friction_scale,
        };
        let asymmetry = 1.0 - c.p_ex4 * sign(shifted.value);
        let curvature = Sloped {
            value: (c.p_ex1 + c.p_ex2 * dfz + c.p_ex3 * dfz * dfz) * asymmetry,
            slope: (c.p_ex2 + 2.0 * c.p_ex3 * dfz) * per_load * asymmetry,
        };
        let b = stiffness_factor(stiffness, c.p_cx1, peak);
        let shift = c.p_vx1 + c.p_vx2 * dfz;
        let vertical_shift = Sloped {
            value: fz * shift * friction_scale,
            slope: (shift + fz * c.p_vx2 * per_load) * friction_scale,
        };
        magic(b, c.p_cx1, peak, curvature, shifted) + vertical_shift
    }

    /// Pure lateral force Fy0 [N] at camber sin γ = `g`.
    fn lateral_pure(&self, fz: f64, dfz: f64, alpha: f64, g: f64, friction_scale: f64) -> PureLateral {
        let c = &self.coefficients;
        // d dfz/dFz [1/N].
        let per_load = 1.0 / self.nominal_load;
        // d(Fz (p1 + p2 dfz))/dFz [1] of the terms proportional to the load.
        let proportional_slope = |p1: f64, p2: f64| p1 + p2 * dfz + fz * p2 * per_load;
        let stiffness = self.cornering_stiffness_at(fz, g);
        let camber_stiffness =
            Sloped { value: fz * (c.p_ky6 + c.p_ky7 * dfz), slope: proportional_slope(c.p_ky6, c.p_ky7) };
        let camber_shift = Sloped {
            value: fz * (c.p_vy3 + c.p_vy4 * dfz) * g * friction_scale,
            slope: proportional_slope(c.p_vy3, c.p_vy4) * g * friction_scale,
        };
        let vertical_shift = Sloped {
            value: fz * (c.p_vy1 + c.p_vy2 * dfz) * friction_scale,
            slope: proportional_slope(c.p_vy1, c.p_vy2) * friction_scale,
        } + camber_shift;
        let camber_horizontal = if stiffness.value != 0.0 {
            let value = (camber_stiffness.value * g - camber_shift.value) / stiffness.value;
            let numerator_slope = camber_stiffness.slope * g - camber_shift.slope;
            Sloped { value, slope: (numerator_slope - value * stiffness.slope) / stiffness.value }
        } else {
            Sloped { value: 0.0, slope: 0.0 }
        };
        let horizontal_shift =
            Sloped { value: c.p_hy1 + c.p_hy2 * dfz, slope: c.p_hy2 * per_load } + camber_horizontal;
        let shifted = Sloped { value: alpha + horizontal_shift.value, slope: horizontal_shift.slope };
        let camber_friction = (1.0 - c.p_dy3 * g * g) * friction_scale;
        let friction = Sloped {
            value: (c.p_dy1 + c.p_dy2 * dfz) * (1.0 - c.p_dy3 * g * g) * friction_scale,
            slope: c.p_dy2 * per_load * camber_friction,
        };
        let peak = Sloped { value: friction.value * fz, slope: friction.slope * fz + friction.value };
        let asymmetry = 1.0 + c.p_ey5 * g * g - (c.p_ey3 + c.p_ey4 * g) * sign(shifted.value);
        let curvature =
            Sloped { value: (c.p_ey1 + c.p_ey2 * dfz) * asymmetry, slope: c.p_ey2 * per_load * asymmetry };
        let b = stiffness_factor(stiffness, c.p_cy1, peak);
        let force = magic(b, c.p_cy1, peak, curvature, shifted) + vertical_shift;
        PureLateral {
            force_slope: force.slope,
            friction,
            for_moment: PureLateralForMoment {
                force: force.value,
                stiffness_factor: b.value,
                cornering_stiffness: stiffness.value,
                horizontal_shift: horizontal_shift.value,
                vertical_shift: vertical_shift.value,
            },
        }
    }

    /// Combined-slip Fx and Fy at load `fz` [N] > 0 on a road of friction `friction_scale` = μ/μ_ref > 0.
    pub fn at_load(&self, s: &MagicFormulaSlip, fz: f64, friction_scale: f64) -> MagicFormulaLoaded {
        let c = &self.coefficients;
        let per_load = 1.0 / self.nominal_load;
        let dfz = (fz - self.nominal_load) / self.nominal_load;
        let growth = (c.p_kx3 * dfz).exp();
        let per_load_stiffness = c.p_kx1 + c.p_kx2 * dfz;
        let longitudinal_stiffness = Sloped {
            value: fz * per_load_stiffness * growth,
            slope: (per_load_stiffness * (1.0 + fz * c.p_kx3 * per_load) + fz * c.p_kx2 * per_load) * growth,
        };
        let (longitudinal_weight, lateral_weight) = s.weights.unwrap_or_else(|| self.weights(s, dfz));
        let longitudinal_pure =
            self.longitudinal_pure(fz, dfz, s.kappa, longitudinal_stiffness, friction_scale);
        let pure = self.lateral_pure(fz, dfz, s.alpha, s.g, friction_scale);
        // SVyκ: side force induced by longitudinal slip.
        let slip_factor = c.r_vy1 + c.r_vy2 * dfz + c.r_vy3 * s.g;
        let peak = pure.friction.value * fz;
        let slip_induced = Sloped {
            value: peak * slip_factor * s.slip_induced_shape,
            slope: ((pure.friction.slope * fz + pure.friction.value) * slip_factor
                + peak * c.r_vy2 * per_load)
                * s.slip_induced_shape,
        };
        MagicFormulaLoaded {
            fz,
            dfz,
            friction_scale,
            longitudinal_stiffness: longitudinal_stiffness.value,
            lateral_weight,
            pure: pure.for_moment,
            longitudinal: longitudinal_weight * longitudinal_pure.value,
            lateral: lateral_weight * pure.for_moment.force + slip_induced.value,
            longitudinal_load_slope: longitudinal_weight * longitudinal_pure.slope,
            lateral_load_slope: lateral_weight * pure.force_slope + slip_induced.slope,
        }
    }

    /// Mz [N m] of an evaluation at one load.
    pub fn aligning_moment(&self, s: &MagicFormulaSlip, l: &MagicFormulaLoaded) -> f64 {
        let c = &self.coefficients;
        let (fz0, r0) = (self.nominal_load, self.unloaded_radius);
        let (fz, dfz, friction_scale, g, alpha) = (l.fz, l.dfz, l.friction_scale, s.g, s.alpha);
        let trail_slip = alpha + c.q_hz1 + c.q_hz2 * dfz + (c.q_hz3 + c.q_hz4 * dfz) * g;
        let bt = (c.q_bz1 + c.q_bz2 * dfz + c.q_bz3 * dfz * dfz)
            * (1.0 + c.q_bz5 * g.abs() + c.q_bz6 * g * g)
            / friction_scale;
        let dt = fz * (r0 / fz0) * (c.q_dz1 + c.q_dz2 * dfz) * (1.0 + c.q_dz3 * g.abs() + c.q_dz4 * g * g);
        let et = (c.q_ez1 + c.q_ez2 * dfz + c.q_ez3 * dfz * dfz)
            * (1.0 + (c.q_ez4 + c.q_ez5 * g) * (2.0 / PI) * (bt * c.q_cz1 * trail_slip).atan());
        let pure = &l.pure;
        let br = c.q_bz9 / friction_scale + c.q_bz10 * pure.stiffness_factor * c.p_cy1;
        let camber_residual = (c.q_dz8 + c.q_dz9 * dfz + (c.q_dz10 + c.q_dz11 * dfz) * g.abs()) * g;
        let dr = fz * r0 * (c.q_dz6 + c.q_dz7 * dfz + camber_residual) * friction_scale * s.cos_alpha;
        let stiffness = pure.cornering_stiffness;
        let residual_slip = alpha
            + pure.horizontal_shift
            + if stiffness != 0.0 { pure.vertical_shift / stiffness } else { 0.0 };
        let slip_ratio = if stiffness != 0.0 { l.longitudinal_stiffness / stiffness * s.kappa } else { 0.0 };
        let equivalent = |a: f64| a.hypot(slip_ratio) * sign(a);
        let trail = weight(bt, c.q_cz1, et, equivalent(trail_slip)) * dt * s.cos_alpha;
        let residual = dr * cos_atan(br * equivalent(residual_slip));
        // The side force without camber: the pure one itself at zero camber.
        let uncambered = if g == 0.0 {
            pure.force
        } else {
            self.lateral_pure(fz, dfz, alpha, 0.0, friction_scale).for_moment.force
        };
        let unbent = l.lateral_weight * uncambered;
        let arm = r0 * (c.s_sz1 + c.s_sz2 * l.lateral / fz0 + (c.s_sz3 + c.s_sz4 * dfz) * g);
        -trail * unbent + residual + arm * l.longitudinal
    }

    /// Fx, Fy, Mz at load `fz` [N] on a road of friction μ = `friction` [1]; no force without load or
    /// friction.
    pub fn contact_forces_at(&self, s: &MagicFormulaSlip, fz: f64, friction: f64) -> ContactForces {
        let friction_scale = friction / self.reference_friction;
        if fz <= 0.0 || friction_scale <= 0.0 {
            return ContactForces::default();
        }
        let loaded = self.at_load(s, fz, friction_scale);
        ContactForces {
            longitudinal: loaded.longitudinal,
            lateral: loaded.lateral,
            aligning_moment: self.aligning_moment(s, &loaded),
        }
    }
}

impl TireModel for MagicFormula {
    fn contact_forces(&self, input: &TireInput) -> ContactForces {
        let friction_scale = input.friction / self.reference_friction;
        if input.vertical_load <= 0.0 || friction_scale <= 0.0 {
            return ContactForces::default();
        }
        let slip = self.slip(input.longitudinal_slip, input.slip_angle, input.camber);
        self.contact_forces_at(&slip, input.vertical_load, input.friction)
    }

    fn dependencies(&self) -> ForceDependencies {
        use TireQuantity::*;
        ForceDependencies {
            longitudinal: &[VerticalLoad, LongitudinalSlip, SlipAngle, Friction],
            lateral: &[VerticalLoad, LongitudinalSlip, SlipAngle, Camber, Friction],
            aligning_moment: &[VerticalLoad, LongitudinalSlip, SlipAngle, Camber, Friction],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::*;
    use super::*;

    /// Table A3.1 with every shift and asymmetry set to 0 (a symmetric tire).
    fn symmetric() -> MagicFormula {
        const ASYMMETRIES: [&str; 20] = [
            "pHx1", "pHx2", "pVx1", "pVx2", "pEx4", "pHy1", "pHy2", "pVy1", "pVy2", "pEy3", "rHx1", "rBy3",
            "rHy1", "rVy1", "rVy2", "qHz1", "qHz2", "qDz6", "qDz7", "qEz4",
        ];
        let mut tire = MagicFormula::table_a3_1();
        for (name, _, field) in MagicFormulaCoefficients::fields() {
            if ASYMMETRIES.contains(&name) {
                *field(&mut tire.coefficients) = 0.0;
            }
        }
        tire
    }

    /// Slope at the origin = B C D = the stated stiffness (sheet §8.3): Kxκ = Fz (pKx1 + pKx2 dfz)
    /// exp(pKx3 dfz), Kyα = pKy1 Fz0 sin(pKy4 atan(Fz/(pKy2 Fz0))), at Fz0 and at 1.5 Fz0; Kyα(Fz0) =
    /// −46 009 N/rad from the coefficients by hand.
    #[test]
    fn initial_slopes_are_the_stiffnesses() {
        let tire = symmetric();
        assert!(relative(tire.cornering_stiffness(4000.0, 0.0), -46_009.138_687_7) < 1e-9);
        for fz in [4000.0, 6000.0] {
            let input = |k: f64, a: f64| TireInput { vertical_load: fz, ..at(k, a) };
            let fx = slope_at_zero(|k| tire.contact_forces(&input(k, 0.0)).longitudinal);
            let fy = slope_at_zero(|a| tire.contact_forces(&input(0.0, a)).lateral);
            let dfz = fz / 4000.0 - 1.0;
            let kx = fz * (21.51 - 0.163 * dfz) * (0.245 * dfz).exp();
            let ky = -14.95 * 4000.0 * (2.0 * (fz / (2.130 * 4000.0)).atan()).sin();
            assert!(relative(fx, kx) < 1e-8, "Fz {fz}: {fx} vs {kx}");
            assert!(relative(fy, ky) < 1e-8, "Fz {fz}: {fy} vs {ky}");
        }
    }

    /// Camber stiffness dFy/dγ at α = 0 is Kyγ0 = Fz (pKy6 + pKy7 dfz) by construction of SHy.
    #[test]
    fn camber_stiffness_is_pky6() {
        let tire = symmetric();
        let fy = |g: f64| tire.contact_forces(&TireInput { camber: g, ..at(0.0, 0.0) }).lateral;
        assert!(relative(slope_at_zero(fy), -0.92 * 4000.0) < 1e-8);
    }

    /// The peak of the pure curves is D = μ Fz (C ≥ 1, so C atan(·) reaches π/2): |Dy| = |pDy1 + pDy2 dfz|
    /// Fz λμ and Dx = (pDx1 + pDx2 dfz) Fz λμ, here at Fz = 6000 N on μ = 1 and μ = 0.5.
    #[test]
    fn peaks_are_friction_times_load() {
        let tire = symmetric();
        for mu in [1.0, 0.5] {
            let input = |k: f64, a: f64| TireInput { vertical_load: 6000.0, friction: mu, ..at(k, a) };
            let grid = |f: &dyn Fn(f64) -> f64, max: f64| {
                (0..=20_000).map(|i| f(max * f64::from(i) / 20_000.0).abs()).fold(0.0, f64::max)
            };
            let fy_peak = grid(&|a| tire.contact_forces(&input(0.0, a)).lateral, 0.5);
            let fx_peak = grid(&|k| tire.contact_forces(&input(k, 0.0)).longitudinal, 0.5);
            assert!(relative(fy_peak, (0.990 - 0.145 * 0.5) * 6000.0 * mu) < 1e-6, "{fy_peak}");
            assert!(relative(fx_peak, (1.210 - 0.037 * 0.5) * 6000.0 * mu) < 1e-6, "{fx_peak}");
        }
    }

    /// Zero at zero slip and odd symmetry for the symmetric tire.
    #[test]
    fn symmetric_tire_is_odd() {
        assert_symmetric(&symmetric());
    }

    /// Combined slip never exceeds pure slip: Gxα, Gyκ ≤ 1 (cos(C atan x)/cos 0 with C atan x within
    /// ±π), so |Fx| ≤ |Fx0(κ)| ≤ Dx and |Fy| ≤ |Fy0(α)| ≤ |Dy|. (The ellipse (Fx/Dx)² + (Fy/Dy)² ≤ 1 of the
    /// pure peaks is not a property of this fit: it reaches 1.015 near κ = −0.15, α = −6°.)
    #[test]
    fn combined_slip_reduces_the_pure_forces() {
        let tire = symmetric();
        for i in -20..=20 {
            for j in -30..=30 {
                let input = at(0.05 * f64::from(i), f64::from(j).to_radians());
                let f = tire.contact_forces(&input);
                let fx0 = tire.contact_forces(&at(input.longitudinal_slip, 0.0)).longitudinal;
                let fy0 = tire.contact_forces(&at(0.0, input.slip_angle)).lateral;
                assert!(f.longitudinal.abs() <= fx0.abs() * (1.0 + 1e-12), "{f:?} vs Fx0 {fx0} at {input:?}");
                assert!(f.lateral.abs() <= fy0.abs() * (1.0 + 1e-12), "{f:?} vs Fy0 {fy0} at {input:?}");
            }
        }
    }

    /// Aligning: Mz > 0 for small α > 0 (ISO), and Mz peaks before Fy (trail collapse, sheet §8.1).
    #[test]
    fn aligning_moment_peaks_before_the_side_force() {
        let tire = MagicFormula::table_a3_1();
        let at_angle = |deg: f64| tire.contact_forces(&at(0.0, deg.to_radians()));
        assert!(at_angle(2.0).aligning_moment > 0.0);
        let angles: Vec<f64> = (1..=200).map(|i| 0.1 * f64::from(i)).collect();
        let argmax = |f: &dyn Fn(f64) -> f64| {
            angles.iter().copied().fold((0.0, 0.0), |best, a| if f(a) > best.1 { (a, f(a)) } else { best })
        };
        let (mz_peak, _) = argmax(&|a| at_angle(a).aligning_moment);
        let (fy_peak, _) = argmax(&|a| -at_angle(a).lateral);
        assert!(mz_peak < fy_peak, "Mz peaks at {mz_peak} deg, Fy at {fy_peak} deg");
    }

    /// The CommonRoad mapping reproduces its MF 5.2 side force Dy sin(C atan(B x − E(B x − atan B x))) +
    /// Fz (p_vy1 + p_vy3 γ*), x = α + p_hy1 + p_hy3 γ*, B = p_ky1 Fz/(C Dy), Dy = p_dy1 (1 − p_dy3 γ*²) Fz.
    #[test]
    fn commonroad_camber_mapping() {
        let tire = MagicFormula::commonroad();
        for (alpha, gamma) in [(0.05, 0.03), (-0.1, -0.05), (0.2, 0.08)] {
            let g = f64::sin(gamma);
            let fz = 5000.0;
            let dy = 1.0489 * (1.0 + 2.8821 * g * g) * fz;
            let x = alpha + 0.0026747 + 0.031415 * g;
            let b = -21.92 * fz / (1.3507 * dy);
            let fixed = |value: f64| Sloped { value, slope: 0.0 };
            let expected = magic(fixed(b), 1.3507, fixed(dy), fixed(-0.0074722), fixed(x)).value
                + fz * (0.037318 - 0.32931 * g);
            let input = TireInput { vertical_load: fz, camber: gamma, ..at(0.0, alpha) };
            let got = tire.contact_forces(&input).lateral;
            assert!(relative(got, expected) < 1e-12, "{got} vs {expected}");
        }
    }

    /// No load or no friction: no force, nothing NaN.
    #[test]
    fn no_load_no_force() {
        let tire = MagicFormula::table_a3_1();
        for input in
            [TireInput { vertical_load: 0.0, ..at(0.1, 0.1) }, TireInput { friction: 0.0, ..at(0.1, 0.1) }]
        {
            assert_eq!(tire.contact_forces(&input), ContactForces::default());
        }
    }

    /// The cheaper exact forms agree with the textbook ones: cos(atan x) = 1/sqrt(1 + x^2) and, for
    /// pKy4 = 2, sin(pKy4 atan u) = 2u/(1 + u^2), to round-off (1e-14 relative) over wide ranges.
    #[test]
    fn exact_rewrites_match_the_textbook_forms() {
        for i in -400..=400 {
            let x = f64::from(i) * 0.05;
            assert!((cos_atan(x) - x.atan().cos()).abs() <= 1e-14 * cos_atan(x), "x = {x}");
        }
        let tire = MagicFormula::table_a3_1();
        let c = &tire.coefficients;
        for fz in [1.0, 500.0, 4000.0, 8000.0, 20_000.0] {
            let textbook =
                c.p_ky1 * tire.nominal_load * (c.p_ky4 * (fz / (c.p_ky2 * tire.nominal_load)).atan()).sin();
            assert!(relative(tire.cornering_stiffness(fz, 0.0), textbook) < 1e-14, "Fz {fz}");
        }
    }

    /// The load slopes dFx/dFz, dFy/dFz are the derivatives: central differences (step 1e-3 N, error
    /// ~1e-9 relative) agree to 1e-6 of the force per newton, with camber, on both cornering-stiffness
    /// forms, a pKy4 other than 2, and shifts and a curvature that changes sign with the load.
    #[test]
    fn load_slopes_are_the_derivatives() {
        let mut variants = vec![MagicFormula::table_a3_1(), MagicFormula::commonroad()];
        let mut other = MagicFormula::table_a3_1();
        other.coefficients.p_ky4 = 1.7;
        other.coefficients.p_vx1 = 0.01;
        other.coefficients.p_vx2 = -0.02;
        other.coefficients.p_ex4 = 0.3;
        other.coefficients.p_ey2 = 1.5;
        variants.push(other);
        for tire in &variants {
            for (kappa, alpha, camber) in
                [(-0.08, 0.06, 0.0), (0.3, -0.2, 0.04), (-0.02, 0.01, -0.03), (-0.9, 0.3, 0.0)]
            {
                let slip = tire.slip(kappa, alpha, camber);
                for fz in [800.0, 3000.0, 4000.0, 7500.0] {
                    let at = |fz: f64| tire.at_load(&slip, fz, 0.8);
                    let (below, above, loaded) = (at(fz - 1e-3), at(fz + 1e-3), at(fz));
                    let longitudinal = (above.longitudinal - below.longitudinal) / 2e-3;
                    let lateral = (above.lateral - below.lateral) / 2e-3;
                    let tolerance = 1e-6 * (loaded.longitudinal.abs() + loaded.lateral.abs()) / fz;
                    assert!(
                        (loaded.longitudinal_load_slope - longitudinal).abs() <= tolerance,
                        "{loaded:?} vs {longitudinal} at {kappa}, {alpha}, {camber}, {fz} N"
                    );
                    assert!(
                        (loaded.lateral_load_slope - lateral).abs() <= tolerance,
                        "{loaded:?} vs {lateral} at {kappa}, {alpha}, {camber}, {fz} N"
                    );
                }
            }
        }
    }

    /// A slip state evaluated at several loads gives what a fresh evaluation at each load gives, and the
    /// load-dependent combined-slip weights (rEx2, rEy2, rHy2 != 0) are evaluated at each load: with
    /// rEx2 != 0 the forces differ from those with rEx2 = 0.
    #[test]
    fn slip_state_is_reused_across_loads() {
        let mut tire = MagicFormula::table_a3_1();
        let slip = tire.slip(-0.08, 0.06, 0.02);
        assert!(slip.weights.is_some());
        for fz in [1000.0, 4000.0, 7000.0] {
            let input = TireInput { vertical_load: fz, camber: 0.02, ..at(-0.08, 0.06) };
            assert_eq!(tire.contact_forces_at(&slip, fz, 1.0), tire.contact_forces(&input));
            let load_dependent = MagicFormulaSlip { weights: None, ..slip };
            assert_eq!(tire.contact_forces_at(&load_dependent, fz, 1.0), tire.contact_forces(&input));
        }
        let without = tire.contact_forces(&TireInput { vertical_load: 6000.0, ..at(-0.08, 0.06) });
        tire.coefficients.r_ex1 = 0.3;
        tire.coefficients.r_ex2 = 0.2;
        let slip = tire.slip(-0.08, 0.06, 0.0);
        assert!(slip.weights.is_none());
        let with = tire.contact_forces_at(&slip, 6000.0, 1.0);
        tire.coefficients.r_ex2 = 0.0;
        let at_nominal = tire.contact_forces(&TireInput { vertical_load: 4000.0, ..at(-0.08, 0.06) });
        tire.coefficients.r_ex2 = 0.2;
        assert_eq!(tire.contact_forces(&TireInput { vertical_load: 4000.0, ..at(-0.08, 0.06) }), at_nominal);
        assert!(with.longitudinal != without.longitudinal);
    }
}
