//! Generator of the piecewise polynomial tables of the complete elliptic integrals K(m), E(m)
//! (`kernels/elliptic/src/complete_tables.rs`).
//!
//! ```text
//! cargo run -p host-tests --release --bin gen_complete_tables [-- OUT_FILE]
//! ```
//!
//! Method (after Fukushima, Celest. Mech. Dyn. Astron. 105 (2009) 305, and the piecewise series
//! of Boost.Math `ellint_1` / `ellint_2`; the coefficients here are our own, computed in MPFR):
//! - m ∈ [0, 58/64): a base grid of width 1/64, grouped into aligned pieces of width 1/64 · 2^j
//!   whose distance to the singularity at m = 1 is at least `RATIO` half-widths. On each piece a
//!   polynomial in t = m − c (c the dyadic centre, exact in `f32` and `f64`), the Chebyshev
//!   interpolant of degree N at N + 1 Chebyshev nodes (near-minimax), converted to monomials in
//!   t and rounded to the precision; N is the least degree whose error with rounded coefficients
//!   (the constant term exact) is below 2^-(p+3) relative on 512 points of the piece.
//! - m_c = 1 − m ∈ [0, 6/64] (the logarithmic singularity, A&S 17.3.34 / 17.3.36): with
//!   L = −ln m_c, K = P_K(m_c) + L (1/2 + Q_K(m_c)) and E = 1 + m_c (S_E(m_c) + L R_E(m_c)),
//!   where 1/2 + Q_K = K(m_c)/π and m_c R_E = (K(m_c) − E(m_c))/π (K, E at the parameter m_c;
//!   the log coefficients follow from Legendre's relation), P_K = K − L (1/2 + Q_K) and
//!   m_c S_E = E − 1 − L m_c R_E. The same Chebyshev fit on [0, 6/64] for each of P_K, Q_K,
//!   S_E, R_E (the terms that vanish at m_c = 0 to an absolute tolerance scaled by their
//!   weight in the result).
//!
//! - m ∈ [−1, 0) (the fast path of m < 0; DLMF 19.7.5 maps m < −1 into (1/2, 1)): the same
//!   fits on aligned groups of the 1/64 grid of −m, grouped while 1 − c ≥ `RATIO_NEG`
//!   half-widths (`k_neg_piece`, `e_neg_piece`).
//!
//! Function values are MPFR at `host_tests::PREC` = 320 bits by the AGM (`mp_elliptic::k_agm_mp`,
//! `e_agm_mp`). The output is Rust source: one `match` on the piece index per function and
//! precision, fixed-size coefficient arrays, no indexing (no panic path).
use host_tests::mp_elliptic::{e_agm_mp, k_agm_mp};
use host_tests::PREC;
use rug::float::Constant;
use rug::Float;
use std::fmt::Write as _;

const CMD: &str = "cargo run -p host-tests --release --bin gen_complete_tables";
/// Base grid 1/64; table pieces cover cells 0..CELLS (m < CELLS/64).
const GRID: u32 = 64;
const CELLS: u32 = 58;
/// Pieces are grouped while (1 − centre) ≥ RATIO · half-width.
const RATIO: f64 = 14.0;
/// Cells at or above this index use m_c for t (t = (1 − c) − m_c, exact for m ≥ 1/2).
const MC_CELL: u32 = 32;
const CHECK_POINTS: usize = 512;
/// Negative side: cells j = ⌊−64 m⌋ of u = −m ∈ (0, 1] (j = 64 only at m = −1, kept in the
/// last piece), grouped while (1 − c) ≥ `RATIO_NEG` half-widths.
const NEG_CELLS: u32 = 64;
const RATIO_NEG: f64 = 14.0;

fn fl(x: f64) -> Float {
    Float::with_val(PREC, x)
}

fn pi() -> Float {
    Float::with_val(PREC, Constant::Pi)
}

/// K(m), E(m) for the parameter m (via m_c = 1 − m).
fn k_of_m(m: &Float) -> Float {
    k_agm_mp(&Float::with_val(PREC, 1 - m))
}
fn e_of_m(m: &Float) -> Float {
    e_agm_mp(&Float::with_val(PREC, 1 - m))
}

