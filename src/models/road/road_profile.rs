//! The road under the four wheels of a car driving at a given speed (book ch. 2 and §9.3): a road
//! model to connect to the ride FMUs.
//!
//! ```text
//! s' = v                                  (distance of the front axle, the one state)
//! z_front(t) = h(s − s_0),  z_rear(t) = h(s − L − s_0),  z' = h'(·) v
//! ```

use super::iso8608::{RandomRoad, RoadClass, RoadSpec};
use crate::clock;
use crate::fmi_enum;
use crate::model::{Experiment, Model, Reads, StateVariable, Variable};
use crate::models::ranges::{Within, LENGTH, MAX_SPEED};
use crate::road::{half_sine_bump, sine_wave, step};

fmi_enum! {
    /// The road profile.
    #[derive(Default)]
    pub enum Profile: "RoadProfileShape" {
        Flat = "flat", "flat road: every height 0",
        Step = "step", "step of profile_height on both tracks",
        Bump = "bump", "half-sine bump of profile_height over profile_length on both tracks",
        Sine = "sine", "sine of amplitude profile_height and wavelength profile_length on both tracks",
        #[default]
        Iso8608 = "iso8608", "ISO 8608 random road of class road_class, phases from seed",
        ChassisTwist = "chassis_twist", "chassis twist: sine of amplitude profile_height and wavelength profile_length on the left track, its negative on the right",
    }
}

/// Distance of each axle behind the front axle, in wheelbases.
const AXLES: [f64; 2] = [0.0, 1.0];

/// The wheels in output order, front axle first: axle (index into [`AXLES`]), track (0 left, 1 right).
const WHEELS: [(usize, usize); 4] = [(0, 0), (0, 1), (1, 0), (1, 1)];

#[derive(Debug, Clone, Default)]
pub struct RoadProfile {
    profile: Profile,
    wheelbase: f64,
    start: f64,
    height: f64,
    length: f64,
    class: RoadClass,
    seed: i32,
    correlation: f64,
    road_length: f64,
    vehicle_speed: f64,
    distance: f64,
    road_height: [f64; 4],
    road_height_rate: [f64; 4],
    roughness: f64,
    random: RandomRoad,
}

impl RoadProfile {
    /// Where the profile has a kink or a jump [m into the profile]: its start (not on a flat road),
    /// and the end of a bump.
    fn kinks(&self) -> [Option<f64>; 2] {
        [
            (self.profile != Profile::Flat).then_some(0.0),
            (self.profile == Profile::Bump).then_some(self.length),
        ]
    }

    /// How far each axle is into the profile [m] when the front axle has travelled `distance` [m].
    /// An axle within the resolution of a kink (`clock::same_instant` on the distance axis) is put
    /// just past it in the direction of travel, so that the heights and rates at a kink are the
    /// values that hold after it, however the master's rounding left the travelled distance.
    fn positions_in_profile(&self, distance: f64) -> [f64; 2] {
        let kinks = self.kinks();
        AXLES.map(|behind| {
            let offset = behind * self.wheelbase + self.start;
            let at_kink = kinks.into_iter().flatten().find(|&k| clock::same_instant(distance, offset + k));
            match at_kink {
                Some(k) if self.vehicle_speed >= 0.0 => k.next_up(),
                Some(k) => k.next_down(),
                None => distance - offset,
            }
        })
    }

    /// Height [m] and slope [m/m] of each wheel's track, its axle `axles[a]` metres into the profile.
    fn profile_at(&self, axles: [f64; 2]) -> [(f64, f64); 4] {
        let shape = |i: usize| {
            let (axle, track) = WHEELS[i];
            let (x, side) = (axles[axle], if track == 0 { 1.0 } else { -1.0 });
            match self.profile {
                Profile::Flat | Profile::Iso8608 => (0.0, 0.0),
                Profile::Step => step(x, self.height),
                Profile::Bump => half_sine_bump(x, self.height, self.length),
                Profile::Sine => sine_wave(x, self.height, self.length),
                Profile::ChassisTwist => {
                    let (h, slope) = sine_wave(x, self.height, self.length);
                    (side * h, side * slope)
                }
            }
        };
        if self.profile != Profile::Iso8608 {
            return std::array::from_fn(shape);
        }
        // One evaluation of the random road gives both tracks of an axle.
        let tracks = axles.map(|s| if s >= 0.0 { self.random.at(s) } else { [(0.0, 0.0); 2] });
        WHEELS.map(|(axle, track)| tracks[axle][track])
    }
}

