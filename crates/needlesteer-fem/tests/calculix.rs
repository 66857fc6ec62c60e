//! The tissue against CalculiX 2.20 (C3D4 elements), an independent finite-element
//! code: linear static displacements for three load cases, and the lowest six natural
//! frequencies, on the 729-node cube (the sweep mesh) and on the 2197-node default mesh
//! (`data/calculix/cells12`). The reference data were produced by
//! `validation/calculix/make_reference.py` (which documents how to regenerate them);
//! these tests do not need `ccx`.

use faer::sparse::SparseColMat;
use faer::Side;
use nalgebra::{Point3, Vector3};
use needlesteer_fem::{Material, Tissue};

/// The Figure 8 scene's material (the script's): E = 60 kPa, ν = 0.45, ρ = 1000 kg/m³.
fn material() -> Material {
    Material {
        youngs_modulus: 60_000.0,
        poisson_ratio: 0.45,
        density: 1000.0,
        mass_damping: 0.0,
        stiffness_damping: 0.0,
    }
}

/// Rows of a reference CSV after its header.
fn rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.trim().parse().unwrap()).collect())
        .collect()
}

fn nearest(t: &Tissue, p: Point3<f64>) -> usize {
    let nodes = &t.mesh().nodes;
    (0..nodes.len())
        .min_by(|a, b| (nodes[*a] - p).norm().total_cmp(&(nodes[*b] - p).norm()))
        .unwrap()
}

/// The static displacement of the tissue under node forces `f`, against CalculiX's
/// printed `u`: the largest difference relative to the largest |u|.
fn static_mismatch(f: &[Vector3<f64>], reference: &str) -> (f64, f64) {
    static_mismatch_on(8, f, reference)
}

/// [`static_mismatch`] on the cube with `cells` hexes per side.
fn static_mismatch_on(cells: usize, f: &[Vector3<f64>], reference: &str) -> (f64, f64) {
    let mut t = Tissue::paper_cube(cells, material()).unwrap();
    t.solve_static(f).unwrap();
    let u_ref = rows(reference);
    assert_eq!(u_ref.len(), t.positions().len());
    let mut max_ref = 0.0f64;
    let mut max_diff = 0.0f64;
    for r in &u_ref {
        let n = r[0] as usize;
        let ours = t.positions()[n] - t.mesh().nodes[n];
        let theirs = Vector3::new(r[1], r[2], r[3]);
        max_ref = max_ref.max(theirs.norm());
        max_diff = max_diff.max((ours - theirs).norm());
    }
    eprintln!(
        "relative mismatch {:.2e} of max |u| = {max_ref:.6e} m",
        max_diff / max_ref
    );
    (max_diff / max_ref, max_ref)
}

/// CalculiX prints 7 significant digits: agreement to a few parts in 10⁷ of the largest
/// displacement is agreement to its print precision.
const PRINT_PRECISION: f64 = 2e-6;

/// A single node force `f` (N) at the node nearest `p` (m), as `make_reference.py` puts it.
fn node_load(t: &Tissue, p: Point3<f64>, f: Vector3<f64>) -> Vec<Vector3<f64>> {
    let mut loads = vec![Vector3::zeros(); t.positions().len()];
    loads[nearest(t, p)] = f;
    loads
}

/// The point load case: (0, −1, 0) N on the top-centre node.
fn point_load(t: &Tissue) -> Vec<Vector3<f64>> {
    node_load(
        t,
        Point3::new(0.05, 0.1, 0.05),
        Vector3::new(0.0, -1.0, 0.0),
    )
}

/// The gravity case: the node masses times g along −y.
fn gravity_load(t: &Tissue) -> Vec<Vector3<f64>> {
    t.masses()
        .iter()
        .map(|m| Vector3::new(0.0, -9.81 * m, 0.0))
        .collect()
}

/// The lateral corner case: (1, 0, 0.5) N on the top corner node (0.1, 0.1, 0.1) m.
fn corner_load(t: &Tissue) -> Vec<Vector3<f64>> {
    node_load(t, Point3::new(0.1, 0.1, 0.1), Vector3::new(1.0, 0.0, 0.5))
}

