//! The parts of the automatic-transmission driveline (book §4.4; reference sheet §7.1): engine torque
//! map, torque converter, 4-speed gearbox with its shift schedule, and the data tables behind them.

use super::tables::{column, read_columns, read_map, Location, Table1d, Table2d};
use crate::clock;
use std::cell::Cell;
use std::path::Path;

/// Number of forward gears.
pub const GEARS: usize = 4;

/// The CSV files of the tables: name in resources/ and the copy compiled into the library.
pub const TABLE_FILES: [(&str, &[u8]); 4] = [
    ("engine_torque.csv", include_bytes!("data/engine_torque.csv")),
    ("torque_converter.csv", include_bytes!("data/torque_converter.csv")),
    ("upshift_schedule.csv", include_bytes!("data/upshift_schedule.csv")),
    ("downshift_schedule.csv", include_bytes!("data/downshift_schedule.csv")),
];

/// The driveline's tables, in SI.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tables {
    /// Engine torque [N m] over throttle [1] (rows) and engine speed [rad/s] (columns).
    pub engine_torque: Table2d,
    /// The converter's speed-ratio axis [1], and over it the capacity factor K = ω_engine /
    /// sqrt(T_impeller) [(rad/s)/sqrt(N m)] and the torque ratio T_turbine / T_impeller [1]: one
    /// axis, so that each speed ratio is located once for both.
    speed_ratio: Vec<f64>,
    capacity_factor: Vec<f64>,
    torque_ratio: Vec<f64>,
    /// `upshift[g]`: vehicle speed [m/s] above which gear g + 1 shifts up, over throttle [1].
    pub upshift: Vec<Table1d>,
    /// `downshift[g]`: vehicle speed [m/s] below which gear g + 2 shifts down, over throttle [1].
    pub downshift: Vec<Table1d>,
    /// Smallest capacity factor the converter uses: 1 % of the smallest table value, so that a table
    /// extrapolated to zero cannot divide by zero.
    capacity_floor: f64,
}

/// Torques in the torque converter [N m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConverterTorques {
    pub impeller: f64,
    pub turbine: f64,
}

impl Tables {
    /// Parses the four files (given as (name, text), in the order of [`TABLE_FILES`]) and checks them.
    pub fn parse(files: &[(String, String); 4]) -> Result<Self, String> {
        let [(engine_name, engine), (converter_name, converter), (up_name, up), (down_name, down)] = files;
        let converter =
            read_columns(converter_name, converter, &["speed_ratio", "capacity_factor", "torque_ratio"])?;
        if converter[1].iter().any(|&k| k <= 0.0) {
            return Err(format!("{converter_name}: capacity factors must be > 0"));
        }
        let gear_names = |from: fn(usize) -> usize, to: fn(usize) -> usize| -> Vec<String> {
            (1..GEARS).map(|g| format!("gear_{}_to_{}", from(g), to(g))).collect()
        };
        let schedule = |name: &str, text: &str, gears: Vec<String>| -> Result<Vec<Table1d>, String> {
            let names: Vec<&str> =
                std::iter::once("throttle").chain(gears.iter().map(String::as_str)).collect();
            let columns = read_columns(name, text, &names)?;
            Ok((1..GEARS).map(|k| column(&columns, k)).collect())
        };
        let tables = Tables {
            engine_torque: read_map(engine_name, engine, "engine_torque")?,
            capacity_floor: 0.01 * converter[1].iter().copied().fold(f64::INFINITY, f64::min),
            speed_ratio: converter[0].clone(),
            capacity_factor: converter[1].clone(),
            torque_ratio: converter[2].clone(),
            upshift: schedule(up_name, up, gear_names(|g| g, |g| g + 1))?,
            downshift: schedule(down_name, down, gear_names(|g| g + 1, |g| g))?,
        };
        tables.check_hysteresis(up_name, down_name)?;
        Ok(tables)
    }

