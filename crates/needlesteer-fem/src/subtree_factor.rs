//! The numeric supernodal Cholesky factorization on parts of the elimination tree at
//! once.
//!
//! faer's supernodal factorization is left-looking. Supernode `s` (columns `C_s`, rows
//! below its diagonal block `R_s`) is computed from the matrix and from the supernodes
//! `D_s` that have a row in `C_s` (descendants in the elimination tree), in ascending
//! order:
//!
//! ```text
//! L[C_s ∪ R_s, C_s] ← A[C_s ∪ R_s, C_s] − Σ_{d ∈ D_s} L[R_d≥, C_d] L[R_d ∩ C_s, C_d]ᵀ,
//! L[C_s, C_s] ← chol(L[C_s, C_s]),     L[R_s, C_s] ← L[R_s, C_s] L[C_s, C_s]⁻ᵀ,
//! ```
//!
//! where `R_d≥` are the rows of `R_d` from the first in `C_s` on (all of them in
//! `C_s ∪ R_s`). Every `D_s` lies in `s`'s subtree, and in faer's postorder a subtree is
//! a range of supernodes ending at its root. So the tree is cut into parts: a part is a
//! chain of supernodes with one child each, below which its children's parts (the
//! subtrees of the chain's lowest supernode) run at once, on two threads when the step
//! does ([`crate::parallel`], `rayon::join` over the list of children); then the chain,
//! in order. The cut goes [`PART_DEPTH`] levels deep, down to subtrees of
//! [`PART_MIN_SHARE`] of the estimated work. A supernode of at least
//! [`SPLIT_MIN_COLUMNS`] columns (the top separators) takes its updates in two column
//! ranges at once, split where the multiply-adds are halved: each entry gets the same
//! updates in the same order.
//!
//! Every supernode does faer's operations in faer's order with faer's kernels: the
//! updates through the indexed product kernel that faer calls (`private_gemm_x86`,
//! with faer's arguments), the diagonal block's Cholesky and the triangular solve
//! through faer's dense functions. The factor is the one faer's serial factorization
//! computes, bit for bit, whatever the number of threads (a test compares them). On a
//! processor without AVX2 and FMA, where faer uses another kernel, faer's own
//! factorization runs instead (serially).
//!
//! The matrix is scattered into the factor's storage by a map of each CSC value's
//! place, made once per analysis, instead of faer's permutation of the matrix at every
//! factorization.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{cholesky_in_place, cholesky_in_place_scratch};
use faer::linalg::triangular_solve::solve_lower_triangular_in_place;
use faer::reborrow::{Reborrow, ReborrowMut};
use faer::sparse::linalg::cholesky::supernodal::SymbolicSupernodalCholesky;
use faer::sparse::SymbolicSparseColMat;
use faer::{MatMut, MatRef, Par};
use std::ops::Range;

/// No local row (a row outside the present supernode).
const NONE: usize = usize::MAX;

/// What the factorization needs of an analysis, made once per analysis.
pub(crate) struct SubtreeFactor {
    /// Which supernodes update which, and where wide ones split.
    updates: Updates,
    /// Each lower-triangle CSC value's place in the factor's values.
    dest: Vec<usize>,
    /// The whole elimination tree, in parts.
    root: Part,
}

/// A part of the elimination tree, factorized as one: its children's parts (at once),
/// then its own supernodes, in order.
struct Part {
    /// Its supernodes, consecutive (a postorder): the children's parts, then its own.
    range: Range<usize>,
    /// The first of its own supernodes.
    own: usize,
    children: Vec<Part>,
    scratch: Scratch,
}

/// The updates between supernodes.
struct Updates {
    /// `D_s` of each supernode, ascending (compressed rows: `D_s` is
    /// `of[ptr[s]..ptr[s + 1]]`).
    ptr: Vec<usize>,
    of: Vec<usize>,
    /// For each supernode, the local column that splits its updates into two ranges
    /// of about equal work (0: not split).
    split: Vec<usize>,
}

impl Updates {
    /// `D_s`, ascending.
    fn of(&self, s: usize) -> &[usize] {
        &self.of[self.ptr[s]..self.ptr[s + 1]]
    }
}

/// What every part's factorization reads: the analysis, the updates, and whether
/// parts run at once on two threads.
#[derive(Clone, Copy)]
struct Context<'a> {
    symbolic: &'a SymbolicSupernodalCholesky<usize>,
    updates: &'a Updates,
    parallel: bool,
}

