//! Triangular solves with a supernodal Cholesky factor on two independent subtrees.
//!
//! Applying the preconditioner `(L Lᵀ)⁻¹` of [`crate::solver`] is a forward solve
//! `L y = b` and a backward solve `Lᵀ x = y`, supernode by supernode. Supernode `s`
//! (columns `C_s`, rows below its diagonal block `R_s`, all of them columns of its
//! ancestors in the elimination tree) does, forward,
//!
//! ```text
//! y[C_s] ← L[C_s, C_s]⁻¹ y[C_s],     y[R_s] ← y[R_s] − L[R_s, C_s] y[C_s],
//! ```
//!
//! and backward, in reverse order,
//!
//! ```text
//! x[C_s] ← L[C_s, C_s]⁻ᵀ (x[C_s] − L[R_s, C_s]ᵀ x[R_s]).
//! ```
//!
//! A nested-dissection order makes the elimination tree branch below the top
//! separator: the supernodes split into a group `A`, a group `B` and the top `T`, such
//! that no supernode of `A` touches a column of `B` or the reverse (every `R_s` of `A`
//! lies in `A ∪ T`, of `B` in `B ∪ T`). Forward, `A` and `B` run at once (on two
//! threads on large meshes, [`crate::parallel`]), each subtracting its updates of the top's
//! rows into a buffer of its own; the two buffers are added to the top's right-hand
//! side in a fixed order, then `T` runs. Backward, `T` runs first, then `A` and `B` at
//! once, each reading the top's solution. The arithmetic is the same whatever the
//! number of threads. The factor is stored in half precision and solved with the dense
//! kernels of [`crate::half`].
//!
//! The split is found from the elimination tree of the supernodes (descend from the
//! root while it has one child; split the children of the first branching supernode
//! into two groups of about equal factor size) and then checked on the row patterns.
//! An external term that couples nodes on the two sides makes one of them an ancestor
//! of the other, and it joins the top; a factor whose tree does not branch is solved
//! with everything in `T`, serially.

use crate::half::{HalfValues, Kernels};
use faer::sparse::linalg::cholesky::supernodal::SymbolicSupernodalCholesky;
use std::ops::Range;

/// The split of a supernodal factor's supernodes into two independent groups and the
/// top, with the scratch buffers of a solve.
pub(crate) struct SubtreeSolve {
    /// Supernodes of group `A`, of group `B` and of the top `T` (consecutive).
    groups: [Range<usize>; 3],
    /// First column of `B` and of `T` (`A`'s columns start at 0).
    col_b: usize,
    col_top: usize,
    /// Each group's rows-below buffer (the longest `R_s` of the group).
    tmp: [Vec<f32>; 3],
    /// `A`'s and `B`'s updates of the top's rows in a forward solve.
    top_updates: [Vec<f32>; 2],
    /// Each supernode's parent in the elimination tree (`None` for a root).
    parents: Vec<Option<usize>>,
    /// The rows-below buffer of [`SubtreeSolve::forward_sparse`] (the longest `R_s`).
    tmp_sparse: Vec<f32>,
}

impl SubtreeSolve {
    /// The split of the factor `symbolic` (or everything in the top when it has none).
    pub(crate) fn new(symbolic: &SymbolicSupernodalCholesky<usize>) -> Self {
        let n_super = symbolic.n_supernodes();
        let n = symbolic.nrows();
        let split = find_split(symbolic).filter(|&(a, b)| is_valid_split(symbolic, a, b));
        let (a, b) = split.unwrap_or((0, 0));
        let (col_b, col_top) = (first_column(symbolic, a), first_column(symbolic, b));
        let groups = [0..a, a..b, b..n_super];
        let tmp = groups.clone().map(|g| {
            let longest = g.map(|s| symbolic.nnz_per_super()[s]).max();
            vec![0.0; longest.unwrap_or(0)]
        });
        let longest = (0..n_super).map(|s| symbolic.nnz_per_super()[s]).max();
        Self {
            groups,
            col_b,
            col_top,
            tmp,
            top_updates: [vec![0.0; n - col_top], vec![0.0; n - col_top]],
            parents: supernode_parents(symbolic),
            tmp_sparse: vec![0.0; longest.unwrap_or(0)],
        }
    }

