// Temporary timing harness (not committed).
use cauer::reduction::response::{ResponseSum, SchurResponse};
use cauer::reduction::*;
use faer::Mat;
use std::time::Instant;
fn mat(v: &serde_json::Value) -> Mat<f64> {
    let rows = v.as_array().unwrap();
    let r = rows.len();
    let c = rows[0].as_array().unwrap().len();
    Mat::from_fn(r, c, |i, j| rows[i][j].as_f64().unwrap())
}
fn main() {
    for n in [200, 400] {
        let s = std::fs::read_to_string(format!("benches/data/ss_n{n}.json")).unwrap();
        let v: serde_json::Value = serde_json::from_str(&s).unwrap();
        let sys = StateSpace::new(mat(&v["A"]), mat(&v["B"]), mat(&v["C"]), mat(&v["D"])).unwrap();
        let opts = ReduceOptions { order: OrderChoice::Fixed(n / 4), method: ReduceMethod::Balanced, stable_part_only: false };
        let t = Instant::now();
        let rep = reduce_report(&sys, &opts, &MeasureOptions { hinf_error: true, passivity: false }).unwrap();
        let total = t.elapsed().as_secs_f64();
        let h = rep.hinf_error.unwrap();
        let resp = ResponseSum::difference(SchurResponse::new(&sys).unwrap(), SchurResponse::new(&rep.reduced).unwrap()).unwrap();
        let k = 20;
        let t = Instant::now();
        let mut a = 0.0;
        for _ in 0..k { a = resp.sigma_max(h.omega); }
        let plain = t.elapsed().as_secs_f64() / k as f64;
        let t = Instant::now();
        let mut b = 0.0;
        for _ in 0..k { b = resp.sigma_max_refined(h.omega, 3); }
        let refined = t.elapsed().as_secs_f64() / k as f64;
        println!("n {n}: reduce_report (hinf, no passivity) {total:.3} s; plain eval {:.3} ms, refined {:.3} ms; value {} plain {} rel {:.2e}; omega {}", plain*1e3, refined*1e3, b, a, (a-b).abs()/b, h.omega);
    }
}
