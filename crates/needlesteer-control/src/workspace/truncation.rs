//! The safe truncation of proposals to the workspace (Section V-D).
//!
//! A proposal `t([0, D])` is admitted only if it provably stays inside the workspace
//! bounds and outside every obstacle. `D` is found by the paper's recursive bisection:
//! on `I = [d0, d1]`, if the interval bounding box of the segment
//! ([`Helix::segment_aabb`]) is safe, all of `I` is; if `|I| < tol` we cannot rule out a
//! collision and stop at `I`'s lower end; otherwise we bisect, recurse on the lower half,
//! and on the upper half only if the lower half was entirely safe. The result is
//! conservative: every admitted point is safe, though up to `tol` of safe insertion may
//! be given up before a boundary.
//!
//! Lengths are in the controller's unit (default `r`), in world coordinates.

use super::region::Workspace;
use needlesteer_math::{Helix, Pose};
use std::ops::Range;

/// Most interval boxes one truncation may examine (a bound on worst-case latency).
pub const MAX_BOXES: usize = 256;

/// How a truncation resolves the boundary and what clearance it keeps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Truncation {
    /// Bisection tolerance: up to about this much safe insertion may be given up before
    /// a boundary (the controller uses its `ε`).
    pub tolerance: f64,
    /// Clearance kept from every obstacle (not from the bounds: the needle enters
    /// through a face), `≥ 0`.
    pub margin: f64,
}

impl Workspace {
    /// The Section V-D truncation: the largest `D ∈ [d0, d1]` (`span = d0..d1`) found by
    /// bisection to `how.tolerance` such that the helix segment `t([d0, D])`, started at
    /// world pose `start`, provably stays inside the bounds and keeps a clearance of at
    /// least `how.margin ≥ 0` from every obstacle. Returns `d0` if nothing can be
    /// admitted. `boxes` counts the bounding boxes examined.
    pub fn truncate(
        &self,
        start: &Pose,
        helix: &Helix,
        span: Range<f64>,
        how: &Truncation,
        boxes: &mut u64,
    ) -> f64 {
        let Range { start: d0, end: d1 } = span;
        let (tol, margin) = (how.tolerance, how.margin);
        if self.is_unbounded() {
            return d1;
        }
        // The recursion of Section V-D, run as adaptive stepping: `lo` is proven safe up
        // to itself; a rejected box is halved, an accepted one lets the next box double.
        // Both stop at the same criterion (a rejected box narrower than `tol`), but this
        // order needs O(1) rejected boxes per accepted one, not O(log), so paths that
        // run close to a boundary stay cheap.
        //
        // Worst-case latency is bounded: after `MAX_BOXES` boxes the segment is cut at the
        // last proven point, which is conservative (paths that run along a boundary, where
        // boxes must shrink to the clearance, are cut short rather than searched long).
        let mut lo = d0;
        let mut w = d1 - d0;
        let mut used = 0;
        while lo < d1 && used < MAX_BOXES {
            let hi = (lo + w).min(d1);
            used += 1;
            let b = helix.segment_aabb(lo, hi).transformed(start);
            if self.admits_box(&b, margin) {
                lo = hi;
                w *= 2.0;
            } else if hi - lo < tol {
                break;
            } else {
                w = 0.5 * (hi - lo);
            }
        }
        *boxes += used as u64;
        lo
    }
}
