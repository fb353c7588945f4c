//! The arctangent, sine and cosine of the models' inner loops (the Magic Formula, slip angles, sine
//! roads), in plain Rust. A Magic Formula evaluation takes a dozen of each, and glibc's calls cost 50
//! to 120 instructions apiece (callgrind). These cost about 45 (arctangent) and 65 (sine and cosine
//! together) as calls, less where inlined with one of the pair unused; they agree with glibc to
//! within 1 ulp (tested below) and give the same bits on every platform, whatever libm the binary
//! links (but for the few arguments handed on to it: |x| > 64 rad, NaN, ±∞).
//!
//! The reductions are textbook ones (J.-M. Muller, *Elementary Functions: Algorithms and
//! Implementation*): the arctangent from a table of atan(k/16) and the addition formula, the sine and
//! cosine from the nearest multiple of π/2 with Cody and Waite's two-part constant. The series on the
//! reduced arguments are Taylor's, truncated where the next term is below 2^-56 of the result.

use std::f64::consts::FRAC_PI_2;

/// atan(k/16), k = 0..=16, as the correctly rounded value and the rest below its last bit (from a
/// 60-digit series): the rest keeps the reduction's cancellation (atan(1/16) + u with u ≈ −1/32)
/// from doubling the rounding of the table.
const ATAN_OF_SIXTEENTHS: [(f64, f64); 17] = [
    (0.0, 0.0),
    (0.06241880999595735, -1.5490756308295046e-18),
    (0.12435499454676144, -3.1253241424539383e-18),
    (0.18534794999569476, 4.180692268843079e-18),
    (0.24497866312686414, 1.0698755618734451e-17),
    (0.3028848683749714, -1.1010827903001369e-17),
    (0.35877067027057225, -2.4623815582638635e-17),
    (0.4124104415973873, -1.587652227770689e-17),
    (0.4636476090008061, 2.2698777452961687e-17),
    (0.5123894603107377, -2.5462781472855804e-17),
    (0.5585993153435624, -5.4556305485916264e-18),
    (0.6022873461349642, 2.950430737228402e-17),
    (0.6435011087932844, 1.5834785051444286e-17),
    (0.6823165548747481, 6.943223671560008e-18),
    (0.7188299996216245, -2.1478388444456983e-17),
    (0.7531512809621944, -2.4256934659182068e-17),
    (std::f64::consts::FRAC_PI_4, 3.061616997868383e-17),
];

/// π/2 − FRAC_PI_2: the part of π/2 that FRAC_PI_2 rounds away.
const FRAC_PI_2_LOW: f64 = 6.123233995736766e-17;

/// 1.5 · 2^52: adding it rounds a double of magnitude below 2^51 to an integer, which then sits in
/// the low bits of the sum (two's complement for negative integers).
const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// The nearest integer to `x` (|x| < 2^51) as a double, and its low bits, without a float-to-integer
/// conversion (Rust's saturating casts add a dozen instructions).
fn nearest_integer(x: f64) -> (f64, u64) {
    let shifted = x + ROUNDER;
    (shifted - ROUNDER, shifted.to_bits())
}

/// c₀ + c₁ x + c₂ x² + … by Horner's rule.
fn polynomial(coefficients: &[f64], x: f64) -> f64 {
    let (&last, rest) = coefficients.split_last().expect("a polynomial has coefficients");
    rest.iter().rev().fold(last, |sum, &c| sum * x + c)
}

/// (atan u − u)/u³ = −1/3 + u²/5 − u⁴/7 + …, in powers of u².
const ATAN_SERIES: [f64; 6] = [-1.0 / 3.0, 1.0 / 5.0, -1.0 / 7.0, 1.0 / 9.0, -1.0 / 11.0, 1.0 / 13.0];

/// atan(t) of 0 ≤ t ≤ 1 (or NaN) as (table value, the small rest): u = (t − c)/(1 + t c) with
/// c = k/16 at most 1/64 above t and 3/64 below it, so |u| ≤ 3/64, where seven odd terms of the
/// series reach 2^-56, and a negative u is at most a third of the result (its rounding stays small).
fn atan_unit(t: f64) -> (f64, f64) {
    let (k, bits) = nearest_integer(16.0 * t - 0.25);
    // A NaN's bits may hold any index: bounded, and the NaN then propagates through u.
    let (table, table_rest) = ATAN_OF_SIXTEENTHS[((bits & 31) as usize).min(16)];
    let c = k / 16.0;
    let u = (t - c) / (1.0 + t * c);
    let u2 = u * u;
    (table, u + (table_rest + u * u2 * polynomial(&ATAN_SERIES, u2)))
}

