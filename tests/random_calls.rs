//! Seeded random calls of the whole FMI 2.0 C API on every FMU in dist/ (issue 14, defect 6).
//!
//! Every function is called, in and out of order, with NULL pointers, unknown and mistyped value
//! references, extreme and denormal values (±1e308, 5e-324, NaN, ±inf, 0, negatives) for parameters
//! and inputs, huge, tiny and negative step sizes, garbage and damaged FMU-state bytes, damaged
//! table files and odd strings (empty, not UTF-8, very long, with % and #). What must hold, from the
//! FMI 2.0 standard and DESIGN.md §3:
//! - nothing crashes (the calls run in a child process; a signal is a failure),
//! - no call hangs: each one returns within `call_limit()` (a hang detector, not a speed test),
//! - no call answers fmi2Fatal or logs with status fmi2Fatal (only a caught panic does that),
//! - no Get answers fmi2OK with a NaN or an infinity, a Boolean other than 0/1 or a NULL string,
//! - no forbidden OK: a NaN or infinite Set, a step size that is not finite and positive, a bad GUID,
//!   a missing logger or an empty instance name is refused.
//!
//! The call sequence depends only on the seed and the FMU's modelDescription.xml, so a failure is
//! reproduced by its seed and call index; the message names both and the call. Environment:
//! `VDFMU_FUZZ_SEED` (a number, or `random`; fixed by default), `VDFMU_FUZZ_BUDGET` (seconds over
//! all FMUs, default 90), `VDFMU_FUZZ_ONLY` (one model identifier), `VDFMU_FUZZ_CALLS` (run exactly
//! this many calls per FMU instead of a time budget), `VDFMU_FUZZ_CALL_LIMIT` (seconds, see below).
//! Run scripts/build.sh first (scripts/test.sh does). Unix only (child processes and the call
//! journal); the win64 libraries are exercised under wine by tests/fmi_api.rs and tests/win64_wine.rs.
#![cfg(unix)]

use std::ffi::{CStr, CString};
use std::os::unix::fs::FileExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use vdfmu::fmi2::types::*;
use vdfmu::host::{callbacks, unpack, Fmu, LogSink};

const DEFAULT_SEED: u64 = 0x5eed_0014;
const DEFAULT_BUDGET_S: f64 = 90.0;
/// Child processes at once (CI has 2 cores).
const WORKERS: usize = 2;
const SLOTS: usize = 3;
const STATE_SLOTS: usize = 3;
/// An FMU's run stops after this many kinds of violation, each reported with its reproducer.
const MAX_REPORTS: usize = 4;

/// The longest a single call may take before it counts as a hang [s]. The FMI layer documents
/// a floor of solver_max_step (1e-6 s) and a maximum number of substeps per fmi2DoStep; at the
/// slowest FMU's cost per substep (Vehicle7Dof, about 20 µs per 1 ms substep with its default dopri5,
/// `vdfmu bench`, and at most 10 000 dopri5 trials in one substep) that bounds a call to a few
/// seconds. 30 s leaves room for a loaded 2-core CI machine.
fn call_limit() -> Duration {
    let seconds = env_f64("VDFMU_FUZZ_CALL_LIMIT").unwrap_or(30.0);
    Duration::from_secs_f64(seconds)
}

fn env_f64(name: &str) -> Option<f64> {
    std::env::var(name).ok().and_then(|v| v.parse().ok())
}

// ------------------------------------------------------------------------------------------------
// Random numbers (SplitMix64: tiny, seedable, identical everywhere)

#[derive(Clone)]
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64 <= p
    }
    fn pick<T: Clone>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())].clone()
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

fn fnv(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| (h ^ b as u64).wrapping_mul(0x100_0000_01b3))
}

// ------------------------------------------------------------------------------------------------
// What the generator knows about an FMU: its modelDescription.xml and resource files.

#[derive(Debug, Clone)]
struct Var {
    vr: u32,
    name: String,
    type_name: String,
    causality: String,
    start: Option<String>,
}

struct Catalog {
    identifier: String,
    variables: Vec<Var>,
    /// Files in resources/, by absolute path.
    resources: Vec<PathBuf>,
    step_size: f64,
}

impl Catalog {
    fn read(dir: &Path) -> Catalog {
        use quick_xml::events::Event;
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
        let mut reader = quick_xml::Reader::from_str(&xml);
        let attr = |e: &quick_xml::events::BytesStart, name: &str| {
            e.attributes()
                .flatten()
                .find(|a| a.key.as_ref() == name.as_bytes())
                .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
        };
        let (mut identifier, mut variables, mut step_size) = (String::new(), Vec::new(), 1e-3);
        let mut current: Option<Var> = None;
        loop {
            match reader.read_event().unwrap() {
                Event::Start(e) | Event::Empty(e) => match e.name().as_ref() {
                    b"CoSimulation" => identifier = attr(&e, "modelIdentifier").unwrap(),
                    b"DefaultExperiment" => {
                        step_size = attr(&e, "stepSize").and_then(|s| s.parse().ok()).unwrap_or(1e-3)
                    }
                    b"ScalarVariable" => {
                        current = Some(Var {
                            vr: attr(&e, "valueReference").unwrap().parse().unwrap(),
                            name: attr(&e, "name").unwrap(),
                            type_name: String::new(),
                            causality: attr(&e, "causality").unwrap_or_else(|| "local".into()),
                            start: None,
                        })
                    }
                    name @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration") => {
                        if let Some(mut v) = current.take() {
                            v.type_name = String::from_utf8_lossy(name).into_owned();
                            v.start = attr(&e, "start");
                            variables.push(v);
                        }
                    }
                    _ => {}
                },
                Event::Eof => break,
                _ => {}
            }
        }
        let mut resources: Vec<PathBuf> = std::fs::read_dir(dir.join("resources"))
            .map(|d| d.flatten().map(|e| e.path()).filter(|p| p.is_file()).collect())
            .unwrap_or_default();
        resources.sort();
        Catalog { identifier, variables, resources, step_size }
    }

    fn of_type(&self, type_name: &str) -> Vec<&Var> {
        self.variables.iter().filter(|v| v.type_name == type_name).collect()
    }

    fn max_vr(&self) -> u32 {
        self.variables.iter().map(|v| v.vr).max().unwrap_or(0)
    }
}

// ------------------------------------------------------------------------------------------------
// Calls: pure data, generated from the seed alone.

/// A C string argument.
#[derive(Clone)]
enum Text {
    Null,
    Bytes(Vec<u8>),
    /// A damaged copy of resource file `source`, written to a temporary file; the path is passed.
    DamagedTable {
        source: usize,
        seed: u64,
    },
}

/// Readable in a reproducer: long texts shortened, bytes that are not UTF-8 as hex.
impl std::fmt::Debug for Text {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Text::Null => write!(f, "NULL"),
            Text::DamagedTable { source, seed } => {
                write!(f, "DamagedTable {{ source: {source}, seed: {seed} }}")
            }
            Text::Bytes(b) => match std::str::from_utf8(b) {
                Ok(t) if t.len() > 40 => write!(f, "{:?}… ({} bytes)", &t[..40], t.len()),
                Ok(t) => write!(f, "{t:?}"),
                Err(_) => write!(f, "bytes {:02x?}", b),
            },
        }
    }
}

#[derive(Debug, Clone, Copy)]
enum Guid {
    Correct,
    Null,
    Wrong,
    CorrectWithSpace,
}

#[derive(Debug, Clone)]
enum Resources {
    Correct,
    Other(Text),
}

#[derive(Debug, Clone, Copy)]
enum Callbacks {
    Valid,
    Null,
    NoLogger,
}

/// The value-reference array of a call.
#[derive(Debug, Clone)]
enum Refs {
    Some(Vec<u32>),
    /// A NULL array with this many elements announced.
    Null(usize),
}

impl Refs {
    fn len(&self) -> usize {
        match self {
            Refs::Some(v) => v.len(),
            Refs::Null(n) => *n,
        }
    }
}

#[derive(Debug, Clone, Copy)]
enum Current {
    /// The instance's time as the master tracks it.
    Exact,
    Ulps(i64),
    Offset(f64),
    Absolute(f64),
}

#[derive(Clone)]
enum StateBytes {
    Garbage(Vec<u8>),
    /// Serialized bytes kept from an earlier call, damaged at `edit` (index, xor) and cut to `keep`.
    Kept {
        index: usize,
        edit: Option<(usize, u8)>,
        keep: Option<usize>,
    },
    Null(usize),
}

impl std::fmt::Debug for StateBytes {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            StateBytes::Garbage(g) => {
                write!(f, "Garbage({} random bytes, from {:02x?})", g.len(), &g[..g.len().min(8)])
            }
            StateBytes::Kept { index, edit, keep } => {
                write!(f, "Kept {{ index: {index}, edit: {edit:?}, keep: {keep:?} }}")
            }
            StateBytes::Null(n) => write!(f, "Null({n})"),
        }
    }
}

