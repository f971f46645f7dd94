//! A fill-reducing ordering of a sparse symmetric matrix by nested dissection: the graph of
//! its pattern, with the degrees of freedom of a node (consecutive rows with the same
//! pattern) merged into one vertex, is split by a vertex separator taken from a breadth-first
//! level structure (several roots tried, the separator thinned), recursively, and the small
//! pieces are ordered by approximate minimum degree (faer's AMD). Each part is numbered
//! before its separator, so the factor's fill stays within the parts and the separators.
//! A piece that is not connected is ordered component by component.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::amd;
use faer::sparse::SymbolicSparseColMatRef;

/// Pieces with at most this many vertices (merged nodes) are ordered by AMD.
const LEAF: usize = 120;

/// A permutation of the rows.
pub(crate) struct Ordering {
    /// New position to old row: row `forward[p]` of the matrix is numbered p.
    pub forward: Vec<usize>,
    /// Old row to new position.
    pub inverse: Vec<usize>,
}

/// A symmetric graph in compressed rows, each vertex standing for `weight` rows.
struct Graph {
    start: Vec<usize>,
    adjacent: Vec<u32>,
    weight: Vec<usize>,
}

impl Graph {
    fn neighbours(&self, v: usize) -> &[u32] {
        &self.adjacent[self.start[v]..self.start[v + 1]]
    }

    fn len(&self) -> usize {
        self.weight.len()
    }
}

/// The graph of the pattern (lower triangle by columns, rows ascending), both directions,
/// without the diagonal; neighbours ascending.
fn full_graph(n: usize, col_ptr: &[usize], row_idx: &[usize]) -> Graph {
    let mut degree = vec![0usize; n + 1];
    for j in 0..n {
        for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
            if i != j {
                degree[i + 1] += 1;
                degree[j + 1] += 1;
            }
        }
    }
    for v in 0..n {
        degree[v + 1] += degree[v];
    }
    let start = degree;
    let mut next = start.clone();
    let mut adjacent = vec![0u32; start[n]];
    for j in 0..n {
        for &i in &row_idx[col_ptr[j]..col_ptr[j + 1]] {
            if i != j {
                adjacent[next[j]] = i as u32;
                next[j] += 1;
                adjacent[next[i]] = j as u32;
                next[i] += 1;
            }
        }
    }
    Graph {
        start,
        adjacent,
        weight: vec![1; n],
    }
}

/// Whether consecutive vertices v and v + 1 have the same closed neighbourhood.
fn same_node(g: &Graph, v: usize) -> bool {
    let (a, b) = (g.neighbours(v), g.neighbours(v + 1));
    if a.len() != b.len() || a.binary_search(&(v as u32 + 1)).is_err() {
        return false;
    }
    // a with v + 1 replaced by v is b (both ascending)
    let mut a = a
        .iter()
        .map(|&x| if x as usize == v + 1 { v as u32 } else { x });
    let mut previous = None;
    b.iter().all(|&y| {
        let x = a.next();
        let ok = x == Some(y) && previous.is_none_or(|p| p < y);
        previous = Some(y);
        ok
    })
}

/// Merge runs of consecutive vertices with the same closed neighbourhood (the degrees of
/// freedom of one node): the merged graph and each original vertex's merged vertex.
fn compress(g: &Graph) -> (Graph, Vec<usize>) {
    let n = g.len();
    let mut group = vec![0usize; n];
    let mut weight = Vec::new();
    for v in 0..n {
        if v > 0 && same_node(g, v - 1) {
            group[v] = group[v - 1];
            *weight.last_mut().expect("a group") += 1;
        } else {
            group[v] = weight.len();
            weight.push(1);
        }
    }
    let mut start = vec![0usize];
    let mut adjacent = Vec::new();
    let mut v = 0;
    for (c, &w) in weight.iter().enumerate() {
        for &u in g.neighbours(v) {
            let d = group[u as usize] as u32;
            if d as usize != c && adjacent[*start.last().expect("a start")..].last() != Some(&d) {
                adjacent.push(d);
            }
        }
        start.push(adjacent.len());
        v += w;
    }
    (
        Graph {
            start,
            adjacent,
            weight,
        },
        group,
    )
}

/// Scratch arrays over the vertices, reused by every piece.
struct Work {
    /// The piece a vertex is in (a stamp).
    piece: Vec<usize>,
    /// Breadth-first level within the current piece.
    level: Vec<usize>,
    /// Which side of the current split: 0, 1, or 2 for the separator.
    side: Vec<u8>,
    stamp: usize,
}

/// A breadth-first level structure of a piece from a root: the vertices in the order
/// reached, and where each level starts in it.
struct Levels {
    order: Vec<usize>,
    starts: Vec<usize>,
}

