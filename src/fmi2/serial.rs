//! Self-contained, versioned bytes for fmi2SerializeFMUstate.
//!
//! Layout: magic, format version, model identifier, GUID (changes with the interface), the snapshot
//! (phase, times, states, every variable of the table in order), and an FNV-1a checksum of all that.
//! Bytes from another model, another interface version, a truncated buffer or garbage are refused.

use super::instance::{read, write, Phase, Snapshot};
use super::ModelInfo;
use crate::model::{Model, Value};

const MAGIC: &[u8; 12] = b"vdfmu-state\0";
const FORMAT_VERSION: u16 = 1;

fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf29ce484222325_u64, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x100000001b3))
}

struct Writer(Vec<u8>);

impl Writer {
    fn bytes(&mut self, b: &[u8]) {
        self.0.extend_from_slice(b);
    }
    fn u32(&mut self, v: u32) {
        self.bytes(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.bytes(&v.to_le_bytes());
    }
    fn text(&mut self, s: &str) {
        self.u32(s.len() as u32);
        self.bytes(s.as_bytes());
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end =
            self.at.checked_add(n).filter(|&end| end <= self.bytes.len()).ok_or("truncated FMU state")?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        Ok(self.take(N)?.try_into().expect("take returns N bytes"))
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.array::<1>()?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    fn text(&mut self) -> Result<String, String> {
        let len = self.u32()? as usize;
        String::from_utf8(self.take(len)?.to_vec()).map_err(|_| "FMU state holds invalid UTF-8".to_string())
    }
}

pub fn serialize<M: Model>(info: &ModelInfo<M>, s: &mut Snapshot<M>) -> Vec<u8> {
    let mut w = Writer(Vec::with_capacity(256));
    w.bytes(MAGIC);
    w.bytes(&FORMAT_VERSION.to_le_bytes());
    w.text(M::IDENTIFIER);
    w.text(info.guid.as_str());
    w.bytes(&[Phase::ALL.iter().position(|p| *p == s.phase).unwrap_or(0) as u8, u8::from(s.terminated)]);
    w.f64(s.time);
    w.f64(s.last_successful_time);
    w.u32(s.x.len() as u32);
    for &v in &s.x {
        w.f64(v);
    }
    w.u32(info.access.len() as u32);
    for (access, spec) in info.access.iter().zip(&info.interface.variables) {
        match read(access, spec, s) {
            Value::Real(v) => w.f64(v),
            Value::Integer(v) | Value::Enumeration { value: v, .. } => w.bytes(&v.to_le_bytes()),
            Value::Boolean(v) => w.bytes(&[u8::from(v)]),
            Value::String(v) => w.text(&v),
        }
    }
    let sum = checksum(&w.0);
    w.bytes(&sum.to_le_bytes());
    w.0
}

/// Rebuilds a snapshot from bytes, on top of `base` (which carries loaded resources).
pub fn deserialize<M: Model>(
    info: &ModelInfo<M>,
    base: &Snapshot<M>,
    bytes: &[u8],
) -> Result<Snapshot<M>, String> {
    let body_len = bytes.len().checked_sub(8).ok_or("FMU state too short")?;
    let mut r = Reader { bytes, at: 0 };
    if r.take(MAGIC.len())? != MAGIC {
        return Err("not a vdfmu FMU state (wrong magic bytes)".into());
    }
    let version = u16::from_le_bytes(r.array()?);
    if version != FORMAT_VERSION {
        return Err(format!("FMU state format version {version}, this FMU reads version {FORMAT_VERSION}"));
    }
    let identifier = r.text()?;
    if identifier != M::IDENTIFIER {
        return Err(format!("FMU state belongs to model {identifier}, not {}", M::IDENTIFIER));
    }
    let guid = r.text()?;
    if guid != info.guid.as_str() {
        return Err(format!("FMU state was written by another version of {identifier} (GUID {guid})"));
    }
    let stored_sum = u64::from_le_bytes(bytes[body_len..].try_into().expect("8 bytes"));
    if checksum(&bytes[..body_len]) != stored_sum {
        return Err("FMU state is corrupt (checksum mismatch)".into());
    }
    r.bytes = &bytes[..body_len];
    let mut s = base.clone();
    s.phase = *Phase::ALL.get(r.u8()? as usize).ok_or("FMU state has an unknown phase")?;
    s.terminated = r.u8()? != 0;
    s.time = r.f64()?;
    s.last_successful_time = r.f64()?;
    if r.u32()? as usize != M::STATES {
        return Err(format!("FMU state has the wrong number of states (expected {})", M::STATES));
    }
    for v in s.x.iter_mut() {
        *v = r.f64()?;
    }
    if r.u32()? as usize != info.access.len() {
        return Err("FMU state has the wrong number of variables".into());
    }
    for (access, spec) in info.access.iter().zip(&info.interface.variables) {
        let value = match spec.start {
            Value::Real(_) => Value::Real(r.f64()?),
            Value::Integer(_) | Value::Enumeration { .. } => Value::Integer(i32::from_le_bytes(r.array()?)),
            Value::Boolean(_) => Value::Boolean(r.u8()? != 0),
            Value::String(_) => Value::String(r.text()?),
        };
        if !write(access, &mut s, &value) {
            return Err(format!("FMU state has an invalid value for {}", spec.name));
        }
    }
    if r.at != body_len {
        return Err("FMU state has trailing bytes".into());
    }
    Ok(s)
}
