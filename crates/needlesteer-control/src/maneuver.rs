//! The alternating-twist maneuver of Section IV-D.
//!
//! One cycle is a full turn of the helix with twist `+φ` (insertion `2π r cos θ`)
//! followed by a full turn with `−φ`, where `θ = atan(r φ)`. After each full turn the tip
//! is displaced by `(±2π r sin θ cos²θ, 0, 2π r sin²θ cos θ)` with its orientation
//! unchanged, so a cycle moves the tip by `(0, 0, 4π r sin²θ cos θ)` over an insertion of
//! `4π r cos θ`: nearly straight ahead, filling the wedge-shaped gap of the constant-twist
//! reachable set along `z`. The proposal is an endless repetition of cycles, truncated by
//! the search horizon and by distance bounds.
//!
//! The maneuver has a **phase**: the insertion already executed within the current
//! cycle, in `[0, 4π r cos θ)`. The controller keeps it across iterations while it keeps
//! selecting the maneuver, so the executed path really alternates (if it restarted every
//! refresh, the executed path would just be the `+φ` helix).

use crate::workspace::point_segment_distance;
use crate::ControlError;
use nalgebra::{Point3, Vector3};
use needlesteer_math::{ClosestPoint, Helix, HelixQuery, Pose, SearchStats};

/// Safety cap on the number of maneuver segments examined in one search: with the
/// default twist bound a segment is `0.2 r` long, so this is about 800 r of maneuver,
/// and far targets skip whole cycles before it counts. It bounds one step's time
/// whatever the twist bound: at 1e9 / r a segment is 6e-9 r long, and only the cap
/// keeps the segments examined per iteration from growing with the twist bound.
const MAX_SEGMENTS: usize = 4_096;

/// What a maneuver closest-point search looks for (lengths in the controller's unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ManeuverSearch {
    /// Where in its cycle the maneuver starts (insertion into the cycle).
    pub phase: f64,
    /// Longest insertion considered.
    pub horizon: f64,
    /// Best distance known so far: only closer points are returned.
    pub upper: f64,
    /// A point must beat `upper` by more than this.
    pub tolerance: f64,
    /// Whether `limit` may cut segments short (a bounded workspace). When it cannot,
    /// whole cycles that provably cannot beat `upper` are skipped at once, so a far
    /// target costs no more than a near one.
    pub bounded: bool,
}

/// The best point of one maneuver search so far, the bound it sets, and the
/// instrumentation.
struct Found<'s> {
    upper: f64,
    best: Option<ClosestPoint>,
    stats: &'s mut SearchStats,
}

/// The full turns after the first segment (`first` over `len0`), starting with
/// `second`, and the target `p1` in the frame at the end of the first segment.
struct Turns<'m> {
    first: &'m Helix,
    len0: f64,
    second: &'m Helix,
    p1: Point3<f64>,
}

/// Where a full turn after the first segment starts: its offset in the frame at the end
/// of the first segment, and its insertion along the whole maneuver.
#[derive(Debug, Clone, Copy)]
struct TurnStart {
    offset: Vector3<f64>,
    start: f64,
}

/// The alternating-twist maneuver at twist rate `±φ` (Section IV-D).
#[derive(Debug, Clone)]
pub struct Maneuver {
    plus: Helix,
    minus: Helix,
    turn: f64,
    /// The displacements of one full turn of `plus` and of `minus` (pure translations).
    plus_turn: Vector3<f64>,
    minus_turn: Vector3<f64>,
    /// How far from the `z` axis of a segment's start frame the full turns from there
    /// can reach: `2π r sin θ cos²θ + 2a` (see [`Maneuver::lateral_reach`]).
    lateral_reach: f64,
}

/// A lower bound on the distance from `p` to helix `h` over insertions `[0, len]` (both
/// in the helix's start frame, lengths in the helix's unit): the helix point at `d` is
/// at distance `a` from the axis point `h_o + d sin θ h_z`, so by the triangle inequality
/// every point is at least (distance from `p` to the axis segment for `d ∈ [0, len]`)
/// − `a` away. Tight for the maneuver's fast helices, whose radius `a` is tiny.
fn segment_gap(h: &Helix, p: &Point3<f64>, len: f64) -> f64 {
    let (s, c, a) = (h.axial_rate(), h.cos_slope(), h.helix_radius());
    // The axis segment from h_o = (0, −a, 0) along h_z = (cos θ, 0, sin θ) by len·sin θ.
    let start = Point3::new(0.0, -a, 0.0);
    let end = start + Vector3::new(c, 0.0, s) * (len * s);
    point_segment_distance(p, &start, &end) - a
}

