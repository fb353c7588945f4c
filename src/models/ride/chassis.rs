//! The linear ride model that the half cars and the full car are made of (book §2.4–2.7): a rigid
//! body (bounce z, and pitch θ and roll φ where the model has them) on wheel stations, each a
//! suspension spring and damper down to a wheel mass with a tire spring and damper to the road (or,
//! without wheel masses, straight to the road), plus anti-roll bars across an axle.
//!
//! With the generalised coordinates q = [z, θ, φ, z_u1, …] measured from static equilibrium,
//!
//! ```text
//! M q'' + C q' + K q = K_r z_r + C_r z_r'
//! ```
//!
//! where every spring-damper element with deflection d = a·q − b·z_r adds k a aᵀ to K, c a aᵀ to C,
//! k a bᵀ to K_r and c a bᵀ to C_r (its force k d + c d' acts against d). The deflections are the
//! book's: the body point above station i moves z − x_i θ + y_i φ (x_i ahead of, y_i left of the
//! centre of gravity; ISO 8855: pitch > 0 nose down, roll > 0 lifts the left side), the suspension
//! deflects by that minus z_ui, the tire by z_ui − z_ri, and an anti-roll bar twists by the
//! difference of left and right suspension deflection over the track width.

use super::axle::{Body, CornerNames};
use super::corner::Suspension;
use super::modes::{modes, not_finite, Mode};
use crate::model::{Lens, StateVariable, Variable};
use crate::models::held::Held;
use crate::road::{Passage, RoadInput, TestRoad, TestRoadTracks, SEVERAL_WHEELS};
use crate::units::STANDARD_GRAVITY;
use nalgebra::{DMatrix, SMatrix, SVector};

/// One wheel station: where it sits under the body and what connects it to the road.
#[derive(Debug, Clone)]
pub struct Station {
    /// Ahead of the centre of gravity [m] (front axle +l_f, rear axle −l_r).
    pub x: f64,
    /// Left of the centre line [m].
    pub y: f64,
    /// Wheels moving together at the station (2 for an axle of a pitch-plane model); the station's
    /// springs, dampers and wheel mass are those of one wheel times this number.
    pub wheels: f64,
    /// Spring and damper of one wheel's suspension.
    pub suspension: Suspension,
    /// Mass [kg] and tire of one wheel; None: the suspension stands on the road (rigid tire).
    pub wheel: Option<(f64, Suspension)>,
}

/// An anti-roll bar between a left and a right station of one axle.
#[derive(Debug, Clone, Copy)]
pub struct AntiRollBar {
    pub left: usize,
    pub right: usize,
    /// Torsional stiffness [N m/rad].
    pub stiffness: f64,
}

/// Which degrees of freedom a model has and how its stations are named.
#[derive(Debug, Clone, Copy)]
pub struct Layout<const W: usize> {
    pub corners: [CornerNames; W],
    pub pitch: bool,
    pub roll: bool,
    /// Whether the stations have wheel masses.
    pub wheels: bool,
}

impl<const W: usize> Layout<W> {
    /// Index of pitch and roll in q.
    fn rotations(&self) -> (Option<usize>, Option<usize>) {
        let pitch = self.pitch.then_some(1);
        (pitch, self.roll.then_some(1 + usize::from(self.pitch)))
    }

    /// Index in q of the wheel of station `i`, if stations have wheels.
    fn wheel(&self, i: usize) -> Option<usize> {
        self.wheels.then_some(1 + usize::from(self.pitch) + usize::from(self.roll) + i)
    }

    /// The states x = [q, q'] as variables (`S` = 2 N entries): bounce, pitch and roll where the model
    /// has them and each station's wheel, then their rates. They are the motion outputs themselves.
    pub const fn state_variables<const S: usize>(&self) -> [StateVariable; S] {
        let mut q = [BOUNCE_STATES; 3];
        let mut body = 1;
        if self.pitch {
            q[body] = PITCH_STATES;
            body += 1;
        }
        if self.roll {
            q[body] = ROLL_STATES;
            body += 1;
        }
        let wheels = if self.wheels { W } else { 0 };
        assert!(S == 2 * (body + wheels), "S must be twice the degrees of freedom of the layout");
        let mut states = [BOUNCE_STATES[0]; S];
        let mut i = 0;
        while i < body + wheels {
            let [displacement, velocity] = if i < body { q[i] } else { self.corners[i - body].wheel_states };
            states[i] = displacement;
            states[S / 2 + i] = velocity;
            i += 1;
        }
        states
    }
}

