//! A sweep's plan: the base configuration with its `--set` values, the varied fields with
//! their values (`--vary`), and the configuration of every cell.
//!
//! `--vary PATH=LO:HI:STEPS` gives STEPS values from LO to HI inclusive, evenly spaced (a
//! whole-number field needs whole steps); `--vary PATH=a,b,c` lists the values (names for a
//! field of names, such as `robot.wall_turn=reflect,face_away`; numbers for a numeric field,
//! such as `timing.cdm_steps_per_tick=1,2,5,10`; `null` for an optional field left unset).
//! A `--vary` whose PATH starts with `+` moves with the `--vary` before it, value i with value
//! i (`--vary timing.cdm_steps_per_tick=1,2,5 --vary +timing.cdm_step=0.45,0.225,0.09` keeps
//! the control tick at 0.45 s): the two make one dimension of the grid. `--set PATH=VALUE`
//! fixes one field for every cell. Cells are numbered with the first dimension outermost:
//! with `--vary a=… --vary b=…`, cell `i · |b| + j` takes a's value i and b's value j.
//!
//! A field the base configuration's JSON leaves out at its default (`robot.forget_rule`,
//! `robot.forget_after_ticks`) is set and varied like the others: its kind is the first of
//! real number, whole number, `true`/`false` whose value reading the configuration back
//! takes, else a name; a field the configuration does not have is an unknown path.

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::config::{Config, json, num};
use crate::error::{SimError, SimErrorKind};
use crate::experiments::sweep::path::{FieldPath, Kind};

/// The most cells a sweep may have.
pub const MAX_CELLS: usize = 100_000;

/// One varied field and its values, in `sweep.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    /// The field's path (`needs[1].zone_threshold`).
    pub path: String,
    /// Its values, in cell order.
    pub values: Vec<Value>,
    /// Whether it moves with the axis before it (`--vary +PATH=…`), value i with value i.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub linked: bool,
}

/// The dimensions of a grid: each axis with the linked axes after it.
pub fn dimensions(axes: &[Axis]) -> Vec<&[Axis]> {
    let mut out = Vec::new();
    let mut start = 0;
    for i in 1..=axes.len() {
        if i == axes.len() || !axes[i].linked {
            if let Some(d) = axes.get(start..i) {
                out.push(d);
            }
            start = i;
        }
    }
    out
}

/// A dimension's name: its paths joined by ` + `.
pub fn dimension_name(d: &[Axis]) -> String {
    d.iter()
        .map(|a| a.path.as_str())
        .collect::<Vec<_>>()
        .join(" + ")
}

/// A dimension's values as text: each step's values joined by ` / `.
pub fn dimension_labels(d: &[Axis]) -> Vec<String> {
    let n = d.first().map_or(0, |a| a.values.len());
    (0..n)
        .map(|i| {
            d.iter()
                .filter_map(|a| a.values.get(i).map(value_text))
                .collect::<Vec<_>>()
                .join(" / ")
        })
        .collect()
}

/// One field fixed for every cell (`--set`), in `sweep.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Setting {
    /// The field's path.
    pub path: String,
    /// Its value.
    pub value: Value,
}

/// A sweep's plan.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The configuration every cell starts from, with the `--set` values.
    pub base: Config,
    /// The fixed fields.
    pub sets: Vec<Setting>,
    /// The varied fields, outermost first.
    pub axes: Vec<Axis>,
    base_json: Value,
    paths: Vec<FieldPath>,
}

fn invalid(msg: String) -> SimError {
    SimError::new(SimErrorKind::Invalid, msg)
}

/// A value as tables and file names show it: a name without quotes, a number as JSON
/// writes it.
pub fn value_text(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// `v` rounded to 12 significant digits, so that a range's steps read 0.3, not
/// 0.30000000000000004.
fn tidy(v: f64) -> f64 {
    format!("{v:.11e}").parse().unwrap_or(v)
}

/// Splits `PATH=SPEC` (the first `=`).
fn split<'a>(flag: &str, arg: &'a str, form: &str) -> Result<(FieldPath, &'a str), SimError> {
    let Some((path, spec)) = arg.split_once('=') else {
        return Err(invalid(format!("{flag} {arg}: expected {form}")));
    };
    let path = FieldPath::parse(path.trim())?;
    Ok((path, spec.trim()))
}

