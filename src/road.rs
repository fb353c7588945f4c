//! Road shapes, and the road under the wheels of the ride models: external inputs plus a built-in test
//! road, so that a default experiment shows a response without a road model attached.

use crate::fmi_enum;
use crate::model::{Lens, Variable};

/// Largest road height the road inputs accept [m] (terrain elevation included), so that spring
/// forces stay finite.
pub const MAX_ROAD_HEIGHT: f64 = 1e4;
/// Largest road-height rate the road inputs accept [m/s].
pub const MAX_ROAD_RATE: f64 = 1e3;

fmi_enum! {
    /// The built-in test road added to the road_height input.
    #[derive(Default)]
    pub enum TestRoadShape: "TestRoad" {
        External = "external", "no built-in road: the road is the road_height input alone",
        Step = "step", "step of test_road_height when the wheel reaches it",
        #[default]
        Bump = "bump", "half-sine bump of test_road_height over test_road_length",
        Sine = "sine", "sine of amplitude test_road_height and wavelength test_road_length",
    }
}

fmi_enum! {
    /// Which wheels of a two-track model see the built-in test road.
    #[derive(Default)]
    pub enum TestRoadTracks: "TestRoadTracks" {
        #[default]
        Both = "both", "the test road under the left and the right wheels alike (no roll input)",
        Left = "left", "the test road under the left wheels only (bounce, pitch and roll input)",
        Twist = "twist", "chassis twist: the test road under the left wheels and its negative under the right wheels (pure roll input)",
    }
}

impl TestRoadTracks {
    /// Factor on the test road under a wheel `y` metres left of the centre line (y < 0: right).
    pub fn gain(self, y: f64) -> f64 {
        match self {
            _ if y == 0.0 => 1.0,
            TestRoadTracks::Both => 1.0,
            TestRoadTracks::Left => f64::from(u8::from(y > 0.0)),
            TestRoadTracks::Twist => y.signum(),
        }
    }
}

/// Height [m] and slope [m/m] of a half-sine bump of `height` and `length` at distance `x` from its start.
pub fn half_sine_bump(x: f64, height: f64, length: f64) -> (f64, f64) {
    if (0.0..=length).contains(&x) {
        let k = std::f64::consts::PI / length;
        (height * (k * x).sin(), height * k * (k * x).cos())
    } else {
        (0.0, 0.0)
    }
}

/// Height [m] and slope [m/m] of a sine road of `amplitude` and `wavelength` that starts at x = 0.
pub fn sine_wave(x: f64, amplitude: f64, wavelength: f64) -> (f64, f64) {
    if x >= 0.0 {
        let k = 2.0 * std::f64::consts::PI / wavelength;
        (amplitude * (k * x).sin(), amplitude * k * (k * x).cos())
    } else {
        (0.0, 0.0)
    }
}

/// Height [m] and slope of a step of `height` at x = 0 (the slope's impulse is left out).
pub fn step(x: f64, height: f64) -> (f64, f64) {
    (if x >= 0.0 { height } else { 0.0 }, 0.0)
}

/// The built-in test road: one shape that the front wheels reach at `start`, rolled over at a
/// constant speed; wheels further back reach it later.
#[derive(Debug, Clone, Default)]
pub struct TestRoad {
    pub shape: TestRoadShape,
    /// Height of the step or bump, amplitude of the sine [m].
    pub height: f64,
    /// Length of the bump, wavelength of the sine [m].
    pub length: f64,
    /// Speed at which the wheels roll over the test road [m/s].
    pub vehicle_speed: f64,
    /// Time at which the (front) wheels reach the start of the test road [s].
    pub start: f64,
}

/// The descriptions of the test-road parameters that name the wheels they act on.
pub struct TestRoadTexts {
    pub shape: &'static str,
    pub speed: &'static str,
    pub start: &'static str,
}

/// Test-road texts of a model with a single wheel.
pub const ONE_WHEEL: TestRoadTexts = TestRoadTexts {
    shape: "Built-in test road added to road_height; set to external when a road model drives road_height",
    speed: "Speed at which the wheel rolls over the test road",
    start: "Time at which the wheel reaches the start of the test road",
};