fn levels(g: &Graph, work: &mut Work, root: usize) -> Levels {
    let stamp = work.stamp;
    let mut order = vec![root];
    let mut starts = vec![0];
    work.level[root] = 0;
    work.piece[root] = stamp + 1;
    let mut head = 0;
    while head < order.len() {
        starts.push(order.len());
        let end = order.len();
        for k in head..end {
            let v = order[k];
            for &u in g.neighbours(v) {
                let u = u as usize;
                if work.piece[u] == stamp {
                    work.piece[u] = stamp + 1;
                    work.level[u] = work.level[v] + 1;
                    order.push(u);
                }
            }
        }
        head = end;
    }
    starts.pop();
    // restore the piece's stamp
    for &v in &order {
        work.piece[v] = stamp;
    }
    Levels { order, starts }
}

/// The best level of a structure as a separator: (its cost, level), the cost the
/// separator's weight over the lighter side's (at least a fifth of the whole).
fn best_level(g: &Graph, l: &Levels) -> Option<(f64, usize)> {
    let depth = l.starts.len();
    let weights: Vec<usize> = (0..depth)
        .map(|k| {
            let end = l.starts.get(k + 1).copied().unwrap_or(l.order.len());
            l.order[l.starts[k]..end].iter().map(|&v| g.weight[v]).sum()
        })
        .collect();
    let total: usize = weights.iter().sum();
    let mut below = 0usize;
    let mut best: Option<(f64, usize)> = None;
    for (k, &s) in weights.iter().enumerate() {
        let above = total - below - s;
        if k > 0 && k + 1 < depth {
            let lighter = below.min(above);
            if 5 * lighter >= total - s {
                let cost = s as f64 / lighter as f64;
                if best.is_none_or(|(c, _)| cost < c) {
                    best = Some((cost, k));
                }
            }
        }
        below += s;
    }
    best
}

/// A piece split in three: one side, the other, and the separator between them.
struct Parts {
    first: Vec<usize>,
    second: Vec<usize>,
    separator: Vec<usize>,
}

/// Split a piece (every vertex stamped `work.stamp`) by the best level separator over a few
/// roots, thinned; None when no level separates it well (order it whole).
fn split(g: &Graph, work: &mut Work, piece: &[usize]) -> Option<Parts> {
    let start = levels(g, work, piece[0]);
    let last = &start.order[*start.starts.last().expect("a level")..];
    let mut roots = vec![last[0], last[last.len() / 2], last[last.len() - 1]];
    roots.dedup();
    let mut best: Option<(f64, usize, Levels)> = None;
    for round in 0..2 {
        for &r in &roots {
            let l = levels(g, work, r);
            if let Some((cost, k)) = best_level(g, &l) {
                if best.as_ref().is_none_or(|(c, _, _)| cost < *c) {
                    best = Some((cost, k, l));
                }
            }
        }
        if round == 0 {
            let Some((_, _, l)) = &best else { break };
            let last = &l.order[*l.starts.last().expect("a level")..];
            roots = vec![last[last.len() / 2]];
        }
    }
    let (_, k, l) = best?;
    Some(thin(g, work, &l, k))
}

/// The sides of level k as a separator, thinned: a separator vertex with no neighbour on
/// the far side joins the near one, then one with no neighbour on the near side the far.
fn thin(g: &Graph, work: &mut Work, l: &Levels, k: usize) -> Parts {
    for &v in &l.order {
        work.side[v] = match work.level[v] {
            x if x < k => 0,
            x if x == k => 2,
            _ => 1,
        };
    }
    let end = l.starts.get(k + 1).copied().unwrap_or(l.order.len());
    let candidates = &l.order[l.starts[k]..end];
    for (from, to) in [(1u8, 0u8), (0, 1)] {
        for &v in candidates {
            if work.side[v] == 2
                && !g
                    .neighbours(v)
                    .iter()
                    .any(|&u| work.side[u as usize] == from && work.piece[u as usize] == work.stamp)
            {
                work.side[v] = to;
            }
        }
    }
    let mut parts = Parts {
        first: Vec::new(),
        second: Vec::new(),
        separator: Vec::new(),
    };
    for &v in &l.order {
        match work.side[v] {
            0 => parts.first.push(v),
            1 => parts.second.push(v),
            _ => parts.separator.push(v),
        }
    }
    parts
}