#[derive(Debug, Clone, Copy)]
enum BufferSize {
    Exact,
    Less(usize),
    More(usize),
    NullZero,
}

#[derive(Debug, Clone)]
enum Call {
    GetVersion,
    GetTypesPlatform,
    Instantiate {
        slot: usize,
        name: Text,
        fmu_type: i32,
        guid: Guid,
        resources: Resources,
        callbacks: Callbacks,
        visible: i32,
        logging_on: i32,
    },
    FreeInstance {
        slot: usize,
    },
    SetDebugLogging {
        slot: usize,
        on: i32,
        categories: Option<Vec<Text>>,
        n: usize,
    },
    SetupExperiment {
        slot: usize,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInitializationMode {
        slot: usize,
    },
    ExitInitializationMode {
        slot: usize,
    },
    Terminate {
        slot: usize,
    },
    Reset {
        slot: usize,
    },
    CancelStep {
        slot: usize,
    },
    SetReal {
        slot: usize,
        refs: Refs,
        values: Option<Vec<f64>>,
    },
    SetInteger {
        slot: usize,
        refs: Refs,
        values: Option<Vec<i32>>,
    },
    SetBoolean {
        slot: usize,
        refs: Refs,
        values: Option<Vec<i32>>,
    },
    SetString {
        slot: usize,
        refs: Refs,
        values: Option<Vec<Text>>,
    },
    GetReal {
        slot: usize,
        refs: Refs,
        null_values: bool,
    },
    GetInteger {
        slot: usize,
        refs: Refs,
        null_values: bool,
    },
    GetBoolean {
        slot: usize,
        refs: Refs,
        null_values: bool,
    },
    GetString {
        slot: usize,
        refs: Refs,
        null_values: bool,
    },
    GetFMUstate {
        slot: usize,
        state: usize,
        null_pointer: bool,
    },
    SetFMUstate {
        slot: usize,
        state: usize,
    },
    FreeFMUstate {
        slot: usize,
        state: usize,
        null_pointer: bool,
    },
    SerializedFMUstateSize {
        slot: usize,
        state: usize,
        null_size: bool,
    },
    SerializeFMUstate {
        slot: usize,
        state: usize,
        size: BufferSize,
    },
    DeSerializeFMUstate {
        slot: usize,
        state: usize,
        bytes: StateBytes,
        null_pointer: bool,
    },
    GetDirectionalDerivative {
        slot: usize,
        unknowns: Refs,
        knowns: Refs,
        seed: Vec<f64>,
    },
    SetRealInputDerivatives {
        slot: usize,
        refs: Refs,
        orders: Vec<i32>,
        values: Vec<f64>,
    },
    GetRealOutputDerivatives {
        slot: usize,
        refs: Refs,
        orders: Vec<i32>,
    },
    DoStep {
        slot: usize,
        current: Current,
        h: f64,
        no_set_prior: i32,
    },
    GetStatus {
        slot: usize,
        function: usize,
        kind: i32,
        null_value: bool,
    },
}

const EXTREME_REALS: &[f64] = &[
    1e308,
    -1e308,
    f64::MAX,
    f64::MIN,
    5e-324,
    -5e-324,
    2.2250738585072014e-308,
    1e-300,
    f64::NAN,
    -f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    -1.0,
    -1e9,
    1e15,
    1e-15,
];

const EXTREME_INTEGERS: &[i32] = &[i32::MIN, i32::MAX, -1, 0, 1, 2, 3, 4, 5, 7, 12, 100, -100];

fn odd_text(rng: &mut Rng) -> Text {
    let long = || vec![b'a'; 100_000];
    match rng.below(10) {
        0 => Text::Null,
        1 => Text::Bytes(vec![]),
        2 => Text::Bytes(vec![0xff, 0xfe, 0x80, b'x', 0xc3]),
        3 => Text::Bytes(long()),
        4 => Text::Bytes(b"%s%n%d%%#%#x##".to_vec()),
        5 => Text::Bytes(b"#".to_vec()),
        6 => Text::Bytes(b"/".to_vec()),
        7 => Text::Bytes(b"/nonexistent/table.csv".to_vec()),
        8 => Text::Bytes(b"../../../etc/hostname".to_vec()),
        _ => Text::Bytes(b"logAll".to_vec()),
    }
}

/// Calls in a pattern that usually gets somewhere (instantiate, set up, initialize, step) mixed
/// with calls of any function with any argument; the generator tracks what it believes each slot
/// is doing, never what the FMU answered, so the sequence depends on the seed alone.
struct Generator<'a> {
    catalog: &'a Catalog,
    rng: Rng,
    /// 0 empty, 1 instantiated, 2 set up, 3 initialization mode, 4 stepping.
    stage: [u8; SLOTS],
}

impl<'a> Generator<'a> {
    fn new(catalog: &'a Catalog, seed: u64) -> Self {
        Generator { catalog, rng: Rng(seed), stage: [0; SLOTS] }
    }

    fn real_value(&mut self, var: Option<&Var>) -> f64 {
        let start = var.and_then(|v| v.start.as_ref()).and_then(|s| s.parse::<f64>().ok()).unwrap_or(0.0);
        if self.rng.chance(0.45) {
            return self.rng.pick(EXTREME_REALS);
        }
        let factor: f64 = self.rng.pick(&[0.5, 0.9, 0.99, 1.0, 1.01, 1.1, 2.0, 10.0, 0.1, -1.0, 1e-3, 1e3]);
        if start == 0.0 {
            self.rng.pick(&[0.0, 0.01, -0.01, 0.1, 1.0, -1.0, 10.0]) * factor.abs()
        } else {
            start * factor
        }
    }

    fn integer_value(&mut self, var: Option<&Var>) -> i32 {
        let start = var.and_then(|v| v.start.as_ref()).and_then(|s| s.parse::<i32>().ok()).unwrap_or(1);
        if self.rng.chance(0.5) {
            self.rng.pick(EXTREME_INTEGERS)
        } else {
            start + self.rng.pick(&[-1, 0, 1, 2])
        }
    }

    fn text_value(&mut self) -> Text {
        if !self.catalog.resources.is_empty() && self.rng.chance(0.5) {
            let source = self.rng.below(self.catalog.resources.len());
            Text::DamagedTable { source, seed: self.rng.next() }
        } else {
            odd_text(&mut self.rng)
        }
    }

    /// Value references of `type_name` variables (preferring `causality` if given), sometimes
    /// with an unknown or mistyped reference, sometimes a NULL array.
    fn refs(&mut self, type_name: &str, causality: &[&str]) -> (Refs, Vec<Option<Var>>) {
        if self.rng.chance(0.03) {
            let n = self.rng.below(3) + 1;
            return (Refs::Null(n), vec![None; n]);
        }
        let all = self.catalog.of_type(type_name);
        let preferred: Vec<&Var> =
            all.iter().copied().filter(|v| causality.contains(&v.causality.as_str())).collect();
        let pool = if preferred.is_empty() || self.rng.chance(0.15) { all } else { preferred };
        let n = if self.rng.chance(0.1) { 0 } else { 1 + self.rng.below(4) };
        let mut refs = Vec::new();
        let mut vars = Vec::new();
        for _ in 0..n {
            if pool.is_empty() || self.rng.chance(0.05) {
                let small = self.rng.below(400) as u32;
                let vr = self.rng.pick(&[self.catalog.max_vr() + 1, u32::MAX, small]);
                refs.push(vr);
                vars.push(self.catalog.variables.iter().find(|v| v.vr == vr).cloned());
            } else {
                let v = pool[self.rng.below(pool.len())];
                refs.push(v.vr);
                vars.push(Some(v.clone()));
            }
        }
        (Refs::Some(refs), vars)
    }

    fn step_size(&mut self) -> f64 {
        let h = self.catalog.step_size;
        match self.rng.below(20) {
            0 => self.rng.pick(EXTREME_REALS),
            1 => self.rng.pick(&[1e6, 1.7e308, 1e9, 3600.0]),
            2 => self.rng.pick(&[5e-324, 1e-300, 1e-15, 1e-12, 1e-9]),
            3 => -h,
            4 => self.rng.uniform(0.0, 0.5),
            5 => self.rng.pick(&[0.1, 0.25, 1.0]),
            _ => h * self.rng.pick(&[1.0, 1.0, 1.0, 0.5, 2.0, 10.0, 0.3]),
        }
    }

    fn slot(&mut self) -> usize {
        self.rng.below(SLOTS)
    }

