//! Reading JSON with the path of a bad value in the error: `robot.wall_turn: unknown
//! variant `bogus`, expected `reflect` or `face_away` (line 1, column 929)`, list entries in
//! brackets as the sweep's paths spell them (`needs[1].zone_threshold`,
//! `lamps[0].position[1]`).

use core::fmt;

use serde::de::DeserializeOwned;
use serde_json::Value;

/// Why JSON could not be read as a value: where (the path of the bad value, empty for the
/// whole value) and what is wrong (with the line and column, where there is text).
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct JsonError {
    path: String,
    what: String,
}

impl JsonError {
    fn new(path: String, e: &serde_json::Error) -> Self {
        let text = e.to_string();
        // serde_json ends a message read from text with ` at line L column C`.
        let what = if e.line() == 0 {
            text
        } else {
            let suffix = format!(" at line {} column {}", e.line(), e.column());
            format!(
                "{} (line {}, column {})",
                text.strip_suffix(&suffix).unwrap_or(&text),
                e.line(),
                e.column()
            )
        };
        JsonError { path, what }
    }

    fn from_tracked(e: &serde_path_to_error::Error<serde_json::Error>) -> Self {
        use serde_path_to_error::Segment;
        let mut path = String::new();
        for segment in e.path() {
            match segment {
                Segment::Seq { index } => path.push_str(&format!("[{index}]")),
                Segment::Map { key } | Segment::Enum { variant: key } => {
                    if !path.is_empty() {
                        path.push('.');
                    }
                    path.push_str(key);
                }
                // A key that is not a string, as where the text breaks off inside an
                // object: the path stops at the object.
                Segment::Unknown => break,
            }
        }
        JsonError::new(path, e.inner())
    }

    /// The path of the bad value (`needs[1].zone_threshold`; empty for the whole value).
    pub(crate) fn path(&self) -> &str {
        &self.path
    }

    /// What is wrong there.
    pub(crate) fn what(&self) -> &str {
        &self.what
    }
}

impl fmt::Display for JsonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.path.is_empty() {
            f.write_str(&self.what)
        } else {
            write!(f, "{}: {}", self.path, self.what)
        }
    }
}

/// Parses `text` as a `T`.
///
/// # Errors
/// The path of the bad value, what is wrong, and its line and column.
pub(crate) fn from_str<T: DeserializeOwned>(text: &str) -> Result<T, JsonError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let t = serde_path_to_error::deserialize(&mut de).map_err(|e| JsonError::from_tracked(&e))?;
    // Characters after the value are refused, as `serde_json::from_str` refuses them.
    de.end().map_err(|e| JsonError::new(String::new(), &e))?;
    Ok(t)
}

/// Reads `value` as a `T`.
///
/// # Errors
/// As [`from_str`], without a line and column (a [`Value`] has none).
pub(crate) fn from_value<T: DeserializeOwned>(value: Value) -> Result<T, JsonError> {
    serde_path_to_error::deserialize(value).map_err(|e| JsonError::from_tracked(&e))
}
