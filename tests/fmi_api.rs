//! The FMI 2.0 C API of the shipped FMUs, called natively: each .fmu in dist/ is unpacked, its library
//! loaded with dlopen (vdfmu::host) and driven like a master would, without mocks.
//! Expected behaviour comes from the FMI 2.0 standard (state machine, status codes) and DESIGN.md §3.
//! Run scripts/build.sh first (scripts/test.sh does).

mod common;

use common::{get_state, logged, open, serialize_and_free};
use std::ffi::CString;
use std::path::PathBuf;
use vdfmu::fmi2::types::*;
use vdfmu::host::{callbacks, Fmu, LogSink, Slave};

fn started(fmu: &Fmu) -> Slave<'_> {
    let mut slave = fmu.instantiate("test", false).unwrap();
    slave.initialize(0.0, None).unwrap();
    slave
}

fn run(slave: &mut Slave, steps: usize, h: f64, t0: f64) -> Vec<f64> {
    let outputs = slave.fmu.outputs();
    let mut trace = Vec::new();
    let mut values = vec![0.0; outputs.len()];
    for k in 0..steps {
        slave.do_step(t0 + k as f64 * h, h).unwrap();
        slave.get_real(&outputs, &mut values).unwrap();
        trace.extend_from_slice(&values);
    }
    trace
}

/// Every Real variable's value, in value-reference order.
fn all_reals(slave: &mut Slave) -> Vec<f64> {
    let names: Vec<String> =
        slave.fmu.variables.iter().filter(|v| v.type_name == "Real").map(|v| v.name.clone()).collect();
    names.iter().map(|name| slave.real(name).unwrap()).collect()
}

#[test]
fn exports_the_fmi2_platform_and_version() {
    for model in ["QuarterCar1Dof", "QuarterCar2Dof"] {
        let fmu = open(model);
        // SAFETY: both functions return static C strings.
        unsafe {
            assert_eq!(std::ffi::CStr::from_ptr((fmu.api.fmi2GetVersion)()).to_str().unwrap(), "2.0");
            assert_eq!(
                std::ffi::CStr::from_ptr((fmu.api.fmi2GetTypesPlatform)()).to_str().unwrap(),
                "default"
            );
        }
    }
}

