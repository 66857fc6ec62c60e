//! Needle insertion: a flexible bevel-tip needle cutting its way through the tissue,
//! solved together with it (SI units).
//!
//! **The needle in the tissue.** The shaft follows the path it has cut: a polyline of
//! material points embedded in the tissue ([`Embedded`], rest coordinates), spaced one
//! needle segment `l` apart, plus the cutting front. The robot clamps the needle in a
//! guide just outside the entry point (two world-fixed points `l` and `2l` behind it),
//! and feeds it through at the insertion speed. The needle's bending energy is the
//! discrete elastic rod energy in its quadratic form,
//! `E_b = Σ_i EI (l_a + l_b)/4 · |κ_i|²`, with the discrete curvature
//! `κ_i = 2/(l_a + l_b) · ((q_{i+1} − q_i)/l_b − (q_i − q_{i−1})/l_a)` at every path
//! vertex with rest neighbour spacings `l_a`, `l_b` (for uniform spacing
//! `E_b = EI/(2 l³) Σ |q_{i+1} − 2 q_i + q_{i−1}|²`, the same energy as
//! discrete elastic rod to second order in the turning angle, `tests/elastic_rod.rs`). The points `q_i` of
//! this energy are tissue points: the mean positions of balls of tissue of radius `R_b`
//! about the path points' rest positions ([`crate::spread`], default 1.25 cm, the
//! tip load's radius), so `E_b` is a function of the tissue's node positions and its
//! gradient, each path point's bending force spread over its ball, enters the tissue's
//! implicit step as [`External`] forces ([`crate::coupling`]): the needle bends the
//! tissue and the tissue bends the needle in one solve. The embedded path itself holds
//! the needle to the cut shape, so a bevel curvature `κ` in a straight needle leaves a
//! moment `EIκ` that the needle's free end hands to the tissue: on the path points
//! themselves a couple of about `±1.2 N` on points 2.5 mm apart, whose displacement has
//! no converged value (Figure 8's target, 1.4 mm from the tip, moved 0.49, 0.57 and
//! 0.70 mm at 12, 16 and 20 hexes per side). A real needle hands it over along the
//! length over which the tissue carries it, `(4 EI/E)^(1/4)` ≈ 1 cm for a rod on a
//! foundation of the tissue's modulus; the balls spread it over about that length.
//! The implicit part is the diagonal `Σ_i s_i |d_i(n)| ‖d_i‖₁ I` per node `n`, where
//! `s_i d_i d_iᵀ ⊗ I` is vertex `i`'s Hessian (`d_i(n) = Σ_a c_a W_a(n)`, the
//! curvature stencil over the balls' node weights): it bounds the Hessian from above
//! (diagonal dominance), so the linearized step stays stable, and it adds nothing to
//! the solver's pattern (the balls' blocks would couple every pair of their nodes and
//! fill the factor). With `R_b = 0` the path points themselves carry the energy and the
//! exact (constant) Hessian is used.
//!
//! **Cutting.** The needle is axially rigid: its tip lies at arc length `L` (the fed
//! length) along the path from the guide. When `L` exceeds the path's current length
//! by `g > 0`, the tip presses on the uncut tissue at the front with force `k_c g`
//! along the tip heading. When that force exceeds the cutting force `F_c`, the front
//! advances by `g − F_c/k_c`: below `F_c` the tip does not advance. The contact force is
//! spread over a ball of tissue of radius `R` about the front ([`crate::spread`],
//! default 1.25 cm): at a point its displacement would grow without bound as the mesh
//! is refined (the open-loop error of Figure 8 grew from 3.3 to 10.3 mm from 8 to 16
//! hexes per side). The bevel makes the
//! cut bend toward the side opposite the bevel: each advance `Δ` turns the heading
//! toward `−b` (`b` the bevel direction, the tip frame's `y`) by `Δ / r_b`; `r_b` is the
//! bevel parameter that [`crate::calibration`] tunes so that free insertion turns with
//! a radius of 5 cm.
//!
//! **The tissue turns the tip.** Between cuts the heading and bevel turn with the
//! tissue around the tip: by the change, over the step, of the tissue's mean rotation
//! over the same ball (the polar rotation of the ball's least-squares deformation
//! gradient, [`Spread::mean_gradient`]). The needle's last segment alone turns with the
//! tissue of one element, and with the bending forces at the path points themselves
//! (`R_b = 0`) that element carries the bending moment of the needle's free end: a
//! couple `±EIκ/l` (about 1.2 N on points 2.5 mm apart at the calibrated curvature),
//! and the rotation under a concentrated couple has no converged value (with the last
//! segment's turn and point bending forces, the
//! free-insertion turning radius was 5.03, 4.92 and 5.27 cm at 12, 16 and 20 hexes per
//! side, Figure 8's open-loop error 3.04, 3.08 and 3.52 mm). The ball's radius is about
//! the length over which the tissue carries that moment, `(4 EI/E)^(1/4)` ≈ 1 cm for a
//! rod on a foundation of the tissue's modulus. Without a ball (`R = 0`) the last
//! segment's turn is used.
//!
//! **Friction.** Along each segment of the cut path, with tangent `t` (the segment's
//! direction), the needle slides relative to the tissue at `u = ν − t·v` (`ν` the
//! insertion speed, `v` the tissue's velocity there). The friction is a line load,
//! integrated over the tets each segment's rest track crosses ([`crate::line`]); the
//! axial force on the tissue per unit length is
//! `μ q₀ sat(u/u₀) + c_v u`: Coulomb friction with coefficient `μ` on the tissue's
//! clamping load `q₀` (normal force per unit length), regularized to stick below the
//! slip speed `u₀`, plus viscous friction `c_v`. (The needle's lateral bending force is
//! not added to the normal load: on a mesh of 1.25 cm elements the embedded path
//! cannot relax high-frequency curvature, and those locked-in forces, up to newtons
//! per segment after maneuvers, would dominate the friction.) Its velocity derivative is
//! treated implicitly (the [`External`] damping blocks). [`Insertion::twist`] turns the
//! bevel at the tip; how much of the base's turn reaches it (shaft torsion) is
//! [`crate::torsion`]'s, applied by the plant.

use crate::coupling::{Accumulator, External, MovingSpring};
use crate::embedding::{locate, Embedded};
use crate::line::segment_quadrature;
use crate::{FemError, Spread, Tissue};
use nalgebra::{Matrix3, Point3, Rotation3, Unit, UnitQuaternion, Vector3};
use needlesteer_math::{non_negative, positive, Pose};

