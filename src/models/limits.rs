//! A state held at a limit, as a discrete mode: an integrator that stops at a bound (the brake
//! pressure at 0 and at the driver's pressure, the engine speed at its idle and rev limits). While
//! free it integrates; from the instant it reaches a bound with its rate pushing beyond it, it is held
//! there (rate 0) until the rate turns back. The right-hand side stays smooth inside a step, and the
//! switches are state events of one indicator.

/// Which bound `value` is held at, after clamping it into [`lower`, `upper`]: 1 the upper, -1 the
/// lower, 0 free; `rate` is the rate the integrator would have (its sign is what matters).
pub fn held_limit(value: &mut f64, lower: f64, upper: f64, rate: f64) -> i32 {
    *value = value.min(upper).max(lower);
    if *value >= upper && rate > 0.0 {
        1
    } else if *value <= lower && rate < 0.0 {
        -1
    } else {
        0
    }
}

/// The event indicator of the mode `limit`: while free it reaches 0 with `value` at a bound; while
/// held it is the rate in the direction that holds it there, which reaches 0 as the rate turns back.
pub fn limit_indicator(limit: i32, value: f64, lower: f64, upper: f64, rate: f64) -> f64 {
    match limit {
        0 => (upper - value).min(value - lower),
        held => f64::from(held) * rate,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Held at the bound it reached while the rate pushes beyond it; the indicator follows.
    #[test]
    fn held_while_pushing_beyond() {
        let mut value = 12.0;
        assert_eq!(held_limit(&mut value, 0.0, 10.0, 3.0), 1);
        assert_eq!(value, 10.0);
        assert_eq!(limit_indicator(1, value, 0.0, 10.0, 3.0), 3.0);
        assert!(limit_indicator(1, value, 0.0, 10.0, -1.0) < 0.0, "the rate turns back");
        let mut value = 0.0;
        assert_eq!(held_limit(&mut value, 0.0, 10.0, -2.0), -1);
        assert!(limit_indicator(-1, value, 0.0, 10.0, 1.0) < 0.0);
        let mut value = 10.0;
        assert_eq!(held_limit(&mut value, 0.0, 10.0, -2.0), 0, "leaving the bound");
        assert_eq!(limit_indicator(0, 4.0, 0.0, 10.0, 1.0), 4.0);
    }
}
