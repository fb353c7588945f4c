//! Lookup tables read from CSV files whose cells carry their units, and linear interpolation.
//!
//! **File format** (`#` starts a comment line, blank lines are ignored, cells are separated by commas):
//!
//! - A *column table* has a header row `name [unit],name [unit],...` and one row of numbers per
//!   breakpoint; the first column is the axis and increases strictly.
//! - A *map* (a table over two axes) has the value's name and unit in its top-left cell, the column
//!   axis in the rest of the header row and the row axis in the first column, every breakpoint with
//!   its unit: `engine_torque [lbf.ft],800 [rpm],1200 [rpm],...` then `20 [%],215,117,...`.
//!
//! Values are converted to SI when read ([`to_si`]), so a table may be written in the units of its
//! source (the MathWorks data are in lbf·ft, rpm and mph) or in SI.
//!
//! **Between and beyond the breakpoints:** linear interpolation inside, linear extrapolation from the
//! first or last interval outside (Simulink's default for lookup tables and the policy of the zlscheck
//! port of the automatic-transmission benchmark, github.com/ismailbennani/zlscheck, `common/interp.ml`).

use crate::nodes;
use crate::units::{MILE_PER_HOUR, POUND_FORCE_FOOT, RPM};
use std::cell::Cell;

/// The factor that converts a value in `unit` to SI, if the unit is known.
pub fn to_si(unit: &str) -> Option<f64> {
    Some(match unit {
        "1" | "rad/s" | "N.m" | "m/s" | "(rad/s)/sqrt(N.m)" => 1.0,
        "%" => 0.01,
        "rpm" => RPM,
        "lbf.ft" => POUND_FORCE_FOOT,
        "mph" => MILE_PER_HOUR,
        "km/h" => 1.0 / 3.6,
        "rpm/sqrt(lbf.ft)" => RPM / POUND_FORCE_FOOT.sqrt(),
        _ => return None,
    })
}

/// A piecewise-linear function y(x) through its breakpoints, extrapolated linearly beyond them.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table1d {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
}

/// A function z(x, y) on a grid, bilinear inside, extrapolated linearly beyond the grid.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table2d {
    /// Row axis.
    pub x: Vec<f64>,
    /// Column axis.
    pub y: Vec<f64>,
    /// `z[i][j]` at (x[i], y[j]).
    pub z: Vec<Vec<f64>>,
}

/// Where a value lies on an axis: the interval i (axis[i] <= v < axis[i + 1], clamped to the first and
/// last interval) and the weight of its right end, < 0 or > 1 outside the axis (linear
/// extrapolation). Columns over one axis share one location.
#[derive(Debug, Clone, Copy)]
pub struct Location {
    interval: usize,
    weight: f64,
}

impl Location {
    pub fn on(axis: &[f64], v: f64) -> Self {
        Self::in_interval(axis, v, nodes::interval(axis, v))
    }

    /// [`Self::on`], looked for first in the interval `hint` holds ([`nodes::interval_near`]).
    pub fn near(axis: &[f64], v: f64, hint: &Cell<usize>) -> Self {
        Self::in_interval(axis, v, nodes::interval_near(axis, v, hint))
    }

    fn in_interval(axis: &[f64], v: f64, i: usize) -> Self {
        Location { interval: i, weight: (v - axis[i]) / (axis[i + 1] - axis[i]) }
    }

    /// The value at this location of `values`, one per node of the axis.
    pub fn of(self, values: &[f64]) -> f64 {
        let i = self.interval;
        values[i] + self.weight * (values[i + 1] - values[i])
    }
}

impl Table1d {
    pub fn eval(&self, x: f64) -> f64 {
        Location::on(&self.x, x).of(&self.y)
    }
}

impl Table2d {
    pub fn eval(&self, x: f64, y: f64) -> f64 {
        self.eval_at(self.row(x), Location::on(&self.y, y))
    }

    /// Where `x` lies on the row axis: located once for many [`Self::eval_in_row`] while x is held.
    pub fn row(&self, x: f64) -> Location {
        Location::on(&self.x, x)
    }

    /// The value at the row location `row` and column value `y`, with the column looked for first
    /// in the interval `column_hint` holds ([`Location::near`]).
    pub fn eval_in_row(&self, row: Location, y: f64, column_hint: &Cell<usize>) -> f64 {
        self.eval_at(row, Location::near(&self.y, y, column_hint))
    }

    /// The value at the row and column locations `row` and `column` (of this table's axes).
    fn eval_at(&self, row: Location, column: Location) -> f64 {
        let (low, high) = (column.of(&self.z[row.interval]), column.of(&self.z[row.interval + 1]));
        low + row.weight * (high - low)
    }
}

/// A CSV file in the format of the module docs, with its name for error messages.
struct Csv<'a> {
    name: &'a str,
    /// (line number, cells) of every line that is not blank or a comment.
    rows: Vec<(usize, Vec<&'a str>)>,
}