/// Shortest random road [m]: the band's lowest frequency, 0.011 cycles/m, needs a harmonic (1/L ≤ 0.011).
const MIN_ROAD_LENGTH: f64 = 100.0;
/// Longest random road [m]: 64 MB of nodes ([`super::iso8608::BYTES_PER_METRE`]).
const MAX_ROAD_LENGTH: f64 = 100_000.0;
const ROAD_LENGTH_DESCRIPTION: &str = "Length of the ISO 8608 random road before it repeats (harmonics 1/random_road_length apart); its nodes take 640 bytes per metre (6.4 MB at 10 km)";

/// Output names, in the order of [`WHEELS`].
const HEIGHTS: [(&str, &str); 4] = [
    ("road_height_fl", "Road height under the front left wheel"),
    ("road_height_fr", "Road height under the front right wheel"),
    ("road_height_rl", "Road height under the rear left wheel: the front left road, wheelbase behind"),
    ("road_height_rr", "Road height under the rear right wheel: the front right road, wheelbase behind"),
];
const RATES: [(&str, &str); 4] = [
    ("road_height_rate_fl", "Rate of road_height_fl: profile slope times vehicle_speed"),
    ("road_height_rate_fr", "Rate of road_height_fr: profile slope times vehicle_speed"),
    ("road_height_rate_rl", "Rate of road_height_rl: profile slope times vehicle_speed"),
    ("road_height_rate_rr", "Rate of road_height_rr: profile slope times vehicle_speed"),
];

