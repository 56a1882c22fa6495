//! Reading a text file a user names (system file, metamodel file) without trusting it: only a
//! regular file is opened (a device such as `/dev/zero` or a FIFO would never end or never
//! open), and no more than a size limit is ever read, whatever the file claims.

use std::io::Read;
use std::path::Path;

/// Why a named file was not read. The message says what was wrong and, for a size, the limit.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputFileError(pub String);

impl std::fmt::Display for InputFileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// The UTF-8 text of the regular file at `path`, refused if it holds more than `limit` bytes.
/// At most `limit + 1` bytes are read, so a file that grows while it is read is bounded too.
pub fn read_bounded_text(path: &Path, limit: u64) -> Result<String, InputFileError> {
    // The type is checked before opening: opening a FIFO blocks until a writer comes.
    let metadata = std::fs::metadata(path).map_err(|e| InputFileError(e.to_string()))?;
    if !metadata.is_file() {
        return Err(InputFileError(format!(
            "it is not a regular file (a {}; allowed: a regular file)",
            if metadata.is_dir() {
                "directory"
            } else {
                "device, FIFO or socket"
            }
        )));
    }
    let too_large = |size: String| {
        InputFileError(format!(
            "its size {size} bytes is outside the allowed range [0, {limit}] bytes"
        ))
    };
    if metadata.len() > limit {
        return Err(too_large(metadata.len().to_string()));
    }
    let file = std::fs::File::open(path).map_err(|e| InputFileError(e.to_string()))?;
    let mut bytes = Vec::with_capacity(metadata.len() as usize);
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| InputFileError(e.to_string()))?;
    if bytes.len() as u64 > limit {
        return Err(too_large(format!("more than {limit}")));
    }
    String::from_utf8(bytes).map_err(|e| {
        InputFileError(format!(
            "it is not UTF-8 text (byte {} is not)",
            e.utf8_error().valid_up_to()
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_and_directories_are_refused_without_reading() {
        let message = read_bounded_text(Path::new("/dev/zero"), 1024)
            .unwrap_err()
            .to_string();
        assert!(message.contains("not a regular file"), "{message}");
        let message = read_bounded_text(Path::new("/"), 1024)
            .unwrap_err()
            .to_string();
        assert!(message.contains("directory"), "{message}");
    }

    #[test]
    fn a_file_over_the_limit_is_refused_naming_the_limit() {
        let dir = std::env::temp_dir().join(format!("towsim-input-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("big.toml");
        std::fs::write(&path, vec![b'#'; 2000]).unwrap();
        let message = read_bounded_text(&path, 1000).unwrap_err().to_string();
        assert!(
            message.contains("2000 bytes") && message.contains("[0, 1000]"),
            "{message}"
        );
        assert_eq!(read_bounded_text(&path, 2000).unwrap().len(), 2000);
        std::fs::write(&path, [b'a', 0xff, b'b']).unwrap();
        let message = read_bounded_text(&path, 10).unwrap_err().to_string();
        assert!(message.contains("byte 1"), "{message}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
