//! Every parameter constructor's output, fed back through `Rod::new`, is classified as the shape
//! it was built for (Table II): `helix_params` gives helices (circles at p_z = 0), `z_params`
//! with z1 = z2 helices, `roots_params` with u2 = u3 helices and with u1 = u2 = 0 homoclinics,
//! `envelope_params` (ρG > 0) general rods; the `Rod::from_*` constructors agree with
//! `Rod::new` of their own (λ, tP, a). The (λ, tP, a) are rounded, so a double root of p3 comes
//! back split by ~√ε; the classifier must call that a double root (`Rod::class`, the
//! conditioning of the double root). "General" cases keep the pair apart by at least 1 % (in f32
//! the window of a double root is u3 − u2 ≲ 1e-3·u3: √ε of the precision).
//!
//! ```text
//! cargo test -p host-tests --test classify_constructors -- --nocapture
//! ```

use elastica::{Class, Rod};
use elastica_real::Real;
use host_tests::rng::Rng;

#[derive(Default)]
struct Tally {
    n: usize,
    /// Drawn as general, classified helix, and within 2× the helix's conditioning.
    near_helix: usize,
    bad: Vec<String>,
}

/// |a − a_Min(λ, tP)| over the helix's conditioning in a: how far the rounded (λ, tP, a) are
/// from the domain bound a = a_Min (the helices) in units of what a relative 4 ε perturbation
/// of each of λ, tP, a moves it, 4 ε_T (|a| + |λ ∂a_Min/∂λ| + |tP ∂a_Min/∂tP|), the partials by
/// finite differences in f64: an estimate independent of the classifier's root-space test.
fn helix_margin<T: Real>(p: (T, T, T)) -> f64 {
    let (l, t, a) = (p.0.to_f64(), p.1.to_f64(), p.2.to_f64());
    let Ok(am) = elastica::a_min(l, t) else {
        return f64::INFINITY;
    };
    let h = 1e-7;
    let dl = elastica::a_min(l * (1.0 + h), t).map_or(0.0, |x| (x - am) / h);
    let dt = elastica::a_min(l, t * (1.0 + h)).map_or(0.0, |x| (x - am) / h);
    let tol = 4.0 * T::EPS.to_f64() * (a.abs() + dl.abs() + dt.abs());
    (a - am).abs() / tol
}

impl Tally {
    fn check<T: Real>(&mut self, what: &str, p: (T, T, T), want: &[Class]) {
        let (l, t, a) = p;
        let got = Rod::new(l, t, a).map(|r| r.class());
        self.n += 1;
        // next to the straight rod (u2 + u3 ≤ 2 (u3 − u2)) the merged pair could as well be
        // u3 = 0: the classifier leaves it general (documented at `Rod::class`)
        let near_straight = Rod::new(l, t, a).is_ok_and(|r| {
            let k = r.roots();
            k.u2 + k.d23 * T::HALF <= k.d23
        });
        match got {
            Ok(c) if want.contains(&c) => {
                // a rod classified general must not be within the conditioning of a helix
                if c == Class::General && !near_straight && helix_margin(p) < 0.5 {
                    self.bad.push(format!(
                        "{what}: general, but |a − a_Min| is {:.2}× the helix's conditioning",
                        helix_margin(p)
                    ));
                }
            }
            // a rod near a helix to within the conditioning of its rounded parameters
            Ok(Class::Helix) if want.contains(&Class::General) && helix_margin(p) <= 2.0 => {
                self.near_helix += 1;
            }
            other => self.bad.push(format!(
                "{what}: Rod::new({l:?}, {t:?}, {a:?}).class() = {other:?}, want {want:?} \
                 (|a − a_Min| = {:.2}× the helix's conditioning)",
                helix_margin(p)
            )),
        }
    }
    /// A rod from a `Rod::from_*` constructor (built from exact root differences): its class
    /// (a helix within 2× the conditioning of its rounded (λ, tP, a) counts as near-helix).
    fn check_rod<T: Real>(
        &mut self,
        what: &str,
        rod: Result<Rod<T>, elastica::DomainError>,
        want: &[Class],
    ) {
        self.n += 1;
        match rod.as_ref().map(|r| r.class()) {
            Ok(c) if want.contains(&c) => {}
            Ok(Class::Helix)
                if want.contains(&Class::General)
                    && rod.as_ref().is_ok_and(|r| helix_margin(r.params()) <= 2.0) =>
            {
                self.near_helix += 1;
            }
            other => self
                .bad
                .push(format!("{what}: class {other:?}, want {want:?}")),
        }
    }
    fn assert(self, name: &str) {
        println!(
            "{name}: {} rods, {} misclassified, {} drawn general and within 2× a helix's conditioning (helix)",
            self.n,
            self.bad.len(),
            self.near_helix
        );
        for b in self.bad.iter().take(12) {
            println!("  {b}");
        }
        assert!(self.n > 0, "{name}: no rod built");
        assert!(
            self.bad.is_empty(),
            "{name}: {} of {} misclassified",
            self.bad.len(),
            self.n
        );
    }
}