/// Test-road texts of a model with several wheels.
pub const SEVERAL_WHEELS: TestRoadTexts = TestRoadTexts {
    shape: "Built-in test road added to every road_height_* input; set to external when a road model drives them",
    speed: "Speed at which the wheels roll over the test road; wheels behind the front axle reach it (distance behind)/speed later",
    start: "Time at which the front wheels reach the start of the test road",
};

/// The times [s] at which a wheel reaches the start and the end of the test road (infinite if it
/// never does): fixed by the parameters, so a model with several wheels keeps one per wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Passage {
    reach: f64,
    end: f64,
}

impl Passage {
    /// The passage from the earlier reach to the later end: outside it the test road is flat under
    /// both wheels.
    pub fn spanning(self, other: Passage) -> Passage {
        Passage { reach: self.reach.min(other.reach), end: self.end.max(other.end) }
    }
}

impl TestRoad {
    /// The passage of a wheel `behind` metres behind the front axle.
    pub fn passage(&self, behind: f64) -> Passage {
        let delay = if behind == 0.0 { 0.0 } else { behind / self.vehicle_speed };
        let reach = self.start + delay;
        let end = match self.shape {
            TestRoadShape::Bump => reach + self.length / self.vehicle_speed,
            _ => f64::INFINITY,
        };
        Passage { reach, end }
    }

    /// Height [m] and rate [m/s] of the test road at time `t` [s] under a wheel of `passage`.
    ///
    /// Which piece of the road applies is decided by comparing `t` with the very times
    /// [`next_breakpoint`](Self::next_breakpoint) reports, so that an integration substep ending or
    /// starting at a kink (and evaluated just inside the substep) always reads its own side.
    pub fn during(&self, t: f64, passage: Passage) -> (f64, f64) {
        if self.is_flat(t, passage) {
            return (0.0, 0.0);
        }
        let reach = passage.reach;
        let x = self.vehicle_speed * (t - reach);
        let v = self.vehicle_speed;
        let wave = |wavenumber: f64| {
            (self.height * (wavenumber * x).sin(), self.height * wavenumber * v * (wavenumber * x).cos())
        };
        match self.shape {
            TestRoadShape::External => (0.0, 0.0),
            TestRoadShape::Step => (self.height, 0.0),
            TestRoadShape::Bump => wave(std::f64::consts::PI / self.length),
            TestRoadShape::Sine => wave(2.0 * std::f64::consts::PI / self.length),
        }
    }

    /// Whether the test road under a wheel of `passage` is flat at `t` [s]: height and rate zero.
    pub fn is_flat(&self, t: f64, Passage { reach, end }: Passage) -> bool {
        self.shape == TestRoadShape::External || t < reach || t > end
    }

    /// Whether the test road under a wheel of `passage` is flat throughout the open interval
    /// (start, end) [s]: the interval ends before the wheel reaches it or starts after it passed.
    pub fn is_flat_during(&self, start: f64, end: f64, Passage { reach, end: passed }: Passage) -> bool {
        self.shape == TestRoadShape::External || end <= reach || start >= passed
    }

    /// The first time after `t` [s] at which the test road under a wheel of `passage` has a kink or
    /// a jump.
    pub fn next_breakpoint(&self, t: f64, Passage { reach, end }: Passage) -> Option<f64> {
        if self.shape == TestRoadShape::External || self.vehicle_speed <= 0.0 {
            return None;
        }
        [reach, end].into_iter().find(|&b| b > t && b.is_finite())
    }