/// The arctangent [rad] of `x`, in (−π/2, π/2); ±π/2 at ±∞, NaN for NaN, the sign of a zero kept.
#[inline]
pub fn atan(x: f64) -> f64 {
    let t = x.abs();
    let magnitude = if t > 1.0 {
        // atan t = π/2 − atan(1/t).
        let (table, rest) = atan_unit(1.0 / t);
        (FRAC_PI_2 - table) + (FRAC_PI_2_LOW - rest)
    } else {
        let (table, rest) = atan_unit(t);
        table + rest
    };
    magnitude.copysign(x)
}

/// The first 33 bits of π/2 (k times it is exact for the small k used here), and the rest.
const PI_2_HIGH: f64 = 1.570_796_326_734_125_6;
const PI_2_REST: f64 = 6.077_100_506_506_192e-11;

/// Largest |x| the reduction below handles; beyond it (and for NaN, ±∞) the system libm takes over.
const REDUCED_RANGE: f64 = 64.0;

/// (sin r − r)/r³ = −1/3! + r²/5! − …, in powers of r², to r¹⁷/17!.
const SIN_SERIES: [f64; 8] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
    1.0 / 355_687_428_096_000.0,
];

/// (cos r − 1)/r² = −1/2! + r²/4! − …, in powers of r², to r¹⁶/16!.
const COS_SERIES: [f64; 8] = [
    -0.5,
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
];

/// (sin x, cos x) of an angle `x` [rad].
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() > REDUCED_RANGE || x.is_nan() {
        return x.sin_cos();
    }
    // r = x − k π/2 of the nearest k; x − k·PI_2_HIGH is exact (Sterbenz: x lies within a factor
    // of 2 of k·PI_2_HIGH for k ≥ 1), so |r| ≤ π/4 to within rounding.
    let (k, bits) = nearest_integer(x * (2.0 / std::f64::consts::PI));
    let r = (x - k * PI_2_HIGH) - k * PI_2_REST;
    let r2 = r * r;
    // On |r|, so that sin(−0) = −0.
    let a = r.abs();
    let sin = (a + a * r2 * polynomial(&SIN_SERIES, r2)).copysign(r);
    let cos = 1.0 + r2 * polynomial(&COS_SERIES, r2);
    match bits & 3 {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}

/// (sin 2πτ, cos 2πτ) of an angle `turns` = τ in whole turns: the whole turns are dropped exactly
/// first, so that an angle that grows with time or distance (a sine road) stays in the reduced range.
/// The result is as accurate as `sin_cos(2π τ)`, whose product already rounds by an ulp of 2πτ.
#[inline]
pub fn sin_cos_of_turns(turns: f64) -> (f64, f64) {
    if turns.abs() < 2f64.powi(50) {
        let (whole, _) = nearest_integer(turns);
        sin_cos(std::f64::consts::TAU * (turns - whole))
    } else {
        sin_cos(std::f64::consts::TAU * turns)
    }
}

/// sin x of an angle `x` [rad].
#[inline]
pub fn sin(x: f64) -> f64 {
    sin_cos(x).0
}

/// cos x of an angle `x` [rad].
#[inline]
pub fn cos(x: f64) -> f64 {
    sin_cos(x).1
}