#[test]
fn instantiate_refuses_bad_arguments_with_a_reason() {
    let fmu = open("QuarterCar2Dof");
    let sink = LogSink::default();
    let functions = callbacks(&sink);
    let guid = CString::new(fmu.guid.clone()).unwrap();
    let name = c"car";
    let wrong_guid = c"{00000000-0000-0000-0000-000000000000}";
    let instantiate =
        |name: fmi2String, kind: fmi2Type, guid: fmi2String, functions: *const fmi2CallbackFunctions| {
            // SAFETY: all pointers are NULL or valid for the call.
            unsafe { (fmu.api.fmi2Instantiate)(name, kind, guid, fmu.resource_uri.as_ptr(), functions, 0, 0) }
        };
    assert!(instantiate(name.as_ptr(), FMI2_CO_SIMULATION, wrong_guid.as_ptr(), &functions).is_null());
    assert!(sink.take().iter().any(|r| r.message.contains("GUID") && r.status == FMI2_ERROR));
    assert!(instantiate(name.as_ptr(), FMI2_CO_SIMULATION, std::ptr::null(), &functions).is_null());
    assert!(instantiate(c"".as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), &functions).is_null());
    assert!(sink.take().iter().any(|r| r.message.contains("instance name is empty")));
    assert!(instantiate(std::ptr::null(), FMI2_CO_SIMULATION, guid.as_ptr(), &functions).is_null());
    assert!(instantiate(name.as_ptr(), 7, guid.as_ptr(), &functions).is_null());
    assert!(sink.take().iter().any(|r| r.message.contains("neither Model Exchange")));
    assert!(instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), std::ptr::null()).is_null());
    let no_logger = fmi2CallbackFunctions { logger: None, ..functions };
    assert!(instantiate(name.as_ptr(), FMI2_CO_SIMULATION, guid.as_ptr(), &no_logger).is_null());
    // A NULL resource location means "no resources", not an error.
    // SAFETY: valid pointers.
    let c = unsafe {
        (fmu.api.fmi2Instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    // SAFETY: live instance.
    unsafe { (fmu.api.fmi2FreeInstance)(c) };
}

#[test]
fn instance_name_is_copied_and_environment_passed_back() {
    let fmu = open("QuarterCar1Dof");
    let sink = LogSink::default();
    let functions = callbacks(&sink);
    let guid = CString::new(fmu.guid.clone()).unwrap();
    let name = CString::new("front-left corner").unwrap();
    // SAFETY: valid pointers; the name is freed right after the call.
    let c = unsafe {
        (fmu.api.fmi2Instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            fmu.resource_uri.as_ptr(),
            &functions,
            0,
            1,
        )
    };
    drop(name);
    assert!(!c.is_null());
    // SAFETY: live instance; DoStep before initialization is an illegal call and is logged.
    unsafe {
        assert_eq!((fmu.api.fmi2DoStep)(c, 0.0, 1e-3, 1), FMI2_ERROR);
        (fmu.api.fmi2FreeInstance)(c);
    }
    let records = sink.take();
    assert!(!records.is_empty(), "the logger got nothing: componentEnvironment was not passed back");
    assert!(records.iter().all(|r| r.instance == "front-left corner"));
}

#[test]
fn call_order_is_enforced() {
    let fmu = open("QuarterCar2Dof");
    let mut slave = fmu.instantiate("order", false).unwrap();
    let vr = [fmu.vr("body_displacement")];
    let mut value = [0.0];
    assert_eq!(slave.do_step_status(0.0, 1e-3), FMI2_ERROR);
    assert!(logged(&slave, &["fmi2DoStep", "illegal call sequence"]));
    assert_eq!(slave.get_real_status(&vr, &mut value), FMI2_ERROR);
    let a = slave.api();
    // SAFETY: live instance.
    unsafe {
        assert_eq!((a.fmi2ExitInitializationMode)(slave.c), FMI2_ERROR);
        assert_eq!((a.fmi2EnterInitializationMode)(slave.c), FMI2_OK);
        assert_eq!((a.fmi2SetupExperiment)(slave.c, 0, 0.0, 0.0, 0, 0.0), FMI2_ERROR);
        assert_eq!((a.fmi2EnterInitializationMode)(slave.c), FMI2_ERROR);
        assert_eq!((a.fmi2DoStep)(slave.c, 0.0, 1e-3, 1), FMI2_ERROR);
        assert_eq!((a.fmi2ExitInitializationMode)(slave.c), FMI2_OK);
        assert_eq!((a.fmi2DoStep)(slave.c, 0.0, 1e-3, 1), FMI2_OK);
        assert_eq!((a.fmi2Terminate)(slave.c), FMI2_OK);
        assert_eq!((a.fmi2DoStep)(slave.c, 1e-3, 1e-3, 1), FMI2_ERROR);
        assert_eq!((a.fmi2GetReal)(slave.c, vr.as_ptr(), 1, value.as_mut_ptr()), FMI2_OK);
        assert_eq!((a.fmi2Reset)(slave.c), FMI2_OK);
        assert_eq!((a.fmi2EnterInitializationMode)(slave.c), FMI2_OK);
    }
}

#[test]
fn arguments_are_checked() {
    let fmu = open("QuarterCar2Dof");
    let mut slave = started(&fmu);
    let mut value = [0.0];
    // SAFETY: NULL arrays with n > 0 must be refused, not dereferenced.
    unsafe {
        assert_eq!((fmu.api.fmi2GetReal)(slave.c, std::ptr::null(), 1, value.as_mut_ptr()), FMI2_ERROR);
        assert_eq!((fmu.api.fmi2SetReal)(slave.c, [0u32].as_ptr(), 1, std::ptr::null()), FMI2_ERROR);
        assert_eq!((fmu.api.fmi2GetReal)(slave.c, std::ptr::null(), 0, std::ptr::null_mut()), FMI2_OK);
        assert_eq!(
            (fmu.api.fmi2GetRealStatus)(slave.c, FMI2_LAST_SUCCESSFUL_TIME, std::ptr::null_mut()),
            FMI2_ERROR
        );
        assert_eq!((fmu.api.fmi2GetFMUstate)(slave.c, std::ptr::null_mut()), FMI2_ERROR);
        assert_eq!((fmu.api.fmi2SetFMUstate)(slave.c, std::ptr::null_mut()), FMI2_ERROR);
        assert_eq!((fmu.api.fmi2DoStep)(std::ptr::null_mut(), 0.0, 1e-3, 1), FMI2_ERROR);
    }
    assert!(logged(&slave, &["NULL"]));
    assert_eq!(slave.get_real_status(&[9999], &mut value), FMI2_ERROR);
    assert!(logged(&slave, &["unknown value reference 9999"]));
    let mut integer = [0];
    assert_eq!(slave.get_integer_status(&[fmu.vr("sprung_mass")], &mut integer), FMI2_ERROR);
    assert!(logged(&slave, &["sprung_mass", "is a Real, not a Integer"]));
    assert_eq!(slave.set_real_status(&[fmu.vr("body_acceleration")], &[1.0]), FMI2_ERROR);
    assert!(logged(&slave, &["body_acceleration", "cannot be set"]));
    // The instance is still usable.
    slave.do_step(0.0, 1e-3).unwrap();
}

#[test]
fn non_finite_inputs_and_non_physical_parameters_are_rejected_by_name() {
    let fmu = open("QuarterCar2Dof");
    let road = fmu.vr("road_height");
    {
        let mut slave = fmu.instantiate("params", false).unwrap();
        for (name, value) in [
            ("sprung_mass", 0.0),
            ("sprung_mass", -250.0),
            ("tire_stiffness", 0.0),
            ("suspension_damping", -1.0),
        ] {
            assert_eq!(slave.set_real_status(&[fmu.vr(name)], &[value]), FMI2_ERROR, "{name} = {value}");
            assert!(logged(&slave, &[name, &format!("{value}"), "rejected"]));
        }
        assert_eq!(slave.set_integer_status(&[fmu.vr("test_road")], &[5]), FMI2_ERROR);
        assert!(logged(&slave, &["test_road = 5 rejected"]));
        // A rejected array changes nothing, not even its valid elements.
        let (mass, stiffness) = (fmu.vr("sprung_mass"), fmu.vr("suspension_stiffness"));
        assert_eq!(slave.set_real_status(&[mass, stiffness], &[300.0, f64::NAN]), FMI2_ERROR);
        slave.initialize(0.0, None).unwrap();
        assert_eq!(slave.real("sprung_mass").unwrap(), 250.0);
    }
    let mut slave = started(&fmu);
    slave.do_step(0.0, 1e-3).unwrap();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(slave.set_real_status(&[road], &[bad]), FMI2_ERROR);
        assert!(logged(&slave, &["road_height", "rejected", "not finite"]));
    }
    // Still usable, and the input kept its last valid value.
    assert_eq!(slave.real("road_height").unwrap(), 0.0);
    slave.do_step(1e-3, 1e-3).unwrap();
    assert!(slave.real("body_displacement").unwrap().is_finite());
}