/// The connected components of a piece (every vertex stamped `work.stamp`), each vertex
/// reached once; the stamps as they were.
fn components(g: &Graph, work: &mut Work, piece: &[usize]) -> Vec<Vec<usize>> {
    let stamp = work.stamp;
    let mut found: Vec<Vec<usize>> = Vec::new();
    for &root in piece {
        if work.piece[root] != stamp {
            continue;
        }
        let mut order = vec![root];
        work.piece[root] = stamp + 1;
        let mut head = 0;
        while head < order.len() {
            let v = order[head];
            head += 1;
            for &u in g.neighbours(v) {
                let u = u as usize;
                if work.piece[u] == stamp {
                    work.piece[u] = stamp + 1;
                    order.push(u);
                }
            }
        }
        found.push(order);
    }
    for c in &found {
        for &v in c {
            work.piece[v] = stamp;
        }
    }
    found
}

/// Order a small piece by AMD on the graph it induces; its vertices ascending.
fn leaf(g: &Graph, work: &mut Work, piece: &mut [usize]) {
    piece.sort_unstable();
    let m = piece.len();
    if m <= 2 {
        return;
    }
    for (local, &v) in piece.iter().enumerate() {
        work.level[v] = local;
    }
    let mut col_ptr = vec![0usize];
    let mut rows = Vec::new();
    for &v in piece.iter() {
        for &u in g.neighbours(v) {
            if work.piece[u as usize] == work.stamp {
                rows.push(work.level[u as usize]);
            }
        }
        col_ptr.push(rows.len());
    }
    let pattern = SymbolicSparseColMatRef::new_checked(m, m, &col_ptr, None, &rows);
    let (mut perm, mut inv) = (vec![0usize; m], vec![0usize; m]);
    let Ok(mut scratch) = MemBuffer::try_new(amd::order_scratch::<usize>(m, rows.len())) else {
        return;
    };
    if amd::order(
        &mut perm,
        &mut inv,
        pattern,
        amd::Control::default(),
        MemStack::new(&mut scratch),
    )
    .is_ok()
    {
        let sorted = piece.to_vec();
        for (p, &old) in perm.iter().enumerate() {
            piece[p] = sorted[old];
        }
    }
}

/// Nested dissection of the merged graph: each vertex's position (in merged vertices).
fn dissect(g: &Graph) -> Vec<usize> {
    let n = g.len();
    let mut work = Work {
        piece: vec![0; n],
        level: vec![0; n],
        side: vec![0; n],
        stamp: 0,
    };
    let mut position = vec![0usize; n];
    // pieces still to order, each with the first position it takes
    let mut stack: Vec<(Vec<usize>, usize)> = vec![((0..n).collect(), 0)];
    while let Some((mut piece, lo)) = stack.pop() {
        work.stamp += 2;
        for &v in &piece {
            work.piece[v] = work.stamp;
        }
        let mut pieces = components(g, &mut work, &piece);
        if pieces.len() > 1 {
            // each component on its own, one after another: nothing couples them
            let mut at = lo;
            for c in pieces.drain(..) {
                let len = c.len();
                stack.push((c, at));
                at += len;
            }
            continue;
        }
        let parts = if piece.len() > LEAF {
            split(g, &mut work, &piece)
        } else {
            None
        };
        let Some(parts) = parts.filter(|p| !p.first.is_empty() && !p.second.is_empty()) else {
            leaf(g, &mut work, &mut piece);
            for (k, &v) in piece.iter().enumerate() {
                position[v] = lo + k;
            }
            continue;
        };
        let (a, b) = (parts.first.len(), parts.second.len());
        for (k, &v) in parts.separator.iter().enumerate() {
            position[v] = lo + a + b + k;
        }
        stack.push((parts.second, lo + a));
        stack.push((parts.first, lo));
    }
    position
}

