//! Model Exchange through the C API of the shipped FMUs (issue 11): each .fmu in dist/ is unpacked,
//! its library loaded with dlopen (vdfmu::host) and driven like an ME master would.
//!
//! Where the expected values come from:
//! - which call is allowed in which mode: the FMI 2.0 standard's Model Exchange state table
//!   (§3.2.3), as the Modelica Association's Reference FMUs encode it (their fmi2Functions.c masks);
//! - derivatives: the equations of /work/shared/reference/vehicle-models.md (§3.2 quarter car, §4.2
//!   linear single track), written out here, not taken from the model source;
//! - event instants: the parameter values set by each test (road start + length / speed, step-steer
//!   time, multiples of the clock periods);
//! - the FMU-state and thread tests compare the FMU with itself (bit-identical), which needs no
//!   reference.
//!
//! Run scripts/build.sh first (scripts/test.sh does).

mod common;

use common::{get_state, logged, open, restored, serialize_and_free};
use vdfmu::fmi2::types::*;
use vdfmu::host::{Fmu, Slave};

/// A Model Exchange instance right after fmi2Instantiate.
fn instantiated(fmu: &Fmu) -> Slave<'_> {
    fmu.instantiate_as("me", FMI2_MODEL_EXCHANGE, false).unwrap()
}

/// A Model Exchange instance in event mode right after initialization at t = 0.
fn in_event_mode(fmu: &Fmu) -> Slave<'_> {
    let mut slave = instantiated(fmu);
    slave.initialize(0.0, None).unwrap();
    slave
}

/// Panics with the log if `status` is not fmi2OK.
fn ok(slave: &Slave, what: &str, status: fmi2Status) {
    assert_eq!(status, FMI2_OK, "{} {what}: {:#?}", slave.fmu.identifier, slave.logs());
}

fn no_event() -> fmi2EventInfo {
    fmi2EventInfo {
        new_discrete_states_needed: FMI2_FALSE,
        terminate_simulation: FMI2_FALSE,
        nominals_of_continuous_states_changed: FMI2_FALSE,
        values_of_continuous_states_changed: FMI2_FALSE,
        next_event_time_defined: FMI2_FALSE,
        next_event_time: 0.0,
    }
}

// Thin wrappers of the ME functions; each returns the status, the caller checks it.
// SAFETY (all): `slave.c` is a live instance of this library; the arrays hold the announced length.

fn enter_event_mode(slave: &Slave) -> fmi2Status {
    unsafe { (slave.me_api().fmi2EnterEventMode)(slave.c) }
}

fn enter_continuous_time_mode(slave: &Slave) -> fmi2Status {
    unsafe { (slave.me_api().fmi2EnterContinuousTimeMode)(slave.c) }
}

fn new_discrete_states(slave: &Slave, info: &mut fmi2EventInfo) -> fmi2Status {
    unsafe { (slave.me_api().fmi2NewDiscreteStates)(slave.c, info) }
}

fn set_time(slave: &Slave, t: f64) -> fmi2Status {
    unsafe { (slave.me_api().fmi2SetTime)(slave.c, t) }
}

fn set_states(slave: &Slave, x: &[f64]) -> fmi2Status {
    unsafe { (slave.me_api().fmi2SetContinuousStates)(slave.c, x.as_ptr(), x.len()) }
}

fn get_states(slave: &Slave, x: &mut [f64]) -> fmi2Status {
    unsafe { (slave.me_api().fmi2GetContinuousStates)(slave.c, x.as_mut_ptr(), x.len()) }
}

fn get_derivatives(slave: &Slave, dx: &mut [f64]) -> fmi2Status {
    unsafe { (slave.me_api().fmi2GetDerivatives)(slave.c, dx.as_mut_ptr(), dx.len()) }
}

fn get_nominals(slave: &Slave, nominals: &mut [f64]) -> fmi2Status {
    unsafe {
        (slave.me_api().fmi2GetNominalsOfContinuousStates)(slave.c, nominals.as_mut_ptr(), nominals.len())
    }
}

fn get_event_indicators(slave: &Slave, indicators: &mut [f64]) -> fmi2Status {
    unsafe { (slave.me_api().fmi2GetEventIndicators)(slave.c, indicators.as_mut_ptr(), indicators.len()) }
}

fn completed_integrator_step(slave: &Slave) -> (fmi2Status, fmi2Boolean, fmi2Boolean) {
    let (mut enter, mut terminate) = (7, 7);
    let status = unsafe {
        (slave.me_api().fmi2CompletedIntegratorStep)(slave.c, FMI2_TRUE, &mut enter, &mut terminate)
    };
    (status, enter, terminate)
}

/// A Model Exchange function that fills an array.
type ArrayCall = fn(&Slave, &mut [f64]) -> fmi2Status;

fn set_integer(slave: &Slave, name: &str, value: i32) {
    let vr = [slave.fmu.vr(name)];
    ok(slave, name, unsafe { (slave.api().fmi2SetInteger)(slave.c, vr.as_ptr(), 1, &value) });
}

/// Event iteration in event mode: fmi2NewDiscreteStates until no new discrete states are needed.
/// Returns the next time event.
fn event_iteration(slave: &Slave) -> Option<f64> {
    let mut info = no_event();
    loop {
        ok(slave, "fmi2NewDiscreteStates", new_discrete_states(slave, &mut info));
        assert_eq!(info.terminate_simulation, FMI2_FALSE);
        if info.new_discrete_states_needed == FMI2_FALSE {
            return (info.next_event_time_defined != FMI2_FALSE).then_some(info.next_event_time);
        }
    }
}

/// What a forward-Euler run recorded.
#[derive(Debug, PartialEq)]
struct Trace {
    /// The states after every step.
    states: Vec<f64>,
    /// The time events the run stopped at, and the ends of steps after which an event indicator
    /// had changed sign (fmi2CompletedIntegratorStep asked for event mode).
    events: Vec<f64>,
}

