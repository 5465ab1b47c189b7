//! Shared by the subcommands: clap value parsers for the numbers and comma-separated number
//! lists of the flags, the CSV row reader of `ellip` and `poly`, and the JSON writer of the
//! output.
//!
//! JSON is written by serde_json with one formatter that keeps the command's established form:
//! `", "` between the items of objects and arrays, `": "` after a key whose value is an object
//! or an array of objects (`":"` before any other value), and every float in Rust's round-trip form
//! (`{:?}`: the shortest decimal that reads back as the same `f64`, or the same `f32` for f32
//! output). Non-finite floats and `None` are `null` (serde_json writes `null` for NaN and ±∞).
use std::io::{self, Write};

use elastica_real::Real;
use serde::Serialize;
use serde_json::ser::{CompactFormatter, Formatter};

/// A comma-separated list of numbers (`--s 0,1,2`), one flag value.
#[derive(Clone, Debug, PartialEq)]
pub struct Floats(pub Vec<f64>);

/// A decimal number (surrounding whitespace allowed).
pub fn number(v: &str) -> Result<f64, String> {
    v.trim()
        .parse::<f64>()
        .map_err(|_| format!("not a number: {v:?}"))
}

/// A finite number.
pub fn finite(v: &str) -> Result<f64, String> {
    let x = number(v)?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err("must be a finite number".into())
    }
}

/// A finite number > 0.
pub fn positive(v: &str) -> Result<f64, String> {
    let x = number(v)?;
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err("must be a positive number".into())
    }
}

/// Comma-separated decimals.
pub fn list(v: &str) -> Result<Floats, String> {
    v.split(',')
        .map(number)
        .collect::<Result<_, _>>()
        .map(Floats)
}

/// Exactly N comma-separated decimals.
pub fn fixed<const N: usize>(v: &str) -> Result<[f64; N], String> {
    let l = list(v)?.0;
    <[f64; N]>::try_from(l.as_slice()).map_err(|_| format!("takes {N} comma-separated numbers"))
}

/// One CSV row of stdin (`ellip`, `poly`): exactly `n` ≤ N comma-separated decimals, read as
/// `f64` and rounded to `T`, in the first `n` slots; the reason when a field is not a number,
/// or `count(fields)` when the number of fields is not `n`.
pub fn csv_row<T: Real, const N: usize>(
    line: &str,
    n: usize,
    count: impl Fn(usize) -> String,
) -> Result<[T; N], String> {
    let mut vals = [T::ZERO; N];
    let mut fields = 0usize;
    for field in line.split(',') {
        let x: f64 = field
            .trim()
            .parse()
            .map_err(|_| format!("not a number: {:?}", field.trim()))?;
        if let Some(v) = vals.get_mut(fields) {
            *v = T::c(x);
        }
        fields += 1;
    }
    if fields == n && n <= N {
        Ok(vals)
    } else {
        Err(count(fields))
    }
}

/// Where the writer is in the decision "space after this key's `:`?" (module docs).
#[derive(Clone, Copy, PartialEq)]
enum Pending {
    /// Nothing pending.
    None,
    /// A key's `:` written; its value not begun.
    Colon,
    /// That value is an array: `[` held back until its first element shows its kind.
    Array,
    /// The held-back array's first element is about to begin.
    First,
}

/// The output form (module docs): `", "` separators, `{:?}` floats, and `": "` before a key's
/// value when that value is an object or an array of objects (`":"` otherwise).
struct Compat {
    pending: Pending,
}

impl Compat {
    /// Called as a value begins (`object`: it is an object): writes what was held back.
    fn lead<W: ?Sized + Write>(&mut self, w: &mut W, object: bool) -> io::Result<()> {
        let held: &[u8] = match (self.pending, object) {
            (Pending::Colon, true) => b" ",
            (Pending::First, true) => b" [",
            (Pending::First, false) => b"[",
            _ => b"",
        };
        self.pending = Pending::None;
        w.write_all(held)
    }
}

/// Scalar writers: release what is held back, then write as the compact form does.
macro_rules! scalars {
    ($($name:ident: $t:ty),* $(,)?) => {
        $(
            fn $name<W: ?Sized + Write>(&mut self, w: &mut W, value: $t) -> io::Result<()> {
                self.lead(w, false)?;
                CompactFormatter.$name(w, value)
            }
        )*
    };
}

/// The ", " before every element of an array or object but its first.
fn separator<W: ?Sized + Write>(w: &mut W, first: bool) -> io::Result<()> {
    if first {
        Ok(())
    } else {
        w.write_all(b", ")
    }
}

impl Formatter for Compat {
    scalars!(
        write_bool: bool,
        write_i8: i8,
        write_i16: i16,
        write_i32: i32,
        write_i64: i64,
        write_i128: i128,
        write_u8: u8,
        write_u16: u16,
        write_u32: u32,
        write_u64: u64,
        write_u128: u128,
        write_number_str: &str,
        write_byte_array: &[u8],
        write_raw_fragment: &str,
    );

