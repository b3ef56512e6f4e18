//! Lip sync from Rhubarb Lip Sync's JSON (`rhubarb -f json`): its mouth
//! cues become stepped timeline keys of a parameter whose key values are
//! named after the mouth shapes.
//!
//! Rhubarb writes `{"metadata": {…}, "mouthCues": [{"start", "end",
//! "value"}, …]}` with the six basic shapes `A`–`F` and the optional `G`,
//! `H` and `X`. A cue's shape is the parameter's key of that name; an
//! optional shape the parameter does not name falls back as Rhubarb's own
//! `getBasicShape` does, `G` → `A` and `H` → `C`, except `X` (idle), which
//! goes to the parameter's rest value: the rest drawing is the idle mouth.

use super::format::{Interpolation, KeyDef, ParameterDef};
use serde::Deserialize;

/// One cue: from `start` to `end` seconds, mouth shape `value`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub struct MouthCue {
    /// Seconds.
    pub start: f64,
    /// Seconds.
    pub end: f64,
    /// The mouth shape, `A`–`H` or `X`.
    pub value: String,
}

#[derive(Deserialize)]
struct RhubarbFile {
    #[serde(rename = "mouthCues")]
    mouth_cues: Vec<MouthCue>,
}

/// Reads Rhubarb's JSON; the message says what is wrong (serde_json's,
/// with line and column).
pub fn read_cues(text: &str) -> Result<Vec<MouthCue>, String> {
    let file: RhubarbFile = serde_json::from_str(text).map_err(|e| {
        format!("not Rhubarb Lip Sync JSON (`rhubarb -f json`, with \"mouthCues\"): {e}")
    })?;
    for (i, cue) in file.mouth_cues.iter().enumerate() {
        if !cue.start.is_finite() || !cue.end.is_finite() || cue.end < cue.start {
            return Err(format!(
                "mouthCues[{i}]: start {} and end {} are not a time span",
                cue.start, cue.end
            ));
        }
        if i > 0 && cue.start < file.mouth_cues[i - 1].start {
            return Err(format!(
                "mouthCues[{i}]: starts at {} before the cue before it ({})",
                cue.start,
                file.mouth_cues[i - 1].start
            ));
        }
    }
    Ok(file.mouth_cues)
}

/// The basic shape a missing extended shape falls back to (Rhubarb's
/// `getBasicShape`: G, the F/V mouth, → A; H, the L mouth, → C).
fn fallback(shape: &str) -> Option<&'static str> {
    match shape {
        "G" => Some("A"),
        "H" => Some("C"),
        _ => None,
    }
}

/// The value of mouth shape `shape` on `parameter`.
pub fn shape_value(parameter: &ParameterDef, shape: &str) -> Result<f64, String> {
    let valid = matches!(shape, "A" | "B" | "C" | "D" | "E" | "F" | "G" | "H" | "X");
    if !valid {
        return Err(format!(
            "mouth shape {shape:?} is not one of Rhubarb's (A–H, X)"
        ));
    }
    if let Some(&v) = parameter.names.get(shape) {
        return Ok(v);
    }
    if shape == "X" {
        return Ok(parameter.rest);
    }
    if let Some(&v) = fallback(shape).and_then(|f| parameter.names.get(f)) {
        return Ok(v);
    }
    let named: Vec<&str> = parameter.names.iter().map(|(n, _)| n).collect();
    Err(format!(
        "parameter {:?} has no key named {shape:?}{} (its key names: {})",
        parameter.name,
        fallback(shape).map_or(String::new(), |f| format!(" or {f:?}")),
        if named.is_empty() {
            "none".to_string()
        } else {
            named.join(", ")
        }
    ))
}

/// Stepped keys of `parameter` for `cues`, shifted by `offset` seconds: one
/// key at each cue's start whose shape differs from the one before; and
/// the time the last cue ends (shifted).
pub fn cue_keys(
    parameter: &ParameterDef,
    cues: &[MouthCue],
    offset: f64,
) -> Result<(Vec<KeyDef>, f64), String> {
    let mut keys: Vec<KeyDef> = Vec::with_capacity(cues.len());
    for (i, cue) in cues.iter().enumerate() {
        let value =
            shape_value(parameter, &cue.value).map_err(|e| format!("mouthCues[{i}]: {e}"))?;
        if keys.last().is_some_and(|k| k.value == value) {
            continue;
        }
        let time = cue.start + offset;
        if keys.last().is_some_and(|k| time <= k.time) {
            continue;
        }
        keys.push(KeyDef::new(time, value, Interpolation::Step));
    }
    let end = cues.last().map_or(offset, |c| c.end + offset);
    Ok((keys, end))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::ordered_map::OrderedMap;

    fn mouth() -> ParameterDef {
        let names = ["A", "B", "C", "D", "E", "F"]
            .iter()
            .enumerate()
            .map(|(i, n)| (n.to_string(), (i + 1) as f64))
            .collect();
        ParameterDef {
            name: "mouth".into(),
            min: 0.0,
            max: 6.0,
            rest: 0.0,
            keys: (1..=6).map(f64::from).collect(),
            names: OrderedMap(names),
        }
    }

    #[test]
    fn cues_become_stepped_keys_with_rhubarbs_fallbacks() {
        let text = r#"{"metadata": {"duration": 1.0}, "mouthCues": [
            {"start": 0.0, "end": 0.2, "value": "X"},
            {"start": 0.2, "end": 0.4, "value": "B"},
            {"start": 0.4, "end": 0.5, "value": "G"},
            {"start": 0.5, "end": 0.7, "value": "H"},
            {"start": 0.7, "end": 1.0, "value": "X"}]}"#;
        let cues = read_cues(text).unwrap();
        let (keys, end) = cue_keys(&mouth(), &cues, 0.5).unwrap();
        let got: Vec<(f64, f64)> = keys.iter().map(|k| (k.time, k.value)).collect();
        // X → rest 0; B = 2; G → A = 1; H → C = 3; X → 0.
        assert_eq!(
            got,
            vec![(0.5, 0.0), (0.7, 2.0), (0.9, 1.0), (1.0, 3.0), (1.2, 0.0)]
        );
        assert!(keys.iter().all(|k| k.interpolation == Interpolation::Step));
        assert_eq!(end, 1.5);
    }

    #[test]
    fn bad_cues_and_unknown_shapes_say_where() {
        assert!(
            read_cues("{\"mouthCues\": 3}")
                .unwrap_err()
                .contains("line 1")
        );
        let back = r#"{"mouthCues": [{"start": 1, "end": 0.5, "value": "A"}]}"#;
        assert!(read_cues(back).unwrap_err().starts_with("mouthCues[0]"));
        let q = MouthCue {
            start: 0.0,
            end: 1.0,
            value: "Q".into(),
        };
        let e = cue_keys(&mouth(), &[q], 0.0).unwrap_err();
        assert_eq!(
            e,
            "mouthCues[0]: mouth shape \"Q\" is not one of Rhubarb's (A–H, X)"
        );
        let mut few = mouth();
        few.names.0.truncate(1);
        let c = MouthCue {
            start: 0.0,
            end: 1.0,
            value: "H".into(),
        };
        let e = cue_keys(&few, &[c], 0.0).unwrap_err();
        assert!(
            e.contains("no key named \"H\" or \"C\" (its key names: A)"),
            "{e}"
        );
    }
}
