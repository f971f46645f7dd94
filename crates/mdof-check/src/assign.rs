//! Matching what a student gave (modes, frequencies, equations, modal masses) to the
//! system's as a global assignment: each item to the one it fits best, never two to one, a
//! right one never displaced by a wrong one — the most items right first, then the most
//! carried forward, then the most explained by a diagnosis, then the nearest — in any
//! order (the Hungarian method on a cost matrix).

/// How an item fits a target.
#[derive(Copy, Clone, Debug, PartialEq)]
pub(crate) enum Fit {
    /// It is the target.
    Right,
    /// It is the target of the student's own earlier answer (carried forward), at a
    /// distance from 0 to 1 from the system's target.
    Carried(f64),
    /// It is the target read another way (a diagnosis names the slip).
    Explained,
    /// Wrong, at a distance from 0 (near) to 1 (far).
    Wrong(f64),
    /// It cannot stand for the target.
    No,
}

/// For each item (a row of `fits`, one fit per target), the target it is matched to; None
/// for an item left over (more items than targets, or none it can stand for).
pub(crate) fn assign(fits: &[Vec<Fit>]) -> Vec<Option<usize>> {
    let k = fits.len();
    let n = fits.iter().map(Vec::len).max().unwrap_or(0);
    if k == 0 || n == 0 {
        return vec![None; k];
    }
    let step = (k + 1) as f64;
    let right = 0.0;
    let base = 5.0 * step * step;
    let cost = |f: Fit| match f {
        Fit::Right => right,
        Fit::Carried(d) => base + d.clamp(0.0, 1.0),
        Fit::Explained => base + step,
        Fit::Wrong(d) => base + 2.0 * step + d.clamp(0.0, 1.0),
        Fit::No => base + 4.0 * step,
    };
    let unmatched = base + 3.0 * step;
    let m = k.max(n);
    let mut a = vec![vec![0.0; m]; m];
    for (i, row) in a.iter_mut().enumerate() {
        for (j, c) in row.iter_mut().enumerate() {
            *c = match (i < k, j < n) {
                (true, true) => cost(fits[i].get(j).copied().unwrap_or(Fit::No)),
                (true, false) => unmatched,
                _ => 0.0,
            };
        }
    }
    let of_row = hungarian(&a);
    (0..k)
        .map(|i| {
            let j = of_row[i];
            (j < n && fits[i].get(j).is_some_and(|f| *f != Fit::No)).then_some(j)
        })
        .collect()
}

/// The assignment of least total cost of a square matrix: the column of each row.
fn hungarian(a: &[Vec<f64>]) -> Vec<usize> {
    let n = a.len();
    let inf = f64::INFINITY;
    // potentials and the matching, 1-based with 0 a sentinel
    let (mut u, mut v) = (vec![0.0; n + 1], vec![0.0; n + 1]);
    let (mut p, mut way) = (vec![0usize; n + 1], vec![0usize; n + 1]);
    for i in 1..=n {
        p[0] = i;
        let mut j0 = 0;
        let mut minv = vec![inf; n + 1];
        let mut used = vec![false; n + 1];
        loop {
            used[j0] = true;
            let i0 = p[j0];
            let mut delta = inf;
            let mut j1 = 0;
            for j in 1..=n {
                if used[j] {
                    continue;
                }
                let cur = a[i0 - 1][j - 1] - u[i0] - v[j];
                if cur < minv[j] {
                    minv[j] = cur;
                    way[j] = j0;
                }
                if minv[j] < delta {
                    delta = minv[j];
                    j1 = j;
                }
            }
            for j in 0..=n {
                if used[j] {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
            if p[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut of_row = vec![0; n];
    for j in 1..=n {
        if p[j] > 0 {
            of_row[p[j] - 1] = j - 1;
        }
    }
    of_row
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wrong_item_listed_first_never_takes_a_right_ones_place() {
        // item 0 is near mode 1 but wrong; item 1 is mode 1; item 2 is mode 2
        let fits = vec![
            vec![Fit::Wrong(0.9), Fit::Wrong(0.01), Fit::Wrong(0.8)],
            vec![Fit::Wrong(0.7), Fit::Right, Fit::Wrong(0.9)],
            vec![Fit::Wrong(0.9), Fit::Wrong(0.9), Fit::Right],
        ];
        assert_eq!(assign(&fits), [Some(0), Some(1), Some(2)]);
    }

    #[test]
    fn right_then_carried_then_nearest_and_leftovers() {
        let fits = vec![
            vec![Fit::Carried(0.5), Fit::Right],
            vec![Fit::Right, Fit::Carried(0.5)],
            vec![Fit::Wrong(0.1), Fit::Wrong(0.2)],
        ];
        assert_eq!(assign(&fits), [Some(1), Some(0), None]);
        // fewer items than targets: each to its best
        assert_eq!(
            assign(&[vec![Fit::Wrong(0.5), Fit::Wrong(0.1), Fit::Right]]),
            [Some(2)]
        );
        assert_eq!(assign(&[vec![Fit::No]]), [None]);
        // a repeated frequency: both items fit both targets, each gets one
        let both = vec![vec![Fit::Right, Fit::Right], vec![Fit::Right, Fit::Right]];
        let got = assign(&both);
        assert!(got.contains(&Some(0)) && got.contains(&Some(1)));
    }
}
