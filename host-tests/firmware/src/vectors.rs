//! The MPFR test vectors on an emulated Cortex-M4F (QEMU `mps2-an386`, semihosting).
//!
//! ```text
//! cd host-tests/firmware && cargo run --release --bin vectors     # pass/fail by exit status
//! bash scripts/firmware.sh counts                                 # + instruction counts (-icount)
//! ```
//!
//! Every vector of `vectors/data.rs` (generated on the host by
//! `cargo run -p host-tests --release --bin gen_firmware_vectors` from the committed rug
//! references) is evaluated here through the same code the host ran (`common.rs`), its error is
//! checked against its budget, and its bits are compared with the host's result. The exit status
//! is 0 only if every vector is within budget **and** every result is bit-identical to the
//! host's: the host bits are stored when the vectors are generated, so a kernel change
//! regenerates them (`cargo run -p host-tests --release --bin gen_firmware_vectors`) in the same
//! commit, and any remaining difference is a difference between chip and host (docs/firmware.md).
//!
//! Instruction counts: SysTick counts processor clocks; under QEMU `-icount shift=0` one guest
//! instruction advances virtual time by 1 ns and the mps2 processor clock is 25 MHz, so one
//! SysTick tick = 40 instructions. Each call is repeated `REPS` times and the total divided, so
//! the figures resolve 40/REPS instructions. Without `-icount` the counts are wall-clock noise.
#![no_std]
#![no_main]

mod common;
#[path = "../vectors/data.rs"]
mod data;

use common::{error, eval, same_bits, Kind, Vector, KINDS};
use core::hint::black_box;
use core::panic::PanicInfo;
use cortex_m::peripheral::{syst::SystClkSource, SYST};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use elastica_real::Real;

#[panic_handler]
fn panic(info: &PanicInfo) -> ! {
    hprintln!("PANIC: {}", info);
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}

/// Repetitions per timed call.
const REPS: u32 = 8;
/// Instructions per SysTick tick under `-icount shift=0` (25 MHz processor clock, 1 ns/insn).
const INSN_PER_TICK: u32 = 40;

struct Timer {
    syst: SYST,
}

impl Timer {
    fn now(&self) -> u32 {
        SYST::get_current()
    }
    /// Instructions for `REPS` runs of `f`, divided by `REPS` (SysTick counts down, 24 bits).
    fn count(&self, mut f: impl FnMut()) -> u32 {
        let t0 = self.now();
        for _ in 0..REPS {
            f();
        }
        let t1 = self.now();
        let ticks = t0.wrapping_sub(t1) & 0x00ff_ffff;
        let _ = &self.syst;
        ticks * INSN_PER_TICK / REPS
    }
}

#[derive(Default, Clone, Copy)]
struct Count {
    worst: u32,
    sum: u64,
    n: u32,
}

impl Count {
    fn add(&mut self, c: u32) {
        self.worst = self.worst.max(c);
        self.sum += u64::from(c);
        self.n += 1;
    }
    fn mean(&self) -> u64 {
        if self.n == 0 {
            0
        } else {
            self.sum / u64::from(self.n)
        }
    }
}

/// Check every vector of one precision; prints one line per kind; returns (vectors, failures,
/// bit differences).
fn check<T: Real>(vs: &[Vector], prec: &str) -> (u32, u32, u32) {
    let (mut total, mut fails, mut diffs) = (0u32, 0u32, 0u32);
    for k in KINDS {
        let (mut n, mut nf, mut nd, mut nsf) = (0u32, 0u32, 0u32, 0u32);
        let (mut worst, mut worst_ratio) = (0.0f64, 0.0f64);
        for v in vs.iter().filter(|v| v.kind == k) {
            let mut out = [T::ZERO; 12];
            let r = eval::<T>(k, black_box(v.x), &mut out);
            let e = error::<T>(v, r, &out);
            n += 1;
            if v.shortfall {
                nsf += 1;
            }
            if e > v.budget || e.is_nan() {
                nf += 1;
                hprintln!(
                    "FAIL {} {} x={:?}: error {} > budget {}",
                    prec,
                    k.name(),
                    v.x,
                    e,
                    v.budget
                );
            }
            if !same_bits::<T>(v, r, &out) {
                nd += 1;
                hprintln!(
                    "FAIL {} {} x={:?}: result bits differ from the host's",
                    prec,
                    k.name(),
                    v.x
                );
            }
            if e > worst || e.is_nan() {
                worst = e;
            }
            let ratio = e / v.budget;
            if ratio > worst_ratio || ratio.is_nan() {
                worst_ratio = ratio;
            }
        }
        hprintln!(
            "CHECK|{}|{}|n={}|fail={}|max={:.3} {}|max/budget={:.3}|shortfall_vectors={}|bitdiff={}",
            prec,
            k.name(),
            n,
            nf,
            worst,
            k.unit(),
            worst_ratio,
            nsf,
            nd
        );
        total += n;
        fails += nf;
        diffs += nd;
    }
    (total, fails, diffs)
}

