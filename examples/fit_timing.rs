//! Times one vector fit for the side-by-side script `benches/fit_vs_skrf.py`.
//!
//! `cargo run --release --example fit_timing -- FILE REAL PAIRS [REPEATS]` fits `FILE` (CSV or
//! Touchstone) with `REAL` real and `PAIRS` complex starting poles, uniform weights and a
//! constant term (the settings of scikit-rf's `VectorFitting.vector_fit` defaults), and prints one
//! JSON line: the mean time per fit in seconds, the errors and the poles.

use cauer::fit::{self, Asymptote, FitOptions, OrderChoice, StartingPoles, Weighting};
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 4 {
        return Err("usage: fit_timing FILE REAL PAIRS [REPEATS] [ITERATIONS]".into());
    }
    let text = std::fs::read_to_string(&args[1])?;
    let real: usize = args[2].parse()?;
    let pairs: usize = args[3].parse()?;
    let repeats: usize = args.get(4).map_or(Ok(200), |s| s.parse())?;
    let iterations: usize = args.get(5).map_or(Ok(50), |s| s.parse())?;
    let data = fit::read_data(&args[1], &text, fit::CsvOverrides::default())?;
    let options = FitOptions {
        order: OrderChoice::Fixed(real + 2 * pairs),
        start: StartingPoles::Mixed { real, pairs },
        weighting: Some(Weighting::Uniform),
        asymptote: Some(Asymptote::Proper),
        max_iterations: iterations,
        pole_tolerance: 1e-10,
        ..FitOptions::default()
    };
    // The whole pipeline once (it also assesses passivity), for the errors.
    let result = fit::fit(&data, &options)?;
    // The timed part is the fit alone, as scikit-rf's vector_fit is.
    let run = || {
        fit::vf::vector_fit(
            &data.omega,
            &data.values,
            data.ports,
            real + 2 * pairs,
            &options.start,
            &Weighting::Uniform,
            Asymptote::Proper,
            iterations,
            1e-10,
        )
    };
    let mut model = run().map_err(|e| format!("{e:?}"))?.model;
    let t0 = Instant::now();
    for _ in 0..repeats {
        model = run().map_err(|e| format!("{e:?}"))?.model;
    }
    let seconds = t0.elapsed().as_secs_f64() / repeats as f64;
    assert_eq!(model.poles, result.model.poles);
    let poles: Vec<[f64; 2]> = result.model.poles.iter().map(|p| [p.re, p.im]).collect();
    println!(
        "{}",
        serde_json::json!({
            "seconds": seconds,
            "rms_abs_error": result.rms_abs_error,
            "rms_error": result.rms_error,
            "max_error": result.max_error,
            "iterations": result.iterations,
            "poles": poles,
        })
    );
    Ok(())
}
