//! Inclusive uniform grids written `start:end:step` on the command line.

use crate::error::{Error, Range};

/// start, start + step, ..., end (inclusive; `end` must be reached to within 1e-9 steps).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// First value.
    pub start: f64,
    /// Last value.
    pub end: f64,
    /// Spacing.
    pub step: f64,
}

impl Grid {
    /// A checked grid. A single value is `start == end` (any positive step).
    pub fn new(start: f64, end: f64, step: f64) -> Result<Self, Error> {
        Error::check(
            "grid start",
            start,
            Range::closed(f64::NEG_INFINITY, f64::INFINITY),
        )?;
        Error::check(
            "grid end",
            end,
            Range::closed(start, f64::INFINITY).describe("at least the start"),
        )?;
        Error::check("grid step", step, Range::positive())?;
        let n = (end - start) / step;
        if (n - n.round()).abs() > 1e-6 {
            return Err(Error::parameter(
                "grid step",
                step,
                Range::positive().describe("a step that divides end - start"),
            ));
        }
        if n.round() > 1e6 {
            return Err(Error::parameter(
                "grid step",
                step,
                Range::positive().describe("at most 1e6 points"),
            ));
        }
        Ok(Self { start, end, step })
    }

    /// Number of values.
    pub fn len(&self) -> usize {
        ((self.end - self.start) / self.step).round() as usize + 1
    }

    /// Always false: a grid has at least its start.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The values, computed as start + i step (no accumulated round-off), rounded to 12
    /// significant digits so that 0.05 + 3 * 0.01 prints as 0.08.
    pub fn values(&self) -> Vec<f64> {
        let n = self.len();
        (0..n)
            .map(|i| {
                let v = if i + 1 == n {
                    self.end
                } else {
                    self.start + self.step * i as f64
                };
                let scale = 10f64.powi(12 - v.abs().log10().ceil().max(-300.0) as i32);
                if v == 0.0 {
                    0.0
                } else {
                    (v * scale).round() / scale
                }
            })
            .collect()
    }
}

impl std::str::FromStr for Grid {
    type Err = Error;
    /// `start:end:step`, or a single value.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let parts: Vec<&str> = s.split(':').collect();
        let num = |t: &str| -> Result<f64, Error> {
            t.trim().parse::<f64>().map_err(|_| {
                Error::Argument(format!(
                    "grid `{s}`: `{t}` is not a number (expected start:end:step)"
                ))
            })
        };
        match parts.as_slice() {
            [v] => {
                let v = num(v)?;
                Grid::new(v, v, 1.0)
            }
            [a, b, c] => Grid::new(num(a)?, num(b)?, num(c)?),
            _ => Err(Error::Argument(format!(
                "grid `{s}`: expected start:end:step"
            ))),
        }
    }
}