    fn set_call(&mut self, slot: usize, causality: &[&str]) -> Call {
        let kind = self.rng.pick(&["Real", "Real", "Real", "Integer", "Boolean", "String"]);
        let (refs, vars) = self.refs(kind, causality);
        let null_values = self.rng.chance(0.03) && refs.len() > 0;
        match kind {
            "Real" => {
                let values: Vec<f64> = vars.iter().map(|v| self.real_value(v.as_ref())).collect();
                Call::SetReal { slot, refs, values: (!null_values).then_some(values) }
            }
            "Integer" => {
                let values: Vec<i32> = vars.iter().map(|v| self.integer_value(v.as_ref())).collect();
                Call::SetInteger { slot, refs, values: (!null_values).then_some(values) }
            }
            "Boolean" => {
                let values = vars.iter().map(|_| self.rng.pick(&[0, 1, 1, 0, 2, -1, i32::MAX])).collect();
                Call::SetBoolean { slot, refs, values: (!null_values).then_some(values) }
            }
            _ => {
                let values = vars.iter().map(|_| self.text_value()).collect();
                Call::SetString { slot, refs, values: (!null_values).then_some(values) }
            }
        }
    }

    fn get_call(&mut self, slot: usize) -> Call {
        let kind = self.rng.pick(&["Real", "Real", "Real", "Integer", "Boolean", "String"]);
        let (refs, _) = self.refs(kind, &["output", "calculatedParameter", "local"]);
        let null_values = self.rng.chance(0.03) && refs.len() > 0;
        match kind {
            "Real" => Call::GetReal { slot, refs, null_values },
            "Integer" => Call::GetInteger { slot, refs, null_values },
            "Boolean" => Call::GetBoolean { slot, refs, null_values },
            _ => Call::GetString { slot, refs, null_values },
        }
    }

    fn instantiate(&mut self, slot: usize, sane: bool) -> Call {
        let r = &mut self.rng;
        if sane {
            return Call::Instantiate {
                slot,
                name: Text::Bytes(b"fuzz".to_vec()),
                fmu_type: FMI2_CO_SIMULATION,
                guid: Guid::Correct,
                resources: Resources::Correct,
                callbacks: Callbacks::Valid,
                visible: 0,
                logging_on: r.below(2) as i32,
            };
        }
        Call::Instantiate {
            slot,
            name: if r.chance(0.5) { Text::Bytes(b"x".to_vec()) } else { odd_text(r) },
            fmu_type: r.pick(&[FMI2_CO_SIMULATION, FMI2_CO_SIMULATION, FMI2_MODEL_EXCHANGE, 7, -1]),
            guid: r.pick(&[Guid::Correct, Guid::Correct, Guid::Null, Guid::Wrong, Guid::CorrectWithSpace]),
            resources: if r.chance(0.5) { Resources::Correct } else { Resources::Other(odd_text(r)) },
            callbacks: r.pick(&[Callbacks::Valid, Callbacks::Valid, Callbacks::Null, Callbacks::NoLogger]),
            visible: r.pick(&[0, 1, 2]),
            logging_on: r.pick(&[0, 1, -1]),
        }
    }

    fn state_bytes(&mut self) -> StateBytes {
        let r = &mut self.rng;
        match r.below(4) {
            0 => {
                let n = r.pick(&[0usize, 1, 13, 64, 1000, 100_000]);
                StateBytes::Garbage((0..n).map(|_| r.next() as u8).collect())
            }
            1 => StateBytes::Null(r.below(100)),
            _ => StateBytes::Kept {
                index: r.below(8),
                edit: r.chance(0.6).then(|| (r.below(4096), (r.below(255) + 1) as u8)),
                keep: r.chance(0.3).then(|| r.below(4096)),
            },
        }
    }

    /// Any function with any arguments.
    fn chaos(&mut self) -> Call {
        let slot = self.slot();
        let r = &mut self.rng;
        match r.below(30) {
            0 => Call::GetVersion,
            1 => Call::GetTypesPlatform,
            2 => self.instantiate(slot, false),
            3 => {
                self.stage[slot] = 0;
                Call::FreeInstance { slot }
            }
            4 => {
                let n = r.below(4);
                let categories = (!r.chance(0.1)).then(|| {
                    (0..n)
                        .map(|_| {
                            let names: &[&[u8]] = &[
                                b"logAll",
                                b"logEvents",
                                b"logStatusError",
                                b"logStatusWarning",
                                b"logStatusFatal",
                            ];
                            if r.chance(0.6) {
                                Text::Bytes(r.pick(names).to_vec())
                            } else {
                                odd_text(r)
                            }
                        })
                        .collect()
                });
                Call::SetDebugLogging { slot, on: r.pick(&[0, 1, 5]), categories, n }
            }
            5 => Call::SetupExperiment {
                slot,
                tolerance: r.chance(0.5).then(|| r.pick(EXTREME_REALS)),
                start: r.pick(&[0.0, 0.0, -1.0, 1e15, 1e9, 5e-324, f64::NAN, f64::INFINITY, 1e308, -1e308]),
                stop: r.chance(0.5).then(|| r.pick(&[0.0, 1.0, 1e-9, 1e15, f64::NAN, -1.0, 1e308])),
            },
            6 => Call::EnterInitializationMode { slot },
            7 => Call::ExitInitializationMode { slot },
            8 => Call::Terminate { slot },
            9 => Call::Reset { slot },
            10 => Call::CancelStep { slot },
            11 | 12 => self.set_call(slot, &["parameter", "input"]),
            13 | 14 => self.get_call(slot),
            15 => Call::GetFMUstate { slot, state: r.below(STATE_SLOTS), null_pointer: r.chance(0.1) },
            16 => Call::SetFMUstate { slot, state: r.below(STATE_SLOTS) },
            17 => Call::FreeFMUstate { slot, state: r.below(STATE_SLOTS), null_pointer: r.chance(0.1) },
            18 => {
                Call::SerializedFMUstateSize { slot, state: r.below(STATE_SLOTS), null_size: r.chance(0.1) }
            }
            19 => Call::SerializeFMUstate {
                slot,
                state: r.below(STATE_SLOTS),
                size: r.pick(&[
                    BufferSize::Exact,
                    BufferSize::Exact,
                    BufferSize::Less(1),
                    BufferSize::More(64),
                    BufferSize::NullZero,
                ]),
            },
            20 | 21 => Call::DeSerializeFMUstate {
                slot,
                state: self.rng.below(STATE_SLOTS),
                bytes: self.state_bytes(),
                null_pointer: self.rng.chance(0.05),
            },
            22 => {
                let (unknowns, _) = self.refs("Real", &["output"]);
                let (knowns, _) = self.refs("Real", &["input"]);
                let seed = (0..knowns.len()).map(|_| self.real_value(None)).collect();
                Call::GetDirectionalDerivative { slot, unknowns, knowns, seed }
            }
            23 => {
                let (refs, _) = self.refs("Real", &["input"]);
                let orders = (0..refs.len()).map(|_| self.rng.pick(&[1, 0, 2, -1])).collect();
                let values = (0..refs.len()).map(|_| self.real_value(None)).collect();
                Call::SetRealInputDerivatives { slot, refs, orders, values }
            }
            24 => {
                let (refs, _) = self.refs("Real", &["output"]);
                let orders = (0..refs.len()).map(|_| self.rng.pick(&[1, 0, 2, -1])).collect();
                Call::GetRealOutputDerivatives { slot, refs, orders }
            }
            25 | 26 => {
                let current = match self.rng.below(6) {
                    0 => Current::Ulps(self.rng.pick(&[-2, -1, 1, 2, 1000])),
                    1 => Current::Offset(self.rng.pick(&[1e-12, -1e-12, 1e-3, -1e-3, 1.0])),
                    2 => Current::Absolute(self.rng.pick(EXTREME_REALS)),
                    _ => Current::Exact,
                };
                let h = self.step_size();
                Call::DoStep { slot, current, h, no_set_prior: self.rng.pick(&[0, 1, 2]) }
            }
            _ => Call::GetStatus {
                slot,
                function: r.below(5),
                kind: r.pick(&[0, 1, 2, 3, -1, 99]),
                null_value: r.chance(0.1),
            },
        }
    }

