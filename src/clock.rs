//! Time as the FMU sees it: one rule for "the same instant", and clocks counted in integer ticks.
//!
//! Masters pass communication points that differ from the instants the model knows (a kink of the
//! test road, a sample instant) by a few ulps, depending on how they add up their steps: fmpy
//! multiplies, the FMUComplianceChecker accumulates (40.00000000000065 instead of 40). A time within
//! [`resolution`] of an instant *is* that instant, so discrete decisions and the side of a kink an
//! output is read on do not depend on the master's rounding.

/// Relative time resolution: instants closer than this (times max(1 s, |t|)) are the same instant.
pub const RELATIVE_RESOLUTION: f64 = 1e-12;

/// The time resolution at `t` [s]: 1e-12 s up to t = 1 s, 1e-12 |t| beyond.
pub fn resolution(t: f64) -> f64 {
    RELATIVE_RESOLUTION * t.abs().max(1.0)
}

/// Whether `a` and `b` are the same instant (or the same point on a distance axis, same rule).
/// An infinite time ("no breakpoint") is no instant: the tolerance stays finite, so no finite time
/// is the same instant as it. NaN is the same instant as nothing.
pub fn same_instant(a: f64, b: f64) -> bool {
    (a - b).abs() <= RELATIVE_RESOLUTION * scale(a, b)
}

/// max(|a|, |b|, 1), at most f64::MAX: the size relative tolerances of two times scale with.
/// Comparisons rather than f64::max, on the path of every substep: a NaN may give any finite scale,
/// as the difference it makes fails every comparison with it anyway.
pub fn scale(a: f64, b: f64) -> f64 {
    let (a_size, b_size) = (a.abs(), b.abs());
    let larger = if a_size > b_size { a_size } else { b_size };
    if larger > 1.0 {
        larger.min(f64::MAX)
    } else {
        1.0
    }
}

/// The next f64 above `t`, as `f64::next_up`: where the integrator and the outputs read a right
/// limit. For +0 and positive finite times, nearly every call, it is the next bit pattern, one
/// addition instead of the general case's branches.
#[inline(always)]
pub fn just_after(t: f64) -> f64 {
    let bits = t.to_bits();
    if bits < f64::INFINITY.to_bits() {
        f64::from_bits(bits + 1)
    } else {
        t.next_up()
    }
}

/// The next f64 below `t`, as `f64::next_down`: where an integration stage reads a left limit.
/// For positive times up to infinity it is the previous bit pattern.
#[inline(always)]
pub fn just_before(t: f64) -> f64 {
    let bits = t.to_bits();
    if bits.wrapping_sub(1) < f64::INFINITY.to_bits() {
        f64::from_bits(bits - 1)
    } else {
        t.next_down()
    }
}

/// A clock ticking at `origin + k period`, k an integer: tick times are computed from the count,
/// never accumulated, so every master's grid meets the same ticks exactly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    pub origin: f64,
    pub period: f64,
}

impl Clock {
    /// Time of tick `k` [s].
    pub fn tick(&self, k: i64) -> f64 {
        self.origin + k as f64 * self.period
    }

    /// The number of the last tick at or before `t` (a tick within the resolution counts as reached).
    pub fn count(&self, t: f64) -> i64 {
        // Truncation, not floor (a libm call on baseline x86_64, on the path of every step): for a
        // negative quotient it is one too high, which the check below corrects like any rounding.
        let mut k = ((t - self.origin) / self.period) as i64;
        if same_instant(self.tick(k + 1), t) || self.tick(k + 1) < t {
            k += 1;
        } else if self.tick(k) > t && !same_instant(self.tick(k), t) {
            k -= 1;
        }
        k
    }

    /// The first tick after `t`, not the same instant as `t` [s].
    pub fn next_after(&self, t: f64) -> f64 {
        self.tick(self.count(t) + 1)
    }

    /// Whether `t` is a tick (within the resolution).
    pub fn is_tick(&self, t: f64) -> bool {
        same_instant(self.tick(self.count(t)), t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accumulated_time_is_the_same_instant() {
        let accumulated = (0..4000).fold(0.0, |t: f64, _| t + 0.01);
        assert_ne!(accumulated, 40.0);
        assert!(same_instant(accumulated, 40.0));
        assert!(!same_instant(40.0 + 1e-9, 40.0));
    }

    /// "No breakpoint" is f64::INFINITY: it must not be the same instant as any time.
    #[test]
    fn infinity_and_nan_are_no_instant() {
        for t in [0.0, 1.0, 1e300, f64::MAX, f64::INFINITY] {
            assert!(!same_instant(t, f64::INFINITY) && !same_instant(f64::INFINITY, t), "{t}");
            assert!(!same_instant(t, f64::NAN) && !same_instant(f64::NAN, t), "{t}");
        }
        assert!(same_instant(f64::MAX, f64::MAX) && same_instant(-1e300, -1e300 * (1.0 + 1e-13)));
    }

    /// The fast paths agree with the standard library everywhere, signs, zeros, subnormals,
    /// the ends of the range and NaN included.
    #[test]
    fn just_after_and_before_are_next_up_and_down() {
        let specials =
            [0.0, f64::MIN_POSITIVE, 5e-324, 1e-300, 0.5, 1.0, 0.7, 1e300, f64::MAX, f64::INFINITY];
        let times = specials.iter().flat_map(|&t| [t, -t]).chain([f64::NAN, -f64::NAN]);
        for t in times.chain((0..2000).map(|i| i as f64 * 1e-3)) {
            assert_eq!(just_after(t).to_bits(), t.next_up().to_bits(), "{t:e}");
            assert_eq!(just_before(t).to_bits(), t.next_down().to_bits(), "{t:e}");
        }
    }

    #[test]
    fn ticks_are_counted_not_accumulated() {
        let clock = Clock { origin: 0.0, period: 1e-3 };
        assert_eq!(clock.count(0.0), 0);
        assert_eq!(clock.count(0.7), 700);
        assert_eq!(clock.count(0.7f64.next_down()), 700);
        assert_eq!(clock.count(0.7f64.next_up()), 700);
        assert_eq!(clock.count(0.7005), 700);
        assert_eq!(clock.next_after(0.7f64.next_down()), clock.tick(701));
        assert_eq!(clock.next_after(0.7005), clock.tick(701));
        assert!(clock.is_tick(0.1 + 0.2) && !clock.is_tick(0.3005));
        let shifted = Clock { origin: 2.5, period: 0.01 };
        assert_eq!(shifted.count(2.0), -50);
        assert_eq!(shifted.next_after(2.5), shifted.tick(1));
    }
}
