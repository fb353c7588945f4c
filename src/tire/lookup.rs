//! Look-up-table tire (reference sheet §8.7): Fx(κ, Fz), Fy(α, Fz) and optionally Mz(α, Fz) from tables,
//! bilinear in slip and load.
//!
//! **Table file** (CSV, `#` starts a comment line, blank lines ignored):
//!
//! ```text
//! quantity,slip,2000,4000,6000,8000          <- header: the load nodes [N], strictly increasing, >= 0
//! lateral_force,-0.36,1650.2,...             <- one row per slip node: quantity, slip, one value per load
//! longitudinal_force,-1,...
//! aligning_moment,-0.36,...
//! ```
//!
//! Quantities: `longitudinal_force` [N] against longitudinal slip κ [1], `lateral_force` [N] and
//! `aligning_moment` [N m] against the ISO slip angle α [rad]; ISO signs. Each quantity needs at least two
//! rows with strictly increasing slip; `aligning_moment` is optional (without it Mz = −t_p Fy).
//!
//! **Between and beyond the nodes:** bilinear interpolation inside the grid. Beyond the first or last slip
//! node the curve is held at its end value (a saturated force stays saturated). Below the first or above
//! the last load node the force is scaled in proportion to the load from that node (F = F_node Fz/Fz_node,
//! constant friction coefficient; 0 at zero load).
//!
//! **Road friction** by Pacejka's similarity method: the table holds the tire on a road of μ_ref, and on a
//! road of μ, F(s) = (μ/μ_ref) F_table(s μ_ref/μ): the peak scales with μ, the slip stiffness stays.

use super::{trail_moment, ContactForces, ForceDependencies, TireInput, TireModel, TireQuantity};
use crate::nodes::{self, interval};
use std::path::Path;
use std::sync::Arc;

/// File name of the table shipped in every TireLookup FMU's resources/ folder.
pub const DEFAULT_TABLE_NAME: &str = "tire_table.csv";
/// The shipped table: the odd part of the Table A3.1 Magic Formula at pure slip (see the file header).
pub const DEFAULT_TABLE_CSV: &str = include_str!("data/tire_table.csv");

/// One quantity against slip at every load node: `values[i][j]` at `slips[i]` and load node j.
#[derive(Debug, Clone, PartialEq)]
pub struct SlipCurves {
    pub slips: Vec<f64>,
    pub values: Vec<Vec<f64>>,
    /// The slip nodes where the curve at some load node changes slope (found once, by `new`).
    kinks: Vec<f64>,
    /// The node spacing if the nodes are equally spaced ([`nodes::uniform_step`]).
    uniform_step: Option<f64>,
}

/// The tables of one tire.
#[derive(Debug, Clone, PartialEq)]
pub struct LookupTable {
    /// Load nodes [N], strictly increasing.
    pub loads: Vec<f64>,
    /// Fx [N] against κ.
    pub longitudinal_force: SlipCurves,
    /// Fy [N] against α [rad].
    pub lateral_force: SlipCurves,
    /// Mz [N m] against α [rad], if the file has it.
    pub aligning_moment: Option<SlipCurves>,
}

/// The slip nodes where the slope changes at some load node. An end node is one unless the end
/// interval is flat at every load, since the curve is held beyond it. Slopes that differ by round-off
/// of the curve's largest slope (collinear nodes) are one slope.
fn kinks(slips: &[f64], values: &[Vec<f64>]) -> Vec<f64> {
    let loads = values.first().map_or(0, Vec::len);
    let slope = |i: usize, j: usize| (values[i + 1][j] - values[i][j]) / (slips[i + 1] - slips[i]);
    let intervals = slips.len().saturating_sub(1);
    let steepest = (0..intervals)
        .flat_map(|i| (0..loads).map(move |j| (i, j)))
        .fold(0.0f64, |m, (i, j)| m.max(slope(i, j).abs()));
    let differs = |a: f64, b: f64| (a - b).abs() > 1e-9 * steepest;
    (0..slips.len())
        .filter(|&i| {
            (0..loads).any(|j| {
                let left = if i == 0 { 0.0 } else { slope(i - 1, j) };
                let right = if i == intervals { 0.0 } else { slope(i, j) };
                differs(left, right)
            })
        })
        .map(|i| slips[i])
        .collect()
}

/// (1 − t) a + t b: exactly a at t = 0 and exactly b at t = 1.
fn blend(a: f64, b: f64, t: f64) -> f64 {
    (1.0 - t) * a + t * b
}

