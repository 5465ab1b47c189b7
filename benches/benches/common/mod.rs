//! Pieces the criterion benches share (`mod common;` in each bench file).

use criterion::{Bencher, Criterion};
use std::hint::black_box;
use std::time::Duration;

/// Criterion with a 300 ms warm-up, `measurement` per benchmark and `samples` samples: short
/// enough for the whole bench to run in minutes on 2 shared cores.
pub fn short_config(measurement: Duration, samples: usize) -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(measurement)
        .sample_size(samples)
}

/// One iteration is one pass of `f` over `pts`, each input and output through `black_box`.
#[allow(dead_code)] // not every bench measures per-point passes
pub fn per_point<P: Copy, R>(b: &mut Bencher<'_>, pts: &[P], f: impl Fn(P) -> R) {
    b.iter(|| {
        for &p in pts {
            black_box(f(black_box(p)));
        }
    });
}

/// `criterion_group!` `$name` over the targets, with [`short_config`]`($secs s, $samples)`.
macro_rules! short_group {
    ($name:ident, $secs:expr, $samples:expr, $($target:path),+ $(,)?) => {
        criterion::criterion_group! {
            name = $name;
            config = common::short_config(std::time::Duration::from_secs($secs), $samples);
            targets = $($target),+
        }
    };
}
pub(crate) use short_group;

/// `fn $name(c: &mut Criterion)` running `$body::<T>(c, "T")` for each listed precision in turn.
#[allow(unused_macros)] // not every bench has a generic body per precision
macro_rules! in_precisions {
    ($name:ident, $body:ident, $($t:ident),+) => {
        fn $name(c: &mut criterion::Criterion) {
            $( $body::<$t>(c, stringify!($t)); )+
        }
    };
}
#[allow(unused_imports)]
pub(crate) use in_precisions;