    /// The test-road parameters with the start values of `defaults`, for a model holding it at `outer`.
    pub fn variables<M: 'static>(
        outer: impl Lens<M, TestRoad>,
        defaults: &TestRoad,
        texts: &TestRoadTexts,
    ) -> Vec<Variable<M>> {
        let variables: Vec<Variable<TestRoad>> = vec![
            Variable::parameter("test_road", defaults.shape, |r: &mut TestRoad| &mut r.shape)
                .describe(texts.shape),
            Variable::parameter("test_road_height", defaults.height, |r: &mut TestRoad| &mut r.height)
                .unit("m")
                .display("mm")
                .min(-10.0)
                .max(10.0)
                .describe("Height of the test step or bump, amplitude of the test sine"),
            Variable::parameter("test_road_length", defaults.length, |r: &mut TestRoad| &mut r.length)
                .unit("m")
                .min(1e-3)
                .max(1e5)
                .describe("Length of the test bump, wavelength of the test sine"),
            Variable::parameter("vehicle_speed", defaults.vehicle_speed, |r: &mut TestRoad| {
                &mut r.vehicle_speed
            })
            .unit("m/s")
            .display("km/h")
            .non_negative()
            .max(1e3)
            .describe(texts.speed),
            Variable::parameter("test_road_start", defaults.start, |r: &mut TestRoad| &mut r.start)
                .unit("s")
                .describe(texts.start),
        ];
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

/// Names and descriptions of one wheel's road variables, built by [`road_names!`](crate::road_names).
#[derive(Debug, Clone, Copy)]
pub struct RoadNames {
    pub height: &'static str,
    pub height_description: &'static str,
    pub rate: &'static str,
    pub rate_description: &'static str,
    pub total: &'static str,
    pub total_description: &'static str,
}

/// [`RoadNames`] for the wheel with variable-name suffix `$suffix` (e.g. "_fl") and description
/// words `$place` (e.g. "front left ").
#[macro_export]
macro_rules! road_names {
    ($suffix:literal, $place:literal) => {
        $crate::road::RoadNames {
            height: concat!("road_height", $suffix),
            height_description: concat!(
                "Road height under the ",
                $place,
                "tire from an external road model, added to the test road"
            ),
            rate: concat!("road_height_rate", $suffix),
            rate_description: concat!(
                "Rate of road_height",
                $suffix,
                " (used by dampers acting on the road); 0 if unknown"
            ),
            total: concat!("road_height_total", $suffix),
            total_description: concat!(
                "Road height under the ",
                $place,
                "tire: road_height",
                $suffix,
                " plus the test road"
            ),
        }
    };
}

/// The road inputs of one wheel and the total road height it reports.
#[derive(Debug, Clone, Default)]
pub struct RoadInput {
    /// External road height under the tire [m] (input).
    pub height: f64,
    /// Its rate [m/s] (input), needed by dampers acting on the road.
    pub rate: f64,
    /// Total road height last reported [m] (output).
    pub total: f64,
}

impl RoadInput {
    /// Road height [m] and rate [m/s]: the inputs plus the test road's (height, rate).
    pub fn plus(&self, (height, rate): (f64, f64)) -> (f64, f64) {
        (self.height + height, self.rate + rate)
    }

    /// [height input, rate input, total output], for a model holding the road input at `outer`.
    pub fn variables<M: 'static>(outer: impl Lens<M, RoadInput>, names: &RoadNames) -> [Variable<M>; 3] {
        [
            Variable::input(names.height, 0.0, |r: &mut RoadInput| &mut r.height)
                .unit("m")
                .display("mm")
                .min(-MAX_ROAD_HEIGHT)
                .max(MAX_ROAD_HEIGHT)
                .describe(names.height_description),
            Variable::input(names.rate, 0.0, |r: &mut RoadInput| &mut r.rate)
                .unit("m/s")
                .min(-MAX_ROAD_RATE)
                .max(MAX_ROAD_RATE)
                .describe(names.rate_description),
            Self::total_variable(|r: &mut RoadInput| &mut r.total, names),
        ]
        .map(|v| v.lift(outer.clone()))
    }

    /// The total-road-height output, read from `field`.
    fn total_variable<D: 'static>(field: impl Lens<D, f64>, names: &RoadNames) -> Variable<D> {
        Variable::output(names.total, field)
            .unit("m")
            .display("mm")
            .depends_on(&[names.height])
            .describe(names.total_description)
    }
}

/// The road under one wheel: inputs plus the built-in test road.
#[derive(Debug, Clone, Default)]
pub struct WheelRoad {
    pub input: RoadInput,
    pub test: TestRoad,
    /// When the wheel passes the test road (derived from its parameters by `update`).
    passage: Passage,
    /// Total road height last reported [m] (output).
    pub total_height: f64,
}