/// Needle and needle–tissue interaction parameters (SI units).
///
/// Serde form (a scene file's `[needle]` table): `cutting_force_n`,
/// `friction_coefficient` and `viscous_friction` (N·s/m²), each optional and `≥ 0`; the
/// other parameters keep their defaults and are not written.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(default, deny_unknown_fields)
)]
pub struct NeedleParams {
    /// Bending stiffness `EI`, N m².
    #[cfg_attr(feature = "serde", serde(skip))]
    pub bending_stiffness: f64,
    /// Needle segment length `l`, m: the spacing of the embedded path points.
    #[cfg_attr(feature = "serde", serde(skip))]
    pub segment: f64,
    /// Bevel cutting radius `r_b`, m: the radius the bevel would cut in a rigid medium.
    #[cfg_attr(feature = "serde", serde(skip))]
    pub bevel_radius: f64,
    /// Minimum cutting force `F_c`, N.
    #[cfg_attr(
        feature = "serde",
        serde(
            rename = "cutting_force_n",
            deserialize_with = "needlesteer_math::de::non_negative"
        )
    )]
    pub cutting_force: f64,
    /// Stick/slip (Coulomb) friction coefficient `μ`.
    #[cfg_attr(
        feature = "serde",
        serde(deserialize_with = "needlesteer_math::de::non_negative")
    )]
    pub friction_coefficient: f64,
    /// Clamping normal load of the tissue on the shaft `q₀`, N/m.
    #[cfg_attr(feature = "serde", serde(skip))]
    pub clamping_load: f64,
    /// Viscous friction `c_v`, N·s/m² (force per unit length per unit slip speed).
    #[cfg_attr(
        feature = "serde",
        serde(deserialize_with = "needlesteer_math::de::non_negative")
    )]
    pub viscous_friction: f64,
    /// Slip speed `u₀` below which the shaft sticks, m/s.
    #[cfg_attr(feature = "serde", serde(skip))]
    pub stick_speed: f64,
    /// Tip contact stiffness `k_c`, N/m.
    #[cfg_attr(feature = "serde", serde(skip))]
    pub contact_stiffness: f64,
    /// Radius `R` of the ball of tissue the tip's contact force is spread over and
    /// whose mean rotation turns the tip, m (`0`: a point load at the front, and the
    /// last segment's turn; see [`crate::spread`] and the module documentation).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub tip_load_radius: f64,
    /// Radius `R_b` of the ball of tissue over which each path point's bending force is
    /// spread, m: the needle's bending energy is that of the polyline through the
    /// balls' mean positions ([`crate::spread`]; `0`: the path points themselves).
    #[cfg_attr(feature = "serde", serde(skip))]
    pub bending_load_radius: f64,
}

impl Default for NeedleParams {
    /// A 0.5 mm nitinol wire (`E = 50 GPa`, `EI = 1.53e-4 N m²`) with 2.5 mm segments,
    /// the calibrated bevel radius, cutting force 1 N, friction coefficient 0.1 on a
    /// clamping load of 100 N/m, viscous friction 200 N·s/m², slip speed 0.1 mm/s,
    /// contact stiffness 2·10⁴ N/m, the tip and bending forces spread over balls of
    /// 1.25 cm.
    fn default() -> Self {
        Self {
            bending_stiffness: crate::needle::wire_bending_stiffness(50e9, 0.5e-3),
            segment: 2.5e-3,
            bevel_radius: CALIBRATED_BEVEL_RADIUS,
            cutting_force: 1.0,
            friction_coefficient: 0.1,
            clamping_load: 100.0,
            viscous_friction: 200.0,
            stick_speed: 1e-4,
            contact_stiffness: 2e4,
            tip_load_radius: TIP_LOAD_RADIUS,
            bending_load_radius: BENDING_LOAD_RADIUS,
        }
    }
}

/// The bevel radius `r_b` (m) that gives a 5 cm turning radius in free insertion into
/// the default tissue on the default mesh ([`crate::mesh::DEFAULT_CELLS`]), found by
/// `needlesteer calibrate-needle --tune` (see [`crate::calibration`]; 4.881 cm tuned, a
/// 4.999 cm turning radius at the rounded value; 4.972 cm on the 8-cell sweep mesh,
/// 5.023 cm on 16 cells).
pub const CALIBRATED_BEVEL_RADIUS: f64 = 0.0488;

/// The default radius of the tip load's support, m: 1.25 cm, where the linear tissue
/// model's strain under the 1 N cutting force, about `F/(E R²)` = 11 % at 60 kPa, is
/// still small (at the needle's own radius, 0.25 mm, the estimate is 270, far outside
/// any linear model).
pub const TIP_LOAD_RADIUS: f64 = 0.0125;

/// The default radius of the bending forces' support, m: the tip load's, about the
/// length `(4 EI/E)^(1/4)` ≈ 1 cm over which the tissue takes the needle's end moment
/// (see the module documentation).
pub const BENDING_LOAD_RADIUS: f64 = TIP_LOAD_RADIUS;

impl NeedleParams {
    /// Checks every value, naming the first bad one.
    pub fn validate(&self) -> Result<(), FemError> {
        positive("bending stiffness", self.bending_stiffness)?;
        positive("needle segment", self.segment)?;
        positive("bevel radius", self.bevel_radius)?;
        non_negative("cutting force", self.cutting_force)?;
        non_negative("friction coefficient", self.friction_coefficient)?;
        non_negative("clamping load", self.clamping_load)?;
        non_negative("viscous friction", self.viscous_friction)?;
        positive("stick speed", self.stick_speed)?;
        positive("contact stiffness", self.contact_stiffness)?;
        non_negative("tip load radius", self.tip_load_radius)?;
        non_negative("bending load radius", self.bending_load_radius)?;
        Ok(())
    }
}

/// A vertex of the needle polyline: a world-fixed guide point or a tissue point.
#[derive(Debug, Clone, Copy)]
enum Vertex {
    Fixed(Point3<f64>),
    Material(Embedded),
}

/// Calls `f(node, weight)` for the node weights that carry the load of polyline vertex
/// `v`: its ball's with a `support`, its tet's without, none for a guide point.
fn for_each_weight(v: &Vertex, support: Option<&Spread>, mut f: impl FnMut(usize, f64)) {
    match (v, support) {
        (Vertex::Material(_), Some(s)) => s.weights().iter().for_each(|&(n, w)| f(n, w)),
        (Vertex::Material(e), None) => {
            e.nodes.iter().zip(&e.weights).for_each(|(&n, &w)| f(n, w));
        }
        (Vertex::Fixed(_), _) => {}
    }
}

