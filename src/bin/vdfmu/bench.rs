//! `vdfmu bench`: ns per fmi2DoStep (h = 1 ms) of each FMU in dist/, loaded with this platform's
//! loader like any master would, with every Real output read after each step and without reading
//! outputs; the real-time factor; issue 12's target and whether it is met. With `--floor` (a C
//! FMU that does nothing) and `--peer` (a PythonFMU quarter car) it also prints each FMU's cost as
//! a multiple of the floor's and how much faster QuarterCar2Dof is than the peer, and checks that
//! the peer computes the same body acceleration. With `--instructions` it also counts, under
//! valgrind's callgrind, the instructions per step inside fmi2DoStep and fmi2GetReal: a figure that
//! other processes on the machine cannot disturb. With `--set-inputs` every Real input is set (to
//! the value it has after initialization) before each step, as a master coupling the FMU does: the
//! cost of a coupled step. Timings are printed, never asserted.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;
use vdfmu::host::Fmu;
use vdfmu::models::registry;

/// Communication step [s].
const H: f64 = 1e-3;
/// Wall time each FMU first runs unmeasured (caches, branch predictors, CPU clock).
const WARM_UP: Duration = Duration::from_millis(200);
/// Wall time one repetition should last; its number of steps comes from the warm-up's speed.
const REPETITION: Duration = Duration::from_millis(250);
/// Fewest steps in one repetition, however slow the FMU.
const MIN_STEPS: usize = 1_000;
/// Repetitions of each measurement; the best (least disturbed by other processes) is reported.
const REPEATS: usize = 5;

/// What issue 12 asks of one FMU, for fmi2DoStep with every Real output read at h = 1 ms.
#[derive(Clone, Copy)]
enum Target {
    /// At most this many ns per step.
    Nanoseconds(f64),
    /// At least this real-time factor.
    RealTime(f64),
}

impl Target {
    fn max_ns(self) -> f64 {
        match self {
            Target::Nanoseconds(ns) => ns,
            Target::RealTime(factor) => H * 1e9 / factor,
        }
    }

    fn text(self) -> String {
        match self {
            Target::Nanoseconds(ns) => format!("≤ {ns:.0} ns"),
            Target::RealTime(factor) => format!("≥ {}×", thousands(factor)),
        }
    }
}

/// The targets of issue 12 ("Speed: framework overhead at the C floor, ride models at 10,000× real
/// time, no model below 1,000×"), from its table; an FMU the table does not name gets the title's
/// "no model below 1,000×" ([`UNLISTED`]).
const TARGETS: &[(&str, Target)] = &[
    ("TireLinear", Target::Nanoseconds(40.0)),
    ("QuarterCar2Dof", Target::Nanoseconds(60.0)),
    ("FullCar7Dof", Target::Nanoseconds(100.0)),
    ("QuarterCar1Dof", Target::RealTime(10_000.0)),
    ("BouncePitch2Dof", Target::RealTime(10_000.0)),
    ("PitchPlane4Dof", Target::RealTime(10_000.0)),
    ("RollPlane4Dof", Target::RealTime(10_000.0)),
    ("RoadProfile", Target::RealTime(10_000.0)),
    ("Vehicle7Dof", Target::RealTime(1_000.0)),
    ("TireMagicFormula", Target::Nanoseconds(150.0)),
    ("KinematicBicycle", Target::RealTime(5_000.0)),
    ("Bicycle2Dof", Target::RealTime(5_000.0)),
    ("YawRoll3Dof", Target::RealTime(5_000.0)),
    ("Longitudinal2Dof", Target::RealTime(5_000.0)),
    ("Powertrain", Target::RealTime(5_000.0)),
    ("AccController", Target::RealTime(5_000.0)),
    ("AccVehicle", Target::RealTime(5_000.0)),
];
const UNLISTED: Target = Target::RealTime(1_000.0);
/// Issue 12: QuarterCar2Dof at least this many times faster than the PythonFMU peer.
const PEER_FACTOR: f64 = 200.0;
/// The FMU compared with the peer, and the output compared.
const PEER_OF: &str = "QuarterCar2Dof";
const PEER_CHECKED_OUTPUT: &str = "body_acceleration";
/// Steps of the peer check: the default experiment of QuarterCar2Dof, 3 s with the bump at 0.5-0.7 s.
const PEER_CHECK_STEPS: usize = 3_000;
/// Largest difference of the checked output [m/s2] at which the peer counts as the same computation
/// (same equations and substeps, evaluated in another language).
const PEER_TOLERANCE: f64 = 1e-9;

