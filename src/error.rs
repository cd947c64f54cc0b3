//! The one error type of the library. Messages name the offending quantity, its value
//! and what is allowed, because they reach users through the CLI and the FMU log.

use std::fmt;

/// An allowed interval for a scalar, with an optional plain-words description.
#[derive(Debug, Clone, PartialEq)]
pub struct Range {
    /// Lower bound.
    pub min: f64,
    /// Upper bound.
    pub max: f64,
    /// Whether the lower bound itself is allowed.
    pub min_inclusive: bool,
    /// Whether the upper bound itself is allowed.
    pub max_inclusive: bool,
    /// Replaces the interval notation in messages when set.
    pub description: Option<&'static str>,
}

impl Range {
    /// (0, inf).
    pub const fn positive() -> Self {
        Self::open(0.0, f64::INFINITY)
    }
    /// [0, inf).
    pub const fn non_negative() -> Self {
        Self {
            min_inclusive: true,
            ..Self::positive()
        }
    }
    /// (min, max).
    pub const fn open(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_inclusive: false,
            max_inclusive: false,
            description: None,
        }
    }
    /// [min, max].
    pub const fn closed(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_inclusive: true,
            max_inclusive: true,
            description: None,
        }
    }
    /// The single value `v` (up to the caller's tolerance).
    pub const fn exactly(v: f64) -> Self {
        Self::closed(v, v)
    }
    /// The same range in another unit: both bounds times `factor` (> 0), e.g. 3.6 from
    /// m/s to km/h, so that a range given in one unit is not written again in another.
    pub const fn scaled(mut self, factor: f64) -> Self {
        self.min *= factor;
        self.max *= factor;
        self
    }
    /// Adds a plain-words description.
    pub const fn describe(mut self, text: &'static str) -> Self {
        self.description = Some(text);
        self
    }
    /// True for a finite value inside the interval.
    pub fn contains(&self, v: f64) -> bool {
        v.is_finite()
            && (if self.min_inclusive {
                v >= self.min
            } else {
                v > self.min
            })
            && (if self.max_inclusive {
                v <= self.max
            } else {
                v < self.max
            })
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let interval = format!(
            "{}{}, {}{}",
            if self.min_inclusive { '[' } else { '(' },
            self.min,
            if self.max.is_infinite() {
                "inf".to_string()
            } else {
                self.max.to_string()
            },
            if self.max_inclusive { ']' } else { ')' },
        );
        match self.description {
            Some(d) => write!(f, "{d}, here {interval}"),
            None => write!(f, "finite and in {interval}"),
        }
    }
}

/// Errors of the model core.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A scalar outside its allowed range (parameters, speeds, damping ratios, ...).
    OutOfRange {
        /// Name of the quantity.
        name: String,
        /// The rejected value.
        value: f64,
        /// What is allowed.
        allowed: Range,
    },
    /// A parameter file that is not valid JSON or has unknown fields.
    ParameterFile(String),
    /// A malformed value given by the user (command-line grid, track name, ...).
    Argument(String),
    /// A numerical procedure that did not reach its tolerance.
    Numerical(String),
}

impl Error {
    /// An out-of-range error for a named quantity.
    pub fn parameter(name: &str, value: f64, allowed: Range) -> Self {
        Self::OutOfRange {
            name: name.to_string(),
            value,
            allowed,
        }
    }

    /// Checks `value` against `allowed`, naming it in the error.
    pub fn check(name: &str, value: f64, allowed: Range) -> Result<f64, Self> {
        if allowed.contains(value) {
            Ok(value)
        } else {
            Err(Self::parameter(name, value, allowed))
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::OutOfRange {
                name,
                value,
                allowed,
            } => {
                write!(f, "{name} = {value} is not allowed: it must be {allowed}")
            }
            Self::ParameterFile(msg) => write!(f, "parameter file: {msg}"),
            Self::Argument(msg) => f.write_str(msg),
            Self::Numerical(msg) => write!(f, "numerical failure: {msg}"),
        }
    }
}

impl std::error::Error for Error {}
