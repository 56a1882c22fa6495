//! The system file (TOML): reading it, writing it, and its errors, each located by line and key.

use super::{TowedSystem, bounds};
use crate::text_location::in_toml::{key_at_offset, line_of_key};
use crate::text_location::line_of_offset;
use std::fmt;
use std::path::Path;

/// A bad system file or a bad value in one.
#[derive(Debug, Clone, PartialEq)]
pub enum SystemError {
    /// The file could not be read.
    Unreadable { file: String, reason: String },
    /// The text is not valid TOML or does not have the expected structure.
    Syntax {
        file: String,
        line: Option<usize>,
        /// The key path where the problem is, when the document parses as TOML.
        key: Option<String>,
        reason: String,
    },
    /// A value is outside its allowed range.
    OutOfRange {
        file: String,
        line: Option<usize>,
        key: String,
        value: f64,
        allowed: String,
    },
}

impl fmt::Display for SystemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let at = |file: &str, line: &Option<usize>| match line {
            Some(l) => format!("{file}:{l}"),
            None => file.to_string(),
        };
        match self {
            SystemError::Unreadable { file, reason } => {
                write!(f, "cannot read system file {file}: {reason}")
            }
            SystemError::Syntax {
                file,
                line,
                key: Some(key),
                reason,
            } => {
                write!(f, "invalid system file {}: {key}: {reason}", at(file, line))
            }
            SystemError::Syntax {
                file,
                line,
                key: None,
                reason,
            } => {
                write!(f, "invalid system file {}: {reason}", at(file, line))
            }
            SystemError::OutOfRange {
                file,
                line,
                key,
                value,
                allowed,
            } => write!(
                f,
                "invalid system file {}: {key} = {} is outside the allowed range {allowed}",
                at(file, line),
                crate::error::shown(*value)
            ),
        }
    }
}

impl std::error::Error for SystemError {}

impl TowedSystem {
    /// Reads and validates a system file.
    pub fn from_file(path: &Path) -> Result<TowedSystem, SystemError> {
        let file = path.display().to_string();
        let text =
            crate::input_file::read_bounded_text(path, bounds::MAX_FILE_BYTES).map_err(|e| {
                SystemError::Unreadable {
                    file: file.clone(),
                    reason: e.to_string(),
                }
            })?;
        Self::from_toml_str(&text, &file)
    }

    /// Parses and validates a system description; `file` names it in error messages.
    pub fn from_toml_str(text: &str, file: &str) -> Result<TowedSystem, SystemError> {
        let system: TowedSystem = toml::from_str(text).map_err(|e| SystemError::Syntax {
            file: file.to_string(),
            line: e.span().map(|s| line_of_offset(text, s.start)),
            key: e.span().and_then(|s| key_at_offset(text, s.start)),
            reason: e.message().to_string(),
        })?;
        system.check_array_line(file, line_of_key(text, "array_line"))?;
        if let Some(c) = system
            .checks()
            .into_iter()
            .find(|c| !c.range.holds(c.value))
        {
            return Err(SystemError::OutOfRange {
                file: file.to_string(),
                line: line_of_key(text, &c.key),
                key: c.key,
                value: c.value,
                allowed: c.range.describe(),
            });
        }
        Ok(system)
    }

    /// Writes the system as TOML (the same format the loader reads).
    pub fn to_toml_string(&self) -> String {
        toml::to_string_pretty(self).expect("a towed system always serialises")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_value_names_key_line_and_range() {
        let mut text = TowedSystem::default_system().to_toml_string();
        text = text.replace(
            "normal_drag_coefficient = 0.05",
            "normal_drag_coefficient = -0.05",
        );
        let err = TowedSystem::from_toml_str(&text, "bad.toml").unwrap_err();
        let expected_line = text.lines().position(|l| l.contains("-0.05")).unwrap() + 1;
        match &err {
            SystemError::OutOfRange {
                key, line, value, ..
            } => {
                assert_eq!(key, "cable.normal_drag_coefficient");
                assert_eq!(*line, Some(expected_line));
                assert_eq!(*value, -0.05);
            }
            other => panic!("unexpected {other:?}"),
        }
        let message = err.to_string();
        assert!(
            message.contains("bad.toml:") && message.contains("[0, 10]"),
            "{message}"
        );
    }

    #[test]
    fn bad_value_in_trailing_line_array_is_located() {
        let text = TowedSystem::default_system().to_toml_string();
        let text = text.replacen("length = 91.44", "length = -3.0", 1);
        let err = TowedSystem::from_toml_str(&text, "bad.toml").unwrap_err();
        let expected_line = text
            .lines()
            .position(|l| l.contains("length = -3.0"))
            .unwrap()
            + 1;
        match err {
            SystemError::OutOfRange { key, line, .. } => {
                assert_eq!(key, "trailing[0].length");
                assert_eq!(line, Some(expected_line));
            }
            other => panic!("unexpected {other:?}"),
        }
    }

    #[test]
    fn array_line_names_the_array_and_a_line_that_does_not_exist_is_refused() {
        let system = TowedSystem::default_system();
        assert_eq!(system.array_index(), Some(1), "the default system's array");
        let named = format!("array_line = \"drogue\"\n{}", system.to_toml_string());
        let drogue = TowedSystem::from_toml_str(&named, "drogue.toml").unwrap();
        assert_eq!(drogue.array_index(), Some(2));
        assert!(drogue.to_toml_string().contains("array_line = \"drogue\""));
        let bad = format!("array_line = \"hydrophones\"\n{}", system.to_toml_string());
        let err = TowedSystem::from_toml_str(&bad, "bad.toml").unwrap_err();
        let message = err.to_string();
        assert!(
            message.contains("bad.toml:1: array_line:")
                && message.contains("\"hydrophones\"")
                && message.contains("\"tether\", \"array\", \"drogue\""),
            "{message}"
        );
        let mut built = system.clone();
        built.array_line = Some("hydrophones".into());
        assert!(built.validate().is_err());
        built.trailing.clear();
        built.array_line = None;
        assert_eq!(built.array_index(), None, "no trailing lines, no array");
    }

    #[test]
    fn unknown_key_is_a_syntax_error_with_line() {
        let text = "description = \"x\"\n[water]\ndensity = 1025.0\ncolour = 3\n";
        let err = TowedSystem::from_toml_str(text, "bad.toml").unwrap_err();
        match err {
            SystemError::Syntax { line, reason, .. } => {
                assert_eq!(line, Some(4), "{reason}");
                assert!(reason.contains("colour"), "{reason}");
            }
            other => panic!("unexpected {other:?}"),
        }
    }

    #[test]
    fn wrong_type_names_the_key_and_its_line() {
        let text = TowedSystem::default_system().to_toml_string();
        let line = text
            .lines()
            .position(|l| l.starts_with("length ="))
            .unwrap();
        let mut lines: Vec<&str> = text.lines().collect();
        lines[line] = "length = \"long\"";
        let bad = lines.join("\n");
        let err = TowedSystem::from_toml_str(&bad, "bad.toml").unwrap_err();
        match &err {
            SystemError::Syntax { line: l, key, .. } => {
                assert_eq!(*l, Some(line + 1));
                assert_eq!(key.as_deref(), Some("ship.length"));
            }
            other => panic!("unexpected {other:?}"),
        }
        assert!(
            err.to_string()
                .contains(&format!("bad.toml:{}: ship.length:", line + 1)),
            "{err}"
        );
    }
}