impl Maneuver {
    /// The maneuver for radius `r` and twist rate `twist > 0` (rad per unit length).
    pub fn new(radius: f64, twist: f64) -> Result<Self, ControlError> {
        needlesteer_math::positive("maneuver twist", twist)?;
        let plus = Helix::new(radius, twist)?;
        let minus = Helix::new(radius, -twist)?;
        let turn = plus.turn_length();
        let (plus_turn, minus_turn) = (plus.position(turn), minus.position(turn));
        let lateral = plus_turn.xy().norm().max(minus_turn.xy().norm());
        Ok(Self {
            plus,
            minus,
            turn,
            plus_turn,
            minus_turn,
            // A relative 1e-9 of slack covers the rounding of the cycle's lateral
            // displacement, zero in exact arithmetic, over any number of cycles the
            // search examines.
            lateral_reach: (lateral + 2.0 * plus.helix_radius()) * (1.0 + 1e-9) + 1e-9 * turn,
        })
    }

    /// A bound on the lateral reach of whole turns: every point of full turns
    /// alternating between `±φ` from a frame `F` at the start of a turn is within
    /// `2π r sin θ cos²θ + 2a` of `F`'s `z` axis (`a = r cos²θ`, the helix radius).
    /// A point of a helix is at distance `a` from its axis point `(0, −a, 0) + d sin θ ĥ`,
    /// `ĥ = (±cos θ, 0, sin θ)`, so its offset from the `z` axis is at most
    /// `|x₀ ± d sin θ cos θ| + 2a` from a turn starting at lateral offset `x₀`; a `+φ`
    /// turn moves `x` by `+2π r sin θ cos²θ` and a `−φ` turn back, so `x₀` and
    /// `x₀ ± d sin θ cos θ` stay between 0 and that (in length units).
    pub fn lateral_reach(&self) -> f64 {
        self.lateral_reach
    }

    /// Insertion length of one full cycle, `4π r cos θ`.
    pub fn cycle_length(&self) -> f64 {
        2.0 * self.turn
    }

    /// Net displacement of one cycle in the tip frame, `(0, 0, 4π r sin²θ cos θ)`.
    pub fn cycle_displacement(&self) -> Vector3<f64> {
        self.plus_turn + self.minus_turn
    }

    /// Wraps a phase into `[0, cycle_length)`.
    pub fn wrap(&self, phase: f64) -> f64 {
        let p = phase.rem_euclid(self.cycle_length());
        if self.cycle_length() - p < 1e-12 * self.turn {
            0.0
        } else {
            p
        }
    }

    /// The twist rate in force at `phase` and the insertion left before it switches.
    pub fn segment_at(&self, phase: f64) -> (f64, f64) {
        let p = self.wrap(phase);
        // A phase within rounding of the switch point belongs to the next segment, so
        // the remaining length is never (numerically) zero.
        if p < self.turn * (1.0 - 1e-12) {
            (self.plus.twist(), self.turn - p)
        } else {
            (self.minus.twist(), self.cycle_length() - p)
        }
    }

    /// The displacement of one full turn of `helix` (`plus` or `minus`).
    fn turn_of(&self, helix: &Helix) -> Vector3<f64> {
        if std::ptr::eq(helix, &self.plus) {
            self.plus_turn
        } else {
            self.minus_turn
        }
    }

    /// The helix in force at `phase`.
    fn helix_at(&self, phase: f64) -> (&Helix, &Helix) {
        if self.wrap(phase) < self.turn * (1.0 - 1e-12) {
            (&self.plus, &self.minus)
        } else {
            (&self.minus, &self.plus)
        }
    }

    /// Tip position (in the current tip frame) after inserting `d ≥ 0` along the
    /// maneuver from `phase`.
    pub fn position(&self, phase: f64, d: f64) -> Vector3<f64> {
        let (first, second) = self.helix_at(phase);
        let (_, len0) = self.segment_at(phase);
        if d <= len0 {
            return first.position(d);
        }
        let f1: Pose = first.frame(len0);
        let rest = d - len0;
        let cycles = (rest / self.cycle_length()).floor();
        let within = rest - cycles * self.cycle_length();
        let mut local = self.cycle_displacement() * cycles;
        local += if within <= self.turn {
            second.position(within)
        } else {
            self.turn_of(second) + first.position(within - self.turn)
        };
        f1 * Point3::from(local) - Point3::origin()
    }