    /// The next call that moves a slot along instantiate → set up → initialize → step.
    fn sane(&mut self) -> Call {
        let slot = self.slot();
        let stage = self.stage[slot];
        let roll = self.rng.below(100);
        match stage {
            0 => {
                self.stage[slot] = 1;
                self.instantiate(slot, true)
            }
            1 if roll < 60 => self.set_call(slot, &["parameter", "input"]),
            1 => {
                self.stage[slot] = 2;
                let start = if self.rng.chance(0.9) { 0.0 } else { self.rng.pick(&[1e15, -1.0, 1e9]) };
                let stop = self.rng.chance(0.3).then(|| start + self.rng.pick(&[0.05, 1.0, 10.0]));
                Call::SetupExperiment { slot, tolerance: self.rng.chance(0.2).then_some(1e-6), start, stop }
            }
            2 if roll < 40 => self.set_call(slot, &["parameter", "input"]),
            2 => {
                self.stage[slot] = 3;
                Call::EnterInitializationMode { slot }
            }
            3 if roll < 30 => self.set_call(slot, &["input", "parameter"]),
            3 if roll < 50 => self.get_call(slot),
            3 => {
                self.stage[slot] = 4;
                Call::ExitInitializationMode { slot }
            }
            _ if roll < 45 => {
                let h = if self.rng.chance(0.8) { self.catalog.step_size } else { self.step_size() };
                Call::DoStep { slot, current: Current::Exact, h, no_set_prior: 1 }
            }
            _ if roll < 70 => self.get_call(slot),
            _ if roll < 80 => self.set_call(slot, &["input", "parameter"]),
            _ if roll < 84 => {
                Call::GetFMUstate { slot, state: self.rng.below(STATE_SLOTS), null_pointer: false }
            }
            _ if roll < 87 => Call::SetFMUstate { slot, state: self.rng.below(STATE_SLOTS) },
            _ if roll < 90 => {
                Call::SerializeFMUstate { slot, state: self.rng.below(STATE_SLOTS), size: BufferSize::Exact }
            }
            _ if roll < 92 => {
                Call::GetStatus { slot, function: 2, kind: FMI2_LAST_SUCCESSFUL_TIME, null_value: false }
            }
            _ if roll < 96 => {
                self.stage[slot] = 1;
                Call::Reset { slot }
            }
            _ => {
                self.stage[slot] = 0;
                Call::FreeInstance { slot }
            }
        }
    }

    fn next_call(&mut self) -> Call {
        if self.rng.chance(0.75) {
            self.sane()
        } else {
            self.chaos()
        }
    }
}

// ------------------------------------------------------------------------------------------------
// Execution: one call against the loaded library, with the checks.

struct Instance {
    c: fmi2Component,
    sink: Box<LogSink>,
    _functions: Box<fmi2CallbackFunctions>,
    states: [fmi2FMUstate; STATE_SLOTS],
    /// The instance time as a master tracks it.
    time: f64,
}

struct Executor<'a> {
    fmu: &'a Fmu,
    catalog: &'a Catalog,
    slots: [Option<Instance>; SLOTS],
    kept: Vec<Vec<u8>>,
    scratch: PathBuf,
    /// A sink for instantiations that fail (the logger may still be called).
    orphan_sink: Box<LogSink>,
}

fn c_string(bytes: &[u8]) -> CString {
    CString::new(bytes.iter().copied().filter(|&b| b != 0).collect::<Vec<u8>>()).unwrap()
}

/// Holds the C strings of one call alive and hands out their pointers.
#[derive(Default)]
struct Strings(Vec<CString>);

impl Strings {
    fn ptr(&mut self, text: &Text, executor: &Executor) -> fmi2String {
        let bytes = match text {
            Text::Null => return std::ptr::null(),
            Text::Bytes(b) => b.clone(),
            Text::DamagedTable { source, seed } => executor.damaged_table(*source, *seed).into_bytes(),
        };
        self.0.push(c_string(&bytes));
        self.0.last().unwrap().as_ptr()
    }
}

type Failure = String;

impl<'a> Executor<'a> {
    fn damaged_table(&self, source: usize, seed: u64) -> String {
        let original = std::fs::read(&self.catalog.resources[source]).unwrap_or_default();
        let mut rng = Rng(seed);
        let text = String::from_utf8_lossy(&original).into_owned();
        let mut lines: Vec<String> = text.lines().map(String::from).collect();
        for _ in 0..1 + rng.below(3) {
            if lines.is_empty() {
                break;
            }
            let i = rng.below(lines.len());
            match rng.below(7) {
                0 => {
                    lines.remove(i);
                }
                1 => lines.truncate(i),
                2 => {
                    let copy = lines[i].clone();
                    lines.insert(i, copy);
                }
                3 => {
                    let mut cells: Vec<String> = lines[i].split(',').map(String::from).collect();
                    let j = rng.below(cells.len());
                    cells[j] =
                        rng.pick(&["nan", "inf", "-inf", "1e308", "-1", "0", "", "x", "5e-324"]).to_string();
                    lines[i] = cells.join(",");
                }
                4 => {
                    let mut cells: Vec<String> = lines[i].split(',').map(String::from).collect();
                    if cells.len() > 1 {
                        cells.pop();
                    } else {
                        cells.push("1".into());
                    }
                    lines[i] = cells.join(",");
                }
                5 => {
                    let j = rng.below(lines.len());
                    lines.swap(i, j);
                }
                _ => lines[i] = lines[i].replace(',', ";"),
            }
        }
        let path = self.scratch.join(format!("table-{source}.csv"));
        std::fs::write(&path, lines.join("\n")).unwrap();
        path.to_string_lossy().into_owned()
    }

    fn c(&self, slot: usize) -> fmi2Component {
        self.slots[slot].as_ref().map_or(std::ptr::null_mut(), |i| i.c)
    }

    fn free_slot(&mut self, slot: usize) -> Vec<fmi2Status> {
        let mut statuses = Vec::new();
        if let Some(mut instance) = self.slots[slot].take() {
            let api = &self.fmu.api;
            for state in instance.states.iter_mut() {
                if !state.is_null() {
                    // SAFETY: live instance; the state came from it.
                    statuses.push(unsafe { (api.fmi2FreeFMUstate)(instance.c, state) });
                }
            }
            // SAFETY: live instance, freed once.
            unsafe { (api.fmi2FreeInstance)(instance.c) };
            let _ = instance.sink.take();
        }
        statuses
    }

    /// Reads the instance time after a call that may have moved it.
    fn track_time(&mut self, slot: usize) {
        if let Some(instance) = self.slots[slot].as_mut() {
            let mut t = f64::NAN;
            // SAFETY: live instance, valid out pointer.
            let status =
                unsafe { (self.fmu.api.fmi2GetRealStatus)(instance.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) };
            if status == FMI2_OK && t.is_finite() {
                instance.time = t;
            }
            let _ = instance.sink.take();
        }
    }

    fn refs_ptr(refs: &Refs) -> (*const u32, usize) {
        match refs {
            Refs::Some(v) => (if v.is_empty() { std::ptr::null() } else { v.as_ptr() }, v.len()),
            Refs::Null(n) => (std::ptr::null(), *n),
        }
    }

