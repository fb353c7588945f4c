//! The closed ACC loop of the book's Fig 10.28: the AccController drives the Powertrain vehicle behind a
//! leader vehicle. Both parts are the very structs of the AccController and Powertrain FMUs.
//!
//! ```text
//! states   powertrain (engine speed, vehicle speed, distance) + leader position x_L
//! x_L'   = v_L(t)                      gap = x_L − distance
//! ```

use super::acc_controller::{AccController, Measurement};
use crate::clock;
use crate::fmi_enum;
use crate::model::{Causality, Experiment, Lens, Model, Reads, StateVariable, Value, Variable};
use crate::models::join_states;
use crate::models::powertrain::{Pedals, Powertrain, POWERTRAIN_STATES, POWERTRAIN_STATE_VARIABLES};
use std::path::Path;

fmi_enum! {
    /// Where the leader's speed and presence come from.
    #[derive(Default)]
    pub enum LeaderScenario: "LeaderScenario" {
        External = "external", "leader speed and presence from the leader_speed and leader_present inputs alone",
        #[default]
        CutOut = "cut_out", "the leader drives at leader_scenario_speed (plus leader_speed) and leaves the lane at cut_out_time",
    }
}

/// The leader vehicle: a point moving at the scenario speed plus the leader_speed input.
#[derive(Debug, Clone, Default)]
struct Leader {
    scenario: LeaderScenario,
    /// Gap at the start [m].
    initial_gap: f64,
    /// Speed of the built-in scenario [m/s].
    scenario_speed: f64,
    /// When the built-in scenario's leader leaves the lane [s].
    cut_out_time: f64,
    /// Inputs: speed added to the scenario's [m/s], and presence (ANDed with the scenario's).
    speed_input: f64,
    present_input: bool,
    /// Output: the leader's speed [m/s].
    speed_total: f64,
}

impl Leader {
    /// Leader speed [m/s]; a leader never reverses.
    fn speed(&self) -> f64 {
        let scenario = match self.scenario {
            LeaderScenario::External => 0.0,
            LeaderScenario::CutOut => self.scenario_speed,
        };
        (scenario + self.speed_input).max(0.0)
    }

    /// Whether the leader is in the ego's lane at time `t` [s].
    fn present(&self, t: f64) -> bool {
        let in_lane = match self.scenario {
            LeaderScenario::External => true,
            LeaderScenario::CutOut => t < self.cut_out_time && !clock::same_instant(t, self.cut_out_time),
        };
        self.present_input && in_lane
    }

    fn variables<M: 'static>(outer: impl Lens<M, Leader>) -> Vec<Variable<M>> {
        let variables: Vec<Variable<Leader>> = vec![
            Variable::parameter("leader_scenario", LeaderScenario::CutOut, |l: &mut Leader| &mut l.scenario)
                .describe("Built-in leader scenario (cut_out: the book's Fig 10.28), or external to drive the leader from the inputs alone"),
            Variable::parameter("initial_gap", 100.0, |l: &mut Leader| &mut l.initial_gap)
                .unit("m")
                .non_negative()
                .describe("Gap between the ego vehicle's front and the leader's rear at the start"),
            Variable::parameter("leader_scenario_speed", 50.0 / 3.6, |l: &mut Leader| &mut l.scenario_speed)
                .unit("m/s")
                .display("km/h")
                .non_negative()
                .describe("Speed of the scenario's leader (below the set speed)"),
            Variable::parameter("cut_out_time", 40.0, |l: &mut Leader| &mut l.cut_out_time)
                .unit("s")
                .describe("Time at which the scenario's leader leaves the lane"),
            Variable::input("leader_speed", 0.0, |l: &mut Leader| &mut l.speed_input)
                .unit("m/s")
                .display("km/h")
                .describe("Leader speed; added to leader_scenario_speed unless leader_scenario = external"),
            Variable::input("leader_present", true, |l: &mut Leader| &mut l.present_input)
                .describe("The leader is in the lane (and the cut_out scenario has not yet taken it out)"),
            Variable::output("leader_speed_total", |l: &mut Leader| &mut l.speed_total)
                .unit("m/s")
                .display("km/h")
                .depends_on(&["leader_speed"])
                .describe("Speed of the leader: the scenario's plus leader_speed, at least 0"),
        ];
        variables.into_iter().map(|v| v.lift(outer.clone())).collect()
    }
}

/// Index of the leader position in the state vector, after the powertrain's states.
const LEADER_POSITION: usize = POWERTRAIN_STATES;
/// The leader position x_L as a state variable (no output has it; gap = x_L − distance).
const LEADER_POSITION_STATE: StateVariable = crate::state_variable!("leader_position", "m", "m/s", "Position of the leader along the lane, measured like distance from the ego's front at the start time: initial_gap at the start, gap = leader_position - distance");