#[test]
fn a_point_load_matches_calculix() {
    let t = Tissue::paper_cube(8, material()).unwrap();
    let (rel, max) = static_mismatch(&point_load(&t), include_str!("data/calculix/u_point.csv"));
    assert!(max > 1e-4, "the load moves the tissue ({max} m)");
    assert!(rel < PRINT_PRECISION, "relative mismatch {rel:e}");
}

/// A uniform body force on linear tetrahedra loads each node with a quarter of each of
/// its elements' weight: the node masses (the consistent mass's row sums) times g,
/// which is CalculiX's consistent `*DLOAD GRAV` for C3D4.
#[test]
fn gravity_matches_calculix() {
    let t = Tissue::paper_cube(8, material()).unwrap();
    let (rel, max) = static_mismatch(
        &gravity_load(&t),
        include_str!("data/calculix/u_gravity.csv"),
    );
    assert!(max > 1e-4, "{max} m");
    assert!(rel < PRINT_PRECISION, "relative mismatch {rel:e}");
}

#[test]
fn a_lateral_corner_load_matches_calculix() {
    let t = Tissue::paper_cube(8, material()).unwrap();
    let (rel, max) = static_mismatch(&corner_load(&t), include_str!("data/calculix/u_corner.csv"));
    assert!(max > 1e-4, "{max} m");
    assert!(rel < PRINT_PRECISION, "relative mismatch {rel:e}");
}

/// Which mass matrix a frequency computation uses.
#[derive(Clone, Copy)]
enum MassMatrix {
    /// The tissue's own mass matrix (what the simulator integrates): the system matrix
    /// `a_m M + a_k K` with `a_m = 1`, `a_k = 0`.
    Simulator,
    /// The exact consistent mass of linear tetrahedra, built here by hand:
    /// `ρV/20 (1 + δ_ab)` between element nodes `a`, `b`, axis by axis.
    Consistent,
    /// Lumped masses: a quarter of each element's mass on each of its nodes.
    Lumped,
    /// CalculiX 2.20's C3D4 mass, integrated at the element centroid: `ρV/16` for every
    /// pair of element nodes (rank one per element, regular once assembled).
    OnePoint,
}

/// The free DOFs, numbered in global order (3 node + axis), fixed ones skipped, as the
/// tissue numbers them.
fn free_dofs(t: &Tissue) -> Vec<Option<usize>> {
    let nodes = t.positions().len();
    let mut dof = vec![None; 3 * nodes];
    let mut next = 0;
    for node in 0..nodes {
        for axis in 0..3 {
            if !t.is_fixed(node, axis) {
                dof[3 * node + axis] = Some(next);
                next += 1;
            }
        }
    }
    assert_eq!(next, t.free_dofs());
    dof
}

/// The stiffness `K` (the system matrix `a_m M + a_k K` at rest with `a_m = 0`, lower
/// triangle mirrored), dense over the free DOFs.
fn stiffness(t: &Tissue) -> faer::Mat<f64> {
    dense_system(t, 0.0, 1.0)
}

/// The system matrix `a_m M + a_k K` at rest, lower triangle mirrored, dense over the
/// free DOFs.
fn dense_system(t: &Tissue, a_m: f64, a_k: f64) -> faer::Mat<f64> {
    let k = t.system_matrix(a_m, a_k).unwrap();
    let n = t.free_dofs();
    let mut kd = faer::Mat::<f64>::zeros(n, n);
    let (sym, vals) = (k.symbolic(), k.val());
    for j in 0..n {
        let range = sym.col_range(j);
        for (i, v) in sym.row_idx()[range.clone()].iter().zip(&vals[range]) {
            kd[(*i, j)] = *v;
            kd[(j, *i)] = *v;
        }
    }
    kd
}