/// A minimal ME master: forward Euler from `t0` to `t_end` on the grid k * h, steps ending exactly
/// at each time event the FMU announces, event iteration there and wherever
/// fmi2CompletedIntegratorStep asks for it (a master without root finding: a state event is
/// handled at the end of the step in which its indicator changed sign). Starts and ends in event mode.
fn euler(slave: &Slave, t0: f64, t_end: f64, h: f64) -> Trace {
    let n = slave.fmu.states.len();
    let (mut x, mut dx) = (vec![0.0; n], vec![0.0; n]);
    let mut trace = Trace { states: Vec::new(), events: Vec::new() };
    let mut next_event = event_iteration(slave);
    ok(slave, "fmi2EnterContinuousTimeMode", enter_continuous_time_mode(slave));
    ok(slave, "fmi2GetContinuousStates", get_states(slave, &mut x));
    let mut k = (t0 / h).round() as i64;
    let mut t = t0;
    while t < t_end - 1e-12 {
        ok(slave, "fmi2GetDerivatives", get_derivatives(slave, &mut dx));
        let grid = (k + 1) as f64 * h;
        let (t_next, at_event) = match next_event {
            Some(event) if event < grid - 1e-12 => (event, true),
            Some(event) if event <= grid + 1e-12 => {
                k += 1;
                (event, true)
            }
            _ => {
                k += 1;
                (grid, false)
            }
        };
        for (xi, dxi) in x.iter_mut().zip(&dx) {
            *xi += (t_next - t) * dxi;
        }
        t = t_next;
        ok(slave, "fmi2SetTime", set_time(slave, t));
        ok(slave, "fmi2SetContinuousStates", set_states(slave, &x));
        let (status, enter, terminate) = completed_integrator_step(slave);
        ok(slave, "fmi2CompletedIntegratorStep", status);
        assert_eq!(terminate, FMI2_FALSE, "no termination");
        if at_event || enter != FMI2_FALSE {
            trace.events.push(t);
            ok(slave, "fmi2EnterEventMode", enter_event_mode(slave));
            next_event = event_iteration(slave);
            ok(slave, "fmi2EnterContinuousTimeMode", enter_continuous_time_mode(slave));
            ok(slave, "fmi2GetContinuousStates", get_states(slave, &mut x));
        }
        trace.states.extend_from_slice(&x);
    }
    ok(slave, "fmi2EnterEventMode", enter_event_mode(slave));
    trace
}

/// The states (modes) of the FMI 2.0 Model Exchange state machine a master can reach without an error.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Stage {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
}

const MODES: [Stage; 5] = [
    Stage::Instantiated,
    Stage::InitializationMode,
    Stage::EventMode,
    Stage::ContinuousTimeMode,
    Stage::Terminated,
];

/// A fresh instance of `fmu` brought to `mode` by legal calls.
fn reach(fmu: &Fmu, mode: Stage) -> Slave<'_> {
    let slave = instantiated(fmu);
    let a = slave.api();
    // SAFETY: live instance.
    unsafe {
        if mode == Stage::Instantiated {
            return slave;
        }
        ok(&slave, "fmi2SetupExperiment", (a.fmi2SetupExperiment)(slave.c, 0, 0.0, 0.0, 0, 0.0));
        ok(&slave, "fmi2EnterInitializationMode", (a.fmi2EnterInitializationMode)(slave.c));
        if mode == Stage::InitializationMode {
            return slave;
        }
        ok(&slave, "fmi2ExitInitializationMode", (a.fmi2ExitInitializationMode)(slave.c));
        match mode {
            Stage::ContinuousTimeMode => {
                event_iteration(&slave);
                ok(&slave, "fmi2EnterContinuousTimeMode", enter_continuous_time_mode(&slave));
            }
            Stage::Terminated => ok(&slave, "fmi2Terminate", (a.fmi2Terminate)(slave.c)),
            _ => {}
        }
    }
    slave
}

/// One call of the state table, with arguments that are valid wherever the call is allowed.
#[derive(Debug, Clone, Copy)]
enum Call {
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    GetReal,
    SetContinuousInput,
    SetTunableParameter,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
}

impl Call {
    /// The modes in which the FMI 2.0 table allows the call (the Error mode is not reachable in
    /// Model Exchange: no ME call fails the integration).
    fn allowed(self) -> &'static [Stage] {
        use Stage::*;
        match self {
            Call::SetupExperiment | Call::EnterInitializationMode => &[Instantiated],
            Call::ExitInitializationMode => &[InitializationMode],
            Call::Terminate => &[EventMode, ContinuousTimeMode],
            Call::GetReal | Call::GetEventIndicators | Call::GetContinuousStates => {
                &[InitializationMode, EventMode, ContinuousTimeMode, Terminated]
            }
            // Condition 4 of the table: only continuous inputs in continuous-time mode.
            Call::SetContinuousInput => &[Instantiated, InitializationMode, EventMode, ContinuousTimeMode],
            // Condition 5: tunable parameters change at events only.
            Call::SetTunableParameter => &[Instantiated, InitializationMode, EventMode],
            Call::EnterEventMode | Call::SetTime => &[EventMode, ContinuousTimeMode],
            Call::NewDiscreteStates | Call::EnterContinuousTimeMode => &[EventMode],
            Call::CompletedIntegratorStep | Call::SetContinuousStates => &[ContinuousTimeMode],
            Call::GetDerivatives => &[EventMode, ContinuousTimeMode, Terminated],
            Call::GetNominalsOfContinuousStates => &[Instantiated, EventMode, ContinuousTimeMode, Terminated],
        }
    }

    /// The exported function's name, as the FMU's log names it.
    fn function(self) -> &'static str {
        match self {
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::GetReal => "fmi2GetReal",
            Call::SetContinuousInput | Call::SetTunableParameter => "fmi2SetReal",
            Call::EnterEventMode => "fmi2EnterEventMode",
            Call::NewDiscreteStates => "fmi2NewDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Call::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Call::SetTime => "fmi2SetTime",
            Call::SetContinuousStates => "fmi2SetContinuousStates",
            Call::GetDerivatives => "fmi2GetDerivatives",
            Call::GetEventIndicators => "fmi2GetEventIndicators",
            Call::GetContinuousStates => "fmi2GetContinuousStates",
            Call::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
        }
    }

    /// Calls it on a QuarterCar2Dof instance.
    fn invoke(self, slave: &mut Slave) -> fmi2Status {
        let n = slave.fmu.states.len();
        let mut array = vec![0.0; n];
        let a = slave.api();
        // SAFETY: live instance; valid arguments.
        unsafe {
            match self {
                Call::SetupExperiment => (a.fmi2SetupExperiment)(slave.c, 0, 0.0, 0.0, 0, 0.0),
                Call::EnterInitializationMode => (a.fmi2EnterInitializationMode)(slave.c),
                Call::ExitInitializationMode => (a.fmi2ExitInitializationMode)(slave.c),
                Call::Terminate => (a.fmi2Terminate)(slave.c),
                Call::GetReal => slave.get_real_status(&[slave.fmu.vr("body_displacement")], &mut [0.0]),
                Call::SetContinuousInput => slave.set_real_status(&[slave.fmu.vr("road_height")], &[0.01]),
                Call::SetTunableParameter => {
                    slave.set_real_status(&[slave.fmu.vr("suspension_damping")], &[1500.0])
                }
                Call::EnterEventMode => enter_event_mode(slave),
                Call::NewDiscreteStates => new_discrete_states(slave, &mut no_event()),
                Call::EnterContinuousTimeMode => enter_continuous_time_mode(slave),
                Call::CompletedIntegratorStep => completed_integrator_step(slave).0,
                Call::SetTime => set_time(slave, 0.0),
                Call::SetContinuousStates => set_states(slave, &array),
                Call::GetDerivatives => get_derivatives(slave, &mut array),
                Call::GetEventIndicators => get_event_indicators(slave, &mut []),
                Call::GetContinuousStates => get_states(slave, &mut array),
                Call::GetNominalsOfContinuousStates => get_nominals(slave, &mut array),
            }
        }
    }
}

