//! A minimal native FMI 2.0 importer (Co-Simulation and Model Exchange): unpacks an .fmu, loads the
//! library of the platform it runs on (binaries/linux64, win64 or darwin64), and calls it like a master would. Used
//! by the C-API tests, the benchmark and `vdfmu trace`, so they exercise the shipped artifact, not
//! the Rust code behind it.

mod library;

use crate::fmi2::types::*;
use libc::{c_void, size_t};
pub use library::{EXTENSION, PLATFORM_FOLDER};
use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

macro_rules! api {
    ($(#[$doc:meta])* $api:ident { $($name:ident : $ty:ty),+ $(,)? }) => {
        $(#[$doc])*
        #[allow(non_snake_case)]
        pub struct $api { $(pub $name: $ty),+ }

        impl $api {
            unsafe fn resolve(library: &library::Library) -> Result<$api, String> {
                Ok($api { $($name: {
                    let name = CStr::from_bytes_with_nul(concat!(stringify!($name), "\0").as_bytes())
                        .expect("NUL-terminated literal");
                    let symbol = library
                        .symbol(name)
                        .ok_or_else(|| format!("symbol {} is missing", stringify!($name)))?;
                    std::mem::transmute::<*mut c_void, $ty>(symbol)
                }),+ })
            }
        }
    };
}

type C = fmi2Component;
type Vr = *const fmi2ValueReference;

api! {
    /// The 34 functions of the FMI 2.0 common and Co-Simulation API, resolved from the library.
    Api {
        fmi2GetTypesPlatform: unsafe extern "C" fn() -> fmi2String,
        fmi2GetVersion: unsafe extern "C" fn() -> fmi2String,
        fmi2SetDebugLogging: unsafe extern "C" fn(C, fmi2Boolean, size_t, *const fmi2String) -> fmi2Status,
        fmi2Instantiate: unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> C,
        fmi2FreeInstance: unsafe extern "C" fn(C),
        fmi2SetupExperiment: unsafe extern "C" fn(C, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status,
        fmi2EnterInitializationMode: unsafe extern "C" fn(C) -> fmi2Status,
        fmi2ExitInitializationMode: unsafe extern "C" fn(C) -> fmi2Status,
        fmi2Terminate: unsafe extern "C" fn(C) -> fmi2Status,
        fmi2Reset: unsafe extern "C" fn(C) -> fmi2Status,
        fmi2GetReal: unsafe extern "C" fn(C, Vr, size_t, *mut f64) -> fmi2Status,
        fmi2GetInteger: unsafe extern "C" fn(C, Vr, size_t, *mut fmi2Integer) -> fmi2Status,
        fmi2GetBoolean: unsafe extern "C" fn(C, Vr, size_t, *mut fmi2Boolean) -> fmi2Status,
        fmi2GetString: unsafe extern "C" fn(C, Vr, size_t, *mut fmi2String) -> fmi2Status,
        fmi2SetReal: unsafe extern "C" fn(C, Vr, size_t, *const f64) -> fmi2Status,
        fmi2SetInteger: unsafe extern "C" fn(C, Vr, size_t, *const fmi2Integer) -> fmi2Status,
        fmi2SetBoolean: unsafe extern "C" fn(C, Vr, size_t, *const fmi2Boolean) -> fmi2Status,
        fmi2SetString: unsafe extern "C" fn(C, Vr, size_t, *const fmi2String) -> fmi2Status,
        fmi2GetFMUstate: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status,
        fmi2SetFMUstate: unsafe extern "C" fn(C, fmi2FMUstate) -> fmi2Status,
        fmi2FreeFMUstate: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status,
        fmi2SerializedFMUstateSize: unsafe extern "C" fn(C, fmi2FMUstate, *mut size_t) -> fmi2Status,
        fmi2SerializeFMUstate: unsafe extern "C" fn(C, fmi2FMUstate, *mut fmi2Byte, size_t) -> fmi2Status,
        fmi2DeSerializeFMUstate: unsafe extern "C" fn(C, *const fmi2Byte, size_t, *mut fmi2FMUstate) -> fmi2Status,
        fmi2GetDirectionalDerivative: unsafe extern "C" fn(C, Vr, size_t, Vr, size_t, *const f64, *mut f64) -> fmi2Status,
        fmi2SetRealInputDerivatives: unsafe extern "C" fn(C, Vr, size_t, *const fmi2Integer, *const f64) -> fmi2Status,
        fmi2GetRealOutputDerivatives: unsafe extern "C" fn(C, Vr, size_t, *const fmi2Integer, *mut f64) -> fmi2Status,
        fmi2DoStep: unsafe extern "C" fn(C, f64, f64, fmi2Boolean) -> fmi2Status,
        fmi2CancelStep: unsafe extern "C" fn(C) -> fmi2Status,
        fmi2GetStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Status) -> fmi2Status,
        fmi2GetRealStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut f64) -> fmi2Status,
        fmi2GetIntegerStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status,
        fmi2GetBooleanStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status,
        fmi2GetStringStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2String) -> fmi2Status,
    }
}

