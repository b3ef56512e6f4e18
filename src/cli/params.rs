//! `--param NAME=VALUE` (repeatable) on `render`, `pose`, `export` and
//! `view`, and `export --params NAME=V1,V2,…`: expression parameters by
//! name, a value being a number or one of the parameter's key names.

use super::error::CliError;
use crate::scene::format::{ParameterDef, SceneDef};

/// Splits `NAME=VALUE` (the value unparsed).
pub fn split_assignment(text: &str) -> Result<(String, String), String> {
    match text.split_once('=') {
        Some((name, value)) if !name.trim().is_empty() && !value.trim().is_empty() => {
            Ok((name.trim().to_string(), value.trim().to_string()))
        }
        _ => Err(format!("`{text}` is not NAME=VALUE")),
    }
}

/// The parameter `name` of `scene`, or a usage error naming it and the
/// scene's parameters.
pub fn find_parameter<'a>(
    command: &str,
    option: &str,
    scene: &'a SceneDef,
    name: &str,
) -> Result<(usize, &'a ParameterDef), CliError> {
    scene
        .parameters
        .iter()
        .enumerate()
        .find(|(_, p)| p.name == name)
        .ok_or_else(|| {
            let known = scene.parameters.iter().map(|p| p.name.as_str());
            CliError::usage(
                command,
                format!(
                    "{option}: {}",
                    crate::scene::unknown_name::unknown_name(
                        "parameter",
                        "parameters",
                        name,
                        known
                    )
                ),
            )
        })
}

/// `text` as a value of `def` (a number, or a key name), within its range.
pub fn parameter_value(
    command: &str,
    option: &str,
    def: &ParameterDef,
    text: &str,
) -> Result<f64, CliError> {
    let Some(value) = def.value_of(text).filter(|v| v.is_finite()) else {
        let names: Vec<&str> = def.names.iter().map(|(n, _)| n).collect();
        return Err(CliError::usage(
            command,
            format!(
                "{option}: {}={text} is neither a number nor one of its key names ({})",
                def.name,
                if names.is_empty() {
                    "it has none".to_string()
                } else {
                    names.join(", ")
                }
            ),
        ));
    };
    if !(def.min..=def.max).contains(&value) {
        return Err(CliError::usage(
            command,
            format!(
                "{option}: {}={text} lies outside its range [{}, {}]",
                def.name, def.min, def.max
            ),
        ));
    }
    Ok(value)
}

/// What `assignments` (`NAME=VALUE` each, as `--param` gives them) set:
/// (the parameter's index in the scene's order, its value), in the order
/// given, checked.
pub fn parameter_assignments(
    command: &str,
    scene: &SceneDef,
    assignments: &[String],
) -> Result<Vec<(usize, f64)>, CliError> {
    assignments
        .iter()
        .map(|text| {
            let (name, value) = split_assignment(text)
                .map_err(|m| CliError::usage(command, format!("--param: {m}")))?;
            let (i, def) = find_parameter(command, "--param", scene, &name)?;
            Ok((i, parameter_value(command, "--param", def, &value)?))
        })
        .collect()
}

/// `--params NAME=V1,V2,…` (repeatable): per parameter named, the values
/// to cross with the orientations.
pub fn parameter_series(
    command: &str,
    scene: &SceneDef,
    series: &[String],
) -> Result<Vec<(usize, Vec<f64>)>, CliError> {
    let mut out: Vec<(usize, Vec<f64>)> = Vec::new();
    for text in series {
        let (name, values) = split_assignment(text)
            .map_err(|m| CliError::usage(command, format!("--params: {m}")))?;
        let (i, def) = find_parameter(command, "--params", scene, &name)?;
        if out.iter().any(|(j, _)| *j == i) {
            return Err(CliError::usage(
                command,
                format!("--params: {name} is given twice"),
            ));
        }
        let values = values
            .split(',')
            .map(|v| parameter_value(command, "--params", def, v))
            .collect::<Result<Vec<f64>, _>>()?;
        out.push((i, values));
    }
    Ok(out)
}

/// Every combination of the series' values (the first series varying
/// slowest), each as a full set of values starting from `base`.
pub fn crossed(base: &[f64], series: &[(usize, Vec<f64>)]) -> Vec<Vec<f64>> {
    let mut all = vec![base.to_vec()];
    for (i, values) in series {
        all = all
            .into_iter()
            .flat_map(|combo| {
                values.iter().map(move |&v| {
                    let mut next = combo.clone();
                    next[*i] = v;
                    next
                })
            })
            .collect();
    }
    all
}

/// The parameters as a JSON object `{name: value}`, in the scene's order.
pub fn parameters_json(scene: &SceneDef, values: &[f64]) -> serde_json::Value {
    let names: Vec<String> = scene.parameters.iter().map(|p| p.name.clone()).collect();
    parameters_json_named(&names, values)
}

/// `{name: value}` for parallel `names` and `values`.
pub fn parameters_json_named(names: &[String], values: &[f64]) -> serde_json::Value {
    serde_json::Value::Object(
        names
            .iter()
            .zip(values)
            .map(|(n, v)| (n.clone(), serde_json::json!(v)))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_cross_with_the_first_varying_slowest() {
        let all = crossed(
            &[0.0, 0.0, 5.0],
            &[(0, vec![0.0, 1.0]), (1, vec![0.5, 1.0])],
        );
        assert_eq!(
            all,
            vec![
                vec![0.0, 0.5, 5.0],
                vec![0.0, 1.0, 5.0],
                vec![1.0, 0.5, 5.0],
                vec![1.0, 1.0, 5.0]
            ]
        );
        assert_eq!(
            split_assignment("mouth = A").unwrap(),
            ("mouth".into(), "A".into())
        );
        assert!(split_assignment("mouth").is_err());
    }
}