    fn write_null<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.lead(w, false)?;
        w.write_all(b"null")
    }

    fn write_f64<W: ?Sized + Write>(&mut self, w: &mut W, value: f64) -> io::Result<()> {
        self.lead(w, false)?;
        write!(w, "{value:?}")
    }

    fn write_f32<W: ?Sized + Write>(&mut self, w: &mut W, value: f32) -> io::Result<()> {
        self.lead(w, false)?;
        write!(w, "{value:?}")
    }

    fn begin_string<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.lead(w, false)?;
        w.write_all(b"\"")
    }

    fn begin_array<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        if self.pending == Pending::Colon {
            self.pending = Pending::Array;
            return Ok(());
        }
        self.lead(w, false)?;
        w.write_all(b"[")
    }

    fn end_array<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        let open: &[u8] = if self.pending == Pending::Array {
            b"["
        } else {
            b""
        };
        self.pending = Pending::None;
        w.write_all(open)?;
        w.write_all(b"]")
    }

    fn begin_array_value<W: ?Sized + Write>(&mut self, w: &mut W, first: bool) -> io::Result<()> {
        if self.pending == Pending::Array {
            self.pending = Pending::First;
            return Ok(());
        }
        separator(w, first)
    }

    fn begin_object<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.lead(w, true)?;
        w.write_all(b"{")
    }

    fn begin_object_key<W: ?Sized + Write>(&mut self, w: &mut W, first: bool) -> io::Result<()> {
        separator(w, first)
    }

    fn begin_object_value<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.pending = Pending::Colon;
        w.write_all(b":")
    }
}

/// `value` as one line of JSON in the output form (module docs).
pub fn json<S: Serialize>(value: &S) -> String {
    let mut out = Vec::new();
    let mut ser = serde_json::Serializer::with_formatter(
        &mut out,
        Compat {
            pending: Pending::None,
        },
    );
    // Serializing plain structs of numbers, strings and options into a Vec cannot fail.
    if value.serialize(&mut ser).is_err() {
        return "null".into();
    }
    String::from_utf8(out).unwrap_or_else(|_| "null".into())
}

/// Parse `x` as the flags of subcommand `cmd` with argument struct `A` (the subcommands' unit
/// tests).
#[cfg(test)]
pub fn parse_flags<A: clap::Args>(cmd: &str, x: &[&str]) -> Result<A, clap::Error> {
    use clap::Parser;
    #[derive(Parser)]
    struct Cmd<A: clap::Args> {
        #[command(flatten)]
        a: A,
    }
    Cmd::<A>::try_parse_from(std::iter::once(cmd).chain(x.iter().copied())).map(|c| c.a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize)]
    struct S {
        a: f64,
        b: Option<f32>,
        c: [f64; 3],
        d: f64,
        e: Vec<Option<i8>>,
        s: &'static str,
    }

    #[test]
    fn form_and_round_trip() {
        let x = 1.0f64 / 3.0;
        let j = json(&S {
            a: x,
            b: Some(0.1),
            c: [1e-300, 1e20, -0.0],
            d: f64::NAN,
            e: vec![Some(-1), None],
            s: "circle",
        });
        assert_eq!(
            j,
            format!(
                "{{\"a\":{x:?}, \"b\":0.1, \"c\":[1e-300, 1e20, -0.0], \"d\":null, \
                 \"e\":[-1, null], \"s\":\"circle\"}}"
            )
        );
        // every float reads back exactly
        let v: serde_json::Value = serde_json::from_str(&j).unwrap_or_default();
        assert_eq!(v["a"].as_f64(), Some(x));
        assert_eq!(v["c"][1].as_f64(), Some(1e20));
        assert_eq!(json(&f64::INFINITY), "null");
    }

    #[derive(Serialize)]
    struct Nested {
        inner: Inner,
        objects: Vec<Inner>,
        numbers: [[f64; 2]; 2],
        empty: Vec<Inner>,
        top: Vec<Vec<Inner>>,
    }

    #[derive(Serialize)]
    struct Inner {
        k: i32,
        v: [f64; 2],
    }

    /// `": "` before an object or an array of objects, `":"` before anything else, at any depth.
    #[test]
    fn space_before_objects_only() {
        let i = |k| Inner { k, v: [0.5, -1.0] };
        let j = json(&Nested {
            inner: i(1),
            objects: vec![i(2), i(3)],
            numbers: [[1.0, 2.0], [3.0, 4.0]],
            empty: vec![],
            top: vec![vec![i(4)]],
        });
        assert_eq!(
            j,
            "{\"inner\": {\"k\":1, \"v\":[0.5, -1.0]}, \"objects\": [{\"k\":2, \"v\":[0.5, -1.0]}, \
             {\"k\":3, \"v\":[0.5, -1.0]}], \"numbers\":[[1.0, 2.0], [3.0, 4.0]], \"empty\":[], \
             \"top\":[[{\"k\":4, \"v\":[0.5, -1.0]}]]}"
        );
        assert_eq!(json(&vec![i(5)]), "[{\"k\":5, \"v\":[0.5, -1.0]}]");
    }

    #[test]
    fn parsers() {
        assert_eq!(list(" 0, 1.5 ,-2"), Ok(Floats(vec![0.0, 1.5, -2.0])));
        assert!(list("1,,2").is_err());
        assert_eq!(fixed::<3>("1,2,3"), Ok([1.0, 2.0, 3.0]));
        assert!(fixed::<3>("1,2").unwrap_err().contains("takes 3"));
        assert!(positive("0").is_err() && positive("inf").is_err() && positive("2").is_ok());
        assert!(finite("nan").is_err() && finite("-1e300").is_ok());
    }
}