    /// How many supernodes each of `A`, `B` and the top holds.
    #[cfg(test)]
    pub(crate) fn group_sizes(&self) -> [usize; 3] {
        self.groups.clone().map(|g| g.len())
    }

    /// The first column of `B` and of the top.
    #[cfg(test)]
    pub(crate) fn group_columns(&self) -> (usize, usize) {
        (self.col_b, self.col_top)
    }

    /// `x ← (L̃ L̃ᵀ)⁻¹ x` for the stored factor `half` of the analysis `symbolic` that
    /// `self` was made for (`L̃ = 2⁻ᵏ L`: the caller scales by
    /// [`HalfValues::solve_scale`]), `x` in the factor's (permuted) order: the forward
    /// solve [`SubtreeSolve::forward`], then the backward solve [`SubtreeSolve::backward`].
    #[cfg(test)]
    pub(crate) fn solve(
        &mut self,
        symbolic: &SymbolicSupernodalCholesky<usize>,
        half: &HalfValues,
        x: &mut [f32],
        parallel: bool,
    ) {
        self.forward(symbolic, half, x, parallel);
        self.backward(symbolic, half, x, parallel);
    }

    /// `x ← L̃⁻¹ x`, the forward half of [`SubtreeSolve::solve`]: `A` and `B` at once,
    /// their updates of the top's rows added in order, then the top.
    pub(crate) fn forward(
        &mut self,
        symbolic: &SymbolicSupernodalCholesky<usize>,
        half: &HalfValues,
        x: &mut [f32],
        parallel: bool,
    ) {
        let l = Stored::new(symbolic, half);
        let (col_b, col_top) = (self.col_b, self.col_top);
        let [ga, gb, gt] = self.groups.clone();
        let [tmp_a, tmp_b, tmp_t] = &mut self.tmp;
        let [up_a, up_b] = &mut self.top_updates;
        let (xa, rest) = x.split_at_mut(col_b);
        let (xb, xt) = rest.split_at_mut(col_top - col_b);
        up_a.fill(0.0);
        up_b.fill(0.0);
        crate::parallel::join(
            parallel,
            || forward(l, ga, Part::new(xa, 0, col_top), up_a, tmp_a),
            || forward(l, gb, Part::new(xb, col_b, col_top), up_b, tmp_b),
        );
        for ((x, a), b) in xt.iter_mut().zip(up_a.iter()).zip(up_b.iter()) {
            *x += *a + *b;
        }
        let n = col_top + xt.len();
        forward(l, gt, Part::new(xt, col_top, n), &mut [], tmp_t);
    }

    /// `x ← L̃⁻¹ x` for an `x` that is zero but in the columns `nonzero` (in the
    /// factor's order): only the supernodes that hold them and their ancestors in the
    /// elimination tree, in increasing order (a supernode updates only its
    /// ancestors' rows, and every descendant precedes it), the only ones whose columns
    /// can become nonzero. One thread; the same arithmetic as
    /// [`SubtreeSolve::forward`] but for the order in which the subtrees' updates of the
    /// top are added.
    pub(crate) fn forward_sparse(
        &mut self,
        symbolic: &SymbolicSupernodalCholesky<usize>,
        half: &HalfValues,
        x: &mut [f32],
        nonzero: &[usize],
    ) {
        let l = Stored::new(symbolic, half);
        let begin = symbolic.supernode_begin();
        let mut path: Vec<usize> = Vec::new();
        for &col in nonzero {
            let mut s = Some(begin.partition_point(|&b| b <= col) - 1);
            while let Some(node) = s.filter(|node| !path.contains(node)) {
                path.push(node);
                s = self.parents[node];
            }
        }
        path.sort_unstable();
        let n = x.len();
        for s in path {
            forward(
                l,
                s..s + 1,
                Part::new(x, 0, n),
                &mut [],
                &mut self.tmp_sparse,
            );
        }
    }