/// The sums by node of `lists` (each ascending by node, its nodes distinct), ascending:
/// a node's terms added in the order of the lists (`(t₀ + t₁) + t₂`), as a stable sort
/// of their concatenation would add them.
fn merge_by_node(lists: &[Vec<(usize, f64)>; 3], out: &mut Vec<(usize, f64)>) {
    out.clear();
    let mut at = [0; 3];
    loop {
        let next = (0..3)
            .filter_map(|l| lists[l].get(at[l]).map(|(n, _)| *n))
            .min();
        let Some(n) = next else { break };
        let mut sum: Option<f64> = None;
        for l in 0..3 {
            if let Some(&(m, w)) = lists[l].get(at[l]) {
                if m == n {
                    sum = Some(sum.map_or(w, |s| s + w));
                    at[l] += 1;
                }
            }
        }
        out.extend(sum.map(|s| (n, s)));
    }
}

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// Axial force of the tip on the tissue, N.
    pub tip_force: f64,
    /// Total axial friction force on the shaft, N.
    pub friction_force: f64,
    /// Length cut in this step, m.
    pub cut: f64,
}

/// The measured tip state, in world coordinates (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TipPose {
    /// Tip position, m.
    pub position: Point3<f64>,
    /// Unit heading (the tip frame's `z`).
    pub heading: Vector3<f64>,
    /// Unit bevel direction (the tip frame's `y`), orthogonal to the heading.
    pub bevel: Vector3<f64>,
}

impl TipPose {
    /// The tip frame as a pose (tip frame → world, m): rotation columns `x = y × z`,
    /// `y` = the bevel (made orthogonal to the heading), `z` = the heading.
    pub fn pose(&self) -> Pose {
        let z = self.heading.normalize();
        let y = (self.bevel - z * self.bevel.dot(&z)).normalize();
        let x = y.cross(&z);
        let r = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z]));
        Pose::from_parts(
            self.position.coords.into(),
            UnitQuaternion::from_rotation_matrix(&r),
        )
    }
}

/// A needle being inserted into a tissue.
#[derive(Debug)]
pub struct Insertion {
    /// The tissue.
    tissue: Tissue,
    /// The needle's parameters.
    params: NeedleParams,
    guide: [Point3<f64>; 2],
    /// Committed path points, `l` apart (the first is the entry point).
    path: Vec<Embedded>,
    /// The cutting front beyond the last committed point, and its rest arc length
    /// from it (`< l`).
    front: Option<(Embedded, f64)>,
    /// Fed length `L` past the guide point `l` behind the entry, m.
    feed: f64,
    heading: Vector3<f64>,
    bevel: Vector3<f64>,
    /// Simulated time, s.
    time: f64,
    /// The smallest element volume ratio seen at the start of any step (see
    /// [`Tissue::last_min_volume_ratio`]).
    min_volume_ratio: f64,
    /// The line-load quadrature of each committed segment `path[k] → path[k + 1]`
    /// ([`crate::line::segment_quadrature`]), as far as it has been computed.
    shaft: Vec<Vec<(Embedded, f64)>>,
    /// The bending load's ball about each committed path point's rest position
    /// ([`NeedleParams::bending_load_radius`]), one per point of `path`.
    balls: Vec<Option<Spread>>,
}

impl Insertion {
    /// A needle with its tip touching the tissue at rest point `entry`, heading along
    /// `heading` and with bevel direction `bevel` (made orthogonal to the heading).
    pub fn new(
        tissue: Tissue,
        params: NeedleParams,
        entry: Point3<f64>,
        heading: Vector3<f64>,
        bevel: Vector3<f64>,
    ) -> Result<Self, FemError> {
        params.validate()?;
        let heading = heading
            .try_normalize(1e-12)
            .ok_or(FemError::InvalidParameter {
                name: "insertion heading length",
                value: heading.norm(),
                expected: "a non-zero direction",
            })?;
        let bevel = (bevel - heading * bevel.dot(&heading))
            .try_normalize(1e-9)
            .ok_or(FemError::InvalidParameter {
                name: "bevel direction component normal to the heading",
                value: bevel.norm(),
                expected: "a direction not parallel to the heading",
            })?;
        let p0 = locate(tissue.mesh(), tissue.positions(), &entry, &entry, 1).ok_or(
            FemError::InvalidParameter {
                name: "entry point x",
                value: entry.x,
                expected: "a point of the tissue",
            },
        )?;
        let l = params.segment;
        let min_volume_ratio = tissue.min_volume_ratio();
        let rest = p0.position(&tissue.mesh().nodes);
        let entry_ball = Spread::ball(&tissue, &rest, params.bending_load_radius);
        Ok(Self {
            guide: [entry - heading * (2.0 * l), entry - heading * l],
            path: vec![p0],
            front: None,
            feed: l,
            heading,
            bevel,
            time: 0.0,
            min_volume_ratio,
            tissue,
            params,
            shaft: Vec::new(),
            balls: vec![entry_ball],
        })
    }

    /// The tissue.
    pub fn tissue(&self) -> &Tissue {
        &self.tissue
    }