impl SlipCurves {
    /// The curves through `values[i][j]` at `slips[i]` (strictly increasing, two or more).
    pub fn new(slips: Vec<f64>, values: Vec<Vec<f64>>) -> Self {
        let kinks = kinks(&slips, &values);
        let uniform_step = nodes::uniform_step(&slips);
        SlipCurves { slips, values, kinks, uniform_step }
    }

    /// Index i of the interval [slips[i], slips[i+1]] that holds `slip`.
    fn slip_interval(&self, slip: f64) -> usize {
        match self.uniform_step {
            Some(step) => nodes::uniform_interval(&self.slips, step, slip),
            None => interval(&self.slips, slip),
        }
    }

    /// An event indicator for the kinks in slip: the distance [1] from `slip` to the nearest kink,
    /// with a sign that alternates from one interval between kinks to the next. It is continuous and
    /// changes sign exactly at every kink, so an integrator stops there instead of stepping across a
    /// jump of the slope (Modelica's tables generate events at their nodes for the same reason).
    /// 1 for a curve without kinks.
    pub fn kink_indicator(&self, slip: f64) -> f64 {
        let k = &self.kinks;
        if k.is_empty() {
            return 1.0;
        }
        let interval = nodes::at_or_below(k, slip);
        let below = interval.checked_sub(1).map_or(f64::INFINITY, |i| slip - k[i]);
        let above = k.get(interval).map_or(f64::INFINITY, |node| node - slip);
        let distance = below.min(above);
        if interval % 2 == 0 {
            distance
        } else {
            -distance
        }
    }

    /// The value at `slip` and `load` [N] for the load nodes `loads`, with the policy of the module docs.
    pub fn value(&self, loads: &[f64], slip: f64, load: f64) -> f64 {
        let slips = &self.slips;
        let s = slip.clamp(slips[0], slips[slips.len() - 1]);
        let i = self.slip_interval(s);
        let t = (s - slips[i]) / (slips[i + 1] - slips[i]);
        let at_node = |j: usize| blend(self.values[i][j], self.values[i + 1][j], t);
        let last = loads.len() - 1;
        if load < loads[0] {
            at_node(0) * load / loads[0]
        } else if load > loads[last] {
            at_node(last) * load / loads[last]
        } else {
            let j = interval(loads, load);
            blend(at_node(j), at_node(j + 1), (load - loads[j]) / (loads[j + 1] - loads[j]))
        }
    }
}

const QUANTITIES: [&str; 3] = ["longitudinal_force", "lateral_force", "aligning_moment"];

