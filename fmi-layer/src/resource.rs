//! The `fmuResourceLocation` URI of fmi2Instantiate as a directory path.
//!
//! FMI 2.0 gives the resources as a `file` URI (RFC 8089), and importers write it in every
//! legal form: `file:///abs/path`, `file:/abs/path`, `file://localhost/abs/path`, with
//! percent-encoded characters. The `url` crate would pull in the whole IDNA/ICU stack for
//! this one scheme, so the few forms are matched here and only the percent-decoding is
//! borrowed (`percent-encoding`).

use percent_encoding::percent_decode_str;
use std::path::PathBuf;

/// Why a resource location is not usable.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ResourceLocationError {
    pub location: String,
    pub reason: &'static str,
}

impl std::fmt::Display for ResourceLocationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "fmuResourceLocation = '{}' is not usable: {} (allowed: file:///path, file:/path, \
             file://localhost/path, percent-encoded)",
            self.location, self.reason
        )
    }
}

/// The directory named by `location`.
///
/// A string without a scheme is taken as a plain path, as some importers pass one.
pub fn resource_directory(location: &str) -> Result<PathBuf, ResourceLocationError> {
    let error = |reason| ResourceLocationError {
        location: location.to_string(),
        reason,
    };
    let Some((scheme, rest)) = location.split_once(':').filter(|(s, _)| is_scheme(s)) else {
        if location.is_empty() {
            return Err(error("empty"));
        }
        return Ok(PathBuf::from(location));
    };
    if !scheme.eq_ignore_ascii_case("file") {
        return Err(error("only the file scheme is supported"));
    }
    let encoded_path = if let Some(authority_and_path) = rest.strip_prefix("//") {
        let (host, path) = match authority_and_path.find('/') {
            Some(i) => authority_and_path.split_at(i),
            None => (authority_and_path, ""),
        };
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(error("the host is not this machine"));
        }
        path
    } else {
        rest
    };
    if !encoded_path.starts_with('/') {
        return Err(error("the path is not absolute"));
    }
    // Query and fragment are not part of the path.
    let encoded_path = encoded_path
        .split(['?', '#'])
        .next()
        .unwrap_or(encoded_path);
    let decoded = percent_decode_str(encoded_path)
        .decode_utf8()
        .map_err(|_| error("the percent-decoded path is not UTF-8"))?;
    Ok(PathBuf::from(windows_drive_path(&decoded)))
}

/// RFC 3986 scheme: a letter, then letters, digits, `+`, `-`, `.`; two characters at least, so
/// that a Windows drive letter (`C:`) is not taken for one.
fn is_scheme(s: &str) -> bool {
    let mut chars = s.chars();
    s.len() > 1
        && chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || matches!(c, '+' | '-' | '.'))
}

/// `/C:/dir` is `C:/dir` on Windows.
fn windows_drive_path(path: &str) -> String {
    let bytes = path.as_bytes();
    if cfg!(windows) && bytes.len() >= 3 && bytes[2] == b':' && bytes[1].is_ascii_alphabetic() {
        path[1..].to_string()
    } else {
        path.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_legal_file_uri_form_gives_the_same_directory() {
        let expected = PathBuf::from("/tmp/fmu x/resources");
        for uri in [
            "file:///tmp/fmu%20x/resources",
            "file:/tmp/fmu%20x/resources",
            "file://localhost/tmp/fmu%20x/resources",
            "FILE:///tmp/fmu%20x/resources",
            "file:///tmp/fmu x/resources",
            "/tmp/fmu x/resources",
        ] {
            assert_eq!(resource_directory(uri), Ok(expected.clone()), "{uri}");
        }
    }

    #[test]
    fn trailing_slash_and_encoded_unicode_are_kept() {
        assert_eq!(
            resource_directory("file:///tmp/r%C3%A9s/"),
            Ok(PathBuf::from("/tmp/rés/"))
        );
    }

    #[test]
    fn remote_hosts_other_schemes_and_relative_paths_are_rejected() {
        assert!(resource_directory("file://server/share/resources").is_err());
        assert!(resource_directory("http://example.com/resources").is_err());
        assert!(resource_directory("file:relative/resources").is_err());
        assert!(resource_directory("").is_err());
        let message = resource_directory("http://x/").unwrap_err().to_string();
        assert!(message.contains("http://x/") && message.contains("file:///"));
    }
}
