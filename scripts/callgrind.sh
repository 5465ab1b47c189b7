#!/usr/bin/env bash
# Noise-free instruction counts (issue 8, "Benches and noise-free counts"): every case of the
# `callgrind_calls` bin (benches/src/bin/callgrind_calls.rs) under valgrind --tool=callgrind,
# the table and the cost breakdown of a rod point in docs/callgrind.md, and a regression check
# against the committed baseline docs/callgrind-baseline.tsv.
#
#   bash scripts/callgrind.sh            # build, count, write docs/callgrind.md, check the baseline
#   bash scripts/callgrind.sh --update   # the same, then rewrite the baseline from this run
#   bash scripts/callgrind.sh --check    # CI: count and check only (no docs, no timing)
#   bash scripts/callgrind.sh f64/ellip_k f32/rod_position   # only these cases (no docs written)
#
# Exit status: 0 when no case costs more than MARGIN percent (default 5) above its baseline,
# 1 when one does (the culprits are printed), 1 when valgrind is missing (a check that cannot
# run is a failure; scripts/test.sh installs valgrind). About 30-60 s on 2 cores with a warm target dir (a fresh release build of the bin adds
# the kernels' compile time, about 35 s; the workspace target dir is reused).
#
# Why 5 %: callgrind counts are exact (the same binary on the same input executes the same
# instructions, run after run, on any x86-64 host), so the margin is not there for noise. It
# absorbs the small shifts that a change elsewhere causes through LLVM's inlining and register
# allocation decisions, and stays below the smallest regression worth catching: one more
# duplication step of a Carlson integral costs roughly 10-15 % of R_D or R_J, one more term of
# a series a similar share of its kernel. Improvements beyond the margin are reported too (lock
# them in with --update). The counts depend on the compiler: the baseline records rustc's
# version, and a mismatch is printed beside any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
MARGIN=${CALLGRIND_MARGIN:-5}
update=0
check=0
cases=()
for a in "$@"; do
  case "$a" in
    --update) update=1 ;;
    --check) check=1 ;;
    -h|--help) sed -n '2,24p' "$0"; exit 0 ;;
    *) cases+=("$a") ;;
  esac
done

if ! command -v valgrind >/dev/null 2>&1; then
  echo "callgrind.sh: FAILED: valgrind is not installed, the instruction counts cannot be checked (apt-get install valgrind)" >&2
  exit 1
fi