/// Displacement and velocity of bounce, pitch and roll as states: the outputs of BOUNCE, PITCH, ROLL.
const BOUNCE_STATES: [StateVariable; 2] = [
    crate::state_variable!(
        "body_displacement",
        "m",
        "m/s",
        "Body vertical displacement at the centre of gravity from static equilibrium, up positive"
    ),
    crate::state_variable!(
        "body_velocity",
        "m/s",
        "m/s2",
        "Body vertical velocity at the centre of gravity, up positive"
    ),
];
const PITCH_STATES: [StateVariable; 2] = [
    crate::state_variable!(
        "pitch_angle",
        "rad",
        "rad/s",
        "Body pitch angle from static equilibrium, positive nose down (ISO 8855)"
    ),
    crate::state_variable!("pitch_rate", "rad/s", "rad/s2", "Body pitch rate, positive nose down"),
];
const ROLL_STATES: [StateVariable; 2] = [
    crate::state_variable!(
        "roll_angle",
        "rad",
        "rad/s",
        "Body roll angle from static equilibrium, positive lifting the left side (ISO 8855)"
    ),
    crate::state_variable!("roll_rate", "rad/s", "rad/s2", "Body roll rate, positive lifting the left side"),
];

/// Displacement, velocity and acceleration of one body degree of freedom.
#[derive(Debug, Clone, Copy, Default)]
struct Motion {
    displacement: f64,
    velocity: f64,
    acceleration: f64,
}

/// The outputs of one station.
#[derive(Debug, Clone, Default)]
struct CornerOutputs {
    suspension_travel: f64,
    tire_deflection: f64,
    dynamic_tire_load: f64,
    tire_load: f64,
    body_acceleration: f64,
    wheel_displacement: f64,
    wheel_velocity: f64,
    wheel_acceleration: f64,
}

/// A linear deflection d = a·q − b·z_r.
#[derive(Debug, Clone, Copy)]
struct Deflection<const N: usize, const W: usize> {
    a: SVector<f64, N>,
    b: SVector<f64, W>,
}

/// The most nonzero coefficients of a station's rows: bounce, pitch, roll and its wheel.
const STATION_TERMS: usize = 4;

/// The nonzero coefficients of a row of q, in index order, for the outputs: a station's rows have
/// at most four of a full car's seven, so the dot product skips the zero products. Unused terms are
/// (0, 0.0).
#[derive(Debug, Clone, Copy, Default)]
struct Terms {
    terms: [(usize, f64); STATION_TERMS],
}

impl Terms {
    /// The nonzero entries of `row`; a station's rows have at most [`STATION_TERMS`].
    fn of_row<const N: usize>(row: &SVector<f64, N>) -> Self {
        let mut terms = Terms::default();
        let mut nonzero = row.iter().enumerate().filter(|(_, c)| **c != 0.0);
        for (slot, (i, &c)) in terms.terms.iter_mut().zip(nonzero.by_ref()) {
            *slot = (i, c);
        }
        assert!(nonzero.next().is_none(), "a station row has at most {STATION_TERMS} terms");
        terms
    }

    fn dot<const N: usize>(&self, q: &SVector<f64, N>) -> f64 {
        self.terms.iter().fold(0.0, |sum, &(i, c)| sum + c * q[i])
    }
}

/// A deflection of one station, a·q − b z_r with b a multiple of the station's own road (as
/// [`Deflection`], which its rows come from), for the outputs.
#[derive(Debug, Clone, Copy, Default)]
struct StationDeflection {
    a: Terms,
    road: f64,
}

impl StationDeflection {
    /// `d` of station `i`.
    fn of_station<const N: usize, const W: usize>(d: &Deflection<N, W>, i: usize) -> Self {
        assert!((0..W).all(|j| j == i || d.b[j] == 0.0), "a station's deflection sees its own road only");
        StationDeflection { a: Terms::of_row(&d.a), road: d.b[i] }
    }

    /// The deflection at coordinates `q` on the station's road `road`.
    fn of<const N: usize>(&self, q: &SVector<f64, N>, road: f64) -> f64 {
        self.a.dot(q) - self.road * road
    }
}