impl LookupTable {
    /// Reads and checks a table file; errors name the file and the line.
    pub fn read(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("tire table {} cannot be read: {e}", path.display()))?;
        Self::parse(&text, &path.display().to_string())
    }

    /// Parses table text; `file` names it in error messages.
    pub fn parse(text: &str, file: &str) -> Result<Self, String> {
        let fail = |line: usize, what: String| format!("tire table {file}: line {line}: {what}");
        let mut rows = text
            .lines()
            .enumerate()
            .map(|(i, line)| (i + 1, line.trim()))
            .filter(|(_, line)| !line.is_empty() && !line.starts_with('#'));
        let (header_line, header) =
            rows.next().ok_or(format!("tire table {file}: no header line `quantity,slip,<loads in N>`"))?;
        let fields: Vec<&str> = header.split(',').map(str::trim).collect();
        if fields.len() < 4 || fields[0] != "quantity" || fields[1] != "slip" {
            return Err(fail(
                header_line,
                format!("the header must be `quantity,slip,<load 1>,<load 2>,...` with two or more loads in N, not `{header}`"),
            ));
        }
        let mut loads = Vec::with_capacity(fields.len() - 2);
        for (column, field) in fields.iter().enumerate().skip(2) {
            let load = number(field)
                .map_err(|e| fail(header_line, format!("load in column {}: {e}", column + 1)))?;
            if load < 0.0 {
                return Err(fail(header_line, format!("load {load} N in column {} is negative", column + 1)));
            }
            if let Some(&previous) = loads.last() {
                if load <= previous {
                    return Err(fail(
                        header_line,
                        format!(
                            "loads must increase strictly: {load} N in column {} follows {previous} N",
                            column + 1
                        ),
                    ));
                }
            }
            loads.push(load);
        }
        let mut curves: [(Vec<f64>, Vec<Vec<f64>>, usize); 3] = Default::default();
        for (line, row) in rows {
            let fields: Vec<&str> = row.split(',').map(str::trim).collect();
            let quantity = QUANTITIES.iter().position(|q| *q == fields[0]).ok_or_else(|| {
                fail(
                    line,
                    format!("unknown quantity `{}` (expected one of {})", fields[0], QUANTITIES.join(", ")),
                )
            })?;
            if fields.len() != loads.len() + 2 {
                return Err(fail(
                    line,
                    format!(
                        "{} fields, the header announces {} (quantity, slip and {} loads)",
                        fields.len(),
                        loads.len() + 2,
                        loads.len()
                    ),
                ));
            }
            let parsed: Vec<f64> = fields[1..]
                .iter()
                .enumerate()
                .map(|(k, f)| number(f).map_err(|e| fail(line, format!("column {}: {e}", k + 2))))
                .collect::<Result<_, _>>()?;
            let (slips, values, previous_line) = &mut curves[quantity];
            if let Some(&previous) = slips.last() {
                if parsed[0] <= previous {
                    return Err(fail(
                        line,
                        format!(
                            "the slip axis of {} must increase strictly: {} follows {previous} (line {previous_line})",
                            QUANTITIES[quantity], parsed[0]
                        ),
                    ));
                }
                if !(parsed[0] - previous).is_finite() {
                    let step = format!("the slip step from {previous:e} to {:e} overflows", parsed[0]);
                    return Err(fail(line, step));
                }
            }
            slips.push(parsed[0]);
            values.push(parsed[1..].to_vec());
            *previous_line = line;
        }
        let curve = |(slips, values, _): (Vec<f64>, Vec<Vec<f64>>, usize), name: &str| match slips.len() {
            0 => Ok(None),
            1 => Err(format!("tire table {file}: {name} has one row; it needs two or more slip values")),
            _ => Ok(Some(SlipCurves::new(slips, values))),
        };
        let missing = |name: &str| format!("tire table {file}: no {name} rows");
        let [longitudinal, lateral, aligning] = curves;
        let longitudinal_force = curve(longitudinal, QUANTITIES[0])?.ok_or_else(|| missing(QUANTITIES[0]))?;
        let lateral_force = curve(lateral, QUANTITIES[1])?.ok_or_else(|| missing(QUANTITIES[1]))?;
        let aligning_moment = curve(aligning, QUANTITIES[2])?;
        Ok(LookupTable { loads, longitudinal_force, lateral_force, aligning_moment })
    }

    /// The shipped table, parsed per instance (a process-wide cache would outlive the unloaded library).
    pub fn shipped() -> Arc<LookupTable> {
        Arc::new(Self::parse(DEFAULT_TABLE_CSV, DEFAULT_TABLE_NAME).expect("the shipped table is valid"))
    }
}

/// A finite number, or why the text is not one.
fn number(text: &str) -> Result<f64, String> {
    let value: f64 = text.parse().map_err(|_| format!("`{text}` is not a number"))?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!("value `{text}` is not finite"))
    }
}

/// A tire whose forces come from a [`LookupTable`].
#[derive(Debug, Clone, PartialEq)]
pub struct LookupTire {
    pub table: Arc<LookupTable>,
    /// μ_ref [1] (> 0): friction coefficient of the road the table was measured on.
    pub reference_friction: f64,
    /// t_p [m]: trail for Mz = −t_p Fy when the table has no aligning moment.
    pub pneumatic_trail: f64,
}

impl Default for LookupTire {
    /// The shipped table on a road of μ_ref = 1, trail of the Table A3.1 tire (unused: the table has Mz).
    fn default() -> Self {
        LookupTire {
            table: LookupTable::shipped(),
            reference_friction: 1.0,
            pneumatic_trail: super::Linear::default().pneumatic_trail,
        }
    }
}

impl LookupTire {
    /// `curve` at `slip` on the slip axis scaled by the road friction, at the input's load: the
    /// value with the policy of the module docs, times the friction scale (0 on a road without friction).
    fn curve_value(&self, curve: &SlipCurves, slip: f64, input: &TireInput) -> f64 {
        let scale = input.friction / self.reference_friction;
        if scale <= 0.0 {
            return 0.0;
        }
        scale * curve.value(&self.table.loads, slip / scale, input.vertical_load)
    }
}

