//! Paths into a configuration as its preset JSON spells it: field names joined by dots, list
//! indices in brackets (`needs[1].zone_threshold`, `lamps[0].position[1]`,
//! `published.sensing`). A path is read and written on the configuration's JSON
//! ([`serde_json::Value`]); the configuration itself is then read back from the edited JSON,
//! so that every value passes the same checks as a configuration file's.
//!
//! The last field of a path may be one the JSON leaves out, as files leave out a field at
//! its default (`robot.forget_rule`, `robot.forget_after_ticks`): [`FieldPath::absent`]
//! tells, and [`FieldPath::set`] adds it. Whether the configuration has such a field, the
//! read-back decides.

use serde_json::Value;

use crate::error::{SimError, SimErrorKind};

/// One step of a path: a field of a group, or an entry of a list.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Step {
    Field(String),
    Index(usize),
}

/// A parsed path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldPath {
    text: String,
    steps: Vec<Step>,
}

/// What kind of value a path names, from its value in the base configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A whole number (`robot.dwell_ticks`, `timing.cdm_steps_per_tick`).
    Integer,
    /// A real number (`lamps[0].spread`, `needs[1].zone_threshold`).
    Real,
    /// One of a set of names (`robot.wall_turn`, `published.sensing`, `needs[0].zone_channel`).
    Name,
    /// `true` or `false` (`memory[0][2]`).
    Boolean,
    /// A value that is not set (`null`): an optional field, such as a need without a fail
    /// point; what it may be set to is left to the configuration's own checks.
    Unset,
}

fn invalid(msg: String) -> SimError {
    SimError::new(SimErrorKind::Invalid, msg)
}

impl FieldPath {
    /// Parses `text`: `name(.name | [index])*`, each name of ASCII letters, digits and `_`
    /// not starting with a digit.
    ///
    /// # Errors
    /// [`SimErrorKind::Invalid`] naming the path.
    pub fn parse(text: &str) -> Result<Self, SimError> {
        let bad = |why: &str| invalid(format!("bad path `{text}`: {why}"));
        let bytes = text.as_bytes();
        let mut steps = Vec::new();
        let mut i = 0;
        let name = |i: &mut usize| -> Option<String> {
            let start = *i;
            while *i < bytes.len() && (bytes[*i].is_ascii_alphanumeric() || bytes[*i] == b'_') {
                *i += 1;
            }
            let s = text.get(start..*i)?;
            (!s.is_empty() && !s.as_bytes()[0].is_ascii_digit()).then(|| s.to_string())
        };
        steps.push(Step::Field(
            name(&mut i).ok_or_else(|| bad("it must start with a field name"))?,
        ));
        while i < bytes.len() {
            match bytes[i] {
                b'.' => {
                    i += 1;
                    steps.push(Step::Field(
                        name(&mut i).ok_or_else(|| bad("a field name must follow `.`"))?,
                    ));
                }
                b'[' => {
                    i += 1;
                    let start = i;
                    while i < bytes.len() && bytes[i].is_ascii_digit() {
                        i += 1;
                    }
                    let digits = text.get(start..i).unwrap_or("");
                    if digits.is_empty() || bytes.get(i) != Some(&b']') {
                        return Err(bad("a list index is written [0], [1], …"));
                    }
                    let index = digits
                        .parse::<usize>()
                        .map_err(|_| bad("the list index is too large"))?;
                    steps.push(Step::Index(index));
                    i += 1;
                }
                _ => return Err(bad("fields are joined by `.`, list indices written [0]")),
            }
        }
        Ok(FieldPath {
            text: text.to_string(),
            steps,
        })
    }

    /// The path as written.
    pub fn as_str(&self) -> &str {
        &self.text
    }

    /// The path's first `n` steps as text (`needs[1]` of `needs[1].start`).
    fn prefix(&self, n: usize) -> String {
        let mut s = String::new();
        for step in self.steps.iter().take(n) {
            match step {
                Step::Field(f) if s.is_empty() => s.push_str(f),
                Step::Field(f) => {
                    s.push('.');
                    s.push_str(f);
                }
                Step::Index(i) => s.push_str(&format!("[{i}]")),
            }
        }
        s
    }

