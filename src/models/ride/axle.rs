//! Parameter groups and variable names shared by the half-car and full-car ride models: the body,
//! the axle positions, one axle's suspension, tire and anti-roll bar, and the names of every
//! per-corner variable.

use super::chassis::Station;
use super::corner::Suspension;
use crate::model::{Lens, StateVariable, Variable};
use crate::models::ranges::{Within, DAMPING, INERTIA, LENGTH, MASS, STIFFNESS, TORSIONAL_STIFFNESS};
use crate::road::RoadNames;

/// The sprung mass and its moments of inertia about its centre of gravity.
#[derive(Debug, Clone, Default)]
pub struct Body {
    /// [kg]
    pub mass: f64,
    /// About the lateral axis [kg m²].
    pub pitch_inertia: f64,
    /// About the longitudinal axis [kg m²].
    pub roll_inertia: f64,
}

impl Body {
    /// The body's parameters with the start values of `defaults`; inertias only for the rotations the
    /// model has.
    pub fn variables<M: 'static>(
        outer: impl Lens<M, Body>,
        defaults: &Body,
        pitch: bool,
        roll: bool,
    ) -> Vec<Variable<M>> {
        let mut variables: Vec<Variable<Body>> =
            vec![Variable::parameter("sprung_mass", defaults.mass, |b: &mut Body| &mut b.mass)
                .unit("kg")
                .within(MASS)
                .describe("Sprung (body) mass")];
        if pitch {
            variables.push(
                Variable::parameter("pitch_inertia", defaults.pitch_inertia, |b: &mut Body| {
                    &mut b.pitch_inertia
                })
                .unit("kg.m2")
                .within(INERTIA)
                .describe("Pitch moment of inertia of the sprung mass about its centre of gravity"),
            );
        }
        if roll {
            variables.push(
                Variable::parameter("roll_inertia", defaults.roll_inertia, |b: &mut Body| {
                    &mut b.roll_inertia
                })
                .unit("kg.m2")
                .within(INERTIA)
                .describe("Roll moment of inertia of the sprung mass about its centre of gravity"),
            );
        }
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

/// Where the axles are: distances from the sprung mass's centre of gravity.
#[derive(Debug, Clone, Default)]
pub struct AxlePositions {
    /// CG to front axle, l_f [m].
    pub front: f64,
    /// CG to rear axle, l_r [m].
    pub rear: f64,
    /// l_f + l_r [m] (calculated).
    pub wheelbase: f64,
}

impl AxlePositions {
    pub fn update(&mut self) {
        self.wheelbase = self.front + self.rear;
    }

    pub fn variables<M: 'static>(
        outer: impl Lens<M, AxlePositions>,
        defaults: &AxlePositions,
    ) -> Vec<Variable<M>> {
        let variables: Vec<Variable<AxlePositions>> = vec![
            Variable::parameter("cg_to_front_axle", defaults.front, |p: &mut AxlePositions| &mut p.front)
                .unit("m")
                .within(LENGTH)
                .describe(
                    "Longitudinal distance from the sprung mass's centre of gravity to the front axle, l_f",
                ),
            Variable::parameter("cg_to_rear_axle", defaults.rear, |p: &mut AxlePositions| &mut p.rear)
                .unit("m")
                .within(LENGTH)
                .describe(
                    "Longitudinal distance from the sprung mass's centre of gravity to the rear axle, l_r",
                ),
            Variable::calculated("wheelbase", |p: &mut AxlePositions| &mut p.wheelbase).unit("m").describe(
                "Wheelbase l_f + l_r; the rear wheels see the front wheels' road wheelbase/speed later",
            ),
        ];
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

/// One axle: suspension, tire and wheel of each of its wheels (left = right), anti-roll bar, track.
#[derive(Debug, Clone, Default)]
pub struct Axle {
    /// Spring and damper of each wheel's suspension.
    pub suspension: Suspension,
    /// The tire as a spring and damper between wheel centre and road.
    pub tire: Suspension,
    /// Of each wheel [kg].
    pub unsprung_mass: f64,
    /// Roll moment per radian of the axle's suspension roll angle [N m/rad].
    pub anti_roll_bar: f64,
    /// Lateral distance between the wheel centres [m].
    pub track_width: f64,
}

/// Which of an axle's parameters a model has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AxleParts {
    /// Suspension spring and damper acting on the road (no wheel mass, rigid tire).
    Suspension,
    /// Suspension, wheel mass and tire.
    Wheel,
    /// Suspension, wheel mass, tire, track width and anti-roll bar.
    Track,
}

/// Names and descriptions of one axle's parameters, built by [`axle_names!`].
#[derive(Debug, Clone, Copy)]
pub struct AxleNames {
    pub suspension_stiffness: (&'static str, &'static str),
    pub suspension_damping: (&'static str, &'static str),
    pub tire_stiffness: (&'static str, &'static str),
    pub tire_damping: (&'static str, &'static str),
    pub unsprung_mass: (&'static str, &'static str),
    pub anti_roll_bar_stiffness: (&'static str, &'static str),
    pub track_width: (&'static str, &'static str),
}

/// [`AxleNames`] for name prefix `$prefix` (e.g. "front_") and description words `$place` (e.g. "front ").
macro_rules! axle_names {
    ($prefix:literal, $place:literal) => {
        AxleNames {
            suspension_stiffness: (
                concat!($prefix, "suspension_stiffness"),
                concat!("Suspension spring rate at each ", $place, "wheel"),
            ),
            suspension_damping: (
                concat!($prefix, "suspension_damping"),
                concat!(
                    "Suspension damper rate at each ",
                    $place,
                    "wheel; tunable, so a semi-active controller may change it while stepping"
                ),
            ),
            tire_stiffness: (concat!($prefix, "tire_stiffness"), concat!("Vertical stiffness of each ", $place, "tire")),
            tire_damping: (
                concat!($prefix, "tire_damping"),
                concat!("Vertical damping of each ", $place, "tire (often neglected: 0)"),
            ),
            unsprung_mass: (
                concat!($prefix, "unsprung_mass"),
                concat!("Unsprung mass of each ", $place, "wheel: wheel, tire, brake and part of the suspension links"),
            ),
            anti_roll_bar_stiffness: (
                concat!($prefix, "anti_roll_bar_stiffness"),
                concat!(
                    "Torsional stiffness of the ",
                    $place,
                    "anti-roll bar: roll moment per radian of the axle's suspension roll angle (left minus right suspension travel, over the track width)"
                ),
            ),
            track_width: (
                concat!($prefix, "track_width"),
                concat!("Track width of the ", $place, "axle: lateral distance between its wheel centres"),
            ),
        }
    };
}

pub const FRONT_AXLE: AxleNames = axle_names!("front_", "front ");
pub const REAR_AXLE: AxleNames = axle_names!("rear_", "rear ");
/// The one axle of a roll-plane model.
pub const AXLE: AxleNames = axle_names!("", "");

impl Axle {
    /// The wheel station of this axle at `x` ahead of and `y` left of the centre of gravity [m],
    /// standing for `wheels` wheels moving together.
    pub fn station(&self, x: f64, y: f64, wheels: f64, parts: AxleParts) -> Station {
        Station {
            x,
            y,
            wheels,
            suspension: self.suspension.clone(),
            wheel: (parts != AxleParts::Suspension).then(|| (self.unsprung_mass, self.tire.clone())),
        }
    }

    /// The axle's parameters named by `names`, with the start values of `defaults`.
    pub fn variables<M: 'static>(
        outer: impl Lens<M, Axle>,
        names: &AxleNames,
        defaults: &Axle,
        parts: AxleParts,
    ) -> Vec<Variable<M>> {
        let real = |(name, description): (&'static str, &'static str),
                    start: f64,
                    field: fn(&mut Axle) -> &mut f64| {
            Variable::parameter(name, start, field).describe(description)
        };
        let mut variables: Vec<Variable<Axle>> = vec![
            real(names.suspension_stiffness, defaults.suspension.stiffness, |a| &mut a.suspension.stiffness)
                .unit("N/m")
                .display("N/mm")
                .within(STIFFNESS),
            real(names.suspension_damping, defaults.suspension.damping, |a| &mut a.suspension.damping)
                .unit("N.s/m")
                .within(DAMPING)
                .tunable(),
        ];
        if parts != AxleParts::Suspension {
            variables.extend([
                real(names.unsprung_mass, defaults.unsprung_mass, |a| &mut a.unsprung_mass)
                    .unit("kg")
                    .within(MASS),
                real(names.tire_stiffness, defaults.tire.stiffness, |a| &mut a.tire.stiffness)
                    .unit("N/m")
                    .display("N/mm")
                    .within(STIFFNESS),
                real(names.tire_damping, defaults.tire.damping, |a| &mut a.tire.damping)
                    .unit("N.s/m")
                    .within(DAMPING),
            ]);
        }
        if parts == AxleParts::Track {
            variables.extend([
                real(names.track_width, defaults.track_width, |a| &mut a.track_width)
                    .unit("m")
                    .within(LENGTH),
                real(names.anti_roll_bar_stiffness, defaults.anti_roll_bar, |a| &mut a.anti_roll_bar)
                    .unit("N.m/rad")
                    .within(TORSIONAL_STIFFNESS),
            ]);
        }
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

/// Names and descriptions of one wheel station's variables, built by [`corner_names!`].
#[derive(Debug, Clone, Copy)]
pub struct CornerNames {
    pub road: RoadNames,
    pub suspension_travel: (&'static str, &'static str),
    pub tire_deflection: (&'static str, &'static str),
    pub dynamic_tire_load: (&'static str, &'static str),
    pub tire_load: (&'static str, &'static str),
    pub body_acceleration: (&'static str, &'static str),
    pub wheel_displacement: (&'static str, &'static str),
    pub wheel_velocity: (&'static str, &'static str),
    pub wheel_acceleration: (&'static str, &'static str),
    /// The wheel's states [displacement, velocity] (models with wheel masses): the two outputs above.
    pub wheel_states: [StateVariable; 2],
}

/// [`CornerNames`] for name suffix `$suffix` (e.g. "_fl") and description words `$place` (e.g. "front left ").
macro_rules! corner_names {
    ($suffix:literal, $place:literal) => {
        CornerNames {
            road: crate::road_names!($suffix, $place),
            suspension_travel: (
                concat!("suspension_travel", $suffix),
                concat!(
                    "Suspension travel at the ",
                    $place,
                    "wheel from static equilibrium: body above the wheel minus wheel centre (minus road without wheel mass), positive in extension"
                ),
            ),
            tire_deflection: (
                concat!("tire_deflection", $suffix),
                concat!(
                    "Wheel minus road height at the ",
                    $place,
                    "wheel from static equilibrium: negative when the tire is compressed further"
                ),
            ),
            dynamic_tire_load: (
                concat!("dynamic_tire_load", $suffix),
                concat!("Vertical load of the ", $place, "tire minus its static value, positive for more load (road holding)"),
            ),
            tire_load: (
                concat!("tire_load", $suffix),
                concat!(
                    "Vertical load of the ",
                    $place,
                    "tire: static load plus dynamic_tire_load",
                    $suffix,
                    "; below 0 the wheel would lift off (not modelled)"
                ),
            ),
            body_acceleration: (
                concat!("body_acceleration", $suffix),
                concat!("Body vertical acceleration above the ", $place, "wheel, up positive (ride comfort)"),
            ),
            wheel_displacement: (
                concat!("wheel_displacement", $suffix),
                concat!("Vertical displacement of the ", $place, "wheel centre from static equilibrium, up positive"),
            ),
            wheel_velocity: (
                concat!("wheel_velocity", $suffix),
                concat!("Vertical velocity of the ", $place, "wheel centre, up positive"),
            ),
            wheel_acceleration: (
                concat!("wheel_acceleration", $suffix),
                concat!("Vertical acceleration of the ", $place, "wheel centre, up positive"),
            ),
            wheel_states: [
                StateVariable {
                    name: concat!("wheel_displacement", $suffix),
                    unit: "m",
                    derivative_name: concat!("der(wheel_displacement", $suffix, ")"),
                    derivative_unit: "m/s",
                    description: concat!("Vertical displacement of the ", $place, "wheel centre from static equilibrium, up positive"),
                    derivative_description: concat!("Time derivative of wheel_displacement", $suffix),
                    nominal: 1.0,
                },
                StateVariable {
                    name: concat!("wheel_velocity", $suffix),
                    unit: "m/s",
                    derivative_name: concat!("der(wheel_velocity", $suffix, ")"),
                    derivative_unit: "m/s2",
                    description: concat!("Vertical velocity of the ", $place, "wheel centre, up positive"),
                    derivative_description: concat!("Time derivative of wheel_velocity", $suffix),
                    nominal: 1.0,
                },
            ],
        }
    };
}

pub const FRONT: CornerNames = corner_names!("_front", "front ");
pub const REAR: CornerNames = corner_names!("_rear", "rear ");
pub const LEFT: CornerNames = corner_names!("_left", "left ");
pub const RIGHT: CornerNames = corner_names!("_right", "right ");
pub const FRONT_LEFT: CornerNames = corner_names!("_fl", "front left ");
pub const FRONT_RIGHT: CornerNames = corner_names!("_fr", "front right ");
pub const REAR_LEFT: CornerNames = corner_names!("_rl", "rear left ");
pub const REAR_RIGHT: CornerNames = corner_names!("_rr", "rear right ");