const CALLS: [Call; 17] = [
    Call::SetupExperiment,
    Call::EnterInitializationMode,
    Call::ExitInitializationMode,
    Call::Terminate,
    Call::GetReal,
    Call::SetContinuousInput,
    Call::SetTunableParameter,
    Call::EnterEventMode,
    Call::NewDiscreteStates,
    Call::EnterContinuousTimeMode,
    Call::CompletedIntegratorStep,
    Call::SetTime,
    Call::SetContinuousStates,
    Call::GetDerivatives,
    Call::GetEventIndicators,
    Call::GetContinuousStates,
    Call::GetNominalsOfContinuousStates,
];

/// Every call of the table in every reachable mode, each on a fresh instance: allowed calls answer
/// fmi2OK, forbidden ones fmi2Error with a log line naming the function and the illegal sequence.
#[test]
fn every_call_is_allowed_exactly_where_the_state_table_allows_it() {
    let fmu = open("QuarterCar2Dof");
    let mut wrong = Vec::new();
    for mode in MODES {
        for call in CALLS {
            let mut slave = reach(&fmu, mode);
            let status = call.invoke(&mut slave);
            let allowed = call.allowed().contains(&mode);
            let logs = slave.logs();
            let explained = logs
                .iter()
                .any(|r| r.message.contains(call.function()) && r.message.contains("illegal call sequence"));
            match (allowed, status) {
                (true, FMI2_OK) => {}
                (false, FMI2_ERROR) if explained => {}
                _ => wrong.push(format!("{} in {mode:?}: status {status}, log {logs:?}", call.function())),
            }
        }
    }
    assert!(wrong.is_empty(), "{wrong:#?}");
}

/// The whole Model Exchange life cycle, with the transitions each call makes.
#[test]
fn the_state_machine_goes_through_every_mode_and_back() {
    let fmu = open("QuarterCar2Dof");
    let n = fmu.states.len();
    assert_eq!(n, 4);
    let mut slave = instantiated(&fmu);
    let mut nominals = vec![0.0; n];
    ok(&slave, "nominals", get_nominals(&slave, &mut nominals));
    assert_eq!(nominals, vec![1.0; n]);
    slave.initialize(0.0, None).unwrap();
    // Event mode: the initial event iteration, then continuous-time mode.
    let next = event_iteration(&slave);
    assert_eq!(next, Some(0.5), "the default bump starts at test_road_start = 0.5 s");
    ok(&slave, "enter CT", enter_continuous_time_mode(&slave));
    assert_eq!(enter_continuous_time_mode(&slave), FMI2_ERROR, "already in continuous-time mode");
    let mut x = vec![0.0; n];
    ok(&slave, "get x", get_states(&slave, &mut x));
    assert_eq!(x, vec![0.0; n], "starts at static equilibrium");
    ok(&slave, "set t", set_time(&slave, 0.25));
    ok(&slave, "set x", set_states(&slave, &[0.01, 0.0, 0.0, 0.0]));
    let (status, enter, terminate) = completed_integrator_step(&slave);
    assert_eq!((status, enter, terminate), (FMI2_OK, FMI2_FALSE, FMI2_FALSE));
    // Back to event mode (an external event), and the event mode may be entered again.
    ok(&slave, "enter EM", enter_event_mode(&slave));
    ok(&slave, "enter EM again", enter_event_mode(&slave));
    assert_eq!(set_states(&slave, &x), FMI2_ERROR, "states are set in continuous-time mode only");
    assert_eq!(event_iteration(&slave), Some(0.5));
    ok(&slave, "enter CT", enter_continuous_time_mode(&slave));
    ok(&slave, "get x", get_states(&slave, &mut x));
    assert_eq!(x, vec![0.01, 0.0, 0.0, 0.0], "states survive the event untouched");
    // SAFETY: live instance.
    unsafe { ok(&slave, "terminate", (fmu.api.fmi2Terminate)(slave.c)) };
    let mut dx = vec![0.0; n];
    ok(&slave, "derivatives after terminate", get_derivatives(&slave, &mut dx));
    assert!(dx[1] < 0.0, "the raised body accelerates down: {dx:?}");
    assert_eq!(enter_event_mode(&slave), FMI2_ERROR);
    // SAFETY: live instance.
    unsafe { ok(&slave, "reset", (fmu.api.fmi2Reset)(slave.c)) };
    slave.initialize(0.0, None).unwrap();
    ok(&slave, "get x after reset", get_states(&slave, &mut x));
    assert_eq!(x, vec![0.0; n]);
}