impl WheelRoad {
    /// Derives what depends on the test-road parameters alone: call after any of them changed.
    pub fn update(&mut self) {
        self.passage = self.test.passage(0.0);
    }

    /// Road height [m] and rate [m/s] under the tire at time `t` [s].
    pub fn at(&self, t: f64) -> (f64, f64) {
        self.input.plus(self.test.during(t, self.passage))
    }

    /// The first time after `t` [s] where the test road has a kink or a jump.
    pub fn next_breakpoint(&self, t: f64) -> Option<f64> {
        self.test.next_breakpoint(t, self.passage)
    }

    /// Whether only the inputs act throughout the open interval (start, end) [s]: the test road is
    /// flat there.
    pub fn is_held_during(&self, start: f64, end: f64) -> bool {
        self.test.is_flat_during(start, end, self.passage)
    }

    /// The road's inputs, test-road parameters and total-height output, for a model holding it at `outer`.
    pub fn variables<M: 'static>(outer: impl Lens<M, WheelRoad>) -> Vec<Variable<M>> {
        let defaults = TestRoad {
            shape: TestRoadShape::Bump,
            height: 0.05,
            length: 2.0,
            vehicle_speed: 10.0,
            start: 0.5,
        };
        let names = road_names!("", "");
        let [height, rate, _] = RoadInput::variables(|r: &mut WheelRoad| &mut r.input, &names);
        let mut variables = vec![height, rate];
        variables.extend(TestRoad::variables(|r: &mut WheelRoad| &mut r.test, &defaults, &ONE_WHEEL));
        variables.push(RoadInput::total_variable(|r: &mut WheelRoad| &mut r.total_height, &names));
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bump_is_a_half_sine() {
        let (top, slope_at_top) = half_sine_bump(1.0, 0.05, 2.0);
        assert!((top - 0.05).abs() < 1e-15 && slope_at_top.abs() < 1e-15);
        assert_eq!(half_sine_bump(-0.1, 0.05, 2.0), (0.0, 0.0));
        assert_eq!(half_sine_bump(2.1, 0.05, 2.0), (0.0, 0.0));
    }

    /// A wheel `behind` metres back sees the front wheel's road behind/speed later; its kinks are
    /// reported there, and just inside a kink the road is on the side of the substep.
    #[test]
    fn rear_wheel_sees_the_road_later() {
        let road = TestRoad {
            shape: TestRoadShape::Bump,
            height: 0.05,
            length: 2.0,
            vehicle_speed: 10.0,
            start: 0.5,
        };
        let rear_wheel = road.passage(2.5);
        let at = |t: f64| road.during(t, rear_wheel);
        let (front, rear) = (road.during(0.6, road.passage(0.0)), at(0.85));
        assert!((front.0 - rear.0).abs() < 1e-15 && (front.1 - rear.1).abs() < 1e-12);
        let reach = road.next_breakpoint(0.6, rear_wheel).unwrap();
        assert!((reach - 0.75).abs() < 1e-15);
        assert_eq!(at(reach.next_down()), (0.0, 0.0));
        assert!(at(reach.next_up()).1 > 0.07);
        let end = road.next_breakpoint(reach, rear_wheel).unwrap();
        assert!(at(end.next_down()).1 < -0.07);
        assert_eq!(at(end.next_up()), (0.0, 0.0));
        assert_eq!(road.next_breakpoint(end, rear_wheel), None);
    }

    #[test]
    fn track_gains() {
        assert_eq!([TestRoadTracks::Both.gain(0.7), TestRoadTracks::Both.gain(-0.7)], [1.0, 1.0]);
        assert_eq!([TestRoadTracks::Left.gain(0.7), TestRoadTracks::Left.gain(-0.7)], [1.0, 0.0]);
        assert_eq!([TestRoadTracks::Twist.gain(0.7), TestRoadTracks::Twist.gain(-0.7)], [1.0, -1.0]);
        assert_eq!(TestRoadTracks::Twist.gain(0.0), 1.0);
    }
}
