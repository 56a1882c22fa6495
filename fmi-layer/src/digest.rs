//! FNV-1a, 64 and 128 bits: the checksum of serialized FMU states and the hash that makes a
//! modelDescription's guid (not cryptographic; it tells a changed byte sequence from the one
//! expected, and std's hasher is not stable across Rust releases).

/// FNV-1a 64-bit hash of `bytes`.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for &byte in bytes {
        hash ^= byte as u64;
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    hash
}

/// A file that carries its own hash: `write` with an empty guid, hashed ([`guid_of`]), then
/// written again with that guid; the guid and the file.
pub fn signed(write: impl Fn(&str) -> std::io::Result<String>) -> (String, String) {
    let unsigned = write("").expect("writing XML to memory cannot fail");
    let guid = guid_of(&unsigned);
    let signed = write(&guid).expect("writing XML to memory cannot fail");
    (guid, signed)
}

/// FNV-1a 128-bit hash of `text`, written as a guid, `{8-4-4-4-12}` hex digits. (The `fnv`
/// crate has only the 64-bit variant.)
pub fn guid_of(text: &str) -> String {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013b;
    let h = text
        .bytes()
        .fold(OFFSET, |h, b| (h ^ b as u128).wrapping_mul(PRIME));
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_matches_the_published_test_vectors() {
        // The FNV reference test vectors for FNV-1a 64: the empty string is the offset basis.
        assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a(b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn guid_is_deterministic_and_depends_on_content() {
        assert_eq!(guid_of("abc"), guid_of("abc"));
        assert_ne!(guid_of("abc"), guid_of("abd"));
        assert_eq!(guid_of("").len(), 38);
    }
}
