//! ISO 8608 random road profiles as a deterministic function of distance.
//!
//! ISO 8608 classifies a road by the power spectral density of its height over spatial frequency
//! n [cycles/m]: G_d(n) = G_d(n0) (n/n0)^-w with n0 = 0.1 cycles/m and waviness w = 2; class A has
//! G_d(n0) = 16e-6 m³ (geometric mean of its class bounds) and each further class four times more.
//!
//! A profile with that PSD is the sum of harmonics h(s) = Σ A_k sin(2π n_k s + φ_k),
//! A_k = sqrt(2 G_d(n_k) Δn), with random phases φ_k (the harmonic-superposition method of ISO 8608
//! Annex and e.g. Loprencipe & Zoccali, J. Mod. Transport. 25 (2017), doi:10.1007/s40534-017-0122-1).
//! The phases come from a seeded generator, so the road is a fixed function of distance: the same
//! seed gives the same road whatever the communication step. The harmonics sit at n_k = k/L for
//! every k with n_k in the band of the standard, L the road's length: the road repeats only after
//! L, and one length holds each harmonic exactly in its own frequency bin.
//!
//! The sum is evaluated once, when the road is built, by one inverse FFT per track on a grid of
//! spacing L/N ≤ [`MAX_SPACING`]; between the nodes a cubic Hermite interpolant of the nodes'
//! heights and exact slopes gives a height with a continuous slope at O(1) cost per point.

use crate::fft;
use crate::fmi_enum;
use nalgebra::Complex;
use std::f64::consts::PI;
use std::sync::Arc;

fmi_enum! {
    /// ISO 8608 road class.
    #[derive(Default)]
    pub enum RoadClass: "Iso8608Class" {
        A = "A", "G_d(n0) = 16e-6 m^3 (very good)",
        B = "B", "G_d(n0) = 64e-6 m^3 (good)",
        #[default]
        C = "C", "G_d(n0) = 256e-6 m^3 (average)",
        D = "D", "G_d(n0) = 1024e-6 m^3 (poor)",
        E = "E", "G_d(n0) = 4096e-6 m^3 (very poor)",
        F = "F", "G_d(n0) = 16384e-6 m^3",
        G = "G", "G_d(n0) = 65536e-6 m^3",
        H = "H", "G_d(n0) = 262144e-6 m^3",
    }
}

/// Reference spatial frequency n0 [cycles/m].
pub const REFERENCE_FREQUENCY: f64 = 0.1;
/// Band of spatial frequencies the profile covers [cycles/m] (ISO 8608's 0.011 … 2.83 cycles/m).
pub const BAND: (f64, f64) = (0.011, 2.83);
/// Largest grid spacing [m]: 0.05 m puts 7 nodes on the shortest wavelength (1/2.83 = 0.35 m), where
/// the cubic Hermite interpolant is within (2π 2.83 · 0.05)⁴/384 = 0.16 % of that harmonic's
/// amplitude in height and √3/216 (ωΔx)³ = 0.56 % of its slope amplitude in slope (longer waves
/// far less). Lengths that are multiples of 0.05 m with a 5-smooth node count (500 m, 10 km) get
/// exactly 0.05 m, so that samples every 0.1 m fall on nodes.
///
/// Why cubic Hermite: the ride models feed road_height and road_height_rate into tire springs and
/// dampers, so the rate must be the derivative of the height, and continuous in distance, so that
/// round-off in the travelled distance changes it by round-off only. Piecewise-linear heights would
/// have a slope that jumps at every node (every 2.5 ms at 20 m/s: a step in the tire damper force
/// each time, on a side that depends on the master's grid) and would cut the top band by
/// (ωΔx)²/8 = 10 %.
pub const MAX_SPACING: f64 = 0.05;
/// Bytes of the built road per metre: per node two tracks of height and slope (4 × 8 bytes).
pub const BYTES_PER_METRE: f64 = 32.0 / MAX_SPACING;

impl RoadClass {
    /// G_d(n0) [m³]: the geometric mean of the class's bounds.
    pub fn reference_psd(self) -> f64 {
        16e-6 * 4f64.powi(crate::model::EnumValue::index(&self) - 1)
    }

    /// G_d(n) [m³] at spatial frequency n [cycles/m], waviness w = 2.
    pub fn psd(self, n: f64) -> f64 {
        self.reference_psd() * (n / REFERENCE_FREQUENCY).powi(-2)
    }
}

/// SplitMix64 (Steele, Lea & Flood 2014): a small, well-mixed generator for the phases.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// What a random road is built from: equal specifications give the same road.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RoadSpec {
    pub class: RoadClass,
    /// Seed of the phases.
    pub seed: i32,
    /// Correlation coefficient of the left and right heights.
    pub correlation: f64,
    /// Length after which the road repeats [m], at least 1/BAND.0 so that the band's lowest
    /// frequency has a harmonic.
    pub length: f64,
}

