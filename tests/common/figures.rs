//! The figures of the README's "Reliability" table, for the tests that produce them: a
//! figure there must not be larger than what the test has just checked.

use super::root;

/// The figure of the row whose first cell is `what` (the leading number, if any).
pub fn readme_figure(what: &str) -> u64 {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let row = readme
        .lines()
        .find(|l| l.starts_with(&format!("| {what} |")))
        .unwrap_or_else(|| panic!("README.md has no Reliability row `{what}`"));
    let cell = row.split('|').nth(2).unwrap().trim();
    let digits: String = cell.chars().take_while(|c| c.is_ascii_digit()).collect();
    digits
        .parse()
        .unwrap_or_else(|_| panic!("row `{what}`: `{cell}` has no leading number"))
}

/// Fails when the README claims more than `tested`.
pub fn check_readme(what: &str, tested: u64) {
    let claimed = readme_figure(what);
    assert!(
        claimed <= tested,
        "README.md claims {claimed} for `{what}`, the test checked {tested}"
    );
}