/// The ride model with N degrees of freedom on W stations: matrices, road, outputs.
#[derive(Debug, Clone)]
pub struct Chassis<const N: usize, const W: usize> {
    pub test_road: TestRoad,
    pub tracks: TestRoadTracks,
    pub roads: [RoadInput; W],
    /// External roll moment on the body [N m] (input; models with roll only), e.g. m a_y h in a turn.
    roll_moment: f64,
    /// The generalised force of a unit roll moment (zero without roll).
    roll_direction: SVector<f64, N>,
    bounce: Motion,
    pitch: Motion,
    roll: Motion,
    corners: [CornerOutputs; W],
    modes: [Mode; N],
    rotations: (Option<usize>, Option<usize>),
    /// The diagonal of M⁻¹ (M is diagonal: masses and inertias, no products of inertia).
    mass_inverse: SVector<f64, N>,
    damping: SMatrix<f64, N, N>,
    stiffness: SMatrix<f64, N, N>,
    road_stiffness: SMatrix<f64, N, W>,
    road_damping: SMatrix<f64, N, W>,
    /// Coefficients of the body point above each station.
    body_point: [Terms; W],
    /// The suspension deflection at each station.
    suspension: [StationDeflection; W],
    /// What carries each wheel's load to the road (the tire, or the suspension without wheel mass),
    /// for one wheel, and its deflection.
    contact: [(Suspension, StationDeflection); W],
    wheel: [Option<usize>; W],
    /// Static load of one wheel [N].
    static_load: [f64; W],
    /// When each station passes the test road (its distance behind the front axle over the speed).
    passages: [Passage; W],
    /// The span of all passages: outside it no station sees the test road.
    passage_span: Passage,
    /// The test road last evaluated for each station, by time: RK4's two middle stages share one.
    test_road_held: [Held<1, (f64, f64)>; W],
    /// The share of the test road each station sees (`test_road_tracks` at its lateral position).
    test_road_gain: [f64; W],
}

impl<const N: usize, const W: usize> Default for Chassis<N, W> {
    fn default() -> Self {
        Chassis {
            test_road: TestRoad::default(),
            tracks: TestRoadTracks::default(),
            roads: std::array::from_fn(|_| RoadInput::default()),
            roll_moment: 0.0,
            roll_direction: SVector::zeros(),
            bounce: Motion::default(),
            pitch: Motion::default(),
            roll: Motion::default(),
            corners: std::array::from_fn(|_| CornerOutputs::default()),
            modes: [Mode::default(); N],
            rotations: (None, None),
            mass_inverse: SVector::zeros(),
            damping: SMatrix::zeros(),
            stiffness: SMatrix::zeros(),
            road_stiffness: SMatrix::zeros(),
            road_damping: SMatrix::zeros(),
            body_point: [Terms::default(); W],
            suspension: [StationDeflection::default(); W],
            contact: std::array::from_fn(|_| (Suspension::default(), StationDeflection::default())),
            wheel: [None; W],
            static_load: [0.0; W],
            test_road_gain: [0.0; W],
            passages: [Passage::default(); W],
            passage_span: Passage::default(),
            test_road_held: std::array::from_fn(|_| Held::default()),
        }
    }
}

/// Accumulates M, C, K, K_r and C_r element by element.
struct Assembly<const N: usize, const W: usize> {
    mass: SMatrix<f64, N, N>,
    damping: SMatrix<f64, N, N>,
    stiffness: SMatrix<f64, N, N>,
    road_stiffness: SMatrix<f64, N, W>,
    road_damping: SMatrix<f64, N, W>,
}

impl<const N: usize, const W: usize> Assembly<N, W> {
    /// A spring k and damper c on deflection d.
    fn element(&mut self, d: &Deflection<N, W>, k: f64, c: f64) {
        self.stiffness += k * d.a * d.a.transpose();
        self.damping += c * d.a * d.a.transpose();
        self.road_stiffness += k * d.a * d.b.transpose();
        self.road_damping += c * d.a * d.b.transpose();
    }
}

fn unit<const D: usize>(i: usize) -> SVector<f64, D> {
    let mut e = SVector::zeros();
    e[i] = 1.0;
    e
}

fn dynamic<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_column_slice(R, C, m.as_slice())
}

impl<const N: usize, const W: usize> Chassis<N, W> {
    /// Err if the modes of `body` on `stations` with `bars` are not finite (what `validate` checks).
    pub fn check(
        layout: &Layout<W>,
        body: &Body,
        stations: &[Station; W],
        bars: &[AntiRollBar],
    ) -> Result<(), String> {
        if Self::default().assemble(layout, body, stations, bars) {
            Ok(())
        } else {
            Err(not_finite("the body, suspension and tire parameters"))
        }
    }