api! {
    /// The 10 Model Exchange functions, resolved from the library when it has them (an FMU of
    /// another exporter may be Co-Simulation only, like the benchmark's PythonFMU peer).
    ModelExchangeApi {
        fmi2EnterEventMode: unsafe extern "C" fn(C) -> fmi2Status,
        fmi2NewDiscreteStates: unsafe extern "C" fn(C, *mut fmi2EventInfo) -> fmi2Status,
        fmi2EnterContinuousTimeMode: unsafe extern "C" fn(C) -> fmi2Status,
        fmi2CompletedIntegratorStep: unsafe extern "C" fn(C, fmi2Boolean, *mut fmi2Boolean, *mut fmi2Boolean) -> fmi2Status,
        fmi2SetTime: unsafe extern "C" fn(C, f64) -> fmi2Status,
        fmi2SetContinuousStates: unsafe extern "C" fn(C, *const f64, size_t) -> fmi2Status,
        fmi2GetDerivatives: unsafe extern "C" fn(C, *mut f64, size_t) -> fmi2Status,
        fmi2GetEventIndicators: unsafe extern "C" fn(C, *mut f64, size_t) -> fmi2Status,
        fmi2GetContinuousStates: unsafe extern "C" fn(C, *mut f64, size_t) -> fmi2Status,
        fmi2GetNominalsOfContinuousStates: unsafe extern "C" fn(C, *mut f64, size_t) -> fmi2Status,
    }
}

/// A variable as the FMU's modelDescription.xml declares it.
#[derive(Debug, Clone)]
pub struct HostVariable {
    pub name: String,
    pub value_reference: u32,
    pub causality: String,
    pub variability: String,
    /// Real, Integer, Boolean, String or Enumeration.
    pub type_name: String,
    /// The `unit` attribute of a Real, if it has one.
    pub unit: Option<String>,
    /// For the derivative of a continuous state: the state's value reference.
    pub derivative_of: Option<u32>,
}

/// One message the FMU sent to the logger.
#[derive(Debug, Clone)]
pub struct LogRecord {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

/// Where the logger callback writes; its address is the componentEnvironment.
#[derive(Default)]
pub struct LogSink {
    pub records: Mutex<Vec<LogRecord>>,
}

impl LogSink {
    pub fn take(&self) -> Vec<LogRecord> {
        std::mem::take(&mut *self.records.lock().unwrap_or_else(|e| e.into_inner()))
    }
}

unsafe fn owned(text: fmi2String) -> String {
    if text.is_null() {
        "<NULL>".into()
    } else {
        CStr::from_ptr(text).to_string_lossy().into_owned()
    }
}

/// Receives log messages. The FMI logger type is C-variadic, which stable Rust cannot define; our
/// FMUs pass no variadic arguments (messages are escaped), and on the x86-64 (System V and Windows)
/// and AArch64 C ABIs a non-variadic callee reads the fixed arguments of a variadic call correctly.
unsafe extern "C" fn record_log(
    environment: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    if let Some(sink) = (environment as *const LogSink).as_ref() {
        let record = LogRecord {
            instance: owned(instance),
            status,
            category: owned(category),
            message: owned(message),
        };
        sink.records.lock().unwrap_or_else(|e| e.into_inner()).push(record);
    }
}

/// Callbacks that log into `sink`.
pub fn callbacks(sink: &LogSink) -> fmi2CallbackFunctions {
    type Fixed =
        unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);
    // SAFETY: see record_log.
    let logger = unsafe { std::mem::transmute::<Fixed, VariadicLogger>(record_log as Fixed) };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: sink as *const LogSink as *mut c_void,
    }
}

type VariadicLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);

/// startTime, stopTime and stepSize of the modelDescription's DefaultExperiment, in s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    pub start: f64,
    pub stop: Option<f64>,
    pub step: Option<f64>,
}

/// An unpacked FMU with its library loaded.
pub struct Fmu {
    pub api: Api,
    /// None for a Co-Simulation-only library.
    pub model_exchange: Option<ModelExchangeApi>,
    /// Unloaded in drop before the folder is removed (Windows cannot delete a loaded DLL).
    library: Option<library::Library>,
    dir: PathBuf,
    /// Whether dropping the Fmu removes `dir` (true when `open` unpacked it).
    owns_dir: bool,
    pub guid: String,
    pub identifier: String,
    pub variables: Vec<HostVariable>,
    /// The continuous states in Model Exchange order (that of `<Derivatives>`), by name.
    pub states: Vec<String>,
    pub default_experiment: DefaultExperiment,
    /// file: URI of the unpacked resources/ folder, passed to fmi2Instantiate; a caller may replace it
    /// with another spelling of the same folder.
    pub resource_uri: CString,
}

// SAFETY: the library handle and function pointers may be used from any thread; FMI instances are
// independent of each other.
unsafe impl Send for Fmu {}
unsafe impl Sync for Fmu {}

static UNPACKED: AtomicUsize = AtomicUsize::new(0);

fn attribute(element: &quick_xml::events::BytesStart, name: &str) -> Option<String> {
    element
        .attributes()
        .flatten()
        .find(|a| a.key.as_ref() == name.as_bytes())
        .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
}

/// What the host reads from modelDescription.xml.
struct Description {
    guid: String,
    identifier: String,
    variables: Vec<HostVariable>,
    states: Vec<String>,
    default_experiment: DefaultExperiment,
}

/// GUID, model identifier, variables, continuous states and default experiment from
/// modelDescription.xml.
fn parse(xml: &str) -> Result<Description, String> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut guid, mut identifier, mut variables) = (String::new(), String::new(), Vec::new());
    let mut default_experiment = DefaultExperiment { start: 0.0, stop: None, step: None };
    let number = |e: &quick_xml::events::BytesStart, name| attribute(e, name).and_then(|v| v.parse().ok());
    let mut current: Option<HostVariable> = None;
    let (mut in_derivatives, mut derivative_indices) = (false, Vec::<usize>::new());
    loop {
        match reader.read_event().map_err(|e| format!("modelDescription.xml: {e}"))? {
            Event::Start(e) | Event::Empty(e) => match e.name().as_ref() {
                b"fmiModelDescription" => guid = attribute(&e, "guid").unwrap_or_default(),
                b"CoSimulation" => identifier = attribute(&e, "modelIdentifier").unwrap_or_default(),
                b"DefaultExperiment" => {
                    default_experiment = DefaultExperiment {
                        start: number(&e, "startTime").unwrap_or(0.0),
                        stop: number(&e, "stopTime"),
                        step: number(&e, "stepSize"),
                    }
                }
                b"ScalarVariable" => {
                    current = Some(HostVariable {
                        name: attribute(&e, "name").unwrap_or_default(),
                        value_reference: attribute(&e, "valueReference")
                            .and_then(|v| v.parse().ok())
                            .unwrap_or(0),
                        causality: attribute(&e, "causality").unwrap_or_else(|| "local".into()),
                        variability: attribute(&e, "variability").unwrap_or_else(|| "continuous".into()),
                        type_name: String::new(),
                        unit: None,
                        derivative_of: None,
                    })
                }
                name @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration") => {
                    if let Some(mut variable) = current.take() {
                        variable.type_name = String::from_utf8_lossy(name).into_owned();
                        variable.unit = attribute(&e, "unit");
                        // `derivative` is the 1-based index of the state variable.
                        variable.derivative_of = attribute(&e, "derivative")
                            .and_then(|i| i.parse::<u32>().ok())
                            .map(|i| i.saturating_sub(1));
                        variables.push(variable);
                    }
                }
                b"Derivatives" => in_derivatives = true,
                b"Unknown" if in_derivatives => {
                    derivative_indices.extend(attribute(&e, "index").and_then(|i| i.parse::<usize>().ok()))
                }
                _ => {}
            },
            Event::End(e) if e.name().as_ref() == b"Derivatives" => in_derivatives = false,
            Event::Eof => break,
            _ => {}
        }
    }
    let mut states = Vec::with_capacity(derivative_indices.len());
    for index in derivative_indices {
        let state = index
            .checked_sub(1)
            .and_then(|i| variables.get(i))
            .and_then(|d: &HostVariable| d.derivative_of)
            .and_then(|vr| variables.iter().find(|v| v.value_reference == vr))
            .ok_or_else(|| {
                format!("modelDescription.xml: <Derivatives> index {index} names no derivative")
            })?;
        states.push(state.name.clone());
    }
    Ok(Description { guid, identifier, variables, states, default_experiment })
}

