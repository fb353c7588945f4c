//! The C side of every FMI 2.0 function, generic over the model. `export_fmu!` binds them to the
//! exported symbols. Here live pointer checks, panic containment and logging of rejected calls.

use super::instance::{Instance, Kind, Outcome, Phase, Snapshot, StepResult};
use super::logger::{Category, Logger};
use super::serial;
use super::types::*;
use super::ModelInfo;
use crate::model::{Model, Value};
use libc::size_t;
use std::ffi::{CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::Arc;

pub fn types_platform() -> fmi2String {
    c"default".as_ptr()
}

pub fn version() -> fmi2String {
    c"2.0".as_ptr()
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `body` on the instance behind `c`: a rejected call is logged and returns fmi2Error, a panic is
/// caught, logged and returns fmi2Fatal (the instance then only accepts fmi2FreeInstance).
///
/// # Safety
/// `c` must be NULL or a component returned by this model's fmi2Instantiate and not yet freed.
pub unsafe fn call<M: Model>(
    c: fmi2Component,
    function: &str,
    body: impl FnOnce(&mut Instance<M>) -> Outcome<fmi2Status>,
) -> fmi2Status {
    let Some(instance) = (c as *mut Instance<M>).as_mut() else {
        return FMI2_ERROR;
    };
    if instance.logger.is_enabled(Category::All) {
        instance.logger.log(Category::All, &format!("{function} called"));
    }
    if instance.phase() == Phase::Fatal {
        instance.logger.log(
            Category::Error,
            &format!("{function}: the instance had a fatal error; only fmi2FreeInstance is allowed"),
        );
        return FMI2_ERROR;
    }
    let instance_ptr: *mut Instance<M> = instance;
    match catch_unwind(AssertUnwindSafe(|| body(&mut *instance_ptr))) {
        Ok(Ok(status)) => status,
        Ok(Err(message)) => {
            (*instance_ptr).logger.log(Category::Error, &format!("{function}: {message}"));
            FMI2_ERROR
        }
        Err(payload) => {
            let instance = &mut *instance_ptr;
            instance.set_fatal();
            instance
                .logger
                .log(Category::Fatal, &format!("{function}: internal error: {}", panic_text(&*payload)));
            FMI2_FATAL
        }
    }
}

fn ok(outcome: Outcome) -> Outcome<fmi2Status> {
    outcome.map(|()| FMI2_OK)
}

/// A C array as a slice; NULL is only accepted for an empty array.
unsafe fn slice<'a, T>(ptr: *const T, n: size_t, what: &str) -> Outcome<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(format!("{what} is NULL but {n} elements were announced"))
    } else {
        Ok(std::slice::from_raw_parts(ptr, n))
    }
}

unsafe fn slice_mut<'a, T>(ptr: *mut T, n: size_t, what: &str) -> Outcome<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(format!("{what} is NULL but {n} elements were announced"))
    } else {
        Ok(std::slice::from_raw_parts_mut(ptr, n))
    }
}

unsafe fn text<'a>(ptr: fmi2String) -> Option<&'a str> {
    if ptr.is_null() {
        None
    } else {
        CStr::from_ptr(ptr).to_str().ok()
    }
}

/// The folder behind the `file:` URI that fmi2Instantiate receives as fmuResourceLocation, as a
/// path of the platform the FMU runs on. None if it is not a `file:` URI of a local folder.
pub fn resource_folder(uri: &str) -> Option<PathBuf> {
    folder_of_file_uri(uri, cfg!(windows)).map(PathBuf::from)
}