/// One value for the field `path` of kind `kind`, from its text.
fn parse_value(flag: &str, path: &FieldPath, kind: Kind, text: &str) -> Result<Value, SimError> {
    let p = path.as_str();
    let bad = |why: String| invalid(format!("{flag} {p}={text}: {why}"));
    if text.is_empty() {
        return Err(bad("a value is missing".into()));
    }
    if text == "null" {
        // Only an optional field takes it; reading the configuration back decides.
        return Ok(Value::Null);
    }
    match kind {
        Kind::Integer => {
            if let Ok(i) = text.parse::<i64>() {
                return Ok(Value::from(i));
            }
            if let Ok(u) = text.parse::<u64>() {
                return Ok(Value::from(u));
            }
            match text.parse::<f64>() {
                Ok(v) if v.is_finite() => Err(bad(format!("{p} holds whole numbers"))),
                _ => Err(bad(format!("{p} holds whole numbers, not `{text}`"))),
            }
        }
        Kind::Real => match text.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Value::from(v)),
            _ => Err(bad(format!("{p} holds numbers, not `{text}`"))),
        },
        Kind::Name => {
            if text.parse::<f64>().is_ok() {
                return Err(bad(format!("{p} holds a name, not a number")));
            }
            Ok(Value::String(text.to_string()))
        }
        Kind::Boolean => match text {
            "true" => Ok(Value::Bool(true)),
            "false" => Ok(Value::Bool(false)),
            _ => Err(bad(format!("{p} is true or false"))),
        },
        Kind::Unset => {
            Ok(serde_json::from_str(text).unwrap_or_else(|_| Value::String(text.into())))
        }
    }
}

/// The values of `LO:HI:STEPS` for a field of kind `kind`.
fn range(path: &FieldPath, kind: Kind, spec: &str) -> Result<Vec<Value>, SimError> {
    let p = path.as_str();
    let bad = |why: String| invalid(format!("--vary {p}={spec}: {why}"));
    match kind {
        Kind::Integer | Kind::Real => {}
        Kind::Name | Kind::Boolean => {
            return Err(bad(format!(
                "{p} is not numeric, so it takes no range LO:HI:STEPS: list its values, {p}=a,b,c"
            )));
        }
        Kind::Unset => {
            return Err(bad(format!(
                "{p} is not set (null) in the base configuration, so it takes no range: list its values, {p}=a,b,c"
            )));
        }
    }
    let parts: Vec<&str> = spec.split(':').map(str::trim).collect();
    let [lo, hi, steps] = parts.as_slice() else {
        return Err(bad("a range is LO:HI:STEPS".into()));
    };
    let number = |t: &str, what: &str| match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(bad(format!("{what} must be a number, got `{t}`"))),
    };
    let (lo, hi) = (number(lo, "LO")?, number(hi, "HI")?);
    let steps: usize = match steps.parse::<usize>() {
        Ok(n) if n >= 1 => n,
        _ => {
            return Err(bad(format!(
                "STEPS must be a whole number of at least 1, got `{steps}`"
            )));
        }
    };
    if lo > hi {
        return Err(bad(format!("LO ({}) is above HI ({})", num(lo), num(hi))));
    }
    if steps == 1 && lo != hi {
        return Err(bad(
            "STEPS = 1 is the single value LO = HI; give STEPS ≥ 2 for a range".into(),
        ));
    }
    if steps > MAX_CELLS {
        return Err(bad(format!("STEPS must be at most {MAX_CELLS}")));
    }
    (0..steps)
        .map(|i| {
            let v = if i + 1 == steps {
                hi
            } else {
                tidy(lo + (hi - lo) * i as f64 / (steps - 1) as f64)
            };
            if kind == Kind::Real {
                return Ok(Value::from(v));
            }
            let r = v.round();
            if (v - r).abs() > 1e-9 * v.abs().max(1.0) || r.abs() > 9e15 {
                return Err(bad(format!(
                    "{p} holds whole numbers, but the range steps to {}: choose STEPS so that (HI − LO) / (STEPS − 1) is whole",
                    num(v)
                )));
            }
            Ok(Value::from(r as i64))
        })
        .collect()
}

/// The kind of value `path` names in `base`: from its value there, or for a field `base`
/// leaves out ([`FieldPath::absent`]: a field at its default, such as `robot.forget_rule`),
/// from the values reading it back takes.
fn field_kind(path: &FieldPath, base: &Value) -> Result<Kind, SimError> {
    if !path.absent(base) {
        return path.kind(base);
    }
    let takes = |probe: Value| -> Result<Result<(), json::JsonError>, SimError> {
        let mut v = base.clone();
        path.set(&mut v, probe)?;
        Ok(json::from_value::<Config>(v).map(|_| ()))
    };
    // Any value of a field the configuration does not have is refused as unknown.
    if let Err(e) = takes(Value::Null)?
        && let Some(fields) = unknown_field_expected(e.what())
    {
        return Err(path.no_such_field(&fields));
    }
    // 1 reads as a real number too, and 0.5 as no whole number.
    for (probe, kind) in [
        (Value::from(0.5), Kind::Real),
        (Value::from(1), Kind::Integer),
        (Value::Bool(true), Kind::Boolean),
    ] {
        if takes(probe)?.is_ok() {
            return Ok(kind);
        }
    }
    for (probe, what) in [
        (Value::Object(serde_json::Map::new()), "a group of fields"),
        (Value::Array(Vec::new()), "a list"),
    ] {
        if takes(probe)?.is_ok() {
            return Err(invalid(format!(
                "path {} names {what}, not one value, and the base configuration leaves it out (empty), so a sweep cannot name a value inside it",
                path.as_str()
            )));
        }
    }
    Ok(Kind::Name)
}

