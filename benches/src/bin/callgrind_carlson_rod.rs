//! Instruction counts of the fused rod kernels against the general kernels on a rod's
//! arguments, for `valgrind --tool=callgrind` (noise-free, unlike the criterion bench
//! `carlson_rod` on a shared host):
//!
//!   cargo build --release -p benches --bin callgrind_carlson_rod
//!   valgrind --tool=callgrind --toggle-collect='*measured*' target/release/callgrind_carlson_rod f64 fused_rd_rj
//!
//! Cases: `general_rd_rj`, `fused_rd_rj`, `general_rj_rj`, `fused_rj2`, `sin_cos` (one libm
//! sin_cos per point, the unit of issue 8's goals), each over the 256 points of the generic bench
//! rod (λ, tP, a) = (0.3, 0.2, 1.5) as in `benches/carlson_rod.rs`; the count per point is the
//! total over 256.
use elastica::Rod;
use elastica_elliptic::raw;
use elastica_real::Real;
use std::hint::black_box;

#[inline(never)]
fn measured<T: Real>(case: &str, pts: &[[T; 5]]) {
    for &[c, d, p, p1, p2] in pts {
        let (c, d, p, p1, p2) = black_box((c, d, p, p1, p2));
        match case {
            "general_rd_rj" => {
                let (x, y) = (c * c, d * d);
                black_box((
                    raw::carlson_rd(x, y, T::ONE),
                    raw::carlson_rj(x, y, T::ONE, p),
                ));
            }
            "fused_rd_rj" => {
                black_box(raw::carlson_rd_rj_rod(c, d, p));
            }
            "general_rj_rj" => {
                let (x, y) = (c * c, d * d);
                black_box((
                    raw::carlson_rj(x, y, T::ONE, p1),
                    raw::carlson_rj(x, y, T::ONE, p2),
                ));
            }
            "fused_rj2" => {
                black_box(raw::carlson_rj2_rod(c, d, p1, p2));
            }
            "sin_cos" => {
                black_box(p.sin_cos());
            }
            _ => {}
        }
    }
}

fn main() {
    let prec = std::env::args().nth(1).unwrap_or_default();
    let case = std::env::args().nth(2).unwrap_or_default();
    let (l, t, a) = (0.3f64, 0.2f64, 1.5f64);
    if prec == "info" {
        if let Ok(rod) = Rod::<f64>::new(l, t, a) {
            let k = rod.constants();
            println!("m={} n={} nc={}", k.m, k.n, k.nc);
            for p in benches::carlson_rod::points(&rod).iter().take(40) {
                println!("{:?}", p);
            }
        }
        return;
    }
    if prec == "f32" {
        if let Ok(rod) = Rod::<f32>::new(l as f32, t as f32, a as f32) {
            measured(&case, &benches::carlson_rod::points(&rod));
        }
    } else if let Ok(rod) = Rod::<f64>::new(l, t, a) {
        measured(&case, &benches::carlson_rod::points(&rod));
    }
}