    /// Why step `n` cannot be taken in `here` (the value the first `n` steps reach).
    fn missing(&self, n: usize, here: &Value) -> SimError {
        let at = self.prefix(n);
        let what = match (&self.steps[n], here) {
            (Step::Field(_), Value::Object(map)) => {
                let fields: Vec<&str> = map.keys().map(String::as_str).collect();
                return self.no_field_at(n, &fields);
            }
            (Step::Index(_), Value::Array(list)) if list.is_empty() => {
                format!("{at} is an empty list")
            }
            (Step::Index(_), Value::Array(list)) if list.len() == 1 => {
                format!("{at} holds 1 entry ({at}[0])")
            }
            (Step::Index(_), Value::Array(list)) => format!(
                "{at} holds {} entries ({at}[0] to {at}[{}])",
                list.len(),
                list.len() - 1
            ),
            (Step::Index(_), Value::Object(_)) => {
                format!("{at} is a group of fields, not a list")
            }
            (Step::Field(_), Value::Array(_)) => {
                format!("{at} is a list: name an entry, {at}[0]")
            }
            (_, _) => format!("{at} is a single value, not a group of fields or a list"),
        };
        invalid(format!("unknown path {}: {what}", self.text))
    }

    /// The error for a path whose last field the group it is in does not have, `fields`
    /// being the group's fields (`unknown path robot.stepp: robot has no field stepp (its
    /// fields: …)`).
    pub fn no_such_field(&self, fields: &[&str]) -> SimError {
        self.no_field_at(self.steps.len() - 1, fields)
    }

    /// The error for step `n`, a field the group the steps before it reach does not have.
    fn no_field_at(&self, n: usize, fields: &[&str]) -> SimError {
        let mut fields = fields.to_vec();
        fields.sort_unstable();
        let f = match &self.steps[n] {
            Step::Field(f) => f.as_str(),
            Step::Index(_) => "?",
        };
        let at = self.prefix(n);
        let what = if at.is_empty() {
            format!(
                "the configuration has no field {f} (its fields: {})",
                fields.join(", ")
            )
        } else {
            format!("{at} has no field {f} (its fields: {})", fields.join(", "))
        };
        invalid(format!("unknown path {}: {what}", self.text))
    }

    /// Whether the path's last step is a field that the group the other steps reach in
    /// `root` leaves out (a field at its default, left out of files).
    pub fn absent(&self, root: &Value) -> bool {
        let Some((Step::Field(last), parents)) = self.steps.split_last() else {
            return false;
        };
        let mut here = root;
        for step in parents {
            let next = match (step, here) {
                (Step::Field(f), Value::Object(map)) => map.get(f),
                (Step::Index(i), Value::Array(list)) => list.get(*i),
                _ => None,
            };
            let Some(next) = next else { return false };
            here = next;
        }
        matches!(here, Value::Object(map) if !map.contains_key(last))
    }