/// L = −ln m_c.
fn big_l(mc: &Float) -> Float {
    -Float::with_val(PREC, mc.ln_ref())
}
/// Q_K(m_c) = K(m_c)/π − 1/2.
fn q_k(mc: &Float) -> Float {
    k_agm_mp(&Float::with_val(PREC, 1 - mc)) / pi() - fl(0.5)
}
/// P_K(m_c) = K(1 − m_c) − L (1/2 + Q_K).
fn p_k(mc: &Float) -> Float {
    let q = q_k(mc) + fl(0.5);
    k_agm_mp(mc) - big_l(mc) * q
}
/// R_E(m_c) = (K(m_c) − E(m_c)) / (π m_c).
fn r_e(mc: &Float) -> Float {
    let m = Float::with_val(PREC, 1 - mc);
    (k_agm_mp(&m) - e_agm_mp(&m)) / (pi() * mc)
}
/// S_E(m_c) = (P_E − 1)/m_c with P_E = E(1 − m_c) − L m_c R_E (P_E(0) = 1).
fn s_e(mc: &Float) -> Float {
    (e_agm_mp(mc) - big_l(mc) * mc * r_e(mc) - 1u32) / mc
}

/// Round to `bits` (24 or 53) and return the value as f64 (exact).
fn round_to(x: &Float, bits: u32) -> f64 {
    Float::with_val(bits, x).to_f64()
}

/// Chebyshev interpolant of degree n of f on [c − h, c + h], as monomial coefficients in
/// t = x − c (MPFR).
fn cheb_fit(f: &dyn Fn(&Float) -> Float, c: &Float, h: &Float, n: usize) -> Vec<Float> {
    let np = n + 1;
    let vals: Vec<Float> = (0..np)
        .map(|j| {
            let th = pi() * (2 * j + 1) as u32 / (2 * np) as u32;
            let x = Float::with_val(PREC, c + Float::with_val(PREC, h * th.cos()));
            f(&x)
        })
        .collect();
    // Chebyshev coefficients a_k
    let mut a: Vec<Float> = Vec::with_capacity(np);
    for k in 0..np {
        let mut s = fl(0.0);
        for (j, v) in vals.iter().enumerate() {
            let th = pi() * (k * (2 * j + 1)) as u32 / (2 * np) as u32;
            s += Float::with_val(PREC, v * th.cos());
        }
        s *= 2u32;
        s /= np as u32;
        if k == 0 {
            s /= 2u32;
        }
        a.push(s);
    }
    // Σ a_k T_k(s) → monomials in s
    let mut mono = vec![fl(0.0); np];
    let mut tkm1 = vec![fl(0.0); np]; // T_{k-1}
    let mut tk = vec![fl(0.0); np]; // T_k
    tkm1[0] = fl(1.0);
    tk[1] = fl(1.0);
    for (k, ak) in a.iter().enumerate() {
        let tcur: &Vec<Float> = if k == 0 { &tkm1 } else { &tk };
        for i in 0..np {
            mono[i] += Float::with_val(PREC, ak * &tcur[i]);
        }
        if k >= 1 {
            // T_{k+1} = 2 s T_k − T_{k−1}
            let mut next = vec![fl(0.0); np];
            for i in 0..np {
                if i >= 1 {
                    next[i] += Float::with_val(PREC, &tk[i - 1] * 2u32);
                }
                next[i] -= &tkm1[i];
            }
            tkm1 = std::mem::replace(&mut tk, next);
        }
    }
    // s = t / h: coefficient of t^k is mono_k / h^k
    let mut hp = fl(1.0);
    for m in mono.iter_mut() {
        *m /= &hp;
        hp *= h;
    }
    mono
}

/// Max relative error on [c − h, c + h] of the polynomial with coefficients rounded to `bits`
/// (the constant term kept exact).
fn fit_error(
    f: &dyn Fn(&Float) -> Float,
    c: &Float,
    h: &Float,
    co: &[Float],
    bits: u32,
    scale: Option<f64>,
) -> f64 {
    let r: Vec<Float> = co
        .iter()
        .enumerate()
        .map(|(k, x)| {
            if k == 0 {
                x.clone()
            } else {
                fl(round_to(x, bits))
            }
        })
        .collect();
    let mut worst = 0.0f64;
    for j in 0..=CHECK_POINTS {
        let t = Float::with_val(PREC, h * (2.0 * j as f64 / CHECK_POINTS as f64 - 1.0));
        let x = Float::with_val(PREC, c + &t);
        let mut p = fl(0.0);
        for ck in r.iter().rev() {
            p = p * &t + ck;
        }
        let v = f(&x);
        let den = scale.map_or_else(|| v.clone(), fl);
        let e = Float::with_val(PREC, (p - &v) / den).abs().to_f64();
        worst = worst.max(e);
    }
    worst
}