/// One part's scratch.
struct Scratch {
    /// Global row → row in the present supernode's block (or [`NONE`]).
    local: Vec<usize>,
    /// An update's destination rows and columns, for each of the two column ranges.
    rows: [Vec<usize>; 2],
    cols: [Vec<usize>; 2],
    /// The diagonal blocks' Cholesky.
    stack: MemBuffer,
}

/// Parts below the root that the tree is cut into, at most: `2^PART_DEPTH` for a
/// binary tree.
const PART_DEPTH: usize = 4;

/// A subtree with less than this share of the whole factorization's work is not cut.
const PART_MIN_SHARE: f64 = 1.0 / 64.0;

/// Supernodes at least this wide take their updates in two column ranges at once.
pub(crate) const SPLIT_MIN_COLUMNS: usize = 96;

impl SubtreeFactor {
    /// The factorization of the lower-triangle pattern `csc` (in the original order)
    /// with the analysis `symbolic` in the order whose inverse is `inverse` (original
    /// index → the factor's); `None` where faer's kernel is not the indexed one (no
    /// AVX2 and FMA, or not x86-64), or if the analysis does not hold an entry of the
    /// pattern.
    pub(crate) fn new(
        csc: &SymbolicSparseColMat<usize>,
        symbolic: &SymbolicSupernodalCholesky<usize>,
        inverse: &[usize],
    ) -> Option<Self> {
        kernel()?;
        let n_super = symbolic.n_supernodes();
        let n = symbolic.nrows();
        let begin = symbolic.supernode_begin();
        let end = symbolic.supernode_end();
        let mut super_of = vec![0; n];
        for s in 0..n_super {
            super_of[begin[s]..end[s]].fill(s);
        }
        // D_s: the supernodes with a row in C_s, found from their patterns (distinct
        // and ascending, as faer's row-major supernode pattern lists them).
        let mut pairs: Vec<(usize, usize)> = Vec::new();
        for d in 0..n_super {
            let mut last = None;
            for &r in symbolic.supernode(d).pattern() {
                let s = super_of[r];
                if last != Some(s) {
                    pairs.push((s, d));
                    last = Some(s);
                }
            }
        }
        pairs.sort_unstable();
        pairs.dedup();
        let mut updater_ptr = vec![0; n_super + 1];
        for (s, _) in &pairs {
            updater_ptr[s + 1] += 1;
        }
        for s in 0..n_super {
            updater_ptr[s + 1] += updater_ptr[s];
        }
        let mut updates = Updates {
            ptr: updater_ptr,
            of: pairs.iter().map(|(_, d)| *d).collect(),
            split: vec![0; n_super],
        };
        for s in 0..n_super {
            updates.split[s] = split_column(symbolic, &updates, s);
        }
        // Each value's place: column j = min, row i = max of the permuted indices.
        let cpv = symbolic.col_ptr_for_val();
        let mut local = vec![NONE; n];
        let mut dest = vec![0; csc.row_idx().len()];
        let mut by_super: Vec<Vec<(usize, usize, usize)>> = vec![Vec::new(); n_super];
        for c in 0..csc.ncols() {
            for k in csc.col_range(c) {
                let (a, b) = (inverse[csc.row_idx()[k]], inverse[c]);
                let (i, j) = (a.max(b), a.min(b));
                by_super[super_of[j]].push((k, i, j));
            }
        }
        for (s, entries) in by_super.iter().enumerate() {
            let s_pattern = symbolic.supernode(s).pattern();
            let s_ncols = end[s] - begin[s];
            let s_nrows = s_ncols + s_pattern.len();
            for (l, &r) in s_pattern.iter().enumerate() {
                local[r] = s_ncols + l;
            }
            for &(k, i, j) in entries {
                let row = if i < end[s] { i - begin[s] } else { local[i] };
                if row == NONE {
                    // Not an analysis of this pattern: faer's factorization serves.
                    return None;
                }
                dest[k] = cpv[s] + (j - begin[s]) * s_nrows + row;
            }
            for &r in s_pattern {
                local[r] = NONE;
            }
        }
        let root = Tree::new(symbolic, &updates)
            .map(|tree| tree.root())
            .unwrap_or_else(|| Part::leaf(symbolic, 0..n_super));
        Some(Self {
            updates,
            dest,
            root,
        })
    }