    /// The value the path names in `root`.
    ///
    /// # Errors
    /// [`SimErrorKind::Invalid`]: the path names no value in `root`; the message says what
    /// is there instead.
    pub fn get<'v>(&self, root: &'v Value) -> Result<&'v Value, SimError> {
        let mut here = root;
        for (n, step) in self.steps.iter().enumerate() {
            let next = match (step, here) {
                (Step::Field(f), Value::Object(map)) => map.get(f),
                (Step::Index(i), Value::Array(list)) => list.get(*i),
                _ => None,
            };
            here = next.ok_or_else(|| self.missing(n, here))?;
        }
        Ok(here)
    }

    /// Sets the value the path names in `root`: one that exists (see [`FieldPath::get`]),
    /// or a last field that its group leaves out ([`FieldPath::absent`]), which is added.
    ///
    /// # Errors
    /// As [`FieldPath::get`], for a path that is neither.
    pub fn set(&self, root: &mut Value, value: Value) -> Result<(), SimError> {
        let last = self.steps.len() - 1;
        let mut here = root;
        for (n, step) in self.steps.iter().enumerate() {
            let missing = self.missing(n, here);
            let next = match (step, here) {
                (Step::Field(f), Value::Object(map)) => {
                    if n == last {
                        // The last field is added if its group leaves it out.
                        Some(map.entry(f.as_str()).or_insert(Value::Null))
                    } else {
                        map.get_mut(f)
                    }
                }
                (Step::Index(i), Value::Array(list)) => list.get_mut(*i),
                _ => None,
            };
            here = next.ok_or(missing)?;
        }
        *here = value;
        Ok(())
    }

    /// The kind of value the path names in `root`.
    ///
    /// # Errors
    /// [`SimErrorKind::Invalid`]: the path names no value, or a group of fields or a list
    /// rather than one value.
    pub fn kind(&self, root: &Value) -> Result<Kind, SimError> {
        match self.get(root)? {
            Value::Number(n) if n.is_f64() => Ok(Kind::Real),
            Value::Number(_) => Ok(Kind::Integer),
            Value::String(_) => Ok(Kind::Name),
            Value::Bool(_) => Ok(Kind::Boolean),
            Value::Null => Ok(Kind::Unset),
            Value::Object(map) => {
                let fields: Vec<&str> = map.keys().map(String::as_str).collect();
                Err(invalid(format!(
                    "path {} names a group of fields, not one value: name one of {}",
                    self.text,
                    fields
                        .iter()
                        .map(|f| format!("{}.{f}", self.text))
                        .collect::<Vec<_>>()
                        .join(", ")
                )))
            }
            Value::Array(_) => Err(invalid(format!(
                "path {} names a list, not one value: name an entry, {}[0]",
                self.text, self.text
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;

    fn preset() -> Value {
        serde_json::to_value(Config::homeostasis()).unwrap()
    }

    #[test]
    fn paths_read_and_write_the_preset_json() {
        let mut v = preset();
        for (text, kind) in [
            ("needs[1].zone_threshold", Kind::Real),
            ("lamps[0].spread", Kind::Real),
            ("lamps[1].position[0]", Kind::Real),
            ("robot.dwell_ticks", Kind::Integer),
            ("timing.cdm_steps_per_tick", Kind::Integer),
            ("robot.wall_turn", Kind::Name),
            ("published.sensing", Kind::Name),
            ("memory[0][2]", Kind::Boolean),
            ("needs[0].fail", Kind::Unset),
        ] {
            assert_eq!(
                FieldPath::parse(text).unwrap().kind(&v).unwrap(),
                kind,
                "{text}"
            );
        }
        let p = FieldPath::parse("lamps[1].spread").unwrap();
        p.set(&mut v, Value::from(20.0)).unwrap();
        assert_eq!(p.get(&v).unwrap(), &Value::from(20.0));
        let c: Config = serde_json::from_value(v).unwrap();
        assert_eq!(c.lamps[1].spread, 20.0);
        assert_eq!(p.as_str(), "lamps[1].spread");
    }

    #[test]
    fn a_last_field_left_out_is_absent_and_set_adds_it() {
        let mut v = preset();
        let p = FieldPath::parse("robot.forget_rule").unwrap();
        assert!(p.absent(&v));
        assert!(p.get(&v).is_err());
        p.set(&mut v, Value::from("sought")).unwrap();
        assert!(!p.absent(&v));
        assert_eq!(p.get(&v).unwrap(), &Value::from("sought"));
        // Only a last field of a group that is there.
        for text in [
            "robot.step",
            "faults.light",
            "needs[2].zone_lamp",
            "robot.step.x",
            "lamps[5]",
        ] {
            assert!(!FieldPath::parse(text).unwrap().absent(&v), "{text}");
        }
        let m = FieldPath::parse("faults.light")
            .unwrap()
            .set(&mut v, Value::Null)
            .unwrap_err()
            .to_string();
        assert!(m.contains("the configuration has no field faults"), "{m}");
    }

    #[test]
    fn bad_paths_are_named_with_what_is_there() {
        let v = preset();
        for (text, needle) in [
            (
                "needs[2].start",
                "needs holds 2 entries (needs[0] to needs[1])",
            ),
            (
                "robot.stepp",
                "robot has no field stepp (its fields: dwell_arms,",
            ),
            ("nothing", "the configuration has no field nothing"),
            ("robot[0]", "robot is a group of fields, not a list"),
            ("needs.start", "needs is a list: name an entry, needs[0]"),
            ("robot.step.x", "robot.step is a single value"),
            (
                "robot",
                "names a group of fields, not one value: name one of robot.dwell_arms",
            ),
            (
                "lamps",
                "names a list, not one value: name an entry, lamps[0]",
            ),
        ] {
            let e = FieldPath::parse(text).unwrap().kind(&v).unwrap_err();
            assert_eq!(e.kind(), SimErrorKind::Invalid);
            let m = e.to_string();
            assert!(m.contains(text) && m.contains(needle), "{text}: {m}");
            assert_eq!(m.lines().count(), 1);
        }
        for text in [
            "",
            ".a",
            "a.",
            "a[",
            "a[]",
            "a[x]",
            "a[1",
            "1a",
            "a-b",
            "a..b",
            "a[99999999999999999999999]",
        ] {
            let m = FieldPath::parse(text).unwrap_err().to_string();
            assert!(m.starts_with(&format!("bad path `{text}`")), "{m}");
        }
    }
}