#[test]
fn fixed_parameters_are_locked_after_initialization_and_tunable_ones_are_not() {
    let fmu = open("QuarterCar2Dof");
    let mut slave = started(&fmu);
    assert_eq!(slave.set_real_status(&[fmu.vr("sprung_mass")], &[300.0]), FMI2_ERROR);
    assert!(logged(&slave, &["sprung_mass is a fixed parameter"]));
    let before = slave.real("body_damping_ratio").unwrap();
    slave.set_real(&[fmu.vr("suspension_damping")], &[2000.0]).unwrap();
    let after = slave.real("body_damping_ratio").unwrap();
    assert!(after > before * 1.5, "damping ratio {before} -> {after}");
}

#[test]
fn stop_time_ends_with_discard_and_status_functions_answer() {
    let fmu = open("QuarterCar1Dof");
    let mut slave = fmu.instantiate("stop", false).unwrap();
    slave.initialize(0.0, Some(0.0105)).unwrap();
    run(&mut slave, 10, 1e-3, 0.0);
    assert_eq!(slave.do_step_status(0.01, 1e-3), FMI2_DISCARD);
    let (mut time, mut terminated) = (0.0, 0);
    // SAFETY: live instance, valid out pointers.
    unsafe {
        assert_eq!((fmu.api.fmi2GetRealStatus)(slave.c, FMI2_LAST_SUCCESSFUL_TIME, &mut time), FMI2_OK);
        assert_eq!((fmu.api.fmi2GetBooleanStatus)(slave.c, FMI2_TERMINATED, &mut terminated), FMI2_OK);
        assert_eq!((fmu.api.fmi2GetBooleanStatus)(slave.c, FMI2_PENDING_STATUS, &mut terminated), FMI2_ERROR);
    }
    assert_eq!((time, terminated), (0.0105, FMI2_TRUE));
    assert_eq!(slave.do_step_status(0.0105, 1e-3), FMI2_ERROR);
    // SAFETY: live instance.
    unsafe { assert_eq!((fmu.api.fmi2Terminate)(slave.c), FMI2_OK) };
}

