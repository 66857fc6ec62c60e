//! The system matrix's pattern (lower triangle, compressed sparse columns) and the
//! slots through which assembly adds into its values; grown in place when an external
//! term couples a node pair for the first time.

use super::factor::factorization_error;
use crate::element::Tet;
use crate::FemError;
use faer::sparse::{Pair, SymbolicSparseColMat};
use rustc_hash::FxHashMap as HashMap;

/// A pattern with its slots.
pub(crate) struct Pattern {
    pub(super) csc: SymbolicSparseColMat<usize>,
    /// For each element entry in assembly order (the order of [`visit_entries`]), its
    /// position in the CSC values. Four bytes: every assembly reads them all (at 12
    /// cells 0.8 million of them), and the finest mesh's pattern
    /// ([`crate::mesh::MAX_CELLS`]: about 4.3 million entries) is far below `u32::MAX`.
    pub(super) slots: Vec<u32>,
    /// CSC slots of the lower-triangle entries of each externally coupled node block
    /// (row-major 3×3, or `usize::MAX` for entries on fixed DOFs or above the diagonal).
    pub(super) extra_slots: HashMap<(usize, usize), [usize; 9]>,
    /// How many node pairs `(a ≥ b)` only external terms couple.
    pub(super) extra_pairs: usize,
    /// Growths so far: which pattern a factor's analysis belongs to.
    pub(super) version: usize,
}

/// A pattern whose entry `slot` does not fit the four-byte tissue slots.
pub(super) fn too_many_entries(slot: usize) -> FemError {
    FemError::Factorization(format!(
        "pattern entry {slot} past the 2^32 entries of the tissue slots"
    ))
}

/// The position of entry `(r, c)` in the CSC values of `pattern`.
///
/// The pattern is built from every entry that is later written, so a miss is a broken
/// invariant: it is an error, never a write into some other entry.
pub(super) fn slot(
    pattern: &SymbolicSparseColMat<usize>,
    r: usize,
    c: usize,
) -> Result<usize, FemError> {
    let range = pattern.col_range(c);
    let rows = &pattern.row_idx()[range.clone()];
    rows.binary_search(&r)
        .map(|i| range.start + i)
        .map_err(|_| FemError::MissingPatternEntry { row: r, col: c })
}

/// The CSC slots of node block `(a, b)` in `pattern` (row-major, `usize::MAX` for
/// entries not stored), or the first of its entries that the pattern does not hold.
pub(super) fn block_slots(
    pattern: &SymbolicSparseColMat<usize>,
    dof: &[Option<usize>],
    a: usize,
    b: usize,
) -> Result<[usize; 9], FemError> {
    let mut out = [usize::MAX; 9];
    let mut result = Ok(());
    for_block_entries(dof, a, b, |k, r, c| {
        if result.is_ok() {
            match slot(pattern, r, c) {
                Ok(s) => out[k] = s,
                Err(e) => result = Err(e),
            }
        }
    });
    result.map(|()| out)
}

impl Pattern {
    /// Zeroed CSC values for the pattern.
    pub(crate) fn zero_values(&self) -> Vec<f64> {
        vec![0.0; self.csc.row_idx().len()]
    }

    /// The slots of the tissue entries, in assembly order: element entries in the
    /// order of [`visit_entries`].
    pub(crate) fn tissue_slots(&self) -> &[u32] {
        &self.slots
    }

    /// The slots of node block `(a, b)`, `a ≥ b`, of an external term (see
    /// [`Solver::ensure_blocks`]); `usize::MAX` marks entries not stored.
    ///
    /// # Panics
    /// If the block was never passed to [`Solver::ensure_blocks`].
    pub(crate) fn extra_slots(&self, a: usize, b: usize) -> [usize; 9] {
        self.extra_slots[&(a, b)]
    }

    /// The pattern of the tissue entries, with their slots.
    pub(super) fn new(tets: &[Tet], dof: &[Option<usize>], free: usize) -> Result<Self, FemError> {
        let mut pairs = Vec::new();
        visit_entries(tets, dof, |_, r, c| pairs.push(Pair::new(r, c)));
        let elements = pairs.len();
        pairs.extend((0..free).map(|d| Pair::new(d, d)));
        let (csc, _) = SymbolicSparseColMat::try_new_from_indices(free, free, &pairs)
            .map_err(factorization_error)?;
        let slots = pairs[..elements]
            .iter()
            .map(|p| {
                let s = slot(&csc, p.row, p.col)?;
                u32::try_from(s).map_err(|_| too_many_entries(s))
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            csc,
            slots,
            extra_slots: HashMap::default(),
            extra_pairs: 0,
            version: 0,
        })
    }