    /// The factor `L` (`A = L Lᵀ`) of the matrix with lower-triangle CSC values `vals`
    /// (on the pattern `self` was made for, rounded to single precision) into `values`
    /// (faer's storage for `symbolic`), parts at once on two threads when `parallel`.
    /// An error gives the first non-positive pivot's column, in the factor's order.
    pub(crate) fn factorize(
        &mut self,
        symbolic: &SymbolicSupernodalCholesky<usize>,
        vals: &[f64],
        values: &mut [f32],
        parallel: bool,
    ) -> Result<(), usize> {
        // The same sums as faer's assembly: each value added once to a zero.
        values.fill(0.0);
        for (d, v) in self.dest.iter().zip(vals) {
            values[*d] += *v as f32;
        }
        let cx = Context {
            symbolic,
            updates: &self.updates,
            parallel,
        };
        self.root.run(cx, values, 0)
    }

    /// How many parts the tree is cut into (leaves and parts with children).
    #[cfg(test)]
    pub(crate) fn parts(&self) -> usize {
        fn count(p: &Part) -> usize {
            1 + p.children.iter().map(count).sum::<usize>()
        }
        count(&self.root)
    }
}

/// The supernodal elimination tree, checked to be in postorder with every `D_s` among
/// `s`'s descendants, and each subtree's estimated work.
struct Tree<'a> {
    symbolic: &'a SymbolicSupernodalCholesky<usize>,
    children: Vec<Vec<usize>>,
    roots: Vec<usize>,
    /// The first supernode of each subtree (the subtree of `s` is `first[s]..=s`).
    first: Vec<usize>,
    /// Each subtree's work, in dense multiply-adds (estimated: `w_s · m_s²` for a
    /// supernode of `w_s` columns and `m_s` rows).
    work: Vec<f64>,
}

impl<'a> Tree<'a> {
    fn new(symbolic: &'a SymbolicSupernodalCholesky<usize>, updates: &Updates) -> Option<Self> {
        let n_super = symbolic.n_supernodes();
        let parents = crate::subtree_solve::supernode_parents(symbolic);
        let mut children = vec![Vec::new(); n_super];
        let mut roots = Vec::new();
        for (s, p) in parents.iter().enumerate() {
            match p {
                Some(p) if *p > s => children[*p].push(s),
                Some(_) => return None,
                None => roots.push(s),
            }
        }
        let mut first: Vec<usize> = (0..n_super).collect();
        let mut size = vec![1; n_super];
        let mut work = vec![0.0; n_super];
        for s in 0..n_super {
            let w = (symbolic.supernode_end()[s] - symbolic.supernode_begin()[s]) as f64;
            let m = w + symbolic.supernode(s).pattern().len() as f64;
            work[s] += w * m * m;
            for &c in &children[s] {
                first[s] = first[s].min(first[c]);
                size[s] += size[c];
                work[s] += work[c];
            }
            let postorder = s + 1 - first[s] == size[s];
            let below = updates.of(s).iter().all(|d| (first[s]..s).contains(d));
            if !postorder || !below {
                return None;
            }
        }
        Some(Self {
            symbolic,
            children,
            roots,
            first,
            work,
        })
    }

    /// The tree in parts: a root part with the roots' parts as children.
    fn root(&self) -> Part {
        let total: f64 = self.roots.iter().map(|r| self.work[*r]).sum();
        let n_super = self.symbolic.n_supernodes();
        let children = self
            .roots
            .iter()
            .map(|&r| self.part(r, total * PART_MIN_SHARE, PART_DEPTH))
            .collect();
        Part {
            range: 0..n_super,
            own: n_super,
            children,
            scratch: Scratch::new(self.symbolic, 0..0),
        }
    }

    /// The part of the subtree of `top`: its chain of single children own, cut below
    /// it into its children's parts while `depth` allows and the subtree's work
    /// reaches `min_work`.
    fn part(&self, top: usize, min_work: f64, depth: usize) -> Part {
        let mut c = top;
        while self.children[c].len() == 1 {
            c = self.children[c][0];
        }
        let range = self.first[top]..top + 1;
        if self.children[c].is_empty() || depth == 0 || self.work[top] < min_work {
            return Part::leaf(self.symbolic, range);
        }
        Part {
            own: c,
            children: self.children[c]
                .iter()
                .map(|&child| self.part(child, min_work, depth - 1))
                .collect(),
            scratch: Scratch::new(self.symbolic, c..top + 1),
            range,
        }
    }
}

