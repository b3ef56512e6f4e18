//! Structure-aware mutations of text inputs: the text is cut into tokens
//! (numbers, words, strings, punctuation, spaces) and edited as a tokenizer
//! would see it — a number swapped for an extreme, a token dropped or
//! repeated, a bracketed section duplicated or deleted, the file truncated
//! (also inside a UTF-8 sequence), random bytes spliced in, brackets
//! unbalanced, nesting deepened — so that most mutants stay close to valid
//! and reach the checks behind the parser.

use super::rng::Rng;

/// Numbers a mutation puts in place of a number.
pub const EXTREME_NUMBERS: &[&str] = &[
    "NaN",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e-308",
    "0",
    "-0",
    "-1",
    "0.0",
    "1e9",
    "4294967296",
    "18446744073709551616",
    "-2147483649",
    "2",
    "3",
    "100000",
    "99999999",
    "0x10",
    "1e",
    ".",
    "-",
    "()",
];

/// Words a mutation puts in place of a word or string.
const WORDS: &[&str] = &[
    "Some",
    "None",
    "true",
    "false",
    "()",
    "[]",
    "{}",
    "\"\"",
    "\"front\"",
    "\"M 0 0 Z\"",
    "\"M 0 0 L 1e308 0 Z\"",
    "\"M NaN 0 L 1 1 Z\"",
    "inf",
    "r#\"",
    "\"\\u{0}\"",
    "#![enable(",
];

/// One token: a byte range of the text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Token {
    start: usize,
    end: usize,
    kind: Kind,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Number,
    Word,
    Str,
    Open,
    Close,
    Other,
}

/// The text's tokens, in order (spaces belong to no token).
fn tokens(text: &[u8]) -> Vec<Token> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let b = text[i];
        let start = i;
        let kind = if b.is_ascii_whitespace() {
            i += 1;
            continue;
        } else if b.is_ascii_digit()
            || (b == b'-' && text.get(i + 1).is_some_and(u8::is_ascii_digit))
        {
            i += 1;
            while i < text.len() && (text[i].is_ascii_alphanumeric() || b".+-_".contains(&text[i]))
            {
                i += 1;
            }
            Kind::Number
        } else if b.is_ascii_alphabetic() || b == b'_' {
            while i < text.len() && (text[i].is_ascii_alphanumeric() || text[i] == b'_') {
                i += 1;
            }
            Kind::Word
        } else if b == b'"' {
            i += 1;
            while i < text.len() && text[i] != b'"' {
                i += if text[i] == b'\\' { 2 } else { 1 };
            }
            i = (i + 1).min(text.len());
            Kind::Str
        } else {
            i += 1;
            match b {
                b'(' | b'[' | b'{' | b'<' => Kind::Open,
                b')' | b']' | b'}' | b'>' => Kind::Close,
                _ => Kind::Other,
            }
        };
        out.push(Token {
            start,
            end: i,
            kind,
        });
    }
    out
}

/// The token that closes the bracket opened by token `open`, if any.
fn matching_close(tokens: &[Token], open: usize) -> Option<usize> {
    let mut depth = 0usize;
    for (k, t) in tokens.iter().enumerate().skip(open) {
        match t.kind {
            Kind::Open => depth += 1,
            Kind::Close => {
                depth -= 1;
                if depth == 0 {
                    return Some(k);
                }
            }
            _ => {}
        }
    }
    None
}

fn splice(text: &[u8], start: usize, end: usize, with: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(text.len() + with.len());
    out.extend_from_slice(&text[..start]);
    out.extend_from_slice(with);
    out.extend_from_slice(&text[end..]);
    out
}

/// One mutant of `text`: one to four edits.
pub fn mutate(text: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut out = text.to_vec();
    for _ in 0..1 + rng.below(4) {
        out = mutate_once(&out, rng);
    }
    out
}

