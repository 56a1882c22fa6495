//! The importer's logger as an instance sees it: a sink for messages and FMI's debug-logging
//! categories, switched by fmi2SetDebugLogging (FMI 2.0 Sec. 2.1.5) or fmi3SetDebugLogging.

use crate::{LogCategory, Standard, Status};

/// Receives each log message: status, category name, message.
pub type LogSink = Box<dyn Fn(Status, &str, &str) + Send>;

/// An instance's logger and the categories it lets through.
pub struct Logger {
    sink: Option<LogSink>,
    /// Enabled log categories, by [`LogCategory`] index.
    enabled: [bool; 6],
    /// The standard whose functions the messages name.
    standard: Standard,
}

impl std::fmt::Debug for Logger {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Logger")
            .field("sink", &self.sink.is_some())
            .field("enabled", &self.enabled)
            .finish()
    }
}

impl Logger {
    /// A logger over `sink`: the status categories on, the debug ones (events, solver) on when
    /// `debug_logging` (the `loggingOn` of instantiation).
    pub fn new(sink: Option<LogSink>, debug_logging: bool) -> Logger {
        Logger {
            sink,
            enabled: [true, true, true, debug_logging, debug_logging, false],
            standard: Standard::Fmi2,
        }
    }

    /// This logger for an instance the C functions of `standard` drive (FMI 2.0 unless said).
    pub fn for_standard(mut self, standard: Standard) -> Logger {
        self.standard = standard;
        self
    }

    /// Whether a message under `category` would reach the sink (so that a message is only
    /// formatted when it will be read).
    pub fn logs(&self, category: LogCategory) -> bool {
        self.sink.is_some()
            && (self.enabled[category as usize] || self.enabled[LogCategory::All as usize])
    }

    /// Logs `message` under `category` if that category (or logAll) is enabled.
    pub fn log(&self, status: Status, category: LogCategory, message: &str) {
        if let (true, Some(sink)) = (self.logs(category), &self.sink) {
            sink(status, category.name(), message);
        }
    }

    /// Logs `message` as an error and returns [`Status::Error`].
    pub fn error(&self, message: &str) -> Status {
        self.log(Status::Error, LogCategory::StatusError, message);
        Status::Error
    }

    /// Logs `message` as a warning and returns [`Status::Warning`].
    pub fn warning(&self, message: &str) -> Status {
        self.log(Status::Warning, LogCategory::StatusWarning, message);
        Status::Warning
    }

    /// fmi2SetDebugLogging (FMI 2.0 Sec. 2.1.5) or fmi3SetDebugLogging. With no categories, every category goes on or
    /// off. With categories and `logging_on`, exactly the named ones are on afterwards (the
    /// status categories too: an importer that names only `logEvents` gets only those); with
    /// categories and not `logging_on`, the named ones go off and the others stay as they were.
    /// Names that are not categories are skipped with a warning that names them, given before
    /// the known ones are applied (so that switching `logStatusWarning` off in the same call
    /// cannot hide it); the known ones still take effect, and a call naming none changes
    /// nothing.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Status {
        if categories.is_empty() {
            self.enabled = [logging_on; 6];
            return Status::Ok;
        }
        let unknown: Vec<&str> = categories
            .iter()
            .copied()
            .filter(|name| LogCategory::from_name(name).is_none())
            .collect();
        let status = if unknown.is_empty() {
            Status::Ok
        } else {
            let allowed: Vec<&str> = LogCategory::ALL.iter().map(|c| c.name()).collect();
            self.warning(&format!(
                "{}: unknown log categor{} {} skipped (allowed: {}); the others are applied",
                self.standard.function("SetDebugLogging"),
                if unknown.len() == 1 { "y" } else { "ies" },
                unknown
                    .iter()
                    .map(|name| format!("'{name}'"))
                    .collect::<Vec<_>>()
                    .join(", "),
                allowed.join(", ")
            ))
        };
        let known: Vec<LogCategory> = categories
            .iter()
            .filter_map(|name| LogCategory::from_name(name))
            .collect();
        // Only unknown names change nothing: a misspelt category must not silence the rest.
        if logging_on && !known.is_empty() {
            self.enabled = [false; 6];
        }
        for category in known {
            self.enabled[category as usize] = logging_on;
        }
        status
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    type Messages = Arc<Mutex<Vec<(Status, String, String)>>>;