/// The mass matrix `kind`, dense over the free DOFs.
fn mass(t: &Tissue, kind: MassMatrix) -> faer::Mat<f64> {
    let dof = free_dofs(t);
    let n = t.free_dofs();
    let mut md = faer::Mat::<f64>::zeros(n, n);
    let element_pairs = |weight: &dyn Fn(usize, usize) -> f64, md: &mut faer::Mat<f64>| {
        let mesh = t.mesh();
        let rho = t.material().density;
        for tet in &mesh.tets {
            let v = needlesteer_fem::mesh::signed_volume(&mesh.nodes, tet);
            for a in tet {
                for b in tet {
                    for axis in 0..3 {
                        if let (Some(p), Some(q)) = (dof[3 * a + axis], dof[3 * b + axis]) {
                            md[(p, q)] += rho * v * weight(*a, *b);
                        }
                    }
                }
            }
        }
    };
    match kind {
        MassMatrix::Simulator => return dense_system(t, 1.0, 0.0),
        MassMatrix::Consistent => {
            element_pairs(&|a, b| if a == b { 0.1 } else { 0.05 }, &mut md);
        }
        MassMatrix::OnePoint => element_pairs(&|_, _| 1.0 / 16.0, &mut md),
        MassMatrix::Lumped => {
            for (node, m) in t.masses().iter().enumerate() {
                for axis in 0..3 {
                    if let Some(d) = dof[3 * node + axis] {
                        md[(d, d)] = *m;
                    }
                }
            }
        }
    }
    md
}

/// `L⁻¹ K L⁻ᵀ` for a lower-triangular `L` and a symmetric `K`: `X = L⁻¹ K`, then
/// `L⁻¹ Xᵀ`.
fn congruence(l: faer::MatRef<'_, f64>, k: faer::Mat<f64>) -> faer::Mat<f64> {
    let mut x = k;
    l.solve_lower_triangular_in_place(&mut x);
    let mut a = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(&mut a);
    a
}

/// The lowest six natural frequencies (Hz) of `K φ = ω² M φ` at rest, through the
/// Cholesky factor `M = L Lᵀ`: the eigenvalues of `L⁻¹ K L⁻ᵀ`.
fn frequencies(t: &Tissue, kind: MassMatrix) -> Vec<f64> {
    let k = stiffness(t);
    let m = mass(t, kind);
    let llt = m.llt(Side::Lower).unwrap();
    let ev = congruence(llt.L(), k)
        .self_adjoint_eigenvalues(Side::Lower)
        .unwrap();
    ev.iter()
        .take(6)
        .map(|l| l.sqrt() / (2.0 * std::f64::consts::PI))
        .collect()
}

fn reference_frequencies() -> Vec<f64> {
    rows(include_str!("data/calculix/frequencies.csv"))
        .iter()
        .map(|r| r[1])
        .collect()
}

/// The assembled stiffness is the one the static solve uses: `K u = f` to rounding.
#[test]
fn the_stiffness_matrix_is_the_one_the_static_solve_uses() {
    let rest = Tissue::paper_cube(8, material()).unwrap();
    let k = stiffness(&rest);
    let dof = free_dofs(&rest);
    let mut t = Tissue::paper_cube(8, material()).unwrap();
    let mut f = vec![Vector3::zeros(); t.positions().len()];
    f[nearest(&t, Point3::new(0.1, 0.1, 0.1))] = Vector3::new(1.0, 0.0, 0.5);
    t.solve_static(&f).unwrap();
    let n = t.free_dofs();
    let mut u = faer::Mat::<f64>::zeros(n, 1);
    let mut fv = faer::Mat::<f64>::zeros(n, 1);
    for (g, d) in dof.iter().enumerate() {
        if let Some(d) = d {
            u[(*d, 0)] = t.positions()[g / 3][g % 3] - t.mesh().nodes[g / 3][g % 3];
            fv[(*d, 0)] = f[g / 3][g % 3];
        }
    }
    let r = &k * &u - &fv;
    let worst = (0..n).map(|i| r[(i, 0)].abs()).fold(0.0, f64::max);
    assert!(worst < 1e-9, "residual {worst} N");
}

