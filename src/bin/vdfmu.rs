//! Command line: package the FMUs, list them, describe one, refresh modelDescription/, benchmark,
//! and trace one FMU's default experiment with this platform's library.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use vdfmu::documentation::default_text;
use vdfmu::host::Fmu;
use vdfmu::models::{registry, Entry};
use vdfmu::package::Platform;

#[path = "vdfmu/bench.rs"]
mod bench;
#[path = "vdfmu/load_cycles.rs"]
mod load_cycles;

const USAGE: &str = "usage:
  vdfmu build [--lib-dir [PLATFORM=]DIR]... [--out DIR]
                                            package every FMU into dist/; PLATFORM is linux64 (the
                                            default), win64 or darwin64; one --lib-dir per platform
                                            (default: linux64=target/release)
  vdfmu list                                the FMUs and what they model
  vdfmu describe MODEL                      variables with causality, unit, default, description
  vdfmu write-descriptions [--out DIR]      write modelDescription/<Model>.xml (committed copies)
  vdfmu bench [--dist DIR] [--only NAME[,NAME]] [--steps N] [--repeats N] [--floor FMU] [--peer FMU]
              [--instructions] [--set-inputs]
                                            ns per fmi2DoStep (h = 1 ms) with and without reading every
                                            Real output, real-time factor, issue 12's target; --floor
                                            and --peer add a C no-op FMU and a PythonFMU quarter car
                                            (scripts/bench.sh builds both); --steps caps the steps of
                                            one repetition (default: about 250 ms of them);
                                            --instructions adds instructions per step inside
                                            fmi2DoStep and fmi2GetReal, counted by valgrind's callgrind;
                                            --set-inputs sets every Real input before each step (coupled)
  vdfmu cycle FMU [--times N] [--steps N]   load, run and unload FMU N times, printing resident memory (leak checks)
  vdfmu trace FMU [--unpack-dir DIR] [--resource-uri URI] [--state-at K --state-out FILE]
                  [--resume FILE --from K]
                                            run the DefaultExperiment with this platform's library
                                            and print every Real output at every communication
                                            point (exact decimal); --state-out writes the serialized
                                            FMU state after step K, --resume starts from such bytes";

fn option(args: &[String], name: &str, default: &str) -> String {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .cloned()
        .unwrap_or_else(|| default.to_string())
}

fn find(name: &str) -> Result<Entry, String> {
    registry()
        .into_iter()
        .find(|e| (e.build)().0.identifier.eq_ignore_ascii_case(name) || e.crate_name == name)
        .ok_or_else(|| format!("no model {name}; `vdfmu list` shows them"))
}

/// Every value given to a repeatable option.
fn options<'a>(args: &'a [String], name: &str) -> Vec<&'a str> {
    args.windows(2).filter(|w| w[0] == name).map(|w| w[1].as_str()).collect()
}

/// The `--lib-dir [PLATFORM=]DIR` options as (platform, folder), in the order of Platform::ALL.
fn library_dirs(args: &[String]) -> Result<Vec<(Platform, PathBuf)>, String> {
    let given = options(args, "--lib-dir");
    if given.is_empty() {
        return Ok(vec![(Platform::Linux64, PathBuf::from("target/release"))]);
    }
    let mut dirs = Vec::new();
    for value in given {
        let (platform, dir) = match value.split_once('=') {
            Some((name, dir)) => (
                Platform::from_folder(name).ok_or_else(|| {
                    format!("--lib-dir {value}: unknown platform {name} (linux64, win64, darwin64)")
                })?,
                dir,
            ),
            None => (Platform::Linux64, value),
        };
        if dirs.iter().any(|(p, _)| *p == platform) {
            return Err(format!("--lib-dir: {} given twice", platform.folder()));
        }
        dirs.push((platform, PathBuf::from(dir)));
    }
    dirs.sort_by_key(|(p, _)| Platform::ALL.iter().position(|q| q == p));
    Ok(dirs)
}

fn build(args: &[String]) -> Result<(), String> {
    let lib_dirs = library_dirs(args)?;
    let out = PathBuf::from(option(args, "--out", "dist"));
    for entry in registry() {
        let (interface, xml) = (entry.build)();
        interface.check()?;
        let libraries: Vec<(Platform, PathBuf)> =
            lib_dirs.iter().map(|(p, dir)| (*p, dir.join(p.cargo_library(entry.crate_name)))).collect();
        let path = vdfmu::package::package(&interface, &xml, &libraries, &out)?;
        let folders: Vec<&str> = libraries.iter().map(|(p, _)| p.folder()).collect();
        println!("packaged {} ({})", path.display(), folders.join(", "));
    }
    Ok(())
}