impl<'a> Csv<'a> {
    fn new(name: &'a str, text: &'a str) -> Result<Self, String> {
        let rows: Vec<(usize, Vec<&str>)> = text
            .lines()
            .enumerate()
            .map(|(i, line)| (i + 1, line.trim()))
            .filter(|(_, line)| !line.is_empty() && !line.starts_with('#'))
            .map(|(n, line)| (n, line.split(',').map(str::trim).collect()))
            .collect();
        if rows.len() < 3 {
            return Err(format!("{name}: needs a header line and at least two rows of numbers"));
        }
        Ok(Csv { name, rows })
    }

    fn error(&self, line: usize, what: impl std::fmt::Display) -> String {
        format!("{}: line {line}: {what}", self.name)
    }

    /// Splits `text [unit]` into the text and the SI factor of the unit.
    fn tagged(&self, line: usize, cell: &'a str) -> Result<(&'a str, f64), String> {
        let (text, unit) = cell.strip_suffix(']').and_then(|c| c.split_once('[')).ok_or_else(|| {
            self.error(line, format!("`{cell}` needs a unit in brackets, e.g. `800 [rpm]`"))
        })?;
        let factor = to_si(unit.trim()).ok_or_else(|| self.error(line, format!("unknown unit `{unit}`")))?;
        Ok((text.trim(), factor))
    }

    /// The number in `text` times the SI `factor`; refused unless finite (also after conversion).
    fn number(&self, line: usize, text: &str, factor: f64) -> Result<f64, String> {
        text.parse::<f64>()
            .ok()
            .map(|v| v * factor)
            .filter(|v| v.is_finite())
            .ok_or_else(|| self.error(line, format!("`{text}` is not a finite number (in SI)")))
    }

    /// A breakpoint cell `800 [rpm]` in SI.
    fn breakpoint(&self, line: usize, cell: &'a str) -> Result<f64, String> {
        let (text, factor) = self.tagged(line, cell)?;
        self.number(line, text, factor)
    }

    /// Strictly increasing, with every interval finite (interpolation divides by it).
    fn increasing(&self, line: usize, what: &str, axis: &[f64]) -> Result<(), String> {
        match axis.windows(2).position(|w| !(w[1] > w[0] && (w[1] - w[0]).is_finite())) {
            Some(k) => Err(self.error(line, format!("{what} must increase strictly (breakpoint {})", k + 2))),
            None => Ok(()),
        }
    }

    /// The columns of a column table with exactly the header names `names`, converted to SI.
    fn columns(&self, names: &[&str]) -> Result<Vec<Vec<f64>>, String> {
        let (line, header) = &self.rows[0];
        let expected = || names.iter().map(|n| format!("{n} [unit]")).collect::<Vec<_>>().join(",");
        if header.len() != names.len() {
            return Err(self.error(*line, format!("the header must be `{}`", expected())));
        }
        let mut factors = Vec::with_capacity(names.len());
        for (cell, name) in header.iter().zip(names) {
            let (text, factor) = self.tagged(*line, cell)?;
            if text != *name {
                return Err(
                    self.error(*line, format!("column `{text}` should be `{name}`: `{}`", expected()))
                );
            }
            factors.push(factor);
        }
        let mut columns = vec![Vec::with_capacity(self.rows.len() - 1); names.len()];
        for (line, cells) in &self.rows[1..] {
            if cells.len() != names.len() {
                return Err(
                    self.error(*line, format!("{} cells, the header has {}", cells.len(), names.len()))
                );
            }
            for ((column, cell), factor) in columns.iter_mut().zip(cells).zip(&factors) {
                column.push(self.number(*line, cell, *factor)?);
            }
        }
        self.increasing(self.rows[1].0, names[0], &columns[0])?;
        Ok(columns)
    }

    /// A map whose top-left cell is `name [unit]`, converted to SI.
    fn map(&self, name: &str) -> Result<Table2d, String> {
        let (line, header) = &self.rows[0];
        let (text, factor) = self.tagged(*line, header[0])?;
        if text != name {
            return Err(self
                .error(*line, format!("the top-left cell should be `{name} [unit]`, not `{}`", header[0])));
        }
        let y = header[1..].iter().map(|c| self.breakpoint(*line, c)).collect::<Result<Vec<_>, _>>()?;
        if y.len() < 2 {
            return Err(self.error(*line, "the header needs at least two column breakpoints"));
        }
        self.increasing(*line, "the column breakpoints", &y)?;
        let (mut x, mut z) = (Vec::new(), Vec::new());
        for (line, cells) in &self.rows[1..] {
            if cells.len() != y.len() + 1 {
                return Err(
                    self.error(*line, format!("{} cells, the header has {}", cells.len(), y.len() + 1))
                );
            }
            x.push(self.breakpoint(*line, cells[0])?);
            z.push(
                cells[1..]
                    .iter()
                    .map(|c| self.number(*line, c, factor))
                    .collect::<Result<Vec<_>, String>>()?,
            );
        }
        self.increasing(self.rows[1].0, "the row breakpoints", &x)?;
        Ok(Table2d { x, y, z })
    }
}