/// With CalculiX's own C3D4 mass rule (one integration point), the tissue's stiffness
/// gives CalculiX's lowest six frequencies to its print precision: stiffness, density
/// and element volumes agree in dynamics too.
#[test]
fn natural_frequencies_match_calculix_with_its_mass_rule() {
    let t = Tissue::paper_cube(8, material()).unwrap();
    let ours = frequencies(&t, MassMatrix::OnePoint);
    for (o, c) in ours.iter().zip(reference_frequencies()) {
        assert!((o - c).abs() < 1e-5 * c, "{ours:?}");
    }
}

/// The simulator's mass matrix is the exact consistent mass of linear tetrahedra
/// (built here by hand), to rounding.
#[test]
fn simulator_mass_is_the_consistent_mass() {
    let t = Tissue::paper_cube(3, material()).unwrap();
    let (ours, want) = (
        mass(&t, MassMatrix::Simulator),
        mass(&t, MassMatrix::Consistent),
    );
    let scale = want.norm_max();
    assert!(scale > 0.0);
    assert!((&ours - &want).norm_max() < 1e-14 * scale);
}

/// The simulator's own mass and stiffness give CalculiX's lowest six frequencies within
/// 1 % (measured on this 8-cell mesh: 0.11 % to 0.66 % below, the gap between the
/// exact consistent mass and CalculiX's one-point rule). Lumped masses, which it used
/// before, fall up to 3.2 % below: that must stay outside the 1 %, or the test would not
/// tell the two apart.
#[test]
fn natural_frequencies_with_the_simulators_mass_are_within_1_percent() {
    let t = Tissue::paper_cube(8, material()).unwrap();
    let theirs = reference_frequencies();
    let ours = frequencies(&t, MassMatrix::Simulator);
    for (o, c) in ours.iter().zip(&theirs) {
        assert!(
            (o - c).abs() < 0.01 * c,
            "ours {ours:?}, CalculiX {theirs:?}"
        );
    }
    let lumped = frequencies(&t, MassMatrix::Lumped);
    let worst = lumped
        .iter()
        .zip(&theirs)
        .map(|(o, c)| (c - o) / c)
        .fold(0.0, f64::max);
    assert!(worst > 0.01, "lumped {lumped:?}");
}

/// The default mesh (12 cells, 2197 nodes) against CalculiX under the same three loads,
/// to its print precision.
#[test]
fn the_default_mesh_matches_calculix_under_all_three_loads() {
    use needlesteer_fem::mesh::DEFAULT_CELLS;
    assert_eq!(
        DEFAULT_CELLS, 12,
        "the reference data in data/calculix/cells12 are of the 12-cell mesh: regenerate them for the new default"
    );
    let t = Tissue::paper_cube(DEFAULT_CELLS, material()).unwrap();
    for (name, f, reference) in [
        (
            "point",
            point_load(&t),
            include_str!("data/calculix/cells12/u_point.csv"),
        ),
        (
            "gravity",
            gravity_load(&t),
            include_str!("data/calculix/cells12/u_gravity.csv"),
        ),
        (
            "corner",
            corner_load(&t),
            include_str!("data/calculix/cells12/u_corner.csv"),
        ),
    ] {
        let (rel, max) = static_mismatch_on(DEFAULT_CELLS, &f, reference);
        assert!(max > 1e-4, "{name}: {max} m");
        assert!(rel < PRINT_PRECISION, "{name}: relative mismatch {rel:e}");
    }
}

/// `A X` for the symmetric matrix whose lower triangle `a` holds.
fn symmetric_times(a: &SparseColMat<usize, f64>, x: &faer::Mat<f64>) -> faer::Mat<f64> {
    let (sym, vals) = (a.symbolic(), a.val());
    let mut y = faer::Mat::<f64>::zeros(x.nrows(), x.ncols());
    for c in 0..x.ncols() {
        for j in 0..x.nrows() {
            let range = sym.col_range(j);
            for (i, v) in sym.row_idx()[range.clone()].iter().zip(&vals[range]) {
                y[(*i, c)] += v * x[(j, c)];
                if *i != j {
                    y[(j, c)] += v * x[(*i, c)];
                }
            }
        }
    }
    y
}