impl Part {
    /// The supernodes `range`, all own.
    fn leaf(symbolic: &SymbolicSupernodalCholesky<usize>, range: Range<usize>) -> Self {
        Self {
            own: range.start,
            children: Vec::new(),
            scratch: Scratch::new(symbolic, range.clone()),
            range,
        }
    }

    /// Factorizes the part in `values` (the factor's values from index `offset` on,
    /// holding the part's supernodes).
    fn run(&mut self, cx: Context<'_>, values: &mut [f32], offset: usize) -> Result<(), usize> {
        let cpv = cx.symbolic.col_ptr_for_val();
        let (below, _) = values.split_at_mut(cpv[self.own] - offset);
        run_parts(&mut self.children, cx, below, offset)?;
        factor_supernodes(
            cx,
            self.own..self.range.end,
            values,
            offset,
            &mut self.scratch,
        )
    }
}

/// Factorizes consecutive parts `parts` in `values` (from index `offset` on), the two
/// halves of the list at once when `cx.parallel`.
fn run_parts(
    parts: &mut [Part],
    cx: Context<'_>,
    values: &mut [f32],
    offset: usize,
) -> Result<(), usize> {
    match parts {
        [] => Ok(()),
        [part] => part.run(cx, values, offset),
        _ => {
            let (left, right) = parts.split_at_mut(parts.len() / 2);
            let cut = cx.symbolic.col_ptr_for_val()[right[0].range.start] - offset;
            let (vl, vr) = values.split_at_mut(cut);
            let (a, b) = crate::parallel::join(
                cx.parallel,
                || run_parts(left, cx, vl, offset),
                || run_parts(right, cx, vr, offset + cut),
            );
            a.and(b)
        }
    }
}

impl Scratch {
    /// Scratch for the supernodes `own` of `symbolic`.
    fn new(symbolic: &SymbolicSupernodalCholesky<usize>, own: Range<usize>) -> Self {
        let widest = own
            .map(|s| symbolic.supernode_end()[s] - symbolic.supernode_begin()[s])
            .max()
            .unwrap_or(0);
        Self {
            local: vec![NONE; symbolic.nrows()],
            rows: [Vec::new(), Vec::new()],
            cols: [Vec::new(), Vec::new()],
            stack: MemBuffer::new(cholesky_in_place_scratch::<f32>(
                widest,
                Par::Seq,
                Default::default(),
            )),
        }
    }
}