    /// Builds the matrices of the body on `stations` (in the order of `layout.corners`), with anti-roll
    /// `bars`; then the modes and the static wheel loads. Returns whether every mode is finite
    /// (otherwise the modes read 0).
    pub fn assemble(
        &mut self,
        layout: &Layout<W>,
        body: &Body,
        stations: &[Station; W],
        bars: &[AntiRollBar],
    ) -> bool {
        let rotations = layout.rotations();
        let mut m = Assembly {
            mass: SMatrix::zeros(),
            damping: SMatrix::zeros(),
            stiffness: SMatrix::zeros(),
            road_stiffness: SMatrix::zeros(),
            road_damping: SMatrix::zeros(),
        };
        let mut gravity = SVector::<f64, N>::zeros();
        m.mass[(0, 0)] = body.mass;
        gravity[0] = -body.mass * STANDARD_GRAVITY;
        if let Some(pitch) = rotations.0 {
            m.mass[(pitch, pitch)] = body.pitch_inertia;
        }
        if let Some(roll) = rotations.1 {
            m.mass[(roll, roll)] = body.roll_inertia;
        }
        let front = stations.iter().map(|s| s.x).fold(f64::NEG_INFINITY, f64::max);
        let mut suspension = [Deflection { a: SVector::zeros(), b: SVector::zeros() }; W];
        for (i, s) in stations.iter().enumerate() {
            // The body point above the station: z − x θ + y φ.
            let mut point = unit::<N>(0);
            if let Some(pitch) = rotations.0 {
                point[pitch] = -s.x;
            }
            if let Some(roll) = rotations.1 {
                point[roll] = s.y;
            }
            let road = Deflection { a: SVector::zeros(), b: unit::<W>(i) };
            let wheel = layout.wheel(i).zip(s.wheel.clone());
            self.wheel[i] = wheel.as_ref().map(|(w, _)| *w);
            let contact;
            suspension[i] = match wheel {
                // Suspension: body point minus wheel; tire: wheel minus road.
                Some((w, (mass, tire))) => {
                    m.mass[(w, w)] = s.wheels * mass;
                    gravity[w] = -s.wheels * mass * STANDARD_GRAVITY;
                    let tire_deflection = Deflection { a: unit::<N>(w), ..road };
                    m.element(&tire_deflection, s.wheels * tire.stiffness, s.wheels * tire.damping);
                    contact = (tire, tire_deflection);
                    Deflection { a: point - unit::<N>(w), b: SVector::zeros() }
                }
                // Suspension: body point minus road.
                None => {
                    let deflection = Deflection { a: point, ..road };
                    contact = (s.suspension.clone(), deflection);
                    deflection
                }
            };
            m.element(&suspension[i], s.wheels * s.suspension.stiffness, s.wheels * s.suspension.damping);
            self.suspension[i] = StationDeflection::of_station(&suspension[i], i);
            self.contact[i] = (contact.0, StationDeflection::of_station(&contact.1, i));
            self.body_point[i] = Terms::of_row(&point);
            self.test_road_gain[i] = self.tracks.gain(s.y);
            self.passages[i] = self.test_road.passage(front - s.x);
        }
        self.passage_span = self.passages.into_iter().reduce(Passage::spanning).unwrap_or_default();
        self.test_road_held = std::array::from_fn(|_| Held::default());
        for bar in bars {
            // Roll angle of the axle's suspension: (d_left − d_right) / track.
            let (left, right) = (&suspension[bar.left], &suspension[bar.right]);
            let track = stations[bar.left].y - stations[bar.right].y;
            let twist = Deflection { a: (left.a - right.a) / track, b: (left.b - right.b) / track };
            m.element(&twist, bar.stiffness, 0.0);
        }
        let found = modes(&dynamic(&m.mass), &dynamic(&m.damping), &dynamic(&m.stiffness));
        match &found {
            Some(found) => self.modes.copy_from_slice(found),
            None => self.modes = [Mode::default(); N],
        }
        // Static equilibrium under gravity, K q_s = G, gives the static wheel loads.
        let static_q: SVector<f64, N> = dynamic(&m.stiffness)
            .lu()
            .solve(&dynamic(&gravity))
            .map_or(SVector::repeat(f64::NAN), |q| SVector::from_column_slice(q.as_slice()));
        for (load, (contact, d)) in self.static_load.iter_mut().zip(&self.contact) {
            *load = -contact.stiffness * d.of(&static_q, 0.0);
        }
        self.mass_inverse = m.mass.diagonal().map(f64::recip);
        (self.damping, self.stiffness) = (m.damping, m.stiffness);
        (self.road_stiffness, self.road_damping) = (m.road_stiffness, m.road_damping);
        self.roll_direction = rotations.1.map_or(SVector::zeros(), unit::<N>);
        self.rotations = rotations;
        found.is_some()
    }

