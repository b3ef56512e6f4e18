//! Why an edit of the scene was refused, as the status bar says it.

use std::fmt;

/// Why an edit was refused; the document is left as it was.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EditError {
    /// There is no shape (view, material, group, …) of that name.
    NoSuch {
        /// What was looked for: `shape`, `view`, `material`, `group`.
        what: &'static str,
        /// The name given.
        name: String,
    },
    /// The name is taken by another of its kind.
    Taken {
        /// What is named: `shape`, `group`.
        what: &'static str,
        /// The name given.
        name: String,
    },
    /// A number or a drawing the scene cannot hold (a NaN light, a
    /// negative duration, a contour dragged flat).
    BadValue(String),
    /// The edit cannot be made as asked (nothing selected, the only view).
    Refused(String),
    /// The edited scene would not be valid: its checks' messages.
    Invalid(String),
}

impl EditError {
    /// No `what` called `name`.
    pub fn no_such(what: &'static str, name: impl Into<String>) -> Self {
        Self::NoSuch {
            what,
            name: name.into(),
        }
    }

    /// The `what` name `name` is taken.
    pub fn taken(what: &'static str, name: impl Into<String>) -> Self {
        Self::Taken {
            what,
            name: name.into(),
        }
    }
}

impl fmt::Display for EditError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            Self::NoSuch { what, name } => write!(f, "there is no {what} called `{name}`"),
            Self::Taken { what, name } => write!(f, "there is already a {what} called `{name}`"),
            Self::BadValue(m) | Self::Refused(m) | Self::Invalid(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for EditError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_refusal_names_its_culprit() {
        assert_eq!(
            EditError::no_such("shape", "wing").to_string(),
            "there is no shape called `wing`"
        );
        assert_eq!(
            EditError::taken("group", "Eyes").to_string(),
            "there is already a group called `Eyes`"
        );
        assert_eq!(
            EditError::Refused("select the shapes".into()).to_string(),
            "select the shapes"
        );
    }
}