    /// Reads the tables: a file named in `overrides` (non-empty), else the file in `resources`, else
    /// the copy compiled into the library (when the importer gave no resource location).
    pub fn load(overrides: &[String; 4], resources: Option<&Path>) -> Result<Self, String> {
        let read = |k: usize| -> Result<(String, String), String> {
            let (name, builtin) = TABLE_FILES[k];
            let path = match (&overrides[k], resources) {
                (file, _) if !file.is_empty() => Path::new(file).to_path_buf(),
                (_, Some(folder)) => folder.join(name),
                (_, None) => {
                    let text = std::str::from_utf8(builtin).map_err(|e| format!("{name}: {e}"))?;
                    return Ok((name.to_string(), text.to_string()));
                }
            };
            let text =
                std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            Ok((path.display().to_string(), text))
        };
        Self::parse(&[read(0)?, read(1)?, read(2)?, read(3)?])
    }

    /// The schedule never hunts: at every throttle, the upshift speed out of a gear is above the
    /// downshift speed back into it. Both are piecewise linear in throttle, so checking every
    /// breakpoint of either table is enough.
    fn check_hysteresis(&self, up_name: &str, down_name: &str) -> Result<(), String> {
        for (g, (up, down)) in self.upshift.iter().zip(&self.downshift).enumerate() {
            for &throttle in up.x.iter().chain(&down.x) {
                let (u, d) = (up.eval(throttle), down.eval(throttle));
                if u <= d {
                    return Err(format!(
                        "{up_name}/{down_name}: at throttle {throttle} the upshift {}->{} at {u} m/s is not above the downshift {}->{} at {d} m/s, so the gearbox would hunt",
                        g + 1,
                        g + 2,
                        g + 2,
                        g + 1
                    ));
                }
            }
        }
        Ok(())
    }

    /// Impeller and turbine torque at `engine_speed` [rad/s] and `speed_ratio` = turbine/engine speed:
    /// T_impeller = (ω_engine / K(SR))², T_turbine = TR(SR) T_impeller. The speed ratio is looked for
    /// first in the interval `hint` holds ([`Location::near`]).
    pub fn converter(&self, engine_speed: f64, speed_ratio: f64, hint: &Cell<usize>) -> ConverterTorques {
        let at = Location::near(&self.speed_ratio, speed_ratio, hint);
        let k = at.of(&self.capacity_factor).max(self.capacity_floor);
        let impeller = (engine_speed / k).powi(2);
        ConverterTorques { impeller, turbine: at.of(&self.torque_ratio) * impeller }
    }

    /// Vehicle speed [m/s] above which `gear` shifts up at `throttle` (infinite in top gear).
    pub fn upshift_speed(&self, gear: usize, throttle: f64) -> f64 {
        self.upshift.get(gear - 1).map_or(f64::INFINITY, |t| t.eval(throttle))
    }

    /// Vehicle speed [m/s] below which `gear` shifts down at `throttle` (minus infinity in first gear).
    pub fn downshift_speed(&self, gear: usize, throttle: f64) -> f64 {
        gear.checked_sub(2)
            .and_then(|i| self.downshift.get(i))
            .map_or(f64::NEG_INFINITY, |t| t.eval(throttle))
    }

    /// The shift speeds of `gear` at `throttle` [1].
    pub fn shift_speeds(&self, gear: usize, throttle: f64) -> ShiftSpeeds {
        ShiftSpeeds { up: self.upshift_speed(gear, throttle), down: self.downshift_speed(gear, throttle) }
    }

    /// The gear the schedule selects for a car already rolling at `speed` (counting up from first).
    pub fn starting_gear(&self, speed: f64, throttle: f64) -> usize {
        (1..GEARS).find(|&g| speed <= self.upshift_speed(g, throttle)).unwrap_or(GEARS)
    }
}

/// The vehicle speeds [m/s] at which the engaged gear shifts at one throttle: up at `up` and above
/// (infinite in top gear), down at `down` and below (minus infinity in first gear).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShiftSpeeds {
    pub up: f64,
    pub down: f64,
}

impl ShiftSpeeds {
    /// The shift the schedule asks for at `speed` [m/s]: +1, −1 or 0.
    pub fn request(self, speed: f64) -> i32 {
        if speed >= self.up {
            1
        } else if speed <= self.down {
            -1
        } else {
            0
        }
    }

    /// How far `speed` [m/s] is inside the band between the shift speeds: the distance to the nearer
    /// one, negative while a shift is asked for.
    pub fn margin(self, speed: f64) -> f64 {
        (self.up - speed).min(speed - self.down)
    }
}

