//! The byte format of a serialized FMU state.
//!
//! ```text
//! magic "FLIGHTFMU-STATE\0" | format version u32 | model identifier | GUID |
//! payload length u64 | payload | FNV-1a-64 checksum of everything before it
//! ```
//! Strings are a u32 length and UTF-8 bytes; numbers little-endian. A blob that is cut,
//! corrupted, of another format version or of another model is refused with the reason.

use super::description::fnv1a64;

const MAGIC: &[u8; 16] = b"FLIGHTFMU-STATE\0";
const FORMAT_VERSION: u32 = 2;
const CHECKSUM_SEED: u64 = 0xcbf2_9ce4_8422_2325;

#[derive(Default)]
pub struct Writer {
    bytes: Vec<u8>,
}

impl Writer {
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }
    pub fn u32(&mut self, v: u32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    pub fn i32(&mut self, v: i32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f64(&mut self, v: f64) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f64s(&mut self, values: &[f64]) {
        self.u32(values.len() as u32);
        values.iter().for_each(|&v| self.f64(v));
    }
    pub fn bool(&mut self, v: bool) {
        self.u8(v as u8);
    }
    pub fn bytes(&mut self, v: &[u8]) {
        self.u32(v.len() as u32);
        self.bytes.extend_from_slice(v);
    }
    pub fn str(&mut self, v: &str) {
        self.bytes(v.as_bytes());
    }
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }
}

pub struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.bytes.len() < n {
            return Err("the state ends early".into());
        }
        let (head, tail) = self.bytes.split_at(n);
        self.bytes = tail;
        Ok(head)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        Ok(self.take(N)?.try_into().expect("take returns N bytes"))
    }
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    pub fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    /// Exactly `n` numbers, as [`Writer::f64s`] wrote them.
    pub fn f64s(&mut self, n: usize) -> Result<Vec<f64>, String> {
        let count = self.u32()? as usize;
        if count != n {
            return Err(format!(
                "the state holds {count} numbers where {n} were expected"
            ));
        }
        (0..n).map(|_| self.f64()).collect()
    }
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("invalid Boolean byte {b}")),
        }
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.u32()? as usize;
        self.take(n)
    }
    pub fn str(&mut self) -> Result<&'a str, String> {
        std::str::from_utf8(self.bytes()?)
            .map_err(|_| "a string in the state is not UTF-8".to_string())
    }
    pub fn is_empty(&self) -> bool {
        self.bytes.is_empty()
    }
}

/// Wraps `payload` in the envelope.
pub fn seal(identifier: &str, guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut w = Writer::default();
    w.bytes.extend_from_slice(MAGIC);
    w.u32(FORMAT_VERSION);
    w.str(identifier);
    w.str(guid);
    w.u64(payload.len() as u64);
    w.bytes.extend_from_slice(payload);
    let checksum = fnv1a64(&w.bytes, CHECKSUM_SEED);
    w.u64(checksum);
    w.into_bytes()
}

/// Checks the envelope and returns the payload.
pub fn open<'a>(identifier: &str, guid: &str, blob: &'a [u8]) -> Result<&'a [u8], String> {
    if blob.len() < MAGIC.len() + 8 || &blob[..MAGIC.len()] != MAGIC {
        return Err("not a serialized flightfmu FMU state".into());
    }
    let (body, checksum) = blob.split_at(blob.len() - 8);
    let mut r = Reader::new(&body[MAGIC.len()..]);
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "state format version {version}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let their_identifier = r.str()?;
    let their_guid = r.str()?;
    if their_identifier != identifier || their_guid != guid {
        return Err(format!(
            "the state belongs to model {their_identifier} {their_guid}, not to {identifier} {guid}"
        ));
    }
    let length = r.u64()? as usize;
    let payload = r.take(length)?;
    if !r.is_empty() {
        return Err("the state has trailing bytes".into());
    }
    let expected = u64::from_le_bytes(checksum.try_into().expect("8 bytes"));
    if fnv1a64(body, CHECKSUM_SEED) != expected {
        return Err("the state's checksum does not match: it is corrupted".into());
    }
    Ok(payload)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sealed_payload_opens_unchanged() {
        let blob = seal("M", "{g}", b"payload");
        assert_eq!(open("M", "{g}", &blob).unwrap(), b"payload");
    }

    #[test]
    fn every_flipped_bit_is_detected() {
        let blob = seal("M", "{g}", b"some payload bytes");
        for i in 0..blob.len() * 8 {
            let mut bad = blob.clone();
            bad[i / 8] ^= 1 << (i % 8);
            assert!(
                open("M", "{g}", &bad).is_err(),
                "bit {i} flipped was accepted"
            );
        }
    }

    #[test]
    fn a_truncated_state_is_refused_at_every_length() {
        let blob = seal("M", "{g}", b"some payload bytes");
        for n in 0..blob.len() {
            assert!(open("M", "{g}", &blob[..n]).is_err());
        }
    }

    #[test]
    fn another_models_state_is_refused() {
        let blob = seal("Other", "{g}", b"x");
        let err = open("M", "{g}", &blob).unwrap_err();
        assert!(err.contains("Other"), "{err}");
        assert!(open("M", "{h}", &seal("M", "{g}", b"x")).is_err());
    }
}