    /// The needle's parameters.
    pub fn params(&self) -> &NeedleParams {
        &self.params
    }

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The smallest element volume ratio seen at the start of any step (see
    /// [`Tissue::last_min_volume_ratio`]; the ratio at construction before any step).
    pub fn min_volume_ratio(&self) -> f64 {
        self.min_volume_ratio
    }

    /// The needle polyline: guide points, committed points, front; with the rest arc
    /// length of each segment.
    fn vertices(&self) -> (Vec<Vertex>, Vec<f64>) {
        let l = self.params.segment;
        let mut v = vec![Vertex::Fixed(self.guide[0]), Vertex::Fixed(self.guide[1])];
        v.extend(self.path.iter().map(|e| Vertex::Material(*e)));
        let mut seg = vec![l; v.len() - 1];
        if let Some((f, s)) = self.front {
            v.push(Vertex::Material(f));
            seg.push(s);
        }
        (v, seg)
    }

    fn position(&self, v: &Vertex) -> Point3<f64> {
        match v {
            Vertex::Fixed(p) => *p,
            Vertex::Material(e) => e.position(self.tissue.positions()),
        }
    }

    /// World positions of the needle polyline from the guide to the cutting front, m.
    pub fn path_points(&self) -> Vec<Point3<f64>> {
        let (v, _) = self.vertices();
        v.iter().map(|p| self.position(p)).collect()
    }

    /// Rest arc length of the cut path from the entry point to the front, m.
    pub fn cut_length(&self) -> f64 {
        (self.path.len() - 1) as f64 * self.params.segment + self.front.map_or(0.0, |(_, s)| s)
    }

    /// The needle's bending energy `E_b` at the current tissue positions, J: that of
    /// the polyline through the bending load's balls ([`NeedleParams::bending_load_radius`]).
    pub fn bending_energy(&self) -> f64 {
        let (verts, seg) = self.vertices();
        let pts: Vec<Point3<f64>> = verts.iter().map(|p| self.position(p)).collect();
        let front = self.front_bending_ball(&verts);
        let q = self.bending_points(&pts, &self.bending_supports(&verts, front.as_ref()));
        let l = self.params.segment;
        let mut e = 0.0;
        for i in 1..verts.len() - 1 {
            let (la, lb) = (seg[i - 1], seg[i]);
            if lb < 0.25 * l {
                continue;
            }
            let kappa = ((q[i + 1] - q[i]) / lb - (q[i] - q[i - 1]) / la) * (2.0 / (la + lb));
            e += self.params.bending_stiffness * (la + lb) / 4.0 * kappa.norm_squared();
        }
        e
    }

    /// The ball of the bending load about rest point of `e`, if the radius is positive.
    fn bending_ball(&self, e: &Embedded) -> Option<Spread> {
        let rest = e.position(&self.tissue.mesh().nodes);
        Spread::ball(&self.tissue, &rest, self.params.bending_load_radius)
    }

    /// The cutting front's bending ball (none without a front).
    fn front_bending_ball(&self, verts: &[Vertex]) -> Option<Spread> {
        match (verts.last(), self.front) {
            (Some(Vertex::Material(e)), Some(_)) => self.bending_ball(e),
            _ => None,
        }
    }

    /// The bending load's support of every polyline vertex: the cached ball of a
    /// committed point, `front` for the cutting front, `None` for the guide points.
    fn bending_supports<'a>(
        &'a self,
        verts: &[Vertex],
        front: Option<&'a Spread>,
    ) -> Vec<Option<&'a Spread>> {
        let mut s: Vec<Option<&Spread>> = vec![None, None];
        s.extend(self.balls.iter().map(Option::as_ref));
        if self.front.is_some() {
            s.push(front);
        }
        debug_assert_eq!(s.len(), verts.len(), "a ball for every path point");
        s
    }

    /// The points whose polyline carries the bending energy: each vertex's ball's mean
    /// position, or the vertex itself.
    fn bending_points(
        &self,
        pts: &[Point3<f64>],
        supports: &[Option<&Spread>],
    ) -> Vec<Point3<f64>> {
        let x = self.tissue.positions();
        pts.iter()
            .zip(supports)
            .map(|(p, s)| s.map_or(*p, |s| s.position(x)))
            .collect()
    }

    /// Inserted length: the length fed past the entry point, m.
    pub fn inserted_length(&self) -> f64 {
        self.feed - self.params.segment
    }

    /// World length of the path from the guide point behind the entry to the front, m.
    fn path_length(&self, pts: &[Point3<f64>]) -> f64 {
        pts.windows(2).skip(1).map(|w| (w[1] - w[0]).norm()).sum()
    }

    /// Index of the segment whose direction the tip heading follows: the last one of
    /// at least half a needle segment.
    fn reference_segment(&self, seg: &[f64]) -> usize {
        let l = self.params.segment;
        (0..seg.len())
            .rev()
            .find(|i| seg[*i] >= 0.5 * l)
            .unwrap_or(0)
    }

    /// The ball of the tip load's support about the front's rest point
    /// ([`NeedleParams::tip_load_radius`]), if the front is in the tissue and the radius
    /// is positive.
    fn tip_ball(&self, verts: &[Vertex]) -> Option<Spread> {
        match verts.last() {
            Some(Vertex::Material(e)) => {
                let rest = e.position(&self.tissue.mesh().nodes);
                Spread::ball(&self.tissue, &rest, self.params.tip_load_radius)
            }
            _ => None,
        }
    }

    /// The tissue's mean rotation over `ball` now: the rotation of the polar
    /// decomposition of its mean deformation gradient ([`Spread::mean_gradient`]).
    fn mean_rotation(&self, ball: &Spread) -> Option<Matrix3<f64>> {
        ball.mean_gradient(&self.tissue.mesh().nodes, self.tissue.positions())
            .map(|f| crate::element::Tet::rotation(&f))
    }

    /// The tip: at arc length `L` along the needle polyline (past the front, along the
    /// heading, when the tip presses on uncut tissue).
    pub fn tip(&self) -> TipPose {
        let pts = self.path_points();
        let mut rest = self.feed;
        let mut position = *pts.last().expect("the path is never empty");
        let mut beyond = true;
        for w in pts.windows(2).skip(1) {
            let len = (w[1] - w[0]).norm();
            if rest <= len {
                position = w[0] + (w[1] - w[0]) * (rest / len.max(1e-300));
                beyond = false;
                break;
            }
            rest -= len;
        }
        if beyond {
            position += self.heading * rest;
        }
        TipPose {
            position,
            heading: self.heading,
            bevel: self.bevel,
        }
    }

    /// Twists the needle at the base by `angle` (rad, about the heading): the bevel
    /// turns with it at the tip (no torsional friction).
    pub fn twist(&mut self, angle: f64) {
        let q = UnitQuaternion::from_axis_angle(&Unit::new_normalize(self.heading), angle);
        self.bevel = q * self.bevel;
    }

    /// One step of `h` seconds, feeding the needle at `speed` (m/s).
    ///
    /// An error leaves the needle as it was: the parameters are checked before anything
    /// changes, and a step that fails (the tip would leave the tissue, the solve fails)
    /// is undone, so the fed length, the cut path and the tip frame are those before it.
    pub fn step(&mut self, h: f64, speed: f64) -> Result<StepReport, FemError> {
        positive("time step", h)?;
        non_negative("insertion speed", speed)?;
        let saved = (
            self.feed,
            self.path.clone(),
            self.front,
            self.heading,
            self.bevel,
        );
        let (shaft, balls) = (self.shaft.len(), self.balls.len());
        let result = self.advance(h, speed);
        if result.is_err() {
            (self.feed, self.path, self.front, self.heading, self.bevel) = saved;
            // The step may have cached the quadrature and balls of points it cut.
            self.shaft.truncate(shaft);
            self.balls.truncate(balls);
        }
        result
    }

    /// One step of `h` seconds at `speed` (checked), feeding, cutting and solving.
    fn advance(&mut self, h: f64, speed: f64) -> Result<StepReport, FemError> {
        self.feed += speed * h;
        // Cut first: the front advances as far as the tip force exceeds F_c, so the
        // tissue never carries more than F_c at the tip.
        let k_c = self.params.contact_stiffness;
        let mut cut = 0.0;
        // A cut is a chord, so the world path grows slightly less than the cut when the
        // front bends: repeat until the tip force is down to F_c.
        for _ in 0..4 {
            let gap = self.feed - self.path_length(&self.path_points());
            if k_c * gap <= self.params.cutting_force * (1.0 + 1e-9) {
                break;
            }
            let more = gap - self.params.cutting_force / k_c;
            self.cut(more)?;
            cut += more;
        }
        self.update_shaft();
        let (verts, seg) = self.vertices();
        let reference = self.reference_segment(&seg);
        let pts: Vec<Point3<f64>> = verts.iter().map(|p| self.position(p)).collect();
        let before = (pts[reference + 1] - pts[reference]).normalize();
        let ball = self.tip_ball(&verts);
        let ball_before = ball.as_ref().and_then(|b| self.mean_rotation(b));
        let tip_force = (k_c * (self.feed - self.path_length(&pts))).max(0.0);
        // The front's bending ball is the tip load's when the radii agree.
        let shared = ball
            .as_ref()
            .filter(|t| t.radius() == self.params.bending_load_radius);
        let own = match shared {
            Some(_) => None,
            None => self.front_bending_ball(&verts),
        };
        let front = own.as_ref().or(shared);
        let (ext, friction_force) = self.external(&verts, &seg, &pts, speed, ball.as_ref(), front);
        self.tissue.step_coupled(h, &ext)?;
        self.time += h;
        self.min_volume_ratio = self
            .min_volume_ratio
            .min(self.tissue.last_min_volume_ratio());
        // The heading and bevel turn with the tissue around the tip: its mean rotation
        // over the tip load's ball, or the last segment's turn without a ball.
        let ball_after = ball.as_ref().and_then(|b| self.mean_rotation(b));
        let turn = match (ball_before, ball_after) {
            (Some(b), Some(a)) => Some(UnitQuaternion::from_rotation_matrix(
                &Rotation3::from_matrix_unchecked(a * b.transpose()),
            )),
            _ => {
                let pts: Vec<Point3<f64>> = verts.iter().map(|p| self.position(p)).collect();
                let after = (pts[reference + 1] - pts[reference]).normalize();
                UnitQuaternion::rotation_between(&before, &after)
            }
        };
        if let Some(q) = turn {
            self.heading = (q * self.heading).normalize();
            self.bevel = q * self.bevel;
        }
        self.orthonormalize();
        Ok(StepReport {
            tip_force,
            friction_force,
            cut,
        })
    }

    fn orthonormalize(&mut self) {
        let h = self.heading;
        if let Some(b) = (self.bevel - h * self.bevel.dot(&h)).try_normalize(1e-12) {
            self.bevel = b;
        }
    }

    /// Advances the cutting front by `length` (m), bending toward `−b`.
    fn cut(&mut self, mut length: f64) -> Result<(), FemError> {
        let l = self.params.segment;
        while length > 0.0 {
            let s = self.front.map_or(0.0, |(_, s)| s);
            let chunk = length.min(l - s);
            let angle = chunk / self.params.bevel_radius;
            let (h, b) = (self.heading, self.bevel);
            let half = h * (0.5 * angle).cos() - b * (0.5 * angle).sin();
            let (from, from_rest) = match self.front {
                Some((f, _)) => (
                    f.position(self.tissue.positions()),
                    f.position(&self.tissue.mesh().nodes),
                ),
                None => {
                    let p = self.path.last().expect("the path is never empty");
                    (
                        p.position(self.tissue.positions()),
                        p.position(&self.tissue.mesh().nodes),
                    )
                }
            };
            let to = from + half * chunk;
            let mesh = self.tissue.mesh();
            let Some(e) = locate(mesh, self.tissue.positions(), &to, &from_rest, 1) else {
                return Err(FemError::LeftTissue {
                    x: to.x,
                    y: to.y,
                    z: to.z,
                });
            };
            self.heading = h * angle.cos() - b * angle.sin();
            self.bevel = b * angle.cos() + h * angle.sin();
            self.orthonormalize();
            if s + chunk >= l * (1.0 - 1e-9) {
                self.path.push(e);
                self.front = None;
            } else {
                self.front = Some((e, s + chunk));
            }
            length -= chunk;
        }
        Ok(())
    }

    /// The needle's forces on the tissue and their derivatives (bending, tip contact,
    /// friction) at the current state, and the total friction force (N).
    fn external(
        &self,
        verts: &[Vertex],
        seg: &[f64],
        pts: &[Point3<f64>],
        speed: f64,
        ball: Option<&Spread>,
        front: Option<&Spread>,
    ) -> (External, f64) {
        let mut acc = Accumulator::default();
        let supports = self.bending_supports(verts, front);
        self.bending_terms(&mut acc, verts, seg, pts, &supports);
        self.contact_terms(&mut acc, verts, pts, ball);
        let friction = self.friction_terms(&mut acc, seg, pts, speed);
        (acc.finish(), friction)
    }

    /// Bending: the forces `−∂E_b/∂q` on the polyline through the bending balls' mean
    /// positions `q`, each spread over its ball (its consistent node loads), and the
    /// implicit stiffness vertex by vertex of the polyline: with balls, the diagonal that
    /// bounds the Hessian (see the module documentation; the balls' blocks would couple
    /// every pair of their nodes and fill the factor), without, the exact (constant)
    /// Hessian blocks on the path points.
    fn bending_terms(
        &self,
        acc: &mut Accumulator,
        verts: &[Vertex],
        seg: &[f64],
        pts: &[Point3<f64>],
        supports: &[Option<&Spread>],
    ) {
        let q = self.bending_points(pts, supports);
        let p = &self.params;
        let l = p.segment;
        let mut bend = vec![Vector3::zeros(); verts.len()];
        // Each neighbour's weights `c_a w_a(n)`, ascending by node, and their sum by node.
        let mut lists: [Vec<(usize, f64)>; 3] = Default::default();
        let mut merged: Vec<(usize, f64)> = Vec::new();
        for i in 1..verts.len() - 1 {
            let (la, lb) = (seg[i - 1], seg[i]);
            if lb < 0.25 * l {
                continue;
            }
            let c = [
                2.0 / ((la + lb) * la),
                -2.0 / ((la + lb) * la) - 2.0 / ((la + lb) * lb),
                2.0 / ((la + lb) * lb),
            ];
            let kappa = q[i - 1].coords * c[0] + q[i].coords * c[1] + q[i + 1].coords * c[2];
            let scale = p.bending_stiffness * (la + lb) / 2.0;
            for (a, ca) in c.iter().enumerate() {
                bend[i - 1 + a] -= kappa * (scale * ca);
            }
            if p.bending_load_radius > 0.0 {
                // The vertex's term is `scale/2 |Σ_a c_a q_a|²` with `q_a = Σ_n w_a(n) x_n`:
                // its Hessian is `scale d dᵀ ⊗ I` with `d_n = Σ_a c_a w_a(n)`, bounded by
                // the diagonal `scale |d_n| ‖d‖₁` (diagonally dominant difference).
                for ((a, ca), list) in c.iter().enumerate().zip(&mut lists) {
                    let k = i - 1 + a;
                    list.clear();
                    for_each_weight(&verts[k], supports[k], |n, w| list.push((n, ca * w)));
                    list.sort_unstable_by_key(|(n, _)| *n);
                }
                merge_by_node(&lists, &mut merged);
                let norm1: f64 = merged.iter().map(|(_, w)| w.abs()).sum();
                for &(n, w) in &merged {
                    acc.node_stiffness(n, Matrix3::identity() * (scale * w.abs() * norm1));
                }
            } else {
                for (a, ca) in c.iter().enumerate() {
                    for (b, cb) in c.iter().enumerate() {
                        if let (Vertex::Material(ea), Vertex::Material(eb)) =
                            (&verts[i - 1 + a], &verts[i - 1 + b])
                        {
                            acc.stiffness(ea, eb, Matrix3::identity() * (scale * ca * cb));
                        }
                    }
                }
            }
        }
        for ((v, f), s) in verts.iter().zip(&bend).zip(supports) {
            for_each_weight(v, *s, |n, w| acc.spread_force([(n, w)], *f));
        }
    }

    /// Tip contact on the front: `k_c g` along the heading while the fed length exceeds
    /// the path by `g > 0`, spread over the ball of radius `R` about the front's rest
    /// point (its consistent node loads, [`crate::Spread`]), with stiffness `k_c t tᵀ` on
    /// the front's own tet (the implicit part of the contact: the ball's block would
    /// couple every pair of its nodes and fill the factor; the force itself is bounded by
    /// the cutting force). Near a face the ball keeps its mirror-symmetric part; with
    /// `R = 0`, or no part left, the force acts on the front's tet.
    fn contact_terms(
        &self,
        acc: &mut Accumulator,
        verts: &[Vertex],
        pts: &[Point3<f64>],
        ball: Option<&Spread>,
    ) {
        let p = &self.params;
        let last = verts.len() - 1;
        let gap = self.feed - self.path_length(pts);
        if gap > 0.0 {
            if let Vertex::Material(e) = &verts[last] {
                let t = self.heading;
                let f = t * (p.contact_stiffness * gap);
                match ball {
                    Some(s) => acc.spread_force(s.weights().iter().copied(), f),
                    None => acc.force(e, f),
                }
                acc.moving_spring(MovingSpring {
                    at: *e,
                    direction: t,
                    stiffness: p.contact_stiffness,
                });
            }
        }
    }

    /// Friction along the covered shaft (see the module documentation), a line load
    /// on every segment of the cut path integrated over the tets it crosses
    /// ([`crate::line`]; the segment's current direction is its tangent), with its
    /// velocity derivative as damping blocks; returns the total axial friction, N.
    fn friction_terms(
        &self,
        acc: &mut Accumulator,
        seg: &[f64],
        pts: &[Point3<f64>],
        speed: f64,
    ) -> f64 {
        let p = &self.params;
        let coulomb = p.friction_coefficient * p.clamping_load;
        let mut friction = 0.0;
        let front = self.front.map(|(f, _)| {
            self.segment_pieces(self.path.last().expect("the path is never empty"), &f)
        });
        // Vertices 0 and 1 are the guide, 2 the entry point: segment k of the path runs
        // from vertex k + 2 to k + 3.
        for (k, pieces) in self.shaft.iter().chain(front.as_ref()).enumerate() {
            let (i, length) = (k + 2, seg[k + 2]);
            let Some(t) = (pts[i + 1] - pts[i]).try_normalize(1e-15) else {
                continue;
            };
            for (e, fraction) in pieces {
                let weight = fraction * length;
                let u = speed - t.dot(&e.velocity(self.tissue.velocities()));
                let stick = u.abs() < p.stick_speed;
                let per_length =
                    coulomb * (u / p.stick_speed).clamp(-1.0, 1.0) + p.viscous_friction * u;
                let damping = if stick {
                    coulomb / p.stick_speed + p.viscous_friction
                } else {
                    p.viscous_friction
                };
                acc.force(e, t * (weight * per_length));
                acc.damping(e, e, t * t.transpose() * (weight * damping));
                friction += weight * per_length;
            }
        }
        friction
    }

    /// The line-load quadrature of the segment between path points `a` and `b` (their
    /// rest track, [`crate::line::segment_quadrature`]).
    fn segment_pieces(&self, a: &Embedded, b: &Embedded) -> Vec<(Embedded, f64)> {
        let rest = &self.tissue.mesh().nodes;
        segment_quadrature(&self.tissue, &a.position(rest), &b.position(rest))
    }

    /// Brings the committed segments' line-load quadrature and the committed points'
    /// bending balls up to the path (which only grows within a step;
    /// [`Insertion::step`] drops what an undone step cached).
    fn update_shaft(&mut self) {
        for k in self.shaft.len()..self.path.len().saturating_sub(1) {
            let pieces = self.segment_pieces(&self.path[k], &self.path[k + 1]);
            self.shaft.push(pieces);
        }
        for k in self.balls.len()..self.path.len() {
            let ball = self.bending_ball(&self.path[k]);
            self.balls.push(ball);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Material;
    use nalgebra::DMatrix;
    use proptest::prelude::*;

    proptest! {
        /// The merge of three node-sorted weight lists gives, bit for bit, the sums of
        /// a stable sort of their concatenation merged in order (the bending terms'
        /// former form).
        #[test]
        fn merging_the_weight_lists_sums_as_the_stable_sort_did(
            raw in proptest::collection::vec(
                proptest::collection::btree_map(0usize..40, -1.0f64..1.0, 0..12),
                3,
            ),
        ) {
            let lists: [Vec<(usize, f64)>; 3] =
                std::array::from_fn(|l| raw[l].iter().map(|(n, w)| (*n, *w * 0.3)).collect());
            let mut d: Vec<(usize, f64)> = lists.iter().flatten().copied().collect();
            d.sort_by_key(|(n, _)| *n);
            let mut want: Vec<(usize, f64)> = Vec::new();
            for (n, w) in d {
                match want.last_mut() {
                    Some((m, v)) if *m == n => *v += w,
                    _ => want.push((n, w)),
                }
            }
            let mut got = Vec::new();
            merge_by_node(&lists, &mut got);
            let bits = |v: &[(usize, f64)]| v.iter().map(|(n, w)| (*n, w.to_bits())).collect::<Vec<_>>();
            prop_assert_eq!(bits(&got), bits(&want));
        }
    }

    fn needle(cells: usize, params: NeedleParams) -> Insertion {
        let t = Tissue::paper_cube(cells, Material::default()).unwrap();
        Insertion::new(
            t,
            params,
            Point3::new(0.0, 0.05, 0.05),
            Vector3::x(),
            Vector3::z(),
        )
        .unwrap()
    }

    /// A rejected step leaves the insertion as it was: the step once fed the needle
    /// (and could cut) before the time step was checked, so an error left it half
    /// changed.
    #[test]
    fn rejected_step_leaves_the_insertion_unchanged() {
        let mut ins = needle(4, NeedleParams::default());
        for _ in 0..50 {
            ins.step(0.01, 0.01).unwrap();
        }
        let (fed, cut, time) = (ins.inserted_length(), ins.cut_length(), ins.time());
        let tip = ins.tip();
        for (h, speed) in [
            (0.0, 0.01),
            (-0.01, 0.01),
            (f64::NAN, 0.01),
            (0.01, -1.0),
            (0.01, f64::INFINITY),
        ] {
            assert!(ins.step(h, speed).is_err(), "h = {h}, speed = {speed}");
            assert_eq!(ins.inserted_length(), fed);
            assert_eq!(ins.cut_length(), cut);
            assert_eq!(ins.time(), time);
            assert_eq!(ins.tip(), tip);
        }
        // Feed until the tip would leave the cube (x = 0.1 m): that step fails and is
        // undone.
        let mut ins = needle(4, NeedleParams::default());
        let err = loop {
            let (fed, cut, tip) = (ins.inserted_length(), ins.cut_length(), ins.tip());
            match ins.step(0.05, 0.1) {
                Ok(_) => assert!(ins.inserted_length() > fed),
                Err(e) => {
                    assert_eq!(ins.inserted_length(), fed);
                    assert_eq!(ins.cut_length(), cut);
                    assert_eq!(ins.tip(), tip);
                    break e;
                }
            }
            assert!(ins.inserted_length() < 0.2, "never left the tissue");
        };
        assert!(matches!(err, FemError::LeftTissue { .. }), "{err}");
        // The cached line-load quadrature is that of the committed path.
        assert_eq!(ins.shaft.len(), ins.path.len() - 1);
        for (k, cached) in ins.shaft.iter().enumerate() {
            let fresh = ins.segment_pieces(&ins.path[k], &ins.path[k + 1]);
            assert_eq!(*cached, fresh, "segment {k}");
        }
        // So are the cached bending balls.
        assert_eq!(ins.balls.len(), ins.path.len());
        for (k, cached) in ins.balls.iter().enumerate() {
            assert_eq!(*cached, ins.bending_ball(&ins.path[k]), "point {k}");
        }
    }

    /// The cutting front's bending ball, which a step takes from the tip load's when
    /// the two radii agree, is the one it would build (the same rest point and radius).
    #[test]
    fn the_tip_ball_serves_as_the_front_bending_ball() {
        let mut ins = needle(6, NeedleParams::default());
        let mut fronts = 0;
        for _ in 0..100 {
            ins.step(0.02, 0.01).unwrap();
            let (v, _) = ins.vertices();
            if ins.front.is_some() {
                fronts += 1;
                let own = ins.front_bending_ball(&v);
                assert!(own.is_some());
                assert_eq!(ins.tip_ball(&v), own);
            }
        }
        assert!(fronts > 10, "{fronts} steps with a cutting front");
    }

    /// The cutting-force threshold holds. The tip only advances into new tissue
    /// once its axial force exceeds the cutting force; before that the tissue is
    /// indented (it moves) but the cut path does not grow.
    #[test]
    fn tip_does_not_cut_below_the_cutting_force() {
        let params = NeedleParams {
            cutting_force: 2.0,
            ..NeedleParams::default()
        };
        let mut ins = needle(4, params);
        let mut first_cut = None;
        for k in 0..400 {
            let r = ins.step(0.01, 0.01).unwrap();
            assert!(
                r.tip_force <= params.cutting_force * (1.0 + 1e-6),
                "{}",
                r.tip_force
            );
            if r.cut > 0.0 && first_cut.is_none() {
                first_cut = Some(k);
            }
            if first_cut.is_none() {
                assert_eq!(ins.cut_length(), 0.0, "cut at step {k} below the threshold");
            }
        }
        first_cut.expect("the tip cuts eventually");
        assert!(ins.cut_length() > 0.02);
        // With a force the tissue never reaches, nothing is cut.
        let mut stuck = needle(
            4,
            NeedleParams {
                cutting_force: 1e4,
                ..NeedleParams::default()
            },
        );
        for _ in 0..100 {
            stuck.step(0.01, 0.01).unwrap();
        }
        assert_eq!(stuck.cut_length(), 0.0);
        let dent = (stuck.path_points()[2] - Point3::new(0.0, 0.05, 0.05)).norm();
        assert!(dent > 1e-3, "the tissue is pushed in by {dent} m");
    }

    /// A needle on a curved path after a free insertion into a 4-cell cube, with the
    /// tip contact off (the gap closed) and no friction: only bending loads the tissue.
    fn bent_needle(bending_load_radius: f64) -> Insertion {
        let params = NeedleParams {
            friction_coefficient: 0.0,
            viscous_friction: 0.0,
            bevel_radius: 0.03,
            bending_load_radius,
            ..NeedleParams::default()
        };
        let mut ins = needle(4, params);
        for _ in 0..150 {
            ins.step(0.02, 0.01).unwrap();
        }
        ins.feed = ins.path_length(&ins.path_points()) - 1e-6;
        ins
    }

    /// The needle's external terms at the current state (at rest speed).
    fn external_now(ins: &Insertion) -> External {
        let (v, seg) = ins.vertices();
        let pts: Vec<Point3<f64>> = v.iter().map(|p| ins.position(p)).collect();
        let front = ins.front_bending_ball(&v);
        ins.external(&v, &seg, &pts, 0.0, None, front.as_ref()).0
    }

    /// With the bending forces spread over balls, they are still minus the gradient of
    /// the bending energy (of the polyline through the balls' mean positions), and the
    /// implicit stiffness, a diagonal, bounds its Hessian: `D − ∇²E_b` is positive
    /// semidefinite (finite differences over every loaded node), so the linearized
    /// step over-estimates the stiffness and stays stable.
    #[test]
    fn spread_bending_forces_derive_from_the_energy_and_their_stiffness_bounds_the_hessian() {
        let mut ins = bent_needle(0.03);
        let e0 = external_now(&ins);
        let nodes: Vec<usize> = e0.forces.iter().map(|(n, _)| *n).collect();
        let points = external_now(&bent_needle(0.0)).forces.len();
        assert!(
            nodes.len() > points,
            "balls spread the load: {} nodes, {points} with point loads",
            nodes.len()
        );
        let index = |n: usize| nodes.iter().position(|m| *m == n);
        let m = 3 * nodes.len();
        let (mut hessian, mut bound) = (DMatrix::zeros(m, m), DMatrix::zeros(m, m));
        for (a, b, k) in &e0.stiffness {
            assert_eq!(a, b, "the implicit stiffness is diagonal");
            let i = index(*a).expect("a stiffness block on a loaded node");
            bound.view_mut((3 * i, 3 * i), (3, 3)).copy_from(k);
        }
        let delta = 1e-7;
        let x0 = ins.tissue.positions().to_vec();
        let force = |e: &External, n: usize| {
            e.forces
                .iter()
                .find(|(m, _)| *m == n)
                .map_or(Vector3::zeros(), |x| x.1)
        };
        let mut scale: f64 = 0.0;
        for (j, node) in nodes.iter().enumerate() {
            let f0 = force(&e0, *node);
            for axis in 0..3 {
                let mut plus = x0.clone();
                plus[*node][axis] += delta;
                let mut minus = x0.clone();
                minus[*node][axis] -= delta;
                ins.tissue.set_positions(&plus).unwrap();
                let (ep, fp) = (ins.bending_energy(), external_now(&ins));
                ins.tissue.set_positions(&minus).unwrap();
                let (em, fm) = (ins.bending_energy(), external_now(&ins));
                ins.tissue.set_positions(&x0).unwrap();
                let grad = (ep - em) / (2.0 * delta);
                assert!(
                    (grad + f0[axis]).abs() < 1e-6 * f0.norm().max(1.0),
                    "node {node} axis {axis}: {grad} vs {}",
                    -f0[axis]
                );
                for (i, n) in nodes.iter().enumerate() {
                    let col = -(force(&fp, *n) - force(&fm, *n)) / (2.0 * delta);
                    hessian
                        .view_mut((3 * i, 3 * j + axis), (3, 1))
                        .copy_from(&col);
                }
            }
            scale = scale.max(bound[(3 * j, 3 * j)]);
        }
        let hessian = (&hessian + hessian.transpose()) * 0.5;
        let lowest = (&bound - &hessian).symmetric_eigen().eigenvalues.min();
        assert!(
            lowest > -1e-6 * scale,
            "D - H has eigenvalue {lowest} (scale {scale})"
        );
        // The bound is not vacuous: it is within a small factor of the Hessian's norm.
        let top = hessian.symmetric_eigen().eigenvalues.max();
        assert!(
            top > 0.0 && scale < 50.0 * top,
            "bound {scale} vs Hessian {top}"
        );
    }

    /// With point loads (no balls), the needle's forces on the tissue are minus the
    /// gradient of its bending energy, and the stiffness blocks are the derivative of
    /// those forces (finite differences, on a curved path after a free insertion).
    #[test]
    fn coupling_forces_and_stiffness_derive_from_the_bending_energy() {
        let mut ins = bent_needle(0.0);
        let ext = external_now;
        let e0 = ext(&ins);
        let node = e0
            .forces
            .iter()
            .max_by(|a, b| a.1.norm().total_cmp(&b.1.norm()))
            .unwrap()
            .0;
        let f0 = e0.forces.iter().find(|(n, _)| *n == node).unwrap().1;
        assert!(f0.norm() > 1e-4, "a loaded node: {}", f0.norm());
        let delta = 1e-7;
        let x0 = ins.tissue.positions().to_vec();
        for axis in 0..3 {
            let mut plus = x0.clone();
            plus[node][axis] += delta;
            let mut minus = x0.clone();
            minus[node][axis] -= delta;
            ins.tissue.set_positions(&plus).unwrap();
            let ep = ins.bending_energy();
            let fp = ext(&ins);
            ins.tissue.set_positions(&minus).unwrap();
            let em = ins.bending_energy();
            let fm = ext(&ins);
            ins.tissue.set_positions(&x0).unwrap();
            let grad = (ep - em) / (2.0 * delta);
            assert!(
                (grad + f0[axis]).abs() < 1e-6 * f0.norm().max(1.0),
                "axis {axis}: {grad} vs {}",
                -f0[axis]
            );
            // Stiffness column: K[a][node][., axis] = -(f_a(+) - f_a(-)) / 2δ.
            for (a, fa) in &fp.forces {
                let fa_m = fm
                    .forces
                    .iter()
                    .find(|(n, _)| n == a)
                    .map_or(Vector3::zeros(), |x| x.1);
                let col = -(fa - fa_m) / (2.0 * delta);
                let block = |p: usize, q: usize| {
                    e0.stiffness
                        .iter()
                        .find(|(x, y, _)| *x == p && *y == q)
                        .map_or(Matrix3::zeros(), |b| b.2)
                };
                let want = if *a >= node {
                    block(*a, node).column(axis).into_owned()
                } else {
                    block(node, *a).row(axis).transpose()
                };
                assert!(
                    (col - want).norm() < 1e-4 * want.norm().max(1.0),
                    "{a}: {col:?} vs {want:?}"
                );
            }
        }
    }
}