/// z_params outputs (a helix, z1 = z2) that `Rod::new` rejects in f32: a comes out below
/// a_Min(λ, tP) by more than the helix clamp of `Rod::new` allows (16 eps·max(1, |a_Min|)):
/// a = z1 + z2 + A + B cancels (−1.80 + 1.45 = −0.357) and a_Min is sensitive to λ, tP there.
/// Asserted to stay rejected (remove an entry once it is accepted). `Rod::from_z` builds these
/// from their exact root differences and is checked as usual.
const KNOWN_REJECTED: &[&str] = &["z_params(-0.9013882, -0.9013882, 3.9194262, -1.0, 1.0) 24"];

fn t<T: Real>(x: f64) -> T {
    T::c(x)
}

fn helix<T: Real>() {
    let mut r = Rng::new(0xc1a5);
    let mut tl = Tally::default();
    for i in 0..2000 {
        let rho0 = t::<T>(r.uniform(0.05, 3.0));
        let pz = if i % 10 == 0 {
            T::ZERO
        } else {
            t::<T>(r.uniform(-12.0, 12.0))
        };
        let sg = if i % 2 == 0 { T::ONE } else { -T::ONE };
        let Ok(p) = elastica::helix_params(rho0, pz, sg) else {
            continue;
        };
        let what = format!("helix_params({rho0:?}, {pz:?}, {sg:?})");
        if pz == T::ZERO {
            tl.check(&what, p, &[Class::Circle, Class::Helix]);
        } else {
            tl.check(&what, p, &[Class::Helix]);
        }
        let want: &[Class] = if pz == T::ZERO {
            &[Class::Circle, Class::Helix]
        } else {
            &[Class::Helix]
        };
        tl.check_rod(
            &format!("Rod::from_helix of {what}"),
            Rod::from_helix(rho0, pz, sg),
            want,
        );
    }
    // the issue's case: `elastica helix --rho0 0.8 --pz -1.5 --sg -1` then `classify`
    let p = elastica::helix_params(t::<T>(0.8), t(-1.5), -T::ONE).unwrap();
    tl.check("helix_params(0.8, -1.5, -1)", p, &[Class::Helix]);
    tl.assert(&format!("helix_params {}", T::MANTISSA_DIGITS));
}

fn z<T: Real>() {
    let mut r = Rng::new(0x2a11);
    let mut tl = Tally::default();
    for i in 0..2000 {
        let z1 = r.uniform(-1.0, 1.0);
        let z2 = if i % 2 == 0 {
            z1
        } else {
            r.uniform(z1 + 0.01 * (1.0 - z1), 1.0)
        };
        let z3 = r.uniform(1.0, 4.0);
        let (z1, z2, z3) = (t::<T>(z1), t::<T>(z2), t::<T>(z3));
        let sg1 = if i % 4 < 2 { T::ONE } else { -T::ONE };
        let sg2 = if i % 8 < 4 { T::ONE } else { -T::ONE };
        let Ok(p) = elastica::z_params(z1, z2, z3, sg1, sg2) else {
            continue;
        };
        let what = format!("z_params({z1:?}, {z2:?}, {z3:?}, {sg1:?}, {sg2:?})");
        // generic z: a general rod (or the 2D elastica when λ = tP = 0)
        let want: &[Class] = if z1 == z2 {
            &[Class::Helix, Class::Circle]
        } else {
            &[
                Class::General,
                Class::PlanarInflexional,
                Class::PlanarNoninflexional,
            ]
        };
        if KNOWN_REJECTED
            .iter()
            .any(|k| *k == format!("{what} {}", T::MANTISSA_DIGITS))
        {
            // asserted to be still rejected; remove the entry once Rod::new accepts it
            let (l, tp, a) = p;
            assert!(
                Rod::new(l, tp, a).is_err(),
                "{what}: accepted now, remove it from KNOWN_REJECTED"
            );
            println!(
                "KNOWN {what}: Rod::new rejects the rounded helix (a below a_Min beyond the clamp)"
            );
        } else {
            tl.check(&what, p, want);
        }
        tl.check_rod(
            &format!("Rod::from_z of {what}"),
            Rod::from_z(z1, z2, z3, sg1, sg2),
            want,
        );
    }
    tl.assert(&format!("z_params {}", T::MANTISSA_DIGITS));
}