fn target(identifier: &str) -> Target {
    TARGETS.iter().find(|(name, _)| *name == identifier).map_or(UNLISTED, |(_, t)| *t)
}

/// `n` with a thin space between groups of three digits (10 000), as the issue writes them.
fn thousands(n: f64) -> String {
    let digits = format!("{:.0}", n);
    let mut grouped = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            grouped.push(' ');
        }
        grouped.push(c);
    }
    grouped
}

/// CPU time of this process, all threads [s]: unlike wall time it leaves out the time other
/// processes on a shared machine take. Wall time where the platform has no such clock.
fn cpu_seconds() -> f64 {
    #[cfg(unix)]
    {
        let mut now = libc::timespec { tv_sec: 0, tv_nsec: 0 };
        // SAFETY: `now` is a valid timespec to write to.
        unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut now) };
        now.tv_sec as f64 + now.tv_nsec as f64 * 1e-9
    }
    #[cfg(not(unix))]
    {
        static START: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
        START.get_or_init(std::time::Instant::now).elapsed().as_secs_f64()
    }
}

/// One FMU's best timings [ns per step].
struct Timing {
    with_outputs: f64,
    without_outputs: f64,
    /// Instructions per step inside fmi2DoStep and fmi2GetReal, outputs read (with `--instructions`).
    instructions: Option<f64>,
    /// Steps of one repetition.
    steps: usize,
    outputs: usize,
}

/// Steps of one timed run: 10 s from t = 0 on a fresh instance (set up untimed), so that every run
/// sees the default scenario (the bump, the manoeuvre) and no linear model left at rest for minutes
/// decays into subnormal numbers, which cost far more per operation than the normal ones.
const RUN_STEPS: usize = 10_000;

/// What a timed step does besides fmi2DoStep.
#[derive(Clone, Copy)]
struct Calls {
    /// fmi2GetReal of every Real output after the step.
    read: bool,
    /// fmi2SetReal of every Real input before the step (`--set-inputs`).
    set_inputs: bool,
}

/// `steps` steps in runs of at most [`RUN_STEPS`], with the `calls` around each; returns CPU ns per
/// step.
fn timed_steps(fmu: &Fmu, steps: usize, calls: Calls) -> Result<f64, String> {
    let outputs = fmu.outputs();
    let inputs = if calls.set_inputs { fmu.inputs() } else { Vec::new() };
    let (mut values, mut held) = (vec![0.0; outputs.len()], vec![0.0; inputs.len()]);
    let (mut left, mut seconds) = (steps, 0.0);
    while left > 0 {
        let n = left.min(RUN_STEPS);
        let mut slave = fmu.instantiate("bench", false)?;
        slave.initialize(0.0, None)?;
        slave.get_real(&inputs, &mut held)?;
        let start = cpu_seconds();
        match calls {
            Calls { read: true, set_inputs: true } => {
                for k in 0..n {
                    slave.set_real(&inputs, &held)?;
                    slave.do_step(k as f64 * H, H)?;
                    slave.get_real(&outputs, &mut values)?;
                }
            }
            Calls { read: true, set_inputs: false } => {
                for k in 0..n {
                    slave.do_step(k as f64 * H, H)?;
                    slave.get_real(&outputs, &mut values)?;
                }
            }
            Calls { read: false, set_inputs: true } => {
                for k in 0..n {
                    slave.set_real(&inputs, &held)?;
                    slave.do_step(k as f64 * H, H)?;
                }
            }
            Calls { read: false, set_inputs: false } => {
                for k in 0..n {
                    slave.do_step(k as f64 * H, H)?;
                }
            }
        }
        seconds += cpu_seconds() - start;
        left -= n;
    }
    Ok(seconds * 1e9 / steps as f64)
}