/// Instruction counts per kernel call, worst and mean over the vectors of each kind. Rods and
/// frames are split into construction and per-point evaluation.
fn counts<T: Real>(t: &Timer, vs: &[Vector], prec: &str) {
    for k in KINDS {
        let mut c = Count::default();
        let mut c_new = Count::default();
        let mut c_pos = Count::default();
        let mut c_tan = Count::default();
        let mut c_frame = Count::default();
        let mut c_orient = Count::default();
        let mut c_jp = Count::default();
        for v in vs.iter().filter(|v| v.kind == k) {
            let a = |i: usize| T::c(v.x.get(i).copied().unwrap_or(0.0));
            match k {
                Kind::Rod | Kind::Frame => {
                    let s = if k == Kind::Rod { a(3) } else { a(4) };
                    c_new.add(t.count(|| {
                        let _ = black_box(elastica::Rod::new(
                            black_box(a(0)),
                            black_box(a(1)),
                            black_box(a(2)),
                        ));
                    }));
                    let Ok(rod) = elastica::Rod::new(a(0), a(1), a(2)) else {
                        continue;
                    };
                    c_pos.add(t.count(|| {
                        let _ = black_box(black_box(&rod).position(black_box(s)));
                    }));
                    if k == Kind::Rod {
                        c_tan.add(t.count(|| {
                            let _ = black_box(black_box(&rod).tangent(black_box(s)));
                        }));
                    } else {
                        c_frame.add(t.count(|| {
                            let _ = black_box(black_box(&rod).with_frame(black_box(a(3)), T::ZERO));
                        }));
                        let Ok(fr) = rod.with_frame(a(3), T::ZERO) else {
                            continue;
                        };
                        c_orient.add(t.count(|| {
                            let _ = black_box(black_box(&fr).orientation(black_box(s)));
                        }));
                    }
                }
                _ => {
                    let mut out = [T::ZERO; 12];
                    c.add(t.count(|| {
                        let _ = black_box(eval::<T>(k, black_box(v.x), &mut out));
                    }));
                    // The fixed-parameter path alone: JacobiParam built once, per-point sncndn.
                    if k == Kind::Sncndn {
                        if let Ok(jp) = elastica_elliptic::JacobiParam::from_m(a(1)) {
                            c_jp.add(t.count(|| {
                                let _ = black_box(black_box(&jp).sncndn(black_box(a(0))));
                            }));
                        }
                    }
                }
            }
        }
        let line = |what: &str, c: &Count| insn_line(prec, what, c);
        match k {
            Kind::Rod => {
                line("Rod::new", &c_new);
                line("rod.position", &c_pos);
                line("rod.tangent", &c_tan);
            }
            Kind::Frame => {
                line("Rod::new (frame rods)", &c_new);
                line("rod.position (frame rods)", &c_pos);
                line("rod.with_frame", &c_frame);
                line("frame.orientation", &c_orient);
            }
            Kind::Sncndn => {
                line(k.name(), &c);
                line("JacobiParam::sncndn (fixed m)", &c_jp);
            }
            _ => line(k.name(), &c),
        }
    }
}

/// One `INSN|prec|what|n=…|worst=…|mean=…` line (nothing for an empty count).
fn insn_line(prec: &str, what: &str, c: &Count) {
    if c.n > 0 {
        hprintln!(
            "INSN|{}|{}|n={}|worst={}|mean={}",
            prec,
            what,
            c.n,
            c.worst,
            c.mean()
        );
    }
}