/// Least degree (and its coefficients rounded to `bits`) with error below 2^-(bits+3),
/// relative to the value or, with `scale`, absolute divided by `scale` (for a term that
/// vanishes at m_c = 0 and enters the result with a bounded weight).
fn best_fit(
    f: &dyn Fn(&Float) -> Float,
    c: f64,
    h: f64,
    bits: u32,
    scale: Option<f64>,
) -> (Vec<f64>, f64) {
    let tol = (2.0f64).powi(-(bits as i32) - 3);
    let (cf, hf) = (fl(c), fl(h));
    for n in 2..40 {
        let co = cheb_fit(f, &cf, &hf, n);
        let err = fit_error(f, &cf, &hf, &co, bits, scale);
        if err <= tol {
            return (co.iter().map(|x| round_to(x, bits)).collect(), err);
        }
    }
    panic!("no fit for c = {c}, h = {h}");
}

/// Consecutive aligned groups of the `cells` cells of the 1/64 grid, as (first cell, cells):
/// from each first cell the widest power of two w ≤ 32 such that the group is aligned, within
/// the cells and `fits(first cell, w)`, else w = 1.
fn aligned_pieces(cells: u32, fits: impl Fn(u32, u32) -> bool) -> Vec<(u32, u32)> {
    let mut out = Vec::new();
    let mut cell = 0;
    while cell < cells {
        let mut w = 32;
        while !(w == 1 || (cell % w == 0 && cell + w <= cells && fits(cell, w))) {
            w /= 2;
        }
        out.push((cell, w));
        cell += w;
    }
    out
}

/// The pieces: (first cell, cells) aligned groups of the 1/64 grid.
fn pieces() -> Vec<(u32, u32)> {
    aligned_pieces(CELLS, |cell, w| {
        // do not straddle the m = 1/2 switch of the t formula
        let no_straddle = cell >= MC_CELL || cell + w <= MC_CELL;
        let c = (cell as f64 + w as f64 / 2.0) / GRID as f64;
        let h = w as f64 / (2.0 * GRID as f64);
        no_straddle && (1.0 - c) >= RATIO * h
    })
}

/// The pieces of the negative side m ∈ [−1, 0): (first cell, cells) aligned groups of the
/// 1/64 grid of u = −m.
fn neg_pieces() -> Vec<(u32, u32)> {
    aligned_pieces(NEG_CELLS, |cell, w| {
        let c = -(cell as f64 + w as f64 / 2.0) / GRID as f64;
        let h = w as f64 / (2.0 * GRID as f64);
        (1.0 - c) >= RATIO_NEG * h
    })
}

fn lit(x: f64) -> String {
    let s = format!("{x:e}");
    // keep the literal obviously an f64
    if s.contains('.') || s.contains('e') {
        s
    } else {
        format!("{s}.0")
    }
}

fn arr(co: &[f64]) -> String {
    let items: Vec<String> = co.iter().map(|&x| lit(x)).collect();
    format!("[{}]", items.join(", "))
}

/// Which table [`emit_table`] writes: m ∈ [0, CELLS/GRID) (`Pos`, cells i = ⌊GRID m⌋, pieces
/// in t from `piece_t`) or m ∈ [−1, 0) (`Neg`, cells j = ⌊−GRID m⌋, t = m − c).
#[derive(Clone, Copy, PartialEq)]
enum Side {
    Pos,
    Neg,
}