/// Warm-up, then the best of `repeats` repetitions with and without reading outputs, alternating.
/// `max_steps` caps the steps of one repetition (None: as many as fill [`REPETITION`]).
fn measure(fmu: &Fmu, max_steps: Option<usize>, repeats: usize, set_inputs: bool) -> Result<Timing, String> {
    let (read, without_reading) = (Calls { read: true, set_inputs }, Calls { read: false, set_inputs });
    let (start, mut warmed) = (cpu_seconds(), 0);
    while cpu_seconds() - start < WARM_UP.as_secs_f64() || warmed < MIN_STEPS {
        timed_steps(fmu, MIN_STEPS, read)?;
        warmed += MIN_STEPS;
    }
    let per_step = (cpu_seconds() - start) / warmed as f64;
    let fill = ((REPETITION.as_secs_f64() / per_step) as usize).max(MIN_STEPS);
    let steps = max_steps.map_or(fill, |max| fill.min(max));
    let (mut with_outputs, mut without_outputs) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..repeats {
        with_outputs = with_outputs.min(timed_steps(fmu, steps, read)?);
        without_outputs = without_outputs.min(timed_steps(fmu, steps, without_reading)?);
    }
    Ok(Timing { with_outputs, without_outputs, instructions: None, steps, outputs: fmu.outputs().len() })
}

/// Instructions per step, outputs read, inside fmi2DoStep and fmi2GetReal over one run of
/// [`RUN_STEPS`] (or `max_steps`) from t = 0: this program run again under callgrind with
/// `--count-steps`, collecting only inside those two functions.
fn count_instructions(fmu: &Path, max_steps: Option<usize>, set_inputs: bool) -> Result<f64, String> {
    let steps = max_steps.map_or(RUN_STEPS, |max| max.min(RUN_STEPS));
    let out = std::env::temp_dir().join(format!("vdfmu-callgrind-{}.out", std::process::id()));
    let program = std::env::current_exe().map_err(|e| format!("this program's path: {e}"))?;
    let status = Command::new("valgrind")
        .args(["--tool=callgrind", "--toggle-collect=fmi2DoStep", "--toggle-collect=fmi2GetReal"])
        .arg(format!("--callgrind-out-file={}", out.display()))
        .arg(program)
        .args(["bench", "--count-steps"])
        .arg(fmu)
        .args(["--steps", &steps.to_string()])
        .args(set_inputs.then_some("--set-inputs"))
        .output()
        .map_err(|e| format!("valgrind (needed by --instructions) did not start: {e}"))?;
    let text = std::fs::read_to_string(&out);
    let _ = std::fs::remove_file(&out);
    if !status.status.success() {
        return Err(format!(
            "callgrind run of {} failed: {}",
            fmu.display(),
            String::from_utf8_lossy(&status.stderr).lines().last().unwrap_or("")
        ));
    }
    let text = text.map_err(|e| format!("callgrind wrote no profile: {e}"))?;
    let total = text
        .lines()
        .find_map(|line| line.strip_prefix("summary:").or_else(|| line.strip_prefix("totals:")))
        .and_then(|n| n.trim().parse::<f64>().ok())
        .ok_or("callgrind's profile has no instruction total")?;
    Ok(total / steps as f64)
}

/// The largest difference of `output` between two FMUs over `steps` steps from t = 0, and the
/// largest |value| of the first.
fn largest_difference(a: &Fmu, b: &Fmu, output: &str, steps: usize) -> Result<(f64, f64), String> {
    let (mut sa, mut sb) = (a.instantiate("check", false)?, b.instantiate("check", false)?);
    sa.initialize(0.0, None)?;
    sb.initialize(0.0, None)?;
    let (mut difference, mut peak) = (0.0f64, 0.0f64);
    for k in 0..steps {
        sa.do_step(k as f64 * H, H)?;
        sb.do_step(k as f64 * H, H)?;
        let (va, vb) = (sa.real(output)?, sb.real(output)?);
        difference = difference.max((va - vb).abs());
        peak = peak.max(va.abs());
    }
    Ok((difference, peak))
}

