//! Where each value of a RON document is: a tree of byte offsets, so that a
//! semantic error ("unknown material") can name the line and column of the
//! value at fault. Built by a small lenient scanner of RON's syntax; a document
//! it cannot follow just yields no positions.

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
/// other names (only in documents that fail to deserialise anyway) are leaked once.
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
    ];
    KNOWN
        .iter()
        .find(|k| **k == name)
        .copied()
        .unwrap_or_else(|| Box::leak(name.to_string().into_boxed_str()))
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

/// Deepest nesting the scanner follows; deeper documents get no positions
/// (RON itself refuses them with an error).
const MAX_DEPTH: usize = 200;

struct Scanner<'a> {
    bytes: &'a [u8],
    pos: usize,
    depth: usize,
}

impl Scanner<'_> {
    fn peek(&self) -> Option<u8> {
        self.bytes.get(self.pos).copied()
    }

    fn skip_trivia(&mut self) {
        loop {
            match (self.peek(), self.bytes.get(self.pos + 1).copied()) {
                (Some(b), _) if b.is_ascii_whitespace() => self.pos += 1,
                (Some(b'/'), Some(b'/')) => {
                    while self.peek().is_some_and(|b| b != b'\n') {
                        self.pos += 1;
                    }
                }
                (Some(b'/'), Some(b'*')) => {
                    let mut depth = 0usize;
                    while self.pos < self.bytes.len() {
                        if self.bytes[self.pos..].starts_with(b"/*") {
                            depth += 1;
                            self.pos += 2;
                        } else if self.bytes[self.pos..].starts_with(b"*/") {
                            depth -= 1;
                            self.pos += 2;
                            if depth == 0 {
                                break;
                            }
                        } else {
                            self.pos += 1;
                        }
                    }
                }
                _ => return,
            }
        }
    }

    /// Skips `#![enable(…)]` lines.
    fn skip_attributes(&mut self) {
        loop {
            self.skip_trivia();
            if !self.bytes[self.pos..].starts_with(b"#!") {
                return;
            }
            while self.peek().is_some_and(|b| b != b']') {
                self.pos += 1;
            }
            self.pos += 1;
        }
    }

    fn eat(&mut self, byte: u8) -> bool {
        self.skip_trivia();
        if self.peek() == Some(byte) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn identifier(&mut self) -> Option<String> {
        let start = self.pos;
        while self
            .peek()
            .is_some_and(|b| b.is_ascii_alphanumeric() || b == b'_')
        {
            self.pos += 1;
        }
        (self.pos > start)
            .then(|| String::from_utf8_lossy(&self.bytes[start..self.pos]).into_owned())
    }

    /// A string literal's contents (the scanner is at its opening quote or `r`).
    fn string(&mut self) -> Option<String> {
        if self.peek() == Some(b'r') {
            self.pos += 1;
            let mut hashes = 0;
            while self.peek() == Some(b'#') {
                hashes += 1;
                self.pos += 1;
            }
            if self.peek() != Some(b'"') {
                return None;
            }
            self.pos += 1;
            let start = self.pos;
            let mut close = vec![b'"'];
            close.extend(std::iter::repeat_n(b'#', hashes));
            while self.pos < self.bytes.len() && !self.bytes[self.pos..].starts_with(&close) {
                self.pos += 1;
            }
            let contents = String::from_utf8_lossy(&self.bytes[start..self.pos]).into_owned();
            self.pos += close.len();
            return Some(contents);
        }
        self.pos += 1; // opening quote
        let mut out = Vec::new();
        while let Some(b) = self.peek() {
            self.pos += 1;
            match b {
                b'"' => return Some(String::from_utf8_lossy(&out).into_owned()),
                b'\\' => {
                    if let Some(escaped) = self.peek() {
                        self.pos += 1;
                        out.push(match escaped {
                            b'n' => b'\n',
                            b't' => b'\t',
                            other => other,
                        });
                    }
                }
                other => out.push(other),
            }
        }
        None
    }

    fn value(&mut self) -> Option<Node> {
        if self.depth >= MAX_DEPTH {
            return None;
        }
        self.depth += 1;
        let node = self.value_inner();
        self.depth -= 1;
        node
    }

    fn value_inner(&mut self) -> Option<Node> {
        self.skip_trivia();
        let start = self.pos;
        match self.peek()? {
            b'(' => {
                self.pos += 1;
                let children = self.parenthesised()?;
                Some(Node {
                    start,
                    end: self.pos,
                    children,
                })
            }
            b'[' => {
                self.pos += 1;
                let children = self.sequence(b']')?;
                Some(Node {
                    start,
                    end: self.pos,
                    children,
                })
            }
            b'{' => {
                self.pos += 1;
                let children = self.map()?;
                Some(Node {
                    start,
                    end: self.pos,
                    children,
                })
            }
            b'"' => {
                self.string()?;
                Some(Node {
                    start,
                    end: self.pos,
                    children: Vec::new(),
                })
            }
            b'r' if matches!(self.bytes.get(self.pos + 1), Some(b'"' | b'#')) => {
                self.string()?;
                Some(Node {
                    start,
                    end: self.pos,
                    children: Vec::new(),
                })
            }
            b'\'' => {
                self.pos += 1;
                while self.peek().is_some_and(|b| b != b'\'') {
                    if self.peek() == Some(b'\\') {
                        self.pos += 1;
                    }
                    self.pos += 1;
                }
                self.pos += 1;
                Some(Node {
                    start,
                    end: self.pos,
                    children: Vec::new(),
                })
            }
            b if b.is_ascii_alphabetic() || b == b'_' => {
                self.identifier();
                self.skip_trivia();
                if self.peek() == Some(b'(') {
                    self.pos += 1;
                    let children = self.parenthesised()?;
                    return Some(Node {
                        start,
                        end: self.pos,
                        children,
                    });
                }
                Some(Node {
                    start,
                    end: self.pos,
                    children: Vec::new(),
                })
            }
            _ => {
                // A number: everything up to a delimiter.
                while self
                    .peek()
                    .is_some_and(|b| !b",)]}:".contains(&b) && !b.is_ascii_whitespace())
                {
                    self.pos += 1;
                }
                (self.pos > start).then_some(Node {
                    start,
                    end: self.pos,
                    children: Vec::new(),
                })
            }
        }
    }

    /// The inside of `( … )`: struct fields when it starts with `name:`, else tuple elements.
    fn parenthesised(&mut self) -> Option<Vec<(Slot, Node)>> {
        self.skip_trivia();
        let save = self.pos;
        let is_struct = self.identifier().is_some() && {
            self.skip_trivia();
            self.peek() == Some(b':')
        };
        self.pos = save;
        if !is_struct {
            return self.sequence(b')');
        }
        let mut children = Vec::new();
        loop {
            if self.eat(b')') {
                return Some(children);
            }
            self.skip_trivia();
            let name = self.identifier()?;
            if !self.eat(b':') {
                return None;
            }
            let value = self.value()?;
            children.push((Slot::Field(name), value));
            if !self.eat(b',') {
                return self.eat(b')').then_some(children);
            }
        }
    }

    fn sequence(&mut self, close: u8) -> Option<Vec<(Slot, Node)>> {
        let mut children = Vec::new();
        loop {
            if self.eat(close) {
                return Some(children);
            }
            let value = self.value()?;
            children.push((Slot::Index(children.len()), value));
            if !self.eat(b',') {
                return self.eat(close).then_some(children);
            }
        }
    }

    fn map(&mut self) -> Option<Vec<(Slot, Node)>> {
        let mut children = Vec::new();
        loop {
            if self.eat(b'}') {
                return Some(children);
            }
            self.skip_trivia();
            let key_start = self.pos;
            let key = if matches!(self.peek(), Some(b'"') | Some(b'r')) {
                self.string()?
            } else {
                self.value()?;
                String::from_utf8_lossy(&self.bytes[key_start..self.pos])
                    .trim()
                    .to_string()
            };
            if !self.eat(b':') {
                return None;
            }
            let value = self.value()?;
            children.push((Slot::Key(key), value));
            if !self.eat(b',') {
                return self.eat(b'}').then_some(children);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOC: &str = r##"#![enable(implicit_some)]
// a comment
(
    version: 1,
    views: [ (name: "front", pitch: 0.0, yaw: 0.0), /* inline */
             (name: "side", pitch: -1e3, yaw: 90) ],
    shapes: [
        (name: "a", outline: Some((width: 2.0, color: "#000000")),
         contours: { "front": "M 0 0 L 1 0 Z", "side": r"M 0 0" }),
    ],
)"##;

    #[test]
    fn positions_of_nested_values() {
        let map = SourceMap::new(DOC);
        let cases: [(SourcePath, (usize, usize)); 5] = [
            (vec![PathKey::Field("version")], (4, 14)),
            (
                vec![
                    PathKey::Field("views"),
                    PathKey::Index(1),
                    PathKey::Field("pitch"),
                ],
                (6, 36),
            ),
            (
                vec![
                    PathKey::Field("shapes"),
                    PathKey::Index(0),
                    PathKey::Field("outline"),
                    PathKey::Field("width"),
                ],
                (8, 43),
            ),
            (
                vec![
                    PathKey::Field("shapes"),
                    PathKey::Index(0),
                    PathKey::Field("contours"),
                    PathKey::Key("side".into()),
                ],
                (9, 56),
            ),
            // Deeper than the document: the deepest value found.
            (
                vec![
                    PathKey::Field("views"),
                    PathKey::Index(0),
                    PathKey::Field("nothing"),
                ],
                (5, 14),
            ),
        ];
        for (path, expected) in cases {
            assert_eq!(
                map.position(&path),
                Some(expected),
                "{}",
                describe_path(&path)
            );
        }
    }

    #[test]
    fn the_innermost_value_at_a_position_is_found() {
        let map = SourceMap::new(DOC);
        // Column 35 is the space before the value, as RON reports some errors.
        let path = map.path_at(6, 35);
        assert_eq!(describe_path(&path), "views[1].pitch");
        assert_eq!(
            describe_path(&map.path_at(9, 60)),
            "shapes[0].contours[\"side\"]"
        );
        assert!(map.path_at(1, 1).is_empty());
    }

    #[test]
    fn absurdly_deep_nesting_yields_no_positions_instead_of_overflowing() {
        let deep = "[".repeat(100_000);
        let map = SourceMap::new(&deep);
        assert_eq!(map.position(&[PathKey::Index(0)]), None);
        assert!(map.path_at(1, 5).is_empty());
    }

    #[test]
    fn describe_path_reads_like_an_accessor() {
        let path = vec![
            PathKey::Field("shapes"),
            PathKey::Index(3),
            PathKey::Field("contours"),
            PathKey::Key("top".into()),
        ];
        assert_eq!(describe_path(&path), "shapes[3].contours[\"top\"]");
    }
}