/// Co-Simulation calls on a Model Exchange instance and the other way round are refused, naming
/// the interface; the instance stays usable.
#[test]
fn each_interface_refuses_the_other_ones_functions() {
    let fmu = open("QuarterCar2Dof");
    let n = fmu.states.len();
    let mut me = in_event_mode(&fmu);
    assert_eq!(me.do_step_status(0.0, 1e-3), FMI2_ERROR);
    assert!(logged(&me, &["fmi2DoStep", "Co-Simulation function", "Model Exchange"]));
    // SAFETY: live instance.
    unsafe { ok(&me, "terminate", (fmu.api.fmi2Terminate)(me.c)) };
    let (mut time, mut terminated) = (0.0, 0);
    // SAFETY: live instance, valid out pointers.
    unsafe {
        assert_eq!((fmu.api.fmi2GetRealStatus)(me.c, FMI2_LAST_SUCCESSFUL_TIME, &mut time), FMI2_ERROR);
        assert!(logged(&me, &["fmi2GetRealStatus", "Co-Simulation function"]));
        assert_eq!((fmu.api.fmi2GetBooleanStatus)(me.c, FMI2_TERMINATED, &mut terminated), FMI2_ERROR);
        assert!(logged(&me, &["fmi2GetBooleanStatus", "Co-Simulation function"]));
    }

    let mut cs = fmu.instantiate("cs", false).unwrap();
    cs.initialize(0.0, None).unwrap();
    let mut array = vec![0.0; n];
    let mut info = no_event();
    let statuses = [
        ("fmi2EnterEventMode", enter_event_mode(&cs)),
        ("fmi2NewDiscreteStates", new_discrete_states(&cs, &mut info)),
        ("fmi2EnterContinuousTimeMode", enter_continuous_time_mode(&cs)),
        ("fmi2CompletedIntegratorStep", completed_integrator_step(&cs).0),
        ("fmi2SetTime", set_time(&cs, 0.0)),
        ("fmi2SetContinuousStates", set_states(&cs, &array.clone())),
        ("fmi2GetDerivatives", get_derivatives(&cs, &mut array)),
        ("fmi2GetEventIndicators", get_event_indicators(&cs, &mut [])),
        ("fmi2GetContinuousStates", get_states(&cs, &mut array)),
        ("fmi2GetNominalsOfContinuousStates", get_nominals(&cs, &mut array)),
    ];
    let logs = cs.logs();
    for (function, status) in statuses {
        assert_eq!(status, FMI2_ERROR, "{function} on a Co-Simulation instance");
        assert!(
            logs.iter()
                .any(|r| r.message.contains(function) && r.message.contains("Model Exchange function")),
            "{function}: {logs:#?}"
        );
    }
    cs.do_step(0.0, 1e-3).unwrap();
}

/// An FMU state of one interface cannot be set into an instance of the other.
#[test]
fn fmu_states_do_not_cross_interfaces() {
    let fmu = open("QuarterCar2Dof");
    let me = in_event_mode(&fmu);
    let mut cs = fmu.instantiate("cs", false).unwrap();
    cs.initialize(0.0, None).unwrap();
    let me_state = serialize_and_free(&me, get_state(&me));
    let cs_state = serialize_and_free(&cs, get_state(&cs));
    for (target, bytes, words) in [(&cs, &me_state, "EventMode"), (&me, &cs_state, "StepComplete")] {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: live instances; the slice is valid for its length.
        unsafe {
            ok(
                target,
                "deserialize",
                (fmu.api.fmi2DeSerializeFMUstate)(target.c, bytes.as_ptr(), bytes.len(), &mut state),
            );
            assert_eq!((fmu.api.fmi2SetFMUstate)(target.c, state), FMI2_ERROR);
            assert!(logged(target, &["fmi2SetFMUstate", words, "does not have"]));
            ok(target, "free", (fmu.api.fmi2FreeFMUstate)(target.c, &mut state));
        }
    }
    cs.do_step(0.0, 1e-3).unwrap();
    ok(&me, "the ME instance is still in event mode", enter_continuous_time_mode(&me));
}

/// NULL arrays, wrong array sizes, non-finite states and times are refused with a reason, and a
/// refused call changes nothing.
#[test]
fn arguments_are_checked() {
    let fmu = open("QuarterCar2Dof");
    let n = fmu.states.len();
    let mut slave = reach(&fmu, Stage::ContinuousTimeMode);
    let good = [0.01, 0.1, -0.002, 0.0];
    ok(&slave, "set x", set_states(&slave, &good));
    let a = slave.me_api();
    let null = std::ptr::null_mut::<f64>();
    // SAFETY: live instance; NULL arrays with n > 0 must be refused, not dereferenced.
    unsafe {
        assert_eq!((a.fmi2SetContinuousStates)(slave.c, null, n), FMI2_ERROR);
        assert!(logged(&slave, &["fmi2SetContinuousStates", "NULL"]));
        for (name, f) in [
            ("fmi2GetDerivatives", a.fmi2GetDerivatives),
            ("fmi2GetContinuousStates", a.fmi2GetContinuousStates),
            ("fmi2GetNominalsOfContinuousStates", a.fmi2GetNominalsOfContinuousStates),
            ("fmi2GetEventIndicators", a.fmi2GetEventIndicators),
        ] {
            assert_eq!(f(slave.c, null, n), FMI2_ERROR, "{name}");
            assert!(logged(&slave, &[name, "NULL"]));
        }
        assert_eq!((a.fmi2NewDiscreteStates)(slave.c, std::ptr::null_mut()), FMI2_ERROR);
        let mut flag = 0;
        assert_eq!((a.fmi2CompletedIntegratorStep)(slave.c, 1, std::ptr::null_mut(), &mut flag), FMI2_ERROR);
        assert!(logged(&slave, &["enterEventMode pointer is NULL"]));
        assert_eq!((a.fmi2CompletedIntegratorStep)(slave.c, 1, &mut flag, std::ptr::null_mut()), FMI2_ERROR);
        assert!(logged(&slave, &["terminateSimulation pointer is NULL"]));
        assert_eq!((a.fmi2GetDerivatives)(std::ptr::null_mut(), [0.0; 4].as_mut_ptr(), 4), FMI2_ERROR);
    }
    for size in [0, n - 1, n + 1] {
        let mut array = vec![0.0; size];
        assert_eq!(set_states(&slave, &array), FMI2_ERROR, "nx = {size}");
        assert!(logged(&slave, &[&format!("nx = {size}"), "has 4 continuous states"]));
        let getters: [(&str, ArrayCall); 3] = [
            ("fmi2GetDerivatives", get_derivatives),
            ("fmi2GetContinuousStates", get_states),
            ("fmi2GetNominalsOfContinuousStates", get_nominals),
        ];
        for (name, get) in getters {
            assert_eq!(get(&slave, &mut array), FMI2_ERROR, "{name} with nx = {size}");
            assert!(logged(&slave, &[name, &format!("nx = {size}")]));
        }
    }
    // QuarterCar2Dof has no event indicators: only ni = 0 is valid.
    ok(&slave, "ni = 0", get_event_indicators(&slave, &mut []));
    assert_eq!(get_event_indicators(&slave, &mut [0.0]), FMI2_ERROR);
    assert!(logged(&slave, &["ni = 1", "has 0 event indicators"]));
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(set_states(&slave, &[0.0, bad, 0.0, 0.0]), FMI2_ERROR);
        assert!(logged(&slave, &["body_velocity", "not finite"]));
        assert_eq!(set_time(&slave, bad), FMI2_ERROR);
        assert!(logged(&slave, &["fmi2SetTime", "not finite"]));
        assert_eq!(slave.set_real_status(&[fmu.vr("road_height")], &[bad]), FMI2_ERROR);
    }
    let mut x = vec![0.0; n];
    ok(&slave, "get x", get_states(&slave, &mut x));
    assert_eq!(x, good, "refused calls changed the states");
}