/// `uri` percent-decoded to a path. Accepts what tools actually send: `file:///a/b`, `file:/a/b`,
/// `file://localhost/a/b`, and for Windows (`windows`) `file:///C:/a/b`, `file://C:/a/b`,
/// `file:/C:\a\b` (backslashes), the old `C|` drive spelling, and `file://server/share/a` (UNC,
/// `\\server\share\a`). Windows paths come back with backslashes and without the slash before
/// the drive letter. Invalid `%` escapes are kept as they are.
fn folder_of_file_uri(uri: &str, windows: bool) -> Option<String> {
    let scheme = uri.get(..5).filter(|s| s.eq_ignore_ascii_case("file:"))?;
    let rest = &uri[scheme.len()..];
    let is_separator = |c: char| c == '/' || (windows && c == '\\');
    let (host, path) = match rest.strip_prefix("//") {
        Some(after) => {
            let end = after.find(is_separator).unwrap_or(after.len());
            let (host, path) = after.split_at(end);
            if windows && drive(host).is_some() {
                ("", after)
            } else {
                (host, path)
            }
        }
        None => ("", rest),
    };
    let path = percent_decode(path)?;
    if !windows {
        let local = host.is_empty() || host.eq_ignore_ascii_case("localhost");
        return (local && path.starts_with('/')).then_some(path);
    }
    let path = path.replace('/', "\\");
    if !host.is_empty() && !host.eq_ignore_ascii_case("localhost") {
        return Some(format!("\\\\{}{path}", percent_decode(host)?));
    }
    let relative = path.trim_start_matches('\\');
    match drive(relative.split('\\').next().unwrap_or("")) {
        Some(letter) => Some(format!("{letter}:{}", &relative[2..])),
        // No drive letter: a path from the root of the current drive, as Windows reads `\a\b`.
        None => path.starts_with('\\').then_some(path),
    }
}

/// The letter of a drive spelled `C:` or `C|`.
fn drive(text: &str) -> Option<char> {
    let mut chars = text.chars();
    match (chars.next(), chars.next(), chars.next()) {
        (Some(letter), Some(':' | '|'), None) if letter.is_ascii_alphabetic() => Some(letter),
        _ => None,
    }
}

/// `%XX` escapes decoded; the result must be UTF-8. A `%` not followed by two hex digits stays.
fn percent_decode(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let escaped = bytes
            .get(i + 1..i + 3)
            .filter(|_| bytes[i] == b'%')
            .and_then(|hex| u8::from_str_radix(std::str::from_utf8(hex).ok()?, 16).ok());
        match escaped {
            Some(byte) => {
                decoded.push(byte);
                i += 3;
            }
            None => {
                decoded.push(bytes[i]);
                i += 1;
            }
        }
    }
    String::from_utf8(decoded).ok()
}