    /// `x ← L̃⁻ᵀ x`, the backward half of [`SubtreeSolve::solve`]: the top, then `A`
    /// and `B` at once, each reading the top's solution.
    pub(crate) fn backward(
        &mut self,
        symbolic: &SymbolicSupernodalCholesky<usize>,
        half: &HalfValues,
        x: &mut [f32],
        parallel: bool,
    ) {
        let l = Stored::new(symbolic, half);
        let (col_b, col_top) = (self.col_b, self.col_top);
        let [ga, gb, gt] = self.groups.clone();
        let [tmp_a, tmp_b, tmp_t] = &mut self.tmp;
        let (xa, rest) = x.split_at_mut(col_b);
        let (xb, xt) = rest.split_at_mut(col_top - col_b);
        let n = col_top + xt.len();
        backward(l, gt, Part::new(xt, col_top, n), &[], tmp_t);
        let top: &[f32] = xt;
        crate::parallel::join(
            parallel,
            || backward(l, ga, Part::new(xa, 0, col_top), top, tmp_a),
            || backward(l, gb, Part::new(xb, col_b, col_top), top, tmp_b),
        );
    }
}

/// A supernodal factor's structure and stored values, and the kernels to use.
#[derive(Clone, Copy)]
struct Stored<'a> {
    symbolic: &'a SymbolicSupernodalCholesky<usize>,
    values: &'a [u16],
    kernels: Kernels,
}

impl<'a> Stored<'a> {
    fn new(symbolic: &'a SymbolicSupernodalCholesky<usize>, half: &'a HalfValues) -> Self {
        Self {
            symbolic,
            values: half.values(),
            kernels: half.kernels(),
        }
    }

    /// Supernode `s`: its first column, its column count, its rows below the diagonal
    /// block and its values (column-major, the diagonal block's rows first).
    fn node(&self, s: usize) -> (usize, usize, &'a [usize], &'a [u16]) {
        let (begin, end) = (
            self.symbolic.supernode_begin()[s],
            self.symbolic.supernode_end()[s],
        );
        let vals = self.symbolic.col_ptr_for_val();
        let node = self.symbolic.supernode(s);
        (
            begin,
            end - begin,
            node.pattern(),
            &self.values[vals[s]..vals[s + 1]],
        )
    }
}

/// The columns a group owns: `x[start..start + x.len()]` of the whole right-hand side;
/// rows from `top` on belong to the top.
struct Part<'a> {
    x: &'a mut [f32],
    start: usize,
    top: usize,
}

impl<'a> Part<'a> {
    fn new(x: &'a mut [f32], start: usize, top: usize) -> Self {
        Self { x, start, top }
    }
}

/// The forward solve of the supernodes `group`, its updates of rows from `part.top` on
/// subtracted into `top_updates` (indexed from `part.top`).
fn forward(
    l: Stored<'_>,
    group: Range<usize>,
    part: Part<'_>,
    top_updates: &mut [f32],
    tmp: &mut [f32],
) {
    for s in group {
        let (start, size, pattern, values) = l.node(s);
        let c = start - part.start;
        l.kernels.forward(
            values,
            size,
            &mut part.x[c..c + size],
            &mut tmp[..pattern.len()],
        );
        // The pattern is sorted (faer's numeric factorization relies on it too): the
        // group's own rows, then the top's.
        debug_assert!(pattern.is_sorted());
        let own = pattern.partition_point(|&i| i < part.top);
        for (&i, &u) in pattern[..own].iter().zip(&tmp[..own]) {
            part.x[i - part.start] -= u;
        }
        for (&i, &u) in pattern[own..].iter().zip(&tmp[own..]) {
            top_updates[i - part.top] -= u;
        }
    }
}