/// Reads a column table with the header names `names`; returns its columns in SI.
pub fn read_columns(file: &str, text: &str, names: &[&str]) -> Result<Vec<Vec<f64>>, String> {
    Csv::new(file, text)?.columns(names)
}

/// Reads a map whose values are `name`, in SI.
pub fn read_map(file: &str, text: &str, name: &str) -> Result<Table2d, String> {
    Csv::new(file, text)?.map(name)
}

/// Column `k` of a column table as a function of its first column.
pub fn column(columns: &[Vec<f64>], k: usize) -> Table1d {
    Table1d { x: columns[0].clone(), y: columns[k].clone() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_inside_and_extrapolates_linearly_outside() {
        let t = Table1d { x: vec![0.0, 1.0, 3.0], y: vec![0.0, 2.0, 3.0] };
        assert_eq!(t.eval(0.5), 1.0);
        assert_eq!(t.eval(1.0), 2.0);
        assert_eq!(t.eval(2.0), 2.5);
        assert_eq!(t.eval(-1.0), -2.0);
        assert_eq!(t.eval(5.0), 4.0);
        let m = Table2d { x: vec![0.0, 1.0], y: vec![0.0, 2.0], z: vec![vec![0.0, 2.0], vec![1.0, 5.0]] };
        assert_eq!(m.eval(0.5, 1.0), 0.5 * (1.0 + 3.0));
        assert_eq!(m.eval(2.0, 0.0), 2.0);
    }

    #[test]
    fn reads_units_and_names_the_line_of_a_mistake() {
        let text = "# comment\nspeed_ratio [1],torque [lbf.ft]\n0,1\n\n0.5,2\n";
        let columns = read_columns("t.csv", text, &["speed_ratio", "torque"]).unwrap();
        assert_eq!(columns[1], vec![POUND_FORCE_FOOT, 2.0 * POUND_FORCE_FOOT]);
        let map = read_map("m.csv", "z [N.m],1 [rpm],2 [rpm]\n0 [%],1,2\n100 [%],3,4\n", "z").unwrap();
        assert_eq!((map.x[1], map.y[1]), (1.0, 2.0 * RPM));
        let bad =
            read_columns("t.csv", "speed_ratio [1],torque [lbf.ft]\n0,1\n0,x\n", &["speed_ratio", "torque"]);
        assert_eq!(bad.unwrap_err(), "t.csv: line 3: `x` is not a finite number (in SI)");
        let unordered = read_columns("t.csv", "a [1],b [1]\n1,1\n0,1\n", &["a", "b"]);
        assert!(unordered.unwrap_err().contains("must increase strictly"));
        assert!(read_columns("t.csv", "a [furlong],b [1]\n1,1\n2,1\n", &["a", "b"])
            .unwrap_err()
            .contains("unknown unit"));
    }

    /// Malformed files are refused with the reason, never accepted or panicking: empty, one row, NaN
    /// or infinite cells, a value that overflows when converted to SI, a repeated or falling
    /// breakpoint, an axis interval that overflows, a map without rows or with ragged rows.
    #[test]
    fn malformed_tables_are_refused() {
        let names = ["a", "b"];
        let columns = |text: &str| read_columns("t.csv", text, &names).unwrap_err();
        let map = |text: &str| read_map("m.csv", text, "z").unwrap_err();
        assert!(columns("").contains("needs a header line"));
        assert!(columns("a [1],b [1]\n1,1\n").contains("needs a header line"));
        assert!(columns("a [1],b [1]\n0,NaN\n1,1\n").contains("not a finite number"));
        assert!(columns("a [1],b [1]\n0,inf\n1,1\n").contains("not a finite number"));
        assert!(read_columns("t.csv", "a [1],b [lbf.ft]\n0,1.5e308\n1,1\n", &names)
            .unwrap_err()
            .contains("not a finite number (in SI)"));
        assert!(columns("a [1],b [1]\n0,1\n0,1\n").contains("must increase strictly"));
        assert!(columns("a [1],b [1]\n-1.5e308,1\n1.5e308,1\n").contains("must increase strictly"));
        assert!(columns("a [1],b [1]\n0,1\n1\n").contains("cells"));
        assert!(map("z [1],1 [1]\n0 [1],1\n1 [1],2\n").contains("two column breakpoints"));
        assert!(map("z [1],1 [1],2 [1]\n0 [1],1,2\n1 [1],2\n").contains("cells"));
        assert!(map("z [1],1 [1],2 [1]\n1 [1],1,2\n0 [1],2,3\n").contains("must increase strictly"));
        assert!(map("z [1],1 [1],2 [1]\n0 [1],1,NaN\n1 [1],2,3\n").contains("not a finite number"));
    }
}
