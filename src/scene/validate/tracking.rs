//! The `tracking` section checked: the head's part is a part, each
//! binding names a parameter of the scene, ranges are finite and not
//! empty, filters and loss times positive.

use super::*;
use crate::scene::format::{AxisBindingDef, SmoothingDef, TrackingDef};

/// The `tracking` section, when present.
pub(super) fn validate_tracking(scene: &SceneDef, problems: &mut Problems) {
    let Some(tracking) = &scene.tracking else {
        return;
    };
    let TrackingDef {
        head,
        parameters,
        smoothing,
        parameter_smoothing,
        loss,
    } = tracking;
    let at = |rest: &[PathKey]| -> Vec<PathKey> {
        let mut path = vec![Field("tracking")];
        path.extend_from_slice(rest);
        path
    };
    if let Some(part) = &head.part
        && !scene.parts.iter().any(|p| p == part)
    {
        problems.report(
            at(&[Field("head"), Field("part")]),
            format!("tracking head part {part:?} is not one of the scene's parts"),
        );
    }
    for (name, axis) in [
        ("yaw", &head.yaw),
        ("pitch", &head.pitch),
        ("roll", &head.roll),
    ] {
        check_axis(axis, &at(&[Field("head"), Field(name)]), problems);
    }
    check_smoothing(smoothing, &at(&[Field("smoothing")]), problems);
    check_smoothing(
        parameter_smoothing,
        &at(&[Field("parameter_smoothing")]),
        problems,
    );
    for (field, value) in [("hold", loss.hold), ("ease", loss.ease)] {
        if !(value.is_finite() && value >= 0.0) {
            problems.report(
                at(&[Field("loss"), Field(field)]),
                format!("tracking loss {field} must be a number of seconds ≥ 0, got {value}"),
            );
        }
    }
    for (k, binding) in parameters.iter().enumerate() {
        let path = at(&[Field("parameters"), Index(k)]);
        let sub = |f: &'static str| {
            let mut p = path.clone();
            p.push(Field(f));
            p
        };
        if !scene.parameters.iter().any(|p| p.name == binding.parameter) {
            problems.report(
                sub("parameter"),
                format!(
                    "tracking binding {k} drives parameter {:?}, which the scene does not declare",
                    binding.parameter
                ),
            );
        }
        if binding.source.trim().is_empty() {
            problems.report(
                sub("source"),
                format!("tracking binding {k} has an empty source name"),
            );
        }
        check_range("input", binding.input, &sub("input"), problems);
        if let Some(output) = binding.output {
            check_range("output", output, &sub("output"), problems);
        }
        if let Some(s) = &binding.smoothing {
            check_smoothing(s, &sub("smoothing"), problems);
        }
    }
}

fn check_axis(axis: &AxisBindingDef, path: &[PathKey], problems: &mut Problems) {
    let sub = |f: &'static str| {
        let mut p = path.to_vec();
        p.push(Field(f));
        p
    };
    check_range("input", axis.input, &sub("input"), problems);
    check_range("output", axis.output, &sub("output"), problems);
    if let Some(s) = &axis.smoothing {
        check_smoothing(s, &sub("smoothing"), problems);
    }
}

/// A range: two finite numbers, different.
fn check_range(what: &str, (a, b): (f64, f64), path: &[PathKey], problems: &mut Problems) {
    if !(a.is_finite() && b.is_finite()) || a == b {
        problems.report(
            path.to_vec(),
            format!("tracking {what} range must be two different finite numbers, got ({a}, {b})"),
        );
    }
}

fn check_smoothing(s: &SmoothingDef, path: &[PathKey], problems: &mut Problems) {
    let SmoothingDef::OneEuro {
        min_cutoff,
        beta,
        derivative_cutoff,
    } = *s
    else {
        return;
    };
    for (name, value, zero_ok) in [
        ("min_cutoff", min_cutoff, false),
        ("beta", beta, true),
        ("derivative_cutoff", derivative_cutoff, false),
    ] {
        let good = value.is_finite() && (value > 0.0 || (zero_ok && value == 0.0));
        if !good {
            let bound = if zero_ok { "≥ 0" } else { "> 0" };
            problems.report(
                path.to_vec(),
                format!("tracking smoothing {name} must be a number {bound}, got {value}"),
            );
        }
    }
}