#[test]
fn setup_experiment_takes_or_omits_tolerance_and_stop_time() {
    let fmu = open("QuarterCar1Dof");
    for (tolerance_defined, stop_defined) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
        let mut slave = fmu.instantiate("setup", false).unwrap();
        let a = slave.api();
        // SAFETY: live instance.
        unsafe {
            assert_eq!(
                (a.fmi2SetupExperiment)(slave.c, tolerance_defined, 1e-6, 0.5, stop_defined, 2.0),
                FMI2_OK
            );
            assert_eq!((a.fmi2EnterInitializationMode)(slave.c), FMI2_OK);
            assert_eq!((a.fmi2ExitInitializationMode)(slave.c), FMI2_OK);
        }
        slave.do_step(0.5, 0.25).unwrap();
    }
    let slave = fmu.instantiate("setup", false).unwrap();
    // SAFETY: live instance; a stop time before the start time and a negative tolerance are refused.
    unsafe {
        assert_eq!((slave.api().fmi2SetupExperiment)(slave.c, 0, 0.0, 1.0, 1, 0.5), FMI2_ERROR);
        assert_eq!((slave.api().fmi2SetupExperiment)(slave.c, 1, -1.0, 0.0, 0, 0.0), FMI2_ERROR);
    }
    assert!(logged(&slave, &["tolerance -1 must be > 0"]));
}

/// fmi2SetupExperiment's tolerance tightens solver_tolerance and never loosens it (the model's own
/// default, 1e-11 for Vehicle7Dof, 1e-6 elsewhere, is what its accuracy was measured at); the
/// parameter set afterwards still wins either way.
#[test]
fn setup_experiment_tolerance_only_tightens_the_solver_tolerance() {
    let fmu = open("Vehicle7Dof");
    let tolerance = [fmu.vr("solver_tolerance")];
    let read = |slave: &mut Slave| {
        let mut value = [0.0];
        slave.get_real(&tolerance, &mut value).unwrap();
        value[0]
    };
    for (given, expected) in [(1e-4, 1e-11), (1e-13, 1e-13)] {
        let mut slave = fmu.instantiate("tolerance", false).unwrap();
        // SAFETY: live instance.
        unsafe {
            assert_eq!((slave.api().fmi2SetupExperiment)(slave.c, 1, given, 0.0, 0, 0.0), FMI2_OK);
            assert_eq!((slave.api().fmi2EnterInitializationMode)(slave.c), FMI2_OK);
        }
        assert_eq!(read(&mut slave), expected);
        slave.set_real(&tolerance, &[1e-3]).unwrap();
        assert_eq!(read(&mut slave), 1e-3);
    }
}

