//! The order in which the helix candidates are searched: nearest the previous selection
//! in twist first, so its neighbours' closest points tighten the bound early.

/// Candidate indices nearest a start index first, ties upward: `start`, `start + 1`,
/// `start − 1`, `start + 2`, … among all of `0..len`, or among an ascending list.
pub(super) struct Outward<'a> {
    live: Option<&'a [u8]>,
    start: usize,
    up: usize,
    down: usize,
    len: usize,
}

impl<'a> Outward<'a> {
    /// Every index of `0..len` (`start < len`).
    pub(super) fn all(len: usize, start: usize) -> Self {
        Self {
            live: None,
            start,
            up: start,
            down: start,
            len,
        }
    }

    /// The entries of `live` (ascending).
    pub(super) fn among(live: &'a [u8], start: usize) -> Self {
        let split = live.partition_point(|&i| usize::from(i) < start);
        Self {
            live: Some(live),
            start,
            up: split,
            down: split,
            len: live.len(),
        }
    }

    fn at(&self, k: usize) -> usize {
        self.live.map_or(k, |l| usize::from(l[k]))
    }
}

impl Iterator for Outward<'_> {
    type Item = usize;

    fn next(&mut self) -> Option<usize> {
        let take_up = self.up < self.len
            && (self.down == 0
                || self.at(self.up) - self.start <= self.start - self.at(self.down - 1));
        if take_up {
            self.up += 1;
            Some(self.at(self.up - 1))
        } else if self.down > 0 {
            self.down -= 1;
            Some(self.at(self.down))
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The candidate order is nearest the start first, ties upward, and a candidate list
    /// keeps the order of the whole range.
    #[test]
    fn outward_order_is_nearest_first() {
        let all: Vec<usize> = Outward::all(6, 2).collect();
        assert_eq!(all, [2, 3, 1, 4, 0, 5]);
        let every: Vec<u8> = (0..10).collect();
        for start in 0..10 {
            let whole: Vec<usize> = Outward::all(10, start).collect();
            assert_eq!(whole, Outward::among(&every, start).collect::<Vec<_>>());
            let live: Vec<u8> = every.iter().copied().filter(|i| i % 3 != 1).collect();
            let kept: Vec<usize> = whole.into_iter().filter(|i| i % 3 != 1).collect();
            assert_eq!(kept, Outward::among(&live, start).collect::<Vec<_>>());
        }
    }
}