    /// Road height and rate under every station at time `t`: inputs plus the test road. Stations on
    /// one axle are the same distance behind the front axle and share one test-road evaluation (a
    /// sine road's sin and cos). Where the test road is flat under all of them, only the inputs
    /// remain.
    fn road(&self, t: f64) -> (SVector<f64, W>, SVector<f64, W>) {
        if self.test_road.is_flat(t, self.passage_span) {
            let inputs = self.roads.each_ref().map(|road| road.plus((0.0, 0.0)));
            return (SVector::from_fn(|i, _| inputs[i].0), SVector::from_fn(|i, _| inputs[i].1));
        }
        let (mut height, mut rate) = (SVector::zeros(), SVector::zeros());
        let mut previous: Option<(Passage, (f64, f64))> = None;
        for i in 0..W {
            let passage = self.passages[i];
            let (h, r) = match previous {
                Some((same, road)) if same == passage => road,
                _ => self.test_road_held[i].of([t], |[t]| self.test_road.during(t, passage)),
            };
            previous = Some((passage, (h, r)));
            let gain = self.test_road_gain[i];
            (height[i], rate[i]) = self.roads[i].plus((gain * h, gain * r));
        }
        (height, rate)
    }

    /// q'' = M⁻¹ (K_r z_r + C_r z_r' − C q' − K q + f), with f the external roll moment; M⁻¹ is
    /// diagonal, applied entry by entry (the forces' exact left/right cancellation is kept).
    fn accelerations(
        &self,
        q: &SVector<f64, N>,
        v: &SVector<f64, N>,
        (road, road_rate): &(SVector<f64, W>, SVector<f64, W>),
    ) -> SVector<f64, N> {
        let forces = self.road_stiffness * road + self.road_damping * road_rate
            - self.damping * v
            - self.stiffness * q
            + self.roll_direction * self.roll_moment;
        forces.component_mul(&self.mass_inverse)
    }

    fn split(x: &[f64]) -> (SVector<f64, N>, SVector<f64, N>) {
        (SVector::from_column_slice(&x[..N]), SVector::from_column_slice(&x[N..2 * N]))
    }

    /// The first kink of the test road after `t` under any station that sees it.
    pub fn next_breakpoint(&self, t: f64) -> Option<f64> {
        (0..W)
            .filter(|&i| self.test_road_gain[i] != 0.0)
            .filter_map(|i| self.test_road.next_breakpoint(t, self.passages[i]))
            .min_by(f64::total_cmp)
    }

    /// dx = [q', q''] of the states x = [q, q'].
    fn write_derivatives(v: &SVector<f64, N>, a: &SVector<f64, N>, dx: &mut [f64]) {
        dx[..N].copy_from_slice(v.as_slice());
        dx[N..2 * N].copy_from_slice(a.as_slice());
    }

    pub fn derivatives(&self, t: f64, x: &[f64], dx: &mut [f64]) {
        let (q, v) = Self::split(x);
        let a = self.accelerations(&q, &v, &self.road(t));
        Self::write_derivatives(&v, &a, dx);
    }

    /// The derivatives with nothing but the states acting: q'' = −M⁻¹ (C q' + K q).
    pub fn unforced_derivatives(&self, x: &[f64], dx: &mut [f64]) {
        let (q, v) = Self::split(x);
        let a = (-(self.damping * v) - self.stiffness * q).component_mul(&self.mass_inverse);
        Self::write_derivatives(&v, &a, dx);
    }

    /// Whether the forcing (the road inputs and the roll moment, held over a step) is all that acts
    /// throughout (start, end) [s]: the test road is flat under every station.
    pub fn forcing_held(&self, start: f64, end: f64) -> bool {
        self.test_road.is_flat_during(start, end, self.passage_span)
    }