#[test]
fn steps_are_checked_against_the_instance_time() {
    let fmu = open("QuarterCar1Dof");
    let mut slave = started(&fmu);
    for h in [0.0, -1e-3, f64::NAN] {
        assert_eq!(slave.do_step_status(0.0, h), FMI2_ERROR);
    }
    assert_eq!(slave.do_step_status(0.5, 1e-3), FMI2_ERROR);
    assert!(logged(&slave, &["currentCommunicationPoint 0.5 is not the end of the previous step"]));
    // Any h > 0 works, including steps far longer than solver_max_step.
    slave.do_step(0.0, 0.2345).unwrap();
    slave.do_step(0.2345, 1e-7).unwrap();
}

/// One fmi2DoStep takes at most 1e6 substeps: at solver_max_step = 1e-6 s a step of 1 s is the
/// limit, one of 1.5 s is refused with the number of substeps it would need.
#[test]
fn a_step_needing_more_than_a_million_substeps_is_refused() {
    let fmu = open("QuarterCar1Dof");
    let mut slave = fmu.instantiate("test", true).unwrap();
    slave.set_real(&[fmu.vr("solver_max_step")], &[1e-6]).unwrap();
    slave.initialize(0.0, None).unwrap();
    assert_eq!(slave.do_step_status(0.0, 1.5), FMI2_ERROR);
    assert!(logged(&slave, &["needs 1.5e6 substeps", "at most 1e6 per fmi2DoStep"]));
    let mut slave = fmu.instantiate("test", true).unwrap();
    slave.set_real(&[fmu.vr("solver_max_step")], &[1e-6]).unwrap();
    slave.initialize(0.0, None).unwrap();
    slave.do_step(0.0, 1.0).unwrap();
}

#[test]
fn unsupported_functions_say_so() {
    let fmu = open("QuarterCar2Dof");
    let slave = started(&fmu);
    let a = slave.api();
    let (mut real, mut integer, mut status) = (0.0, 0, 0);
    let mut string: fmi2String = std::ptr::null();
    // SAFETY: live instance; the arrays are empty.
    unsafe {
        let none = std::ptr::null();
        assert_eq!(
            (a.fmi2GetDirectionalDerivative)(slave.c, none, 0, none, 0, std::ptr::null(), &mut real),
            FMI2_ERROR
        );
        assert_eq!(
            (a.fmi2SetRealInputDerivatives)(slave.c, none, 0, std::ptr::null(), std::ptr::null()),
            FMI2_ERROR
        );
        assert_eq!(
            (a.fmi2GetRealOutputDerivatives)(slave.c, none, 0, std::ptr::null(), &mut real),
            FMI2_ERROR
        );
        assert_eq!((a.fmi2CancelStep)(slave.c), FMI2_ERROR);
        assert_eq!((a.fmi2GetStatus)(slave.c, FMI2_DO_STEP_STATUS, &mut status), FMI2_ERROR);
        assert_eq!((a.fmi2GetIntegerStatus)(slave.c, FMI2_DO_STEP_STATUS, &mut integer), FMI2_ERROR);
        assert_eq!((a.fmi2GetStringStatus)(slave.c, FMI2_PENDING_STATUS, &mut string), FMI2_ERROR);
    }
    let logs = slave.logs();
    assert_eq!(logs.iter().filter(|r| r.message.contains("not supported")).count(), 7, "{logs:#?}");
}

#[test]
fn log_categories_filter_and_messages_are_escaped() {
    let fmu = open("QuarterCar1Dof");
    let mut slave = fmu.instantiate("logging", false).unwrap();
    slave.initialize(0.0, None).unwrap();
    assert!(slave.logs().is_empty(), "events were logged with loggingOn = false");
    let events = [c"logEvents".as_ptr()];
    let unknown = [c"logEverything 100% #1".as_ptr()];
    // SAFETY: live instance, arrays of C strings.
    unsafe {
        assert_eq!((fmu.api.fmi2SetDebugLogging)(slave.c, 1, 1, unknown.as_ptr()), FMI2_ERROR);
        assert!(logged(&slave, &["unknown log category", "100%% ##1"]));
        assert_eq!((fmu.api.fmi2SetDebugLogging)(slave.c, 1, 1, events.as_ptr()), FMI2_OK);
        assert_eq!((fmu.api.fmi2Reset)(slave.c), FMI2_OK);
    }
    assert!(slave.logs().iter().any(|r| r.category == "logEvents"));
    // SAFETY: as above; switching everything off silences errors too.
    unsafe {
        assert_eq!((fmu.api.fmi2SetDebugLogging)(slave.c, 0, 0, std::ptr::null()), FMI2_OK);
        assert_eq!((fmu.api.fmi2DoStep)(slave.c, 0.0, 1e-3, 1), FMI2_ERROR);
    }
    assert!(slave.logs().is_empty());
}