/// A discrete (Boolean) input may change at an event, not in continuous-time mode (FMI 2.0 §3.2.3,
/// fmi2SetBoolean is not allowed there).
#[test]
fn discrete_inputs_change_only_in_event_mode() {
    let fmu = open("AccController");
    let slave = reach(&fmu, Stage::ContinuousTimeMode);
    let vr = [fmu.vr("leader_present")];
    let set = |slave: &Slave| unsafe { (fmu.api.fmi2SetBoolean)(slave.c, vr.as_ptr(), 1, &FMI2_TRUE) };
    assert_eq!(set(&slave), FMI2_ERROR);
    assert!(logged(&slave, &["leader_present", "discrete input", "event mode"]));
    ok(&slave, "enter EM", enter_event_mode(&slave));
    ok(&slave, "set in EM", set(&slave));
}

/// x' of the 2DOF quarter car (vehicle-models.md §3.2) for states [zs, zs', zu, zu'] and road
/// height `zr` and rate `zr_rate`, with the bus set Q1 of the same table.
fn quarter_car_derivatives(x: [f64; 4], zr: f64, zr_rate: f64) -> [f64; 4] {
    let (ms, mu, ks, cs, kt, ct) = (2500.0, 320.0, 80_000.0, 350.0, 500_000.0, 15_020.0);
    let [zs, vs, zu, vu] = x;
    let suspension = -ks * (zs - zu) - cs * (vs - vu);
    [vs, suspension / ms, vu, (-suspension - kt * (zu - zr) - ct * (vu - zr_rate)) / mu]
}

fn assert_close(actual: &[f64], expected: &[f64], what: &str) {
    for (i, (a, e)) in actual.iter().zip(expected).enumerate() {
        let scale = e.abs().max(1e-9);
        assert!((a - e).abs() <= 1e-12 * scale, "{what}[{i}]: {a} vs {e} (all: {actual:?} vs {expected:?})");
    }
}

/// States set with fmi2SetContinuousStates give the derivatives of the textbook equations.
#[test]
fn quarter_car_derivatives_follow_the_equations() {
    let fmu = open("QuarterCar2Dof");
    assert_eq!(fmu.states, ["body_displacement", "body_velocity", "wheel_displacement", "wheel_velocity"]);
    let mut slave = instantiated(&fmu);
    let names = [
        "sprung_mass",
        "unsprung_mass",
        "suspension_stiffness",
        "suspension_damping",
        "tire_stiffness",
        "tire_damping",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| fmu.vr(n)).collect();
    slave.set_real(&vrs, &[2500.0, 320.0, 80_000.0, 350.0, 500_000.0, 15_020.0]).unwrap();
    set_integer(&slave, "test_road", 1); // external: the road is the road_height input alone
    slave.initialize(0.0, None).unwrap();
    event_iteration(&slave);
    ok(&slave, "enter CT", enter_continuous_time_mode(&slave));
    let road = [fmu.vr("road_height"), fmu.vr("road_height_rate")];
    let mut dx = [0.0; 4];
    for (t, x, zr, zr_rate) in [
        (0.1, [0.01, 0.0, 0.0, 0.0], 0.0, 0.0),
        (0.37, [0.02, -0.3, 0.005, 0.8], 0.012, -0.4),
        (2.5, [-0.05, 0.7, -0.02, -1.5], -0.03, 2.0),
    ] {
        ok(&slave, "set t", set_time(&slave, t));
        ok(&slave, "set x", set_states(&slave, &x));
        slave.set_real(&road, &[zr, zr_rate]).unwrap();
        ok(&slave, "derivatives", get_derivatives(&slave, &mut dx));
        assert_close(&dx, &quarter_car_derivatives(x, zr, zr_rate), &format!("QuarterCar2Dof x' at t = {t}"));
    }
}

/// x' of the linear single track with linear kinematics (vehicle-models.md §4.2: Cf, Cr per axle,
/// Rajamani's slip-angle sign) plus the earth-fixed position and heading, for states
/// [vy, r, X, Y, psi], speed `v` and road-wheel angle `delta`.
fn bicycle_derivatives(x: [f64; 5], v: f64, delta: f64) -> [f64; 5] {
    let (m, iz, lf, lr, cf, cr) = (1573.0, 2873.0, 1.1, 1.58, 80_000.0, 90_000.0);
    let [vy, r, _, _, psi] = x;
    let front = cf * (delta - (vy + lf * r) / v);
    let rear = cr * (-(vy - lr * r) / v);
    [
        (front + rear) / m - v * r,
        (lf * front - lr * rear) / iz,
        v * psi.cos() - vy * psi.sin(),
        v * psi.sin() + vy * psi.cos(),
        r,
    ]
}

