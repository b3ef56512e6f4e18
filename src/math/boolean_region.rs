//! Boolean shapes (Rivers et al. §4.4): a region built from posed shapes by
//! intersection, union and difference, evaluated at every orientation.
//!
//! Each operand is a closed contour with its fill rule; the result is a set
//! of closed contours whose non-zero winding is the region (outer contours
//! counter-clockwise, holes clockwise, y up). The polygon overlay is the
//! `i_overlay` crate's (exact on a snapped integer grid, robust to touching
//! and overlapping edges), run on the posed sample polygons.

use super::DVec2;
use i_overlay::core::fill_rule::FillRule as OverlayFill;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::simplify::SimplifyShape;
use i_overlay::float::single::SingleFloatOverlay;

/// An expression over shapes, by index.
#[derive(Clone, Debug, PartialEq)]
pub enum BooleanExpr {
    /// The region of shape `i`.
    Shape(usize),
    /// Where every operand is.
    Intersection(Vec<BooleanExpr>),
    /// Where any operand is.
    Union(Vec<BooleanExpr>),
    /// The first without the second.
    Difference(Box<BooleanExpr>, Box<BooleanExpr>),
}

/// A region: closed contours, non-zero rule.
pub type Region = Vec<Vec<DVec2>>;

/// An operand's contour and whether it fills even-odd (else non-zero).
pub type Operand<'a> = (&'a [DVec2], bool);

impl BooleanExpr {
    /// Every shape the expression reads, in order of appearance.
    pub fn shapes(&self) -> Vec<usize> {
        let mut out = Vec::new();
        self.collect(&mut out);
        out
    }

    fn collect(&self, out: &mut Vec<usize>) {
        match self {
            Self::Shape(s) => {
                if !out.contains(s) {
                    out.push(*s);
                }
            }
            Self::Intersection(all) | Self::Union(all) => all.iter().for_each(|e| e.collect(out)),
            Self::Difference(a, b) => {
                a.collect(out);
                b.collect(out);
            }
        }
    }

    /// Whether the shape keeps its own normal field, masked to the region
    /// (intersections and differences), or shades as the region (unions).
    pub fn masks(&self) -> bool {
        !matches!(self, Self::Union(_))
    }

    /// The region, reading each shape's contour through `operand` (a shape
    /// without one, e.g. not posed, is empty).
    pub fn evaluate<'a>(&self, operand: &impl Fn(usize) -> Option<Operand<'a>>) -> Region {
        match self {
            Self::Shape(s) => match operand(*s) {
                // A non-zero contour is read as it is by the overlays (which
                // read non-zero); an even-odd one is resolved first.
                Some((points, false)) if points.len() >= 3 => vec![points.to_vec()],
                Some((points, true)) if points.len() >= 3 => {
                    let contour: Vec<[f64; 2]> = points.iter().map(|p| [p.x, p.y]).collect();
                    from_shapes(contour.simplify_shape(OverlayFill::EvenOdd))
                }
                _ => Vec::new(),
            },
            Self::Intersection(all) => fold(all, operand, OverlayRule::Intersect),
            Self::Union(all) => fold(all, operand, OverlayRule::Union),
            Self::Difference(a, b) => combine(
                &a.evaluate(operand),
                &b.evaluate(operand),
                OverlayRule::Difference,
            ),
        }
    }
}

fn fold<'a>(
    all: &[BooleanExpr],
    operand: &impl Fn(usize) -> Option<Operand<'a>>,
    rule: OverlayRule,
) -> Region {
    let mut parts = all.iter().map(|e| e.evaluate(operand));
    let Some(first) = parts.next() else {
        return Vec::new();
    };
    parts.fold(first, |acc, next| combine(&acc, &next, rule))
}

/// `a` combined with `b` by `rule` (both read non-zero).
pub fn combine(a: &Region, b: &Region, rule: OverlayRule) -> Region {
    let to_raw = |r: &Region| -> Vec<Vec<[f64; 2]>> {
        r.iter()
            .map(|c| c.iter().map(|p| [p.x, p.y]).collect())
            .collect()
    };
    let (a, b) = (to_raw(a), to_raw(b));
    if a.is_empty() {
        return match rule {
            OverlayRule::Union => from_raw(b),
            _ => Vec::new(),
        };
    }
    if b.is_empty() {
        return match rule {
            OverlayRule::Intersect => Vec::new(),
            _ => from_raw(a),
        };
    }
    from_shapes(a.overlay(&b, rule, OverlayFill::NonZero))
}

