//! Integrators used inside fmi2DoStep.

use crate::clock;
use crate::fmi_enum;

fmi_enum! {
    /// How fmi2DoStep integrates the continuous states.
    #[derive(Default)]
    pub enum Method: "Solver" {
        #[default]
        Rk4 = "rk4", "classic Runge-Kutta, one substep between consecutive multiples of solver_max_step, breakpoints and communication points, split into equal parts where the model's dynamics are stiff (Vehicle7Dof's wheel spin at low speed)",
        Dopri5 = "dopri5", "Dormand-Prince 5(4) with error control to solver_tolerance inside each of those substeps",
    }
}

/// Where a step's first stage f(t⁺, x) comes from.
#[derive(Debug, Clone, Copy)]
pub enum FirstStage<'a> {
    /// The step evaluates it.
    Evaluate,
    /// Evaluated elsewhere, at the same point.
    Given(&'a [f64]),
    /// The solver's last step started at the same point: its first stage holds.
    Kept,
}

/// Classic fourth-order Runge–Kutta with preallocated stage buffers (no allocation per step).
///
/// A substep evaluates the right-hand side on the open interval (t, t + dt): the first stage one ulp
/// after t and the last one ulp before t + dt. Inputs with a kink or jump at a substep boundary
/// (see `Model::next_breakpoint`) are thus read on the side the substep lies on, which keeps the
/// method fourth order across them.
#[derive(Debug, Clone, Default)]
pub struct Rk4 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    stage: Vec<f64>,
}

impl Rk4 {
    pub fn new(states: usize) -> Self {
        Rk4 {
            k1: vec![0.0; states],
            k2: vec![0.0; states],
            k3: vec![0.0; states],
            k4: vec![0.0; states],
            stage: vec![0.0; states],
        }
    }

    /// Advances `x` from `t` to `t + dt` for dx/dt = f(t, x).
    ///
    /// Inlined, so that a caller whose state length is a constant (`x[..Model::STATES]`) gets the
    /// stage loops at that length: unrolled, without bounds checks.
    #[inline(always)]
    pub fn step(
        &mut self,
        f: impl Fn(f64, &[f64], &mut [f64]),
        t: f64,
        dt: f64,
        x: &mut [f64],
        first_stage: FirstStage,
    ) {
        let n = x.len();
        let Rk4 { k1, k2, k3, k4, stage } = self;
        let (k1, k2, k3, k4, stage) =
            (&mut k1[..n], &mut k2[..n], &mut k3[..n], &mut k4[..n], &mut stage[..n]);
        match first_stage {
            FirstStage::Evaluate => f(clock::just_after(t), x, k1),
            FirstStage::Given(known) => k1.copy_from_slice(&known[..n]),
            FirstStage::Kept => {}
        }
        combine(stage, x, 0.5 * dt, k1);
        f(t + 0.5 * dt, stage, k2);
        combine(stage, x, 0.5 * dt, k2);
        f(t + 0.5 * dt, stage, k3);
        combine(stage, x, dt, k3);
        f(clock::just_before(t + dt), stage, k4);
        for i in 0..n {
            x[i] += dt / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        }
    }
}

/// RK4 substeps of a linear model x' = A x + g whose forcing g is held over the substep (the
/// inputs are held over a communication step, and no built-in signal varies), in closed form.
/// RK4 then reproduces the Taylor polynomials of degree four: with a = h A,
///
/// ```text
/// x⁺ = Φ x + Γ g,   Φ = I + a S,   Γ = h S,   S = I + a/2 (I + a/3 (I + a/4))
/// ```
///
/// the same polynomial as the four stages (equal up to rounding), as one product with Φ plus the
/// offset Γ g, which holds while g does. Φ and Γ are for the substep clock's period, and only
/// substeps one period long (to the time resolution, `clock::same_instant`) take them: which
/// substeps do depends on the substep and the model alone, never on what ran before, so a restored
/// FMU state continues bit for bit.
#[derive(Debug, Clone, Default)]
pub struct LinearRk4 {
    /// Whether the model gives its unforced derivatives (`Model::unforced_derivatives`); None: not
    /// asked yet.
    available: Option<bool>,
    /// The substep length [s] Φ and Γ are for; NaN: none.
    dt: f64,
    /// A, row-major.
    rates: Vec<f64>,
    /// Φ, column-major (see `add_product`).
    transition: Vec<f64>,
    /// Γ, column-major.
    forcing_gain: Vec<f64>,
    /// Γ g for the forcing last evaluated, valid while `offset_known`.
    offset: Vec<f64>,
    offset_known: bool,
    /// Scratch: g, the state before the substep (and the zero state), S.
    forcing: Vec<f64>,
    previous: Vec<f64>,
    series: Vec<f64>,
}