#[derive(Debug, Clone, Default)]
pub struct AccVehicle {
    controller: AccController,
    powertrain: Powertrain,
    leader: Leader,
    /// Leader position minus ego distance while the leader is in the lane, else `held_gap` [m].
    gap: f64,
    /// The gap at the last discrete instant with the leader in the lane (discrete state) [m].
    held_gap: f64,
    /// Output: the leader is in the lane.
    leader_in_lane: bool,
}

impl AccVehicle {
    fn controller(&mut self) -> &mut AccController {
        &mut self.controller
    }

    fn powertrain(&mut self) -> &mut Powertrain {
        &mut self.powertrain
    }

    fn leader(&mut self) -> &mut Leader {
        &mut self.leader
    }

    /// The outputs at (t, x), and in `derivatives` (if Some) dx/dt there, at the same operating point.
    fn outputs_at(&mut self, t: f64, x: &[f64], mut derivatives: Option<&mut [f64]>) {
        let powertrain_rates = derivatives.as_deref_mut().map(|dx| &mut dx[..POWERTRAIN_STATES]);
        self.powertrain.record(&x[..POWERTRAIN_STATES], self.pedals(), powertrain_rates);
        if let Some(dx) = derivatives {
            dx[LEADER_POSITION] = self.leader.speed();
        }
        self.leader_in_lane = self.leader.present(t);
        self.gap = if self.leader_in_lane { Self::gap_of(x) } else { self.held_gap };
        self.leader.speed_total = self.leader.speed();
    }

    /// Leader position minus ego distance in state `x` [m].
    fn gap_of(x: &[f64]) -> f64 {
        x[LEADER_POSITION] - Powertrain::distance(x)
    }

    /// The powertrain's pedals: the controller's published commands.
    fn pedals(&self) -> Pedals {
        Pedals { throttle: self.controller.command.throttle, brake: self.controller.command.brake }
    }
}

/// Inside a composite model, an output may only depend on the composite's own inputs: connections
/// between its parts (here the throttle and brake commands) are internal and sampled.
fn keep_input_dependencies<M>(variables: &mut [Variable<M>]) {
    let inputs: Vec<&str> =
        variables.iter().filter(|v| v.spec.causality == Causality::Input).map(|v| v.spec.name).collect();
    for v in variables.iter_mut() {
        v.spec.dependencies.retain(|d| inputs.contains(d));
    }
}

/// Gives the variable `name` another start value (a part's variable with the composite's default).
fn set_start<M>(variables: &mut [Variable<M>], name: &str, start: Value) {
    let variable = variables.iter_mut().find(|v| v.spec.name == name);
    variable.unwrap_or_else(|| panic!("no variable {name}")).spec.start = start;
}