fn mutate_once(text: &[u8], rng: &mut Rng) -> Vec<u8> {
    let toks = tokens(text);
    let any = |rng: &mut Rng| toks.get(rng.below(toks.len())).copied();
    let of_kind = |rng: &mut Rng, kind: Kind| {
        let chosen: Vec<&Token> = toks.iter().filter(|t| t.kind == kind).collect();
        (!chosen.is_empty()).then(|| *chosen[rng.below(chosen.len())])
    };
    match rng.below(11) {
        // A number swapped for an extreme.
        0..=2 => match of_kind(rng, Kind::Number) {
            Some(t) => splice(text, t.start, t.end, rng.pick(EXTREME_NUMBERS).as_bytes()),
            None => text.to_vec(),
        },
        // A word or a string swapped.
        3 => {
            let kind = if rng.below(2) == 0 {
                Kind::Word
            } else {
                Kind::Str
            };
            match of_kind(rng, kind) {
                Some(t) => splice(text, t.start, t.end, rng.pick(WORDS).as_bytes()),
                None => text.to_vec(),
            }
        }
        // A token dropped, or repeated.
        4 => match any(rng) {
            Some(t) if rng.below(2) == 0 => splice(text, t.start, t.end, b""),
            Some(t) => {
                let copy = text[t.start..t.end].to_vec();
                splice(text, t.end, t.end, &copy)
            }
            None => text.to_vec(),
        },
        // A bracketed section duplicated (a shape twice), or deleted.
        5..=6 => {
            let opens: Vec<usize> = (0..toks.len())
                .filter(|&k| toks[k].kind == Kind::Open)
                .collect();
            let Some(&open) = opens.get(rng.below(opens.len())) else {
                return text.to_vec();
            };
            let Some(close) = matching_close(&toks, open) else {
                return text.to_vec();
            };
            let (start, end) = (toks[open].start, toks[close].end);
            if rng.below(3) == 0 {
                splice(text, start, end, b"")
            } else {
                let mut copy = text[start..end].to_vec();
                copy.extend_from_slice(b", ");
                splice(text, start, start, &copy)
            }
        }
        // Truncated anywhere, inside a UTF-8 sequence too.
        7 => text[..rng.below(text.len() + 1)].to_vec(),
        // Random bytes spliced in.
        8 => {
            let at = rng.below(text.len() + 1);
            let bytes: Vec<u8> = (0..1 + rng.below(4))
                .map(|_| rng.next_u64() as u8)
                .collect();
            splice(text, at, at, &bytes)
        }
        // A bracket unbalanced.
        9 => {
            let kind = if rng.below(2) == 0 {
                Kind::Open
            } else {
                Kind::Close
            };
            match of_kind(rng, kind) {
                Some(t) => splice(text, t.start, t.end, b""),
                None => text.to_vec(),
            }
        }
        // Nesting deepened: a value wrapped in many brackets.
        _ => match any(rng) {
            Some(t) => {
                let depth = 1 + rng.below(300);
                let mut with = "(".repeat(depth).into_bytes();
                with.extend_from_slice(&text[t.start..t.end]);
                with.extend(")".repeat(depth).bytes());
                splice(text, t.start, t.end, &with)
            }
            None => text.to_vec(),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_cover_numbers_words_strings_and_brackets() {
        let text = br#"(a: -1.5e3, b: "x \" y", c: [1])"#;
        let kinds: Vec<Kind> = tokens(text).iter().map(|t| t.kind).collect();
        use Kind::*;
        assert_eq!(
            kinds,
            [
                Open, Word, Other, Number, Other, Word, Other, Str, Other, Word, Other, Open,
                Number, Close, Close
            ]
        );
        let toks = tokens(text);
        assert_eq!(matching_close(&toks, 0), Some(toks.len() - 1));
        assert_eq!(&text[toks[3].start..toks[3].end], b"-1.5e3");
    }

    #[test]
    fn mutants_are_reproducible_and_differ_from_the_seed() {
        let seed = include_bytes!("../../../assets/scenes/turtle.scene.ron");
        let (mut a, mut b) = (Rng::new(3), Rng::new(3));
        let changed = (0..50)
            .filter(|_| {
                let m = mutate(seed, &mut a);
                assert_eq!(m, mutate(seed, &mut b));
                m != seed
            })
            .count();
        assert!(changed >= 40, "{changed} of 50 mutants changed the text");
    }
}
