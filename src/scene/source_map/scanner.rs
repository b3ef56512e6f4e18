//! The lenient scanner of RON's syntax that builds a [`SourceMap`]: it
//! follows structs, lists, maps, tuples and scalars, and stops, without
//! positions, where the text is not RON it can follow.

use super::*;

/// Deepest nesting the scanner follows; deeper documents get no positions
/// (RON itself refuses them with an error).
pub(super) const MAX_DEPTH: usize = 200;

pub(super) struct Scanner<'a> {
    pub(super) bytes: &'a [u8],
    pub(super) pos: usize,
    pub(super) depth: usize,
}

impl Scanner<'_> {
    /// The bytes from the position on (empty at the end).
    pub(super) fn rest(&self) -> &[u8] {
        self.bytes.get(self.pos..).unwrap_or(&[])
    }

    /// Moves on by `n` bytes, never past the end: every slice the scanner
    /// takes then stays inside the document, whatever its bytes.
    pub(super) fn advance(&mut self, n: usize) {
        self.pos = self.pos.saturating_add(n).min(self.bytes.len());
    }

    pub(super) fn peek(&self) -> Option<u8> {
        self.bytes.get(self.pos).copied()
    }

    pub(super) fn skip_trivia(&mut self) {
        loop {
            match (self.peek(), self.bytes.get(self.pos + 1).copied()) {
                (Some(b), _) if b.is_ascii_whitespace() => self.advance(1),
                (Some(b'/'), Some(b'/')) => {
                    while self.peek().is_some_and(|b| b != b'\n') {
                        self.advance(1);
                    }
                }
                (Some(b'/'), Some(b'*')) => {
                    let mut depth = 0usize;
                    while self.pos < self.bytes.len() {
                        if self.rest().starts_with(b"/*") {
                            depth += 1;
                            self.advance(2);
                        } else if self.rest().starts_with(b"*/") {
                            depth = depth.saturating_sub(1);
                            self.advance(2);
                            if depth == 0 {
                                break;
                            }
                        } else {
                            self.advance(1);
                        }
                    }
                }
                _ => return,
            }
        }
    }

    /// Skips `#![enable(…)]` lines.
    pub(super) fn skip_attributes(&mut self) {
        loop {
            self.skip_trivia();
            if !self.rest().starts_with(b"#!") {
                return;
            }
            while self.peek().is_some_and(|b| b != b']') {
                self.advance(1);
            }
            self.advance(1);
        }
    }

    pub(super) fn eat(&mut self, byte: u8) -> bool {
        self.skip_trivia();
        if self.peek() == Some(byte) {
            self.advance(1);
            true
        } else {
            false
        }
    }

    pub(super) fn identifier(&mut self) -> Option<String> {
        let start = self.pos;
        while self
            .peek()
            .is_some_and(|b| b.is_ascii_alphanumeric() || b == b'_')
        {
            self.advance(1);
        }
        (self.pos > start)
            .then(|| String::from_utf8_lossy(&self.bytes[start..self.pos]).into_owned())
    }

    /// A string literal's contents (the scanner is at its opening quote or `r`).
    pub(super) fn string(&mut self) -> Option<String> {
        if self.peek() == Some(b'r') {
            self.advance(1);
            let mut hashes = 0;
            while self.peek() == Some(b'#') {
                hashes += 1;
                self.advance(1);
            }
            if self.peek() != Some(b'"') {
                return None;
            }
            self.advance(1);
            let start = self.pos;
            let mut close = vec![b'"'];
            close.extend(std::iter::repeat_n(b'#', hashes));
            while self.pos < self.bytes.len() && !self.rest().starts_with(&close) {
                self.advance(1);
            }
            let contents = String::from_utf8_lossy(&self.bytes[start..self.pos]).into_owned();
            self.advance(close.len());
            return Some(contents);
        }
        self.advance(1); // opening quote
        let mut out = Vec::new();
        while let Some(b) = self.peek() {
            self.advance(1);
            match b {
                b'"' => return Some(String::from_utf8_lossy(&out).into_owned()),
                b'\\' => {
                    if let Some(escaped) = self.peek() {
                        self.advance(1);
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

    pub(super) fn value(&mut self) -> Option<Node> {
        if self.depth >= MAX_DEPTH {
            return None;
        }
        self.depth += 1;
        let node = self.value_inner();
        self.depth -= 1;
        node
    }

    pub(super) fn value_inner(&mut self) -> Option<Node> {
        self.skip_trivia();
        let start = self.pos;
        match self.peek()? {
            b'(' => {
                self.advance(1);
                let children = self.parenthesised()?;
                Some(Node {
                    start,
                    end: self.pos,
                    children,
                })
            }
            b'[' => {
                self.advance(1);
                let children = self.sequence(b']')?;
                Some(Node {
                    start,
                    end: self.pos,
                    children,
                })
            }
            b'{' => {
                self.advance(1);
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
                self.advance(1);
                while self.peek().is_some_and(|b| b != b'\'') {
                    if self.peek() == Some(b'\\') {
                        self.advance(1);
                    }
                    self.advance(1);
                }
                self.advance(1);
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
                    self.advance(1);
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
                    self.advance(1);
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
    pub(super) fn parenthesised(&mut self) -> Option<Vec<(Slot, Node)>> {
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

    pub(super) fn sequence(&mut self, close: u8) -> Option<Vec<(Slot, Node)>> {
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

    pub(super) fn map(&mut self) -> Option<Vec<(Slot, Node)>> {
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
