//! Where each value of a RON document is: a tree of byte offsets, so that a
//! semantic error ("unknown material") can name the line and column of the
//! value at fault. Built by a small lenient scanner of RON's syntax; a document
//! it cannot follow just yields no positions.

mod scanner;
#[cfg(test)]
mod tests;

use scanner::*;

/// One step of a path into a document: a struct field, a list index or a map key.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PathKey {
    /// `name: value` inside `( … )`.
    Field(&'static str),
    /// The i-th element of `[ … ]` or of a tuple.
    Index(usize),
    /// `"key": value` inside `{ … }`.
    Key(String),
}

/// A path from the document root to a value, e.g. `shapes[3].material`.
pub type SourcePath = Vec<PathKey>;

/// Renders a path as `shapes[3].contours["front"]`.
pub fn describe_path(path: &[PathKey]) -> String {
    let mut out = String::new();
    for key in path {
        match key {
            PathKey::Field(name) => {
                if !out.is_empty() {
                    out.push('.');
                }
                out.push_str(name);
            }
            PathKey::Index(i) => out.push_str(&format!("[{i}]")),
            PathKey::Key(k) => out.push_str(&format!("[{k:?}]")),
        }
    }
    out
}

#[derive(Clone, Debug, PartialEq, Eq)]
enum Slot {
    Field(String),
    Index(usize),
    Key(String),
}

#[derive(Clone, Debug)]
struct Node {
    start: usize,
    end: usize,
    children: Vec<(Slot, Node)>,
}

/// The positions of the values of one RON document.
#[derive(Clone, Debug)]
pub struct SourceMap {
    root: Option<Node>,
    line_starts: Vec<usize>,
    text_len: usize,
    /// Offsets of whitespace bytes are moved to the next value's start.
    whitespace: Vec<bool>,
}

impl SourceMap {
    /// Scans `text`; never fails (positions are simply missing where it cannot follow).
    pub fn new(text: &str) -> Self {
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        let mut scanner = Scanner {
            bytes: text.as_bytes(),
            pos: 0,
            depth: 0,
        };
        scanner.skip_attributes();
        let root = scanner.value();
        let whitespace = text.bytes().map(|b| b.is_ascii_whitespace()).collect();
        Self {
            root,
            line_starts,
            text_len: text.len(),
            whitespace,
        }
    }

    /// The 1-based (line, column) where the value at `path` starts; for a
    /// path that goes deeper than the document, the deepest value found.
    pub fn position(&self, path: &[PathKey]) -> Option<(usize, usize)> {
        let mut node = self.root.as_ref()?;
        for key in path {
            match find_child(node, key) {
                Some(child) => node = child,
                None => break,
            }
        }
        Some(self.line_col(node.start))
    }

    /// The path of the innermost value that contains the 1-based (line, column).
    pub fn path_at(&self, line: usize, col: usize) -> SourcePath {
        let Some(line_start) = line.checked_sub(1).and_then(|l| self.line_starts.get(l)) else {
            return Vec::new();
        };
        let mut offset = line_start + col.saturating_sub(1);
        while self.whitespace.get(offset).copied().unwrap_or(false) {
            offset += 1;
        }
        let mut path = Vec::new();
        let mut node = self.root.as_ref();
        while let Some(current) = node {
            node = None;
            for (slot, child) in &current.children {
                if child.start <= offset && offset < child.end.max(child.start + 1) {
                    path.push(match slot {
                        Slot::Field(name) => PathKey::Field(leak_field(name)),
                        Slot::Index(i) => PathKey::Index(*i),
                        Slot::Key(k) => PathKey::Key(k.clone()),
                    });
                    node = Some(child);
                    break;
                }
            }
        }
        path
    }

    /// The 1-based (line, column) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text_len);
        let line = self.line_starts.partition_point(|&s| s <= offset);
        (line, offset - self.line_starts[line - 1] + 1)
    }
}

/// Field names of the scene format, as `&'static str` for [`PathKey::Field`];
/// other names (only in documents that fail to deserialise anyway) are leaked
/// once each, up to 512 of them (then shown as `…`).
fn leak_field(name: &str) -> &'static str {
    const KNOWN: &[&str] = &[
        "version",
        "name",
        "samples",
        "views",
        "materials",
        "shapes",
        "light",
        "timeline",
        "pitch",
        "yaw",
        "base_color",
        "effect",
        "material",
        "closed",
        "symmetric",
        "outline",
        "contours",
        "hidden",
        "constraints",
        "width",
        "color",
        "view",
        "kind",
        "path",
        "strength",
        "direction",
        "intensity",
        "fps",
        "duration",
        "time",
        "value",
        "interpolation",
        "filled",
        "fill_rule",
        "groups",
        "parts",
        "order",
        "open_fill",
        "units",
        "mirror",
        "pairs",
        "range",
        "margin",
    ];
    if let Some(known) = KNOWN.iter().find(|k| **k == name) {
        return known;
    }
    // Each other name is leaked once, and at most a few hundred of them: a
    // long-running editor or fuzzer reading damaged files does not grow.
    static OTHERS: std::sync::Mutex<Vec<&'static str>> = std::sync::Mutex::new(Vec::new());
    const MAX_OTHERS: usize = 512;
    let Ok(mut others) = OTHERS.lock() else {
        return "…";
    };
    if let Some(other) = others.iter().find(|o| **o == name) {
        return other;
    }
    if others.len() >= MAX_OTHERS {
        return "…";
    }
    let leaked: &'static str = Box::leak(name.to_string().into_boxed_str());
    others.push(leaked);
    leaked
}

fn find_child<'a>(node: &'a Node, key: &PathKey) -> Option<&'a Node> {
    let direct = node.children.iter().find(|(slot, _)| match (slot, key) {
        (Slot::Field(a), PathKey::Field(b)) => a == b,
        (Slot::Index(a), PathKey::Index(b)) => a == b,
        (Slot::Key(a), PathKey::Key(b)) => a == b,
        _ => false,
    });
    if let Some((_, child)) = direct {
        return Some(child);
    }
    // Look through a one-element wrapper such as `Some( … )`.
    match node.children.as_slice() {
        [(Slot::Index(0), inner)] => find_child(inner, key),
        _ => None,
    }
}