impl Model for AccVehicle {
    const IDENTIFIER: &'static str = "AccVehicle";
    const DESCRIPTION: &'static str =
        "Adaptive cruise control closed loop: AccController driving the Powertrain vehicle behind a leader";
    const DOCUMENTATION: &'static str = "The closed loop of the book's chapter 10 (Figs 10.17-10.28): the AccController (see its FMU) commands throttle and brake of the Powertrain vehicle (see its FMU: engine map, torque converter, 4-speed automatic, road load, brakes), which follows a leader vehicle. Both parts are the same code as their FMUs; the controller measures the ego speed, the gap and the leader's speed and presence from the states at its sample instants, and the Powertrain's throttle and brake are its published commands.

Leader: a point that starts initial_gap ahead of the ego's front and moves at the leader speed; the gap is its position minus the distance the ego has travelled. Once the leader has left the lane (leader_in_lane false) there is no target: the gap output then holds the gap at the instant the leader left (at cut_out_time in the cut_out scenario; with leader_present from the input, at the last controller sample or shift with the leader present), instead of following a car in the next lane that the ego passes; the controller ignores the gap then. With leader_scenario = cut_out (default) the leader drives at leader_scenario_speed plus the leader_speed input and leaves the lane at cut_out_time; with external the leader_speed and leader_present inputs alone drive it.

Default experiment, like Fig 10.28: the ego cruises at the set speed of 70 km/h (initial_speed, starting in the gear the schedule selects) and comes up on a leader 100 m ahead driving 50 km/h; it closes in, switches to gap control and follows at the desired gap 5 m + 1.5 s times 50 km/h; at 40 s the leader leaves the lane and the ego accelerates back to 70 km/h in speed control.

Timing: the controller samples every 1/controller_rate seconds and publishes each sample's commands at the next sample (logical execution time). A co-simulation of the AccController and Powertrain FMUs whose communication step divides the controller period therefore computes the same closed loop as this FMU (scripts/examples/acc_cosim.py).";
    const PARAMETER_SOURCE: &'static str = "Powertrain: MathWorks sldemo_autotrans / ARCH-COMP AT benchmark (see the Powertrain FMU). Controller: see the AccController FMU. Scenario after the book's Fig 10.28 (the book's own numbers are not public): set speed 70 km/h, leader at 50 km/h starting 100 m ahead, cut-out at 40 s.";
    const STATES: usize = POWERTRAIN_STATES + 1;
    /// The powertrain's: engine-speed limits, shift schedule.
    const EVENT_INDICATORS: usize = 2;
    const STATE_VARIABLES: &'static [StateVariable] =
        &join_states::<{ POWERTRAIN_STATES + 1 }>(&[&POWERTRAIN_STATE_VARIABLES, &[LEADER_POSITION_STATE]]);
    /// The powertrain's, with the pedals held between controller samples (its commands change only
    /// at those time events, so set_speed and time_gap reach no derivative); the leader moves at
    /// leader_speed.
    const DERIVATIVE_DEPENDENCIES: Option<&'static [Reads]> = Some(&[
        &[&["engine_speed", "vehicle_speed"]],
        &[&["engine_speed", "vehicle_speed", "road_grade"]],
        &[&["vehicle_speed"]],
        &[&["leader_speed"]],
    ]);
    const EXPERIMENT: Experiment = Experiment { start_time: 0.0, stop_time: 60.0, step_size: 0.02 };
    const RESOURCES: &'static [(&'static str, &'static [u8])] = Powertrain::RESOURCES;

    fn variables() -> Vec<Variable<Self>> {
        let mut variables = AccController::setting_variables(Self::controller);
        variables.extend(Leader::variables(Self::leader));
        variables.extend(AccController::controller_variables(Self::controller));
        variables.extend(Powertrain::vehicle_variables(Self::powertrain));
        variables.extend([
            Variable::output("gap", |m: &mut Self| &mut m.gap)
                .unit("m")
                .describe("Distance from the ego vehicle's front to the leader's rear while leader_in_lane; without a leader in the lane it holds the gap at the instant the leader left (initial_gap if there never was one)"),
            Variable::output("leader_in_lane", |m: &mut Self| &mut m.leader_in_lane)
                .depends_on(&["leader_present"])
                .describe("A leader is in the ego's lane (the leader_present input, and the cut_out scenario has not yet taken it out): gap, leader_speed_total and gap control refer to it only then"),
            Variable::local("held_gap", |m: &mut Self| &mut m.held_gap)
                .unit("m")
                .discrete()
                .describe("Gap when the leader left the lane (at cut_out_time, or at the last discrete instant with leader_present: a controller sample, a shift), reported as gap while there is no leader (discrete state)"),
        ]);
        keep_input_dependencies(&mut variables);
        set_start(&mut variables, "initial_speed", Value::Real(70.0 / 3.6));
        variables
    }

    fn validate(&self) -> Result<(), String> {
        self.powertrain.validate()?;
        self.controller.validate()
    }

    fn load_resources(&mut self, resources: Option<&Path>) -> Result<(), String> {
        self.powertrain.load_resources(resources)
    }

    fn update_parameters(&mut self) {
        self.powertrain.update_parameters();
        self.controller.update_parameters();
    }

    fn initialize(&mut self, x: &mut [f64]) {
        self.powertrain.initialize(&mut x[..POWERTRAIN_STATES]);
        x[LEADER_POSITION] = self.leader.initial_gap;
        self.held_gap = self.leader.initial_gap;
    }

    /// Controller samples, the powertrain's breakpoints and the scenario's cut-out.
    fn next_breakpoint(&self, t: f64) -> Option<f64> {
        let sample = self.controller.next_sample_after(t);
        let cut_out = (self.leader.scenario == LeaderScenario::CutOut).then_some(self.leader.cut_out_time);
        [self.powertrain.next_breakpoint(t), cut_out.filter(|&c| c > t)]
            .into_iter()
            .flatten()
            .fold(sample, f64::min)
            .into()
    }

    fn derivatives(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
        self.powertrain.rates(&x[..POWERTRAIN_STATES], self.pedals(), &mut dx[..POWERTRAIN_STATES]);
        dx[LEADER_POSITION] = self.leader.speed();
    }

    fn event_indicators(&self, _t: f64, x: &[f64], z: &mut [f64]) {
        self.powertrain.indicators(&x[..POWERTRAIN_STATES], self.pedals(), z);
    }

    crate::models::outputs_with_derivatives!();

    /// The gearbox acts on the commands held before the instant, then the controller publishes and
    /// samples, and the gearbox acts again on the commands it published (as a Powertrain FMU does at
    /// the start of the step with the new commands as inputs).
    fn discrete_update(&mut self, t: f64, x: &mut [f64]) {
        let pedals = self.pedals();
        self.powertrain.shift(t, &mut x[..POWERTRAIN_STATES], pedals);
        let present = self.leader.present(t);
        let cut_out = self.leader.scenario == LeaderScenario::CutOut
            && clock::same_instant(t, self.leader.cut_out_time);
        if present || cut_out {
            self.held_gap = Self::gap_of(x);
        }
        let leader = &self.leader;
        let measure = || Measurement {
            vehicle_speed: Powertrain::vehicle_speed(x),
            gap: Self::gap_of(x),
            leader_speed: leader.speed(),
            leader_present: present,
        };
        self.controller.sample_with(t, measure);
        let published = self.pedals();
        if published != pedals {
            self.powertrain.shift(t, &mut x[..POWERTRAIN_STATES], published);
        }
    }
}
