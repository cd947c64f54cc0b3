//! The three comfort evaluation points on the carbody's longitudinal axis.

use crate::model::matrices::{DofVector, Vehicle, dof};

/// Where comfort is judged: the carbody centre and above the two bogie pivots.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Point {
    /// Carbody centre, x = L_c / 2.
    C,
    /// Above the front bogie pivot, x = l1.
    B1,
    /// Above the rear bogie pivot, x = l2.
    B2,
}

impl Point {
    /// All points, in output order.
    pub const ALL: [Point; 3] = [Point::C, Point::B1, Point::B2];

    /// The point's position in [`Self::ALL`], and so in every array kept per point
    /// (statistics, filters): the declaration order, read without a search.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Where the point is, in words ("above the front bogie pivot B1"), for variable
    /// descriptions.
    pub fn location(self) -> &'static str {
        match self {
            Point::C => "at the carbody centre C",
            Point::B1 => "above the front bogie pivot B1",
            Point::B2 => "above the rear bogie pivot B2",
        }
    }

    /// Short name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Point::C => "C",
            Point::B1 => "B1",
            Point::B2 => "B2",
        }
    }

    /// Position along the carbody from its front end \[m\].
    pub fn position_m(self, vehicle: &Vehicle) -> f64 {
        let p = &vehicle.params;
        match self {
            Point::C => 0.5 * p.carbody_length_m,
            Point::B1 => p.front_support_m,
            Point::B2 => p.rear_support_m,
        }
    }

    /// Row L with w(x) = L . p = z_c + (L_c/2 - x) th_c + X(x) T_c.
    pub fn displacement_row(self, vehicle: &Vehicle) -> DofVector {
        let x = self.position_m(vehicle);
        let mut row = DofVector::zeros();
        row[dof::Z_C] = 1.0;
        row[dof::TH_C] = 0.5 * vehicle.params.carbody_length_m - x;
        row[dof::T_C] = vehicle.mode.shape(x);
        row
    }
}

impl std::fmt::Display for Point {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Point {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Point::ALL
            .into_iter()
            .find(|p| p.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| format!("unknown point `{s}`: expected C, B1 or B2"))
    }
}

#[cfg(test)]
mod tests {
    use super::Point;

    #[test]
    fn index_is_the_position_in_all() {
        for (k, p) in Point::ALL.into_iter().enumerate() {
            assert_eq!(p.index(), k);
        }
    }
}