impl Model for RoadProfile {
    const IDENTIFIER: &'static str = "RoadProfile";
    const DESCRIPTION: &'static str =
        "Road height and rate under the four wheels of a car at a given speed: step, bump, sine, ISO 8608 random road, chassis twist";
    const DOCUMENTATION: &'static str = "A road model for the ride FMUs: connect its outputs road_height_fl .. road_height_rr and road_height_rate_fl .. road_height_rate_rr to the inputs of the same names of FullCar7Dof (or the front/rear, left/right inputs of the half cars) and set their test_road to external.

The one state is the distance s travelled by the front axle, s' = vehicle_speed (an input, held over each communication step, so s is exact for a held speed and piecewise linear when the speed changes; negative speeds roll back). The profile begins profile_start metres ahead of the front axle's position at the start time. The front wheels see the profile at s - profile_start, the rear wheels at s - wheelbase - profile_start: the same road wheelbase later, which at constant speed is a delay of wheelbase/speed (and at changing speed the time the car needs for one wheelbase). Heights depend on the state only; the rates are the profile slope at the wheel times vehicle_speed, so they, and only they, change at once with vehicle_speed. At a kink or jump of the profile (its start; the end of a bump) the outputs are the values that hold after it in the direction of travel: a wheel whose distance into the profile is within 1e-12 relative (at least 1e-12 m) of the kink counts as past it, so every master and every communication grid reads the same side.

Profiles: flat; step of profile_height; half-sine bump of profile_height over profile_length; sine of amplitude profile_height and wavelength profile_length; chassis twist, the same sine on the left track and its negative on the right (the book's CarSim check of the roll model); ISO 8608 random road of class road_class. Step, bump and sine lie on both tracks alike. The random road is the sum of harmonics A_k sin(2 pi n_k x + phi_k) with A_k = sqrt(2 G_d(n_k) dn), G_d(n) = G_d(0.1) (n/0.1)^-2 (waviness 2) and G_d(0.1) = 16e-6 m^3 for class A, four times more per class up to H; the n_k are spaced dn = 1/random_road_length over ISO 8608's band 0.011 .. 2.83 cycles/m (wavelengths 0.35 .. 91 m), so over random_road_length (default 10 km) each harmonic has its own frequency bin and the road does not repeat; beyond it the road starts over. The phases follow from seed (SplitMix64), so the road is a fixed function of distance: the same seed gives the same road for any communication step and any solver settings. The right track has the same harmonics with phases shifted by +-acos(track_correlation), so both tracks have the class PSD and their heights the correlation coefficient track_correlation. The profile starts at height 0 (its value at 0 is subtracted), so a car at rest on the flat approach drives onto it without a jump. The sum is computed once, when the parameters are set, by an inverse FFT on a grid of at most 0.05 m (exactly 0.05 m for lengths such as 500 m or 10 km; 640 bytes per metre of road, 6.4 MB at 10 km); between the nodes a cubic Hermite interpolant of the nodes' heights and exact slopes gives the height and, as its derivative, the slope: a continuous rate consistent with the height (within 0.16 % of the shortest wavelength's amplitude in height and 0.56 % in slope), at a cost per step independent of the road.";
    const PARAMETER_SOURCE: &'static str = "ISO 8608:2016 road classes (G_d(n0) at n0 = 0.1 cycles/m, waviness 2, band 0.011 to 2.83 cycles/m); harmonic superposition as in Loprencipe & Zoccali, J. Mod. Transport. 25 (2017), doi:10.1007/s40534-017-0122-1, evaluated by inverse FFT; wheelbase 2.578913 m of CommonRoad vehicle 2 (BMW 320i, a + b of Althoff & Würsching, CommonRoad: Vehicle Models, 2020, Tab. 6), the FullCar7Dof default.";
    const STATES: usize = 1;
    const STATE_VARIABLES: &'static [StateVariable] = &[crate::state_variable!(
        "distance",
        "m",
        "m/s",
        "Distance travelled by the front axle since the start time, the integral of vehicle_speed"
    )];
    const DERIVATIVE_DEPENDENCIES: Option<&'static [Reads]> = Some(&[&[&["vehicle_speed"]]]);
    /// The distance integral is exact for a held speed: substeps do not change it.
    const MAX_STEP: f64 = 1.0;
    const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 10.0, step_size: 2e-3 };

    fn variables() -> Vec<Variable<Self>> {
        let mut variables = vec![
            Variable::parameter("profile", Profile::Iso8608, |m: &mut Self| &mut m.profile)
                .describe("Road profile under the wheels"),
            Variable::parameter("wheelbase", 2.578913, |m: &mut Self| &mut m.wheelbase)
                .unit("m")
                .within(LENGTH)
                .describe("Distance from front to rear axle: the rear wheels see the front wheels' road this far behind"),
            Variable::parameter("profile_start", 5.0, |m: &mut Self| &mut m.start)
                .unit("m")
                .describe("Distance ahead of the front axle, at the start time, where the profile begins (flat before)"),
            Variable::parameter("profile_height", 0.05, |m: &mut Self| &mut m.height)
                .unit("m")
                .display("mm")
                .describe("Height of the step or bump, amplitude of the sine and the chassis twist"),
            Variable::parameter("profile_length", 2.0, |m: &mut Self| &mut m.length)
                .unit("m")
                .positive()
                .describe("Length of the bump, wavelength of the sine and the chassis twist"),
            Variable::parameter("road_class", RoadClass::C, |m: &mut Self| &mut m.class)
                .describe("ISO 8608 class of the random road (A very good .. H)"),
            Variable::parameter("seed", 1, |m: &mut Self| &mut m.seed)
                .describe("Seed of the random road's phases: the same seed gives the same road"),
            Variable::parameter("track_correlation", 0.0, |m: &mut Self| &mut m.correlation)
                .unit("1")
                .min(-1.0)
                .max(1.0)
                .describe("Correlation coefficient of left and right random-road heights (1: identical tracks)"),
            Variable::parameter("random_road_length", 10_000.0, |m: &mut Self| &mut m.road_length)
                .unit("m")
                .display("km")
                .min(MIN_ROAD_LENGTH)
                .max(MAX_ROAD_LENGTH)
                .describe(ROAD_LENGTH_DESCRIPTION),
            Variable::input("vehicle_speed", 20.0, |m: &mut Self| &mut m.vehicle_speed)
                .unit("m/s")
                .display("km/h")
                .min(-MAX_SPEED)
                .max(MAX_SPEED)
                .describe("Vehicle speed over the road, held over each communication step"),
            Variable::output("distance", |m: &mut Self| &mut m.distance)
                .unit("m")
                .describe("Distance travelled by the front axle since the start time"),
        ];
        for (i, (name, description)) in HEIGHTS.into_iter().enumerate() {
            variables.push(
                Variable::output(name, move |m: &mut Self| &mut m.road_height[i])
                    .unit("m")
                    .display("mm")
                    .describe(description),
            );
        }
        for (i, (name, description)) in RATES.into_iter().enumerate() {
            variables.push(
                Variable::output(name, move |m: &mut Self| &mut m.road_height_rate[i])
                    .unit("m/s")
                    .depends_on(&["vehicle_speed"])
                    .describe(description),
            );
        }
        variables.push(
            Variable::calculated("road_roughness_rms", |m: &mut Self| &mut m.roughness)
                .unit("m")
                .display("mm")
                .describe("Standard deviation of the ISO 8608 random road's height over random_road_length, sqrt(sum A_k^2 / 2)"),
        );
        variables
    }

    /// Builds the random road (an inverse FFT, tens of ms at 10 km) only when it is the profile
    /// and its specification changed, so that re-deriving parameters costs nothing otherwise.
    fn update_parameters(&mut self) {
        let spec = RoadSpec {
            class: self.class,
            seed: self.seed,
            correlation: self.correlation,
            length: self.road_length,
        };
        if self.profile == Profile::Iso8608 && *self.random.spec() != spec {
            self.random = RandomRoad::new(spec);
        }
        self.roughness = spec.rms();
    }

    fn derivatives(&self, _t: f64, _x: &[f64], dx: &mut [f64]) {
        dx[0] = self.vehicle_speed;
    }

    fn outputs(&mut self, _t: f64, x: &[f64]) {
        self.distance = x[0];
        for (i, (height, slope)) in self.profile_at(self.positions_in_profile(x[0])).into_iter().enumerate() {
            self.road_height[i] = height;
            self.road_height_rate[i] = slope * self.vehicle_speed;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A model with every parameter at its start value and the derived road built.
    fn default_model(profile: Profile) -> RoadProfile {
        let mut model = RoadProfile::default();
        for v in RoadProfile::variables() {
            if let (crate::model::Access::Real(field), crate::model::Value::Real(start)) =
                (&v.access, &v.spec.start)
            {
                *field(&mut model) = *start;
            }
        }
        model.profile = profile;
        model.update_parameters();
        model
    }

    /// At the start of the profile (5 m ahead at 20 m/s: t = 0.25 s) and at the end of a bump, a
    /// travelled distance one ulp either side of the kink reads the side after it: the rate just
    /// inside the profile at the start (the slope at x = 0+), 0 beyond the bump's end.
    #[test]
    fn a_kink_reads_the_side_after_it_for_any_rounding() {
        for profile in [Profile::Iso8608, Profile::Bump] {
            let mut model = default_model(profile);
            let kinks = [model.start, model.start + model.length];
            for (k, kink) in kinks.into_iter().enumerate().take(if profile == Profile::Bump { 2 } else { 1 })
            {
                let after = {
                    model.outputs(0.0, &[kink + 1e-9]);
                    model.road_height_rate[0]
                };
                for distance in [kink.next_down(), kink, kink.next_up()] {
                    model.outputs(0.0, &[distance]);
                    let rate = model.road_height_rate[0];
                    assert!(
                        (rate - after).abs() < 1e-6,
                        "{profile:?} kink {k} at {distance}: {rate} vs {after}"
                    );
                }
                if k == 0 {
                    assert!(after.abs() > 1e-3, "{profile:?}: the profile starts with a slope");
                } else {
                    assert_eq!(after, 0.0);
                }
            }
        }
    }
}