    /// A logger whose messages are collected, with `loggingOn` = `debug`.
    fn logger(debug: bool) -> (Logger, Messages) {
        let messages: Messages = Arc::default();
        let sink = messages.clone();
        let sink: LogSink = Box::new(move |status, category, message| {
            let message = (status, category.to_string(), message.to_string());
            sink.lock().unwrap().push(message);
        });
        (Logger::new(Some(sink), debug), messages)
    }

    /// The categories `logger` lets through, one probe message each.
    fn categories_logged(logger: &Logger, messages: &Messages) -> Vec<String> {
        messages.lock().unwrap().clear();
        for category in LogCategory::ALL {
            logger.log(Status::Ok, category, "probe");
        }
        let logged = messages
            .lock()
            .unwrap()
            .iter()
            .map(|m| m.1.clone())
            .collect();
        messages.lock().unwrap().clear();
        logged
    }

    #[test]
    fn debug_categories_follow_logging_on_and_set_debug_logging() {
        let (mut logger, messages) = logger(false);
        logger.log(Status::Ok, LogCategory::Events, "hidden");
        assert!(messages.lock().unwrap().is_empty());
        assert_eq!(logger.set_debug_logging(true, &["logEvents"]), Status::Ok);
        assert_eq!(categories_logged(&logger, &messages), ["logEvents"]);
        assert_eq!(logger.set_debug_logging(false, &[]), Status::Ok);
        assert!(categories_logged(&logger, &messages).is_empty());
    }

    #[test]
    fn debug_logging_on_for_named_categories_lets_only_those_through() {
        // FMI 2.0 Sec. 2.1.5: "only debug messages according to the categories argument shall
        // be output".
        let (mut logger, messages) = logger(true);
        assert!(categories_logged(&logger, &messages).contains(&"logSolver".to_string()));
        assert_eq!(logger.set_debug_logging(true, &["logEvents"]), Status::Ok);
        assert_eq!(categories_logged(&logger, &messages), ["logEvents"]);
        let both = ["logSolver", "logStatusError"];
        assert_eq!(logger.set_debug_logging(true, &both), Status::Ok);
        assert_eq!(
            categories_logged(&logger, &messages),
            ["logStatusError", "logSolver"]
        );
        // Off for named categories: those go off, the others stay.
        assert_eq!(logger.set_debug_logging(false, &["logSolver"]), Status::Ok);
        assert_eq!(categories_logged(&logger, &messages), ["logStatusError"]);
        assert_eq!(logger.set_debug_logging(true, &["logAll"]), Status::Ok);
        assert_eq!(categories_logged(&logger, &messages).len(), 6);
    }

    #[test]
    fn an_unknown_category_is_named_in_a_warning_and_the_known_ones_still_apply() {
        // fmi2SetDebugLogging(fmi2False, {"logStatusError", "<unknown>"}) once returned
        // fmi2Error with no message and left logStatusError as it was.
        let (mut logger, messages) = logger(false);
        let named = ["logStatusError", "<unknown>"];
        assert_eq!(logger.set_debug_logging(false, &named), Status::Warning);
        let all = messages.lock().unwrap().clone();
        assert_eq!(all.len(), 1, "{all:?}");
        let (status, category, message) = &all[0];
        assert_eq!(
            (*status, category.as_str()),
            (Status::Warning, "logStatusWarning")
        );
        assert!(message.contains("'<unknown>'"), "{message}");
        assert!(
            message.contains("logStatusError, logStatusFatal"),
            "{message}"
        );
        let logged = categories_logged(&logger, &messages);
        assert!(!logged.contains(&"logStatusError".to_string()));
        // A call naming only unknown categories changes nothing.
        assert_eq!(
            logger.set_debug_logging(true, &["logEvent"]),
            Status::Warning
        );
        assert_eq!(categories_logged(&logger, &messages), logged);
    }
}
