//! A line diff for the tests that compare a whole text with a committed one.

/// The lines that differ between `expected` and `actual`, each change with two lines of
/// context: `-` what was expected, `+` what came instead, `@@ N` the line of `expected` a
/// hunk starts at. Empty when they are equal.
pub fn lines(expected: &str, actual: &str) -> String {
    let (a, b): (Vec<&str>, Vec<&str>) = (expected.lines().collect(), actual.lines().collect());
    // the longest common subsequence of lines, from the ends
    let mut lcs = vec![vec![0u32; b.len() + 1]; a.len() + 1];
    for i in (0..a.len()).rev() {
        for j in (0..b.len()).rev() {
            lcs[i][j] = if a[i] == b[j] {
                lcs[i + 1][j + 1] + 1
            } else {
                lcs[i + 1][j].max(lcs[i][j + 1])
            };
        }
    }
    // (sign, line of `expected` it is at, text)
    let mut ops: Vec<(char, usize, &str)> = Vec::new();
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        if i < a.len() && j < b.len() && a[i] == b[j] {
            ops.push((' ', i, a[i]));
            (i, j) = (i + 1, j + 1);
        } else if i < a.len() && (j == b.len() || lcs[i + 1][j] >= lcs[i][j + 1]) {
            ops.push(('-', i, a[i]));
            i += 1;
        } else {
            ops.push(('+', i, b[j]));
            j += 1;
        }
    }
    if ops.iter().all(|o| o.0 == ' ') && expected != actual {
        ops.push(('!', a.len(), "(the two differ only in their line ends)"));
    }
    let near = |k: usize| {
        ops[k.saturating_sub(2)..(k + 3).min(ops.len())]
            .iter()
            .any(|o| o.0 != ' ')
    };
    let mut out = String::new();
    let mut shown = false;
    for (k, (sign, line, text)) in ops.iter().enumerate() {
        if !near(k) {
            shown = false;
            continue;
        }
        if !shown {
            out.push_str(&format!("@@ {}\n", line + 1));
            shown = true;
        }
        out.push_str(&format!("{sign}{text}\n"));
    }
    out
}
