use fracride::analysis::recompute::Analyzer;
use fracride::*;
fn main() {
    let p = Params::default();
    let mut a = Analyzer::new();
    let mut times = vec![]; let mut last = None;
    for _ in 0..50 { let t0 = std::time::Instant::now(); let r = a.analyze(&p).unwrap(); times.push(t0.elapsed().as_secs_f64()*1e3); last = Some(r); }
    times.sort_by(|a,b| a.partial_cmp(b).unwrap());
    let r = last.unwrap();
    println!("median {:.3} ms {:?}", times[25], r.timings);
    for m in &r.modes { println!("{:?} fd {:.4} fn {:.4} zeta {:.4}", m.dominant, m.f_d_hz, m.f_n_hz, m.zeta); }
    for (e, pk) in r.frf_peaks.iter().enumerate() { println!("{e}: {:?}", pk.iter().map(|p| (p.f_hz, p.amplitude)).collect::<Vec<_>>()); }
    println!("comfort max {} at {} rms {}", r.comfort.max_av_mps2, r.comfort.max_at_s, r.comfort.overall_rms_mps2);
    println!("spectra interval {:?} mismatch {}", r.spectra[0].interval_s, r.spectra[0].period_mismatch_samples);
}