/// Bytes a URI path may carry as they are (RFC 3986 unreserved characters and the separators);
/// every other byte of the UTF-8 path is percent-encoded.
fn plain_in_uri(byte: u8) -> bool {
    byte.is_ascii_alphanumeric() || b"-._~/:".contains(&byte)
}

/// The `file:` URI of an absolute path: `file:///tmp/a%20b` for `/tmp/a b`, and on Windows
/// (`windows`) `file:///C:/Users/a%20b` for `C:\Users\a b`, as fmpy and most tools write it.
pub fn file_uri(path: &str, windows: bool) -> String {
    let path = if windows { path.replace('\\', "/") } else { path.to_string() };
    let mut uri = String::from(if path.starts_with('/') { "file://" } else { "file:///" });
    for &byte in path.as_bytes() {
        if plain_in_uri(byte) {
            uri.push(byte as char);
        } else {
            uri.push_str(&format!("%{byte:02X}"));
        }
    }
    uri
}

/// Unpacks the .fmu at `path` into a fresh temporary folder and returns the folder.
pub fn unpack(path: &Path) -> Result<PathBuf, String> {
    let n = UNPACKED.fetch_add(1, Ordering::SeqCst);
    let dir = std::env::temp_dir().join(format!("vdfmu-host-{}-{n}", std::process::id()));
    extract(path, &dir)?;
    Ok(dir)
}

/// Unpacks the .fmu at `path` into `dir`.
fn extract(path: &Path, dir: &Path) -> Result<(), String> {
    let file = std::fs::File::open(path)
        .map_err(|e| format!("{}: {e} (run scripts/build.sh first)", path.display()))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", path.display()))?;
    archive.extract(dir).map_err(|e| format!("{}: {e}", path.display()))
}

impl Fmu {
    /// Unpacks `path` into a fresh temporary folder (removed on drop) and loads the library of the
    /// platform this host runs on.
    pub fn open(path: &Path) -> Result<Fmu, String> {
        let dir = unpack(path)?;
        let mut fmu = Fmu::load(&dir)?;
        fmu.owns_dir = true;
        Ok(fmu)
    }

    /// Unpacks `path` into `dir` (removed on drop if `owns_dir`) and loads this platform's library.
    pub fn open_in(path: &Path, dir: &Path, owns_dir: bool) -> Result<Fmu, String> {
        extract(path, dir)?;
        let mut fmu = Fmu::load(dir)?;
        fmu.owns_dir = owns_dir;
        Ok(fmu)
    }