    /// The closest point of the maneuver trajectory from `search.phase` to `p` (tip
    /// frame), over insertions in `[0, search.horizon]`, if one beats `search.upper` by
    /// more than `search.tolerance`. The returned insertion is measured along the whole
    /// maneuver.
    ///
    /// `limit(start, helix, len)` truncates each segment (Section V-D): given the
    /// segment's start pose in the tip frame, its helix and its length, it returns the
    /// admissible length `≤ len`. The maneuver ends at the first truncated segment.
    pub fn closest(
        &self,
        p: &Point3<f64>,
        search: &ManeuverSearch,
        stats: &mut SearchStats,
        limit: &mut dyn FnMut(&Pose, &Helix, f64) -> f64,
    ) -> Option<ClosestPoint> {
        let ManeuverSearch {
            phase,
            horizon,
            upper,
            tolerance: tol,
            bounded,
        } = *search;
        let (first, second) = self.helix_at(phase);
        let (_, len0) = self.segment_at(phase);
        let mut found = Found {
            upper,
            best: None,
            stats,
        };
        let want0 = len0.min(horizon);
        let l0 = if bounded {
            limit(&Pose::identity(), first, want0)
        } else {
            want0
        };
        if segment_gap(first, p, l0) < found.upper - tol {
            if let Some(c) = HelixQuery::within(first, p, found.upper - tol)
                .and_then(|q| q.closest(0.0, l0, found.upper, tol, found.stats))
            {
                found.upper = c.distance;
                found.best = Some(c);
            }
        } else {
            found.stats.pruned += 1;
        }
        if l0 < want0 {
            return found.best;
        }
        // Later segments are full turns: pure translations in the frame at the end of
        // the first segment (itself a full turn, a translation, at the cycle's start).
        let p1 = if len0 == self.turn {
            p - self.turn_of(first)
        } else {
            first.frame(len0).inverse_transform_point(p)
        };
        // Every later point is within the lateral reach of that frame's z axis.
        if p1.coords.xy().norm() - self.lateral_reach >= found.upper - tol {
            found.stats.pruned += 1;
            return found.best;
        }
        let turns = Turns {
            first,
            len0,
            second,
            p1,
        };
        self.later_turns(&turns, search, &mut found, limit);
        found.best
    }

    /// The frame at the end of the first segment, `first` over `len0` (a translation
    /// when that segment is a full turn).
    fn first_end(&self, first: &Helix, len0: f64) -> Pose {
        if len0 == self.turn {
            Pose::from_parts(
                self.turn_of(first).into(),
                nalgebra::UnitQuaternion::identity(),
            )
        } else {
            first.frame(len0)
        }
    }

    /// The full turns after the first segment, each searched if its gap can still beat
    /// the bound of `found`, until the horizon, a truncated turn, or the target's reach
    /// in `z` ends them.
    fn later_turns(
        &self,
        turns: &Turns,
        search: &ManeuverSearch,
        found: &mut Found,
        limit: &mut dyn FnMut(&Pose, &Helix, f64) -> f64,
    ) {
        let (horizon, tol, bounded) = (search.horizon, search.tolerance, search.bounded);
        let p1 = turns.p1;
        let mut at = TurnStart {
            offset: Vector3::zeros(),
            start: turns.len0,
        };
        let mut helix = turns.second;
        for _ in 0..MAX_SEGMENTS {
            if at.start >= horizon {
                break;
            }
            if !bounded {
                found.stats.pruned += self.skip_cycles(&p1, found.upper - tol, horizon, &mut at);
            }
            let TurnStart { offset, start } = at;
            let local = p1 - offset;
            // Every point of this and all later segments has z ≥ offset.z − turn, and
            // offset.z only grows: stop once that is beyond the target's reach.
            if offset.z - self.turn > p1.z + found.upper {
                break;
            }
            let want = self.turn.min(horizon - start);
            let len = if bounded {
                let f1 = self.first_end(turns.first, turns.len0);
                limit(&(f1 * nalgebra::Translation3::from(offset)), helix, want)
            } else {
                want
            };
            if segment_gap(helix, &local, len) < found.upper - tol {
                let q = HelixQuery::new(helix, &local);
                if let Some(c) = q.closest(0.0, len, found.upper, tol, found.stats) {
                    found.upper = c.distance;
                    found.best = Some(ClosestPoint {
                        distance: c.distance,
                        insertion: start + c.insertion,
                    });
                }
            } else {
                found.stats.pruned += 1;
            }
            if len < want {
                break;
            }
            at.offset += self.turn_of(helix);
            at.start += self.turn;
            helix = if std::ptr::eq(helix, &self.plus) {
                &self.minus
            } else {
                &self.plus
            };
        }
    }