    /// Adds the entries of node blocks `blocks` (`a ≥ b`, not all held) to the pattern:
    /// merged into their columns in row order, every slot moved to its entry's new
    /// position; then gives the blocks their slots.
    pub(super) fn grow(
        &mut self,
        dof: &[Option<usize>],
        blocks: &[(usize, usize)],
    ) -> Result<(), FemError> {
        let mut add = Vec::new();
        for &(a, b) in blocks {
            for_block_entries(dof, a, b, |_, r, c| {
                if slot(&self.csc, r, c).is_err() {
                    add.push((c, r));
                }
            });
        }
        add.sort_unstable();
        add.dedup();
        let n = self.csc.ncols();
        let (old_ptr, old_rows) = (self.csc.col_ptr(), self.csc.row_idx());
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut rows = Vec::with_capacity(old_rows.len() + add.len());
        let mut moved = vec![0; old_rows.len()];
        let mut new = add.iter().peekable();
        col_ptr.push(0);
        for c in 0..n {
            let mut old = old_ptr[c]..old_ptr[c + 1];
            loop {
                let next_new = new.peek().filter(|(col, _)| *col == c).map(|(_, r)| *r);
                match (old.clone().next(), next_new) {
                    (Some(p), Some(r)) if r < old_rows[p] => {
                        rows.push(r);
                        new.next();
                    }
                    (None, Some(r)) => {
                        rows.push(r);
                        new.next();
                    }
                    (Some(p), _) => {
                        moved[p] = rows.len();
                        rows.push(old_rows[p]);
                        old.next();
                    }
                    (None, None) => break,
                }
            }
            col_ptr.push(rows.len());
        }
        self.csc = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, rows);
        for s in &mut self.slots {
            let m = moved[*s as usize];
            *s = u32::try_from(m).map_err(|_| too_many_entries(m))?;
        }
        for block in self.extra_slots.values_mut() {
            for s in block.iter_mut().filter(|s| **s != usize::MAX) {
                *s = moved[*s];
            }
        }
        for &(a, b) in blocks {
            let s = block_slots(&self.csc, dof, a, b)?;
            self.extra_slots.insert((a, b), s);
        }
        self.extra_pairs += blocks.len();
        self.version += 1;
        Ok(())
    }
}

/// Calls `f(k, row, col)` for the lower-triangle free entries of node block `(a, b)`,
/// `k = 3 i + j` being the entry's index in the row-major 3×3 block.
pub(crate) fn for_block_entries(
    dof: &[Option<usize>],
    a: usize,
    b: usize,
    mut f: impl FnMut(usize, usize, usize),
) {
    for i in 0..3 {
        for j in 0..3 {
            if let (Some(r), Some(c)) = (dof[3 * a + i], dof[3 * b + j]) {
                if r >= c {
                    f(3 * i + j, r, c);
                }
            }
        }
    }
}

/// Calls `f(local, row, col)` for every lower-triangle stiffness entry between free
/// DOFs, in the fixed order in which the tissue fills the matrix: element by element,
/// node blocks `(a, b)` with `a ≥ b` in element order, entries as in
/// [`for_block_entries`]; `local = 12 (3 a' + i) + 3 b' + j` is the entry's index in the
/// element's row-major 12 × 12 matrix (`a'`, `b'` the nodes' places in the element).
pub(crate) fn visit_entries(
    tets: &[Tet],
    dof: &[Option<usize>],
    mut f: impl FnMut(usize, usize, usize),
) {
    for t in tets {
        for (la, &a) in t.nodes.iter().enumerate() {
            for (lb, &b) in t.nodes.iter().enumerate() {
                if a >= b {
                    for_block_entries(dof, a, b, |k, r, c| {
                        f(12 * (3 * la + k / 3) + 3 * lb + k % 3, r, c)
                    });
                }
            }
        }
    }
}