impl LinearRk4 {
    /// For `states` states (0 for a model that is not linear: nothing is allocated).
    pub fn new(states: usize) -> Self {
        let matrix = || vec![0.0; states * states];
        LinearRk4 {
            available: None,
            dt: f64::NAN,
            rates: matrix(),
            transition: matrix(),
            forcing_gain: matrix(),
            offset: vec![0.0; states],
            offset_known: false,
            forcing: vec![0.0; states],
            previous: vec![0.0; states],
            series: matrix(),
        }
    }

    /// The parameters may have changed: A, Φ and Γ are derived afresh when next needed.
    pub fn forget(&mut self) {
        (self.available, self.dt, self.offset_known) = (None, f64::NAN, false);
    }

    /// The inputs or the discrete state may have changed: g is evaluated afresh.
    pub fn forcing_changed(&mut self) {
        self.offset_known = false;
    }

    /// Advances `x` over a substep one `period` [s] long in closed form and returns true, if the
    /// model gives `unforced(x, dx)`, dx = A x (as `Model::unforced_derivatives`); false leaves `x`
    /// to RK4. `forcing(zero, g)` writes g, the derivatives at the zero state at a time inside the
    /// substep.
    #[inline(always)]
    pub fn step(
        &mut self,
        period: f64,
        x: &mut [f64],
        unforced: impl Fn(&[f64], &mut [f64]) -> bool,
        forcing: impl FnOnce(&[f64], &mut [f64]),
    ) -> bool {
        if period != self.dt && !self.prepare(period, unforced) {
            return false;
        }
        let n = x.len();
        let previous = &mut self.previous[..n];
        if !self.offset_known {
            previous.fill(0.0);
            forcing(previous, &mut self.forcing[..n]);
            let offset = &mut self.offset[..n];
            offset.fill(0.0);
            add_product(offset, &self.forcing_gain[..n * n], &self.forcing[..n]);
            self.offset_known = true;
        }
        previous.copy_from_slice(x);
        x.copy_from_slice(&self.offset[..n]);
        add_product(x, &self.transition[..n * n], previous);
        true
    }

    /// Φ and Γ for substeps of `dt` from the model's A; false if it has none.
    #[cold]
    #[inline(never)]
    fn prepare(&mut self, dt: f64, unforced: impl Fn(&[f64], &mut [f64]) -> bool) -> bool {
        let n = self.offset.len();
        if self.available.is_none() {
            self.available = Some(n > 0 && self.measure_rates(unforced));
        }
        if self.available != Some(true) {
            return false;
        }
        // a = h A, in `forcing_gain` until Γ replaces it; S by Horner's rule, from S = I.
        let a = &mut self.forcing_gain;
        a.iter_mut().zip(&self.rates).for_each(|(a, rate)| *a = dt * rate);
        set_identity(&mut self.series, n);
        for divisor in [4.0, 3.0, 2.0] {
            // S ← I + (a / divisor) S
            self.transition.copy_from_slice(&self.series);
            matrix_product(a, &self.transition, &mut self.series, n);
            self.series.iter_mut().for_each(|s| *s /= divisor);
            add_identity(&mut self.series, n);
        }
        // Φ = I + a S and Γ = h S, both stored column-major.
        matrix_product(a, &self.series, &mut self.transition, n);
        add_identity(&mut self.transition, n);
        transpose(&self.series, dt, &mut self.forcing_gain, n);
        self.series.copy_from_slice(&self.transition);
        transpose(&self.series, 1.0, &mut self.transition, n);
        (self.dt, self.offset_known) = (dt, false);
        true
    }

    /// A, column by column: column j is the unforced derivatives at the unit state e_j.
    fn measure_rates(&mut self, unforced: impl Fn(&[f64], &mut [f64]) -> bool) -> bool {
        let n = self.offset.len();
        let (unit, column) = (&mut self.previous, &mut self.forcing);
        for j in 0..n {
            unit.fill(0.0);
            unit[j] = 1.0;
            if !unforced(unit, column) {
                return false;
            }
            (0..n).for_each(|i| self.rates[i * n + j] = column[i]);
        }
        true
    }
}

/// out += m v for a column-major square m: column by column, which vectorizes over the rows.
#[inline(always)]
fn add_product(out: &mut [f64], columns: &[f64], v: &[f64]) {
    let n = out.len();
    for j in 0..n {
        let vj = v[j];
        for i in 0..n {
            out[i] += columns[j * n + i] * vj;
        }
    }
}

/// out = a b for row-major n × n matrices.
fn matrix_product(a: &[f64], b: &[f64], out: &mut [f64], n: usize) {
    for i in 0..n {
        for j in 0..n {
            out[i * n + j] = (0..n).map(|k| a[i * n + k] * b[k * n + j]).sum();
        }
    }
}

