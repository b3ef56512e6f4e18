//! Which elements of different views are one shape.

use super::*;

/// Groups the elements of all views into shapes: two elements of different
/// views are one shape when they have the same id, the same qualified name
/// (groups and label, `RightEye/iris`), or the same name shown by an editor
/// (label, else id) when that name is used once in each of their views. A
/// group never takes two elements of one view. Returns a shape key per
/// element, per view.
pub(super) fn match_elements(views: &[&[Element]]) -> Vec<Vec<usize>> {
    // How often each plain name occurs in each view, counted once.
    let name_counts: Vec<HashMap<&str, usize>> = views
        .iter()
        .map(|els| {
            let mut counts = HashMap::new();
            for name in els.iter().filter_map(Element::display_name) {
                *counts.entry(name).or_insert(0) += 1;
            }
            counts
        })
        .collect();
    let unique_in_view = |v: usize, name: &str| name_counts[v].get(name) == Some(&1);
    let all: Vec<(usize, &Element)> = views
        .iter()
        .enumerate()
        .flat_map(|(v, els)| els.iter().map(move |e| (v, e)))
        .collect();
    // Qualified names built once, not once per compared pair.
    let qualified: Vec<Option<String>> = all.iter().map(|(_, e)| e.qualified_name()).collect();
    let mut parent: Vec<usize> = (0..all.len()).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for a in 0..all.len() {
        for b in a + 1..all.len() {
            let ((va, ea), (vb, eb)) = (all[a], all[b]);
            let same_id = !ea.id.is_empty() && ea.id == eb.id;
            let same_qualified = qualified[a].is_some() && qualified[a] == qualified[b];
            let same_name = match (ea.display_name(), eb.display_name()) {
                (Some(a), Some(b)) => a == b && unique_in_view(va, a) && unique_in_view(vb, b),
                _ => false,
            };
            if va == vb || !(same_id || same_qualified || same_name) {
                continue;
            }
            let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
            if ra == rb {
                continue;
            }
            let views_of = |r: usize, parent: &mut [usize]| -> Vec<usize> {
                (0..all.len())
                    .filter(|&i| root(parent, i) == r)
                    .map(|i| all[i].0)
                    .collect()
            };
            let (in_a, in_b) = (views_of(ra, &mut parent), views_of(rb, &mut parent));
            if in_a.iter().any(|v| in_b.contains(v)) {
                continue;
            }
            parent[rb] = ra;
        }
    }
    let mut keys = Vec::with_capacity(views.len());
    let mut i = 0;
    for els in views {
        keys.push(
            (0..els.len())
                .map(|_| {
                    let k = root(&mut parent, i);
                    i += 1;
                    k
                })
                .collect(),
        );
    }
    keys
}