/// The shift logic's discrete state: the engaged gear and a pending shift that waits out the delay.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ShiftState {
    /// Engaged gear, 1..=GEARS (0 before initialization).
    pub gear: i32,
    /// The shift the schedule has asked for since `requested_at`: +1, −1 or 0 (none).
    pub request: i32,
    /// Time [s] at which `request` was first seen.
    pub requested_at: f64,
}

impl ShiftState {
    /// `gear` engaged, no shift pending.
    pub fn engaged(gear: usize) -> Self {
        ShiftState { gear: gear as i32, request: 0, requested_at: 0.0 }
    }

    /// The engaged gear as an index 1..=GEARS.
    pub fn gear(&self) -> usize {
        self.gear.clamp(1, GEARS as i32) as usize
    }

    /// Advances the shift logic at time `t` [s] (the Stateflow chart of sldemo_autotrans): a shift
    /// happens once the schedule has asked for it without interruption for `delay` [s]; after a shift
    /// the thresholds of the new gear apply. `t` is an exact instant of the model (the located
    /// crossing of a threshold, or the due time, which the model reports as a breakpoint), so the due time
    /// requested_at + delay is computed once from the exact request instant, never accumulated, and
    /// "reached" is decided by `clock::same_instant`.
    pub fn update(&mut self, t: f64, request: i32, delay: f64) {
        if request != self.request {
            self.request = request;
            self.requested_at = t;
        }
        let due = self.requested_at + delay;
        let waited = t >= due || clock::same_instant(t, due);
        if self.request != 0 && waited {
            self.gear = (self.gear + self.request).clamp(1, GEARS as i32);
            self.request = 0;
        }
    }

    /// When the pending shift will happen [s], if one is pending.
    pub fn due(&self, delay: f64) -> Option<f64> {
        (self.request != 0).then_some(self.requested_at + delay)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::{MILE_PER_HOUR, POUND_FORCE_FOOT, RPM};

    fn shipped() -> Tables {
        Tables::load(&Default::default(), None).unwrap()
    }

    /// Spot values of the reference sheet's tables, converted from US units.
    #[test]
    fn shipped_tables_hold_the_benchmark_data() {
        let t = shipped();
        assert!((t.engine_torque.eval(0.6, 2000.0 * RPM) - 297.0 * POUND_FORCE_FOOT).abs() < 1e-9);
        let stall = t.converter(1000.0 * RPM, 0.0, &Cell::default());
        assert!((stall.impeller - (1000.0f64 / 137.465).powi(2) * POUND_FORCE_FOOT).abs() < 1e-9);
        assert!((stall.turbine / stall.impeller - 2.232).abs() < 1e-12);
        assert!((t.upshift_speed(1, 0.5) - 23.0 * MILE_PER_HOUR).abs() < 1e-12);
        assert!((t.downshift_speed(4, 0.9) - 80.0 * MILE_PER_HOUR).abs() < 1e-12);
        assert_eq!(t.upshift_speed(4, 0.5), f64::INFINITY);
        assert_eq!(t.starting_gear(45.0 * MILE_PER_HOUR, 0.0), 3);
    }

    #[test]
    fn a_shift_waits_for_the_delay_and_an_interrupted_request_starts_again() {
        let mut s = ShiftState::engaged(1);
        s.update(1.0, 1, 0.08);
        s.update(1.05, 0, 0.08);
        s.update(1.06, 1, 0.08);
        s.update(1.13, 1, 0.08);
        assert_eq!(s.gear, 1);
        assert_eq!(s.due(0.08), Some(1.06 + 0.08));
        s.update(1.14, 1, 0.08);
        assert_eq!((s.gear, s.request), (2, 0));
    }

    #[test]
    fn a_schedule_without_hysteresis_is_refused() {
        let mut files = TABLE_FILES.map(|(n, b)| (n.to_string(), String::from_utf8(b.to_vec()).unwrap()));
        files[3].1 = files[3].1.replace("90,30,50,80", "90,45,50,80");
        let error = Tables::parse(&files).unwrap_err();
        assert!(error.contains("would hunt"), "{error}");
    }
}