    /// Loads the library of an FMU unpacked into `dir` (see [`unpack`]); the folder stays in
    /// place after drop, so one unpacked FMU can be loaded and unloaded many times.
    pub fn load(dir: &Path) -> Result<Fmu, String> {
        let dir = std::path::absolute(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).map_err(|e| e.to_string())?;
        let Description { guid, identifier, variables, states, default_experiment } = parse(&xml)?;
        let library_path =
            dir.join("binaries").join(PLATFORM_FOLDER).join(format!("{identifier}.{EXTENSION}"));
        let library = library::open(&library_path)?;
        // SAFETY: the symbols have the FMI 2.0 signatures declared in `api!`.
        let api = unsafe { Api::resolve(&library) }?;
        // SAFETY: as above.
        let model_exchange = unsafe { ModelExchangeApi::resolve(&library) }.ok();
        let resources = dir.join("resources").join("");
        let uri = file_uri(&resources.to_string_lossy(), cfg!(windows));
        let resource_uri = CString::new(uri).map_err(|e| e.to_string())?;
        Ok(Fmu {
            api,
            model_exchange,
            library: Some(library),
            dir,
            owns_dir: false,
            guid,
            identifier,
            variables,
            states,
            default_experiment,
            resource_uri,
        })
    }

    /// The folder the FMU was unpacked into.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    pub fn variable(&self, name: &str) -> Result<&HostVariable, String> {
        self.variables
            .iter()
            .find(|v| v.name == name)
            .ok_or_else(|| format!("{} has no variable {name}", self.identifier))
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.variable(name).map(|v| v.value_reference).unwrap_or_else(|e| panic!("{e}"))
    }

    /// Value references of every Real output.
    pub fn outputs(&self) -> Vec<u32> {
        self.reals("output")
    }

    /// Value references of every Real input.
    pub fn inputs(&self) -> Vec<u32> {
        self.reals("input")
    }

    fn reals(&self, causality: &str) -> Vec<u32> {
        self.variables
            .iter()
            .filter(|v| v.causality == causality && v.type_name == "Real")
            .map(|v| v.value_reference)
            .collect()
    }

    /// A co-simulation instance with a logger that records into the slave's own sink.
    pub fn instantiate(&self, name: &str, logging_on: bool) -> Result<Slave<'_>, String> {
        self.instantiate_as(name, FMI2_CO_SIMULATION, logging_on)
    }

    /// An instance of the interface `fmu_type` (FMI2_CO_SIMULATION or FMI2_MODEL_EXCHANGE).
    pub fn instantiate_as(
        &self,
        name: &str,
        fmu_type: fmi2Type,
        logging_on: bool,
    ) -> Result<Slave<'_>, String> {
        let sink = Box::new(LogSink::default());
        let functions = Box::new(callbacks(&sink));
        let name_c = CString::new(name).map_err(|e| e.to_string())?;
        let guid = CString::new(self.guid.as_str()).map_err(|e| e.to_string())?;
        // SAFETY: all pointers are valid for the call; `functions` and `sink` outlive the instance.
        let c = unsafe {
            (self.api.fmi2Instantiate)(
                name_c.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                self.resource_uri.as_ptr(),
                &*functions,
                FMI2_FALSE,
                fmi2Boolean::from(logging_on),
            )
        };
        if c.is_null() {
            return Err(format!("fmi2Instantiate returned NULL: {:?}", sink.take()));
        }
        Ok(Slave { fmu: self, c, sink, _functions: functions })
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // Every Slave borrows the Fmu, so no instance is alive any more.
        drop(self.library.take());
        if self.owns_dir {
            let _ = std::fs::remove_dir_all(&self.dir);
        }
    }
}

/// One instance, freed on drop.
pub struct Slave<'a> {
    pub fmu: &'a Fmu,
    pub c: fmi2Component,
    pub sink: Box<LogSink>,
    _functions: Box<fmi2CallbackFunctions>,
}

// SAFETY: an FMI instance may move between threads as long as one thread uses it at a time.
unsafe impl Send for Slave<'_> {}