fn emit_table(
    out: &mut String,
    name: &str,
    f: &dyn Fn(&Float) -> Float,
    what: &str,
    stats: &mut String,
    side: Side,
) {
    let (ps, var) = match side {
        Side::Pos => (pieces(), "i"),
        Side::Neg => (neg_pieces(), "j"),
    };
    match side {
        Side::Pos => {
            writeln!(out, "/// {what} on m ∈ [0, {CELLS}/{GRID}): the piece of cell i = ⌊{GRID} m⌋, as a polynomial in").unwrap();
            writeln!(out, "/// t = m − c (given by the caller as `m` or `m_c`, see [`piece_t`]); `None` for i outside the table.").unwrap();
        }
        Side::Neg => {
            writeln!(out, "/// {what} on m ∈ [−1, 0): the piece of cell j = ⌊−{GRID} m⌋ (j = {NEG_CELLS} only at m = −1), as a").unwrap();
            writeln!(out, "/// polynomial in t = m − c (c the dyadic centre: t exact by Sterbenz within the piece, else").unwrap();
            writeln!(out, "/// rounded by at most ulp(c)/2, harmless as the derivative is bounded); `None` for j outside the table.").unwrap();
        }
    }
    writeln!(out, "#[inline]").unwrap();
    let args = match side {
        Side::Pos => "i: i32, m: T, mc: T",
        Side::Neg => "j: i32, m: T",
    };
    writeln!(out, "pub(crate) fn {name}<T: Real>({args}) -> Option<T> {{").unwrap();
    for (bits, label) in [(53u32, "f64"), (24u32, "f32")] {
        if bits == 53 {
            writeln!(out, "    if T::FORMAT == Format::Binary64 {{").unwrap();
        } else {
            writeln!(out, "    }} else {{").unwrap();
        }
        writeln!(out, "        Some(match {var} {{").unwrap();
        let mut degs = Vec::new();
        let mut worst = 0.0f64;
        for &(cell, w) in &ps {
            let centre = (cell as f64 + w as f64 / 2.0) / GRID as f64;
            let c = if side == Side::Neg { -centre } else { centre };
            let h = w as f64 / (2.0 * GRID as f64);
            let (co, err) = best_fit(f, c, h, bits, None);
            degs.push(co.len() - 1);
            worst = worst.max(err * 2f64.powi(bits as i32 - 1));
            // the last cell of the negative table also holds m = −1 (j = NEG_CELLS)
            let last = if side == Side::Neg && cell + w == NEG_CELLS {
                cell + w
            } else {
                cell + w - 1
            };
            let arm = if last == cell {
                format!("{cell}")
            } else {
                format!("{cell}..={last}")
            };
            let t = match side {
                Side::Pos => format!("piece_t(m, mc, {}, {})", lit(c), cell >= MC_CELL),
                Side::Neg => format!("m - T::c({})", lit(c)),
            };
            writeln!(out, "            {arm} => horner(&{}, {t}),", arr(&co)).unwrap();
        }
        writeln!(out, "            _ => return None,").unwrap();
        writeln!(out, "        }})").unwrap();
        writeln!(
            stats,
            "{name} {label}: {} pieces, degrees {:?}, max fit error {worst:.3} ulp(1)",
            ps.len(),
            degs
        )
        .unwrap();
    }
    writeln!(out, "    }}").unwrap();
    writeln!(out, "}}\n").unwrap();
}