/// One row of the table.
struct Row {
    name: String,
    states: String,
    timing: Timing,
    target: Option<Target>,
}

fn print_row(row: &Row, floor: Option<&Timing>) {
    let t = &row.timing;
    let instructions = t.instructions.map_or(String::new(), |n| format!(" {} |", thousands(n)));
    let (target, met) = match row.target {
        Some(target) => (target.text(), if t.with_outputs <= target.max_ns() { "yes" } else { "no" }),
        None => ("-".into(), "-"),
    };
    let ratio = floor.map_or("-".into(), |f| format!("{:.1}", t.with_outputs / f.with_outputs));
    println!(
        "| {} | {} | {} | {:.0} | {:.0} | {} | {target} | {met} | {ratio} | {} |{instructions}",
        row.name,
        row.states,
        t.outputs,
        t.with_outputs,
        t.without_outputs,
        thousands(H * 1e9 / t.with_outputs),
        t.steps
    );
}

fn option<'a>(args: &'a [String], name: &str) -> Option<&'a str> {
    args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).map(String::as_str)
}

fn number(args: &[String], name: &str) -> Result<Option<usize>, String> {
    option(args, name)
        .map(|v| v.parse().map_err(|_| format!("{name} takes a whole number, not {v}")))
        .transpose()
}