    /// The outputs at (t, x), and in `derivatives` (if Some) dx/dt there, computed on the way.
    pub fn outputs_at(&mut self, t: f64, x: &[f64], derivatives: Option<&mut [f64]>) {
        let (q, v) = Self::split(x);
        let road = self.road(t);
        let a = self.accelerations(&q, &v, &road);
        if let Some(dx) = derivatives {
            Self::write_derivatives(&v, &a, dx);
        }
        let motion = |i: usize| Motion { displacement: q[i], velocity: v[i], acceleration: a[i] };
        self.bounce = motion(0);
        if let Some(i) = self.rotations.0 {
            self.pitch = motion(i);
        }
        if let Some(i) = self.rotations.1 {
            self.roll = motion(i);
        }
        let (height, rate) = &road;
        for i in 0..W {
            let (contact, d) = &self.contact[i];
            let wheel = self.wheel[i].map_or(Motion::default(), motion);
            let dynamic_load = contact.force(d.of(&q, height[i]), d.of(&v, rate[i]));
            self.corners[i] = CornerOutputs {
                suspension_travel: self.suspension[i].of(&q, height[i]),
                tire_deflection: wheel.displacement - height[i],
                dynamic_tire_load: dynamic_load,
                tire_load: self.static_load[i] + dynamic_load,
                body_acceleration: self.body_point[i].dot(&a),
                wheel_displacement: wheel.displacement,
                wheel_velocity: wheel.velocity,
                wheel_acceleration: wheel.acceleration,
            };
            self.roads[i].total = height[i];
        }
    }

