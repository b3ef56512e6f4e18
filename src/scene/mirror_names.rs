//! The mirrored name of a left or right shape or group (`LeftEye` ↔
//! `RightEye`, `ear_l` ↔ `ear_r`, `arm.L` ↔ `arm.R`), by which
//! [`super::mirror_pairs`] pairs twins.
//!
//! **Names.** A name is split into segments at `/` (group paths); in each
//! segment a side token is looked for: the words `Left`/`Right` (also
//! `left`/`right`, `LEFT`/`RIGHT`) as a prefix or a suffix that ends (or
//! starts) at a word boundary — a separator `_ . -` or space, a change to
//! capitals, or the segment's end (`LeftEye`, `eye_left`, `eyeLeft`, but not
//! `Cleft`) — and the letters `L`/`R` (`l`/`r`) alone or joined by a
//! separator (`L_eye`, `eye.R`, `ear_l`). The mirrored name swaps the token
//! in every segment, keeping its case.

const SEPARATORS: [char; 4] = ['_', '.', '-', ' '];
const WORDS: [(&str, &str); 3] = [("Left", "Right"), ("left", "right"), ("LEFT", "RIGHT")];
const LETTERS: [(&str, &str); 2] = [("L", "R"), ("l", "r")];

/// The other side of `token`, if it is one of the side words or letters.
fn other_side(token: &str) -> Option<&'static str> {
    WORDS
        .iter()
        .chain(&LETTERS)
        .find_map(|&(l, r)| match token {
            t if t == l => Some(r),
            t if t == r => Some(l),
            _ => None,
        })
}

/// Whether `c` may follow (or precede) a side word of case `word` at a word boundary.
fn boundary(word: &str, c: Option<char>, after: bool) -> bool {
    match c {
        None => true,
        Some(c) if SEPARATORS.contains(&c) || c.is_ascii_digit() => true,
        // `LeftEye`, `eyeLeft`: a capitalised word meets a change of case.
        Some(c) if word.starts_with(char::is_uppercase) && !word.ends_with(char::is_uppercase) => {
            if after {
                c.is_uppercase()
            } else {
                c.is_lowercase()
            }
        }
        // `leftEye`: a lower-case prefix followed by a capital.
        Some(c) if after && word.starts_with(char::is_lowercase) => c.is_uppercase(),
        Some(_) => false,
    }
}

/// `segment` with its side token swapped, if it has one (see the module docs).
pub fn mirrored_segment(segment: &str) -> Option<String> {
    for &(l, r) in &WORDS {
        for word in [l, r] {
            let other = other_side(word)?;
            if let Some(rest) = segment.strip_prefix(word)
                && boundary(word, rest.chars().next(), true)
            {
                return Some(format!("{other}{rest}"));
            }
            if let Some(head) = segment.strip_suffix(word)
                && !head.is_empty()
                && boundary(word, head.chars().next_back(), false)
            {
                return Some(format!("{head}{other}"));
            }
        }
    }
    for &(l, r) in &LETTERS {
        for letter in [l, r] {
            let other = other_side(letter)?;
            if segment == letter {
                return Some(other.to_string());
            }
            if let Some(rest) = segment.strip_prefix(letter)
                && rest.starts_with(SEPARATORS)
            {
                return Some(format!("{other}{rest}"));
            }
            if let Some(head) = segment.strip_suffix(letter)
                && head.ends_with(SEPARATORS)
            {
                return Some(format!("{head}{other}"));
            }
        }
    }
    None
}

/// `name` with the side token of every `/`-separated segment swapped;
/// `None` when no segment has one.
pub fn mirrored_name(name: &str) -> Option<String> {
    let mut any = false;
    let segments: Vec<String> = name
        .split('/')
        .map(|segment| match mirrored_segment(segment) {
            Some(m) => {
                any = true;
                m
            }
            None => segment.to_string(),
        })
        .collect();
    any.then(|| segments.join("/"))
}
