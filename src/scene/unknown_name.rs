//! The one message for a name a scene does not have, wherever it is met
//! (a scene file, the command line, the Bevy API).

/// `unknown KIND "name" (the scene's KINDs: a, b)`, or `unknown KIND
/// "name" (the scene has no KINDs)`; `kinds` is the plural.
pub fn unknown_name<'a>(
    kind: &str,
    kinds: &str,
    name: &str,
    known: impl IntoIterator<Item = &'a str>,
) -> String {
    let known: Vec<&str> = known.into_iter().collect();
    if known.is_empty() {
        format!("unknown {kind} {name:?} (the scene has no {kinds})")
    } else {
        format!(
            "unknown {kind} {name:?} (the scene's {kinds}: {})",
            known.join(", ")
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_the_culprit_and_what_there_is() {
        assert_eq!(
            unknown_name("part", "parts", "Tail", ["Body", "Head"]),
            "unknown part \"Tail\" (the scene's parts: Body, Head)"
        );
        assert_eq!(
            unknown_name("parameter", "parameters", "blink", []),
            "unknown parameter \"blink\" (the scene has no parameters)"
        );
    }
}