fn from_raw(contours: Vec<Vec<[f64; 2]>>) -> Region {
    contours
        .into_iter()
        .map(|c| c.into_iter().map(|[x, y]| DVec2::new(x, y)).collect())
        .collect()
}

fn from_shapes(shapes: Vec<Vec<Vec<[f64; 2]>>>) -> Region {
    from_raw(shapes.into_iter().flatten().collect())
}

/// The region's area (outer contours positive, holes negative).
pub fn region_area(region: &Region) -> f64 {
    region.iter().map(|c| super::polygon::signed_area(c)).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: f64, y0: f64, side: f64) -> Vec<DVec2> {
        vec![
            DVec2::new(x0, y0),
            DVec2::new(x0 + side, y0),
            DVec2::new(x0 + side, y0 + side),
            DVec2::new(x0, y0 + side),
        ]
    }

    fn evaluate(expr: &BooleanExpr, shapes: &[Vec<DVec2>]) -> Region {
        expr.evaluate(&|s: usize| shapes.get(s).map(|c| (c.as_slice(), false)))
    }

    #[test]
    fn two_overlapping_squares_combine_to_the_hand_computed_areas() {
        // Unit-free: squares of side 2 overlapping in a 1 × 2 strip.
        let shapes = vec![square(0.0, 0.0, 2.0), square(1.0, 0.0, 2.0)];
        let (a, b) = (BooleanExpr::Shape(0), BooleanExpr::Shape(1));
        let cases = [
            (BooleanExpr::Intersection(vec![a.clone(), b.clone()]), 2.0),
            (BooleanExpr::Union(vec![a.clone(), b.clone()]), 6.0),
            (
                BooleanExpr::Difference(Box::new(a.clone()), Box::new(b.clone())),
                2.0,
            ),
        ];
        for (expr, area) in cases {
            let region = evaluate(&expr, &shapes);
            assert!(
                (region_area(&region) - area).abs() < 1e-6,
                "{expr:?}: {}",
                region_area(&region)
            );
        }
        // A union is one outline, counter-clockwise: no seam inside it.
        let union = evaluate(&BooleanExpr::Union(vec![a, b]), &shapes);
        assert_eq!(union.len(), 1);
        assert!(super::super::polygon::signed_area(&union[0]) > 0.0);
    }

    #[test]
    fn a_hole_is_a_clockwise_contour_and_expressions_nest() {
        let shapes = vec![
            square(0.0, 0.0, 4.0),
            square(1.0, 1.0, 2.0),
            square(1.5, 1.5, 1.0),
        ];
        // 16 − (4 − 1) = 13: the outer square less a ring.
        let ring = BooleanExpr::Difference(
            Box::new(BooleanExpr::Shape(1)),
            Box::new(BooleanExpr::Shape(2)),
        );
        let expr = BooleanExpr::Difference(Box::new(BooleanExpr::Shape(0)), Box::new(ring));
        let region = evaluate(&expr, &shapes);
        assert!((region_area(&region) - 13.0).abs() < 1e-6);
        assert_eq!(region.len(), 3, "outer, hole, island");
        assert!(expr.masks());
        assert_eq!(expr.shapes(), vec![0, 1, 2]);
    }

    #[test]
    fn a_missing_operand_is_empty() {
        let shapes = vec![square(0.0, 0.0, 1.0)];
        let expr = BooleanExpr::Intersection(vec![BooleanExpr::Shape(0), BooleanExpr::Shape(7)]);
        assert!(evaluate(&expr, &shapes).is_empty());
        let expr = BooleanExpr::Union(vec![BooleanExpr::Shape(7), BooleanExpr::Shape(0)]);
        assert!((region_area(&evaluate(&expr, &shapes)) - 1.0).abs() < 1e-9);
    }
}