/// fmi2Instantiate. Returns NULL (after logging why, when a logger exists) for a missing logger,
/// an empty instance name, Model Exchange, or a GUID that is not this FMU's.
///
/// # Safety
/// Pointer arguments must be NULL or valid for the call, as FMI 2.0 requires.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    info: Arc<ModelInfo<M>>,
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let Some(functions) = functions.as_ref() else {
        return std::ptr::null_mut();
    };
    if functions.logger.is_none() {
        return std::ptr::null_mut();
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = text(instance_name).unwrap_or("");
        let logger = Logger::new(functions, CString::new(name).unwrap_or_default(), logging_on != FMI2_FALSE);
        let refuse = |message: String| {
            logger.log(Category::Error, &format!("fmi2Instantiate: {message}"));
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return refuse("the instance name is empty".into());
        }
        let kind = match fmu_type {
            FMI2_CO_SIMULATION => Kind::CoSimulation,
            FMI2_MODEL_EXCHANGE => Kind::ModelExchange,
            other => {
                return refuse(format!("fmuType {other} is neither Model Exchange (0) nor Co-Simulation (1)"))
            }
        };
        match text(guid) {
            Some(g) if g == info.guid.as_str() => {}
            other => {
                return refuse(format!(
                    "GUID {:?} does not match this FMU's {}",
                    other.unwrap_or("<NULL>"),
                    info.guid
                ))
            }
        }
        let resources = text(resource_location).and_then(resource_folder);
        let instance = Box::new(Instance::new(info, kind, logger, resources));
        Box::into_raw(instance) as fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` must be NULL or a live component of this model; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if !c.is_null() {
        let _ = catch_unwind(|| drop(Box::from_raw(c as *mut Instance<M>)));
    }
}

/// # Safety
/// As for [`call`]; `categories` must hold `n` C strings.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    call::<M>(c, "fmi2SetDebugLogging", |inst| {
        let names = slice(categories, n, "categories")?;
        if names.is_empty() {
            inst.logger.set_all(on != FMI2_FALSE);
            return Ok(FMI2_OK);
        }
        let mut parsed = Vec::with_capacity(names.len());
        for &name in names {
            let name = text(name).ok_or("a category name is NULL or not UTF-8")?;
            parsed.push(Category::from_name(name).ok_or_else(|| format!("unknown log category {name:?}"))?);
        }
        for category in parsed {
            inst.logger.set(category, on != FMI2_FALSE);
        }
        Ok(FMI2_OK)
    })
}

/// # Safety
/// As for [`call`].
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: f64,
    start: f64,
    stop_defined: fmi2Boolean,
    stop: f64,
) -> fmi2Status {
    call::<M>(c, "fmi2SetupExperiment", |inst| {
        ok(inst.setup_experiment(
            (tolerance_defined != FMI2_FALSE).then_some(tolerance),
            start,
            (stop_defined != FMI2_FALSE).then_some(stop),
        ))
    })
}

/// # Safety
/// As for [`call`].
pub unsafe fn simple<M: Model>(
    c: fmi2Component,
    function: &str,
    op: fn(&mut Instance<M>) -> Outcome,
) -> fmi2Status {
    call::<M>(c, function, |inst| ok(op(inst)))
}

/// # Safety
/// As for [`call`]; the arrays must hold `n` elements.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut f64,
) -> fmi2Status {
    call::<M>(c, "fmi2GetReal", |inst| ok(inst.get_real(slice(vr, n, "vr")?, slice_mut(value, n, "value")?)))
}

/// # Safety
/// As for [`call`]; the arrays must hold `n` elements.
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    call::<M>(c, "fmi2GetInteger", |inst| {
        let out = slice_mut(value, n, "value")?;
        ok(inst.get(slice(vr, n, "vr")?, "Integer", |i, v| {
            if let Value::Integer(x) | Value::Enumeration { value: x, .. } = v {
                out[i] = x;
            }
        }))
    })
}

/// # Safety
/// As for [`call`]; the arrays must hold `n` elements.
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, "fmi2GetBoolean", |inst| {
        let out = slice_mut(value, n, "value")?;
        ok(inst.get(slice(vr, n, "vr")?, "Boolean", |i, v| {
            if let Value::Boolean(b) = v {
                out[i] = fmi2Boolean::from(b);
            }
        }))
    })
}

/// # Safety
/// As for [`call`]; the arrays must hold `n` elements. The returned strings live until the next call.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *mut fmi2String,
) -> fmi2Status {
    call::<M>(c, "fmi2GetString", |inst| {
        let out = slice_mut(value, n, "value")?;
        let mut strings = Vec::with_capacity(n);
        inst.get(slice(vr, n, "vr")?, "String", |_, v| {
            if let Value::String(s) = v {
                strings.push(CString::new(s.replace('\0', " ")).unwrap_or_default());
            }
        })?;
        for (slot, s) in out.iter_mut().zip(inst.hold_strings(strings)) {
            *slot = s.as_ptr();
        }
        Ok(FMI2_OK)
    })
}

/// # Safety
/// As for [`call`]; the arrays must hold `n` elements.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const f64,
) -> fmi2Status {
    call::<M>(c, "fmi2SetReal", |inst| {
        let values = slice(value, n, "value")?;
        ok(inst.set(slice(vr, n, "vr")?, "Real", |i| Value::Real(values[i])))
    })
}

/// # Safety
/// As for [`call`]; the arrays must hold `n` elements.
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    call::<M>(c, "fmi2SetInteger", |inst| {
        let values = slice(value, n, "value")?;
        ok(inst.set(slice(vr, n, "vr")?, "Integer", |i| Value::Integer(values[i])))
    })
}

/// # Safety
/// As for [`call`]; the arrays must hold `n` elements.
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, "fmi2SetBoolean", |inst| {
        let values = slice(value, n, "value")?;
        ok(inst.set(slice(vr, n, "vr")?, "Boolean", |i| Value::Boolean(values[i] != FMI2_FALSE)))
    })
}

/// # Safety
/// As for [`call`]; the arrays must hold `n` elements.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: size_t,
    value: *const fmi2String,
) -> fmi2Status {
    call::<M>(c, "fmi2SetString", |inst| {
        let pointers = slice(value, n, "value")?;
        let mut values = Vec::with_capacity(n);
        for &p in pointers {
            values.push(text(p).ok_or("a string value is NULL or not UTF-8")?.to_string());
        }
        ok(inst.set(slice(vr, n, "vr")?, "String", |i| Value::String(values[i].clone())))
    })
}

/// # Safety
/// As for [`call`]; `state` must be valid for writing, and `*state` NULL or a state of this model.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    call::<M>(c, "fmi2GetFMUstate", |inst| {
        let slot = state.as_mut().ok_or("FMUstate pointer is NULL")?;
        let snapshot = inst.get_state()?;
        match (*slot as *mut Snapshot<M>).as_mut() {
            Some(existing) => *existing = snapshot,
            None => *slot = Box::into_raw(Box::new(snapshot)) as fmi2FMUstate,
        }
        Ok(FMI2_OK)
    })
}

/// # Safety
/// As for [`call`]; `state` must be NULL or a state of this model.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    call::<M>(c, "fmi2SetFMUstate", |inst| {
        let snapshot = (state as *const Snapshot<M>).as_ref().ok_or("FMUstate is NULL")?;
        ok(inst.set_state(snapshot))
    })
}

/// # Safety
/// As for [`call`]; `state` must be NULL or point to NULL or a state of this model.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    call::<M>(c, "fmi2FreeFMUstate", |_| {
        if let Some(slot) = state.as_mut() {
            if !slot.is_null() {
                drop(Box::from_raw(*slot as *mut Snapshot<M>));
                *slot = std::ptr::null_mut();
            }
        }
        Ok(FMI2_OK)
    })
}

/// # Safety
/// As for [`call`]; `state` must be a state of this model, `size` valid for writing.
pub unsafe fn serialized_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    call::<M>(c, "fmi2SerializedFMUstateSize", |inst| {
        let snapshot = (state as *mut Snapshot<M>).as_mut().ok_or("FMUstate is NULL")?;
        let out = size.as_mut().ok_or("size pointer is NULL")?;
        *out = serial::serialize(&inst.info, snapshot).len();
        Ok(FMI2_OK)
    })
}

/// # Safety
/// As for [`call`]; `bytes` must hold `size` bytes.
pub unsafe fn serialize<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    call::<M>(c, "fmi2SerializeFMUstate", |inst| {
        let snapshot = (state as *mut Snapshot<M>).as_mut().ok_or("FMUstate is NULL")?;
        let data = serial::serialize(&inst.info, snapshot);
        if size < data.len() {
            return Err(format!("buffer of {size} bytes is too small for {} bytes", data.len()));
        }
        let out = slice_mut(bytes as *mut u8, data.len(), "serializedState")?;
        out.copy_from_slice(&data);
        Ok(FMI2_OK)
    })
}

/// # Safety
/// As for [`call`]; `bytes` must hold `size` bytes, `state` valid for writing.
pub unsafe fn deserialize<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: size_t,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    call::<M>(c, "fmi2DeSerializeFMUstate", |inst| {
        let data = slice(bytes as *const u8, size, "serializedState")?;
        let slot = state.as_mut().ok_or("FMUstate pointer is NULL")?;
        let snapshot = inst.deserialize_state(data)?;
        match (*slot as *mut Snapshot<M>).as_mut() {
            Some(existing) => *existing = snapshot,
            None => *slot = Box::into_raw(Box::new(snapshot)) as fmi2FMUstate,
        }
        Ok(FMI2_OK)
    })
}

/// # Safety
/// As for [`call`].
pub unsafe fn do_step<M: Model>(c: fmi2Component, current: f64, h: f64) -> fmi2Status {
    call::<M>(c, "fmi2DoStep", |inst| {
        inst.do_step(current, h).map(|r| match r {
            StepResult::Complete => FMI2_OK,
            StepResult::Discard => FMI2_DISCARD,
        })
    })
}

/// # Safety
/// As for [`call`]; `value` valid for writing.
pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut f64,
) -> fmi2Status {
    call::<M>(c, "fmi2GetRealStatus", |inst| {
        let out = value.as_mut().ok_or("value pointer is NULL")?;
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            return Err(format!("status kind {kind} is not a Real status (use fmi2LastSuccessfulTime)"));
        }
        *out = inst.last_successful_time()?;
        Ok(FMI2_OK)
    })
}

/// # Safety
/// As for [`call`]; `value` valid for writing.
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, "fmi2GetBooleanStatus", |inst| {
        let out = value.as_mut().ok_or("value pointer is NULL")?;
        if kind != FMI2_TERMINATED {
            return Err(format!("status kind {kind} is not a Boolean status (use fmi2Terminated)"));
        }
        *out = fmi2Boolean::from(inst.terminated()?);
        Ok(FMI2_OK)
    })
}

/// Functions of capabilities this FMU does not declare: always fmi2Error, with the reason logged.
///
/// # Safety
/// As for [`call`].
pub unsafe fn unsupported<M: Model>(c: fmi2Component, function: &str, reason: &str) -> fmi2Status {
    let reason = reason.to_string();
    call::<M>(c, function, move |_| Err(format!("not supported: {reason}")))
}

fn boolean(value: bool) -> fmi2Boolean {
    if value {
        FMI2_TRUE
    } else {
        FMI2_FALSE
    }
}

/// # Safety
/// As for [`call`]; `info` valid for writing.
pub unsafe fn new_discrete_states<M: Model>(c: fmi2Component, info: *mut fmi2EventInfo) -> fmi2Status {
    call::<M>(c, "fmi2NewDiscreteStates", |inst| {
        let out = info.as_mut().ok_or("fmi2EventInfo pointer is NULL")?;
        let event = inst.new_discrete_states()?;
        *out = fmi2EventInfo {
            new_discrete_states_needed: FMI2_FALSE,
            terminate_simulation: FMI2_FALSE,
            nominals_of_continuous_states_changed: FMI2_FALSE,
            values_of_continuous_states_changed: boolean(event.values_of_continuous_states_changed),
            next_event_time_defined: boolean(event.next_event_time.is_some()),
            next_event_time: event.next_event_time.unwrap_or(0.0),
        };
        Ok(FMI2_OK)
    })
}

/// # Safety
/// As for [`call`]; the flags valid for writing.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, "fmi2CompletedIntegratorStep", |inst| {
        let enter = enter_event_mode.as_mut().ok_or("enterEventMode pointer is NULL")?;
        let terminate = terminate_simulation.as_mut().ok_or("terminateSimulation pointer is NULL")?;
        (*enter, *terminate) = (boolean(inst.completed_integrator_step()?), FMI2_FALSE);
        Ok(FMI2_OK)
    })
}

/// # Safety
/// As for [`call`].
pub unsafe fn set_time<M: Model>(c: fmi2Component, time: f64) -> fmi2Status {
    call::<M>(c, "fmi2SetTime", |inst| ok(inst.set_time(time)))
}

/// # Safety
/// As for [`call`]; `x` must hold `n` elements.
pub unsafe fn set_continuous_states<M: Model>(c: fmi2Component, x: *const f64, n: size_t) -> fmi2Status {
    call::<M>(c, "fmi2SetContinuousStates", |inst| ok(inst.set_continuous_states(slice(x, n, "x")?)))
}

/// # Safety
/// As for [`call`]; `out` must hold `n` elements. `op` fills an array of one Model Exchange query.
pub unsafe fn get_array<M: Model>(
    c: fmi2Component,
    function: &str,
    out: *mut f64,
    n: size_t,
    op: fn(&mut Instance<M>, &mut [f64]) -> Outcome,
) -> fmi2Status {
    call::<M>(c, function, |inst| ok(op(inst, slice_mut(out, n, "array")?)))
}

#[cfg(test)]
mod tests {
    use super::folder_of_file_uri;
    use crate::host::file_uri;

    /// Spellings of fmuResourceLocation seen from importers (FMI 2.0 section 2.1.6 asks for an
    /// RFC 3986 file URI; fmpy writes `Path.as_uri()`, others drop a slash or keep backslashes).
    #[test]
    fn unix_file_uris_give_the_absolute_path() {
        for (uri, path) in [
            ("file:///tmp/fmu/resources/", "/tmp/fmu/resources/"),
            ("file:/tmp/fmu/resources", "/tmp/fmu/resources"),
            ("file://localhost/tmp/fmu", "/tmp/fmu"),
            ("FILE:///tmp/a%20b/%C3%A4", "/tmp/a b/ä"),
            ("file:///tmp/100%/x", "/tmp/100%/x"),
        ] {
            assert_eq!(folder_of_file_uri(uri, false).as_deref(), Some(path), "{uri}");
        }
        for uri in ["file://server/share", "file:relative/dir", "http:///tmp", "/tmp/fmu", "", "file:///%FF"]
        {
            assert_eq!(folder_of_file_uri(uri, false), None, "{uri}");
        }
    }

    #[test]
    fn windows_file_uris_give_a_drive_or_unc_path_with_backslashes() {
        for (uri, path) in [
            ("file:///C:/Users/me/fmu/resources/", r"C:\Users\me\fmu\resources\"),
            ("file:///c:/Program%20Files/a%2Bb", r"c:\Program Files\a+b"),
            ("file://C:/fmu/resources", r"C:\fmu\resources"),
            ("file:/C:/fmu", r"C:\fmu"),
            (r"file:///C:\Temp\fmu x\resources\", r"C:\Temp\fmu x\resources\"),
            (r"file:/Z:\tmp\fmu", r"Z:\tmp\fmu"),
            ("file:///C|/old/style", r"C:\old\style"),
            ("file:///C%3A/encoded/colon", r"C:\encoded\colon"),
            ("file://localhost/D:/data", r"D:\data"),
            ("file://fileserver/share/fmu", r"\\fileserver\share\fmu"),
            ("file:///tmp/fmu", r"\tmp\fmu"),
            ("file:///C:/%E6%97%A5%E6%9C%AC", r"C:\日本"),
        ] {
            assert_eq!(folder_of_file_uri(uri, true).as_deref(), Some(path), "{uri}");
        }
        for uri in ["file:relative", "C:/not/a/uri", "file:///C:/%FF"] {
            assert_eq!(folder_of_file_uri(uri, true), None, "{uri}");
        }
    }

    /// The host's URI writer and the FMU's reader agree on awkward paths of both platforms.
    #[test]
    fn the_hosts_file_uri_reads_back_to_the_same_path() {
        for path in ["/tmp/a b/c%d/e#f?g", "/tmp/ä/日本/x+y;z", "/"] {
            assert_eq!(folder_of_file_uri(&file_uri(path, false), false).as_deref(), Some(path));
        }
        for path in [r"C:\Users\a b\AppData\Local\Temp\x%y", r"Z:\tmp\日本\#1", r"D:\"] {
            let uri = file_uri(path, true);
            assert!(uri.starts_with("file:///") && !uri.contains('\\'), "{uri}");
            assert_eq!(folder_of_file_uri(&uri, true).as_deref(), Some(path));
        }
    }
}