cargo build --release -q -p benches --bin callgrind_calls
target_dir=$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')
bin="$target_dir/release/callgrind_calls"
full=0
if [ ${#cases[@]} -eq 0 ]; then
  full=1
  mapfile -t cases < <("$bin" list)
fi

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export bin out
# One valgrind run per case, two at a time. Only the instructions executed inside
# callgrind_calls::measured (and its callees) are counted.
printf '%s\n' "${cases[@]}" | xargs -P "${JOBS:-2}" -I{} bash -c '
  c={}; f=${c//\//_}
  valgrind --tool=callgrind --collect-atstart=no "--toggle-collect=callgrind_calls::measured*" \
    --dump-instr=no --callgrind-out-file="$out/$f.out" "$bin" "$c" >"$out/$f.calls" 2>"$out/$f.log" \
    || { echo "callgrind.sh: case $c failed:"; tail -5 "$out/$f.log"; exit 255; }'

# Wall-clock companion of the breakdown (full runs only): the parts of a rod point timed
# natively, one at a time after the valgrind runs, fastest of 2000 passes over the 256 points.
if [ $full -eq 1 ] && [ $check -eq 0 ]; then
  for p in f32 f64; do
    for c in sin_cos rod_position rod_sample_tangent frame_frame positions_grid_point; do
      CALLGRIND_CALLS_TIME=2000 "$bin" "$p/$c" >"$out/time_${p}_$c"
    done
  done
fi

commit=$(git rev-parse --short HEAD)
# Uncommitted changes to what is measured (the kernels, the bin, the lock file) are named.
dirty=$(git status --porcelain -- kernels benches/src Cargo.lock 2>/dev/null | awk '{print $2}')
if [ -n "$dirty" ]; then
  ndirty=$(printf '%s\n' "$dirty" | wc -l)
  commit="$commit + $ndirty uncommitted files: $(printf '%s\n' "$dirty" | paste -sd, - | sed 's/,/, /g')"
fi
export commit full update check MARGIN
export rod_info=$("$bin" rod_info)
export rustc_v=$(rustc -V) valgrind_v=$(valgrind --version)
python3 - "${cases[@]}" <<'EOF'
import collections, os, re, sys

out, full, update = os.environ["out"], os.environ["full"] == "1", os.environ["update"] == "1"
check = os.environ["check"] == "1"
margin = float(os.environ["MARGIN"])
commit, rustc_v, valgrind_v = os.environ["commit"], os.environ["rustc_v"], os.environ["valgrind_v"]
cases = sys.argv[1:]
base_path, doc_path = "docs/callgrind-baseline.tsv", "docs/callgrind.md"


ncalls = collections.Counter()  # call counts per edge of the last profile parsed


def parse(path):
    """Self costs per (function, source file of the inlined code) and inclusive costs per
    call edge of a callgrind profile (--dump-instr=no, compressed names)."""
    names, selfc, edges = collections.defaultdict(dict), collections.Counter(), collections.Counter()
    ncalls.clear()
    fn = cfn = fl = fi = None
    pending, totals = False, None

    def name(space, v):
        # compressed names: "(id) name" defines, "(id)" refers; files and functions have
        # separate id spaces
        m = re.match(r"\((\d+)\)(?: (.*))?$", v)
        if not m:
            return v
        if m.group(2) is not None:
            names[space][m.group(1)] = m.group(2)
        return names[space].get(m.group(1), "?")

    for line in open(path):
        line = line.rstrip("\n")
        if line.startswith("fl="):
            fl = fi = name("file", line[3:])
        elif line.startswith(("fi=", "fe=")):
            fi = name("file", line[3:])
        elif line.startswith(("cfi=", "cfl=")):
            name("file", line[4:])
        elif line.startswith("fn="):
            fn, fi = name("fn", line[3:]), fl
        elif line.startswith("cfn="):
            cfn = name("fn", line[4:])
        elif line.startswith("calls="):
            pending = True
            ncalls[(fn, cfn)] += int(line[6:].split()[0])
        elif line.startswith("totals:"):
            totals = int(line.split()[1])
        elif line[:1] in "0123456789+-*":
            p = line.split()
            c = int(p[1]) if len(p) > 1 else 0
            if pending:
                edges[(fn, cfn)] += c
                pending = False
            else:
                selfc[(fn, fi)] += c
    return selfc, edges, totals


res = {}
for c in cases:
    f = c.replace("/", "_")
    calls = int(open(f"{out}/{f}.calls").read().split("=")[1])
    _, _, ir = parse(f"{out}/{f}.out")
    if not ir or not calls:
        sys.exit(f"callgrind.sh: nothing counted for {c}: did the name of "
                 "callgrind_calls::measured change (symbol mangling)?")
    res[c] = (calls, ir, ir / calls)

# ---- baseline comparison ------------------------------------------------------------------
base, base_rustc = {}, None
if os.path.exists(base_path):
    for line in open(base_path):
        if line.startswith("# rustc:"):
            base_rustc = line.split(":", 1)[1].strip()
        if line.startswith("#") or line.startswith("case\t") or not line.strip():
            continue
        c, calls, ir, per = line.rstrip("\n").split("\t")
        base[c] = float(per)

regressions, improved, new = [], [], []
for c, (calls, ir, per) in res.items():
    if c not in base:
        new.append(c)
        continue
    d = 100.0 * (per / base[c] - 1.0)
    if d > margin:
        regressions.append((c, base[c], per, d))
    elif d < -margin:
        improved.append((c, base[c], per, d))
missing = [c for c in base if full and c not in res]

# ---- the table ----------------------------------------------------------------------------
names = []
for c in cases:
    n = c.split("/", 1)[1]
    if n not in names:
        names.append(n)
unit = {p: res[f"{p}/sin_cos"][2] for p in ("f32", "f64") if f"{p}/sin_cos" in res}


def cell(c):
    if c not in res:
        return " | "
    per = res[c][2]
    p = c.split("/")[0]
    ratio = f"{per / unit[p]:.2f}" if p in unit else "–"
    return f"{per:,.1f} | {ratio}"


WHAT = {
    "empty": "the loop alone (identity on the point): overhead included in every row",
    "sin_cos": "libm sincos / sincosf, u ∈ [−20, 20) (the unit)",
    "ellip_k": "K(m), m ∈ [0, 0.999)",
    "ellip_e": "E(m)",
    "ellip_f": "F(φ\\|m), φ ∈ [0, π/2)",
    "ellip_einc": "E(φ\\|m)",
    "ellip_pi": "Π(n\\|m), n ∈ [−2, 0.95)",
    "ellip_piinc": "Π(n; φ\\|m)",
    "carlson_rf": "R_F, arguments log-uniform in [1e-3, 1e3)",
    "carlson_rd": "R_D",
    "carlson_rj": "R_J (p > 0)",
    "carlson_rc": "R_C (y > 0)",
    "jacobi_sncndn": "sn cn dn one-shot (u, m), u ∈ [−20, 20)",
    "jacobi_param_new": "JacobiParam::from_m (the per-m constants)",
    "jacobi_param_sncndn": "JacobiParam::sncndn, m = 0.7, u ∈ [−K, K]",
    "cubic_roots": "cubic, the `random` set of the polyroots bench",
    "quartic_roots": "quartic, the `random` set",
    "rod_new": "Rod::new (16 generic rods)",
    "rod_position": "Rod::position (one rod, 256 arcs over ±10 periods)",
    "rod_sample_position": "Rod::sample(s, Want::POSITION)",
    "rod_sample_tangent": "Rod::sample(s, Want::TANGENT)",
    "rod_sample_all": "Rod::sample(s, Want::ALL) (position, tangent, curvature)",
    "rod_with_frame": "Rod::with_frame (16 generic rods)",
    "frame_orientation": "RodFrame::orientation",
    "frame_sample_all": "RodFrame::sample(s, FrameWant::ALL) (the full frame)",
    "frame_frame": "RodFrame::frame (d1 d2 d3 only)",
    "frame_position_frame": "RodFrame::position_frame (position and d1 d2 d3)",
    "positions_grid_point": "Rod::positions_grid, 256 points, per point",
    "rod_phase": "Rod::phase (reduction, sn cn dn from the theta basis)",
    "world_tip": "WorldRod::from_state + state(L), the 8 base states of the bvp bench",
    "bvp_clamped_warm": "WorldRod::clamped_with warm (tip moved 1 % of L), the bvp bench's 8 targets, per solve",
}

# ---- where a rod point goes ---------------------------------------------------------------
# Categories of the call tree under `measured` in the rod_position profile (module `theta` of
# the elastica crate): a function is in the first category whose pattern matches its name; a
# strong category keeps everything below it. Code inlined into a function of no category is
# assigned by its source file where that file belongs to a strong category.
CATS = [
    # (label, function-name pattern, source-file pattern, strong)
    ("libm sin_cos / exp / expm1 (the basis angle or e^{-|Y|}, and the phase)",
     r"^libm::math::(sincos|exp|expm1)", r"$^", True),
    ("theta series: basis powers, Ñ, D, the Z part (theta.rs)", r"elastica::theta::", r"kernels/elastica/src/theta\.rs", True),
    ("reduction by whole periods (rint, two_prod)", r"::reduce$|^libm::math::rint", r"$^", False),
]
REST = "rest: the complex products C e^{iθ} Ñ/D, z, loop, Result"


def breakdown(path, CATS=CATS):
    selfc, edges, totals = parse(path)
    kids = collections.defaultdict(list)
    incl = collections.Counter()
    files = collections.defaultdict(list)
    for (f, fi), c in selfc.items():
        incl[f] += c
        files[f].append((fi or "", c))
    for (a, b), c in edges.items():
        if a != b:
            kids[a].append((b, c))
            incl[a] += c

    def cat(f, pat_index):
        for i, cat_ in enumerate(CATS):
            if f and re.search(cat_[pat_index], f):
                return i
        return None

    acc = collections.Counter()

    def walk(f, scale, inherited, depth):
        i = cat(f, 1)
        here = inherited
        if not (inherited is not None and CATS[inherited][3]):
            here = i if i is not None else inherited
        for fi, c in files.get(f, []):
            where = here
            if where is None or not CATS[where][3]:
                j = cat(fi, 2)
                if j is not None and CATS[j][3]:
                    where = j
            acc[where] += c * scale
        if depth > 50:
            return
        for g, c in kids.get(f, []):
            if incl[g]:
                walk(g, scale * c / incl[g], here, depth + 1)

    root = next(f for f in incl if f and f.startswith("callgrind_calls::measured"))
    walk(root, 1.0, None, 0)
    return acc, totals


def breakdown_table(rows, cats, rest, case):
    """The lines of a breakdown table: instructions per point, share and × sin_cos in f32 and
    f64, one row per category of `cats` (from `breakdown`), then `rest`, then the total of
    `case`; `rows` are (precision, per-category costs, total, calls)."""
    L = ["| part | f32 | share | × sin_cos | f64 | share | × sin_cos |", "|---|---:|---:|---:|---:|---:|---:|"]
    for i, lab in enumerate([c[0] for c in cats] + [rest]):
        key = i if i < len(cats) else None
        cells = []
        for p, acc, tot, calls in rows:
            v = acc[key] / calls
            cells.append(f"{v:,.0f} | {100 * acc[key] / tot:.1f} % | {v / unit[p]:.2f}")
        L.append(f"| {lab} | " + " | ".join(cells) + " |")
    cells = [f"**{tot / calls:,.0f}** | 100 % | **{tot / calls / unit[p]:.2f}**" for p, acc, tot, calls in rows]
    L.append(f"| **total ({case})** | " + " | ".join(cells) + " |")
    return L


def section():
    rows = []
    for p in ("f32", "f64"):
        c = f"{p}/rod_position"
        if c not in res:
            return ""
        acc, tot = breakdown(f"{out}/{c.replace('/', '_')}.out")
        rows.append((p, acc, tot, res[c][0]))
    L = []
    L.append("## Where a rod point goes\n")
    ri = dict(x.split("=") for x in os.environ["rod_info"].split())
    L.append(
        f"`Rod::position` (positions only) on the rod (λ, tP, a) = ({ri['lambda']}, {ri['tp']}, "
        f"{ri['a']}) (m = {ri['m']}, n = {ri['n']}, period s_per = {ri['s_per']}), 256 arcs over "
        "±10 periods, split by function along the call tree of the `rod_position` profile "
        "(inclusive costs below `callgrind_calls::measured`, each function's self cost "
        "assigned to its part; code inlined from `theta.rs` counts for the series). "
        "Instructions per point; × is the ratio to one libm sin_cos of the same precision.\n"
    )
    L.extend(breakdown_table(rows, CATS, REST, "rod_position"))
    L.append("")

    def ns(p, c):
        path = f"{out}/time_{p}_{c}"
        if not os.path.exists(path):
            return None
        kv = dict(x.split("=") for x in open(path).read().split())
        return float(kv["ns_per_pass"]) / int(kv["calls"])

    if all(ns(p, "sin_cos") for p in ("f32", "f64")):
        L.append(
            "\nTimed (wall clock on this machine, this run: the fastest of 2000 passes over the "
            "256 points, `CALLGRIND_CALLS_TIME=2000 target/release/callgrind_calls CASE`; a "
            "loaded machine moves these figures, never the counts above):\n"
        )
        L.append("| case | f32 ns | f32 × sin_cos | f64 ns | f64 × sin_cos |")
        L.append("|---|---:|---:|---:|---:|")
        for c in ("rod_position", "rod_sample_tangent", "frame_frame", "positions_grid_point", "sin_cos"):
            cells = []
            for p in ("f32", "f64"):
                v, u = ns(p, c), ns(p, "sin_cos")
                cells.append(f"{v:.1f} | {v / u:.2f}" if v and u else " | ")
            L.append(f"| {c} | " + " | ".join(cells) + " |")
        L.append("")
    L.append(frame_section())
    L.append("\nReproduce (the profile of one case, by function, inclusive):\n")
    L.append("```text")
    L.append("cargo build --release -p benches --bin callgrind_calls")
    L.append("valgrind --tool=callgrind --collect-atstart=no '--toggle-collect=callgrind_calls::measured*' \\")
    L.append("  --dump-instr=no --callgrind-out-file=/tmp/rod.out target/release/callgrind_calls f64/rod_position")
    L.append("callgrind_annotate --inclusive=yes /tmp/rod.out | head -60")
    L.append("```")
    return "\n".join(L) + "\n"


FRAME_CATS = [
    ("libm sin_cos / exp / expm1 / atan2", r"^libm::math::(sincos|exp|expm1|atan2)", r"$^", True),
    ("theta series (theta.rs)", r"elastica::theta::", r"kernels/elastica/src/theta\.rs", True),
    ("Carlson (none expected)", r"carlson_", r"kernels/elliptic/src/carlson", True),
    ("reduction by whole periods", r"::reduce$|^libm::math::rint", r"$^", False),
]


def carlson_calls(path, calls):
    """Calls per point into each Carlson kernel (entries from outside that kernel's file).
    Callgrind records call counts also while collection is off, so the counts include the
    warm-up pass of the same points: one warm-up + one counted pass = 2 passes."""
    parse(path)
    n = collections.Counter()
    for (a, b), k in ncalls.items():
        for kern in ("rj", "rd", "rf", "rc"):
            pat = f"elastica_elliptic::carlson_{kern}::"
            if b and pat in b and not (a and pat in a):
                n[kern] += k
    return ", ".join(f"R_{k.upper()[1]} {n[k] / (2 * calls):g}" for k in ("rj", "rd", "rf", "rc") if n[k])


def frame_section():
    rows = []
    for p in ("f32", "f64"):
        c = f"{p}/frame_sample_all"
        if c not in res or p not in unit:
            return ""
        acc, tot = breakdown(f"{out}/{c.replace('/', '_')}.out", FRAME_CATS)
        rows.append((p, acc, tot, res[c][0]))
    L = ["\n### The full frame, for comparison\n"]
    L.append(
        "`RodFrame::sample(s, FrameWant::ALL)` on the same rod and arcs (position, tangent, "
        "frame, ζ, Frenet, loading), split the same way:\n"
    )
    rest = "rest: quaternion → frame, tangent, loading, loop"
    L.extend(breakdown_table(rows, FRAME_CATS, rest, "frame_sample_all"))
    L.append("")
    for p, acc, tot, calls in rows:
        L.append(f"- {p}: Carlson calls per point (callgrind call counts): "
                 + carlson_calls(f"{out}/{p}_frame_sample_all.out", calls)
                 + f"; positions only: " + carlson_calls(f"{out}/{p}_rod_position.out", calls) + ".")
    return "\n".join(L) + "\n"


if full and not check:
    D = []
    D.append("# Instruction counts under callgrind (issue 8)\n")
    D.append(
        "Generated by `bash scripts/callgrind.sh` (which also checks the committed baseline "
        "`docs/callgrind-baseline.tsv`; `--update` rewrites it). Do not edit by hand.\n"
    )
    D.append(f"- Measured at: {commit}")
    D.append(f"- Toolchain: {rustc_v}, {valgrind_v}, release profile, x86-64 (host target)")
    D.append(
        "- Method: each case of `benches/src/bin/callgrind_calls.rs` evaluates its point set "
        "once as a warm-up, then once inside the never-inlined `callgrind_calls::measured`; "
        "valgrind runs with `--collect-atstart=no --toggle-collect='callgrind_calls::measured*'`, "
        "so only the instructions executed inside it (callees included) are counted. "
        "Instructions per call = Ir / number of calls. Inputs are the point sets of the "
        "criterion benches (256 points, `benches::elliptic`; rods: 256 arcs over ±10 periods), "
        "passed through `std::hint::black_box`, results stored through it. The counts are "
        "exact and repeat run to run; they change only when the code or the compiler does "
        "(and, by a few instructions in millions, with the stack alignment that glibc's "
        "memcpy sees inside the constructors)."
    )
    D.append(
        f"- Regression check: a case fails when it costs more than {margin:g} % above its "
        "baseline (see the header of scripts/callgrind.sh for why 5 %)."
    )
    D.append(
        "- × sin_cos: the ratio to the `sin_cos` case of the same precision (libm sincos / "
        "sincosf), the unit the goals of issue 8 are stated in. Every row includes the loop "
        "overhead of the `empty` row.\n"
    )
    D.append("| case | what | f32 instr/call | f32 × sin_cos | f64 instr/call | f64 × sin_cos |")
    D.append("|---|---|---:|---:|---:|---:|")
    for n in names:
        D.append(f"| {n} | {WHAT.get(n, '')} | {cell('f32/' + n)} | {cell('f64/' + n)} |")
    D.append("")
    D.append(section())
    open(doc_path, "w").write("\n".join(D))
    print(f"wrote {doc_path}")

print(f"{'case':28s} {'instr/call':>12s} {'baseline':>12s} {'change':>8s}")
for c, (calls, ir, per) in res.items():
    b = base.get(c)
    ch = f"{100 * (per / b - 1):+.1f}%" if b else "new"
    bs = f"{b:,.1f}" if b else "-"
    print(f"{c:28s} {per:12,.1f} {bs:>12s} {ch:>8s}")

for c, b, per, d in improved:
    print(f"improved: {c}: {b:,.1f} -> {per:,.1f} instr/call ({d:+.1f} %); run with --update to lock it in")
for c in new:
    print(f"new case (not in the baseline): {c}")
for c in missing:
    print(f"missing: {c} is in the baseline but was not run")

if update:
    if not full:
        sys.exit("--update needs a full run (no case names)")
    with open(base_path, "w") as f:
        f.write("# Instruction-count baseline of scripts/callgrind.sh (callgrind Ir inside callgrind_calls::measured)\n")
        f.write(f"# commit: {commit}\n# rustc: {rustc_v}\n# valgrind: {valgrind_v}\n")
        f.write("case\tcalls\tIr\tinstr_per_call\n")
        for c, (calls, ir, per) in res.items():
            f.write(f"{c}\t{calls}\t{ir}\t{per:.2f}\n")
    print(f"wrote {base_path} ({len(res)} cases)")
    sys.exit(0)

if regressions or missing:
    for c, b, per, d in regressions:
        print(f"REGRESSION: {c}: {b:,.1f} -> {per:,.1f} instr/call ({d:+.1f} % > {margin:g} %)")
    if base_rustc and base_rustc != rustc_v:
        print(f"note: the baseline was recorded with {base_rustc}, this run uses {rustc_v}; "
              "if the change is the compiler's, rerun with --update")
    print(f"callgrind.sh: FAILED ({len(regressions)} regressions, {len(missing)} missing cases)")
    sys.exit(1)
if not base:
    print("callgrind.sh: no baseline yet (docs/callgrind-baseline.tsv); run with --update")
    sys.exit(1)
print(f"callgrind.sh: OK ({len(res)} cases within {margin:g} % of the baseline)")
EOF