    /// Skips the whole cycles (two segments each, so the helix order is kept) from the
    /// segment starting at `at` (in the frame `f1` at the end of the first segment) that cannot beat
    /// the best point to come. A segment lies in the ball of radius `turn` about its
    /// start, whose `z` grows by `Δz = cycle_displacement().z / 2` per segment. The start
    /// of the cycle nearest the target in `z`, a point of the trajectory, is at a
    /// distance `U` from `p1`, so the best point is within `min(bound, U)`, and a segment
    /// starting at `z ≤ p1.z − min(bound, U) − turn` cannot come closer. Stays before
    /// `horizon`. Returns the number of segments skipped (they count as pruned).
    fn skip_cycles(&self, p1: &Point3<f64>, bound: f64, horizon: f64, at: &mut TurnStart) -> u64 {
        let TurnStart { offset, start } = at;
        let cycle = self.cycle_displacement();
        if !(cycle.z > 0.0 && bound.is_finite()) {
            return 0;
        }
        let by_length = ((horizon - *start) / self.cycle_length() - 1.0).max(0.0);
        let nearest = ((p1.z - offset.z) / cycle.z).floor().clamp(0.0, by_length);
        let reach = bound.min((p1.coords - (*offset + cycle * nearest)).norm());
        // The last segment of a skipped cycle starts half a cycle later; keep one cycle
        // of slack against rounding.
        let room = p1.z - reach - self.turn - offset.z - 2.0 * cycle.z;
        let n = (room / cycle.z).min(nearest).floor();
        if n >= 1.0 {
            *offset += cycle * n;
            *start += self.cycle_length() * n;
            return 2 * n as u64;
        }
        0
    }

