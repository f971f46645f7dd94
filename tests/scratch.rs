use mdof::algebra::{canon, factor, matrix::Matrix, parse, print, calculus, RatFunc, Var};

fn ex(s: &str) -> RatFunc {
    let e = parse::parse(s).unwrap();
    canon::canonical(&e, &mut |n, p, _| Ok(Var::symbol(&format!("{}{}", n, "'".repeat(p as usize))))).unwrap()
}

#[test]
fn scratch() {
    for s in ["1/2*k*(x1 - x2)^2", "k1*k2/k2", "(a^2-b^2)/(a-b)", "L0 + m*g/k", "96*E*I*(17 - 5*sqrt(11))/(7*L^3*m)", "g*(2 - sqrt(2))/L", "k/(2*M)", "sqrt(44*k^2)", "cos(theta1 - theta2)*sin(x)^2", "1/(1+sqrt(2))", "pi*d^4/32"] {
        let f = ex(s);
        println!("{s:40} -> {}   |  {}", print::text(&f), print::latex(&f));
        assert_eq!(ex(&print::text(&f)), f, "{s}");
    }
    let u = ex("1/2*k*(x1 - x2)^2 - m*g*L*cos(theta)");
    println!("dU/dx1 = {}", print::text(&calculus::partial(&u, Var::symbol("x1"))));
    println!("dU/dtheta = {}", print::text(&calculus::partial(&u, Var::symbol("theta"))));
    let lam = Var::symbol("lambda");
    let k = Matrix::from_rows(vec![vec![ex("k"), ex("-k"), ex("0")], vec![ex("-k"), ex("2*k"), ex("-k")], vec![ex("0"), ex("-k"), ex("k")]]);
    let m = Matrix::from_rows(vec![vec![ex("2*M"), ex("0"), ex("0")], vec![ex("0"), ex("M"), ex("0")], vec![ex("0"), ex("0"), ex("2*M")]]);
    let d = k.sub(&m.scale(&RatFunc::var(lam))).det();
    let pr = print::Printer::with_main(print::Style::Text, lam);
    println!("det = {}", pr.ratfunc(&d));
    let f = factor::factor(&d, lam);
    println!("content {} factors {:?}", print::text(&f.content), f.factors.iter().map(|x| pr.poly(&x.poly)).collect::<Vec<_>>());
    for (r, _) in f.exact_roots() { println!("root {}", print::text(&r)); }
    let k2 = Matrix::from_rows(vec![vec![ex("k"), ex("-k"), ex("0")], vec![ex("-k"), ex("2*k"), ex("-k")], vec![ex("0"), ex("-k"), ex("2*k")]]);
    let m2 = Matrix::from_rows(vec![vec![ex("I"), ex("0"), ex("0")], vec![ex("0"), ex("2*I"), ex("0")], vec![ex("0"), ex("0"), ex("2*I")]]);
    let d = k2.sub(&m2.scale(&RatFunc::var(lam))).det();
    let f = factor::factor(&d, lam);
    println!("rotor det = {} ; content {} factors {:?}", pr.ratfunc(&d), print::text(&f.content), f.factors.iter().map(|x| pr.poly(&x.poly)).collect::<Vec<_>>());
    for (r, _) in f.exact_roots() { println!("root {}", print::text(&r)); }
    let a = Matrix::from_rows(vec![vec![ex("16*L^3/(48*E*I)"), ex("5*L^3/(48*E*I)")], vec![ex("5*L^3/(48*E*I)"), ex("2*L^3/(48*E*I)")]]);
    let kk = a.inverse().unwrap();
    println!("K = {:?}", kk.to_rows().iter().map(|r| r.iter().map(print::text).collect::<Vec<_>>()).collect::<Vec<_>>());
    let mm = Matrix::from_rows(vec![vec![ex("m/2"), ex("0")], vec![ex("0"), ex("m/4")]]);
    let d = kk.sub(&mm.scale(&RatFunc::var(lam))).det();
    let f = factor::factor(&d, lam);
    println!("cantilever det = {} ; content {} factors {:?}", pr.ratfunc(&d), print::text(&f.content), f.factors.iter().map(|x| pr.poly(&x.poly)).collect::<Vec<_>>());
    for (r, _) in f.exact_roots() { println!("root {}", print::text(&r)); }
}