#[test]
fn single_track_derivatives_follow_the_equations() {
    let fmu = open("Bicycle2Dof");
    assert_eq!(fmu.states, ["lateral_velocity", "yaw_rate", "position_x", "position_y", "yaw_angle"]);
    let mut slave = instantiated(&fmu);
    let names = [
        "vehicle_mass",
        "yaw_inertia",
        "cg_to_front_axle",
        "cg_to_rear_axle",
        "front_cornering_stiffness",
        "rear_cornering_stiffness",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| fmu.vr(n)).collect();
    slave.set_real(&vrs, &[1573.0, 2873.0, 1.1, 1.58, 80_000.0, 90_000.0]).unwrap();
    set_integer(&slave, "tire_model", 1); // linear
    set_integer(&slave, "test_steer", 1); // external: the steer_angle input alone
    slave.initialize(0.0, None).unwrap();
    event_iteration(&slave);
    let speed = fmu.vr("vehicle_speed");
    let steer = fmu.vr("steer_angle");
    let mut dx = [0.0; 5];
    for (v, delta, x) in [
        (20.0, 0.02, [0.0, 0.0, 0.0, 0.0, 0.0]),
        (25.0, -0.03, [0.4, 0.15, 12.0, -3.0, 0.6]),
        (12.0, 0.05, [-0.8, -0.3, 100.0, 40.0, -2.0]),
    ] {
        // The speed is a tunable parameter: set in event mode; the steer angle is a continuous input.
        ok(&slave, "enter EM", enter_event_mode(&slave));
        slave.set_real(&[speed], &[v]).unwrap();
        event_iteration(&slave);
        ok(&slave, "enter CT", enter_continuous_time_mode(&slave));
        slave.set_real(&[steer], &[delta]).unwrap();
        ok(&slave, "set t", set_time(&slave, 1.25));
        ok(&slave, "set x", set_states(&slave, &x));
        ok(&slave, "derivatives", get_derivatives(&slave, &mut dx));
        assert_close(&dx, &bicycle_derivatives(x, v, delta), &format!("Bicycle2Dof x' at V = {v}"));
    }
}

/// fmi2GetFMUstate in continuous-time mode, then other states, then fmi2SetFMUstate: the states
/// and derivatives come back bit-identical, also through serialization into a fresh instance.
#[test]
fn fmu_state_restores_states_and_derivatives() {
    let fmu = open("QuarterCar2Dof");
    let n = fmu.states.len();
    let slave = reach(&fmu, Stage::ContinuousTimeMode);
    let saved_x = [0.012, -0.2, 0.003, 0.5];
    ok(&slave, "set t", set_time(&slave, 0.61));
    ok(&slave, "set x", set_states(&slave, &saved_x));
    let mut saved_dx = vec![0.0; n];
    ok(&slave, "derivatives", get_derivatives(&slave, &mut saved_dx));
    let state = get_state(&slave);
    ok(&slave, "set other t", set_time(&slave, 0.9));
    ok(&slave, "set other x", set_states(&slave, &[0.0, 0.0, 0.01, 0.0]));
    let (mut x, mut dx) = (vec![0.0; n], vec![0.0; n]);
    ok(&slave, "derivatives", get_derivatives(&slave, &mut dx));
    assert_ne!(dx, saved_dx);
    // SAFETY: live instance; `state` came from it.
    unsafe { ok(&slave, "set state", (fmu.api.fmi2SetFMUstate)(slave.c, state)) };
    ok(&slave, "get x", get_states(&slave, &mut x));
    ok(&slave, "derivatives", get_derivatives(&slave, &mut dx));
    assert_eq!((&x[..], &dx), (&saved_x[..], &saved_dx));
    let bytes = serialize_and_free(&slave, state);
    let fresh = restored(&fmu, &bytes, FMI2_MODEL_EXCHANGE);
    ok(&fresh, "get x", get_states(&fresh, &mut x));
    ok(&fresh, "derivatives", get_derivatives(&fresh, &mut dx));
    assert_eq!((&x[..], &dx), (&saved_x[..], &saved_dx));
    ok(&fresh, "still in continuous-time mode", set_states(&fresh, &saved_x));
}

/// With discrete states (ABS valve, wheel lock, standstill) and many time events: an Euler run
/// continued from a saved FMU state is bit-identical to the run that saved it, in the same and in
/// a fresh instance.
#[test]
fn fmu_state_continues_an_event_driven_run_identically() {
    let fmu = open("Longitudinal2Dof");
    let slave = in_event_mode(&fmu);
    let h = 1e-4;
    euler(&slave, 0.0, 0.1, h);
    let state = get_state(&slave);
    let first = euler(&slave, 0.1, 0.2, h);
    assert!(first.events.len() > 100, "{} events", first.events.len());
    // SAFETY: live instance; `state` came from it.
    unsafe { ok(&slave, "set state", (fmu.api.fmi2SetFMUstate)(slave.c, state)) };
    assert_eq!(euler(&slave, 0.1, 0.2, h), first, "restored state diverged");
    let bytes = serialize_and_free(&slave, state);
    let fresh = restored(&fmu, &bytes, FMI2_MODEL_EXCHANGE);
    assert_eq!(euler(&fresh, 0.1, 0.2, h), first, "deserialized state diverged");
}

/// Two instances integrated at the same time in two threads give exactly what each gives alone.
#[test]
fn two_instances_in_two_threads_integrate_as_one() {
    let quarter_car = open("QuarterCar2Dof");
    let brake = open("Longitudinal2Dof");
    let alone =
        [euler(&in_event_mode(&quarter_car), 0.0, 1.0, 1e-4), euler(&in_event_mode(&brake), 0.0, 0.5, 1e-4)];
    assert_eq!(alone[0].events, [0.5, 0.7], "bump from 0.5 s, 2 m long at 10 m/s");
    assert!(alone[0].states.iter().any(|&x| x.abs() > 1e-3), "the bump moved the car");
    let together: Vec<Trace> = std::thread::scope(|scope| {
        let handles = [
            scope.spawn(|| euler(&in_event_mode(&quarter_car), 0.0, 1.0, 1e-4)),
            scope.spawn(|| euler(&in_event_mode(&brake), 0.0, 0.5, 1e-4)),
        ];
        handles.map(|h| h.join().unwrap()).into()
    });
    assert_eq!(together[0], alone[0]);
    assert_eq!(together[1], alone[1]);
    // And two instances of one FMU side by side in two threads.
    let twins: Vec<Trace> = std::thread::scope(|scope| {
        let handles = [0, 1].map(|_| scope.spawn(|| euler(&in_event_mode(&brake), 0.0, 0.5, 1e-4)));
        handles.map(|h| h.join().unwrap()).into()
    });
    assert_eq!(twins[0], alone[1]);
    assert_eq!(twins[1], alone[1]);
}

