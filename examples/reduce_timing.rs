//! Times the library path of `cauer reduce --ss FILE --order R --json --no-hinf` in one process,
//! phase by phase, for comparing with SLICOT's AB09AD called in process
//! (`benches/reduce_vs_slycot.py` times the whole command as a process).
//!
//! `cargo run --release --example reduce_timing -- FILE [ORDER] [REPEATS]` (ORDER defaults to
//! n/4, REPEATS to 15) prints the median wall time of each phase: reading and parsing the file,
//! `reduce_report` with the passivity verdict of the reduced model (what `--no-hinf` runs),
//! `reduce_report` without it (the work AB09AD does), and writing the JSON.

use cauer::reduction::balanced::OrderChoice;
use cauer::reduction::reduce::{
    reduce_report, MeasureOptions, ReduceOptions, ReductionMethod, ReductionReport,
};
use cauer::reduction::ss_file::{load_model, parse_ss_file, LoadedModel};
use cauer::reduction::StateSpace;
use std::time::Instant;

fn median_ms(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2] * 1e3
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let path = args
        .get(1)
        .ok_or("usage: reduce_timing FILE [ORDER] [REPEATS]")?;
    let repeats: usize = args.get(3).map_or(Ok(15), |s| s.parse())?;
    let load = || -> Result<StateSpace, Box<dyn std::error::Error>> {
        let text = std::fs::read_to_string(path)?;
        match load_model(&parse_ss_file(&text)?, &|_| {
            Err(anyhow::anyhow!("dense only"))
        })? {
            LoadedModel::Dense(sys) => Ok(sys),
            _ => Err("this example times the dense route; A must be dense rows".into()),
        }
    };
    let n = load()?.A.nrows();
    let order: usize = args.get(2).map_or(Ok(n / 4), |s| s.parse())?;
    let opts = ReduceOptions {
        order: OrderChoice::Fixed(order),
        method: ReductionMethod::Balanced,
        stable_part_only: false,
    };
    let with_passivity = MeasureOptions {
        hinf_error: false,
        passivity: true,
    };
    let without = MeasureOptions {
        hinf_error: false,
        passivity: false,
    };
    let (mut read, mut full, mut bare, mut json) = (vec![], vec![], vec![], vec![]);
    for _ in 0..repeats {
        let t0 = Instant::now();
        let sys = load()?;
        let t1 = Instant::now();
        let report: ReductionReport = reduce_report(&sys, &opts, &with_passivity)?;
        let t2 = Instant::now();
        let text = serde_json::to_string(&report)?;
        let t3 = Instant::now();
        std::hint::black_box(reduce_report(&sys, &opts, &without)?);
        let t4 = Instant::now();
        std::hint::black_box(text.len());
        read.push((t1 - t0).as_secs_f64());
        full.push((t2 - t1).as_secs_f64());
        json.push((t3 - t2).as_secs_f64());
        bare.push((t4 - t3).as_secs_f64());
    }
    println!(
        "n = {n}, r = {order}: read and parse {:.2} ms, reduce_report {:.2} ms \
         (without the passivity verdict {:.2} ms), JSON {:.2} ms (medians of {repeats})",
        median_ms(read),
        median_ms(full),
        median_ms(bare),
        median_ms(json)
    );
    Ok(())
}