    /// The test road, the road inputs, the outputs and the calculated modes, laid out as `layout`
    /// says, for a model holding the chassis at `outer`.
    pub fn variables<M: 'static>(
        outer: impl Lens<M, Chassis<N, W>>,
        layout: &Layout<W>,
        test_road: &TestRoad,
        tracks: TestRoadTracks,
    ) -> Vec<Variable<M>> {
        type C<const N: usize, const W: usize> = Chassis<N, W>;
        let mut own: Vec<Variable<C<N, W>>> =
            TestRoad::variables(|c: &mut C<N, W>| &mut c.test_road, test_road, &SEVERAL_WHEELS);
        if layout.roll {
            own.push(
                Variable::parameter("test_road_tracks", tracks, |c: &mut C<N, W>| &mut c.tracks)
                    .describe("Which wheels see the test road: both tracks alike, the left track only, or chassis twist (left up, right down)"),
            );
        }
        let mut totals = Vec::new();
        for (i, names) in layout.corners.iter().enumerate() {
            let [height, rate, total] =
                RoadInput::variables(move |c: &mut C<N, W>| &mut c.roads[i], &names.road);
            own.extend([height, rate]);
            totals.push(total);
        }
        // Without wheel masses the suspension dampers act on the road: the body feels every road input.
        let all_roads: Vec<&'static str> =
            layout.corners.iter().flat_map(|n| [n.road.height, n.road.rate]).collect();
        let body_inputs: &[&'static str] = if layout.wheels { &[] } else { &all_roads };
        // A roll moment accelerates the roll, and so every body point off the centre line, directly.
        let mut rolled = body_inputs.to_vec();
        if layout.roll {
            own.push(
                Variable::input("roll_moment", 0.0, |c: &mut C<N, W>| &mut c.roll_moment)
                    .unit("N.m")
                    .describe("External roll moment on the body, positive lifting the left side (for example m a_y h in a steady turn)"),
            );
            rolled.push("roll_moment");
        }
        let motions: [(bool, MotionNames, MotionField<N, W>, &[&'static str]); 3] = [
            (true, BOUNCE, |c| &mut c.bounce, body_inputs),
            (layout.pitch, PITCH, |c| &mut c.pitch, body_inputs),
            (layout.roll, ROLL, |c| &mut c.roll, &rolled),
        ];
        for (_, names, field, feedthrough) in motions.into_iter().filter(|m| m.0) {
            own.extend(Motion::variables(names, feedthrough).into_iter().map(|v| v.lift(field)));
        }
        for (i, names) in layout.corners.iter().enumerate() {
            let corner = CornerOutputs::variables(names, layout.wheels, &rolled);
            own.extend(corner.into_iter().map(|v| v.lift(move |c: &mut C<N, W>| &mut c.corners[i])));
        }
        own.extend(totals);
        for (i, (frequency, damping_ratio)) in MODES.iter().take(N).enumerate() {
            own.extend([
                Variable::calculated(frequency.0, move |c: &mut C<N, W>| &mut c.modes[i].frequency)
                    .unit("Hz")
                    .tunable()
                    .describe(frequency.1),
                Variable::calculated(damping_ratio.0, move |c: &mut C<N, W>| &mut c.modes[i].damping_ratio)
                    .unit("1")
                    .tunable()
                    .describe(damping_ratio.1),
            ]);
        }
        own.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

/// The `Model` methods of a ride model that leave the dynamics to its chassis at `self.$path`.
macro_rules! chassis_dynamics {
    ($($path:tt)+) => {
        /// M q'' + C q' + K q = forces linear in the road inputs.
        const LINEAR: bool = true;

        fn next_breakpoint(&self, t: f64) -> Option<f64> {
            self.$($path)+.next_breakpoint(t)
        }

        fn derivatives(&self, t: f64, x: &[f64], dx: &mut [f64]) {
            self.$($path)+.derivatives(t, x, dx);
        }

        fn unforced_derivatives(&self, x: &[f64], dx: &mut [f64]) -> bool {
            self.$($path)+.unforced_derivatives(x, dx);
            true
        }

        fn forcing_held(&self, start: f64, end: f64) -> bool {
            self.$($path)+.forcing_held(start, end)
        }

        crate::models::outputs_with_derivatives!($($path)+);
    };
}
pub(crate) use chassis_dynamics;

/// A 50 mm, 2 m half-sine bump at 36 km/h, reached by the front wheels at 0.5 s.
pub const BUMP_AT_SPEED: TestRoad = TestRoad {
    shape: crate::road::TestRoadShape::Bump,
    height: 0.05,
    length: 2.0,
    vehicle_speed: 10.0,
    start: 0.5,
};

/// (name, unit, description) of displacement, velocity and acceleration.
type MotionNames = [(&'static str, &'static str, &'static str); 3];
type MotionField<const N: usize, const W: usize> = fn(&mut Chassis<N, W>) -> &mut Motion;

const BOUNCE: MotionNames = [
    (
        "body_displacement",
        "m",
        "Body vertical displacement at the centre of gravity from static equilibrium, up positive",
    ),
    ("body_velocity", "m/s", "Body vertical velocity at the centre of gravity, up positive"),
    (
        "body_acceleration",
        "m/s2",
        "Body vertical acceleration at the centre of gravity, up positive (ride comfort)",
    ),
];
const PITCH: MotionNames = [
    ("pitch_angle", "rad", "Body pitch angle from static equilibrium, positive nose down (ISO 8855)"),
    ("pitch_rate", "rad/s", "Body pitch rate, positive nose down"),
    ("pitch_acceleration", "rad/s2", "Body pitch acceleration, positive nose down"),
];
const ROLL: MotionNames = [
    (
        "roll_angle",
        "rad",
        "Body roll angle from static equilibrium, positive lifting the left side (ISO 8855)",
    ),
    ("roll_rate", "rad/s", "Body roll rate, positive lifting the left side"),
    ("roll_acceleration", "rad/s2", "Body roll acceleration, positive lifting the left side"),
];

/// Display units of displacement, velocity and acceleration, by unit.
fn display_unit(unit: &str) -> &'static str {
    match unit {
        "m" => "mm",
        "rad" => "deg",
        "rad/s" => "deg/s",
        "rad/s2" => "deg/s2",
        _ => "",
    }
}

impl Motion {
    fn variables(names: MotionNames, feedthrough: &[&'static str]) -> Vec<Variable<Motion>> {
        let fields: [fn(&mut Motion) -> &mut f64; 3] =
            [|m| &mut m.displacement, |m| &mut m.velocity, |m| &mut m.acceleration];
        names
            .into_iter()
            .zip(fields)
            .enumerate()
            .map(|(i, ((name, unit, description), field))| {
                let variable = Variable::output(name, field).unit(unit).describe(description);
                let variable = if i == 2 { variable.depends_on(feedthrough) } else { variable };
                match display_unit(unit) {
                    "" => variable,
                    display => variable.display(display),
                }
            })
            .collect()
    }
}

impl CornerOutputs {
    /// The station's outputs. `body_inputs` feed the body acceleration above the station directly (the
    /// road inputs without wheel masses, a roll moment).
    fn variables(
        names: &CornerNames,
        wheels: bool,
        body_inputs: &[&'static str],
    ) -> Vec<Variable<CornerOutputs>> {
        let own = [names.road.height, names.road.rate];
        let height: &[&'static str] = &own[..1];
        let output = |(name, description): (&'static str, &'static str),
                      field: fn(&mut CornerOutputs) -> &mut f64| {
            Variable::output(name, field).describe(description)
        };
        let mut variables = vec![
            output(names.suspension_travel, |c| &mut c.suspension_travel)
                .unit("m")
                .display("mm")
                .depends_on(if wheels { &[] } else { height }),
            output(names.body_acceleration, |c| &mut c.body_acceleration)
                .unit("m/s2")
                .depends_on(body_inputs),
        ];
        if wheels {
            variables.extend([
                output(names.wheel_displacement, |c| &mut c.wheel_displacement).unit("m").display("mm"),
                output(names.wheel_velocity, |c| &mut c.wheel_velocity).unit("m/s"),
                output(names.wheel_acceleration, |c| &mut c.wheel_acceleration).unit("m/s2").depends_on(&own),
                output(names.tire_deflection, |c| &mut c.tire_deflection)
                    .unit("m")
                    .display("mm")
                    .depends_on(height),
            ]);
        }
        variables.extend([
            output(names.dynamic_tire_load, |c| &mut c.dynamic_tire_load).unit("N").depends_on(&own),
            output(names.tire_load, |c| &mut c.tire_load).unit("N").depends_on(&own),
        ]);
        variables
    }
}

/// Names and descriptions of the calculated modes, lowest frequency first.
macro_rules! mode_names {
    ($($i:literal),+) => {
        [$((
            (
                concat!("natural_frequency_", $i),
                concat!("Natural frequency |lambda|/(2 pi) of mode ", $i, " (numbered by rising frequency) of the damped system, from the eigenvalues of its state matrix"),
            ),
            (
                concat!("damping_ratio_", $i),
                concat!("Damping ratio -Re(lambda)/|lambda| of mode ", $i, "; follows the tunable suspension damping"),
            ),
        )),+]
    };
}

type NameAndDescription = (&'static str, &'static str);
const MODES: [(NameAndDescription, NameAndDescription); 7] = mode_names!("1", "2", "3", "4", "5", "6", "7");

#[cfg(test)]
mod tests {
    use super::super::axle::{AxleParts, FRONT_LEFT, FRONT_RIGHT, REAR_LEFT, REAR_RIGHT};
    use super::super::commonroad::{AXLES, BODY, FRONT, REAR};
    use super::super::two_axle::TwoAxleCar;
    use super::*;

    /// CommonRoad vehicle 2 as a full car.
    fn full_car() -> Chassis<7, 4> {
        let layout = Layout {
            corners: [FRONT_LEFT, FRONT_RIGHT, REAR_LEFT, REAR_RIGHT],
            pitch: true,
            roll: true,
            wheels: true,
        };
        let mut car =
            TwoAxleCar { body: BODY, axles: AXLES, front: FRONT, rear: REAR, chassis: Chassis::default() };
        car.update(&layout, AxleParts::Track);
        car.chassis
    }

    /// Springs and dampers give symmetric K and C (Maxwell–Betti), and the static wheel loads carry
    /// the whole weight, split front/rear by the lever rule.
    #[test]
    fn matrices_are_symmetric_and_static_loads_carry_the_weight() {
        let c = full_car();
        assert!((c.stiffness - c.stiffness.transpose()).abs().max() < 1e-9 * c.stiffness.abs().max());
        assert!((c.damping - c.damping.transpose()).abs().max() < 1e-9 * c.damping.abs().max());
        let weight = (BODY.mass + 2.0 * FRONT.unsprung_mass + 2.0 * REAR.unsprung_mass) * STANDARD_GRAVITY;
        assert!((c.static_load.iter().sum::<f64>() / weight - 1.0).abs() < 1e-12);
        let front = BODY.mass * STANDARD_GRAVITY * AXLES.rear / (2.0 * (AXLES.front + AXLES.rear))
            + FRONT.unsprung_mass * STANDARD_GRAVITY;
        assert!(
            (c.static_load[0] / front - 1.0).abs() < 1e-12 && (c.static_load[1] / front - 1.0).abs() < 1e-12
        );
    }

    /// At rest on a flat road nothing moves; a wheel's road enters only that wheel's equation.
    #[test]
    fn road_acts_on_its_own_wheel() {
        let mut c = full_car();
        c.test_road.shape = crate::road::TestRoadShape::External;
        let (mut x, mut dx) = ([0.0; 14], [1.0; 14]);
        c.derivatives(0.0, &x, &mut dx);
        assert!(dx.iter().all(|&d| d == 0.0));
        c.roads[2].height = 0.01;
        c.derivatives(0.0, &x, &mut dx);
        let moved: Vec<usize> = (0..14).filter(|&i| dx[i] != 0.0).collect();
        assert_eq!(moved, vec![7 + 5]);
        x[0] = 0.01;
        c.outputs_at(0.0, &x, None);
        assert!(c.corners[0].suspension_travel > 0.0 && c.corners[2].tire_deflection < 0.0);
    }
}