#[test]
fn instances_are_independent_in_one_process_and_across_threads() {
    let fmu = open("QuarterCar2Dof");
    let reference = run(&mut started(&fmu), 500, 1e-3, 0.0);
    fn heavy(fmu: &Fmu) -> Slave<'_> {
        let mut slave = fmu.instantiate("heavy", false).unwrap();
        slave.set_real(&[fmu.vr("sprung_mass")], &[400.0]).unwrap();
        slave.initialize(0.0, None).unwrap();
        slave
    }
    let mut light = started(&fmu);
    let mut other = heavy(&fmu);
    let mut light_trace = Vec::new();
    let mut heavy_trace = Vec::new();
    for k in 0..500 {
        let t = k as f64 * 1e-3;
        light_trace.extend(run(&mut light, 1, 1e-3, t));
        heavy_trace.extend(run(&mut other, 1, 1e-3, t));
    }
    assert_eq!(light_trace, reference, "a second instance changed the first");
    assert_ne!(heavy_trace, reference);
    let threaded: Vec<Vec<f64>> = std::thread::scope(|scope| {
        let handles = [
            scope.spawn(|| run(&mut started(&fmu), 500, 1e-3, 0.0)),
            scope.spawn(|| run(&mut heavy(&fmu), 500, 1e-3, 0.0)),
        ];
        handles.map(|h| h.join().unwrap()).into()
    });
    assert_eq!(threaded[0], reference);
    assert_eq!(threaded[1], heavy_trace);
}

#[test]
fn serialization_refuses_a_small_buffer_and_free_clears_the_pointer() {
    let fmu = open("QuarterCar2Dof");
    let slave = started(&fmu);
    let mut state = get_state(&slave);
    let mut size = 0;
    let mut bytes = [0 as fmi2Byte; 8];
    // SAFETY: live instance; the buffer is smaller than announced would need, and is not written.
    unsafe {
        assert_eq!((fmu.api.fmi2SerializedFMUstateSize)(slave.c, state, &mut size), FMI2_OK);
        assert!(size > bytes.len());
        assert_eq!(
            (fmu.api.fmi2SerializeFMUstate)(slave.c, state, bytes.as_mut_ptr(), bytes.len()),
            FMI2_ERROR
        );
        assert_eq!((fmu.api.fmi2FreeFMUstate)(slave.c, &mut state), FMI2_OK);
    }
    assert!(state.is_null());
    assert!(logged(&slave, &["too small"]));
}

#[test]
fn foreign_or_damaged_state_bytes_are_refused() {
    let one = open("QuarterCar1Dof");
    let two = open("QuarterCar2Dof");
    let serialized = |fmu: &Fmu| {
        let slave = started(fmu);
        serialize_and_free(&slave, get_state(&slave))
    };
    let good = serialized(&two);
    let mut slave = two.instantiate("victim", false).unwrap();
    let attempt = |bytes: &[fmi2Byte], words: &[&str]| {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: the slice is valid for its length.
        let status =
            unsafe { (two.api.fmi2DeSerializeFMUstate)(slave.c, bytes.as_ptr(), bytes.len(), &mut state) };
        assert_eq!(status, FMI2_ERROR, "{words:?}");
        assert!(state.is_null());
        assert!(logged(&slave, words));
    };
    attempt(&serialized(&one), &["belongs to model QuarterCar1Dof"]);
    let mut version = good.clone();
    version[12] = 9;
    attempt(&version, &["format version 9"]);
    let mut flipped = good.clone();
    let middle = flipped.len() / 2;
    flipped[middle] ^= 0x55;
    attempt(&flipped, &["checksum"]);
    attempt(&good[..good.len() - 3], &["FMU state"]);
    attempt(&[0x42; 64], &["not a vdfmu FMU state"]);
    attempt(&[], &["too short"]);
    slave.initialize(0.0, None).unwrap();
}

