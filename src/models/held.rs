//! Values that depend only on inputs and parameters held over a communication step (a road grade,
//! steer angles): computed once per change, so the many right-hand-side evaluations of a step share
//! one computation of their transcendental functions.

use std::cell::Cell;

/// The last arguments asked for (compared bit for bit) and the value computed from them. Two
/// cells, so that a hit reads the key and copies the value once, and the key is compared in line
/// (an array `==` of a few words becomes a memcmp call).
#[derive(Debug, Clone)]
pub struct Held<const N: usize, V: Copy> {
    key: Cell<Option<[u64; N]>>,
    value: Cell<Option<V>>,
}

impl<const N: usize, V: Copy> Default for Held<N, V> {
    fn default() -> Self {
        Held { key: Cell::new(None), value: Cell::new(None) }
    }
}

impl<const N: usize, V: Copy> Held<N, V> {
    /// `compute(args)`, computed again only when an argument changed.
    pub fn of(&self, args: [f64; N], compute: impl FnOnce([f64; N]) -> V) -> V {
        let key = args.map(f64::to_bits);
        let same = self.key.get().is_some_and(|last| last.iter().zip(&key).all(|(a, b)| a == b));
        if let Some(value) = self.value.get().filter(|_| same) {
            return value;
        }
        let value = compute(args);
        self.key.set(Some(key));
        self.value.set(Some(value));
        value
    }
}

/// (sin, cos) of an angle [rad].
pub type HeldSinCos = Held<1, (f64, f64)>;

impl HeldSinCos {
    /// (sin, cos) of `angle` [rad].
    pub fn sin_cos(&self, angle: f64) -> (f64, f64) {
        self.of([angle], |[angle]| angle.sin_cos())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn follows_the_arguments() {
        let held = HeldSinCos::default();
        for angle in [0.0, 0.1, 0.1, -0.3, 0.0, -0.0] {
            assert_eq!(held.sin_cos(angle), angle.sin_cos());
        }
        let sum = Held::<2, f64>::default();
        for (a, b) in [(1.0, 2.0), (1.0, 2.0), (1.0, 3.0), (0.5, 3.0)] {
            assert_eq!(sum.of([a, b], |[a, b]| a + b), a + b);
        }
    }
}
