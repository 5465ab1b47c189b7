// The explorer page: controls, the three modes, the info table, and the test hook
// window.elastica (ready, position(λ, tP, a, s) → [x, y, z] from the WebAssembly kernels).
import { loadKernels, KernelError } from './kernels.js';
import { View } from './view.js';
import { DomainMap, SliceMap } from './maps.js';

window.elastica = { ready: false };

const $ = (id) => document.getElementById(id);

// ---------------------------------------------------------------------------------------------
// number formatting: the kernels' values, 6 significant digits on screen, the full round-trip
// value on hover; null (undefined or infinite in the kernel's JSON) gets a word, never NaN

function fmt(x, digits = 6) {
  if (x === null || x === undefined) return '—';
  if (typeof x !== 'number' || !Number.isFinite(x)) return '—';
  if (x === 0) return '0';
  const a = Math.abs(x);
  if (a >= 1e-4 && a < 1e6) return String(+x.toPrecision(digits));
  return x.toExponential(digits - 1);
}
const fmtv = (v) => (v ? `(${v.map((x) => fmt(x, 4)).join(', ')})` : '—');
const sign = (s) => (s > 0 ? '+' : s < 0 ? '−' : '0');

// ---------------------------------------------------------------------------------------------
// controls: a slider + number field pair; slider moves are "input", typed numbers "commit"

class Scalar {
  constructor(parent, o) {
    this.o = o;
    const div = document.createElement('div');
    div.className = 'field';
    div.innerHTML = `<label for="${o.id}-n">${o.label}</label><div class="row">
      <input type="range" id="${o.id}-r" min="${o.min}" max="${o.max}" step="${o.step}" aria-label="${o.label}">
      <input type="number" id="${o.id}-n" step="any"></div>`;
    parent.appendChild(div);
    this.range = div.querySelector('input[type=range]');
    this.number = div.querySelector('input[type=number]');
    this.value = o.value;
    this.set(o.value);
    this.range.addEventListener('input', () => o.onInput && o.onInput(+this.range.value));
    this.number.addEventListener('change', () => o.onCommit && o.onCommit(this.number.value.trim()));
  }
  set(v) {
    this.value = v;
    this.number.value = String(v);
    this.number.classList.remove('invalid');
    this.range.value = String(v);
  }
  setRange(min, max) {
    this.range.min = String(min);
    this.range.max = String(max);
    this.range.value = String(this.value);
  }
  invalid() {
    this.number.classList.add('invalid');
  }
}

class Vector {
  constructor(parent, o) {
    this.o = o;
    const div = document.createElement('div');
    div.className = 'field vector';
    const ids = ['x', 'y', 'z'];
    div.innerHTML = `<label>${o.label}</label><div class="row">${ids
      .map((c) => `<input type="number" id="${o.id}-${c}" step="any" aria-label="${o.label} ${c}">`)
      .join('')}</div>${
      o.slider
        ? `<div class="sliders">${ids
            .map((c) => `<input type="range" id="${o.id}-${c}-r" min="${-o.slider}" max="${o.slider}" step="${o.slider / 500}" aria-label="${o.label} ${c}">`)
            .join('')}</div>`
        : ''
    }`;
    parent.appendChild(div);
    this.numbers = ids.map((c) => div.querySelector(`#${o.id}-${c}`));
    this.ranges = o.slider ? ids.map((c) => div.querySelector(`#${o.id}-${c}-r`)) : [];
    this.set(o.value);
    this.numbers.forEach((n) => n.addEventListener('change', () => o.onCommit && o.onCommit(this.numbers.map((x) => x.value.trim()))));
    this.ranges.forEach((r, i) =>
      r.addEventListener('input', () => {
        const v = [...this.value];
        v[i] = +r.value;
        o.onInput && o.onInput(v);
      }),
    );
  }
  set(v) {
    this.value = [...v];
    this.numbers.forEach((n, i) => {
      n.value = String(v[i]);
      n.classList.remove('invalid');
    });
    this.ranges.forEach((r, i) => (r.value = String(v[i])));
  }
  invalid() {
    this.numbers.forEach((n) => n.classList.add('invalid'));
  }
}

/** A typed number, or null (not a number / not finite). */
function parseNum(s) {
  if (s === '' || s === null || s === undefined) return null;
  const x = Number(s);
  return Number.isFinite(x) ? x : null;
}