/// faer's indexed product kernel for `f32` on this processor, as faer chooses it.
#[cfg(target_arch = "x86_64")]
fn kernel() -> Option<private_gemm_x86::InstrSet> {
    if std::arch::is_x86_feature_detected!("avx512f") {
        Some(private_gemm_x86::InstrSet::Avx512)
    } else if std::arch::is_x86_feature_detected!("avx2")
        && std::arch::is_x86_feature_detected!("fma")
    {
        Some(private_gemm_x86::InstrSet::Avx256)
    } else {
        None
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn kernel() -> Option<()> {
    None
}

/// Supernodes `supernodes` of the factor, in order, in `values` (the factor's values
/// from index `offset` on, holding every supernode of the range and of its `D_s`). A
/// supernode of at least [`SPLIT_MIN_COLUMNS`] columns takes its updates in two column
/// ranges, at once when `cx.parallel`: each entry gets the same updates in the same
/// order.
fn factor_supernodes(
    cx: Context<'_>,
    supernodes: Range<usize>,
    values: &mut [f32],
    offset: usize,
    scratch: &mut Scratch,
) -> Result<(), usize> {
    let Context {
        symbolic,
        updates,
        parallel,
    } = cx;
    let begin = symbolic.supernode_begin();
    let end = symbolic.supernode_end();
    let cpv = symbolic.col_ptr_for_val();
    for s in supernodes {
        let (s_start, s_end) = (begin[s], end[s]);
        let s_pattern = symbolic.supernode(s).pattern();
        let s_ncols = s_end - s_start;
        let s_nrows = s_ncols + s_pattern.len();
        for (l, &r) in s_pattern.iter().enumerate() {
            scratch.local[r] = s_ncols + l;
        }
        let (head, tail) = values.split_at_mut(cpv[s] - offset);
        let head = &*head;
        let mut ls =
            MatMut::from_column_major_slice_mut(&mut tail[..cpv[s + 1] - cpv[s]], s_nrows, s_ncols);
        let d_s = updates.of(s);
        let at = |d: usize| Updater::new(symbolic, head, offset, d, s_start, s_end);
        let Scratch {
            local, rows, cols, ..
        } = scratch;
        let local = &*local;
        let [rows_a, rows_b] = rows;
        let [cols_a, cols_b] = cols;
        let m = updates.split[s];
        if m > 0 {
            let (mut left, mut right) = ls.rb_mut().split_at_col_mut(m);
            crate::parallel::join(
                parallel,
                || {
                    for &d in d_s {
                        at(d).apply(left.rb_mut(), 0..m, local, rows_a, cols_a);
                    }
                },
                || {
                    for &d in d_s {
                        at(d).apply(right.rb_mut(), m..s_ncols, local, rows_b, cols_b);
                    }
                },
            );
        } else {
            for &d in d_s {
                at(d).apply(ls.rb_mut(), 0..s_ncols, local, rows_a, cols_a);
            }
        }
        for &r in s_pattern {
            scratch.local[r] = NONE;
        }
        let (mut top, mut bottom) = ls.split_at_row_mut(s_ncols);
        cholesky_in_place(
            top.rb_mut(),
            Default::default(),
            Par::Seq,
            MemStack::new(&mut scratch.stack),
            Default::default(),
        )
        .map_err(|e| match e {
            faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index } => {
                index + s_start
            }
        })?;
        solve_lower_triangular_in_place(
            top.rb().conjugate(),
            bottom.rb_mut().transpose_mut(),
            Par::Seq,
        );
    }
    Ok(())
}

/// The local column that splits supernode `s`'s updates into two column ranges of
/// about equal work, for a supernode of at least [`SPLIT_MIN_COLUMNS`] columns (0
/// otherwise). Column `j` takes, from each `d ∈ D_s` with a row in it (its `t`-th row
/// in `s`'s columns), `(|R_d≥| − t) w_d` multiply-adds: the lower trapezoid of `d`'s
/// update from that column on, `w_d` deep.
fn split_column(
    symbolic: &SymbolicSupernodalCholesky<usize>,
    updates: &Updates,
    s: usize,
) -> usize {
    let (begin, end) = (symbolic.supernode_begin(), symbolic.supernode_end());
    let (s_start, s_end) = (begin[s], end[s]);
    let ncols = s_end - s_start;
    if ncols < SPLIT_MIN_COLUMNS {
        return 0;
    }
    let mut work = vec![0.0f64; ncols];
    for &d in updates.of(s) {
        let d_pattern = symbolic.supernode(d).pattern();
        let depth = (end[d] - begin[d]) as f64;
        let start = d_pattern.partition_point(|&r| r < s_start);
        let below = &d_pattern[start..];
        for (t, &r) in below.iter().take_while(|&&r| r < s_end).enumerate() {
            work[r - s_start] += (below.len() - t) as f64 * depth;
        }
    }
    let total: f64 = work.iter().sum();
    let mut sum = 0.0;
    for (j, w) in work.iter().enumerate() {
        sum += w;
        if 2.0 * sum >= total {
            return (j + 1).clamp(1, ncols - 1);
        }
    }
    ncols / 2
}

/// Descendant `d`'s update of supernode `s` (columns `s_start..s_end`).
struct Updater<'a> {
    /// `d`'s rows from the first in `s`'s columns on, in `s`'s block (global).
    below: &'a [usize],
    /// How many of them are `s`'s columns.
    mid: usize,
    /// `L[below, C_d]`.
    ld_below: MatRef<'a, f32>,
    s_start: usize,
}

