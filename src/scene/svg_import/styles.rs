//! Each view's own style of a shape: where a view paints a shape otherwise
//! than the view that made it (another fill or stroke colour or width, a
//! fill or stroke in some views only), the shape gets per-view `styles`.
//! Shapes painted alike in every view get none, so such a scene is what it
//! was before views had styles of their own.

use super::*;
use crate::scene::format::ViewStyleDef;

/// Two stroke widths closer than this share of the larger are the same
/// (the views' transforms scale them by different float factors).
const SAME_WIDTH: f64 = 1e-3;

/// How one view paints a shape: its fill (where the shape can be filled)
/// and its stroke (colour, width in model units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct ViewPaint {
    pub(super) fill: Option<Color>,
    pub(super) stroke: Option<(Color, f64)>,
}

impl ViewPaint {
    /// The paint of `style` on a shape, its stroke width in model units
    /// (`scale` per page pixel, as [`new_shape`] makes the outline).
    pub(super) fn of(style: &Style, scale: f64) -> Self {
        Self {
            fill: style.fill,
            stroke: style
                .stroke
                .map(|(c, w)| (c, if w > 0.0 { w * scale } else { scale })),
        }
    }
}

/// Gives each shape the styles of the views that paint it otherwise than
/// its own fill and outline; `paints[s]` holds shape `s`'s paint in each
/// view it is drawn in, as (view, paint). A shape stroked in some views
/// only takes its outline from the first of them. Returns, per shape that
/// got styles, what differs (`side fills it`, …) for the import's warning.
pub(super) fn per_view_styles(
    views: &[SvgView],
    shapes: &mut [ShapeDef],
    materials: &[MaterialDef],
    paints: &[Vec<(usize, ViewPaint)>],
) -> Vec<String> {
    let mut differing = Vec::new();
    for (shape, paints) in shapes.iter_mut().zip(paints) {
        let Some(&(_, first)) = paints.first() else {
            continue;
        };
        if paints.iter().all(|(_, p)| same_paint(p, &first)) {
            continue;
        }
        let base = materials
            .iter()
            .find(|m| m.name == shape.material)
            .map_or(Color::BLACK, |m| m.base_color);
        if shape.outline.is_none()
            && let Some((color, width)) = paints.iter().find_map(|(_, p)| p.stroke)
        {
            shape.outline = Some(OutlineDef {
                width,
                color,
                units: StrokeUnits::Model,
            });
        }
        let fillable = shape.closed || shape.open_fill;
        let filled = fillable && (!shape.closed || shape.filled);
        let mut notes = Vec::new();
        for &(v, paint) in paints {
            let mut def = ViewStyleDef::default();
            let view = &views[v].name;
            match paint.fill.filter(|_| fillable) {
                Some(c) => {
                    if c != base {
                        def.fill = Some(c);
                    }
                    if !filled {
                        def.fill_opacity = Some(1.0);
                        notes.push(format!("{view} fills it"));
                    } else if c != base {
                        notes.push(format!("{view}: another fill colour"));
                    }
                }
                None if filled => {
                    def.fill_opacity = Some(0.0);
                    notes.push(format!("{view} does not fill it"));
                }
                None => {}
            }
            match (paint.stroke, &shape.outline) {
                (Some((color, width)), Some(outline)) => {
                    if color != outline.color {
                        def.stroke = Some(color);
                    }
                    if !same_width(width, outline.width) {
                        def.stroke_width = Some(width);
                    }
                    if def.stroke.is_some() || def.stroke_width.is_some() {
                        notes.push(format!("{view}: another stroke"));
                    }
                }
                (None, Some(_)) => {
                    def.stroke_opacity = Some(0.0);
                    notes.push(format!("{view} does not stroke it"));
                }
                _ => {}
            }
            if def != ViewStyleDef::default() {
                shape.styles.0.push((view.clone(), def));
            }
        }
        if !shape.styles.is_empty() {
            differing.push(format!("{} ({})", shape.name, notes.join(", ")));
        }
    }
    differing
}

fn same_width(a: f64, b: f64) -> bool {
    (a - b).abs() <= SAME_WIDTH * a.abs().max(b.abs())
}

fn same_paint(a: &ViewPaint, b: &ViewPaint) -> bool {
    a.fill == b.fill
        && match (a.stroke, b.stroke) {
            (Some((ca, wa)), Some((cb, wb))) => ca == cb && same_width(wa, wb),
            (None, None) => true,
            _ => false,
        }
}