    /// Runs the call; returns a description of what it was actually called with, the statuses and
    /// any violation found.
    fn run(&mut self, call: &Call) -> Result<(String, bool), Failure> {
        let fmu: &'a Fmu = self.fmu;
        let api = &fmu.api;
        let mut strings = Strings::default();
        let mut detail = String::new();
        let mut statuses: Vec<fmi2Status> = Vec::new();
        let mut violation: Option<String> = None;
        let mut flag = |problem: String| {
            violation.get_or_insert(problem);
        };
        // SAFETY for every block below: pointers are NULL or valid for the announced lengths, a
        // component is NULL or a live instance of this library, a state is NULL or came from it.
        match call {
            Call::GetVersion => unsafe {
                let v = CStr::from_ptr((api.fmi2GetVersion)()).to_string_lossy().into_owned();
                if v != "2.0" {
                    flag(format!("fmi2GetVersion returned {v:?}"));
                }
            },
            Call::GetTypesPlatform => unsafe {
                let v = CStr::from_ptr((api.fmi2GetTypesPlatform)()).to_string_lossy().into_owned();
                if v != "default" {
                    flag(format!("fmi2GetTypesPlatform returned {v:?}"));
                }
            },
            Call::Instantiate {
                slot,
                name,
                fmu_type,
                guid,
                resources,
                callbacks: kind,
                visible,
                logging_on,
            } => {
                statuses.extend(self.free_slot(*slot));
                let sink = Box::new(LogSink::default());
                let functions = Box::new(match kind {
                    Callbacks::NoLogger => fmi2CallbackFunctions { logger: None, ..callbacks(&sink) },
                    _ => callbacks(&sink),
                });
                let functions_ptr: *const fmi2CallbackFunctions =
                    if let Callbacks::Null = kind { std::ptr::null() } else { &*functions };
                let name_ptr = strings.ptr(name, self);
                let guid_text = match guid {
                    Guid::Correct => Text::Bytes(self.fmu.guid.as_bytes().to_vec()),
                    Guid::Null => Text::Null,
                    Guid::Wrong => Text::Bytes(b"{00000000-0000-0000-0000-000000000000}".to_vec()),
                    Guid::CorrectWithSpace => Text::Bytes(format!("{} ", self.fmu.guid).into_bytes()),
                };
                let guid_ptr = strings.ptr(&guid_text, self);
                let resource_ptr = match resources {
                    Resources::Correct => self.fmu.resource_uri.as_ptr(),
                    Resources::Other(t) => strings.ptr(t, self),
                };
                let c = unsafe {
                    (api.fmi2Instantiate)(
                        name_ptr,
                        *fmu_type,
                        guid_ptr,
                        resource_ptr,
                        functions_ptr,
                        *visible,
                        *logging_on,
                    )
                };
                let must_refuse = !matches!(guid, Guid::Correct)
                    || !matches!(kind, Callbacks::Valid)
                    || ![FMI2_CO_SIMULATION, FMI2_MODEL_EXCHANGE].contains(fmu_type)
                    || matches!(name, Text::Null)
                    || matches!(name, Text::Bytes(b) if b.is_empty());
                detail = format!("-> {}", if c.is_null() { "NULL" } else { "instance" });
                if !c.is_null() {
                    if must_refuse {
                        flag("fmi2Instantiate accepted arguments it must refuse".into());
                    }
                    let time = 0.0;
                    self.slots[*slot] = Some(Instance {
                        c,
                        sink,
                        _functions: functions,
                        states: [std::ptr::null_mut(); STATE_SLOTS],
                        time,
                    });
                } else {
                    let records = sink.take();
                    self.orphan_sink.records.lock().unwrap().extend(records);
                }
            }
            Call::FreeInstance { slot } => statuses.extend(self.free_slot(*slot)),
            Call::SetDebugLogging { slot, on, categories, n } => {
                let pointers: Option<Vec<fmi2String>> =
                    categories.as_ref().map(|list| list.iter().map(|t| strings.ptr(t, self)).collect());
                let (ptr, count) = match &pointers {
                    Some(p) => (if p.is_empty() { std::ptr::null() } else { p.as_ptr() }, p.len()),
                    None => (std::ptr::null(), *n),
                };
                statuses.push(unsafe { (api.fmi2SetDebugLogging)(self.c(*slot), *on, count, ptr) });
            }
            Call::SetupExperiment { slot, tolerance, start, stop } => {
                statuses.push(unsafe {
                    (api.fmi2SetupExperiment)(
                        self.c(*slot),
                        fmi2Boolean::from(tolerance.is_some()),
                        tolerance.unwrap_or(0.0),
                        *start,
                        fmi2Boolean::from(stop.is_some()),
                        stop.unwrap_or(0.0),
                    )
                });
                if statuses[0] == FMI2_OK {
                    if !start.is_finite() {
                        flag(format!("fmi2SetupExperiment accepted startTime {start}"));
                    }
                    if let Some(i) = self.slots[*slot].as_mut() {
                        i.time = *start;
                    }
                }
            }
            Call::EnterInitializationMode { slot } => {
                statuses.push(unsafe { (api.fmi2EnterInitializationMode)(self.c(*slot)) })
            }
            Call::ExitInitializationMode { slot } => {
                statuses.push(unsafe { (api.fmi2ExitInitializationMode)(self.c(*slot)) });
                self.track_time(*slot);
            }
            Call::Terminate { slot } => statuses.push(unsafe { (api.fmi2Terminate)(self.c(*slot)) }),
            Call::Reset { slot } => {
                statuses.push(unsafe { (api.fmi2Reset)(self.c(*slot)) });
                if let Some(i) = self.slots[*slot].as_mut() {
                    i.time = 0.0;
                }
            }
            Call::CancelStep { slot } => statuses.push(unsafe { (api.fmi2CancelStep)(self.c(*slot)) }),
            Call::SetReal { slot, refs, values } => {
                let (vr, n) = Self::refs_ptr(refs);
                let v = values.as_ref().map_or(std::ptr::null(), |v| v.as_ptr());
                statuses.push(unsafe { (api.fmi2SetReal)(self.c(*slot), vr, n, v) });
                if statuses[0] == FMI2_OK && values.iter().flatten().any(|x| !x.is_finite()) {
                    flag("fmi2SetReal accepted a NaN or infinite value".into());
                }
            }
            Call::SetInteger { slot, refs, values } => {
                let (vr, n) = Self::refs_ptr(refs);
                let v = values.as_ref().map_or(std::ptr::null(), |v| v.as_ptr());
                statuses.push(unsafe { (api.fmi2SetInteger)(self.c(*slot), vr, n, v) });
            }
            Call::SetBoolean { slot, refs, values } => {
                let (vr, n) = Self::refs_ptr(refs);
                let v = values.as_ref().map_or(std::ptr::null(), |v| v.as_ptr());
                statuses.push(unsafe { (api.fmi2SetBoolean)(self.c(*slot), vr, n, v) });
            }
            Call::SetString { slot, refs, values } => {
                let (vr, n) = Self::refs_ptr(refs);
                let pointers: Option<Vec<fmi2String>> =
                    values.as_ref().map(|list| list.iter().map(|t| strings.ptr(t, self)).collect());
                let v = pointers.as_ref().map_or(std::ptr::null(), |p| p.as_ptr());
                statuses.push(unsafe { (api.fmi2SetString)(self.c(*slot), vr, n, v) });
            }
            Call::GetReal { slot, refs, null_values } => {
                let (vr, n) = Self::refs_ptr(refs);
                let mut out = vec![0.0f64; n];
                let ptr = if *null_values { std::ptr::null_mut() } else { out.as_mut_ptr() };
                statuses.push(unsafe { (api.fmi2GetReal)(self.c(*slot), vr, n, ptr) });
                detail = format!("-> {out:?}");
                if matches!(statuses[0], FMI2_OK | FMI2_WARNING) && !null_values {
                    if let Some(i) = out.iter().position(|x| !x.is_finite()) {
                        let name = self.name_of(refs, i);
                        flag(format!(
                            "fmi2GetReal returned {} for {name} with status {}",
                            out[i], statuses[0]
                        ));
                    }
                }
            }
            Call::GetInteger { slot, refs, null_values } => {
                let (vr, n) = Self::refs_ptr(refs);
                let mut out = vec![0i32; n];
                let ptr = if *null_values { std::ptr::null_mut() } else { out.as_mut_ptr() };
                statuses.push(unsafe { (api.fmi2GetInteger)(self.c(*slot), vr, n, ptr) });
                detail = format!("-> {out:?}");
            }
            Call::GetBoolean { slot, refs, null_values } => {
                let (vr, n) = Self::refs_ptr(refs);
                let mut out = vec![7i32; n];
                let ptr = if *null_values { std::ptr::null_mut() } else { out.as_mut_ptr() };
                statuses.push(unsafe { (api.fmi2GetBoolean)(self.c(*slot), vr, n, ptr) });
                detail = format!("-> {out:?}");
                if statuses[0] == FMI2_OK && !null_values && out.iter().any(|&b| b != 0 && b != 1) {
                    flag(format!("fmi2GetBoolean returned {out:?} (not fmi2True/fmi2False)"));
                }
            }
            Call::GetString { slot, refs, null_values } => {
                let (vr, n) = Self::refs_ptr(refs);
                let mut out: Vec<fmi2String> = vec![std::ptr::null(); n];
                let ptr = if *null_values { std::ptr::null_mut() } else { out.as_mut_ptr() };
                statuses.push(unsafe { (api.fmi2GetString)(self.c(*slot), vr, n, ptr) });
                if statuses[0] == FMI2_OK && !null_values {
                    if out.iter().any(|p| p.is_null()) {
                        flag("fmi2GetString answered OK with a NULL string".into());
                    } else {
                        let texts: Vec<String> = out
                            .iter()
                            .map(|&p| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
                            .collect();
                        detail = format!(
                            "-> {:?}",
                            texts.iter().map(|t| t.chars().take(40).collect::<String>()).collect::<Vec<_>>()
                        );
                    }
                }
            }
            Call::GetFMUstate { slot, state, null_pointer } => {
                let c = self.c(*slot);
                if let Some(i) = self.slots[*slot].as_mut() {
                    let ptr: *mut fmi2FMUstate =
                        if *null_pointer { std::ptr::null_mut() } else { &mut i.states[*state] };
                    statuses.push(unsafe { (api.fmi2GetFMUstate)(c, ptr) });
                } else {
                    let mut dummy: fmi2FMUstate = std::ptr::null_mut();
                    statuses.push(unsafe { (api.fmi2GetFMUstate)(c, &mut dummy) });
                    if !dummy.is_null() {
                        flag("fmi2GetFMUstate on a NULL instance returned a state".into());
                    }
                }
            }
            Call::SetFMUstate { slot, state } => {
                let s = self.slots[*slot].as_ref().map_or(std::ptr::null_mut(), |i| i.states[*state]);
                statuses.push(unsafe { (api.fmi2SetFMUstate)(self.c(*slot), s) });
                self.track_time(*slot);
            }
            Call::FreeFMUstate { slot, state, null_pointer } => {
                let c = self.c(*slot);
                let ptr: *mut fmi2FMUstate = match self.slots[*slot].as_mut() {
                    Some(i) if !null_pointer => &mut i.states[*state],
                    _ => std::ptr::null_mut(),
                };
                statuses.push(unsafe { (api.fmi2FreeFMUstate)(c, ptr) });
                if let (Some(i), FMI2_OK, false) = (self.slots[*slot].as_ref(), statuses[0], *null_pointer) {
                    if !i.states[*state].is_null() {
                        flag("fmi2FreeFMUstate answered OK but left the state pointer set".into());
                    }
                }
            }
            Call::SerializedFMUstateSize { slot, state, null_size } => {
                let s = self.slots[*slot].as_ref().map_or(std::ptr::null_mut(), |i| i.states[*state]);
                let mut size: usize = 0;
                let ptr: *mut usize = if *null_size { std::ptr::null_mut() } else { &mut size };
                statuses.push(unsafe { (api.fmi2SerializedFMUstateSize)(self.c(*slot), s, ptr) });
                detail = format!("-> {size}");
                if statuses[0] == FMI2_OK && size > 64 << 20 {
                    flag(format!("fmi2SerializedFMUstateSize answered {size} bytes"));
                }
            }
            Call::SerializeFMUstate { slot, state, size } => {
                let c = self.c(*slot);
                let s = self.slots[*slot].as_ref().map_or(std::ptr::null_mut(), |i| i.states[*state]);
                let mut exact: usize = 0;
                statuses.push(unsafe { (api.fmi2SerializedFMUstateSize)(c, s, &mut exact) });
                let exact = exact.min(64 << 20);
                let length = match size {
                    BufferSize::Exact => exact,
                    BufferSize::Less(k) => exact.saturating_sub(*k),
                    BufferSize::More(k) => exact + k,
                    BufferSize::NullZero => 0,
                };
                let mut buffer = vec![0 as fmi2Byte; length];
                let ptr =
                    if let BufferSize::NullZero = size { std::ptr::null_mut() } else { buffer.as_mut_ptr() };
                statuses.push(unsafe { (api.fmi2SerializeFMUstate)(c, s, ptr, length) });
                detail = format!("(buffer {length} bytes)");
                if statuses[1] == FMI2_OK && length > 0 {
                    let bytes: Vec<u8> = buffer.iter().map(|&b| b as u8).take(exact).collect();
                    if self.kept.len() >= 8 {
                        self.kept.remove(0);
                    }
                    self.kept.push(bytes);
                }
            }
            Call::DeSerializeFMUstate { slot, state, bytes, null_pointer } => {
                let owned: Vec<u8>;
                let (ptr, size): (*const fmi2Byte, usize) = match bytes {
                    StateBytes::Garbage(g) => (g.as_ptr() as *const fmi2Byte, g.len()),
                    StateBytes::Null(n) => (std::ptr::null(), *n),
                    StateBytes::Kept { index, edit, keep } => {
                        let mut b =
                            self.kept.get(index % self.kept.len().max(1)).cloned().unwrap_or_default();
                        if let Some((at, xor)) = edit {
                            if !b.is_empty() {
                                let at = at % b.len();
                                b[at] ^= xor;
                            }
                        }
                        if let Some(k) = keep {
                            b.truncate(*k);
                        }
                        owned = b;
                        (owned.as_ptr() as *const fmi2Byte, owned.len())
                    }
                };
                let c = self.c(*slot);
                let mut scratch: fmi2FMUstate = std::ptr::null_mut();
                let target: *mut fmi2FMUstate = match self.slots[*slot].as_mut() {
                    _ if *null_pointer => std::ptr::null_mut(),
                    Some(i) => &mut i.states[*state],
                    None => &mut scratch,
                };
                statuses.push(unsafe { (api.fmi2DeSerializeFMUstate)(c, ptr, size, target) });
                detail = format!("({size} bytes)");
            }
            Call::GetDirectionalDerivative { slot, unknowns, knowns, seed } => {
                let (u, nu) = Self::refs_ptr(unknowns);
                let (k, nk) = Self::refs_ptr(knowns);
                let mut out = vec![0.0; nu];
                let seed_ptr = if seed.is_empty() { std::ptr::null() } else { seed.as_ptr() };
                let seed_ptr = if seed.len() < nk { std::ptr::null() } else { seed_ptr };
                statuses.push(unsafe {
                    (api.fmi2GetDirectionalDerivative)(
                        self.c(*slot),
                        u,
                        nu,
                        k,
                        nk,
                        seed_ptr,
                        out.as_mut_ptr(),
                    )
                });
                if statuses[0] == FMI2_OK && out.iter().any(|x| !x.is_finite()) {
                    flag(format!("fmi2GetDirectionalDerivative returned {out:?} with OK"));
                }
            }
            Call::SetRealInputDerivatives { slot, refs, orders, values } => {
                let (vr, n) = Self::refs_ptr(refs);
                let (o, v) = if orders.len() < n {
                    (std::ptr::null(), std::ptr::null())
                } else {
                    (orders.as_ptr(), values.as_ptr())
                };
                statuses.push(unsafe { (api.fmi2SetRealInputDerivatives)(self.c(*slot), vr, n, o, v) });
            }
            Call::GetRealOutputDerivatives { slot, refs, orders } => {
                let (vr, n) = Self::refs_ptr(refs);
                let mut out = vec![0.0; n];
                let o = if orders.len() < n { std::ptr::null() } else { orders.as_ptr() };
                statuses.push(unsafe {
                    (api.fmi2GetRealOutputDerivatives)(self.c(*slot), vr, n, o, out.as_mut_ptr())
                });
                if statuses[0] == FMI2_OK && out.iter().any(|x| !x.is_finite()) {
                    flag(format!("fmi2GetRealOutputDerivatives returned {out:?} with OK"));
                }
            }
            Call::DoStep { slot, current, h, no_set_prior } => {
                let time = self.slots[*slot].as_ref().map_or(0.0, |i| i.time);
                let t = match current {
                    Current::Exact => time,
                    Current::Ulps(k) => f64::from_bits((time.to_bits() as i64).wrapping_add(*k) as u64),
                    Current::Offset(d) => time + d,
                    Current::Absolute(x) => *x,
                };
                detail = format!("(currentCommunicationPoint {t:e}, h {h:e})");
                statuses.push(unsafe { (api.fmi2DoStep)(self.c(*slot), t, *h, *no_set_prior) });
                if matches!(statuses[0], FMI2_OK | FMI2_DISCARD)
                    && !(h.is_finite() && *h > 0.0 && t.is_finite())
                {
                    flag(format!("fmi2DoStep accepted currentCommunicationPoint {t} with step {h}"));
                }
                self.track_time(*slot);
            }
            Call::GetStatus { slot, function, kind, null_value } => {
                let c = self.c(*slot);
                unsafe {
                    match function {
                        0 => {
                            let mut v: fmi2Status = 0;
                            let p = if *null_value { std::ptr::null_mut() } else { &mut v };
                            statuses.push((api.fmi2GetStatus)(c, *kind, p));
                        }
                        1 => {
                            let mut v = f64::NAN;
                            let p = if *null_value { std::ptr::null_mut() } else { &mut v };
                            statuses.push((api.fmi2GetRealStatus)(c, *kind, p));
                            detail = format!("-> {v}");
                            if statuses[0] == FMI2_OK && !null_value && !v.is_finite() {
                                flag(format!("fmi2GetRealStatus returned {v} with OK"));
                            }
                        }
                        2 => {
                            let mut v = 0;
                            let p = if *null_value { std::ptr::null_mut() } else { &mut v };
                            statuses.push((api.fmi2GetIntegerStatus)(c, *kind, p));
                        }
                        3 => {
                            let mut v = 7;
                            let p = if *null_value { std::ptr::null_mut() } else { &mut v };
                            statuses.push((api.fmi2GetBooleanStatus)(c, *kind, p));
                            if statuses[0] == FMI2_OK && !null_value && v != 0 && v != 1 {
                                flag(format!("fmi2GetBooleanStatus returned {v}"));
                            }
                        }
                        _ => {
                            let mut v: fmi2String = std::ptr::null();
                            let p = if *null_value { std::ptr::null_mut() } else { &mut v };
                            statuses.push((api.fmi2GetStringStatus)(c, *kind, p));
                            if statuses[0] == FMI2_OK && !null_value && v.is_null() {
                                flag("fmi2GetStringStatus answered OK with NULL".into());
                            }
                        }
                    }
                }
            }
        }
        drop(strings);
        if let Some(&s) = statuses.iter().find(|&&s| !(FMI2_OK..=FMI2_ERROR).contains(&s)) {
            flag(format!(
                "status {s} ({})",
                if s == FMI2_FATAL { "fmi2Fatal" } else { "not a legal answer" }
            ));
        }
        let mut fatal_logs = Vec::new();
        for instance in self.slots.iter().flatten() {
            fatal_logs.extend(instance.sink.take().into_iter().filter(|r| r.status == FMI2_FATAL));
        }
        fatal_logs.extend(self.orphan_sink.take().into_iter().filter(|r| r.status == FMI2_FATAL));
        if let Some(record) = fatal_logs.first() {
            flag(format!("logged with status fmi2Fatal: {:?}", record.message));
        }
        let summary = format!("statuses {statuses:?} {detail}");
        let accepted = statuses.iter().all(|&s| s <= FMI2_DISCARD) && !statuses.is_empty()
            || matches!(call, Call::Instantiate { .. }) && detail.ends_with("instance");
        match violation {
            Some(problem) => Err(format!("{problem}; {summary}")),
            None => Ok((summary, accepted)),
        }
    }

    fn name_of(&self, refs: &Refs, i: usize) -> String {
        match refs {
            Refs::Some(v) => self
                .catalog
                .variables
                .iter()
                .find(|x| x.vr == v[i])
                .map_or(format!("vr {}", v[i]), |x| x.name.clone()),
            Refs::Null(_) => "?".into(),
        }
    }
}

impl Drop for Executor<'_> {
    fn drop(&mut self) {
        for slot in 0..SLOTS {
            self.free_slot(slot);
        }
        let _ = std::fs::remove_dir_all(&self.scratch);
    }
}