/// The backward solve of the supernodes `group` (in reverse order), reading the rows
/// from `part.top` on from `top` (the top's solution, indexed from `part.top`).
fn backward(l: Stored<'_>, group: Range<usize>, part: Part<'_>, top: &[f32], tmp: &mut [f32]) {
    for s in group.rev() {
        let (start, size, pattern, values) = l.node(s);
        let own = pattern.partition_point(|&i| i < part.top);
        for (t, &i) in tmp[..own].iter_mut().zip(&pattern[..own]) {
            *t = part.x[i - part.start];
        }
        for (t, &i) in tmp[own..].iter_mut().zip(&pattern[own..]) {
            *t = top[i - part.top];
        }
        let c = start - part.start;
        l.kernels.backward(
            values,
            size,
            &mut part.x[c..c + size],
            &tmp[..pattern.len()],
        );
    }
}

/// The first column of supernode `s`, or the factor's size for `s` past the last.
fn first_column(symbolic: &SymbolicSupernodalCholesky<usize>, s: usize) -> usize {
    symbolic
        .supernode_begin()
        .get(s)
        .copied()
        .unwrap_or(symbolic.nrows())
}

/// Each supernode's parent in the elimination tree: the supernode that holds the first
/// row below its diagonal block (`None` for a root).
pub(crate) fn supernode_parents(
    symbolic: &SymbolicSupernodalCholesky<usize>,
) -> Vec<Option<usize>> {
    let begin = symbolic.supernode_begin();
    (0..symbolic.n_supernodes())
        .map(|s| {
            let first = symbolic.supernode(s).pattern().iter().min().copied()?;
            Some(begin.partition_point(|&b| b <= first) - 1)
        })
        .collect()
}

/// The elimination tree's split: `A` = supernodes `0..a`, `B` = `a..b`, the top `b..`,
/// if the tree branches.
fn find_split(symbolic: &SymbolicSupernodalCholesky<usize>) -> Option<(usize, usize)> {
    let n_super = symbolic.n_supernodes();
    let parent = supernode_parents(symbolic);
    let mut children = vec![Vec::new(); n_super];
    let mut roots = Vec::new();
    for (s, p) in parent.iter().enumerate() {
        match p {
            Some(p) => children[*p].push(s),
            None => roots.push(s),
        }
    }
    // Descend from the root along single children to the first branching.
    let mut branch = roots;
    while branch.len() == 1 {
        branch = std::mem::take(&mut children[branch[0]]);
    }
    if branch.len() < 2 {
        return None;
    }
    // Each child's subtree is the range ending at it (a postorder); cut the children
    // where the factor values before the cut first reach half of all below the branch.
    branch.sort_unstable();
    let last = *branch.last()?;
    let vals = symbolic.col_ptr_for_val();
    let half = vals[last + 1] / 2;
    let cut = branch[..branch.len() - 1]
        .iter()
        .position(|&c| vals[c + 1] >= half)
        .unwrap_or(branch.len() - 2);
    Some((branch[cut] + 1, last + 1))
}