impl<'a> Updater<'a> {
    fn new(
        symbolic: &'a SymbolicSupernodalCholesky<usize>,
        head: &'a [f32],
        offset: usize,
        d: usize,
        s_start: usize,
        s_end: usize,
    ) -> Self {
        let cpv = symbolic.col_ptr_for_val();
        let d_pattern = symbolic.supernode(d).pattern();
        let d_ncols = symbolic.supernode_end()[d] - symbolic.supernode_begin()[d];
        let d_nrows = d_ncols + d_pattern.len();
        let ld = MatRef::from_column_major_slice(
            &head[cpv[d] - offset..cpv[d + 1] - offset],
            d_nrows,
            d_ncols,
        );
        let start = d_pattern.partition_point(|&r| r < s_start);
        let below = &d_pattern[start..];
        Self {
            mid: below.partition_point(|&r| r < s_end),
            ld_below: ld.subrows(d_ncols + start, below.len()),
            below,
            s_start,
        }
    }

    /// Subtracts the update's part in `s`'s local columns `cols` from `c` (those
    /// columns of `s`'s block): the update's rows from the first of those columns on,
    /// so that the kernel's lower triangle (by position) is the same as for the whole.
    fn apply(
        &self,
        c: MatMut<'_, f32>,
        cols: Range<usize>,
        local: &[usize],
        rows_buf: &mut Vec<usize>,
        cols_buf: &mut Vec<usize>,
    ) {
        let mid = &self.below[..self.mid];
        let k0 = mid.partition_point(|&r| r - self.s_start < cols.start);
        let k1 = mid.partition_point(|&r| r - self.s_start < cols.end);
        if k0 == k1 {
            return;
        }
        rows_buf.clear();
        rows_buf.extend(self.below[k0..].iter().enumerate().map(|(i, &r)| {
            if k0 + i < self.mid {
                r - self.s_start
            } else {
                local[r]
            }
        }));
        cols_buf.clear();
        cols_buf.extend(mid[k0..k1].iter().map(|&r| r - self.s_start - cols.start));
        let ld_below = self.ld_below.subrows(k0, self.below.len() - k0);
        let ld_mid = self.ld_below.subrows(k0, k1 - k0);
        update(c, rows_buf, cols_buf, ld_below, ld_mid);
    }
}

/// `C[rows, cols] −= lower(A Bᵀ)` with `A = ld_below`, `B = ld_mid` (its first
/// `cols.len()` rows): faer's call of its indexed kernel in the supernodal
/// factorization (`spicy_matmul` with a lower-triangular destination, `Accum::Add`,
/// `α = −1`, one thread).
#[cfg(target_arch = "x86_64")]
fn update(
    c: MatMut<'_, f32>,
    rows: &[usize],
    cols: &[usize],
    ld_below: MatRef<'_, f32>,
    ld_mid: MatRef<'_, f32>,
) {
    use private_gemm_x86::{gemm, Accum, DType, DstKind, IType};
    let (nrows, ncols, depth) = (ld_below.nrows(), ld_mid.nrows(), ld_below.ncols());
    if nrows == 0 || ncols == 0 {
        return;
    }
    // Checked as faer checks them: the kernel indexes `c` by them without bounds.
    assert!(rows.len() == nrows && cols.len() == ncols);
    assert!(rows.iter().all(|&i| i < c.nrows()) && cols.iter().all(|&j| j < c.ncols()));
    let Some(instr) = kernel() else {
        unreachable!("SubtreeFactor::new checks the kernel");
    };
    let alpha = -1.0f32;
    let b = ld_mid.transpose();
    // SAFETY: the pointers and strides describe `c`, `ld_below` and `b`, which live for
    // the call; every index is in bounds (checked above) and `c` does not overlap the
    // factor's earlier supernodes, which `ld_below` and `b` view.
    unsafe {
        gemm(
            DType::F32,
            IType::U64,
            instr,
            nrows,
            ncols,
            depth,
            c.as_ptr_mut() as _,
            c.row_stride(),
            c.col_stride(),
            rows.as_ptr() as _,
            cols.as_ptr() as _,
            DstKind::Lower,
            Accum::Add,
            ld_below.as_ptr() as _,
            ld_below.row_stride(),
            ld_below.col_stride(),
            false,
            core::ptr::null(),
            0,
            b.as_ptr() as _,
            b.row_stride(),
            b.col_stride(),
            true,
            &raw const alpha as _,
            1,
        );
    }
}

#[cfg(not(target_arch = "x86_64"))]
fn update(_: MatMut<'_, f32>, _: &[usize], _: &[usize], _: MatRef<'_, f32>, _: MatRef<'_, f32>) {
    unreachable!("SubtreeFactor::new returns None off x86-64");
}