impl TireModel for LookupTire {
    fn contact_forces(&self, input: &TireInput) -> ContactForces {
        if input.friction / self.reference_friction <= 0.0 {
            return ContactForces::default();
        }
        let table = &*self.table;
        let curve = |c: &SlipCurves, slip: f64| self.curve_value(c, slip, input);
        let lateral = curve(&table.lateral_force, input.slip_angle);
        ContactForces {
            longitudinal: self.longitudinal_force(input),
            lateral,
            aligning_moment: match &table.aligning_moment {
                Some(c) => curve(c, input.slip_angle),
                None => trail_moment(self.pneumatic_trail, lateral),
            },
        }
    }

    fn longitudinal_force(&self, input: &TireInput) -> f64 {
        self.curve_value(&self.table.longitudinal_force, input.longitudinal_slip, input)
    }

    /// The tables' kinks in κ and α, on the slip axes scaled by the road friction as the forces are;
    /// the product changes sign where either does.
    fn kink_indicator(&self, input: &TireInput) -> f64 {
        let scale = input.friction / self.reference_friction;
        if scale <= 0.0 {
            return 1.0;
        }
        let table = &*self.table;
        let moment =
            table.aligning_moment.as_ref().map_or(1.0, |c| c.kink_indicator(input.slip_angle / scale));
        table.longitudinal_force.kink_indicator(input.longitudinal_slip / scale)
            * table.lateral_force.kink_indicator(input.slip_angle / scale)
            * moment
    }