/// Whether no supernode of `0..a` touches a column of `a..b` and none of `a..b` one of
/// `0..a` (the rows of every supernode lie in its own group or the top), `a..b` not
/// empty.
fn is_valid_split(symbolic: &SymbolicSupernodalCholesky<usize>, a: usize, b: usize) -> bool {
    let n_super = symbolic.n_supernodes();
    if !(0 < a && a < b && b <= n_super) {
        return false;
    }
    let (col_b, col_top) = (first_column(symbolic, a), first_column(symbolic, b));
    (0..b).all(|s| {
        let own = if s < a { 0..col_b } else { col_b..col_top };
        symbolic
            .supernode(s)
            .pattern()
            .iter()
            .all(|i| own.contains(i) || *i >= col_top)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::sparse::linalg::cholesky::{
        factorize_symbolic_cholesky, CholeskySymbolicParams, SymbolicCholeskyRaw, SymmetricOrdering,
    };
    use faer::sparse::linalg::SupernodalThreshold;
    use faer::sparse::{SparseColMat, Triplet};
    use faer::{Par, Side};

    /// A chain (a tridiagonal matrix in its own order) has an elimination tree that
    /// never branches: everything is in the top, and the solve is the serial one,
    /// checked against the exact solution of `A x = b`.
    #[test]
    fn a_tree_without_branches_is_solved_serially_and_exactly() {
        let n = 40;
        let mut t = Vec::new();
        for i in 0..n {
            t.push(Triplet::new(i, i, 4.0f32));
            if i + 1 < n {
                t.push(Triplet::new(i + 1, i, -1.0f32));
            }
        }
        let a = SparseColMat::<usize, f32>::try_new_from_triplets(n, n, &t).unwrap();
        let id: Vec<usize> = (0..n).collect();
        let symbolic = factorize_symbolic_cholesky(
            a.symbolic(),
            Side::Lower,
            SymmetricOrdering::Custom(faer::perm::PermRef::new_checked(&id, &id, n)),
            CholeskySymbolicParams {
                supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
                ..Default::default()
            },
        )
        .unwrap();
        let SymbolicCholeskyRaw::Supernodal(sn) = symbolic.raw() else {
            panic!("forced supernodal")
        };
        let mut values = vec![0.0f32; symbolic.len_val()];
        let mut scratch = MemBuffer::new(
            symbolic.factorize_numeric_llt_scratch::<f32>(Par::Seq, Default::default()),
        );
        symbolic
            .factorize_numeric_llt(
                &mut values,
                a.as_ref(),
                Side::Lower,
                Default::default(),
                Par::Seq,
                MemStack::new(&mut scratch),
                Default::default(),
            )
            .unwrap();
        let mut split = SubtreeSolve::new(sn);
        assert_eq!(split.group_sizes(), [0, 0, sn.n_supernodes()]);
        let mut half = HalfValues::new(values.len());
        half.store(&values);
        // x = (1, 2, …, n): b = A x.
        let x: Vec<f32> = (1..=n).map(|i| i as f32).collect();
        let b: Vec<f32> = (0..n)
            .map(|i| {
                let left = if i > 0 { x[i - 1] } else { 0.0 };
                let right = if i + 1 < n { x[i + 1] } else { 0.0 };
                4.0 * x[i] - left - right
            })
            .collect();
        let mut got = b.clone();
        split.solve(sn, &half, &mut got, true);
        let scale = half.solve_scale();
        // The stored factor as a dense matrix in f64, and (L̃ L̃ᵀ)⁻¹ b by substitution.
        let mut l = vec![vec![0.0f64; n]; n];
        let (begin, end, vals) = (
            sn.supernode_begin(),
            sn.supernode_end(),
            sn.col_ptr_for_val(),
        );
        for s in 0..sn.n_supernodes() {
            let cols = begin[s]..end[s];
            let rows: Vec<usize> = cols
                .clone()
                .chain(sn.supernode(s).pattern().iter().copied())
                .collect();
            for (jj, j) in cols.enumerate() {
                for (ii, &i) in rows.iter().enumerate() {
                    let h = half.values()[vals[s] + jj * rows.len() + ii];
                    l[i][j] = f64::from(crate::half::from_half(h));
                }
            }
        }
        let mut y: Vec<f64> = b.iter().map(|v| f64::from(*v)).collect();
        for i in 0..n {
            y[i] = (y[i] - (0..i).map(|j| l[i][j] * y[j]).sum::<f64>()) / l[i][i];
        }
        for i in (0..n).rev() {
            y[i] = (y[i] - (i + 1..n).map(|j| l[j][i] * y[j]).sum::<f64>()) / l[i][i];
        }
        for ((g, r), want) in got.iter().zip(&y).zip(&x) {
            let g = f64::from(*g) * scale;
            // The solve with the stored factor, to single precision; and that factor
            // is A's to half precision.
            assert!(
                (g - r * scale).abs() < 1e-5 * f64::from(*want),
                "{g} vs {}",
                r * scale
            );
            assert!(
                (g - f64::from(*want)).abs() < 3e-3 * f64::from(*want),
                "{g} vs {want}"
            );
        }
    }
}