/// Calls an instance accepted, each with how often it came in a row.
type ReplayLog = Vec<(String, usize)>;

/// The accepted calls of one instance, one a line, repeats counted.
fn replay_text(log: &[(String, usize)]) -> String {
    log.iter()
        .map(|(c, n)| format!("    {c}{}\n", if *n > 1 { format!(" ×{n}") } else { String::new() }))
        .collect()
}

/// The instance slot a call acts on.
fn slot_of(call: &Call) -> Option<usize> {
    let text = format!("{call:?}");
    let rest = text.split("slot: ").nth(1)?;
    rest.split(|c: char| !c.is_ascii_digit()).next()?.parse().ok()
}

/// Names of the variables a call refers to.
fn names(call: &Call, catalog: &Catalog) -> String {
    let refs: Vec<&Refs> = match call {
        Call::SetReal { refs, .. }
        | Call::SetInteger { refs, .. }
        | Call::SetBoolean { refs, .. }
        | Call::SetString { refs, .. }
        | Call::GetReal { refs, .. }
        | Call::GetInteger { refs, .. }
        | Call::GetBoolean { refs, .. }
        | Call::GetString { refs, .. }
        | Call::SetRealInputDerivatives { refs, .. }
        | Call::GetRealOutputDerivatives { refs, .. } => vec![refs],
        Call::GetDirectionalDerivative { unknowns, knowns, .. } => vec![unknowns, knowns],
        _ => vec![],
    };
    let names: Vec<String> = refs
        .iter()
        .flat_map(|r| match r {
            Refs::Some(v) => v.clone(),
            Refs::Null(_) => vec![],
        })
        .map(|vr| {
            catalog.variables.iter().find(|v| v.vr == vr).map_or(format!("<vr {vr}>"), |v| v.name.clone())
        })
        .collect();
    if names.is_empty() {
        String::new()
    } else {
        format!(" [{}]", names.join(", "))
    }
}