/// The lowest six natural frequencies (Hz) of `K φ = ω² M φ` at rest with the
/// simulator's own (consistent) mass, for meshes too large for the dense eigensolver:
/// subspace iteration on 12 vectors, `Y = K⁻¹ M X` with the sparse Cholesky factor of
/// `K`, then Rayleigh–Ritz on the span of `Y` (the 12 × 12 problem through the Cholesky
/// factor of `Yᵀ M Y`). Each Ritz value converges as `(λ_i / λ_13)^k`; the iteration
/// stops when the six change by less than 1e-12 relative.
fn sparse_frequencies(t: &Tissue) -> Vec<f64> {
    use faer::linalg::solvers::Solve;
    let (k, m) = (
        t.system_matrix(0.0, 1.0).unwrap(),
        t.system_matrix(1.0, 0.0).unwrap(),
    );
    let k_llt = k.sp_cholesky(Side::Lower).unwrap();
    let (n, p) = (t.free_dofs(), 12);
    // A fixed start: a cheap hash of (row, column) in [-1, 1).
    let mut x = faer::Mat::<f64>::from_fn(n, p, |i, j| {
        let h = (i as u64 * 2_654_435_761 + j as u64 * 40_503 + 12_345) % 1_000_003;
        h as f64 / 500_001.5 - 1.0
    });
    let mut last = vec![0.0; 6];
    for iteration in 0..200 {
        let y = k_llt.solve(symmetric_times(&m, &x));
        let (ky, my) = (symmetric_times(&k, &y), symmetric_times(&m, &y));
        let (kr, mr) = (y.transpose() * &ky, y.transpose() * &my);
        let lr = mr.llt(Side::Lower).unwrap();
        let l = lr.L();
        let eig = congruence(l, kr).self_adjoint_eigen(Side::Lower).unwrap();
        // Ritz vectors X = Y L⁻ᵀ Q, M-orthonormal.
        let mut q = eig.U().to_owned();
        l.transpose().solve_upper_triangular_in_place(&mut q);
        x = &y * &q;
        let s = eig.S().column_vector();
        let now: Vec<f64> = (0..6).map(|i| s[i]).collect();
        let change = now
            .iter()
            .zip(&last)
            .map(|(a, b)| ((a - b) / a).abs())
            .fold(0.0, f64::max);
        last = now;
        if iteration > 0 && change < 1e-12 {
            break;
        }
    }
    last.iter()
        .map(|l| l.sqrt() / (2.0 * std::f64::consts::PI))
        .collect()
}

/// On the 8-cell mesh the subspace iteration gives the dense eigensolver's six lowest
/// frequencies (to 1e-9 relative): it can stand in for it on larger meshes.
#[test]
fn subspace_iteration_matches_the_dense_eigensolver() {
    let t = Tissue::paper_cube(8, material()).unwrap();
    let dense = frequencies(&t, MassMatrix::Simulator);
    let sparse = sparse_frequencies(&t);
    for (d, s) in dense.iter().zip(&sparse) {
        assert!(
            (d - s).abs() < 1e-9 * d,
            "dense {dense:?}, subspace {sparse:?}"
        );
    }
}

/// On the default mesh the simulator's mass and stiffness give CalculiX's lowest six
/// frequencies within 1 % (measured: 0.05 % to 0.30 % below, as on 8 cells the gap
/// between the exact consistent mass and CalculiX's one-point rule).
#[test]
fn default_mesh_frequencies_are_within_1_percent_of_calculix() {
    let t = Tissue::paper_cube(needlesteer_fem::mesh::DEFAULT_CELLS, material()).unwrap();
    let theirs: Vec<f64> = rows(include_str!("data/calculix/cells12/frequencies.csv"))
        .iter()
        .map(|r| r[1])
        .collect();
    let ours = sparse_frequencies(&t);
    eprintln!("ours {ours:?}, CalculiX {theirs:?}");
    for (o, c) in ours.iter().zip(&theirs) {
        assert!(
            (o - c).abs() < 0.01 * c,
            "ours {ours:?}, CalculiX {theirs:?}"
        );
    }
}
