#!/usr/bin/env bash
# Firmware checks and tables (issue 7), on an emulated Cortex-M4F (QEMU mps2-an386):
#
#   bash scripts/firmware.sh            # = vectors + size + counts, prints the markdown tables
#   bash scripts/firmware.sh vectors    # run the MPFR test vectors on the chip; exit status = pass/fail
#   bash scripts/firmware.sh size       # .text bytes of the size probes, opt-level "s", 3 and "z", LTO,
#                                       # default features and the kernels' `small` feature
#   bash scripts/firmware.sh symbols rod-pos-f32 [small] [N]   # its N largest symbols (binutils nm)
#   bash scripts/firmware.sh counts     # instructions per kernel call (QEMU -icount shift=0 + SysTick)
#
# The tables in docs/firmware.md are this script's output. Installs qemu-system-arm (apt) and the
# thumbv7em-none-eabihf target when missing. Regenerate the vectors themselves (needs rug) with
#   cargo run -p host-tests --release --bin gen_firmware_vectors
set -euo pipefail
cd "$(dirname "$0")/../host-tests/firmware"
what=${1:-all}
T=thumbv7em-none-eabihf
QEMU=(qemu-system-arm -cpu cortex-m4 -machine mps2-an386 -nographic
  -semihosting-config enable=on,target=native)

need_qemu() {
  if ! command -v qemu-system-arm >/dev/null 2>&1; then
    SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq qemu-system-arm >/dev/null
  fi
  rustup target add "$T" >/dev/null 2>&1 || true
}

# .text (and .rodata) bytes of an ELF32 image: the section headers, parsed directly, so no
# binutils are needed.
elf_sizes() {
  python3 - "$@" <<'EOF'
import struct, sys
for path in sys.argv[1:]:
    d = open(path, 'rb').read()
    assert d[:4] == b'\x7fELF' and d[4] == 1, path
    shoff, = struct.unpack_from('<I', d, 0x20)
    shentsize, shnum, shstrndx = struct.unpack_from('<HHH', d, 0x2e)
    secs = [struct.unpack_from('<IIIIIIIIII', d, shoff + i * shentsize) for i in range(shnum)]
    stro = secs[shstrndx][4]
    name = lambda off: d[stro + off:d.index(b'\0', stro + off)].decode()
    sz = {name(s[0]): s[5] for s in secs}
    print(sz.get('.text', 0), sz.get('.rodata', 0))
EOF
}

vectors() {
  need_qemu
  cargo build --release --bin vectors -q
  local rc=0
  timeout 120 "${QEMU[@]}" -kernel target/$T/release/vectors > /tmp/firmware-vectors.txt || rc=$?
  grep -E '^(CHECK|BITS|FAIL|RESULT|PANIC)' /tmp/firmware-vectors.txt || true
  return $rc
}

size() {
  cargo build --release -q --bins
  cargo build --profile release-o3 -q --bins
  cargo build --profile release-z -q --bins
  # The same probes with the kernels' `small` feature (own target dir: features change the deps).
  CARGO_TARGET_DIR=target/small cargo build --release -q --bins --features small
  CARGO_TARGET_DIR=target/small cargo build --profile release-o3 -q --bins --features small
  CARGO_TARGET_DIR=target/small cargo build --profile release-z -q --bins --features small
  local probes=(empty rod-pos-f32 rod-frame-f32 elliptic-f32 rod-pos-f64 rod-frame-f64 elliptic-f64)
  local desc=(
    "baseline: cortex-m-rt image, empty loop"
    "rod, positions only, f32 (Rod::new + position)"
    "rod, full frame, f32 (+ with_frame + orientation)"
    "elliptic kernel alone, f32 (K E Π F E(φ) Π(φ) R_F R_D R_J R_C sn cn dn)"
    "rod, positions only, f64"
    "rod, full frame, f64"
    "elliptic kernel alone, f64")
  echo "| probe (bin) | what | features | .text, opt \"s\" | .text, opt 3 | .text, opt \"z\" | .rodata \"s\" / 3 |"
  echo "|---|---|---|---:|---:|---:|---:|"
  for i in "${!probes[@]}"; do
    local p=${probes[$i]}
    for f in default small; do
      local dir=target
      [ "$f" = small ] && dir=target/small
      [ "$f" = small ] && [ "$p" = empty ] && continue
      read -r ts rs < <(elf_sizes $dir/$T/release/size-$p)
      read -r t3 r3 < <(elf_sizes $dir/$T/release-o3/size-$p)
      read -r tz _ < <(elf_sizes $dir/$T/release-z/size-$p)
      printf '| size-%s | %s | %s | %d (%.1f KiB) | %d (%.1f KiB) | %d (%.1f KiB) | %d / %d |\n' \
        "$p" "${desc[$i]}" "$f" "$ts" "$(awk "BEGIN{print $ts/1024}")" \
        "$t3" "$(awk "BEGIN{print $t3/1024}")" "$tz" "$(awk "BEGIN{print $tz/1024}")" "$rs" "$r3"
    done
  done
}

# The largest .text symbols of one probe (needs binutils `nm`, which reads ARM ELF):
#   bash scripts/firmware.sh symbols rod-pos-f32 [small] [N]
symbols() {
  local dir=target feat=()
  [ "${2:-}" = small ] && { dir=target/small; feat=(--features small); }
  CARGO_TARGET_DIR=$dir cargo build --release -q --bin "size-$1" "${feat[@]}"
  nm --size-sort -S -C "$dir/$T/release/size-$1" | awk '$3 ~ /^[tT]$/' | tail -n "${3:-40}"
}

counts() {
  need_qemu
  cargo build --release --bin vectors -q
  timeout 120 "${QEMU[@]}" -icount shift=0,sleep=off -kernel target/$T/release/vectors \
    > /tmp/firmware-counts.txt || true  # pass/fail is the `vectors` step's job
  grep CALIB /tmp/firmware-counts.txt
  echo
  echo "| kernel call | f32 worst | f32 mean | f64 worst | f64 mean | vectors |"
  echo "|---|---:|---:|---:|---:|---:|"
  python3 - /tmp/firmware-counts.txt <<'EOF'
import sys
rows = {}
order = []
for l in open(sys.argv[1]):
    if not l.startswith('INSN|'):
        continue
    _, prec, what, n, worst, mean = l.strip().split('|')
    if what not in rows:
        rows[what] = {}
        order.append(what)
    rows[what][prec] = (n.split('=')[1], int(worst.split('=')[1]), int(mean.split('=')[1]))
for w in order:
    a, b = rows[w].get('f32', ('-', 0, 0)), rows[w].get('f64', ('-', 0, 0))
    print(f"| {w} | {a[1]} | {a[2]} | {b[1]} | {b[2]} | {a[0]} / {b[0]} |")
EOF
}

case $what in
  vectors) vectors ;;
  size) size ;;
  counts) counts ;;
  symbols) shift; symbols "$@" ;;
  all) rc=0; vectors || rc=$?; echo; size; echo; counts; exit $rc ;;
  *) echo "usage: $0 [vectors|size|counts|symbols PROBE [small] [N]|all]" >&2; exit 2 ;;
esac