#[test]
fn reset_returns_to_start_values() {
    let fmu = open("QuarterCar2Dof");
    let fresh = all_reals(&mut started(&fmu));
    let mut slave = fmu.instantiate("reset", false).unwrap();
    slave.set_real(&[fmu.vr("sprung_mass"), fmu.vr("road_height")], &[400.0, 0.02]).unwrap();
    slave.initialize(0.0, None).unwrap();
    run(&mut slave, 100, 1e-3, 0.0);
    // SAFETY: live instance.
    unsafe { assert_eq!((fmu.api.fmi2Reset)(slave.c), FMI2_OK) };
    slave.initialize(0.0, None).unwrap();
    let after = all_reals(&mut slave);
    assert_eq!(after, fresh);
}

#[test]
fn a_non_finite_state_is_an_error_that_reset_recovers() {
    let fmu = open("QuarterCar2Dof");
    let mut slave = fmu.instantiate("blow-up", false).unwrap();
    // Legal but absurd: 0.1 kg body and wheel on 1e9 N/m springs (the ends of their ranges) have
    // omega h ~ 140 at the 1 ms substep, where RK4 amplifies ~1e7 per substep: the state overflows
    // within 0.1 s of the bump.
    let names = ["sprung_mass", "unsprung_mass", "suspension_stiffness", "tire_stiffness", "test_road_start"];
    let vrs: Vec<u32> = names.iter().map(|n| fmu.vr(n)).collect();
    slave.set_real(&vrs, &[0.1, 0.1, 1e9, 1e9, 0.0]).unwrap();
    slave.initialize(0.0, None).unwrap();
    assert_eq!(slave.do_step_status(0.0, 0.1), FMI2_ERROR);
    assert!(logged(&slave, &["non-finite"]));
    let mut time = f64::NAN;
    // SAFETY: live instance.
    unsafe {
        assert_eq!((fmu.api.fmi2GetRealStatus)(slave.c, FMI2_LAST_SUCCESSFUL_TIME, &mut time), FMI2_OK)
    };
    assert!((0.0..0.1).contains(&time));
    assert!(slave.real("body_displacement").unwrap().is_finite(), "the last finite state is kept");
    assert_eq!(slave.do_step_status(time, 1e-3), FMI2_ERROR);
    unsafe { assert_eq!((fmu.api.fmi2Reset)(slave.c), FMI2_OK) };
    slave.initialize(0.0, None).unwrap();
    slave.do_step(0.0, 0.1).unwrap();
}

#[test]
fn a_million_steps_keep_exact_time() {
    let fmu = open("QuarterCar1Dof");
    let mut slave = started(&fmu);
    let h = 1e-3;
    let n = 1_000_000;
    for k in 0..n {
        slave.do_step(k as f64 * h, h).unwrap();
    }
    let mut time = 0.0;
    // SAFETY: live instance.
    unsafe {
        assert_eq!((fmu.api.fmi2GetRealStatus)(slave.c, FMI2_LAST_SUCCESSFUL_TIME, &mut time), FMI2_OK)
    };
    assert!((time - n as f64 * h).abs() <= 1e-12 * n as f64 * h, "time {time}");
    // A master that accumulates t += h drifts by rounding; the FMU follows it without complaint.
    let mut slave = started(&fmu);
    let mut t = 0.0;
    for _ in 0..n {
        slave.do_step(t, h).unwrap();
        t += h;
    }
}