/// The time events an FMU announces, walked by jumping from one to the next with fmi2SetTime
/// (no integration needed: the schedule depends on parameters only), at most `limit` of them.
fn announced_events(slave: &Slave, limit: usize) -> Vec<f64> {
    let mut events = Vec::new();
    let mut next = event_iteration(slave);
    while let Some(t) = next.filter(|_| events.len() < limit) {
        events.push(t);
        ok(slave, "enter CT", enter_continuous_time_mode(slave));
        ok(slave, "set t", set_time(slave, t));
        ok(slave, "enter EM", enter_event_mode(slave));
        next = event_iteration(slave);
        assert_eq!(event_iteration(slave), next, "a second event iteration at {t} s changed the schedule");
    }
    events
}

fn assert_instants(actual: &[f64], expected: &[f64], what: &str) {
    assert_eq!(actual.len(), expected.len(), "{what}: {actual:?} vs {expected:?}");
    for (a, e) in actual.iter().zip(expected) {
        assert!((a - e).abs() <= 1e-9, "{what}: {a} vs {e} (all: {actual:?})");
    }
}

#[test]
fn next_event_time_is_the_road_and_steer_schedule() {
    let fmu = open("QuarterCar1Dof");
    let params = [fmu.vr("test_road_start"), fmu.vr("test_road_length"), fmu.vr("vehicle_speed")];
    for (shape, expected) in [(3, vec![0.3, 0.3 + 1.5 / 12.0]), (2, vec![0.3]), (1, vec![])] {
        let mut slave = instantiated(&fmu);
        slave.set_real(&params, &[0.3, 1.5, 12.0]).unwrap();
        set_integer(&slave, "test_road", shape);
        slave.initialize(0.0, None).unwrap();
        // A bump has a start and an end, a step only a start, the external road none.
        assert_instants(&announced_events(&slave, 10), &expected, &format!("QuarterCar1Dof road {shape}"));
    }
    let fmu = open("Bicycle2Dof");
    let mut slave = instantiated(&fmu);
    slave.set_real(&[fmu.vr("test_steer_start")], &[0.7]).unwrap();
    set_integer(&slave, "test_steer", 2);
    slave.initialize(0.0, None).unwrap();
    assert_instants(&announced_events(&slave, 10), &[0.7], "Bicycle2Dof step steer");
}

/// The sorted union of `period` multiples in (0, end] for every period, and `extra`, as instants.
fn union_of_clocks(periods: &[f64], extra: &[f64], end: f64) -> Vec<f64> {
    let mut instants: Vec<f64> = extra.to_vec();
    for &period in periods {
        instants.extend((1..).map(|k| k as f64 * period).take_while(|&t| t <= end + 1e-12));
    }
    instants.sort_by(f64::total_cmp);
    instants.dedup_by(|a, b| (*a - *b).abs() <= 1e-12);
    instants
}

/// Longitudinal2Dof's time events are the ABS sample clock (k * abs_sample_time) and the start of the
/// built-in brake (test_brake_start), not the substep clock: wheel lock and standstill are state
/// events.
#[test]
fn next_event_time_is_the_abs_clock() {
    let fmu = open("Longitudinal2Dof");
    let params = [fmu.vr("solver_max_step"), fmu.vr("abs_sample_time"), fmu.vr("test_brake_start")];
    for abs in [true, false] {
        let mut slave = instantiated(&fmu);
        slave.set_real(&params, &[0.002, 0.003, 0.0045]).unwrap();
        let vr = [fmu.vr("abs_enabled")];
        let on = fmi2Boolean::from(abs);
        // SAFETY: live instance.
        ok(&slave, "abs_enabled", unsafe { (fmu.api.fmi2SetBoolean)(slave.c, vr.as_ptr(), 1, &on) });
        slave.initialize(0.0, None).unwrap();
        let periods: &[f64] = if abs { &[0.003] } else { &[] };
        let expected = union_of_clocks(periods, &[0.0045], 0.03);
        let events = announced_events(&slave, expected.len());
        assert_instants(&events, &expected, &format!("Longitudinal2Dof, ABS {abs}"));
    }
}

/// The ACC controller samples at k / controller_rate.
#[test]
fn next_event_time_is_the_controller_sample_clock() {
    let fmu = open("AccController");
    let mut slave = instantiated(&fmu);
    slave.set_real(&[fmu.vr("controller_rate")], &[40.0]).unwrap();
    slave.initialize(0.0, None).unwrap();
    let expected = union_of_clocks(&[1.0 / 40.0], &[], 1.0);
    assert_instants(&announced_events(&slave, expected.len()), &expected, "AccController");
}

/// Outputs read in continuous-time mode at an event instant, before the event is handled, are the
/// left limit: the AccVehicle leader leaves the lane at cut_out_time (40 s) only in event mode.
/// (Models treat times within the clock resolution as the instant itself, so the left limit must
/// lie further away than one ulp.)
#[test]
fn outputs_before_an_event_are_the_left_limit() {
    let fmu = open("AccVehicle");
    let slave = in_event_mode(&fmu);
    let vr = [fmu.vr("leader_in_lane")];
    let in_lane = |slave: &Slave| {
        let mut value = 7;
        // SAFETY: live instance; one value.
        ok(slave, "leader_in_lane", unsafe { (fmu.api.fmi2GetBoolean)(slave.c, vr.as_ptr(), 1, &mut value) });
        value
    };
    event_iteration(&slave);
    ok(&slave, "enter CT", enter_continuous_time_mode(&slave));
    ok(&slave, "set t", set_time(&slave, 40.0));
    assert_eq!(in_lane(&slave), FMI2_TRUE, "left limit at the cut-out");
    ok(&slave, "enter EM", enter_event_mode(&slave));
    event_iteration(&slave);
    assert_eq!(in_lane(&slave), FMI2_FALSE, "after the cut-out event");
    ok(&slave, "enter CT", enter_continuous_time_mode(&slave));
    assert_eq!(in_lane(&slave), FMI2_FALSE, "right limit after the event");
}

/// Longitudinal2Dof's full brake without ABS, from the parameters alone: the valve builds from t = 0
/// (u = +1), so the lag is q(t) = 1 - exp(-t/T_B) and the pressure p(t) = R (t - T_B (1 - exp(-t/T_B)))
/// until it reaches the driver's pressure P at the instant returned (Newton's method on p(t) = P).
/// Parameters: the model's defaults (brake_time_constant, brake_pressure_rate, test_brake_pressure
/// from the FMU's start values, test_brake_start = 0).
struct FullBrake {
    time_constant: f64,
    rate: f64,
    full: f64,
}

