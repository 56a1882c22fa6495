//! A content digest for files and serialized states: FNV-1a, 64 bits (not cryptographic; it
//! tells a changed or corrupted byte sequence from the one expected).

/// FNV-1a 64-bit hash of `bytes` (the generic FMI layer's, whose FMU states it checks too).
pub use fmi_layer::digest::fnv1a;