impl Slave<'_> {
    fn check(&self, function: &str, status: fmi2Status) -> Result<(), String> {
        if status == FMI2_OK {
            Ok(())
        } else {
            Err(format!("{function} returned {status}: {:?}", self.sink.take()))
        }
    }

    pub fn api(&self) -> &Api {
        &self.fmu.api
    }

    /// The Model Exchange functions; panics (in the test or tool using the host) if the library has none.
    pub fn me_api(&self) -> &ModelExchangeApi {
        self.fmu.model_exchange.as_ref().expect("the FMU library exports no Model Exchange functions")
    }

    /// SetupExperiment (no tolerance), EnterInitializationMode, ExitInitializationMode.
    pub fn initialize(&mut self, start: f64, stop: Option<f64>) -> Result<(), String> {
        let a = self.api();
        // SAFETY: `self.c` is a live instance of this library.
        unsafe {
            self.check(
                "fmi2SetupExperiment",
                (a.fmi2SetupExperiment)(
                    self.c,
                    0,
                    0.0,
                    start,
                    fmi2Boolean::from(stop.is_some()),
                    stop.unwrap_or(0.0),
                ),
            )?;
            self.check("fmi2EnterInitializationMode", (a.fmi2EnterInitializationMode)(self.c))?;
            self.check("fmi2ExitInitializationMode", (a.fmi2ExitInitializationMode)(self.c))
        }
    }

    pub fn do_step_status(&mut self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { (self.api().fmi2DoStep)(self.c, t, h, FMI2_TRUE) }
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let status = self.do_step_status(t, h);
        self.check("fmi2DoStep", status)
    }

    pub fn set_real_status(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both arrays hold vrs.len() elements.
        unsafe { (self.api().fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        let status = self.set_real_status(vrs, values);
        self.check("fmi2SetReal", status)
    }

    pub fn get_real_status(&mut self, vrs: &[u32], values: &mut [f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both arrays hold vrs.len() elements.
        unsafe { (self.api().fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) }
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        let status = self.get_real_status(vrs, values);
        self.check("fmi2GetReal", status)
    }

    /// One Real by name.
    pub fn real(&mut self, name: &str) -> Result<f64, String> {
        let mut value = [0.0];
        self.get_real(&[self.fmu.vr(name)], &mut value)?;
        Ok(value[0])
    }

    pub fn set_integer_status(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both arrays hold vrs.len() elements.
        unsafe { (self.api().fmi2SetInteger)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_integer_status(&mut self, vrs: &[u32], values: &mut [i32]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both arrays hold vrs.len() elements.
        unsafe { (self.api().fmi2GetInteger)(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) }
    }

    /// The instance's current FMU state as fmi2SerializeFMUstate bytes.
    pub fn serialized_state(&mut self) -> Result<Vec<u8>, String> {
        let (a, c) = (self.api(), self.c);
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let mut size: size_t = 0;
        // SAFETY: live instance; `state` comes from it and is freed once; the buffer holds `size`
        // bytes.
        unsafe {
            self.check("fmi2GetFMUstate", (a.fmi2GetFMUstate)(c, &mut state))?;
            let mut bytes = vec![0 as fmi2Byte; 0];
            let mut status = (a.fmi2SerializedFMUstateSize)(c, state, &mut size);
            if status == FMI2_OK {
                bytes.resize(size, 0);
                status = (a.fmi2SerializeFMUstate)(c, state, bytes.as_mut_ptr(), size);
            }
            let freed = (a.fmi2FreeFMUstate)(c, &mut state);
            self.check("fmi2SerializeFMUstate", status)?;
            self.check("fmi2FreeFMUstate", freed)?;
            Ok(bytes.into_iter().map(|b| b as u8).collect())
        }
    }

    /// Sets the instance to the state in `bytes` (from [`Slave::serialized_state`], possibly
    /// written by another platform's library).
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let (a, c) = (self.api(), self.c);
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: live instance; the slice is valid for its length; `state` is freed once.
        unsafe {
            let status =
                (a.fmi2DeSerializeFMUstate)(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut state);
            self.check("fmi2DeSerializeFMUstate", status)?;
            let set = (a.fmi2SetFMUstate)(c, state);
            let freed = (a.fmi2FreeFMUstate)(c, &mut state);
            self.check("fmi2SetFMUstate", set)?;
            self.check("fmi2FreeFMUstate", freed)
        }
    }

    /// Messages logged since the last call.
    pub fn logs(&self) -> Vec<LogRecord> {
        self.sink.take()
    }
}

impl Drop for Slave<'_> {
    fn drop(&mut self) {
        // SAFETY: live instance, freed exactly once.
        unsafe { (self.fmu.api.fmi2FreeInstance)(self.c) };
    }
}
