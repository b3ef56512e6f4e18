//! User-facing scene errors: `FILE:LINE:COL: message`, or `FILE: message`
//! where no position exists.

use super::source_map::{SourceMap, SourcePath, describe_path};
use std::fmt;

/// A problem found in a scene, located by its path in the document.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    /// The value at fault (empty: the document as a whole).
    pub path: SourcePath,
    /// What is wrong, naming the culprit.
    pub message: String,
}

impl Diagnostic {
    /// A diagnostic at `path`.
    pub fn new(path: SourcePath, message: impl Into<String>) -> Self {
        Self {
            path,
            message: message.into(),
        }
    }
}

/// One error as the user sees it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneError {
    /// The file as the user named it.
    pub file: String,
    /// 1-based (line, column), when known.
    pub position: Option<(usize, usize)>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.position {
            Some((line, col)) => write!(f, "{}:{line}:{col}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

/// All errors of one scene, shown one per line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneErrors(pub Vec<SceneError>);

impl SceneErrors {
    /// A single error without a position.
    pub fn single(file: &str, message: impl Into<String>) -> Self {
        Self(vec![SceneError {
            file: file.to_string(),
            position: None,
            message: message.into(),
        }])
    }

    /// Locates `diagnostics` in the document through `map`.
    pub fn locate(file: &str, map: &SourceMap, diagnostics: Vec<Diagnostic>) -> Self {
        Self(
            diagnostics
                .into_iter()
                .map(|d| SceneError {
                    file: file.to_string(),
                    position: if d.path.is_empty() {
                        None
                    } else {
                        map.position(&d.path)
                    },
                    message: if d.path.is_empty() {
                        d.message
                    } else {
                        format!("{} (at {})", d.message, describe_path(&d.path))
                    },
                })
                .collect(),
        )
    }
}

impl fmt::Display for SceneErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

impl std::error::Error for SceneErrors {}
