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
    // The elements that share a key with each element: buckets by id,
    // qualified name and plain name (unique in its view), so the pairs
    // compared are those that can match, not all of them (10⁵ elements).
    let mut buckets: HashMap<(u8, &str), Vec<usize>> = HashMap::new();
    for (i, (v, e)) in all.iter().enumerate() {
        if !e.id.is_empty() {
            buckets.entry((0, e.id.as_str())).or_default().push(i);
        }
        if let Some(q) = &qualified[i] {
            buckets.entry((1, q.as_str())).or_default().push(i);
        }
        if let Some(name) = e.display_name().filter(|n| unique_in_view(*v, n)) {
            buckets.entry((2, name)).or_default().push(i);
        }
    }
    let mut partners: Vec<Vec<usize>> = vec![Vec::new(); all.len()];
    for members in buckets.values() {
        for (k, &a) in members.iter().enumerate() {
            partners[a].extend(members[k + 1..].iter().filter(|&&b| all[b].0 != all[a].0));
        }
    }
    let mut parent: Vec<usize> = (0..all.len()).collect();
    // The views each root's group holds.
    let mut views_of: Vec<Vec<usize>> = all.iter().map(|(v, _)| vec![*v]).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    // In the order of the pairs (a, b), a < b, as every pair was once
    // compared: the first match a group can take wins.
    for (a, mut bs) in partners.into_iter().enumerate() {
        bs.sort_unstable();
        bs.dedup();
        for b in bs {
            let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
            if ra == rb || views_of[ra].iter().any(|v| views_of[rb].contains(v)) {
                continue;
            }
            parent[rb] = ra;
            let moved = std::mem::take(&mut views_of[rb]);
            views_of[ra].extend(moved);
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