/// Instructions per boundary-value solve (issue's control-loop case): the README's quarter-turn
/// rod (K0 = 0.02, K3 = 0.015, L = 0.3, tip (0.1, 0, 0.25) along x), solved once from no guess,
/// then warm-started from that solution for a tip moved by 1 % of L along x, stability off.
/// One line per precision with the solve's iterations and rod constructions.
fn bvp_counts<T: Real>(t: &Timer, prec: &str) {
    use elastica::{BvpOptions, Guess, Pose, Stiffness, WorldRod};
    let c3 = |v: [f64; 3]| v.map(T::c);
    let k = Stiffness {
        k0: T::c(0.02),
        k3: T::c(0.015),
    };
    let len = T::c(0.3);
    let base = Pose {
        position: [T::ZERO; 3],
        tangent: c3([0.0, 0.0, 1.0]),
        d1: c3([1.0, 0.0, 0.0]),
    };
    let tip = Pose {
        position: c3([0.1, 0.0, 0.25]),
        tangent: c3([1.0, 0.0, 0.0]),
        d1: c3([0.0, 0.0, -1.0]),
    };
    let o = BvpOptions {
        stability: false,
        ..BvpOptions::default()
    };
    let Ok(first) = WorldRod::clamped_with(k, len, base, tip, Guess::None, &o) else {
        hprintln!("BVP|{}|cold solve failed", prec);
        return;
    };
    let mut tip2 = tip;
    tip2.position[0] = tip2.position[0] + T::c(0.003);
    // one timed solve (REPS runs) towards `to` from `guess`
    let timed = |to: Pose<T>, guess: Guess<'_, T>| {
        let mut c = Count::default();
        c.add(t.count(|| {
            let _ = black_box(WorldRod::clamped_with(
                k,
                len,
                base,
                black_box(to),
                guess,
                &o,
            ));
        }));
        c
    };
    let c = timed(tip2, Guess::Warm(&first));
    match WorldRod::clamped_with(k, len, base, tip2, Guess::Warm(&first), &o) {
        Ok(s) => {
            insn_line(prec, "bvp clamped warm (1 % of L)", &c);
            hprintln!(
                "BVP|{}|warm|iterations={}|rods={}",
                prec,
                s.iterations,
                s.evaluations
            );
        }
        Err(_) => hprintln!("BVP|{}|warm solve failed", prec),
    }
    insn_line(
        prec,
        "bvp clamped cold (README rod)",
        &timed(tip, Guess::None),
    );
}

#[entry]
fn main() -> ! {
    // SAFETY: the only user of the core peripherals in this program.
    let mut cp = unsafe { cortex_m::Peripherals::steal() };
    cp.SYST.set_clock_source(SystClkSource::Core);
    cp.SYST.set_reload(0x00ff_ffff);
    cp.SYST.clear_current();
    cp.SYST.enable_counter();
    // DWT cycle counter: QEMU does not model it (reads stay 0); report what it shows.
    cp.DCB.enable_trace();
    cp.DWT.enable_cycle_counter();
    let c0 = cortex_m::peripheral::DWT::cycle_count();
    let t = Timer { syst: cp.SYST };
    // Calibration: cortex-m 0.7.7's `asm::delay(n)` runs its 2-instruction loop (subs; bne)
    // n + 1 times, i.e. 2n + 2 instructions; under -icount shift=0 this prints ≈ 200002.
    hprintln!(
        "CALIB|asm::delay(100000) = {} instructions (expect 200002 under -icount shift=0)",
        t.count(|| cortex_m::asm::delay(100_000))
    );

    let (n32, f32_fail, d32) = check::<f32>(data::F32, "f32");
    let (n64, f64_fail, d64) = check::<f64>(data::F64, "f64");
    let c1 = cortex_m::peripheral::DWT::cycle_count();
    hprintln!(
        "DWT CYCCNT advanced by {} over the checks ({})",
        c1.wrapping_sub(c0),
        if c1 == c0 { "not modelled" } else { "modelled" }
    );
    hprintln!(
        "BITS|f32 results bit-identical to the host: {}/{} ({} differ); f64: {}/{} ({} differ)",
        n32 - d32,
        n32,
        d32,
        n64 - d64,
        n64,
        d64
    );
    counts::<f32>(&t, data::F32, "f32");
    counts::<f64>(&t, data::F64, "f64");
    bvp_counts::<f32>(&t, "f32");
    bvp_counts::<f64>(&t, "f64");
    let fails = f32_fail + f64_fail + d32 + d64;
    hprintln!(
        "RESULT: {} vectors, {} over budget, {} with bits different from the host -> {}",
        n32 + n64,
        f32_fail + f64_fail,
        d32 + d64,
        if fails == 0 { "PASS" } else { "FAIL" }
    );
    debug::exit(if fails == 0 {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::wfi();
    }
}
