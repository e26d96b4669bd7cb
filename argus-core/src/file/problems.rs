//! The problems found in a file, each with the path of its field, and the checks that recur
//! across its sections.

use super::Problem;

/// Every problem found so far.
#[derive(Default)]
pub(super) struct Problems(pub(super) Vec<Problem>);

impl Problems {
    pub(super) fn add(&mut self, path: impl Into<String>, message: impl Into<String>) {
        self.0.push(Problem {
            path: path.into(),
            message: message.into(),
        });
    }

    pub(super) fn finite(&mut self, path: &str, v: f64) -> bool {
        let ok = v.is_finite();
        if !ok {
            self.add(path, format!("is {v}, expected a finite number"));
        }
        ok
    }

    /// Whether `v` is finite and positive; a problem if not.
    pub(super) fn positive(&mut self, path: &str, v: f64) -> bool {
        let ok = self.finite(path, v) && v > 0.0;
        if v.is_finite() && !ok {
            self.add(path, format!("is {v}, must be positive"));
        }
        ok
    }

    /// Whether `v` is finite and not negative; a problem if not.
    pub(super) fn non_negative(&mut self, path: &str, v: f64) -> bool {
        let ok = self.finite(path, v) && v >= 0.0;
        if v.is_finite() && !ok {
            self.add(path, format!("is {v}, must not be negative"));
        }
        ok
    }

    /// Whether `v`, where given, is finite and positive; a problem if not.
    pub(super) fn positive_if_given(&mut self, path: &str, v: Option<f64>) -> bool {
        v.is_none_or(|v| self.positive(path, v))
    }

    /// Whether `v`, where given, is finite and not negative; a problem if not.
    pub(super) fn non_negative_if_given(&mut self, path: &str, v: Option<f64>) -> bool {
        v.is_none_or(|v| self.non_negative(path, v))
    }

    pub(super) fn point(&mut self, path: &str, p: [f64; 2]) -> bool {
        let ok = p.iter().all(|v| v.is_finite());
        if !ok {
            self.add(path, format!("is {p:?}, expected finite coordinates"));
        }
        ok
    }
}
