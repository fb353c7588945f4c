//! sin and cos of an angle input such as a road grade: held over a communication step, so the many
//! right-hand-side evaluations of a step share one computation.

use std::cell::Cell;

/// The last angle [rad] asked for, with its sine and cosine.
#[derive(Debug, Clone, Default)]
pub struct HeldSinCos {
    last: Cell<Option<(f64, f64, f64)>>,
}

impl HeldSinCos {
    /// (sin, cos) of `angle` [rad], computed again only when the angle changed.
    pub fn of(&self, angle: f64) -> (f64, f64) {
        match self.last.get() {
            Some((last, sin, cos)) if last.to_bits() == angle.to_bits() => (sin, cos),
            _ => {
                let (sin, cos) = angle.sin_cos();
                self.last.set(Some((angle, sin, cos)));
                (sin, cos)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn follows_the_angle() {
        let held = HeldSinCos::default();
        for angle in [0.0, 0.1, 0.1, -0.3, 0.0] {
            assert_eq!(held.of(angle), angle.sin_cos());
        }
    }
}