impl RoadSpec {
    /// The harmonics (k, [c_left, c_right]) at n_k = k / length, c = A_k e^{iφ}: every k with n_k
    /// in the band, phases from the seed. The right track has the same amplitudes with each phase
    /// shifted by ±acos(correlation) (sign drawn per harmonic), so both tracks have the class PSD
    /// and the correlation coefficient of their heights is `correlation`.
    pub fn harmonics(&self) -> impl Iterator<Item = (usize, [Complex<f64>; 2])> + '_ {
        let mut random = SplitMix64(self.seed as u64);
        let shift = self.correlation.clamp(-1.0, 1.0).acos();
        let (first, last) = self.harmonic_numbers();
        (first..=last).map(move |k| {
            let left = 2.0 * PI * random.uniform();
            let sign = if random.next() & 1 == 0 { 1.0 } else { -1.0 };
            let amplitude = self.amplitude(k);
            (k, [Complex::from_polar(amplitude, left), Complex::from_polar(amplitude, left + sign * shift)])
        })
    }

    /// The first and last harmonic number k with k / length inside the band (the margin absorbs
    /// rounding of the products).
    fn harmonic_numbers(&self) -> (usize, usize) {
        ((BAND.0 * self.length - 1e-9).ceil() as usize, (BAND.1 * self.length + 1e-9).floor() as usize)
    }

    /// A_k = sqrt(2 G_d(n_k) Δn) [m], Δn = 1 / length.
    fn amplitude(&self, k: usize) -> f64 {
        (2.0 * self.class.psd(k as f64 / self.length) / self.length).sqrt()
    }

    /// Standard deviation of the height over the length [m]: sqrt(Σ A_k² / 2).
    pub fn rms(&self) -> f64 {
        let (first, last) = self.harmonic_numbers();
        ((first..=last).map(|k| self.amplitude(k).powi(2)).sum::<f64>() / 2.0).sqrt()
    }
}

/// Height [m] and slope [m/m] of both tracks (left 0, right 1) at a grid node.
#[derive(Debug, Clone, Copy, Default)]
struct Node {
    height: [f64; 2],
    slope: [f64; 2],
}

/// A random road of one ISO 8608 class on two tracks, left (0) and right (1), built once from its
/// [`RoadSpec`]; clones share the nodes.
#[derive(Clone, Default)]
pub struct RandomRoad {
    spec: RoadSpec,
    /// Grid spacing [m]: length / (nodes − 1).
    spacing: f64,
    /// 1 / spacing [1/m].
    nodes_per_metre: f64,
    /// Nodes at s_j = j spacing, j = 0 ..= N; node N repeats node 0 (the road is periodic).
    nodes: Arc<[Node]>,
}

impl std::fmt::Debug for RandomRoad {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RandomRoad")
            .field("spec", &self.spec)
            .field("spacing", &self.spacing)
            .field("nodes", &self.nodes.len())
            .finish()
    }
}

impl RandomRoad {
    /// The road of `spec`: its sum of harmonics at N = the smallest 5-smooth number ≥
    /// length / MAX_SPACING nodes, by one inverse FFT per track of the spectrum of h + i h' (so
    /// that the real part of the result is the height and the imaginary part the slope), shifted
    /// so that the road starts at height 0.
    pub fn new(spec: RoadSpec) -> Self {
        let n = fft::smooth_length((spec.length / MAX_SPACING - 1e-9).ceil() as usize);
        let mut nodes = vec![Node::default(); n + 1];
        for track in 0..2 {
            let mut spectrum = vec![Complex::new(0.0, 0.0); n];
            for (k, coefficients) in spec.harmonics() {
                // A sin(ωs + φ) = Im(c e^{iωs}) and its slope ω Re(c e^{iωs}) put on the terms
                // e^{±iωs}: h + i h' has i c (ω − 1)/2 at +k and i c̄ (ω + 1)/2 at −k.
                let (c, omega) = (coefficients[track], 2.0 * PI * k as f64 / spec.length);
                spectrum[k] = Complex::<f64>::i() * c * (omega - 1.0) / 2.0;
                spectrum[n - k] = Complex::<f64>::i() * c.conj() * (omega + 1.0) / 2.0;
            }
            let signal = fft::inverse(&spectrum);
            for (j, node) in nodes.iter_mut().enumerate() {
                let y = signal[j % n];
                (node.height[track], node.slope[track]) = (y.re - signal[0].re, y.im);
            }
        }
        let spacing = spec.length / n as f64;
        RandomRoad { spec, spacing, nodes_per_metre: 1.0 / spacing, nodes: nodes.into() }
    }

    /// What the road was built from.
    pub fn spec(&self) -> &RoadSpec {
        &self.spec
    }