/// The nested-dissection ordering of the pattern of a symmetric matrix (its lower
/// triangle by columns, rows ascending).
pub(crate) fn nested_dissection(n: usize, col_ptr: &[usize], row_idx: &[usize]) -> Ordering {
    let full = full_graph(n, col_ptr, row_idx);
    let (merged, group) = compress(&full);
    drop(full);
    let position = dissect(&merged);
    // each merged vertex's first row in the new numbering, its rows consecutive
    let mut by_position = vec![0usize; merged.len()];
    for (v, &p) in position.iter().enumerate() {
        by_position[p] = v;
    }
    let mut first_row = vec![0usize; merged.len() + 1];
    let mut row = 0;
    for &v in &by_position {
        first_row[v] = row;
        row += merged.weight[v];
    }
    let mut inverse = vec![0usize; n];
    let mut next = first_row.clone();
    for old in 0..n {
        let v = group[old];
        inverse[old] = next[v];
        next[v] += 1;
    }
    let mut forward = vec![0usize; n];
    for (old, &new) in inverse.iter().enumerate() {
        forward[new] = old;
    }
    Ordering { forward, inverse }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The lower triangle of a 9-point grid of nx x ny nodes with `dof` rows each.
    fn grid(nx: usize, ny: usize, dof: usize) -> (usize, Vec<usize>, Vec<usize>) {
        let node = |i: usize, j: usize| i * ny + j;
        let n = nx * ny * dof;
        let mut cols: Vec<Vec<usize>> = vec![Vec::new(); n];
        for i in 0..nx {
            for j in 0..ny {
                for (di, dj) in [(0i64, 0i64), (0, 1), (1, -1), (1, 0), (1, 1)] {
                    let (a, b) = (i as i64 + di, j as i64 + dj);
                    if a < 0 || b < 0 || a >= nx as i64 || b >= ny as i64 {
                        continue;
                    }
                    let (p, q) = (node(i, j), node(a as usize, b as usize));
                    for r in 0..dof {
                        for s in 0..dof {
                            let (x, y) = (p * dof + r, q * dof + s);
                            if y >= x {
                                cols[x].push(y);
                            }
                        }
                    }
                }
            }
        }
        let mut col_ptr = vec![0];
        let mut row_idx = Vec::new();
        for mut c in cols {
            c.sort_unstable();
            c.dedup();
            row_idx.extend(c);
            col_ptr.push(row_idx.len());
        }
        (n, col_ptr, row_idx)
    }

    /// Whether the ordering is a permutation with its inverse, keeping a node's rows together.
    fn check_permutation(o: &Ordering, n: usize, dof: usize) {
        let mut seen = vec![false; n];
        for &f in &o.forward {
            assert!(!seen[f]);
            seen[f] = true;
        }
        for (new, &old) in o.forward.iter().enumerate() {
            assert_eq!(o.inverse[old], new);
        }
        for node in 0..n / dof {
            for r in 1..dof {
                assert_eq!(o.inverse[dof * node] + r, o.inverse[dof * node + r]);
            }
        }
    }

    /// The entries of the factor of the pattern in the given ordering.
    fn factor_entries(
        n: usize,
        col_ptr: &[usize],
        row_idx: &[usize],
        o: Option<&Ordering>,
    ) -> usize {
        use faer::sparse::linalg::cholesky::{factorize_symbolic_cholesky, SymmetricOrdering};
        let pattern = SymbolicSparseColMatRef::new_checked(n, n, col_ptr, None, row_idx);
        let ordering = match o {
            Some(o) => SymmetricOrdering::Custom(faer::perm::PermRef::new_checked(
                &o.forward, &o.inverse, n,
            )),
            None => SymmetricOrdering::Amd,
        };
        factorize_symbolic_cholesky(pattern, faer::Side::Lower, ordering, Default::default())
            .expect("a symbolic factor")
            .len_val()
    }

    #[test]
    fn nested_dissection_of_a_grid_fills_less_than_minimum_degree() {
        // large enough for the separators to pay (at 120 x 90 nodes both are within 3 %)
        let (n, col_ptr, row_idx) = grid(260, 200, 2);
        let o = nested_dissection(n, &col_ptr, &row_idx);
        check_permutation(&o, n, 2);
        let (nd, amd) = (
            factor_entries(n, &col_ptr, &row_idx, Some(&o)),
            factor_entries(n, &col_ptr, &row_idx, None),
        );
        assert!(nd < amd, "nested dissection {nd} entries, AMD {amd}");
    }

    #[test]
    fn pieces_that_are_not_connected_are_ordered_one_by_one() {
        // a diagonal matrix: every row its own component
        let n = 5000;
        let col_ptr: Vec<usize> = (0..=n).collect();
        let row_idx: Vec<usize> = (0..n).collect();
        let o = nested_dissection(n, &col_ptr, &row_idx);
        check_permutation(&o, n, 1);
        assert_eq!(factor_entries(n, &col_ptr, &row_idx, Some(&o)), n);
        // two grids side by side, not coupled
        let (m, cp, ri) = grid(30, 20, 2);
        let mut col_ptr = cp.clone();
        let mut row_idx = ri.clone();
        for j in 0..m {
            col_ptr.push(ri.len() + cp[j + 1]);
        }
        row_idx.extend(ri.iter().map(|&i| i + m));
        let o = nested_dissection(2 * m, &col_ptr, &row_idx);
        check_permutation(&o, 2 * m, 2);
        // no fill crosses from one grid to the other: each fills as it does alone
        let whole = factor_entries(2 * m, &col_ptr, &row_idx, Some(&o));
        let alone = nested_dissection(m, &cp, &ri);
        let half = factor_entries(m, &cp, &ri, Some(&alone));
        assert!(
            whole <= 2 * half + half / 50,
            "{whole} against {half} for each grid"
        );
    }
}
