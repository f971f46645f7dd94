use mdof_check::answers::AnswerFile;
use mdof_input::diagnostic::Source;
fn main() {
    let mut files: Vec<_> = std::fs::read_dir("problems")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    for path in files {
        let a = *mdof::analyse(mdof::Problem::from_path(&path).unwrap())
            .unwrap()
            .into_lumped()
            .unwrap();
        let n = a.problem.coordinates.len();
        let lin = &a.system.linear;
        let rows = |m: &mdof_algebra::matrix::Matrix, by: i64| {
            let r: Vec<String> = (0..n)
                .map(|i| {
                    format!(
                        "[{}]",
                        (0..n)
                            .map(|j| {
                                let x = m.get(i, j);
                                let x = if (i, j) == (0, 0) {
                                    x.mul(&mdof_algebra::RatFunc::int(by))
                                } else {
                                    x.clone()
                                };
                                format!("\"{}\"", mdof_algebra::print::text(&x))
                            })
                            .collect::<Vec<_>>()
                            .join(", ")
                    )
                })
                .collect();
            format!("[{}]", r.join(", "))
        };
        let hz: Vec<String> = a
            .modes
            .iter()
            .filter_map(|m| m.hz())
            .map(|f| format!("\"{f:.8} Hz\""))
            .collect();
        let q = |s: String| format!("\"{s}\"");
        let modes: Option<Vec<String>> = a
            .modes
            .iter()
            .rev()
            .map(|m| {
                let exact = m.shape.symbolic.as_ref().map(|s| {
                    s.iter()
                        .map(|x| {
                            q(mdof_algebra::print::text(
                                &x.mul(&mdof_algebra::RatFunc::int(-2)),
                            ))
                        })
                        .collect::<Vec<_>>()
                });
                let numeric = m.shape.numeric.as_ref().map(|s| {
                    s.iter()
                        .map(|x| format!("{:.10e}", -2.0 * x))
                        .collect::<Vec<_>>()
                });
                exact.or(numeric).map(|v| format!("[{}]", v.join(", ")))
            })
            .collect();
        let eig: Option<Vec<String>> = a
            .modes
            .iter()
            .rev()
            .map(|m| {
                m.eigenvalue
                    .symbolic
                    .as_ref()
                    .map(mdof_algebra::print::text)
                    .or(m.eigenvalue.numeric.map(|l| format!("{l:.10e}")))
                    .map(q)
            })
            .collect();
        for (what, text) in [
            (
                "modes",
                format!("mode_shapes = [{}]\n", modes.unwrap_or_default().join(", ")),
            ),
            (
                "eig",
                format!("eigenvalues = [{}]\n", eig.unwrap_or_default().join(", ")),
            ),
            ("mass", format!("mass_matrix = {}\n", rows(&lin.mass, 2))),
            (
                "freq",
                format!("natural_frequencies = [{}]\n", hz.join(", ")),
            ),
            (
                "both",
                format!(
                    "mass_matrix = {}\nnatural_frequencies = [{}]\n",
                    rows(&lin.mass, 2),
                    hz.join(", ")
                ),
            ),
        ] {
            let f = AnswerFile::parse(Source::new("a.toml", format!("[answers]\n{text}"))).unwrap();
            let t = std::time::Instant::now();
            let _ = mdof_check::check(&a, &f, None);
            let dt = t.elapsed().as_secs_f64();
            if dt > 0.2 {
                println!(
                    "{:40} {what} {:.2}s",
                    path.file_name().unwrap().to_string_lossy(),
                    dt
                );
            }
        }
    }
}