/// √(a² + b²) without libm's call where the squares can neither overflow nor underflow (1 ulp
/// from the two roundings of the sum, halved by the root); libm's hypot elsewhere, and for NaN, ±∞.
pub fn hypot(a: f64, b: f64) -> f64 {
    let larger = a.abs().max(b.abs());
    if (1e-150..=1e150).contains(&larger) {
        (a * a + b * b).sqrt()
    } else {
        a.hypot(b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place between two finite doubles of the same sign.
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} vs {b}");
        a.to_bits().abs_diff(b.to_bits())
    }

    /// Every k/16 of the table is the system libm's atan of it (glibc's, correctly rounded there).
    #[test]
    fn table_is_the_arctangent_of_sixteenths() {
        for (k, &value) in ATAN_OF_SIXTEENTHS.iter().enumerate() {
            assert_eq!(value.0, (k as f64 / 16.0).atan(), "k = {k}");
            assert!(value.1.abs() <= 0.5 * f64::EPSILON * value.0, "k = {k}");
        }
    }

    /// Deterministic points spread over many decades, both signs.
    fn samples(decades: std::ops::Range<i32>, per_decade: u32) -> impl Iterator<Item = f64> {
        decades.flat_map(move |d| {
            (0..per_decade).flat_map(move |i| {
                let x = 10f64.powi(d) * (1.0 + 9.0 * f64::from(i) / f64::from(per_decade));
                [x, -x]
            })
        })
    }

    /// Within 1 ulp of libm's arctangent from 1e-300 to 1e300, exact at the special values.
    #[test]
    fn atan_agrees_with_libm() {
        let mut worst = 0;
        for x in samples(-300..300, 2000).chain(samples(-3..3, 400_000)) {
            worst = worst.max(ulps(atan(x), x.atan()));
        }
        assert!(worst <= 1, "worst {worst} ulp");
        for x in [0.0, -0.0, 1.0, -1.0, 1.0 / 32.0, 31.0 / 32.0, f64::MAX, f64::MIN_POSITIVE, 5e-324] {
            assert_eq!(atan(x).to_bits(), x.atan().to_bits(), "x = {x}");
        }
        assert_eq!(atan(f64::INFINITY), FRAC_PI_2);
        assert_eq!(atan(f64::NEG_INFINITY), -FRAC_PI_2);
        assert!(atan(f64::NAN).is_nan());
    }

    /// sin and cos within 1 ulp of libm's where |value| > 1e-8 (near a zero of the function the
    /// absolute error is what counts: below 1e-16 there), libm's own beyond the reduced range.
    #[test]
    fn sin_cos_agree_with_libm() {
        let mut worst = 0;
        let grid = (0..2_000_000).map(|i| -REDUCED_RANGE + 2.0 * REDUCED_RANGE * f64::from(i) / 2e6);
        for x in grid.chain(samples(-300..2, 500)) {
            let (s, c) = sin_cos(x);
            for (ours, theirs) in [(s, x.sin()), (c, x.cos())] {
                if theirs.abs() > 1e-8 {
                    worst = worst.max(ulps(ours, theirs));
                } else {
                    assert!((ours - theirs).abs() < 1e-16, "x = {x}: {ours} vs {theirs}");
                }
            }
        }
        assert!(worst <= 1, "worst {worst} ulp");
        for x in [0.0, -0.0, 1e300, -1e5, f64::INFINITY, f64::NAN] {
            let (s, c) = sin_cos(x);
            assert_eq!(s.to_bits(), x.sin().to_bits(), "sin {x}");
            assert_eq!(c.to_bits(), x.cos().to_bits(), "cos {x}");
        }
        assert_eq!((sin(0.5), cos(0.5)), sin_cos(0.5));
    }

    /// Whole turns change nothing: τ and τ + n give the same bits (but at a half turn, where the tie
    /// rounds to the even whole turn and sin(±π) = ±1.2e-16), and far out the angle agrees with libm's sine of 2πτ to the ulp of 2πτ that its product rounds.
    #[test]
    fn turns_drop_whole_turns() {
        assert!((sin_cos_of_turns(0.5).0 - sin_cos_of_turns(1.5).0).abs() < 3e-16);
        for turns in [0.0, 0.1, 0.25, 0.3, -0.45, 0.49, 0.7] {
            for n in [1.0, 7.0, -3.0, 1e6, 1e12] {
                let (s, c) = sin_cos_of_turns(turns);
                let (sn, cn) = sin_cos_of_turns(turns + n);
                let shifted = (turns + n) - n; // τ as it survives adding n
                let (se, ce) = sin_cos_of_turns(shifted);
                assert_eq!((sn.to_bits(), cn.to_bits()), (se.to_bits(), ce.to_bits()), "{turns} + {n}");
                if shifted == turns {
                    assert_eq!((sn, cn), (s, c));
                }
            }
        }
        // cos of the double nearest π/2 is π/2 − FRAC_PI_2; the two-part π/2 carries it to 1e-26.
        let (s, c) = sin_cos_of_turns(0.25);
        assert!(s == 1.0 && (c - FRAC_PI_2_LOW).abs() < 1e-26, "{s}, {c}");
        for turns in samples(-1..5, 20_000) {
            let (s, c) = sin_cos_of_turns(turns);
            let angle = std::f64::consts::TAU * turns;
            let tolerance = 2.0 * f64::EPSILON * angle.abs().max(1.0);
            assert!((s - angle.sin()).abs() <= tolerance && (c - angle.cos()).abs() <= tolerance, "{turns}");
        }
        assert!(sin_cos_of_turns(f64::NAN).0.is_nan());
    }

    /// Within 1 ulp of libm's hypot over ratios from 1e-20 to 1e20 and magnitudes from 1e-300 to
    /// 1e300; libm's own beyond the squares' range.
    #[test]
    fn hypot_agrees_with_libm() {
        let mut worst = 0;
        for a in samples(-300..300, 50) {
            for ratio in samples(-20..20, 25) {
                let b = a * ratio;
                worst = worst.max(ulps(hypot(a, b), a.hypot(b)));
            }
        }
        assert!(worst <= 1, "worst {worst} ulp");
        for (a, b) in [(0.0, 0.0), (-0.0, 3.0), (f64::MAX, 1.0), (f64::INFINITY, f64::NAN), (1e-310, 1e-310)]
        {
            assert_eq!(hypot(a, b).to_bits(), a.hypot(b).to_bits(), "hypot({a}, {b})");
        }
    }
}