/// out = scale mᵀ for n × n matrices: a row-major m stored column-major.
fn transpose(m: &[f64], scale: f64, out: &mut [f64], n: usize) {
    for i in 0..n {
        (0..n).for_each(|j| out[j * n + i] = scale * m[i * n + j]);
    }
}

fn set_identity(m: &mut [f64], n: usize) {
    m.fill(0.0);
    add_identity(m, n);
}

fn add_identity(m: &mut [f64], n: usize) {
    (0..n).for_each(|i| m[i * n + i] += 1.0);
}

/// Largest rate × step [1] at which an RK4 substep is taken where the model reports a stiff rate
/// (`Model::stiffness`). RK4 is stable for a real eigenvalue λ while |λ| h < 2.79; at |λ| h = 1.5 its
/// amplification 1 − 1.5 + 1.125 − 0.5625 + 0.211 = 0.27 is near e^−1.5 = 0.22, so the stiff mode
/// decays as a fast transient on the slow motion, with margin for an estimate that is low. With it
/// Vehicle7Dof's rk4 run at 1 ms substeps stays within 2.1e-5 of the reference (README, Benchmark).
pub const STIFF_RATE_STEP: f64 = 1.5;

/// The most parts a stiff rate splits one substep into: beyond it (non-physical parameters) RK4 may
/// go unstable, which the state check reports, rather than a step that takes minutes.
const MAX_STIFF_PARTS: f64 = 1000.0;

/// The end of the first RK4 substep from `start` towards `end` [s] for a model whose fastest decay
/// rate is `rate` [1/s]: the interval in equal parts of at most STIFF_RATE_STEP / rate.
pub fn stiff_substep_end(start: f64, end: f64, rate: f64) -> f64 {
    let steps = (end - start) * rate / STIFF_RATE_STEP;
    // Compared first: `ceil` is a function call on baseline x86_64, needed only where a split is.
    if steps > 1.0 {
        start + (end - start) / steps.ceil().min(MAX_STIFF_PARTS)
    } else {
        end
    }
}

/// out = x + scale * k
#[inline(always)]
fn combine(out: &mut [f64], x: &[f64], scale: f64, k: &[f64]) {
    for ((o, xi), ki) in out.iter_mut().zip(x).zip(k) {
        *o = xi + scale * ki;
    }
}

/// Dormand–Prince 5(4) coefficients (Dormand & Prince 1980; Hairer, Nørsett & Wanner, Table II.5.2).
const DP_C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const DP_A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
/// Fifth-order solution minus the embedded fourth-order one.
const DP_ERROR: [f64; 7] =
    [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];

/// Absolute tolerance as a fraction of the relative one (states start at 0 in equilibrium models).
const ABSOLUTE_PER_RELATIVE: f64 = 1e-3;

/// Dormand–Prince 5(4): one trial step with an error estimate, for error-controlled substeps.
#[derive(Debug, Clone, Default)]
pub struct Dopri5 {
    k: [Vec<f64>; 7],
    stage: Vec<f64>,
}

impl Dopri5 {
    pub fn new(states: usize) -> Self {
        Dopri5 { k: std::array::from_fn(|_| vec![0.0; states]), stage: vec![0.0; states] }
    }

    /// A trial step from the point (`t`, `x`) over `dt`: writes the fifth-order result to `out` and
    /// returns the error relative to `tolerance` (accept if <= 1; NaN or infinite if the trial left
    /// finite numbers). Stages are evaluated inside the open interval, as in [`Rk4::step`].
    pub fn try_step(
        &mut self,
        f: impl Fn(f64, &[f64], &mut [f64]),
        (t, x): (f64, &[f64]),
        first_stage: FirstStage,
        dt: f64,
        out: &mut [f64],
        tolerance: f64,
    ) -> f64 {
        let Dopri5 { k, stage } = self;
        let evaluated_from = match first_stage {
            FirstStage::Evaluate => 0,
            FirstStage::Given(known) => {
                k[0].copy_from_slice(&known[..x.len()]);
                1
            }
            FirstStage::Kept => 1,
        };
        for s in evaluated_from..7 {
            for i in 0..x.len() {
                stage[i] = x[i] + dt * (0..s).map(|j| DP_A[s][j] * k[j][i]).sum::<f64>();
            }
            let time = match s {
                0 => clock::just_after(t),
                5 | 6 => clock::just_before(t + dt),
                _ => t + DP_C[s] * dt,
            };
            f(time, stage, &mut k[s]);
        }
        out.copy_from_slice(stage);
        let mut error: f64 = 0.0;
        for i in 0..x.len() {
            let estimate = dt * (0..7).map(|j| DP_ERROR[j] * k[j][i]).sum::<f64>();
            let scale = tolerance * (ABSOLUTE_PER_RELATIVE + x[i].abs().max(out[i].abs()));
            error = if estimate.is_finite() && out[i].is_finite() {
                error.max(estimate.abs() / scale)
            } else {
                f64::NAN
            };
            if error.is_nan() {
                break;
            }
        }
        error
    }
}

