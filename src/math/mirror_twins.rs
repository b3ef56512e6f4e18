//! A left/right symmetric model's twins: which shape (and which part) is
//! the mirror image of which.
//!
//! The model is symmetric under the reflection X: (x, y, z) ↦ (−x, y, z)
//! with every shape swapped for its twin τ(s) (an unpaired shape is its own
//! twin). Its image at (θ, −ψ) is then the horizontal mirror M of its image
//! at (θ, ψ) with the twins swapped: shape s at the mirrored view is
//! M · (drawing of τ(s) in the source view), at the depth and with the
//! visibility τ(s) has there. One drawn side view so serves both sides.
//!
//! A shape *alone* (an off-centre lock of hair, a parting: found by
//! [`super::mirror_match`]) has no counterpart on the other side and is not
//! its own mirror image either: mirroring it would move it across the
//! model. At the mirrored views it is carried from its nearest drawn view
//! with what it lies on instead (see [`super::orientation_space`]).

/// The twin of every shape and every part; τ(τ(s)) = s.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct MirrorTwins {
    /// Per shape: its twin's index (itself when unpaired).
    pub shapes: Vec<usize>,
    /// Per part: its twin part's index (itself when unpaired).
    pub parts: Vec<usize>,
    /// Per shape: alone, with no mirror image (its own twin, but not
    /// mirrored). Empty or short: none alone.
    pub lone: Vec<bool>,
}

impl MirrorTwins {
    /// Every shape and part its own twin.
    pub fn unpaired(shapes: usize, parts: usize) -> Self {
        Self {
            shapes: (0..shapes).collect(),
            parts: (0..parts).collect(),
            lone: Vec::new(),
        }
    }

    /// Whether shape `s` is alone (see the module docs).
    pub fn is_lone(&self, s: usize) -> bool {
        self.lone.get(s).copied().unwrap_or(false)
    }

    /// The twin of shape `s` (itself when out of range).
    pub fn shape(&self, s: usize) -> usize {
        self.shapes.get(s).copied().unwrap_or(s)
    }

    /// The twin of part `p` (itself when out of range).
    pub fn part(&self, p: usize) -> usize {
        self.parts.get(p).copied().unwrap_or(p)
    }

    /// The twin of unit `u` in the rows "shapes, then parts" of `shape_count` shapes.
    pub fn unit(&self, u: usize, shape_count: usize) -> usize {
        if u < shape_count {
            self.shape(u)
        } else {
            shape_count + self.part(u - shape_count)
        }
    }

    /// Whether both maps are involutions onto their own range (τ(τ(i)) = i).
    pub fn is_involution(&self) -> bool {
        let ok = |map: &[usize]| map.iter().enumerate().all(|(i, &t)| map.get(t) == Some(&i));
        ok(&self.shapes) && ok(&self.parts)
    }

    /// The twins of a model made of the shapes `kept` only (increasing
    /// indices): a shape whose twin was dropped becomes its own twin.
    pub fn restricted(&self, kept: &[usize]) -> Self {
        let new_index = |s: usize| kept.iter().position(|&k| k == s);
        Self {
            shapes: kept
                .iter()
                .enumerate()
                .map(|(i, &s)| new_index(self.shape(s)).unwrap_or(i))
                .collect(),
            parts: self.parts.clone(),
            lone: kept.iter().map(|&s| self.is_lone(s)).collect(),
        }
    }

    /// The pairs (a, b), a < b, of shapes that are each other's twins.
    pub fn shape_pairs(&self) -> Vec<(usize, usize)> {
        self.shapes
            .iter()
            .enumerate()
            .filter(|&(s, &t)| s < t)
            .map(|(s, &t)| (s, t))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn twins_map_units_and_survive_dropping_shapes() {
        let twins = MirrorTwins {
            shapes: vec![1, 0, 2, 4, 3],
            parts: vec![1, 0, 2],
            lone: vec![false, false, true],
        };
        assert!(twins.is_involution());
        assert_eq!(twins.shape_pairs(), vec![(0, 1), (3, 4)]);
        // Units: 5 shapes, then parts.
        assert_eq!(twins.unit(3, 5), 4);
        assert_eq!(twins.unit(5, 5), 6);
        assert_eq!(twins.unit(7, 5), 7);
        // Keeping shapes 0, 2, 3: 0's twin (1) is gone, 3's twin (4) too.
        let kept = twins.restricted(&[0, 2, 3]);
        assert_eq!(kept.shapes, vec![0, 1, 2]);
        assert_eq!(kept.lone, vec![false, true, false]);
        assert!(kept.is_lone(1) && !kept.is_lone(7));
        let broken = MirrorTwins {
            shapes: vec![1, 2, 0],
            parts: vec![],
            lone: Vec::new(),
        };
        assert!(!broken.is_involution());
    }
}
