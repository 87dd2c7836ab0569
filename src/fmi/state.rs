//! Serialised FMU state (`fmi2SerializeFMUstate`): a self-describing little-endian blob.
//!
//! Layout: magic `CLPVSTAT`, format version (u32), GUID (u32 length + UTF-8), instance data
//! (state machine state, times), the variable values by type, the model's internal state, and a
//! SHA-256 checksum (first 8 bytes) of everything before it. A blob of another model, another
//! format version, a wrong size or a flipped bit is refused with the reason.

use super::instance::{FmiState, Model, SavedState};
use super::model::{ModelInfo, Values, VarType, VariableTable};
use sha2::{Digest, Sha256};

pub const MAGIC: &[u8; 8] = b"CLPVSTAT";
pub const FORMAT_VERSION: u32 = 1;

struct Writer(Vec<u8>);

impl Writer {
    fn u8(&mut self, x: u8) {
        self.0.push(x);
    }
    fn u32(&mut self, x: u32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn f64(&mut self, x: f64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn i32(&mut self, x: i32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn bytes(&mut self, b: &[u8]) {
        self.u32(b.len() as u32);
        self.0.extend_from_slice(b);
    }
}

struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.buf.len() - self.pos < n {
            return Err(format!(
                "truncated: needs {n} more bytes at offset {}",
                self.pos
            ));
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
    fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.u32()? as usize;
        self.take(n)
    }
    fn count(&mut self, what: &str, expected: usize) -> Result<(), String> {
        let n = self.u32()? as usize;
        if n != expected {
            return Err(format!(
                "{what}: the blob holds {n}, this model has {expected}"
            ));
        }
        Ok(())
    }
}

fn checksum(b: &[u8]) -> [u8; 8] {
    let d = Sha256::digest(b);
    d[..8].try_into().unwrap()
}

pub fn serialize(info: &ModelInfo, s: &SavedState) -> Vec<u8> {
    let mut w = Writer(Vec::with_capacity(512));
    w.0.extend_from_slice(MAGIC);
    w.u32(FORMAT_VERSION);
    w.bytes(info.guid().as_bytes());
    w.u8(s.fmi_state.to_u8());
    w.f64(s.time);
    w.f64(s.start_time);
    w.u8(s.stop_time.is_some() as u8);
    w.f64(s.stop_time.unwrap_or(0.0));
    w.u8(s.outputs_dirty as u8);
    let v = s.model.values();
    w.u32(v.real.len() as u32);
    v.real.iter().for_each(|&x| w.f64(x));
    w.u32(v.integer.len() as u32);
    v.integer.iter().for_each(|&x| w.i32(x));
    w.u32(v.boolean.len() as u32);
    v.boolean.iter().for_each(|&x| w.u8(x as u8));
    w.u32(v.string.len() as u32);
    v.string.iter().for_each(|x| w.bytes(x.as_bytes()));
    let internal = s.model.internal_state();
    w.u32(internal.len() as u32);
    internal.iter().for_each(|&x| w.f64(x));
    let sum = checksum(&w.0);
    w.0.extend_from_slice(&sum);
    w.0
}

/// Rebuilds a saved state for `model`'s type from a blob, validating everything first.
pub fn deserialize(model: &dyn Model, bytes: &[u8]) -> Result<SavedState, String> {
    if bytes.len() < MAGIC.len() + 4 + 8 {
        return Err(format!(
            "{} bytes is too short to be a serialised FMU state",
            bytes.len()
        ));
    }
    if &bytes[..8] != MAGIC {
        return Err("not a serialised state of a cluster-lpv FMU (bad magic)".into());
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    let mut r = Reader { buf: body, pos: 8 };
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialised state format version {version}, this FMU reads version {FORMAT_VERSION}"
        ));
    }
    if checksum(body) != sum {
        return Err("checksum mismatch: the serialised state is corrupted".into());
    }
    let info = model.info();
    let guid = String::from_utf8_lossy(r.bytes()?).into_owned();
    if guid != info.guid() {
        return Err(format!(
            "the state belongs to the model with GUID {guid}, not to this one ({})",
            info.guid()
        ));
    }
    let fmi_state = FmiState::from_u8(r.u8()?).ok_or("invalid state-machine state")?;
    let time = r.f64()?;
    let start_time = r.f64()?;
    let has_stop = r.u8()? != 0;
    let stop = r.f64()?;
    let outputs_dirty = r.u8()? != 0;
    let table = &info.variables;
    let mut m = model.clone_box();
    read_values(&mut r, table, m.values_mut())?;
    let n = r.u32()? as usize;
    if n > body.len() / 8 {
        return Err(format!("internal state length {n} exceeds the blob"));
    }
    let mut internal = Vec::with_capacity(n);
    for _ in 0..n {
        internal.push(r.f64()?);
    }
    if r.pos != body.len() {
        return Err(format!(
            "{} unexpected bytes after the state",
            body.len() - r.pos
        ));
    }
    m.set_internal_state(&internal)?;
    // initialised: left initialisation with its parameters validated (a state saved in the
    // Error state may hold the values that made it fail, and the instance it is set into
    // then allows only fmi2Reset / fmi2FreeInstance)
    m.restored(matches!(
        fmi_state,
        FmiState::StepComplete | FmiState::StepFailed | FmiState::Terminated
    ))?;
    Ok(SavedState {
        model: m,
        fmi_state,
        time,
        start_time,
        stop_time: has_stop.then_some(stop),
        outputs_dirty,
    })
}

/// The variables' values of a serialised state, their counts checked against the table.
fn read_values(r: &mut Reader, table: &VariableTable, vals: &mut Values) -> Result<(), String> {
    r.count("Real values", table.count(VarType::Real))?;
    for x in vals.real.iter_mut() {
        *x = r.f64()?;
    }
    r.count("Integer values", table.count(VarType::Integer))?;
    for x in vals.integer.iter_mut() {
        *x = r.i32()?;
    }
    r.count("Boolean values", table.count(VarType::Boolean))?;
    for x in vals.boolean.iter_mut() {
        *x = r.u8()? != 0;
    }
    r.count("String values", table.count(VarType::String))?;
    for x in vals.string.iter_mut() {
        *x = String::from_utf8(r.bytes()?.to_vec()).map_err(|_| "a String value is not UTF-8")?;
    }
    Ok(())
}