fn list() {
    for entry in registry() {
        let (interface, _) = (entry.build)();
        println!("{:<20} {}", interface.identifier, interface.description);
    }
}

fn describe(name: &str) -> Result<(), String> {
    let (interface, _) = (find(name)?.build)();
    println!("{}: {}\n", interface.identifier, interface.description);
    println!("{:<28} {:<20} {:<10} {:<12} description", "name", "causality", "unit", "default");
    for v in &interface.variables {
        let unit = v.unit.unwrap_or(v.start.type_name());
        let causality = format!("{:?}/{:?}", v.causality, v.variability);
        println!("{:<28} {:<20} {:<10} {:<12} {}", v.name, causality, unit, default_text(v), v.description);
    }
    Ok(())
}

fn write_descriptions(args: &[String]) -> Result<(), String> {
    let out = PathBuf::from(option(args, "--out", "modelDescription"));
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    for entry in registry() {
        let (interface, xml) = (entry.build)();
        let path = out.join(format!("{}.xml", interface.identifier));
        std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

/// The number of a `--NAME K` option, if given.
fn step_option(args: &[String], name: &str) -> Result<Option<usize>, String> {
    options(args, name)
        .first()
        .map(|v| v.parse().map_err(|_| format!("{name} takes a whole number of steps, not {v}")))
        .transpose()
}

/// Runs the DefaultExperiment of one FMU with this platform's library: prints `time` and every Real
/// output at every communication point, Rust's shortest round-trip decimal, so two runs can be
/// compared bit for bit. The output is the same on every platform, so a Linux run and a Windows run
/// of the same FMU can be diffed.
fn trace(args: &[String]) -> Result<(), String> {
    let path = args.first().filter(|a| !a.starts_with("--")).ok_or_else(|| USAGE.to_string())?;
    let mut fmu = match options(args, "--unpack-dir").first() {
        Some(dir) => Fmu::open_in(Path::new(path), Path::new(dir), false)?,
        None => Fmu::open(Path::new(path))?,
    };
    if let Some(uri) = options(args, "--resource-uri").first() {
        fmu.resource_uri = std::ffi::CString::new(*uri).map_err(|e| e.to_string())?;
    }
    let experiment = fmu.default_experiment;
    let (Some(stop), Some(h)) = (experiment.stop, experiment.step) else {
        return Err(format!("{path}: the DefaultExperiment needs stopTime and stepSize"));
    };
    let steps = ((stop - experiment.start) / h).round() as usize;
    let state_at = step_option(args, "--state-at")?;
    let state_out = options(args, "--state-out").first().map(PathBuf::from);
    if state_at.is_some() != state_out.is_some() {
        return Err("--state-at and --state-out go together".into());
    }
    let resume = options(args, "--resume").first().map(PathBuf::from);
    let from = step_option(args, "--from")?;
    if resume.is_some() != from.is_some() {
        return Err("--resume and --from go together".into());
    }
    let outputs = fmu.outputs();
    let names: Vec<&str> = fmu
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.type_name == "Real")
        .map(|v| v.name.as_str())
        .collect();
    let mut slave = fmu.instantiate("trace", false)?;
    let first = match (&resume, from) {
        (Some(file), Some(k)) => {
            let bytes = std::fs::read(file).map_err(|e| format!("{}: {e}", file.display()))?;
            slave.restore_state(&bytes)?;
            k
        }
        _ => {
            slave.initialize(experiment.start, Some(stop))?;
            0
        }
    };
    let mut text = format!("time,{}\n", names.join(","));
    let mut values = vec![0.0; outputs.len()];
    for k in first..steps {
        slave.do_step(experiment.start + k as f64 * h, h)?;
        slave.get_real(&outputs, &mut values)?;
        let row: Vec<String> = values.iter().map(|v| format!("{v:?}")).collect();
        text.push_str(&format!("{:?},{}\n", experiment.start + (k + 1) as f64 * h, row.join(",")));
        if state_at == Some(k + 1) {
            let file = state_out.as_ref().expect("checked with --state-at");
            let bytes = slave.serialized_state()?;
            std::fs::write(file, bytes).map_err(|e| format!("{}: {e}", file.display()))?;
        }
    }
    print!("{text}");
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("build") => build(&args[1..]),
        Some("list") => {
            list();
            Ok(())
        }
        Some("describe") => args.get(1).ok_or_else(|| USAGE.to_string()).and_then(|m| describe(m)),
        Some("write-descriptions") => write_descriptions(&args[1..]),
        Some("bench") => bench::run_bench(&args[1..]),
        Some("cycle") => load_cycles::run(&args[1..], |name, default| option(&args, name, default)),
        Some("trace") => trace(&args[1..]),
        _ => Err(USAGE.to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("vdfmu: {message}");
            ExitCode::FAILURE
        }
    }
}