/// `vdfmu bench [--dist DIR] [--only NAME[,NAME]] [--steps N] [--repeats N] [--floor FMU] [--peer FMU]
/// [--instructions] [--set-inputs]`
pub fn run_bench(args: &[String]) -> Result<(), String> {
    let max_steps = number(args, "--steps")?;
    let repeats = number(args, "--repeats")?.unwrap_or(REPEATS).max(1);
    let set_inputs = args.iter().any(|a| a == "--set-inputs");
    if let Some(counted) = option(args, "--count-steps") {
        // The run that count_instructions profiles.
        let steps = max_steps.unwrap_or(RUN_STEPS);
        return timed_steps(&Fmu::open(Path::new(counted))?, steps, Calls { read: true, set_inputs })
            .map(drop);
    }
    let dist = PathBuf::from(option(args, "--dist").unwrap_or("dist"));
    let count = args.iter().any(|a| a == "--instructions");
    let timing = |fmu: &Fmu| measure(fmu, max_steps, repeats, set_inputs);
    let only: Option<Vec<&str>> = option(args, "--only").map(|list| list.split(',').collect());
    let chosen = |entry: &vdfmu::models::Entry, name: &str| {
        name.eq_ignore_ascii_case((entry.build)().0.identifier) || name == entry.crate_name
    };
    let entries = registry();
    if let Some(names) = &only {
        let unknown: Vec<&&str> = names.iter().filter(|n| !entries.iter().any(|e| chosen(e, n))).collect();
        if !unknown.is_empty() {
            return Err(format!("--only: no FMU named {unknown:?} (`vdfmu list` shows them)"));
        }
    }
    let selected: Vec<(&str, usize)> = entries
        .iter()
        .filter(|e| only.as_ref().is_none_or(|names| names.iter().any(|n| chosen(e, n))))
        .map(|e| {
            let (interface, _) = (e.build)();
            (interface.identifier, interface.states)
        })
        .collect();
    let open = |path: &str| Fmu::open(Path::new(path)).map(|fmu| (fmu, PathBuf::from(path)));
    let floor = option(args, "--floor").map(open).transpose()?;
    let peer = option(args, "--peer").map(open).transpose()?;

    println!(
        "CPU time per fmi2DoStep at h = {} ms, library loaded with dlopen; best of {repeats} repetitions \
         after a {} ms warm-up; each repetition runs the steps in the last column (about {} ms of CPU) \
         in runs of {} s from t = 0{}{}\n",
        H * 1e3,
        WARM_UP.as_millis(),
        REPETITION.as_millis(),
        RUN_STEPS as f64 * H,
        if set_inputs { "; every Real input set before each step (--set-inputs)" } else { "" },
        if count {
            "; instructions per step: inside fmi2DoStep and fmi2GetReal (outputs read) over one such run \
             under valgrind's callgrind"
        } else {
            ""
        }
    );
    println!(
        "| FMU | states | Real outputs | ns per step, outputs read | ns per step, no outputs | real-time factor | \
         target (outputs read) | met | × C floor | steps per repetition |{}",
        if count { " instructions per step |" } else { "" }
    );
    println!("|---|---|---|---|---|---|---|---|---|---|{}", if count { "---|" } else { "" });
    // Every FMU is timed first and counted after: a callgrind run just before a timing slows it on
    // this VM (QuarterCar1Dof read 79 ns instead of 38 right after its own count).
    // The floor and the peer: rows without a target, named after their identifier.
    let untargeted =
        |(fmu, path): &(Fmu, PathBuf), role: &str, states: &str| -> Result<(Row, PathBuf), String> {
            let name = format!("{} ({role})", fmu.identifier);
            Ok((Row { name, states: states.into(), timing: timing(fmu)?, target: None }, path.clone()))
        };
    let mut floor_row = floor.as_ref().map(|f| untargeted(f, "C no-op floor", "0")).transpose()?;
    let mut ours = Vec::new();
    for (identifier, states) in selected {
        let path = dist.join(format!("{identifier}.fmu"));
        let timing = timing(&Fmu::open(&path)?)?;
        let row = Row {
            name: identifier.to_string(),
            states: states.to_string(),
            timing,
            target: Some(target(identifier)),
        };
        ours.push((row, path));
    }
    let peer_role = format!("PythonFMU peer of {PEER_OF}");
    let mut peer_row = peer.as_ref().map(|p| untargeted(p, &peer_role, "4")).transpose()?;
    if count {
        for (row, path) in floor_row.iter_mut().chain(ours.iter_mut()).chain(peer_row.iter_mut()) {
            row.timing.instructions = Some(count_instructions(path, max_steps, set_inputs)?);
        }
    }
    let floor_timing = floor_row.as_ref().map(|(row, _)| &row.timing);
    if let Some((row, _)) = &floor_row {
        print_row(row, None);
    }
    for (row, _) in ours.iter().chain(&peer_row) {
        print_row(row, floor_timing);
    }
    let ours: Vec<Row> = ours.into_iter().map(|(row, _)| row).collect();
    let Some(((peer_row, _), (peer, _))) = peer_row.zip(peer) else { return Ok(()) };
    let Some(compared) = ours.iter().find(|r| r.name == PEER_OF) else {
        println!("\n{PEER_OF} was not benched (--only), so there is no peer ratio");
        return Ok(());
    };
    let (p, q) = (&peer_row.timing, &compared.timing);
    let factor = p.with_outputs / q.with_outputs;
    println!(
        "\n{PEER_OF} vs the PythonFMU peer: {factor:.0}× faster with outputs read, {:.0}× without \
         (issue 12 target ≥ {PEER_FACTOR:.0}× with outputs read: {})",
        p.without_outputs / q.without_outputs,
        if factor >= PEER_FACTOR { "met" } else { "not met" }
    );
    let quarter_car = Fmu::open(&dist.join(format!("{PEER_OF}.fmu")))?;
    let (difference, peak) = largest_difference(&quarter_car, &peer, PEER_CHECKED_OUTPUT, PEER_CHECK_STEPS)?;
    println!(
        "same computation: over {} s of the default bump (h = 1 ms) the peer's {PEER_CHECKED_OUTPUT} \
         differs from {PEER_OF}'s by at most {difference:.1e} m/s2 (its peak |value| is {peak:.3} m/s2; \
         within {PEER_TOLERANCE:e}: {})",
        PEER_CHECK_STEPS as f64 * H,
        if difference <= PEER_TOLERANCE { "yes" } else { "no, the timings do not compare the same work" }
    );
    Ok(())
}
