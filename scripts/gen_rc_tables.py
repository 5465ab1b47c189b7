# R_C polynomial pieces (kernels/elliptic/src/carlson_rc_tables.rs): python3 scripts/gen_rc_tables.py > tables
# (mpmath; prints the constant arrays, the degree per region and precision on stderr)
import mpmath as mp, sys
mp.mp.dps = 60
def phi(e):
    return mp.hyp2f1(mp.mpf(1)/2, 1, mp.mpf(3)/2, -e)
def G(s):
    return mp.acos(s)/mp.sqrt(1-s*s)
def M(r):
    return mp.log(1+mp.sqrt(1-r))
regions = {
 'A': (phi, mp.mpf(-0.5), 24),
 'B': (G, mp.mpf(0), 12),
 'C': (M, mp.mpf(0), 8),
}
W = mp.mpf(1)/16
def fit(f, c, deg):
    h = W/2
    poly, err = mp.chebyfit(lambda d: f(c+d), [-h, h], deg+1, error=True)
    return poly[::-1], err  # ascending
def f64(v): return float(v)
out = []
for prec, tgt in (('64', mp.mpf(2)**-58), ('32', mp.mpf(2)**-29)):
    for name, (f, lo, n) in regions.items():
        # find min degree meeting target on every interval
        for deg in range(3, 20):
            ok = True; rows = []; worst = 0
            for i in range(n):
                c = lo + (i + mp.mpf(0.5))*W
                p, err = fit(f, c, deg)
                rel = err/abs(f(c))
                worst = max(worst, rel)
                if rel > tgt: ok = False; break
                rows.append(p)
            if ok: break
        sys.stderr.write(f"{name} f{prec}: deg {deg} worst {float(mp.log(worst,2)):.1f}\n")
        lines = []
        for p in rows:
            hi = f64(p[0]); lo_ = f64(p[0]-hi)
            cs = [hi, lo_] + [f64(a) for a in p[1:]]
            lines.append("    [" + ", ".join(repr(x) for x in cs) + "],")
        out.append(f"const RC_{name}{prec}: [[f64; {deg+2}]; {n}] = [\n" + "\n".join(lines) + "\n];")
print("\n".join(out))
