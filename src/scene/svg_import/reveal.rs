//! Shapes a variant file reveals, and the paint orders variant files change.
//!
//! **Revealed shapes.** A shape drawn in a variant file but not in its
//! view's own file (teeth and a tongue in `mouth_open`) is revealed by the
//! variant ([`crate::scene::reveal`]): hidden at rest in that view, its
//! rest drawing grown from its container among the shapes that view's own
//! file draws.
//!
//! **Paint orders.** A revealed shape joins its view's `order` after the
//! nearest shape before it in the variant file (before the nearest after
//! it when none is). A variant file whose paint order puts two shapes the
//! other way round from the view's `order` gives the view a
//! [`VariantOrderDef`] at its values: its shapes back to front.

use super::*;
use crate::scene::format::VariantOrderDef;
use crate::scene::ordered_map::OrderedMap;
use crate::scene::reveal::grown_rest_drawing;

/// Gives every shape drawn on a variant page (`pages[i]`, of key view
/// `variants[i].view`) but not in that view a rest drawing there, hidden
/// (see the module docs). Pages with fewer parameters are read first, so a
/// shape a single parameter reveals grows from that one's drawing.
pub(super) fn reveal_new_shapes(
    shapes: &mut [ShapeDef],
    variants: &[SvgVariant],
    pages: &[SvgView],
) {
    let mut by_terms: Vec<usize> = (0..pages.len()).collect();
    by_terms.sort_by_key(|&i| (variants[i].at.len(), i));
    // Shapes drawn in their view's own file: the only possible containers.
    let drawn_at_rest: Vec<Vec<bool>> = shapes
        .iter()
        .map(|s| {
            variants
                .iter()
                .map(|v| s.contours.get(&v.view).is_some())
                .collect()
        })
        .collect();
    for &i in &by_terms {
        let (page, view) = (&pages[i].name, &variants[i].view);
        for s in 0..shapes.len() {
            if drawn_at_rest[s][i] || shapes[s].contours.get(view).is_some() {
                continue;
            }
            let Some(drawn) = shapes[s].contours.get(page) else {
                continue;
            };
            // A container unchanged by the page is its rest drawing there.
            let containers = shapes
                .iter()
                .enumerate()
                .filter(|&(t, c)| t != s && drawn_at_rest[t][i] && c.closed)
                .filter_map(|(_, c)| {
                    let rest = c.contours.get(view)?;
                    Some((c.contours.get(page).unwrap_or(rest).as_str(), rest.as_str()))
                });
            let Some(rest) = grown_rest_drawing(drawn, containers) else {
                continue;
            };
            let shape = &mut shapes[s];
            shape.contours.0.push((view.clone(), rest));
            if !shape.hidden.contains(view) {
                shape.hidden.push(view.clone());
            }
        }
    }
}

/// Puts every shape on a variant page that its view's order lacks into
/// that order (see the module docs); returns the pages whose paint order
/// puts two shapes the other way round from their view's, with that order.
/// `orders` holds each rest view's order (first) and each page's (after),
/// by shape index; `sources[i]` is page i's view.
pub(super) fn swapped_orders(
    orders: &mut [Vec<usize>],
    sources: &[usize],
) -> Vec<(usize, Vec<usize>)> {
    let rest = orders.len() - sources.len();
    let mut swapped_pages = Vec::new();
    for (i, &view) in sources.iter().enumerate() {
        let page = orders[rest + i].clone();
        let order = &mut orders[view];
        for (k, &s) in page.iter().enumerate() {
            if order.contains(&s) {
                continue;
            }
            let position = |x: &usize| order.iter().position(|y| y == x);
            let before = page[..k].iter().rev().find_map(position);
            let after = page[k + 1..].iter().find_map(position);
            let at = match (before, after) {
                (Some(b), _) => b + 1,
                (None, Some(a)) => a,
                (None, None) => order.len(),
            };
            order.insert(at, s);
        }
        let rank = |s: usize| order.iter().position(|&x| x == s);
        let swapped = page.iter().enumerate().any(|(k, &a)| {
            page[k + 1..]
                .iter()
                .any(|&b| matches!((rank(a), rank(b)), (Some(ra), Some(rb)) if ra > rb))
        });
        if swapped {
            swapped_pages.push((i, page));
        }
    }
    swapped_pages
}

/// The [`VariantOrderDef`] of a page's order `page` (shape indices, back to
/// front) at `at`, naming `shapes`.
pub(super) fn variant_order(
    shapes: &[ShapeDef],
    page: &[usize],
    at: &OrderedMap<f64>,
) -> VariantOrderDef {
    VariantOrderDef {
        at: at.clone(),
        order: page.iter().map(|&s| shapes[s].name.clone()).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_revealed_shape_joins_its_views_order_after_its_neighbour_and_a_swap_is_kept() {
        // Rest front: mouth(0), lip(1). Page mouth_open: mouth, tongue(2),
        // teeth(3), lip. Page tongue_out: mouth, teeth, lip, tongue.
        let mut orders = vec![vec![0, 1], vec![0, 2, 3, 1], vec![0, 3, 1, 2]];
        let swapped = swapped_orders(&mut orders, &[0, 0]);
        assert_eq!(orders[0], vec![0, 2, 3, 1]);
        assert_eq!(
            swapped,
            vec![(1, vec![0, 3, 1, 2])],
            "only tongue_out differs"
        );
    }
}