/// Shortens a call's debug text (long strings and byte arrays) for messages.
fn describe(call: &Call, catalog: &Catalog) -> String {
    let text = format!("{call:?}{}", names(call, catalog));
    if text.len() > 600 {
        format!("{}… ({} characters)", text.chars().take(600).collect::<String>(), text.len())
    } else {
        text
    }
}

// ------------------------------------------------------------------------------------------------
// The child process: fuzz one FMU.

/// Runs in a child process started by `random_calls_on_every_fmu` (a no-op otherwise).
#[test]
fn fuzz_child() {
    let Ok(path) = std::env::var("VDFMU_FUZZ_CHILD") else { return };
    let seed: u64 = std::env::var("VDFMU_FUZZ_CHILD_SEED").unwrap().parse().unwrap();
    let budget = Duration::from_secs_f64(env_f64("VDFMU_FUZZ_CHILD_BUDGET").unwrap());
    let max_calls: Option<u64> = std::env::var("VDFMU_FUZZ_CALLS").ok().and_then(|v| v.parse().ok());
    let journal =
        std::fs::OpenOptions::new().write(true).open(std::env::var("VDFMU_FUZZ_JOURNAL").unwrap()).unwrap();

    let dir = unpack(Path::new(&path)).unwrap();
    let catalog = Catalog::read(&dir);
    let fmu = Fmu::load(&dir).unwrap();
    let scratch = dir.join("fuzz-scratch");
    std::fs::create_dir_all(&scratch).unwrap();

    // Watchdog: (call index + 1, start in ms since `origin`) of the running call; 0 = none.
    let running = Arc::new((AtomicU64::new(0), AtomicU64::new(0)));
    let origin = Instant::now();
    let current_call = Arc::new(Mutex::new((String::new(), None::<usize>)));
    // Per slot: the calls its instance accepted since it was instantiated (a minimal reproducer:
    // replaying them alone leads to the failing call), repeated calls merged.
    let accepted: Arc<Mutex<Vec<ReplayLog>>> = Arc::new(Mutex::new(vec![Vec::new(); SLOTS]));
    {
        let (running, current_call, accepted) = (running.clone(), current_call.clone(), accepted.clone());
        let limit = call_limit();
        let identifier = catalog.identifier.clone();
        std::thread::spawn(move || loop {
            std::thread::sleep(Duration::from_millis(100));
            let index = running.0.load(Ordering::SeqCst);
            let started = Duration::from_millis(running.1.load(Ordering::SeqCst));
            if index > 0 && origin.elapsed().saturating_sub(started) > limit {
                let (call, slot) = current_call.lock().map(|c| c.clone()).unwrap_or_default();
                let log = accepted
                    .lock()
                    .map(|a| slot.map(|s| replay_text(&a[s])).unwrap_or_default())
                    .unwrap_or_default();
                eprintln!(
                    "\nHANG: {identifier} seed {seed} call {}: {call} did not return within {:?}\n  calls this instance accepted before (the reproducer):\n{log}",
                    index - 1,
                    limit
                );
                std::process::exit(3);
            }
        });
    }

    let mut generator = Generator::new(&catalog, seed);
    let mut executor = Executor {
        fmu: &fmu,
        catalog: &catalog,
        slots: Default::default(),
        kept: Vec::new(),
        scratch,
        orphan_sink: Box::new(LogSink::default()),
    };
    let mut history: Vec<String> = Vec::new();
    // Violations found, one report per kind (the message without its numbers).
    let (mut kinds, mut reports): (Vec<String>, Vec<String>) = (Vec::new(), Vec::new());
    let mut index: u64 = 0;
    let mut slowest = (Duration::ZERO, String::new());
    let start = Instant::now();
    loop {
        let done = match max_calls {
            Some(n) => index >= n,
            None => start.elapsed() >= budget,
        };
        if done {
            break;
        }
        let call = generator.next_call();
        journal.write_at(&index.to_le_bytes(), 0).unwrap();
        let text = describe(&call, &catalog);
        *current_call.lock().unwrap() = (text.clone(), slot_of(&call));
        running.1.store(origin.elapsed().as_millis() as u64, Ordering::SeqCst);
        running.0.store(index + 1, Ordering::SeqCst);
        let call_start = Instant::now();
        let outcome = executor.run(&call);
        let took = call_start.elapsed();
        running.0.store(0, Ordering::SeqCst);
        if took > slowest.0 {
            slowest = (took, format!("call {index}: {text}"));
        }
        match outcome {
            Ok((summary, ok)) => {
                if let Some(slot) = slot_of(&call) {
                    let mut all = accepted.lock().unwrap();
                    let log = &mut all[slot];
                    if matches!(call, Call::Instantiate { .. } | Call::FreeInstance { .. }) {
                        log.clear();
                    }
                    if ok {
                        match log.last_mut() {
                            Some((last, n)) if *last == text => *n += 1,
                            _ => log.push((text.clone(), 1)),
                        }
                    }
                }
                if history.len() >= 12 {
                    history.remove(0);
                }
                history.push(format!("  {index}: {text} {summary}"));
            }
            Err(problem) => {
                let kind: String =
                    problem.split(';').next().unwrap_or("").chars().filter(|c| !c.is_ascii_digit()).collect();
                let first_of_kind = !kinds.contains(&kind);
                kinds.push(kind);
                let on_instance =
                    slot_of(&call).map_or(String::new(), |slot| replay_text(&accepted.lock().unwrap()[slot]));
                let report = format!(
                    "\nFAILURE: {} seed {seed} call {index}: {problem}\n  call: {text}\n  calls this instance accepted before (the reproducer):\n{on_instance}  the 12 calls before, on any instance:\n{}\n  reproduce: VDFMU_FUZZ_SEED={} VDFMU_FUZZ_ONLY={} VDFMU_FUZZ_CALLS={} cargo test --release --test random_calls",
                    catalog.identifier,
                    history.join("\n"),
                    std::env::var("VDFMU_FUZZ_SEED_BASE").unwrap_or_default(),
                    catalog.identifier,
                    index + 1
                );
                if first_of_kind {
                    eprintln!("{report}");
                    reports.push(report);
                }
                if reports.len() >= MAX_REPORTS {
                    break;
                }
            }
        }
        index += 1;
    }
    drop(executor);
    println!("FUZZ-CALLS {index}");
    println!(
        "FUZZ-SLOWEST {:.3} s, {}",
        slowest.0.as_secs_f64(),
        slowest.1.chars().take(300).collect::<String>()
    );
    assert!(
        reports.is_empty(),
        "{} kinds of violation in {} ({} in all), reported above",
        reports.len(),
        catalog.identifier,
        kinds.len()
    );
}