// The result of the kernel call `call()` (an object, never null), or null after showing its
// KernelError, with `note` appended, in the message line.
function orKernelError(call, note = '') {
  try {
    return call();
  } catch (err) {
    if (!(err instanceof KernelError)) throw err;
    message(`${err.message}${note}`, 'error');
    return null;
  }
}

// K0, K3 and the length L ∈ [lmin, lmax] of a rod panel: [key, label, min, max, step].
const rodScalars = (lmin, lmax) => [
  ['k0', 'K0 bending stiffness (N·m²)', 0.001, 0.2, 0.001],
  ['k3', 'K3 twisting stiffness (N·m²)', 0.001, 0.2, 0.001],
  ['length', 'length L (m)', lmin, lmax, 0.001],
];

// The vectors of the world and bvp panels: [key, label, slider range].
const WORLD_VECTORS = [
  ['position', 'base position (m)'],
  ['tangent', 'base tangent (normalized)'],
  ['d1', 'base d1 (made ⟂ tangent, unit)'],
  ['force', 'internal force F (N)', 1],
  ['moment', 'internal moment M at the base (N·m)', 0.1],
];
const BVP_VECTORS = [
  ['position', 'base position (m)'],
  ['tangent', 'base tangent'],
  ['d1', 'base d1'],
  ['tip', 'tip position (m)', 0.4],
  ['tipTangent', 'tip tangent (clamped)'],
  ['tipD1', 'tip d1 (clamped)'],
];

// The fields of a panel, in order: the `scalars` ([key, label, min, max, step]), then the
// `vectors` ([key, label, slider range]). `fields[key]` is the field of `current()[key]`, with
// id `${prefix}-${key}` in `parent`; an edit tries `apply({ ...current(), [key]: v })` (false: the
// candidate was refused, the field is marked invalid); `explain`: an unparsable entry also says
// why in the message line.
function panelFields(parent, prefix, fields, current, apply, explain, scalars, vectors) {
  const scalar = (key, label, min, max, step) => {
    fields[key] = new Scalar(parent, {
      id: `${prefix}-${key}`, label, min, max, step, value: current()[key],
      onInput: (v) => apply({ ...current(), [key]: v }),
      onCommit: (s) => {
        const v = parseNum(s);
        if (v === null || !apply({ ...current(), [key]: v })) {
          fields[key].invalid();
          if (v === null && explain) message(`${label}: not a finite number`, 'error');
        }
      },
    });
  };
  const vector = (key, label, slider) => {
    fields[key] = new Vector(parent, {
      id: `${prefix}-${key}`, label, value: current()[key], slider,
      onInput: (v) => apply({ ...current(), [key]: v }),
      onCommit: (s) => {
        const v = s.map(parseNum);
        const unparsed = v.some((x) => x === null);
        if (unparsed || !apply({ ...current(), [key]: v })) {
          fields[key].invalid();
          if (unparsed && explain) message(`${label}: three finite numbers`, 'error');
        }
      },
    });
  };
  for (const spec of scalars) scalar(...spec);
  for (const spec of vectors) vector(...spec);
}

function message(text, kind = 'error') {
  const m = $('message');
  m.textContent = text;
  m.className = text ? kind : '';
}

// small vector helpers (poses: tangent normalized, d1 made ⟂ tangent and unit)
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const norm = (a) => Math.hypot(a[0], a[1], a[2]);
function frame(t, d1) {
  const nt = norm(t);
  if (!(nt > 0)) return null;
  const tu = t.map((x) => x / nt);
  const p = d1.map((x, i) => x - dot(d1, tu) * tu[i]);
  const np = norm(p);
  if (!(np > 1e-9)) return null;
  return { tangent: tu, d1: p.map((x) => x / np) };
}

// ---------------------------------------------------------------------------------------------