/// The log-side polynomials (a pair) on m_c ∈ [0, 6/64].
fn emit_log_pair(
    out: &mut String,
    name: &str,
    fs: [&dyn Fn(&Float) -> Float; 2],
    scales: [Option<f64>; 2],
    doc: &str,
    stats: &mut String,
) {
    let h = 0.5 * (GRID - CELLS) as f64 / GRID as f64;
    let c = h;
    writeln!(out, "/// {doc}").unwrap();
    writeln!(
        out,
        "/// Polynomials in t = m_c − {} for m_c ∈ [0, {}/{GRID}].",
        lit(c),
        GRID - CELLS
    )
    .unwrap();
    writeln!(out, "#[inline]").unwrap();
    writeln!(out, "pub(crate) fn {name}<T: Real>(mc: T) -> (T, T) {{").unwrap();
    writeln!(out, "    let t = mc - T::c({});", lit(c)).unwrap();
    for (bits, label) in [(53u32, "f64"), (24u32, "f32")] {
        if bits == 53 {
            writeln!(out, "    if T::FORMAT == Format::Binary64 {{").unwrap();
        } else {
            writeln!(out, "    }} else {{").unwrap();
        }
        let mut parts = Vec::new();
        for (k, f) in fs.iter().enumerate() {
            let (co, err) = best_fit(*f, c, h, bits, scales[k]);
            writeln!(
                stats,
                "{name}[{k}] {label}: degree {}, max fit error {:.3} ulp(1)",
                co.len() - 1,
                err * 2f64.powi(bits as i32 - 1)
            )
            .unwrap();
            parts.push(format!("horner(&{}, t)", arr(&co)));
        }
        writeln!(out, "        ({}, {})", parts[0], parts[1]).unwrap();
    }
    writeln!(out, "    }}").unwrap();
    writeln!(out, "}}\n").unwrap();
}

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "kernels/elliptic/src/complete_tables.rs".to_string());
    let mut out = String::new();
    let mut stats = String::new();
    writeln!(
        out,
        "//! Piecewise polynomial tables of the complete elliptic integrals K(m), E(m).\n//!\n\
         //! GENERATED FILE, do not edit: `{CMD}` (source host-tests/src/bin/gen_complete_tables.rs,\n\
         //! MPFR at 320 bits; method in its module docs: Chebyshev-interpolant fits, after Fukushima 2009).\n\
         //! Pieces: base grid 1/{GRID} on m ∈ [0, {CELLS}/{GRID}), grouped while 1 − c ≥ {RATIO} half-widths;\n\
         //! on m ∈ [−1, 0) the grid of −m, grouped while 1 − c ≥ {RATIO_NEG} half-widths;\n\
         //! each fit's error with rounded coefficients is below 2^-(p+3) relative (p = 24, 53).\n\
         use elastica_real::{{Format, Real}};\n"
    )
    .unwrap();
    writeln!(
        out,
        "/// Table cells per unit m: cell i = ⌊{GRID} m⌋ (exact: a power-of-two scaling).\n\
         pub(crate) const GRID: f64 = {GRID}.0;\n\
         /// m_c at or below which the logarithmic form applies (m ≥ {CELLS}/{GRID}).\n\
         pub(crate) const MC_LOG: f64 = {};\n",
        lit((GRID - CELLS) as f64 / GRID as f64)
    )
    .unwrap();
    writeln!(
        out,
        "/// Horner's rule on fixed-size coefficients (constant term first); no indexing.\n\
         #[inline(always)]\n\
         fn horner<T: Real, const N: usize>(c: &[f64; N], t: T) -> T {{\n\
         \x20   let mut it = c.iter().rev();\n\
         \x20   let mut acc = it.next().map_or(T::ZERO, |&x| T::c(x));\n\
         \x20   for &x in it {{\n\
         \x20       acc = acc * t + T::c(x);\n\
         \x20   }}\n\
         \x20   acc\n\
         }}\n\n\
         /// t = m − c for a piece centred at the dyadic c: from m below 1/2 (exact), from m_c above\n\
         /// (t = (1 − c) − m_c, exact by Sterbenz), so both entry points keep t exact.\n\
         #[inline(always)]\n\
         fn piece_t<T: Real>(m: T, mc: T, c: f64, from_mc: bool) -> T {{\n\
         \x20   if from_mc {{\n\
         \x20       T::c(1.0 - c) - mc\n\
         \x20   }} else {{\n\
         \x20       m - T::c(c)\n\
         \x20   }}\n\
         }}\n"
    )
    .unwrap();
    emit_table(&mut out, "k_piece", &k_of_m, "K(m)", &mut stats, Side::Pos);
    emit_table(&mut out, "e_piece", &e_of_m, "E(m)", &mut stats, Side::Pos);
    emit_log_pair(
        &mut out,
        "k_log",
        [&p_k, &q_k],
        // L / K ≤ 2: an absolute error δ in Q_K is at most 2δ relative in K
        [None, Some(0.5)],
        "(P_K, Q_K) with K = P_K + L (1/2 + Q_K), L = −ln m_c (A&S 17.3.34).",
        &mut stats,
    );
    emit_log_pair(
        &mut out,
        "e_log",
        [&s_e, &r_e],
        // E ≥ 1 and on [0, 6/64]: m_c ≤ 0.094, L m_c ≤ 0.23
        [Some(8.0), Some(4.0)],
        "(S_E, R_E) with E = 1 + m_c (S_E + L R_E), L = −ln m_c (A&S 17.3.36).",
        &mut stats,
    );
    emit_table(
        &mut out,
        "k_neg_piece",
        &k_of_m,
        "K(m)",
        &mut stats,
        Side::Neg,
    );
    emit_table(
        &mut out,
        "e_neg_piece",
        &e_of_m,
        "E(m)",
        &mut stats,
        Side::Neg,
    );
    std::fs::write(&path, out).unwrap();
    // the committed file is rustfmt-clean, so regenerating reproduces it byte for byte
    let ok = std::process::Command::new("rustfmt")
        .args(["--edition", "2021", &path])
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    assert!(ok, "rustfmt {path} failed");
    print!("{stats}");
    println!("wrote {path}");
}