/// The fields serde's `unknown field `x`, expected one of `a`, `b`` names as expected (none
/// for another message).
fn unknown_field_expected(what: &str) -> Option<Vec<&str>> {
    let rest = what.strip_prefix("unknown field `")?;
    let (_, expected) = rest.split_once('`')?;
    Some(expected.split('`').skip(1).step_by(2).collect())
}

/// `base` with `values` set at `paths`, read back as a configuration and validated.
fn configure(base: &Value, paths: &[&FieldPath], values: &[&Value]) -> Result<Config, SimError> {
    let mut v = base.clone();
    for (p, x) in paths.iter().zip(values) {
        p.set(&mut v, (*x).clone())?;
    }
    let c: Config =
        json::from_value(v).map_err(|e| SimError::new(SimErrorKind::Config, e.to_string()))?;
    c.validate()?;
    if c.arena.robots > 1 || !c.sharing.is_none() {
        return Err(SimError::new(
            SimErrorKind::Config,
            "a sweep runs one robot per run: arena.robots and sharing go with experiment sharing",
        ));
    }
    Ok(c)
}

impl Plan {
    /// The plan of `base` with the `--set` arguments `sets` (`PATH=VALUE`) and the `--vary`
    /// arguments `vary` (`PATH=LO:HI:STEPS` or `PATH=a,b,c`). Every value is checked as a
    /// configuration file's would be, on its own and in every cell.
    ///
    /// # Errors
    /// [`SimErrorKind::Invalid`] or [`SimErrorKind::Config`], one line naming the path: an
    /// unknown path, a range on a field that is not numeric, a range with STEPS < 1 or
    /// LO > HI, a path both set and varied (or given twice), a value the field does not
    /// take, a cell whose configuration is invalid, more than [`MAX_CELLS`] cells.
    pub fn new(base: &Config, sets: &[String], vary: &[String]) -> Result<Self, SimError> {
        if vary.is_empty() {
            return Err(invalid(
                "a sweep needs at least one --vary PATH=LO:HI:STEPS or PATH=a,b,c".into(),
            ));
        }
        Plan::build(base, sets, vary)
    }

    /// `base` with the `--set` arguments `sets` (`PATH=VALUE`) applied and validated, as a
    /// sweep applies them.
    ///
    /// # Errors
    /// As [`Plan::new`].
    pub fn with_sets(base: &Config, sets: &[String]) -> Result<Config, SimError> {
        Ok(Plan::build(base, sets, &[])?.base)
    }

