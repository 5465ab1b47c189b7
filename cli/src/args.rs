//! Shared by the subcommands: comma-separated number lists in flags, and numbers in the JSON
//! output (round-trip form, `null` when not finite or absent).
use elastica_real::Real;

/// `v` as comma-separated decimals; errors name the flag.
pub fn parse_list(flag: &str, v: &str) -> Result<Vec<f64>, String> {
    v.split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .map_err(|_| format!("{flag}: not a number: {x:?}"))
        })
        .collect()
}

/// Exactly N comma-separated decimals.
pub fn parse_n<const N: usize>(flag: &str, v: &str) -> Result<[f64; N], String> {
    let l = parse_list(flag, v)?;
    <[f64; N]>::try_from(l.as_slice())
        .map_err(|_| format!("{flag} takes {N} comma-separated numbers"))
}

/// A number in round-trip form, `null` when not finite.
pub fn num<T: Real>(x: T) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else {
        "null".to_string()
    }
}

/// `null` for `None`, else [`num`].
pub fn opt<T: Real>(x: Option<T>) -> String {
    x.map_or_else(|| "null".to_string(), num)
}
