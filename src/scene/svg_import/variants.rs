//! Variant files: `--view NAME=PITCH,YAW@PARAM=VALUE[,PARAM=VALUE…]:FILE`.
//!
//! A variant file is read and matched like one more page of key view NAME
//! (same ids or labels as that view's drawing; placed on the page as that
//! view is, so a shape drawn at the same place is unchanged). Its shapes
//! become `variants` of the view's shapes at those values; a shape the
//! file leaves out keeps its rest drawing; a shape the view lacks is
//! revealed by the variant ([`super::reveal`]). Every parameter met is
//! declared with rest 0 and the range spanned by 0 and its values; a value
//! that is not a number is a key *name* (Rhubarb's mouth shapes `A`…`H`),
//! numbered 1, 2, … in alphabetical order.

use super::*;
use crate::scene::format::{ParameterDef, VariantDef};
use crate::scene::ordered_map::OrderedMap;

/// One variant file: drawings of key view `view` at parameter values.
#[derive(Clone, Debug)]
pub struct SvgVariant {
    /// The key view it varies.
    pub view: String,
    /// (parameter, value as written: a number or a key name), in order.
    pub at: Vec<(String, String)>,
    /// The file, as named in messages.
    pub file: String,
    /// The SVG document.
    pub text: String,
}

impl SvgVariant {
    /// `front@mouth_open=1`: how messages (and the matching) name it.
    pub fn label(&self) -> String {
        let at: Vec<String> = self.at.iter().map(|(p, v)| format!("{p}={v}")).collect();
        format!("{}@{}", self.view, at.join(","))
    }
}

/// The index of the key view `variant` varies.
pub(super) fn source_view(views: &[SvgView], variant: &SvgVariant) -> Result<usize, ImportError> {
    views
        .iter()
        .position(|v| v.name == variant.view)
        .ok_or_else(|| {
            let names: Vec<&str> = views.iter().map(|v| v.name.as_str()).collect();
            ImportError {
                file: Some(variant.file.clone()),
                message: format!(
                    "a variant of view {:?}, which no plain --view NAME=PITCH,YAW:FILE gives (the views: {})",
                    variant.view,
                    names.join(", ")
                ),
            }
        })
}

/// Moves every shape's drawings on the variant pages (`pages`, one per
/// file of `variants`) into its `variants` (a shape the view lacks first
/// revealed, see [`super::reveal`]), and returns the parameters met and
/// each page's values.
pub(super) fn move_variants(
    shapes: &mut [ShapeDef],
    views: &[SvgView],
    variants: &[SvgVariant],
    pages: &[SvgView],
) -> Result<(Vec<ParameterDef>, Vec<OrderedMap<f64>>), ImportError> {
    let parameters = declare_parameters(variants)?;
    let value = |p: &str, text: &str| {
        let def = parameters.iter().find(|d| d.name == p)?;
        def.value_of(text)
    };
    let values: Vec<OrderedMap<f64>> = variants
        .iter()
        .map(|variant| {
            let at = variant.at.iter();
            OrderedMap(
                at.filter_map(|(p, v)| value(p, v).map(|x| (p.clone(), x)))
                    .collect(),
            )
        })
        .collect();
    super::reveal::reveal_new_shapes(shapes, variants, pages);
    for shape in shapes.iter_mut() {
        let drawn_in: Vec<String> = shape.contours.0.iter().map(|(v, _)| v.clone()).collect();
        let mut kept = Vec::with_capacity(shape.contours.len());
        for (view, data) in std::mem::take(&mut shape.contours.0) {
            let Some(i) = pages.iter().position(|p| p.name == view) else {
                kept.push((view, data));
                continue;
            };
            let variant = &variants[i];
            let drawn = drawn_in.contains(&variant.view);
            if !drawn {
                let rest = views.iter().find(|v| v.name == variant.view);
                return Err(ImportError {
                    file: Some(variant.file.clone()),
                    message: format!(
                        "shape {:?} is not drawn in view {:?}{} and its drawing here could not be read to reveal it",
                        shape.name,
                        variant.view,
                        rest.map_or(String::new(), |r| format!(" ({})", r.file))
                    ),
                });
            }
            // Shown or hidden as at rest unless the page says otherwise (a
            // clip path is hidden; a revealed shape shows).
            let hidden_here = shape.hidden.contains(&view);
            let hidden_at_rest = shape.hidden.contains(&variant.view);
            shape.variants.push(VariantDef {
                view: variant.view.clone(),
                at: values[i].clone(),
                contour: data,
                hidden: (hidden_here != hidden_at_rest).then_some(hidden_here),
            });
        }
        shape.contours.0 = kept;
        shape.hidden.retain(|v| !pages.iter().any(|p| p.name == *v));
        shape
            .styles
            .0
            .retain(|(v, _)| !pages.iter().any(|p| p.name == *v));
    }
    Ok((parameters, values))
}

/// The parameters the variants name: rest 0, keys their values, the range
/// spanned by 0 and the keys; key names numbered 1, 2, … alphabetically.
fn declare_parameters(variants: &[SvgVariant]) -> Result<Vec<ParameterDef>, ImportError> {
    let mut order: Vec<String> = Vec::new();
    for (p, _) in variants.iter().flat_map(|v| &v.at) {
        if !order.contains(p) {
            order.push(p.clone());
        }
    }
    let mut defs = Vec::with_capacity(order.len());
    for name in order {
        let written: Vec<(&str, &SvgVariant)> = variants
            .iter()
            .flat_map(|v| v.at.iter().map(move |a| (a, v)))
            .filter(|((p, _), _)| *p == name)
            .map(|((_, value), v)| (value.as_str(), v))
            .collect();
        let numbers: Vec<Option<f64>> = written
            .iter()
            .map(|(text, _)| text.parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect();
        let mut keys: Vec<f64> = Vec::new();
        let mut names = OrderedMap::default();
        if numbers.iter().all(Option::is_some) {
            keys = numbers
                .into_iter()
                .flatten()
                .filter(|&x| x != 0.0)
                .collect();
            keys.sort_by(f64::total_cmp);
            keys.dedup();
        } else if let Some((text, variant)) = written
            .iter()
            .zip(&numbers)
            .find(|(_, n)| n.is_some())
            .map(|(w, _)| w)
        {
            return Err(ImportError {
                file: Some(variant.file.clone()),
                message: format!(
                    "{name}={text}: parameter {name:?} is given both numbers and key names; use one or the other"
                ),
            });
        } else {
            let mut labels: Vec<&str> = written.iter().map(|(t, _)| *t).collect();
            labels.sort_unstable();
            labels.dedup();
            for (i, label) in labels.iter().enumerate() {
                let value = (i + 1) as f64;
                keys.push(value);
                names.0.push((label.to_string(), value));
            }
        }
        let min = keys.iter().copied().fold(0.0, f64::min);
        let max = keys.iter().copied().fold(0.0, f64::max);
        if min == max {
            let (_, variant) = written[0];
            return Err(ImportError {
                file: Some(variant.file.clone()),
                message: format!(
                    "{name}=0 is the rest value, which the view's own file draws; give the variant another value"
                ),
            });
        }
        defs.push(ParameterDef {
            name,
            min,
            max,
            rest: 0.0,
            keys,
            names,
        });
    }
    Ok(defs)
}
