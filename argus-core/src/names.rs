//! Names of options in files and on the command line: the error of parsing one that is not
//! among them.

/// A name that is none of those expected: `unknown {kind} "{given}"; expected {expected}`.
///
/// ```
/// use argus_core::Method;
/// let e = "bcfp".parse::<Method>().unwrap_err();
/// assert_eq!(e.given, "bcfp");
/// assert_eq!(
///     e.to_string(),
///     "unknown method \"bcfp\"; expected one of: bcpf, grid, approx, exact, point"
/// );
/// ```
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {kind} \"{given}\"; expected {expected}")]
pub struct UnknownName {
    /// What kind of name: `method`, `heading rule`, `selection`.
    pub kind: &'static str,
    /// The name given.
    pub given: String,
    /// The names expected, as said in the message.
    pub expected: &'static str,
}

impl UnknownName {
    /// `given` is not a `kind`, which is one of `expected`.
    pub fn new(kind: &'static str, given: &str, expected: &'static str) -> Self {
        UnknownName {
            kind,
            given: given.to_string(),
            expected,
        }
    }
}