    /// Height [m] and slope [m/m] of both tracks at distance `s` ≥ 0 from the start of the profile
    /// (the road repeats after its length): the cubic Hermite interpolant of the two nodes around
    /// s, whose slope is the derivative of its height.
    pub fn at(&self, s: f64) -> [(f64, f64); 2] {
        let n = self.nodes.len() - 1;
        let position = s * self.nodes_per_metre;
        // i64, not usize: its conversions from and to f64 are single instructions on x86_64
        // (position is ≥ 0; beyond i64 it saturates, and the road repeats anyway).
        let whole = position as i64;
        let t = position - whole as f64;
        let whole = whole as usize;
        let j = if whole < n { whole } else { whole % n };
        let (a, b) = (&self.nodes[j], &self.nodes[j + 1]);
        let u = 1.0 - t;
        // Hermite basis of the heights and of the slopes, and their derivatives by t.
        let (h00, h10, h01, h11) = (u * u * (1.0 + 2.0 * t), u * u * t, t * t * (3.0 - 2.0 * t), -t * t * u);
        let (d00, d10, d11) = (-6.0 * t * u, u * (1.0 - 3.0 * t), t * (3.0 * t - 2.0));
        std::array::from_fn(|track| {
            let (y0, y1, s0, s1) = (a.height[track], b.height[track], a.slope[track], b.slope[track]);
            let height = h00 * y0 + h01 * y1 + self.spacing * (h10 * s0 + h11 * s1);
            let slope = d00 * (y0 - y1) * self.nodes_per_metre + d10 * s0 + d11 * s1;
            (height, slope)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(class: RoadClass, seed: i32, correlation: f64, length: f64) -> RoadSpec {
        RoadSpec { class, seed, correlation, length }
    }

    /// Height and slope of `track` at `s` from the sum of harmonics itself, term by term,
    /// h(s) = Σ A_k (sin(2π n_k s + φ_k) − sin φ_k), and the largest |h⁗| any such sum can have,
    /// Σ A_k ω_k⁴.
    fn direct(spec: &RoadSpec, s: f64, track: usize) -> (f64, f64, f64) {
        spec.harmonics().fold((0.0, 0.0, 0.0), |(h, d, bound), (k, c)| {
            let (a, phase) = c[track].to_polar();
            let omega = 2.0 * PI * k as f64 / spec.length;
            let angle = omega * s + phase;
            (h + a * (angle.sin() - phase.sin()), d + a * omega * angle.cos(), bound + a * omega.powi(4))
        })
    }

    #[test]
    fn class_levels_rise_by_four() {
        assert_eq!(RoadClass::A.reference_psd(), 16e-6);
        assert!((RoadClass::H.reference_psd() - 262_144e-6).abs() < 1e-15);
        assert!((RoadClass::C.psd(0.2) - 64e-6).abs() < 1e-18);
    }

    /// The variance of the sum of harmonics is the integral of the PSD over the band (Riemann sum
    /// of G_d(n) Δn = G_d(n0) n0² (1/n_min − 1/n_max) to within the discretisation), and the
    /// variance of the built nodes over one length is Σ A_k²/2 (Parseval) to round-off.
    #[test]
    fn variance_is_the_psd_integral() {
        let spec = spec(RoadClass::C, 7, 0.0, 2000.0);
        let (lo, hi) = (0.011, 2.83);
        let integral = RoadClass::C.reference_psd() * REFERENCE_FREQUENCY.powi(2) * (1.0 / lo - 1.0 / hi);
        let variance = spec.rms().powi(2);
        assert!((variance / integral - 1.0).abs() < 0.05, "{variance} vs {integral}");
        let road = RandomRoad::new(spec);
        let heights: Vec<f64> = road.nodes[..road.nodes.len() - 1].iter().map(|n| n.height[0]).collect();
        let mean = heights.iter().sum::<f64>() / heights.len() as f64;
        let nodes_variance = heights.iter().map(|h| (h - mean).powi(2)).sum::<f64>() / heights.len() as f64;
        assert!((nodes_variance / variance - 1.0).abs() < 1e-9, "{nodes_variance} vs {variance}");
    }

    /// At the nodes the road is the sum of harmonics (FFT round-off only: 1e-12 m, 1e-12 m/m); in
    /// between, the interpolant is within the cubic Hermite error bounds Δx⁴/384 max|h⁗| in height
    /// and √3/216 Δx³ max|h⁗| in slope (e.g. Hall & Meyer, J. Approx. Theory 16 (1976)).
    #[test]
    fn the_road_is_the_sum_of_harmonics() {
        for spec in [spec(RoadClass::D, 9, 0.4, 500.0), spec(RoadClass::C, 2, -0.3, 10_000.0)] {
            let road = RandomRoad::new(spec);
            let dx = road.spacing;
            assert_eq!(dx, MAX_SPACING);
            for (s, track) in [(0.0, 0), (13.7, 0), (421.3, 1), (1234.5, 1), (9876.54321, 0), (499.99, 1)] {
                let (height, slope, bound) = direct(&spec, s, track);
                let (h, d) = road.at(s)[track];
                let on_node = (s / dx - (s / dx).round()).abs() < 1e-9;
                let (height_tolerance, slope_tolerance) = if on_node {
                    (1e-12, 1e-12)
                } else {
                    (dx.powi(4) / 384.0 * bound + 1e-12, 3f64.sqrt() / 216.0 * dx.powi(3) * bound + 1e-12)
                };
                assert!(
                    (h - height).abs() < height_tolerance && (d - slope).abs() < slope_tolerance,
                    "{spec:?} at {s}: {h} vs {height} (tolerance {height_tolerance}), {d} vs {slope} ({slope_tolerance})"
                );
            }
        }
    }

    /// Over its length the road holds each harmonic in its own DFT bin: the one-sided periodogram
    /// 2 |H_k|² Δx / N of the node heights equals G_d(n_k) at the band's lowest frequency
    /// (0.011 cycles/m, k = 110 at 10 km) and further up, to 1e-9 relative, and the bin just below
    /// the band is empty.
    #[test]
    fn the_psd_holds_down_to_the_lowest_band() {
        let spec = spec(RoadClass::B, 5, 0.0, 10_000.0);
        let road = RandomRoad::new(spec);
        let n = road.nodes.len() - 1;
        let bin = |k: usize| {
            let sum: Complex<f64> = (0..n)
                .map(|j| {
                    road.nodes[j].height[0]
                        * Complex::from_polar(1.0, -2.0 * PI * ((k * j) % n) as f64 / n as f64)
                })
                .sum();
            2.0 * sum.norm_sqr() * road.spacing / n as f64
        };
        for k in [110, 111, 1000, 28_300] {
            let expected = RoadClass::B.psd(k as f64 / spec.length);
            assert!((bin(k) / expected - 1.0).abs() < 1e-9, "k = {k}: {} vs {expected}", bin(k));
        }
        assert!(bin(109) < 1e-9 * RoadClass::B.psd(BAND.1));
    }

    /// The road does not repeat within its length: the circular autocorrelation of the node heights
    /// at lags of 500 m (the period of a road with harmonics 1/500 m apart, where it would be 1)
    /// and more is the closed form Σ A_k² cos(2π k τ / L) / Σ A_k² of the ISO spectrum, to 1e-9, and
    /// below 0.05.
    #[test]
    fn the_road_does_not_repeat_within_its_length() {
        let spec = spec(RoadClass::C, 1, 0.0, 10_000.0);
        let road = RandomRoad::new(spec);
        let n = road.nodes.len() - 1;
        let height = |j: usize| road.nodes[j % n].height[0];
        let mean = (0..n).map(height).sum::<f64>() / n as f64;
        let covariance = |lag: usize| {
            (0..n).map(|j| (height(j) - mean) * (height(j + lag) - mean)).sum::<f64>() / n as f64
        };
        let variance = covariance(0);
        for tau in [500.0, 1000.0, 2500.0, 5000.0, 7777.0] {
            let lag = (tau / road.spacing).round() as usize;
            let correlation = covariance(lag) / variance;
            let (weighted, total) = spec.harmonics().fold((0.0, 0.0), |(w, t), (k, c)| {
                let power = c[0].norm_sqr();
                (w + power * (2.0 * PI * k as f64 * lag as f64 / n as f64).cos(), t + power)
            });
            let expected = weighted / total;
            assert!((correlation - expected).abs() < 1e-9, "lag {tau} m: {correlation} vs {expected}");
            assert!(correlation.abs() < 0.05, "lag {tau} m: {correlation}");
        }
    }

    #[test]
    fn same_seed_same_road_other_seed_other_road() {
        let (a, b, c) = (
            RandomRoad::new(spec(RoadClass::B, 3, 0.5, 1000.0)),
            RandomRoad::new(spec(RoadClass::B, 3, 0.5, 1000.0)),
            RandomRoad::new(spec(RoadClass::B, 4, 0.5, 1000.0)),
        );
        assert_eq!(a.at(123.4), b.at(123.4));
        assert_ne!(a.at(123.4), c.at(123.4));
        assert_eq!(a.at(0.0)[1].0, 0.0);
        let (wrapped, first) = (a.at(1123.4)[1], a.at(123.4)[1]);
        assert!((wrapped.0 - first.0).abs() < 1e-15 && (wrapped.1 - first.1).abs() < 1e-13);
        let identical = RandomRoad::new(spec(RoadClass::B, 3, 1.0, 1000.0));
        let [left, right] = identical.at(77.0);
        assert_eq!(left, right);
    }
}