/// The classes expected of the rod (λ, tP, ·) with roots of class `want`: the 2D elastica
/// (λ = tP = 0) has its own classes where the roots are those of a general rod.
fn planar_if_2d<T: Real>(l: T, tp: T, want: &'static [Class]) -> &'static [Class] {
    if l == T::ZERO && tp == T::ZERO && want == [Class::General] {
        &[Class::PlanarInflexional, Class::PlanarNoninflexional]
    } else {
        want
    }
}

fn roots<T: Real>() {
    let mut r = Rng::new(0x7007);
    let mut tl = Tally::default();
    for i in 0..1500 {
        let u1 = t::<T>(-r.uniform(0.0, 4.0));
        let u3 = t::<T>(r.uniform(0.05, 3.0));
        let (u1, u2, want): (T, T, &[Class]) = match i % 3 {
            0 => (u1, u3, &[Class::Helix, Class::Circle]),
            1 => (T::ZERO, T::ZERO, &[Class::Homoclinic]),
            _ => (u1, t::<T>(r.uniform(0.0, 0.99)) * u3, &[Class::General]),
        };
        let Ok(list) = elastica::roots_params(u1, u2, u3) else {
            continue;
        };
        for p in list {
            let want = planar_if_2d(p.0, p.1, want);
            tl.check(&format!("roots_params({u1:?}, {u2:?}, {u3:?})"), p, want);
        }
        for b in 0..8 {
            match Rod::from_roots(u1, u2, u3, b) {
                Err(elastica::DomainError::InvalidRoots) => break,
                rod => {
                    let w = match &rod {
                        Ok(x) => planar_if_2d(x.params().0, x.params().1, want),
                        Err(_) => want,
                    };
                    tl.check_rod(
                        &format!("Rod::from_roots({u1:?}, {u2:?}, {u3:?}, {b})"),
                        rod,
                        w,
                    )
                }
            }
        }
    }
    tl.assert(&format!("roots_params {}", T::MANTISSA_DIGITS));
}

fn envelope<T: Real>() {
    let mut r = Rng::new(0xe7e1);
    let mut tl = Tally::default();
    for _ in 0..1500 {
        let rh = r.uniform(0.1, 2.0);
        let rg = r.uniform(0.02, rh.min(1.0 / rh));
        let lo = (rh + rg) * (rh + rg) - 2.0;
        let hi = (rh - rg) * (rh - rg) + 2.0;
        if lo >= hi {
            continue;
        }
        let a = t::<T>(r.uniform(lo, hi));
        let (rh, rg) = (t::<T>(rh), t::<T>(rg));
        let Ok(list) = elastica::envelope_params(rh, rg, a) else {
            continue;
        };
        for k in 1..=4u8 {
            if let Ok(rod) = Rod::from_envelope(rh, rg, a, k) {
                tl.check_rod(
                    &format!("Rod::from_envelope({rh:?}, {rg:?}, {a:?}, {k})"),
                    Ok(rod),
                    &[
                        Class::General,
                        Class::PlanarInflexional,
                        Class::PlanarNoninflexional,
                    ],
                );
            }
        }
        for p in list.into_iter().flatten() {
            tl.check(
                &format!("envelope_params({rh:?}, {rg:?}, {a:?})"),
                p,
                &[
                    Class::General,
                    Class::PlanarInflexional,
                    Class::PlanarNoninflexional,
                ],
            );
        }
    }
    tl.assert(&format!("envelope_params {}", T::MANTISSA_DIGITS));
}

host_tests::both_precisions!(helix, z, roots, envelope);