impl FullBrake {
    /// From an initialized instance with the default parameters.
    fn of(slave: &mut Slave) -> FullBrake {
        let mut start = |name: &str| slave.real(name).unwrap();
        assert_eq!(start("test_brake_start"), 0.0);
        FullBrake {
            time_constant: start("brake_time_constant"),
            rate: start("brake_pressure_rate"),
            full: start("test_brake_pressure"),
        }
    }

    fn lag(&self, t: f64) -> f64 {
        1.0 - (-t / self.time_constant).exp()
    }

    fn pressure(&self, t: f64) -> f64 {
        self.rate * (t - self.time_constant * self.lag(t))
    }

    /// The instant the pressure reaches `full`.
    fn crossing(&self) -> f64 {
        let mut t = self.full / self.rate + self.time_constant;
        for _ in 0..50 {
            t -= (self.pressure(t) - self.full) / (self.rate * self.lag(t));
        }
        t
    }
}

fn abs_off(slave: &Slave) {
    let vr = [slave.fmu.vr("abs_enabled")];
    ok(slave, "abs_enabled", unsafe { (slave.api().fmi2SetBoolean)(slave.c, vr.as_ptr(), 1, &FMI2_FALSE) });
}

/// The event indicators of Longitudinal2Dof (0 pressure limit, 1 wheel, 2 standstill, 3 brake
/// applied, 4 the tire table's kinks, 5 the slip's regularisation) change sign where the thresholds
/// lie: the pressure at the closed-form crossing instant of the full brake, the wheel where its spin
/// passes zero, the standstill where the speeds fall below the stop speed (low_speed_threshold / 100)
/// with the brake able to hold the vehicle, the kinks at the nodes of the mu-slip table (reference
/// sheet §6.5) where its slope changes (braking slip 0.15: slope 3.4 below, 0.6 above) and not where
/// it does not (0.95: 0.2 on both sides), the regularisation at |v| = low_speed_threshold.
#[test]
fn event_indicators_change_sign_at_the_thresholds() {
    let fmu = open("Longitudinal2Dof");
    let mut slave = instantiated(&fmu);
    abs_off(&slave);
    slave.initialize(0.0, None).unwrap();
    let brake = FullBrake::of(&mut slave);
    let crossing = brake.crossing();
    assert!((0.05..0.08).contains(&crossing), "{crossing}");
    let stop_speed = slave.real("low_speed_threshold").unwrap() / 100.0;
    event_iteration(&slave);
    ok(&slave, "enter CT", enter_continuous_time_mode(&slave));
    let (v0, omega0) = (20.0, 20.0 / 0.381);
    let indicators = |t: f64, speed: f64, omega: f64| {
        ok(&slave, "set t", set_time(&slave, t));
        let x = [speed, omega, brake.lag(t), brake.pressure(t), 0.0, 0.0, 0.0];
        ok(&slave, "set x", set_states(&slave, &x));
        let mut z = [0.0; 6];
        ok(&slave, "fmi2GetEventIndicators", get_event_indicators(&slave, &mut z));
        z
    };
    let at_braking_slip = |s: f64| indicators(0.07, v0, (1.0 - s) * omega0)[4];
    assert!(at_braking_slip(0.149) * at_braking_slip(0.151) < 0.0, "a kink at 0.15");
    assert!(at_braking_slip(0.94) * at_braking_slip(0.96) > 0.0, "collinear nodes are no kink");
    let low_speed = 100.0 * stop_speed;
    let regularisation = |v: f64| indicators(0.07, v, 0.0)[5];
    assert!(regularisation(0.99 * low_speed) < 0.0 && regularisation(1.01 * low_speed) > 0.0);
    let before = indicators(crossing - 1e-7, v0, omega0);
    let after = indicators(crossing + 1e-7, v0, omega0);
    assert!(before[0] > 0.0 && after[0] < 0.0, "pressure limit: {before:?} -> {after:?}");
    assert!(before[1] > 0.0 && indicators(0.07, v0, -0.1)[1] < 0.0, "the wheel spins through zero");
    assert!(before[2] > 0.0, "moving: {before:?}");
    assert!(indicators(0.07, 0.5 * stop_speed, 0.0)[2] < 0.0, "slow, and the brake holds");
    assert!(indicators(0.07, 2.0 * stop_speed, 0.0)[2] > 0.0, "still too fast");
    assert!(before[3] > 0.0, "braking");
    let mut wrong = [0.0; 4];
    assert_eq!(get_event_indicators(&slave, &mut wrong), FMI2_ERROR, "ni must be 6");
}

/// Co-Simulation locates the same crossing inside its integration step: just before the closed-form
/// instant the pressure still follows p(t) below P, just after it is held at P exactly, and the
/// state event is logged within 1e-9 s of the instant (dopri5 at 1e-12, whose error in p is far
/// below the 0.2 Pa that p changes in 1e-9 s here).
#[test]
fn cosimulation_locates_the_pressure_limit_to_the_closed_form_instant() {
    let fmu = open("Longitudinal2Dof");
    let brake = FullBrake::of(&mut in_event_mode(&fmu));
    let crossing = brake.crossing();
    let run_to = |end: f64| {
        let mut slave = fmu.instantiate("cs", true).unwrap();
        abs_off(&slave);
        set_integer(&slave, "solver", 2);
        slave.set_real(&[fmu.vr("solver_tolerance")], &[1e-12]).unwrap();
        slave.initialize(0.0, None).unwrap();
        slave.do_step(0.0, end).unwrap();
        (slave.real("applied_brake_pressure").unwrap(), slave.logs())
    };
    let (below, _) = run_to(crossing - 1e-9);
    assert!(below < brake.full, "{below} must be below {}", brake.full);
    assert!(
        (below - brake.pressure(crossing - 1e-9)).abs() < 0.02,
        "{below} vs {}",
        brake.pressure(crossing - 1e-9)
    );
    let (held, logs) = run_to(crossing + 1e-9);
    assert_eq!(held, brake.full);
    let instants: Vec<f64> = logs
        .iter()
        .filter_map(|r| r.message.strip_prefix("state event at t = ")?.strip_suffix(" s")?.parse().ok())
        .collect();
    assert!(
        instants.iter().any(|t| (t - crossing).abs() <= 1e-9),
        "no state event within 1e-9 s of {crossing}: {instants:?}"
    );
}