    /// The admissible length of the maneuver from `phase` (Section V-D), up to
    /// `horizon`, with each segment truncated by `limit` as in [`Maneuver::closest`].
    pub fn admissible_length(
        &self,
        phase: f64,
        horizon: f64,
        limit: &mut dyn FnMut(&Pose, &Helix, f64) -> f64,
    ) -> f64 {
        let (first, second) = self.helix_at(phase);
        let (_, len0) = self.segment_at(phase);
        let want0 = len0.min(horizon);
        let l0 = limit(&Pose::identity(), first, want0);
        if l0 < want0 || len0 >= horizon {
            return l0;
        }
        let mut pose: Pose = first.frame(len0);
        let mut start = len0;
        let mut helix = second;
        for _ in 0..MAX_SEGMENTS {
            let want = self.turn.min(horizon - start);
            let len = limit(&pose, helix, want);
            start += len;
            if len < want || start >= horizon {
                break;
            }
            pose *= nalgebra::Translation3::from(self.turn_of(helix));
            helix = if std::ptr::eq(helix, &self.plus) {
                &self.minus
            } else {
                &self.plus
            };
        }
        start
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The segment bound never exceeds the true distance to any sampled point of the
    /// segment, for the maneuver's fast helices and slow ones.
    #[test]
    fn segment_gap_is_a_lower_bound() {
        for twist in [31.4, -31.4, 2.0, -0.5, 0.0] {
            let h = Helix::new(1.0, twist).unwrap();
            for (i, p) in [
                Point3::new(0.01, -0.02, 0.1),
                Point3::new(0.5, 0.3, -0.2),
                Point3::new(-0.1, 0.0, 0.25),
                Point3::new(2.0, -1.0, 3.0),
            ]
            .iter()
            .enumerate()
            {
                let len = 0.05 + 0.1 * i as f64;
                let gap = segment_gap(&h, p, len);
                for k in 0..=2000 {
                    let d = len * k as f64 / 2000.0;
                    let dist = (h.position(d) - p.coords).norm();
                    assert!(gap <= dist + 1e-12, "{twist} {p}: gap {gap} > {dist}");
                }
            }
        }
    }

    /// The lateral reach bounds the sampled maneuver from the frame at the end of its
    /// first segment, from either helix and mid-turn phases, and is nearly attained.
    #[test]
    fn lateral_reach_bounds_every_later_turn() {
        for (r, twist) in [(1.0, 10.0), (1.0, 2.0), (0.5, 3.0), (2.0, 0.7)] {
            let m = Maneuver::new(r, twist).unwrap();
            let reach = m.lateral_reach();
            for phase in [0.0, 0.3 * m.turn, m.turn, 1.7 * m.turn] {
                let (first, _) = m.helix_at(phase);
                let (_, len0) = m.segment_at(phase);
                let f1 = first.frame(len0);
                let mut widest = 0.0f64;
                for k in 0..=6000 {
                    let d = len0 + 6.0 * m.cycle_length() * k as f64 / 6000.0;
                    let q = f1.inverse_transform_point(&Point3::from(m.position(phase, d)));
                    let lateral = q.coords.xy().norm();
                    assert!(
                        lateral <= reach,
                        "r {r} φ {twist} phase {phase}: {lateral} > {reach}"
                    );
                    widest = widest.max(lateral);
                }
                assert!(widest >= 0.7 * reach, "r {r} φ {twist}: {widest} ≪ {reach}");
            }
        }
    }

    use needlesteer_math::kinematics::advance;

    /// The maneuver trajectory agrees with integrating the screw exponential segment by
    /// segment, and one cycle returns the orientation with the Section IV-D displacement.
    #[test]
    fn position_matches_screw_integration() {
        let m = Maneuver::new(1.0, 10.0 * std::f64::consts::PI).unwrap();
        let phase = 0.3 * m.cycle_length();
        let mut pose = Pose::identity();
        let mut ph = phase;
        let mut d = 0.0;
        while d < 3.0 {
            let (tw, left) = m.segment_at(ph);
            let step = left.min(0.01);
            pose = advance(&pose, 1.0, tw, step);
            ph += step;
            d += step;
            let want = m.position(phase, d);
            assert!((pose.translation.vector - want).norm() < 1e-9, "d={d}");
        }
        let th = (10.0f64 * std::f64::consts::PI).atan();
        let disp = m.cycle_displacement();
        let want_z = 4.0 * std::f64::consts::PI * th.sin().powi(2) * th.cos();
        assert!((disp - Vector3::new(0.0, 0.0, want_z)).norm() < 1e-12);
        assert!((m.cycle_length() - 4.0 * std::f64::consts::PI * th.cos()).abs() < 1e-12);
    }

    /// Skipping the cycles that cannot win finds the same closest point as visiting
    /// every segment (which would cost a far target every segment up to the cap, in
    /// every iteration, and miss one beyond the cap's reach).
    #[test]
    fn skipping_cycles_finds_the_exhaustive_closest_point() {
        let m = Maneuver::new(1.0, 10.0 * std::f64::consts::PI).unwrap();
        for p in [
            // Within the exhaustive search's reach (MAX_SEGMENTS segments of 0.2 r).
            Point3::new(0.3, -0.2, 300.0),
            Point3::new(-5.0, 4.0, 650.0),
            Point3::new(0.0, 0.0, 40.0),
        ] {
            let search = |bounded| {
                let mut st = SearchStats::default();
                let s = ManeuverSearch {
                    phase: 0.3,
                    horizon: f64::INFINITY,
                    upper: p.coords.norm(),
                    tolerance: 1e-9,
                    bounded,
                };
                (m.closest(&p, &s, &mut st, &mut |_, _, l| l).unwrap(), st)
            };
            let ((skip, fast), (all, slow)) = (search(false), search(true));
            assert!(
                (skip.distance - all.distance).abs() < 1e-9,
                "{skip:?} vs {all:?}"
            );
            assert!(fast.nodes <= slow.nodes, "{fast:?} vs {slow:?}");
        }
    }

    /// The maneuver's closest point agrees with dense sampling of its trajectory.
    #[test]
    fn closest_matches_dense_sampling() {
        let m = Maneuver::new(1.0, 4.0).unwrap();
        for (i, p) in [
            Point3::new(0.1, -0.05, 2.0),
            Point3::new(-0.3, 0.2, 4.5),
            Point3::new(0.0, 0.0, 0.7),
        ]
        .iter()
        .enumerate()
        {
            let phase = i as f64 * 0.4;
            let mut st = SearchStats::default();
            let got = m
                .closest(
                    p,
                    &ManeuverSearch {
                        phase,
                        horizon: 8.0,
                        upper: f64::INFINITY,
                        tolerance: 1e-9,
                        bounded: false,
                    },
                    &mut st,
                    &mut |_, _, l| l,
                )
                .unwrap();
            let mut dense = f64::INFINITY;
            for k in 0..=80_000 {
                let d = 8.0 * k as f64 / 80_000.0;
                dense = dense.min((m.position(phase, d) - p.coords).norm());
            }
            assert!(
                got.distance <= dense + 1e-9,
                "{} vs {}",
                got.distance,
                dense
            );
            let at = (m.position(phase, got.insertion) - p.coords).norm();
            assert!((at - got.distance).abs() < 1e-9);
        }
    }
}
