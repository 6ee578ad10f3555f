use fracride::analysis::response::*;
use fracride::model::half_car::Dof;
use fracride::*;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rear = if args.get(1).map(|s| s.as_str()) == Some("delayed") { RearInput::Delayed } else { RearInput::PaperPhaseLead };
    let alpha: f64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(0.5);
    let beta: f64 = args.get(3).map(|s| s.parse().unwrap()).unwrap_or(0.5);
    let p = Params { rear_input: rear, alpha, beta, ..Params::default() };
    let t0 = std::time::Instant::now();
    let a = simulate(&p).unwrap();
    println!("time {:?}", t0.elapsed());
    let mut s2 = ResponseSolver::new();
    s2.settings = NiltSettings { relative_error: args.get(4).map(|s| s.parse().unwrap()).unwrap_or(1e-10), lambda: args.get(5).map(|s| s.parse().unwrap()).unwrap_or(10.0), floor: args.get(6).map(|s| s.parse().unwrap()).unwrap_or(-4.0) };
    let p2 = Params { dt_s: p.dt_s / 2.0, t_end_s: 24.0, ..p };
    let b = s2.solve(&p2).unwrap();
    for dof in Dof::ALL { for d in Derivative::ALL {
        let x = a.series(dof, d); let y = b.series(dof, d);
        let peak = x.iter().skip(1).fold(0.0f64, |m, v| m.max(v.abs()));
        let mut worst = 0.0f64; let mut wk = 0;
        for k in 1..x.len() { let e = (x[k] - y[2*k]).abs(); if e > worst { worst = e; wk = k; } }
        println!("{:6}{:3} peak {:10.4e} maxdiff/peak {:9.2e} at t={:.3} est/peak {:9.2e} x0 {:e} y0 {:e}", dof.key(), d.suffix(), peak, worst/peak, wk as f64 * p.dt_s, a.error_estimate[dof as usize][d as usize]/peak, x[0], y[0]);
    }}
    println!("unbounded {:?}", a.unbounded_at_zero);
}
