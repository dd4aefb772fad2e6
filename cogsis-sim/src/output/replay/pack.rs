//! The packing of the page's integer columns: delta-coded, zig-zag LEB128 varints, base64.
//! [`unpack`] decodes as the page's script does, so tests can read a page back.

use crate::error::{SimError, SimErrorKind};

const B64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Standard base64 with padding.
pub fn base64(bytes: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            chunk.get(1).copied().unwrap_or(0),
            chunk.get(2).copied().unwrap_or(0),
        ];
        let n = u32::from(b[0]) << 16 | u32::from(b[1]) << 8 | u32::from(b[2]);
        for (k, shift) in [18, 12, 6, 0].into_iter().enumerate() {
            if k <= chunk.len() {
                out.push(char::from(B64[(n >> shift & 63) as usize]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

fn base64_decode(text: &str) -> Option<Vec<u8>> {
    let mut out = Vec::with_capacity(text.len() / 4 * 3);
    let digits: Vec<u32> = text
        .bytes()
        .filter(|&c| c != b'=')
        .map(|c| B64.iter().position(|&d| d == c).map(|p| p as u32))
        .collect::<Option<_>>()?;
    for chunk in digits.chunks(4) {
        let n = chunk
            .iter()
            .enumerate()
            .fold(0u32, |n, (k, &d)| n | d << (18 - 6 * k));
        for k in 0..chunk.len().saturating_sub(1) {
            out.push((n >> (16 - 8 * k) & 0xff) as u8);
        }
    }
    Some(out)
}

fn varint(out: &mut Vec<u8>, v: i64) {
    let mut z = ((v << 1) ^ (v >> 63)) as u64;
    loop {
        let byte = (z & 0x7f) as u8;
        z >>= 7;
        if z == 0 {
            out.push(byte);
            return;
        }
        out.push(byte | 0x80);
    }
}

fn differences(v: &[i64]) -> Vec<i64> {
    let mut prev = 0;
    v.iter()
        .map(|&x| {
            let d = x - prev;
            prev = x;
            d
        })
        .collect()
}

/// Packs integer columns (all of one length) for the page: per column one byte, the order
/// of differences taken (0, 1 or 2: whichever codes shortest), then its values so
/// differenced, zig-zag mapped, as LEB128 varints; the bytes base64-encoded.
pub fn pack(columns: &[Vec<i64>]) -> String {
    let mut out = Vec::new();
    for col in columns {
        let d1 = differences(col);
        let d2 = differences(&d1);
        let mut best: Option<(u8, Vec<u8>)> = None;
        for (order, values) in [(0u8, col), (1, &d1), (2, &d2)] {
            let mut bytes = Vec::with_capacity(values.len());
            for &v in values.iter() {
                varint(&mut bytes, v);
            }
            if best.as_ref().is_none_or(|(_, b)| bytes.len() < b.len()) {
                best = Some((order, bytes));
            }
        }
        if let Some((order, bytes)) = best {
            out.push(order);
            out.extend(bytes);
        }
    }
    base64(&out)
}

/// Unpacks `columns` columns of `n` values each from [`pack`]'s text (as the page does).
///
/// # Errors
/// [`SimErrorKind::Invalid`] for text that is not such a packing.
pub fn unpack(text: &str, n: usize, columns: usize) -> Result<Vec<Vec<i64>>, SimError> {
    let bad = || SimError::new(SimErrorKind::Invalid, "not a packed replay column set");
    let bytes = base64_decode(text).ok_or_else(bad)?;
    let mut p = 0;
    let mut out = Vec::with_capacity(columns);
    for _ in 0..columns {
        let order = *bytes.get(p).ok_or_else(bad)?;
        p += 1;
        let mut col = Vec::with_capacity(n);
        for _ in 0..n {
            let mut z = 0u64;
            let mut shift = 0;
            loop {
                let b = *bytes.get(p).ok_or_else(bad)?;
                p += 1;
                z |= u64::from(b & 0x7f).checked_shl(shift).ok_or_else(bad)?;
                shift += 7;
                if b & 0x80 == 0 {
                    break;
                }
            }
            col.push((z >> 1) as i64 ^ -((z & 1) as i64));
        }
        for _ in 0..order {
            let mut sum = 0i64;
            for v in &mut col {
                sum += *v;
                *v = sum;
            }
        }
        out.push(col);
    }
    if p == bytes.len() {
        Ok(out)
    } else {
        Err(bad())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_and_packing_round_trip() {
        assert_eq!(base64(b""), "");
        assert_eq!(base64(b"f"), "Zg==");
        assert_eq!(base64(b"fo"), "Zm8=");
        assert_eq!(base64(b"foo"), "Zm9v");
        assert_eq!(base64(b"foobar"), "Zm9vYmFy");
        let cols = vec![
            vec![0, 450, 900, 1350, 1800],
            vec![i64::from(i32::MIN), i64::from(i32::MAX), 0, -1, 1],
            vec![5, 5, 5, 5, 5],
        ];
        let text = pack(&cols);
        assert_eq!(unpack(&text, 5, 3).unwrap(), cols);
        assert!(unpack(&text, 5, 4).is_err());
        assert!(unpack("!!", 1, 1).is_err());
        // An evenly spaced column codes as second differences: one byte a value.
        let even: Vec<i64> = (0..1000).map(|k| k * 450).collect();
        assert!(base64_decode(&pack(&[even])).unwrap().len() < 1010);
    }
}