    fn dependencies(&self) -> ForceDependencies {
        use TireQuantity::*;
        ForceDependencies {
            longitudinal: &[VerticalLoad, LongitudinalSlip, Friction],
            lateral: &[VerticalLoad, SlipAngle, Friction],
            aligning_moment: &[VerticalLoad, SlipAngle, Friction],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::*;
    use super::super::MagicFormula;
    use super::*;

    const SMALL: &str = "# test\nquantity,slip,1000,3000\nlateral_force,-0.1,100,300\nlateral_force,0.1,-100,-300\n\
                         longitudinal_force,-0.1,-50,-150\nlongitudinal_force,0,0,0\nlongitudinal_force,0.1,50,190\n";

    /// Node values exactly; linear between nodes along each axis; the clamping and load policy.
    #[test]
    fn exact_at_nodes_linear_between() {
        let tire = LookupTire {
            table: Arc::new(LookupTable::parse(SMALL, "small").unwrap()),
            ..LookupTire::default()
        };
        let f = |k: f64, a: f64, fz: f64| tire.contact_forces(&TireInput { vertical_load: fz, ..at(k, a) });
        assert_eq!(f(0.1, 0.0, 3000.0).longitudinal, 190.0);
        assert_eq!(f(-0.1, -0.1, 1000.0).lateral, 100.0);
        assert_eq!(f(0.05, 0.0, 2000.0).longitudinal, 0.5 * (25.0 + 95.0));
        assert!(relative(f(0.0, 0.05, 1500.0).lateral, -0.75 * 50.0 - 0.25 * 150.0) < 1e-14);
        assert_eq!(f(0.5, 0.0, 3000.0).longitudinal, 190.0, "held beyond the last slip node");
        assert_eq!(f(0.1, 0.0, 6000.0).longitudinal, 380.0, "proportional above the last load node");
        assert_eq!(f(0.1, 0.0, 500.0).longitudinal, 25.0, "proportional below the first load node");
        assert_eq!(f(0.1, 0.0, 0.0).longitudinal, 0.0);
        assert_eq!(
            f(0.0, 0.1, 1000.0).aligning_moment,
            -tire.pneumatic_trail * -100.0,
            "trail without Mz rows"
        );
        let wet = tire.contact_forces(&TireInput { friction: 0.5, vertical_load: 3000.0, ..at(0.05, 0.0) });
        assert_eq!(wet.longitudinal, 0.5 * 190.0, "similarity: slip 0.05/0.5 = 0.1 on the μ_ref curve");
    }

    /// The mu-slip table's 41 equally spaced nodes take the one-division path (`nodes` tests it).
    #[test]
    fn equally_spaced_slips_are_found_by_division() {
        let slips: Vec<f64> = (0..=40).map(|k| -1.0 + 0.05 * k as f64).collect();
        let curves = SlipCurves::new(slips.clone(), slips.iter().map(|&s| vec![s, 2.0 * s]).collect());
        assert!(curves.uniform_step.is_some());
        assert!(SlipCurves::new(vec![0.0, 0.1, 0.3], vec![vec![0.0]; 3]).uniform_step.is_none());
    }

    /// Every problem is named with file and line.
    #[test]
    fn bad_tables_are_explained() {
        let cases = [
            ("", "no header"),
            ("slip,1,2\n", "line 1: the header must be"),
            ("quantity,slip,1000,500\n", "line 1: loads must increase strictly"),
            ("quantity,slip,-5,1000\n", "load -5 N in column 3 is negative"),
            ("quantity,slip,1,2\nlateral_force,0,1\n", "line 2: 3 fields"),
            ("quantity,slip,1,2\nlateral_force,0,1,x\n", "line 2: column 4: `x` is not a number"),
            ("quantity,slip,1,2\nlateral_force,0,1,NaN\n", "line 2: column 4: value `NaN` is not finite"),
            (
                "quantity,slip,1,2\nlateral_force,0,1,2\nlateral_force,0,1,2\n",
                "line 3: the slip axis of lateral_force must increase strictly: 0 follows 0 (line 2)",
            ),
            ("quantity,slip,1,2\nside_force,0,1,2\n", "line 2: unknown quantity `side_force`"),
            ("quantity,slip,1,2\nlateral_force,0,1,2\nlateral_force,1,1,2\n", "no longitudinal_force rows"),
            ("quantity,slip,1,2\nlongitudinal_force,0,1,2\n", "longitudinal_force has one row"),
            (
                "quantity,slip,1,2\nlateral_force,-1e308,1,2\nlateral_force,1e308,1,2\n",
                "line 3: the slip step from -1e308 to 1e308 overflows",
            ),
        ];
        for (text, expected) in cases {
            let error = LookupTable::parse(text, "bad.csv").unwrap_err();
            assert!(
                error.starts_with("tire table bad.csv") && error.contains(expected),
                "{error:?} lacks {expected:?}"
            );
        }
        let missing = LookupTable::read(Path::new("/nonexistent/table.csv")).unwrap_err();
        assert!(missing.contains("/nonexistent/table.csv cannot be read"), "{missing}");
    }

    /// The shipped table is the odd part (F(s) − F(−s))/2 of the Table A3.1 Magic Formula at pure slip
    /// and γ = 0, rounded to 0.1 N (forces) and 0.001 N m (moment): every node within half a unit.
    #[test]
    fn shipped_table_is_the_odd_part_of_table_a3_1() {
        let table = LookupTable::shipped();
        let mf = MagicFormula::table_a3_1();
        let odd = |k: f64, a: f64, fz: f64| {
            let f = |s: f64| mf.contact_forces(&TireInput { vertical_load: fz, ..at(k * s, a * s) });
            let (p, n) = (f(1.0), f(-1.0));
            [
                (p.longitudinal - n.longitudinal) / 2.0,
                (p.lateral - n.lateral) / 2.0,
                (p.aligning_moment - n.aligning_moment) / 2.0,
            ]
        };
        let mz = table.aligning_moment.as_ref().expect("the shipped table has Mz");
        for (j, &fz) in table.loads.iter().enumerate() {
            for (i, &k) in table.longitudinal_force.slips.iter().enumerate() {
                assert!((table.longitudinal_force.values[i][j] - odd(k, 0.0, fz)[0]).abs() <= 0.05 + 1e-9);
            }
            for (i, &a) in table.lateral_force.slips.iter().enumerate() {
                assert!((table.lateral_force.values[i][j] - odd(0.0, a, fz)[1]).abs() <= 0.05 + 1e-9);
                assert!((mz.values[i][j] - odd(0.0, a, fz)[2]).abs() <= 0.0005 + 1e-9);
            }
        }
    }

    /// Writes src/tire/data/tire_table.csv, the table `shipped_table_is_the_odd_part_of_table_a3_1` checks:
    /// `cargo test --lib write_shipped_table -- --ignored`.
    #[test]
    #[ignore]
    fn write_shipped_table() {
        use std::fmt::Write;
        let mf = MagicFormula::table_a3_1();
        let loads = [2000.0, 4000.0, 6000.0, 8000.0];
        let odd = |input: TireInput, part: fn(&ContactForces) -> f64| {
            let mirrored = TireInput {
                longitudinal_slip: -input.longitudinal_slip,
                slip_angle: -input.slip_angle,
                ..input
            };
            (part(&mf.contact_forces(&input)) - part(&mf.contact_forces(&mirrored))) / 2.0
        };
        let mut text = String::from(
            "# vdfmu tire table: the odd part (F(s) - F(-s))/2 of the Magic Formula with Pacejka's Table A3.1\n\
             # coefficients (205/60R15 91V, 2.2 bar; reference sheet section 8.5) at pure slip and zero camber,\n\
             # on a road of friction 1. ISO signs: Fy < 0 and Mz > 0 for a positive slip angle.\n\
             # Units: loads N; longitudinal_force N against longitudinal slip [1]; lateral_force N and\n\
             # aligning_moment N.m against slip angle [rad]. Written by src/tire/lookup.rs write_shipped_table.\n\
             quantity,slip,2000,4000,6000,8000\n",
        );
        let kappas = [0.01, 0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.16, 0.2, 0.25, 0.3, 0.4, 0.6, 0.8, 1.0];
        let mut signed: Vec<f64> = kappas.iter().rev().map(|k| -k).chain([0.0]).chain(kappas).collect();
        signed.dedup();
        type Part = fn(&ContactForces) -> f64;
        let rows: [(&str, Vec<f64>, Part, usize); 3] = [
            ("longitudinal_force", signed, |f| f.longitudinal, 1),
            ("lateral_force", (-18..=18).map(|i| f64::from(i) / 50.0).collect(), |f| f.lateral, 1),
            ("aligning_moment", (-18..=18).map(|i| f64::from(i) / 50.0).collect(), |f| f.aligning_moment, 3),
        ];
        for (name, slips, part, decimals) in rows {
            for s in slips {
                write!(text, "{name},{s}").unwrap();
                for fz in loads {
                    let input = if name == "longitudinal_force" { at(s, 0.0) } else { at(0.0, s) };
                    let value = odd(TireInput { vertical_load: fz, ..input }, part);
                    let value = if value.abs() < 0.5 * 10f64.powi(-(decimals as i32)) { 0.0 } else { value };
                    write!(text, ",{value:.decimals$}").unwrap();
                }
                text.push('\n');
            }
        }
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/tire/data/tire_table.csv");
        std::fs::write(path, text).unwrap();
    }

    /// The shipped table is odd-symmetric, so the lookup tire is: zero at zero slip, odd in α and κ.
    #[test]
    fn shipped_table_is_symmetric() {
        assert_symmetric(&LookupTire::default());
    }

    /// Bilinear error bound (sheet §8.7): interpolating a smooth f on a grid of spacings hs, hl errs by at
    /// most (hs² max|f_ss| + hl² max|f_ll|)/8 per cell. Checked for the lateral force of a smooth (odd,
    /// shift-free) Table A3.1 Magic Formula on the shipped grid, second derivatives from differences on a
    /// 40 × 40 sub-grid of each cell.
    #[test]
    fn bilinear_error_bound() {
        let mut mf = MagicFormula::table_a3_1();
        let c = &mut mf.coefficients;
        (c.p_hy1, c.p_hy2, c.p_vy1, c.p_vy2, c.p_ey3) = (0.0, 0.0, 0.0, 0.0, 0.0);
        let exact =
            |a: f64, fz: f64| mf.contact_forces(&TireInput { vertical_load: fz, ..at(0.0, a) }).lateral;
        let shipped = LookupTable::shipped();
        let (slips, loads) = (&shipped.lateral_force.slips, &shipped.loads);
        let values = slips.iter().map(|&a| loads.iter().map(|&fz| exact(a, fz)).collect()).collect();
        let curves = SlipCurves::new(slips.clone(), values);
        let n = 40;
        for i in 0..slips.len() - 1 {
            for j in 0..loads.len() - 1 {
                let (hs, hl) = (slips[i + 1] - slips[i], loads[j + 1] - loads[j]);
                let point = |p: usize, q: usize| {
                    (slips[i] + hs * p as f64 / n as f64, loads[j] + hl * q as f64 / n as f64)
                };
                let (ds, dl) = (hs / n as f64, hl / n as f64);
                let (mut fss, mut fll, mut error) = (0.0f64, 0.0f64, 0.0f64);
                for p in 0..=n {
                    for q in 0..=n {
                        let (a, fz) = point(p, q);
                        fss = fss.max(
                            ((exact(a + ds, fz) - 2.0 * exact(a, fz) + exact(a - ds, fz)) / (ds * ds)).abs(),
                        );
                        fll = fll.max(
                            ((exact(a, fz + dl) - 2.0 * exact(a, fz) + exact(a, fz - dl)) / (dl * dl)).abs(),
                        );
                        error = error.max((curves.value(loads, a, fz) - exact(a, fz)).abs());
                    }
                }
                let bound = (hs * hs * fss + hl * hl * fll) / 8.0;
                assert!(error <= bound + 1e-9, "cell ({i}, {j}): error {error} > bound {bound}");
            }
        }
    }
}