    fn build(base: &Config, sets: &[String], vary: &[String]) -> Result<Self, SimError> {
        let json = serde_json::to_value(base)
            .map_err(|e| SimError::new(SimErrorKind::Config, e.to_string()))?;
        let mut seen: Vec<(String, &str)> = Vec::new();
        let mut note = |p: &FieldPath, flag: &'static str| -> Result<(), SimError> {
            if let Some((_, before)) = seen.iter().find(|(s, _)| s == p.as_str()) {
                let what = if *before == flag {
                    format!("{flag} names {} twice", p.as_str())
                } else {
                    format!("{} is given to both --set and --vary", p.as_str())
                };
                return Err(invalid(what));
            }
            seen.push((p.as_str().to_string(), flag));
            Ok(())
        };
        // Each value alone on the base: a typo in a name is reported with its path.
        let check_one = |flag: &str, p: &FieldPath, v: &Value, base: &Value| {
            let mut j = base.clone();
            p.set(&mut j, v.clone())?;
            json::from_value::<Config>(j).map(|_| ()).map_err(|e| {
                // The flag names the path already; name a deeper one (a field of a value
                // given as JSON) too.
                let what = if e.path() == p.as_str() {
                    e.what().to_string()
                } else {
                    e.to_string()
                };
                invalid(format!("{flag} {}={}: {what}", p.as_str(), value_text(v)))
            })
        };
        let mut set_list = Vec::new();
        let mut set_paths = Vec::new();
        for arg in sets {
            let (p, text) = split("--set", arg, "PATH=VALUE")?;
            note(&p, "--set")?;
            let kind = field_kind(&p, &json)?;
            if kind != Kind::Unset && (text.contains(':') || text.contains(',')) {
                return Err(invalid(format!(
                    "--set {}={text}: --set takes one value (vary a field with --vary)",
                    p.as_str()
                )));
            }
            let value = parse_value("--set", &p, kind, text)?;
            check_one("--set", &p, &value, &json)?;
            set_list.push(Setting {
                path: p.as_str().to_string(),
                value,
            });
            set_paths.push(p);
        }
        let mut axes: Vec<Axis> = Vec::new();
        let mut paths = Vec::new();
        for arg in vary {
            let (linked, arg) = match arg.trim_start().strip_prefix('+') {
                Some(rest) => (true, rest),
                None => (false, arg.as_str()),
            };
            let (p, spec) = split("--vary", arg, "PATH=LO:HI:STEPS or PATH=a,b,c")?;
            note(&p, "--vary")?;
            let kind = field_kind(&p, &json)?;
            let values = if spec.contains(':') {
                range(&p, kind, spec)?
            } else {
                spec.split(',')
                    .map(|t| parse_value("--vary", &p, kind, t.trim()))
                    .collect::<Result<Vec<_>, _>>()?
            };
            for v in &values {
                check_one("--vary", &p, v, &json)?;
            }
            if linked {
                let Some(before) = axes.last() else {
                    return Err(invalid(format!(
                        "--vary +{}: a --vary starting with + moves with the --vary before it, and there is none",
                        p.as_str()
                    )));
                };
                if before.values.len() != values.len() {
                    return Err(invalid(format!(
                        "--vary +{}: it moves with {}, so it needs as many values ({}), got {}",
                        p.as_str(),
                        before.path,
                        before.values.len(),
                        values.len()
                    )));
                }
            }
            axes.push(Axis {
                path: p.as_str().to_string(),
                values,
                linked,
            });
            paths.push(p);
        }
        let cells = dimensions(&axes)
            .iter()
            .try_fold(1usize, |n, d| n.checked_mul(d[0].values.len()))
            .filter(|&n| n <= MAX_CELLS)
            .ok_or_else(|| {
                invalid(format!(
                    "the --vary fields give more than {MAX_CELLS} cells"
                ))
            })?;
        let set_refs: Vec<&FieldPath> = set_paths.iter().collect();
        let set_values: Vec<&Value> = set_list.iter().map(|s| &s.value).collect();
        let based = configure(&json, &set_refs, &set_values)
            .map_err(|e| SimError::new(e.kind(), format!("the --set values: {e}")))?;
        let base_json = serde_json::to_value(&based)
            .map_err(|e| SimError::new(SimErrorKind::Config, e.to_string()))?;
        let plan = Plan {
            base: based,
            sets: set_list,
            axes,
            base_json,
            paths,
        };
        for c in 0..cells {
            plan.config(c)?;
        }
        Ok(plan)
    }

    /// The number of cells (the product of the dimensions' value counts).
    pub fn cells(&self) -> usize {
        dimensions(&self.axes)
            .iter()
            .map(|d| d[0].values.len())
            .product()
    }

    /// The index of each varied field's value in cell `cell`.
    pub fn coordinates(&self, cell: usize) -> Vec<usize> {
        coordinates(&self.axes, cell)
    }

    /// The varied fields' values in cell `cell`.
    pub fn values(&self, cell: usize) -> Vec<Value> {
        self.coordinates(cell)
            .iter()
            .zip(&self.axes)
            .map(|(&i, a)| a.values.get(i).cloned().unwrap_or(Value::Null))
            .collect()
    }

    /// The configuration of cell `cell`.
    ///
    /// # Errors
    /// [`SimErrorKind::Config`]: the cell's configuration is invalid; the message names the
    /// cell's values.
    pub fn config(&self, cell: usize) -> Result<Config, SimError> {
        let values = self.values(cell);
        let paths: Vec<&FieldPath> = self.paths.iter().collect();
        let refs: Vec<&Value> = values.iter().collect();
        configure(&self.base_json, &paths, &refs).map_err(|e| {
            let at: Vec<String> = self
                .axes
                .iter()
                .zip(&values)
                .map(|(a, v)| format!("{}={}", a.path, value_text(v)))
                .collect();
            SimError::new(e.kind(), format!("cell {cell} ({}): {e}", at.join(", ")))
        })
    }
}

/// The index of each axis's value in cell `cell`, the first dimension outermost (a linked
/// axis takes its dimension's index).
pub fn coordinates(axes: &[Axis], cell: usize) -> Vec<usize> {
    let mut rest = cell;
    let mut out = Vec::with_capacity(axes.len());
    for d in dimensions(axes).iter().rev() {
        let n = d[0].values.len().max(1);
        out.extend(std::iter::repeat_n(rest % n, d.len()));
        rest /= n;
    }
    out.reverse();
    out
}

#[cfg(test)]
mod tests;
