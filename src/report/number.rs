//! Fixed-point formatting of numbers for the CSV files, byte for byte what `{:.N}` writes.
//!
//! `comfort.csv` holds 27,108 numbers of six decimals; through `write!` each costs a
//! few hundred nanoseconds (the exact decimal expansion of the binary value, Grisu with a
//! Dragon fallback). Almost every value is much further than the product's rounding
//! error from a rounding tie, and then the integer nearest to v 10^N is the answer, which
//! takes a multiplication and a handful of integer divisions. The rest goes to `write!`.

use std::fmt::Write;

/// Largest v 10^N handled without `write!`: below 2^40 the product v 10^N is within
/// 2^-13 of its exact value, far inside the margin to a tie kept below.
const FAST_LIMIT: f64 = (1u64 << 40) as f64;

/// How far from a tie (fractional part 0.5) v 10^N must lie to be rounded directly.
const TIE_MARGIN: f64 = 1e-3;

/// Appends `value` with `decimals` digits after the point, exactly as
/// `write!(out, "{:.*}", decimals, value)` does.
pub(crate) fn push_fixed(out: &mut String, value: f64, decimals: usize) {
    if decimals <= 9 && value.is_sign_positive() && value.is_finite() {
        let scale = 10f64.powi(decimals as i32); // exact for these powers
        let scaled = value * scale;
        if scaled < FAST_LIMIT {
            let floor = scaled.floor();
            let fraction = scaled - floor; // exact below 2^52
            if (fraction - 0.5).abs() > TIE_MARGIN {
                let n = floor as u64 + u64::from(fraction > 0.5);
                push_digits(out, n, decimals);
                return;
            }
        }
    }
    let _ = write!(out, "{value:.decimals$}");
}

/// `n / 10^decimals` in decimal with `decimals` digits after the point.
fn push_digits(out: &mut String, mut n: u64, decimals: usize) {
    // u64 has at most 20 digits; with the point and a leading zero, 22 bytes
    let mut digits = [0u8; 24];
    let mut start = digits.len();
    let mut push = |digit: u8| {
        start -= 1;
        digits[start] = digit;
    };
    for _ in 0..decimals {
        push(b'0' + (n % 10) as u8);
        n /= 10;
    }
    if decimals > 0 {
        push(b'.');
    }
    loop {
        push(b'0' + (n % 10) as u8);
        n /= 10;
        if n == 0 {
            break;
        }
    }
    out.push_str(std::str::from_utf8(&digits[start..]).expect("ASCII digits"));
}

/// `{}` of every value, computed once: grid values repeat on every row of a table.
pub(crate) fn shortest(values: &[f64]) -> Vec<String> {
    values.iter().map(|v| v.to_string()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn check(value: f64, decimals: usize) {
        let mut fast = String::new();
        push_fixed(&mut fast, value, decimals);
        assert_eq!(
            fast,
            format!("{value:.decimals$}"),
            "{value:e} to {decimals}"
        );
    }

    #[test]
    fn edge_cases_match_the_standard_formatting() {
        let values = [
            0.0,
            -0.0,
            1.0,
            0.5,
            1.5,
            2.5,
            0.0000005,
            0.0000015,
            0.0078125, // exactly representable: an exact tie at six decimals
            0.00048828125,
            0.999_999_5,
            0.999_999_499_999,
            9.999_999_5,
            123_456.000_000_5,
            1e9,
            1e12,
            1.0995e12,
            1e15,
            1e300,
            5e-324,
            -1e-9,
            -3.25,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
        ];
        for v in values {
            for decimals in [0, 1, 4, 6, 9, 12] {
                check(v, decimals);
            }
        }
        // every multiple of 2^-k near the six-decimal grid is a tie or next to one
        for k in 0..2000 {
            check(k as f64 / 128.0, 6);
            check(k as f64 * 0.5e-6, 6);
            check(k as f64 * 0.5e-4, 4);
        }
    }

    proptest! {
        #[test]
        fn random_values_match_the_standard_formatting(
            mantissa in 0.0f64..1.0,
            exponent in -12i32..14,
            decimals in 0usize..10,
        ) {
            check(mantissa * 10f64.powi(exponent), decimals);
        }

        #[test]
        fn any_bit_pattern_matches_the_standard_formatting(
            bits in any::<u64>(),
            decimals in 0usize..10,
        ) {
            check(f64::from_bits(bits), decimals);
        }
    }
}
