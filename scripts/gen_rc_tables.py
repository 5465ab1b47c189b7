# R_C polynomial pieces: python3 scripts/gen_rc_tables.py > kernels/elliptic/src/carlson_rc_tables.rs
# (mpmath; prints the whole file, the degree per region and precision on stderr). The f32 tables
# hold f32 values, so that the f32 kernel reads them without a run-time f64 -> f32 conversion (a
# library call on a single-precision FPU such as the Cortex-M4F's): each coefficient rounded to
# nearest, the constant term as the pair (h, l) = (f32(hi), f32((hi - h) + lo)) of the f64 pair.
import mpmath as mp, struct, sys
mp.mp.dps = 60
def phi(e):
    return mp.hyp2f1(mp.mpf(1)/2, 1, mp.mpf(3)/2, -e)
def G(s):
    return mp.acos(s)/mp.sqrt(1-s*s)
def M(r):
    return mp.log(1+mp.sqrt(1-r))
def L(m):
    return -mp.log(m)/2
# name: (function, domain [lo, hi], pieces per unit per precision, error measure). A, B, C:
# truncation relative to the function at the piece's centre. L (−½ ln m on the mantissa range
# [1/2, 1) of r = y/x in rc_pos_in, rows selected by the leading mantissa bits, so a power of
# two per unit): truncation absolute, against the smallest F it is added to (F = M(r) − ½ ln r
# > 0.88 for r < 1/2), so the same target bounds it relative to F. The widths trade table size
# for degree: 1/64 gives degree 7 (f64) / 3 (f32) on A, B, C, where sixteenths need 10 / 5.
# A, B, C are centred on lo + (i − o)/W, i = 0 … round((hi − lo)·W + o): rc_pos_in rounds
# v·W + o to the nearest integer. o = 1/2 for B and C keeps the offset from the centre away
# from 0 for tiny s and r (its powers would be subnormal); A's e is 0 or above 2^−p. L's rows
# are the halves-offset intervals of the mantissa.
OFF = {'A': 0, 'B': mp.mpf(1)/2, 'C': mp.mpf(1)/2}
regions = {
 'A': (phi, (mp.mpf(-0.5), mp.mpf(1)), {'64': 64, '32': 64}, 'rel'),
 'B': (G, (mp.mpf(0), mp.sqrt(mp.mpf(1)/2)), {'64': 64, '32': 64}, 'rel'),
 'C': (M, (mp.mpf(0), mp.mpf(0.5)), {'64': 64, '32': 64}, 'rel'),
 'L': (L, (mp.mpf(0.5), mp.mpf(1)), {'64': 128, '32': 64}, 'abs'),
}
# The constant terms of C and L (added to ½k·ln2_hi, a multiple of 2^−33 / 2^−18 below 2^8 /
# 2^6) have their high words on the grid 2^−44 (f64) / 2^−18 (f32), so that the sum of the
# three high words is exact in rc_pos_in; the low word carries the rest (below 2^−45 / 2^−19).
GRID = {'C': {'64': 44, '32': 18}, 'L': {'64': 44, '32': 18}}
def fit(f, c, deg, W):
    # in the scaled variable u = (v − c)/W ∈ [−1/2, 1/2] (rc_pos_in forms u exactly)
    poly, err = mp.chebyfit(lambda u: f(c+u*W), [-mp.mpf(1)/2, mp.mpf(1)/2], deg+1, error=True)
    return poly[::-1], err  # ascending
def f64(v): return float(v)
def f32(v):
    return struct.unpack('f', struct.pack('f', float(v)))[0]
def lit32(v):
    # the shortest decimal that reads back as this f32
    for p in range(1, 18):
        t = '%.*g' % (p, v)
        if f32(float(t)) == v:
            return repr(float(t))
    return repr(v)
out = [
    "// GENERATED FILE, do not edit: python3 scripts/gen_rc_tables.py > kernels/elliptic/src/carlson_rc_tables.rs",
    "// Pieces of R_C's closed forms (see rc_pos_in): near-minimax Chebyshev fits (mpmath chebyfit,",
    "// 60 digits) on 64ths of the variable (RC_L64: 128ths), [c0_hi, c0_lo, c1, c2, …] per row, in",
    "// the piece's own variable u = (v − centre)·(pieces per unit) ∈ [−1/2, 1/2];",
    "// RC_A: φ(e) from e = −1/2, RC_B: G(s) from s = 0, RC_C: M(r) from r = 0, RC_L: −½ ln m from",
    "// m = 1/2; suffix 64 / 32: the precision's degree and type; RC_*_W: pieces per unit.",
]
for prec, tgt in (('64', mp.mpf(2)**-58), ('32', mp.mpf(2)**-29)):
    for name, (f, (lo, hi), ws, measure) in regions.items():
        W = mp.mpf(1)/ws[prec]
        grid = name != 'L'
        n = int(mp.floor((hi - lo)/W + OFF[name] + mp.mpf(1)/2)) + 1 if grid else int(mp.ceil((hi - lo)/W))
        # find min degree meeting target on every interval
        for deg in range(3, 20):
            ok = True; rows = []; worst = 0
            for i in range(n):
                c = lo + (i - OFF[name] if grid else i + mp.mpf(0.5))*W
                p, err = fit(f, c, deg, W)
                rel = err/abs(f(c)) if measure == 'rel' else err
                worst = max(worst, rel)
                if rel > tgt: ok = False; break
                rows.append(p)
            if ok: break
        sys.stderr.write(f"{name} f{prec}: deg {deg} worst {float(mp.log(worst,2)):.1f}\n")
        lines = []
        for p in rows:
            if name in GRID:
                q = mp.mpf(2)**GRID[name][prec]
                g = mp.nint(p[0]*q)/q  # on the grid, exact in the format
                h, l = (f64(g), f64(p[0]-g)) if prec == '64' else (f32(g), f32(p[0]-g))
                assert h == g
                cs = ([repr(h), repr(l)] if prec == '64' else [lit32(h), lit32(l)])
                cs += [repr(f64(a)) if prec == '64' else lit32(f32(f64(a))) for a in p[1:]]
                lines.append("    [" + ", ".join(cs) + "],")
                continue
            hi = f64(p[0]); lo_ = f64(p[0]-hi)
            if prec == '64':
                cs = [repr(x) for x in [hi, lo_] + [f64(a) for a in p[1:]]]
            else:
                h = f32(hi)
                cs = [lit32(h), lit32(f32((hi - h) + lo_))] + [lit32(f32(f64(a))) for a in p[1:]]
            lines.append("    [" + ", ".join(cs) + "],")
        ty = 'f64' if prec == '64' else 'f32'
        # (a centre at e = 1 has the constant term π/4, which clippy takes for a typo)
        out.append("#[allow(clippy::approx_constant)]")
        out.append(f"const RC_{name}{prec}: [[{ty}; {deg+2}]; {n}] = [\n" + "\n".join(lines) + "\n];")
        if name != 'L':
            out.append(f"/// Pieces per unit of the variable of RC_{name}{prec}.")
            out.append(f"const RC_{name}{prec}_W: f64 = {ws[prec]}.0;")
print("\n".join(out))