// ------------------------------------------------------------------------------------------------
// The parent test: one child per FMU, two at a time.

fn base_seed() -> u64 {
    match std::env::var("VDFMU_FUZZ_SEED").ok().as_deref() {
        None | Some("") => DEFAULT_SEED,
        Some("random") => {
            let nanos =
                std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).unwrap().as_nanos();
            (nanos as u64) ^ (std::process::id() as u64) << 32
        }
        Some(text) => {
            text.parse().unwrap_or_else(|_| panic!("VDFMU_FUZZ_SEED={text} is not a number or 'random'"))
        }
    }
}

/// The call `index` of the sequence for `catalog` and `seed`, regenerated (for a crash, where the
/// child could not say it).
fn regenerate(catalog: &Catalog, seed: u64, index: u64) -> String {
    let mut generator = Generator::new(catalog, seed);
    let mut call = generator.next_call();
    for _ in 0..index {
        call = generator.next_call();
    }
    describe(&call, catalog)
}

fn fuzz_in_child(path: &Path, base: u64, budget: f64) -> Result<(u64, String), String> {
    let dir = unpack(path)?;
    let catalog = Catalog::read(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    let seed = base ^ fnv(&catalog.identifier);
    let scratch =
        std::env::temp_dir().join(format!("vdfmu-fuzz-{}-{}", std::process::id(), catalog.identifier));
    std::fs::create_dir_all(&scratch).unwrap();
    let journal = scratch.join("journal");
    std::fs::write(&journal, u64::MAX.to_le_bytes()).unwrap();
    let (stdout_path, stderr_path) = (scratch.join("stdout"), scratch.join("stderr"));
    let mut child = Command::new(std::env::current_exe().unwrap())
        .args(["fuzz_child", "--exact", "--nocapture", "--test-threads=1"])
        .env("VDFMU_FUZZ_CHILD", path)
        .env("VDFMU_FUZZ_CHILD_SEED", seed.to_string())
        .env("VDFMU_FUZZ_SEED_BASE", base.to_string())
        .env("VDFMU_FUZZ_CHILD_BUDGET", budget.to_string())
        .env("VDFMU_FUZZ_JOURNAL", &journal)
        .env("RUST_BACKTRACE", "0")
        .stdout(Stdio::from(std::fs::File::create(&stdout_path).unwrap()))
        .stderr(Stdio::from(std::fs::File::create(&stderr_path).unwrap()))
        .spawn()
        .map_err(|e| e.to_string())?;
    let deadline =
        Instant::now() + Duration::from_secs_f64(budget) + call_limit() * 2 + Duration::from_secs(30);
    let status = loop {
        if let Some(status) = child.try_wait().map_err(|e| e.to_string())? {
            break Some(status);
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let stdout = std::fs::read_to_string(&stdout_path).unwrap_or_default();
    let stderr = std::fs::read_to_string(&stderr_path).unwrap_or_default();
    let last = u64::from_le_bytes(std::fs::read(&journal).unwrap()[..8].try_into().unwrap());
    let _ = std::fs::remove_dir_all(&scratch);
    let calls = stdout.lines().find_map(|l| l.split("FUZZ-CALLS ").nth(1)).and_then(|n| n.parse().ok());
    let slowest = stdout.lines().find_map(|l| l.split("FUZZ-SLOWEST ").nth(1)).unwrap_or("").to_string();
    match (status, calls) {
        (Some(s), Some(n)) if s.success() => Ok((n, slowest)),
        _ => {
            let how = match status {
                None => "the child process did not finish and was killed".to_string(),
                Some(s) => format!("the child process ended with {s}"),
            };
            let call = if last == u64::MAX {
                "none".into()
            } else {
                format!("{last}: {}", regenerate(&catalog, seed, last))
            };
            let noise = ["running ", "test ", "failures:", "note:", "stack backtrace", "thread '", "   "];
            let found: Vec<&str> = stderr
                .lines()
                .skip_while(|l| !(l.starts_with("FAILURE:") || l.starts_with("HANG:")))
                .filter(|l| {
                    !l.trim().is_empty() && !noise.iter().any(|n| l.starts_with(n) && !l.starts_with("    "))
                })
                .take(250)
                .collect();
            let report = if found.is_empty() {
                stderr.lines().take(60).collect::<Vec<_>>().join("\n")
            } else {
                found.join("\n")
            };
            let violations_only = status.and_then(|s| s.code()) == Some(101);
            let last_call = if violations_only {
                String::new()
            } else {
                format!(
                    "; last call started {call}\n  reproduce: VDFMU_FUZZ_SEED={base} VDFMU_FUZZ_ONLY={} VDFMU_FUZZ_CALLS={} cargo test --release --test random_calls",
                    catalog.identifier,
                    last.wrapping_add(1)
                )
            };
            Err(format!("{}: {how}{last_call}\n{report}", catalog.identifier))
        }
    }
}

/// Every FMU in dist/ under seeded random calls, within a time budget.
#[test]
fn random_calls_on_every_fmu() {
    if std::env::var("VDFMU_FUZZ_CHILD").is_ok() {
        return;
    }
    let dist = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("dist");
    let only = std::env::var("VDFMU_FUZZ_ONLY").ok();
    let mut fmus: Vec<PathBuf> = std::fs::read_dir(&dist)
        .expect("dist/ exists (run scripts/build.sh)")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().and_then(|e| e.to_str()) == Some("fmu"))
        .filter(|p| only.as_deref().is_none_or(|o| p.file_stem().and_then(|s| s.to_str()) == Some(o)))
        .collect();
    fmus.sort();
    assert!(!fmus.is_empty(), "no FMU in {} matches", dist.display());
    let base = base_seed();
    let total = env_f64("VDFMU_FUZZ_BUDGET").unwrap_or(DEFAULT_BUDGET_S);
    let per_fmu = total * WORKERS.min(fmus.len()) as f64 / fmus.len() as f64;
    println!(
        "random calls: seed {base} (VDFMU_FUZZ_SEED=<n>|random), {per_fmu:.1} s per FMU over {} FMUs, call limit {:?}",
        fmus.len(),
        call_limit()
    );
    let next = AtomicUsize::new(0);
    let failures = Mutex::new(Vec::new());
    let total_calls = AtomicU64::new(0);
    std::thread::scope(|scope| {
        for _ in 0..WORKERS {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                let Some(path) = fmus.get(i) else { break };
                let name = path.file_stem().unwrap().to_string_lossy().into_owned();
                match fuzz_in_child(path, base, per_fmu) {
                    Ok((calls, slowest)) => {
                        println!("  {name}: {calls} calls, no violation; slowest {slowest}");
                        total_calls.fetch_add(calls, Ordering::SeqCst);
                    }
                    Err(message) => {
                        println!("  {name}: FAILED");
                        failures.lock().unwrap().push(message);
                    }
                }
            });
        }
    });
    let failures = failures.into_inner().unwrap();
    println!("random calls: {} calls without violation in the FMUs that passed", total_calls.into_inner());
    assert!(
        failures.is_empty(),
        "{} of {} FMUs failed under random calls (seed {base}):\n\n{}",
        failures.len(),
        fmus.len(),
        failures.join("\n\n")
    );
}