/// Every FMU in dist/: FMU state get → continue → set → continue is bit-identical, serialized bytes
/// continue bit-identically in a fresh (never initialized) instance, and fmi2Reset gives the start
/// values back.
#[test]
fn every_fmu_round_trips_its_state_and_resets() {
    let dist = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("dist");
    let mut checked = 0;
    for entry in std::fs::read_dir(&dist).expect("dist/ exists (run scripts/build.sh)") {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("fmu") {
            continue;
        }
        let fmu = Fmu::open(&path).unwrap();
        let name = &fmu.identifier;
        let h = 1e-3;
        let mut slave = started(&fmu);
        let initial = all_reals(&mut slave);
        run(&mut slave, 300, h, 0.0);
        let state = get_state(&slave);
        let first = run(&mut slave, 300, h, 0.3);
        // SAFETY: live instance; `state` came from it.
        unsafe { assert_eq!((fmu.api.fmi2SetFMUstate)(slave.c, state), FMI2_OK, "{name}") };
        assert_eq!(run(&mut slave, 300, h, 0.3), first, "{name}: restored state diverged");
        let bytes = serialize_and_free(&slave, state);
        assert_eq!(
            run(&mut common::restored(&fmu, &bytes, FMI2_CO_SIMULATION), 300, h, 0.3),
            first,
            "{name}: deserialized state diverged"
        );
        // SAFETY: live instance.
        unsafe { assert_eq!((fmu.api.fmi2Reset)(slave.c), FMI2_OK) };
        slave.initialize(0.0, None).unwrap();
        let after = all_reals(&mut slave);
        assert_eq!(after, initial, "{name}: reset did not restore the start values");
        checked += 1;
    }
    assert!(checked >= 2, "only {checked} FMUs in dist/");
}

/// Every FMU in dist/ survives extreme but finite parameter and input values without a panic: each
/// call may be refused with fmi2Error (range checks, invalid parameters, a diverging state), but
/// none may answer fmi2Fatal, which only a caught panic produces.
#[test]
fn extreme_values_never_panic() {
    let dist = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("dist");
    let extremes = [0.0, 1e-9, -1.0, 1e9, -1e9];
    for entry in std::fs::read_dir(&dist).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("fmu") {
            continue;
        }
        let fmu = Fmu::open(&path).unwrap();
        let settable = |v: &&vdfmu::host::HostVariable| {
            (v.causality == "parameter" && !v.name.starts_with("solver")) || v.causality == "input"
        };
        for variable in fmu.variables.iter().filter(settable) {
            let trials: Vec<(Vec<f64>, Vec<i32>)> = match variable.type_name.as_str() {
                "Real" => extremes.iter().map(|&x| (vec![x], vec![])).collect(),
                "Integer" | "Enumeration" => (-1..=12).map(|i| (vec![], vec![i])).collect(),
                _ => continue,
            };
            for (reals, integers) in trials {
                let mut slave = fmu.instantiate("extreme", false).unwrap();
                let vr = [variable.value_reference];
                let mut statuses = vec![if reals.is_empty() {
                    slave.set_integer_status(&vr, &integers)
                } else {
                    slave.set_real_status(&vr, &reals)
                }];
                let a = slave.api();
                // SAFETY: live instance.
                unsafe {
                    statuses.push((a.fmi2SetupExperiment)(slave.c, 0, 0.0, 0.0, 0, 0.0));
                    statuses.push((a.fmi2EnterInitializationMode)(slave.c));
                    statuses.push((a.fmi2ExitInitializationMode)(slave.c));
                }
                for k in 0..20 {
                    statuses.push(slave.do_step_status(k as f64 * 1e-3, 1e-3));
                }
                let mut outputs = vec![0.0; fmu.outputs().len()];
                statuses.push(slave.get_real_status(&fmu.outputs(), &mut outputs));
                assert!(
                    !statuses.contains(&FMI2_FATAL),
                    "{} with {} = {reals:?}{integers:?} panicked: {:?}",
                    fmu.identifier,
                    variable.name,
                    slave.logs().iter().filter(|r| r.status == FMI2_FATAL).collect::<Vec<_>>()
                );
            }
        }
    }
}
