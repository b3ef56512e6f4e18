//! Re-indexing of a contour's samples: a cyclic shift, optionally reversed.
//!
//! A derived contour reads its i-th sample from index m(i) of its source:
//! m(i) = (i + s) mod N, or m(i) = (s − i) mod N when reversed. Mirroring a
//! contour flips its winding, so a mirrored contour is read reversed to stay
//! counter-clockwise.

use super::{DMat2, DVec2};

/// The map i ↦ (i + shift) mod len, or i ↦ (shift − i) mod len when `reversed`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IndexMap {
    /// Read the source backwards.
    pub reversed: bool,
    /// The cyclic offset s, in [0, len).
    pub shift: usize,
    /// The number of samples N.
    pub len: usize,
}

impl IndexMap {
    /// m(i) = i.
    pub fn identity(len: usize) -> Self {
        Self {
            reversed: false,
            shift: 0,
            len,
        }
    }

    /// m(i) = (i + shift) mod len, with `shift` taken modulo len.
    pub fn shifted(shift: i64, len: usize) -> Self {
        Self {
            reversed: false,
            shift: modulo(shift, len),
            len,
        }
    }

    /// m(i) = (shift − i) mod len.
    pub fn reversed(shift: i64, len: usize) -> Self {
        Self {
            reversed: true,
            shift: modulo(shift, len),
            len,
        }
    }

    /// The source index of sample `i`.
    #[inline]
    pub fn map(&self, i: usize) -> usize {
        if self.reversed {
            (self.shift + self.len - i % self.len) % self.len
        } else {
            (i + self.shift) % self.len
        }
    }

    /// The composition i ↦ self.map(inner.map(i)): read through `inner` first.
    pub fn after(self, inner: IndexMap) -> IndexMap {
        let (s1, s2) = (self.shift as i64, inner.shift as i64);
        match (self.reversed, inner.reversed) {
            (false, false) => Self::shifted(s1 + s2, self.len),
            (false, true) => Self::reversed(s1 + s2, self.len),
            (true, false) => Self::reversed(s1 - s2, self.len),
            (true, true) => Self::shifted(s1 - s2, self.len),
        }
    }
}

impl IndexMap {
    /// out\[i\] += m · source\[self.map(i)\] for every i < len, as two
    /// contiguous runs (no modulo per sample): forwards, source[s..] then
    /// source[..s]; reversed, source[..=s] then source[s+1..], both backwards.
    pub fn add_mapped(&self, m: DMat2, source: &[DVec2], out: &mut [DVec2]) {
        let n = self.len.min(source.len()).min(out.len());
        if n == 0 {
            return;
        }
        let s = self.shift % n;
        let add = |out: &mut [DVec2], source: &mut dyn Iterator<Item = &DVec2>| {
            for (o, p) in out.iter_mut().zip(source) {
                *o += m * *p;
            }
        };
        let (head, tail) = out[..n].split_at_mut(if self.reversed { s + 1 } else { n - s });
        if self.reversed {
            add(head, &mut source[..=s].iter().rev());
            add(tail, &mut source[s + 1..n].iter().rev());
        } else {
            add(head, &mut source[s..n].iter());
            add(tail, &mut source[..s].iter());
        }
    }
}

fn modulo(value: i64, len: usize) -> usize {
    if len == 0 {
        0
    } else {
        value.rem_euclid(len as i64) as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn composition_equals_reading_twice() {
        let n = 7;
        let maps = [
            IndexMap::identity(n),
            IndexMap::shifted(3, n),
            IndexMap::shifted(-2, n),
            IndexMap::reversed(0, n),
            IndexMap::reversed(5, n),
        ];
        for a in maps {
            for b in maps {
                let composed = a.after(b);
                for i in 0..n {
                    assert_eq!(composed.map(i), a.map(b.map(i)), "{a:?} after {b:?} at {i}");
                }
            }
        }
    }

    #[test]
    fn adding_in_runs_equals_adding_through_the_map() {
        let n = 7;
        let source: Vec<DVec2> = (0..n)
            .map(|i| DVec2::new(i as f64, 10.0 * i as f64))
            .collect();
        let m = DMat2::from_cols_array(&[2.0, 0.5, -1.0, 3.0]);
        for map in [
            IndexMap::identity(n),
            IndexMap::shifted(3, n),
            IndexMap::shifted(6, n),
            IndexMap::reversed(0, n),
            IndexMap::reversed(4, n),
            IndexMap::reversed(6, n),
        ] {
            let mut out = vec![DVec2::ONE; n];
            map.add_mapped(m, &source, &mut out);
            for (i, o) in out.iter().enumerate() {
                assert_eq!(*o, DVec2::ONE + m * source[map.map(i)], "{map:?} at {i}");
            }
        }
    }

    #[test]
    fn reversed_open_map_runs_from_the_last_sample() {
        let m = IndexMap::reversed(4, 5);
        assert_eq!(
            (0..5).map(|i| m.map(i)).collect::<Vec<_>>(),
            vec![4, 3, 2, 1, 0]
        );
    }
}