async function main() {
  const k = await loadKernels('/elastica.wasm');
  const view = new View($('scene'));
  const state = {
    mode: 'canonical',
    canonical: { lambda: 0.3, tp: 0.2, a: 1.5, k0k3: 1.3, phiE0: 0, periods: 3, f32: false },
    info: null,
    world: {
      k0: 0.02, k3: 0.015, length: 1.5,
      position: [0, 0, 0], tangent: [0, 0, 1], d1: [1, 0, 0],
      force: [0, 0.05, 0.1], moment: [0.02, 0, 0.03],
    },
    worldInfo: null,
    bvp: {
      k0: 0.02, k3: 0.015, length: 0.3,
      position: [0, 0, 0], tangent: [0, 0, 1], d1: [1, 0, 0],
      tip: [0.1, 0, 0.25], tipTangent: [1, 0, 0], tipD1: [0, 0, -1], pinned: false,
    },
    bvpInfo: null,
    fitted: {},
  };

  // ---- canonical mode ----------------------------------------------------------------------
  const cf = $('canonical-fields');
  const C = {};
  const tryCanonical = (cand, note = '') => {
    const info = orKernelError(() => k.rod(cand.lambda, cand.tp, cand.a, cand.k0k3, cand.phiE0, cand.f32));
    if (info === null) return false;
    Object.assign(state.canonical, cand);
    state.info = info;
    message(note, 'note');
    syncCanonical();
    drawCanonical();
    return true;
  };
  // slider moves: λ and tP raise a to a_Min when the bound passes it (held inside the domain)
  const slide = (key) => (v) => {
    const cand = { ...state.canonical, [key]: v };
    let note = '';
    if (key === 'lambda' || key === 'tp') {
      const am = k.aMin(cand.lambda, cand.tp);
      if (am !== null && cand.a < am) {
        cand.a = am;
        note = `a raised to a_Min(λ, tP) = ${fmt(am)} (a helix)`;
      }
    }
    tryCanonical(cand, note);
  };
  // typed numbers: taken as they are; out of the domain the message says why, the rod stays
  const commit = (key) => (s) => {
    const v = parseNum(s);
    if (v === null) {
      C[key].invalid();
      message(`${C[key].o.label}: not a finite number`, 'error');
      return;
    }
    if (!tryCanonical({ ...state.canonical, [key]: v })) C[key].invalid();
  };
  const spec = [
    ['lambda', 'λ (axial moment)', -4, 4, 0.001],
    ['tp', 'tP (twist moment)', -4, 4, 0.001],
    ['a', 'a (≥ a_Min(λ, tP))', -2, 8, 0.001],
    ['k0k3', 'K0/K3 (frame only)', 0.1, 5, 0.01],
    ['phiE0', 'φE(0) (frame only)', -3.1416, 3.1416, 0.001],
    ['periods', 'length in periods (s centred on 0)', 0.25, 10, 0.01],
  ];
  for (const [key, label, min, max, step] of spec) {
    const periods = key === 'periods';
    C[key] = new Scalar(cf, {
      id: `c-${key}`, label, min, max, step, value: state.canonical[key],
      onInput: periods ? (v) => setPeriods(v) : slide(key),
      onCommit: periods ? (s) => {
        const v = parseNum(s);
        if (v === null || !(v > 0) || v > 1000) {
          C.periods.invalid();
          message('length in periods: a number in (0, 1000]', 'error');
        } else setPeriods(v);
      } : commit(key),
    });
  }
  {
    const lab = document.createElement('label');
    lab.className = 'field';
    lab.innerHTML = 'kernels <select id="c-precision"><option value="f64">f64</option><option value="f32">f32 (as on the firmware)</option></select>';
    cf.appendChild(lab);
    $('c-precision').addEventListener('change', (ev) => tryCanonical({ ...state.canonical, f32: ev.target.value === 'f32' }));
  }
  const setPeriods = (v) => {
    state.canonical.periods = v;
    message('');
    syncCanonical();
    drawCanonical();
  };
  function syncCanonical() {
    const c = state.canonical;
    for (const key of Object.keys(C)) C[key].set(c[key]);
    $('c-precision').value = c.f32 ? 'f32' : 'f64';
    $('status').textContent = `kernels: WebAssembly (${c.f32 ? 'f32' : 'f64'})`;
    const am = state.info ? state.info.a_min : k.aMin(c.lambda, c.tp);
    if (am !== null) C.a.setRange(am, Math.max(am + 8, 6));
  }

  const dmap = new DomainMap($('domain-map'), k, (lam, tp) => {
    if (state.mode !== 'canonical') setMode('canonical');
    slide('lambda')(lam);
    slide('tp')(tp);
  });
  const smap = new SliceMap($('slice-map'), k, (lam, a) => {
    if (state.mode !== 'canonical') setMode('canonical');
    const am = k.aMin(lam, state.canonical.tp);
    const cand = { ...state.canonical, lambda: lam, a: am !== null ? Math.max(a, am) : a };
    tryCanonical(cand, am !== null && a < am ? `a raised to a_Min(λ, tP) = ${fmt(am)} (a helix)` : '');
  });

  function sRange() {
    const c = state.canonical;
    const info = state.info;
    const per = info && info.s_per !== null ? info.s_per : 2 * Math.PI; // no period: 2π units
    const len = c.periods * per;
    return [-len / 2, len / 2];
  }

  function drawCanonical() {
    if (!state.info || state.mode !== 'canonical') return;
    const c = state.canonical;
    const [s0, s1] = sRange();
    const n = Math.min(4000, Math.max(240, Math.ceil(c.periods * 180)));
    const pts = k.rodPoints(s0, s1, n);
    let size = 0;
    for (let i = 0; i < pts.length; i += 12) size = Math.max(size, Math.hypot(pts[i], pts[i + 1], pts[i + 2]));
    size = Math.max(size, 0.5);
    const radius = 0.012 * size;
    view.setRod(pts, 12, radius, $('style').value);
    if ($('show-helix').checked) view.setHelix(k.helixPoints(s0, s1, Math.ceil(n / 2)), radius * 0.45);
    else view.clear('helix');
    const m = 33;
    const nt = Math.min(600, Math.max(60, Math.ceil(c.periods * 60)));
    if ($('show-tube').checked) view.setTube(k.tubePoints(s0, s1, nt, m), nt, m);
    else view.clear('tube');
    view.setAxes(0.3 * size, $('show-axes').checked ? size : 0);
    view.show('axes', $('show-axes').checked);
    view.setMarks([], null);
    if (!state.fitted.canonical) {
      view.fit();
      state.fitted.canonical = true;
    }
    view.render();
    dmap.draw(c.lambda, c.tp, c.a);
    smap.draw(c.lambda, c.tp, c.a);
    infoCanonical();
  }

  function infoCanonical() {
    const i = state.info;
    const c = state.canonical;
    const [s0, s1] = sRange();
    const rows = [
      ['head', 'shape'],
      ['class', i.class.replace('_', ' ')],
      ['chirality {S_H, S_G, S_P}', `{${sign(i.s_h)}, ${sign(i.s_g)}, ${sign(i.s_p)}}`],
      ['closes (c_z = 0)', i.closed ? 'yes' : 'no'],
      ['ρH (core helix radius)', fmt(i.rho_h)],
      ['ρG (tube radius)', fmt(i.rho_g)],
      ['p_H (core helix pitch)', i.p_h === null ? '∞ (c_φ = 0)' : fmt(i.p_h)],
      ['p_G (winding pitch)', i.p_g === null ? 'undefined' : fmt(i.p_g)],
      ['c_φ, c_z', `${fmt(i.c_phi)}, ${fmt(i.c_z)}`],
      ['head', 'parameters'],
      ['λ, tP, a', `${fmt(i.lambda)}, ${fmt(i.tp)}, ${fmt(i.a)}`],
      ['a_Min, a_Low', `${fmt(i.a_min)}, ${fmt(i.a_low)}`],
      ['roots u1 ≤ u2 ≤ u3', `${fmt(i.u1)}, ${fmt(i.u2)}, ${fmt(i.u3)}`],
      ['m, n', `${fmt(i.m)}, ${fmt(i.n)}`],
      ['s_per (period)', i.s_per === null ? '∞' : fmt(i.s_per)],
      ['z(s_per), φ(s_per)', `${fmt(i.z_per)}, ${fmt(i.phi_per)}`],
      ['frame: K0/K3, twist', `${fmt(i.k0k3)}, ${fmt(i.twist)}`],
      ['kernels', i.precision],
      ['drawn', `s ∈ [${fmt(s0, 4)}, ${fmt(s1, 4)}] (${fmt(c.periods, 4)} periods)`],
    ];
    table(rows);
  }

  // ---- world mode (initial-value problem) -------------------------------------------------
  const wf = $('world-fields');
  const W = {};
  const tryWorld = (cand) => {
    const fr = frame(cand.tangent, cand.d1);
    if (!fr) {
      message('tangent must be non-zero and d1 not parallel to it', 'error');
      return false;
    }
    if (!(cand.length > 0)) {
      message('the length must be > 0', 'error');
      return false;
    }
    const info = orKernelError(
      () => k.world(cand.k0, cand.k3, cand.position, fr.tangent, fr.d1, cand.force, cand.moment));
    if (info === null) return false;
    Object.assign(state.world, cand);
    state.worldInfo = info;
    message('');
    for (const key of Object.keys(W)) W[key].set(state.world[key]);
    drawWorld();
    return true;
  };
  panelFields(wf, 'w', W, () => state.world, tryWorld, true, rodScalars(0.01, 2), WORLD_VECTORS);

  function drawWorldRod(L, withHandle) {
    const n = 400;
    const pts = k.worldPoints(L, n);
    let size = 0.05 * L; // the rod's extent from its base sets the drawn thickness
    for (let i = 0; i < pts.length; i += 15) size = Math.max(size, Math.hypot(pts[i] - pts[0], pts[i + 1] - pts[1], pts[i + 2] - pts[2]));
    const radius = 0.012 * size;
    view.setRod(pts, 15, radius, $('style').value);
    view.clear('helix');
    view.clear('tube');
    view.setAxes(0.25 * L, $('show-axes').checked ? L : 0);
    view.show('axes', $('show-axes').checked);
    const last = (n - 1) * 15;
    return { pts, tip: [pts[last], pts[last + 1], pts[last + 2]], tipMoment: [pts[last + 12], pts[last + 13], pts[last + 14]], radius, withHandle };
  }

  function drawWorld() {
    if (state.mode !== 'world' || !state.worldInfo) return;
    const w = state.world;
    const r = drawWorldRod(w.length, false);
    const F = w.force;
    view.setMarks(
      [{ origin: w.position, vector: F, color: 0x8e44ad, length: 0.3 * w.length }],
      null,
    );
    if (!state.fitted.world) {
      view.fit();
      state.fitted.world = true;
    }
    view.render();
    const i = state.worldInfo;
    table([
      ['head', 'canonical rod (eq. 2.15–2.17)'],
      ['λ, tP, a', i.force_free ? 'force-free (helix about M)' : `${fmt(i.lambda)}, ${fmt(i.tp)}, ${fmt(i.a)}`],
      ['μ̃ = √(K0/|F|) (m)', i.force_free ? '∞' : fmt(i.unit_length)],
      ['s* (canonical abscissa)', i.force_free ? '—' : fmt(i.s_offset)],
      ['head', 'tip (σ = L)'],
      ['position (m)', fmtv(r.tip)],
      ['moment M(L) (N·m)', fmtv(r.tipMoment)],
      ['head', 'base (σ = 0, read back)'],
      ['position (m)', fmtv(i.base.position)],
      ['force (N)', fmtv(i.base.force)],
      ['moment (N·m)', fmtv(i.base.moment)],
      ['d1', fmtv(i.base.frame[0])],
      ['tangent d3', fmtv(i.base.frame[2])],
    ]);
  }

  // ---- boundary-value mode ------------------------------------------------------------------
  const bf = $('bvp-fields');
  const B = {};
  let lastGoodTip = null;
  const tryBvp = (cand) => {
    const b = frame(cand.tangent, cand.d1);
    const t = frame(cand.tipTangent, cand.tipD1);
    if (!b || !t) {
      message('tangents must be non-zero and each d1 not parallel to its tangent', 'error');
      return false;
    }
    const info = orKernelError(() => k.bvp(cand.k0, cand.k3, cand.length,
      { position: cand.position, ...b }, { position: cand.tip, ...t }, cand.pinned),
    ' (the last solved rod is kept)');
    if (info === null) return false;
    Object.assign(state.bvp, cand);
    state.bvpInfo = info;
    lastGoodTip = [...cand.tip];
    message(info.bvp.stable === false ? 'solved; this equilibrium is unstable (conjugate point)' : '', 'note');
    for (const key of Object.keys(B)) if (key !== 'pinned') B[key].set(state.bvp[key]);
    drawBvp();
    return true;
  };
  panelFields(bf, 'b', B, () => state.bvp, tryBvp, false, rodScalars(0.05, 1), BVP_VECTORS);
  {
    const lab = document.createElement('label');
    lab.innerHTML = '<input type="checkbox" id="b-pinned"> pinned tip (free to turn, zero tip moment)';
    bf.appendChild(lab);
    $('b-pinned').addEventListener('change', (ev) => tryBvp({ ...state.bvp, pinned: ev.target.checked }));
  }
  let dragTarget = null;
  let dragQueued = false;
  view.onDrag = (p) => {
    if (state.mode !== 'bvp') return;
    dragTarget = p.map((x) => +x.toFixed(4)); // 0.1 mm: readable fields
    if (dragQueued) return;
    dragQueued = true;
    requestAnimationFrame(() => {
      dragQueued = false;
      if (dragTarget) tryBvp({ ...state.bvp, tip: dragTarget });
    });
  };
  view.onDragEnd = () => {
    dragTarget = null;
    if (lastGoodTip) drawBvp();
  };

  function drawBvp() {
    if (state.mode !== 'bvp' || !state.bvpInfo) return;
    const b = state.bvp;
    const r = drawWorldRod(b.length, true);
    const s = state.bvpInfo.bvp;
    view.setMarks(
      [{ origin: b.position, vector: s.base_force, color: 0x8e44ad, length: 0.3 * b.length }],
      lastGoodTip,
      0.025 * b.length,
    );
    if (!state.fitted.bvp) {
      view.fit();
      state.fitted.bvp = true;
    }
    view.render();
    const w = state.bvpInfo.world;
    table([
      ['head', 'solution (damped Newton, warm starts)'],
      ['residual', fmt(s.residual, 3)],
      ['iterations, rods built', `${s.iterations}, ${s.evaluations}`],
      ['warm start', s.warm ? 'yes' : 'no (from no guess)'],
      ['stable (no conjugate point)', s.stable === null ? '—' : s.stable ? 'yes' : 'no'],
      ['head', 'loads'],
      ['base force (N)', fmtv(s.base_force)],
      ['base moment (N·m)', fmtv(s.base_moment)],
      ['tip moment (N·m)', fmtv(s.tip_moment)],
      ['head', 'canonical rod'],
      ['λ, tP, a', w.force_free ? 'force-free' : `${fmt(w.lambda)}, ${fmt(w.tp)}, ${fmt(w.a)}`],
      ['μ̃ (m)', w.force_free ? '∞' : fmt(w.unit_length)],
      ['tip reached (m)', fmtv(r.tip)],
    ]);
  }

  // ---- shared ---------------------------------------------------------------------------------
  function table(rows) {
    const t = $('info');
    t.innerHTML = '';
    for (const [k0, v] of rows) {
      const tr = document.createElement('tr');
      if (k0 === 'head') {
        tr.className = 'head';
        const td = document.createElement('td');
        td.colSpan = 2;
        td.textContent = v;
        tr.appendChild(td);
      } else {
        for (const x of [k0, v]) {
          const td = document.createElement('td');
          td.textContent = x;
          tr.appendChild(td);
        }
      }
      t.appendChild(tr);
    }
  }

  function redraw() {
    if (state.mode === 'canonical') drawCanonical();
    else if (state.mode === 'world') drawWorld();
    else drawBvp();
  }

  function setMode(mode) {
    state.mode = mode;
    for (const b of document.querySelectorAll('#modes button')) b.setAttribute('aria-selected', String(b.dataset.mode === mode));
    for (const s of document.querySelectorAll('section.mode')) s.hidden = s.dataset.mode !== mode;
    $('maps').hidden = mode !== 'canonical';
    for (const id of ['show-helix', 'show-tube']) $(id).parentElement.hidden = mode !== 'canonical';
    message('');
    if (mode === 'world' && !state.worldInfo) tryWorld({ ...state.world });
    else if (mode === 'bvp' && !state.bvpInfo) tryBvp({ ...state.bvp });
    else redraw();
  }
  for (const b of document.querySelectorAll('#modes button')) b.addEventListener('click', () => setMode(b.dataset.mode));
  for (const id of ['style', 'show-helix', 'show-tube', 'show-axes']) $(id).addEventListener('change', redraw);
  $('fit').addEventListener('click', () => view.fit());

  if (!tryCanonical({ ...state.canonical })) throw new Error('the default rod was refused');

  Object.assign(window.elastica, {
    kernels: k,
    position: (lambda, tp, a, s) => k.position(lambda, tp, a, s),
    positionF32: (lambda, tp, a, s) => k.positionF32(lambda, tp, a, s),
    setMode,
    fit: () => view.fit(),
    pixelStats: () => view.pixelStats(),
    handleScreen: () => (view.handle ? view.screenOf(view.handle.position.toArray()) : null),
    state: () => JSON.parse(JSON.stringify({ mode: state.mode, canonical: state.canonical, info: state.info, world: state.world, bvp: state.bvp, bvpInfo: state.bvpInfo })),
    ready: true,
  });
}

main().catch((err) => {
  message(`the explorer failed to start: ${err.message}`, 'error');
  $('status').textContent = 'failed';
  console.error(err);
});