/// Factor for the next trial step after a step with relative `error` (standard controller with safety 0.9).
pub fn step_factor(error: f64) -> f64 {
    if error.is_finite() {
        (0.9 * error.max(1e-10).powf(-0.2)).clamp(0.2, 5.0)
    } else {
        0.2
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A right-hand side that jumps at t = 1: substeps ending and starting there see their own side.
    #[test]
    fn boundaries_are_read_from_inside_the_substep() {
        let mut rk4 = Rk4::new(1);
        let jump = |t: f64, _: &[f64], dx: &mut [f64]| dx[0] = if t >= 1.0 { 1.0 } else { 0.0 };
        let mut x = [0.0];
        rk4.step(jump, 0.5, 0.5, &mut x, FirstStage::Evaluate);
        assert_eq!(x[0], 0.0);
        rk4.step(jump, 1.0, 0.5, &mut x, FirstStage::Evaluate);
        assert_eq!(x[0], 0.5);
    }

    /// A damped oscillator with a second, coupled mass under a constant force: the closed form is
    /// RK4's four stages, up to rounding, over many substeps, and its offset follows the forcing.
    #[test]
    fn linear_rk4_is_rk4_in_closed_form() {
        const A: [[f64; 4]; 4] = [
            [0.0, 1.0, 0.0, 0.0],
            [-80.0, -4.0, 80.0, 4.0],
            [0.0, 0.0, 0.0, 1.0],
            [1000.0, 50.0, -8000.0, -50.0],
        ];
        let unforced = |x: &[f64], dx: &mut [f64]| {
            (0..4).for_each(|i| dx[i] = (0..4).map(|j| A[i][j] * x[j]).sum());
            true
        };
        let mut g = [0.0, 3.0, 0.0, -700.0];
        let forced = |g: [f64; 4]| {
            move |_t: f64, x: &[f64], dx: &mut [f64]| {
                unforced(x, dx);
                (0..4).for_each(|i| dx[i] += g[i]);
            }
        };
        let (mut rk4, mut linear) = (Rk4::new(4), LinearRk4::new(4));
        let (mut stages, mut closed) = ([0.01, 0.0, -0.02, 0.5], [0.01, 0.0, -0.02, 0.5]);
        let dt = 1e-3;
        for step in 0..2000 {
            if step == 1000 {
                g[3] = 300.0;
                linear.forcing_changed();
            }
            rk4.step(forced(g), step as f64 * dt, dt, &mut stages, FirstStage::Evaluate);
            let f = forced(g);
            assert!(linear.step(dt, &mut closed, unforced, |zero, dx| f(0.0, zero, dx)));
            // Relative to the state's size: a component passing through zero keeps the rounding of the others.
            let scale = stages.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
            for i in 0..4 {
                assert!(
                    (closed[i] - stages[i]).abs() < 1e-12 * scale,
                    "step {step}, x[{i}]: {closed:?} {stages:?}"
                );
            }
        }
        // Without unforced derivatives nothing is taken, and x is left alone.
        let mut none = LinearRk4::new(4);
        let mut x = [1.0, 2.0, 3.0, 4.0];
        assert!(!none.step(dt, &mut x, |_, _| false, |_, _| unreachable!()));
        assert_eq!(x, [1.0, 2.0, 3.0, 4.0]);
    }

    /// Exponential decay over one step: the fifth-order result and a small error estimate.
    #[test]
    fn dopri5_is_fifth_order_with_an_error_estimate() {
        let mut dopri = Dopri5::new(1);
        let mut out = [0.0];
        let error = dopri.try_step(
            |_, x, dx| dx[0] = -x[0],
            (0.0, &[1.0]),
            FirstStage::Evaluate,
            0.1,
            &mut out,
            1e-6,
        );
        assert!((out[0] - (-0.1f64).exp()).abs() < 1e-9);
        assert!(error > 0.0 && error < 1.0, "error {error}");
        let error = dopri.try_step(
            |_, x, dx| dx[0] = -x[0],
            (0.0, &[1.0]),
            FirstStage::Evaluate,
            2.0,
            &mut out,
            1e-6,
        );
        assert!(error > 1.0, "a long step must be rejected: {error}");
    }

    /// Exponential decay: RK4 error after one step is the Taylor remainder (dt^5 / 120 for dt = 0.1).
    #[test]
    fn rk4_is_fourth_order() {
        let mut rk4 = Rk4::new(1);
        let mut x = [1.0];
        rk4.step(|_, x, dx| dx[0] = -x[0], 0.0, 0.1, &mut x, FirstStage::Evaluate);
        let error = (x[0] - (-0.1f64).exp()).abs();
        assert!(error < 1e-7 && error > 1e-9, "error {error}");
    }
}
