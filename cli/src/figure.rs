//! `elastica figure NAME --out FILE.svg`: the figures of the paper redrawn from the kernels'
//! own numbers (issue 6). Every figure is an SVG written with `plotters` (same setup as
//! `report/plot.rs`: SVG backend, sans-serif text, no font files).
//!
//! NAME is one of
//! - `domain`: a_Min(λ, tP) against λ for a few tP (incl. tP = λ, Fig. 2) with a_Low dashed;
//! - `helix-maps`: helix radius ρ0 and pitch p_z over (λ, tP) (Fig. 4);
//! - `p-h`: p_H(a) on the four envelope branches for ρH = 1.2, ρG = 0.5 (Fig. 9);
//! - `chirality`: the class {S_H, S_G, S_P} over (λ, a) at tP = 0.5 (Fig. 8 style);
//! - `rod`: one rod, its core helix and tube circles in isometric projection (Fig. 6 style).
//!
//! All quantities are dimensionless: lengths in units of μ̃ = √(K0/F) (eq. 2.21).
use std::path::Path;
use std::process::ExitCode;

use elastica::Rod;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::{DashedPathElement, Drawable, PointCollection};
use plotters::prelude::*;

type Res = Result<(), String>;
/// A figure's drawing area (the whole SVG, or one panel of it).
type Area<'b> = DrawingArea<SVGBackend<'b>, Shift>;
/// A point of the SVG, in pixels.
type Px = (i32, i32);
/// A chart with linear axes on an SVG.
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The figures `elastica figure` draws.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Name {
    /// a_Min(λ, tP) against λ for a few tP, a_Low dashed (Fig. 2)
    #[value(name = "domain")]
    Domain,
    /// Helix radius ρ0 and pitch p_z over (λ, tP) (Fig. 4)
    #[value(name = "helix-maps")]
    HelixMaps,
    /// p_H(a) on the four envelope branches (Fig. 9)
    #[value(name = "p-h")]
    PH,
    /// The class {S_H, S_G, S_P} over (λ, a) at tP = 0.5 (Fig. 8 style)
    #[value(name = "chirality")]
    Chirality,
    /// One rod, its core helix and tube circles in isometric projection (Fig. 6 style)
    #[value(name = "rod")]
    Rod,
}

/// `elastica figure NAME --out FILE.svg`
#[derive(clap::Args, Clone, Debug, PartialEq)]
#[command(args_override_self = true)]
pub struct Args {
    /// The figure
    #[arg(value_name = "NAME", value_enum)]
    name: Name,
    /// The SVG file to write
    #[arg(long, value_name = "FILE.svg")]
    out: std::path::PathBuf,
}

fn e<E: std::fmt::Debug>(x: E) -> String {
    format!("plot: {x:?}")
}

/// Run the subcommand.
pub fn run(a: &Args) -> ExitCode {
    let path = a.out.as_path();
    let r = match a.name {
        Name::Domain => domain(path),
        Name::HelixMaps => helix_maps(path),
        Name::PH => p_h(path),
        Name::Chirality => chirality(path),
        Name::Rod => rod(path),
    };
    let name = clap::ValueEnum::to_possible_value(&a.name)
        .map_or_else(|| format!("{:?}", a.name), |v| v.get_name().to_string());
    match r {
        Ok(()) => {
            eprintln!("figure {name}: wrote {}", path.display());
            ExitCode::SUCCESS
        }
        Err(m) => {
            eprintln!("figure {name}: {m}");
            ExitCode::FAILURE
        }
    }
}

/// Ten well-separated colours (the matplotlib "tab10" palette).
const TAB: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(23, 190, 207),
];
const BLACK_: RGBColor = RGBColor(40, 40, 40);

fn lerp(stops: &[u32], t: f64) -> RGBColor {
    let rgb = |c: u32| [16, 8, 0].map(|k| f64::from((c >> k) & 0xff));
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let last = (stops.len() - 1) as f64;
    for (i, w) in stops.windows(2).enumerate() {
        let (t0, a) = (i as f64 / last, rgb(w[0]));
        let (t1, b) = ((i + 1) as f64 / last, rgb(w[1]));
        if t <= t1 {
            let u = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
            let f = |i: usize| (a[i] + u * (b[i] - a[i])).round() as u8;
            return RGBColor(f(0), f(1), f(2));
        }
    }
    let l = rgb(stops[stops.len() - 1]);
    RGBColor(l[0] as u8, l[1] as u8, l[2] as u8)
}

/// Sequential map (viridis), t ∈ [0, 1].
fn viridis(t: f64) -> RGBColor {
    lerp(
        &[0x440154, 0x414487, 0x2a788e, 0x22a884, 0x7ad151, 0xfde725],
        t,
    )
}

/// Diverging map blue – white – red (RdBu), t ∈ [0, 1] (0.5 = white).
fn diverging(t: f64) -> RGBColor {
    lerp(&[0x053061, 0x4393c3, 0xf7f7f7, 0xd6604d, 0x67001f], t)
}

/// A white SVG canvas of `size` pixels at `path`.
fn canvas(path: &Path, size: (u32, u32)) -> Result<Area<'_>, String> {
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(e)?;
    Ok(root)
}

/// The chart of a single-panel figure: caption at `font` pt, 20 px margin, axis label areas of
/// 60 px (x) and 80 px (y).
fn chart<'a, 'b>(
    root: &'a Area<'b>,
    caption: impl AsRef<str>,
    font: i32,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
) -> Result<Chart<'a, 'b>, String> {
    ChartBuilder::on(root)
        .caption(caption, ("sans-serif", font))
        .margin(20)
        .x_label_area_size(60)
        .y_label_area_size(80)
        .build_cartesian_2d(x, y)
        .map_err(e)
}

/// Axis titles at `desc` pt and tick labels at `tick` pt; `grid` is `Mesh::Full` (light lines),
/// `Mesh::Off` (none) or `Mesh::White` (drawn white).
fn axes(
    chart: &mut Chart,
    x_desc: &str,
    y_desc: &str,
    (desc, tick): (i32, i32),
    grid: Mesh,
) -> Res {
    let mut m = chart.configure_mesh();
    m.x_desc(x_desc)
        .y_desc(y_desc)
        .axis_desc_style(("sans-serif", desc))
        .label_style(("sans-serif", tick));
    match grid {
        Mesh::Full => {}
        Mesh::Off => {
            m.disable_mesh();
        }
        Mesh::White => {
            m.light_line_style(WHITE);
        }
    }
    m.draw().map_err(e)
}

/// The grid behind a chart (see [`axes`]).
#[derive(Clone, Copy)]
enum Mesh {
    Full,
    Off,
    White,
}

/// The legend box at `pos`, labels at `font` pt on white of opacity `bg`, framed in black.
fn legend<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    pos: SeriesLabelPosition,
    font: i32,
    bg: f64,
) -> Res {
    chart
        .configure_series_labels()
        .position(pos)
        .label_font(("sans-serif", font))
        .background_style(WHITE.mix(bg))
        .border_style(BLACK_)
        .draw()
        .map_err(e)
}

/// Draws `elements` (the segments of one curve) as one series whose legend entry is `label`
/// with the sample `key`; draws nothing, and lists nothing, when there are no elements.
fn curve<'a, 'b, E, K>(
    chart: &mut Chart<'a, 'b>,
    elements: impl IntoIterator<Item = E>,
    label: impl Into<String>,
    key: impl Fn(Px) -> K + 'a,
) -> Res
where
    E: Drawable<SVGBackend<'b>>,
    for<'c> &'c E: PointCollection<'c, (f64, f64)>,
    K: IntoDynElement<'a, SVGBackend<'b>, Px>,
{
    let mut it = elements.into_iter().peekable();
    if it.peek().is_some() {
        chart.draw_series(it).map_err(e)?.label(label).legend(key);
    }
    Ok(())
}

/// A legend entry with nothing drawn in the chart.
fn key_only<'a, 'b, K: IntoDynElement<'a, SVGBackend<'b>, Px>>(
    chart: &mut Chart<'a, 'b>,
    label: impl Into<String>,
    key: impl Fn(Px) -> K + 'a,
) -> Res {
    chart
        .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
        .map_err(e)?
        .label(label)
        .legend(key);
    Ok(())
}

/// Legend sample of a line: 24 px of `style`.
fn line_key(style: ShapeStyle) -> impl Fn(Px) -> PathElement<Px> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], style)
}

/// Legend sample of a dashed line: 24 px of `style`, dashes of `dash` px 4 px apart.
fn dashed_key(
    dash: i32,
    style: ShapeStyle,
) -> impl Fn(Px) -> DashedPathElement<std::vec::IntoIter<Px>, i32> {
    move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 24, y)], dash, 4, style)
}

/// Legend sample of a colour: a filled box `w` px wide and `2 h` px high.
fn box_key(w: i32, h: i32, c: RGBColor) -> impl Fn(Px) -> Rectangle<Px> {
    move |(x, y)| Rectangle::new([(x, y - h), (x + w, y + h)], c.filled())
}

/// Ends the line being built: keeps it in `segs` if it has two points or more.
fn flush(segs: &mut Vec<Vec<(f64, f64)>>, cur: &mut Vec<(f64, f64)>) {
    if cur.len() > 1 {
        segs.push(std::mem::take(cur));
    }
    cur.clear();
}

/// Contiguous runs of finite points (a `None` breaks the line).
fn runs(pts: &[(f64, Option<f64>)]) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![];
    let mut cur: Vec<(f64, f64)> = vec![];
    for &(x, y) in pts {
        match y {
            Some(y) if y.is_finite() => cur.push((x, y)),
            _ => flush(&mut out, &mut cur),
        }
    }
    flush(&mut out, &mut cur);
    out
}

fn lin(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> + Clone {
    (0..n).map(move |i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
}

// ---------------------------------------------------------------------------------------------
// (1) domain: a_Min(λ, tP) and a_Low (eq. 3.6–3.8, Fig. 2)

fn domain(path: &Path) -> Res {
    let (l0, l1, n) = (-4.0, 4.0, 1601);
    // tP = λ (Fig. 2) is the first curve; then fixed tP.
    let cases: [(&str, Option<f64>); 4] = [
        ("tP = λ (Fig. 2)", None),
        ("tP = 0", Some(0.0)),
        ("tP = 1", Some(1.0)),
        ("tP = −2", Some(-2.0)),
    ];
    let tp_of = |c: Option<f64>, l: f64| c.unwrap_or(l);
    let mut curves = vec![];
    for &(_, c) in &cases {
        let amin: Vec<(f64, Option<f64>)> = lin(l0, l1, n)
            .map(|l| (l, elastica::a_min(l, tp_of(c, l)).ok()))
            .collect();
        let alow: Vec<(f64, Option<f64>)> = lin(l0, l1, n)
            .map(|l| (l, elastica::a_low(l, tp_of(c, l)).ok()))
            .collect();
        curves.push((amin, alow));
    }
    let (y0, y1) = (-3.5, 5.0);
    let root = canvas(path, (1200, 800))?;
    let mut chart = chart(
        &root,
        "Domain of definition a ≥ a_Min(λ, tP) (solid) and a_Low(λ, tP) (dashed), eq. 3.6–3.8",
        24,
        l0..l1,
        y0..y1,
    )?;
    axes(
        &mut chart,
        "λ  (dimensionless axial moment, eq. 2.21)",
        "a  (dimensionless, eq. 2.21)",
        (20, 16),
        Mesh::Full,
    )?;
    let clip = |v: Vec<(f64, f64)>| -> Vec<(f64, f64)> {
        v.into_iter().map(|(x, y)| (x, y.clamp(y0, y1))).collect()
    };
    for (i, ((amin, alow), &(label, _))) in curves.iter().zip(&cases).enumerate() {
        let solid = TAB[i].stroke_width(if i == 0 { 4 } else { 2 });
        let dashed = TAB[i].stroke_width(2);
        curve(
            &mut chart,
            runs(amin)
                .into_iter()
                .flat_map(|r| LineSeries::new(clip(r), solid)),
            format!("a_Min, {label}"),
            line_key(solid),
        )?;
        curve(
            &mut chart,
            runs(alow)
                .into_iter()
                .flat_map(|r| DashedLineSeries::new(clip(r), 8, 5, dashed)),
            format!("a_Low, {label}"),
            dashed_key(6, dashed),
        )?;
    }
    legend(&mut chart, SeriesLabelPosition::UpperRight, 16, 0.9)?;
    root.present().map_err(e)
}

// ---------------------------------------------------------------------------------------------
// (2) helix-maps: ρ0(λ, tP) and p_z(λ, tP) of the helix at a = a_Min (Table II, Fig. 4)

/// One heat map with a colour bar in `area`.
fn heat_map(
    area: &Area,
    title: &str,
    bar_desc: &str,
    cells: &[(f64, f64, Option<f64>)],
    half: f64,
    range: (f64, f64),
    color: &dyn Fn(f64) -> RGBColor,
    note: &str,
) -> Res {
    let (w, _) = area.dim_in_pixel();
    let (map, bar) = area.split_horizontally(w - 150);
    let (vmin, vmax) = range;
    let t = |v: f64| (v - vmin) / (vmax - vmin);
    let mut chart = ChartBuilder::on(&map)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(55)
        .y_label_area_size(65)
        .build_cartesian_2d(-3.0..3.0, -3.0..3.0)
        .map_err(e)?;
    axes(
        &mut chart,
        "λ  (dimensionless axial moment)",
        "tP  (dimensionless twist moment)",
        (18, 15),
        Mesh::Off,
    )?;
    let grey = RGBColor(190, 190, 190);
    chart
        .draw_series(cells.iter().map(|&(x, y, v)| {
            let c = v.map_or(grey, |v| color(t(v)));
            Rectangle::new([(x - half, y - half), (x + half, y + half)], c.filled())
        }))
        .map_err(e)?;
    // tP = λ (Fig. 2 line) for orientation
    let thin = BLACK_.stroke_width(1);
    curve(
        &mut chart,
        DashedLineSeries::new(vec![(-3.0, -3.0), (3.0, 3.0)], 6, 5, thin),
        "tP = λ",
        dashed_key(6, thin),
    )?;
    if !note.is_empty() {
        key_only(&mut chart, note, box_key(16, 6, grey))?;
    }
    legend(&mut chart, SeriesLabelPosition::UpperLeft, 15, 0.85)?;
    let mut cb = ChartBuilder::on(&bar)
        .margin_top(50)
        .margin_bottom(70)
        .margin_right(10)
        .y_label_area_size(0)
        .right_y_label_area_size(80)
        .build_cartesian_2d(0.0..1.0, vmin..vmax)
        .map_err(e)?;
    cb.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(bar_desc)
        .axis_desc_style(("sans-serif", 18))
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(e)?;
    let nb = 100;
    let dv = (vmax - vmin) / nb as f64;
    cb.draw_series((0..nb).map(|i| {
        let v = vmin + dv * i as f64;
        Rectangle::new([(0.0, v), (1.0, v + dv)], color(t(v + dv / 2.0)).filled())
    }))
    .map_err(e)?;
    Ok(())
}

fn helix_maps(path: &Path) -> Res {
    let n = 81;
    let h = 6.0 / (n - 1) as f64;
    let mut rho = vec![];
    let mut pz = vec![];
    for l in lin(-3.0, 3.0, n) {
        for t in lin(-3.0, 3.0, n) {
            match elastica::helix_of(l, t) {
                Ok((_, r, p)) => {
                    rho.push((l, t, Some(r)));
                    pz.push((l, t, p));
                }
                Err(_) => {
                    rho.push((l, t, None));
                    pz.push((l, t, None));
                }
            }
        }
    }
    let rmax = rho.iter().filter_map(|c| c.2).fold(0.0, f64::max);
    let pcap = 10.0;
    let pz_clip: Vec<_> = pz
        .iter()
        .map(|&(l, t, p)| (l, t, p.map(|p| p.clamp(-pcap, pcap))))
        .collect();
    let root = canvas(path, (1800, 820))?

        .titled(
            "Helices on the domain bound a = a_Min(λ, tP) (Table II, Fig. 4): radius ρ0 and pitch p_z",
            ("sans-serif", 26),
        )
        .map_err(e)?;
    let (left, right) = root.split_horizontally(900);
    heat_map(
        &left,
        "radius ρ0(λ, tP)",
        "ρ0  (units of √(K0/F))",
        &rho,
        h / 2.0,
        (0.0, rmax),
        &viridis,
        "",
    )?;
    heat_map(
        &right,
        "pitch p_z(λ, tP) (clipped to ±10)",
        "p_z  (units of √(K0/F))",
        &pz_clip,
        h / 2.0,
        (-pcap, pcap),
        &diverging,
        "p_z infinite (λρ0² + 2tP − aλ = 0)",
    )?;
    root.present().map_err(e)
}

// ---------------------------------------------------------------------------------------------
// (3) p-h: the core-helix pitch p_H(a) on the four envelope branches (eq. 5.20–5.25, Fig. 9)

fn p_h(path: &Path) -> Res {
    let (rh, rg) = (1.2, 0.5);
    let (a0, a1, n) = (0.89, 2.49, 2001);
    let ycap = 50.0;
    let c_phi = |a: f64, k: u8| {
        Rod::from_envelope(rh, rg, a, k)
            .ok()
            .map(|r| r.core_helix().c_phi)
    };
    let mut branches = vec![];
    let mut asym = vec![];
    for k in 1..=4u8 {
        let pts: Vec<(f64, Option<f64>, Option<f64>)> = lin(a0, a1, n)
            .map(|a| {
                let p = elastica::envelope_p_h(rh, rg, a, k).ok().flatten();
                (a, p, c_phi(a, k))
            })
            .collect();
        // asymptotes: sign changes of c_φ between neighbouring samples, refined by bisection
        for w in pts.windows(2) {
            if let (Some(c0), Some(c1)) = (w[0].2, w[1].2) {
                if (c0 < 0.0) != (c1 < 0.0) || c1 == 0.0 {
                    if let Ok(a) = elastica::envelope_asymptote(rh, rg, k, w[0].0, w[1].0) {
                        asym.push((k, a));
                    }
                }
            }
        }
        // lines: break at absent points, at the asymptotes, and where |p_H| > ycap (the point
        // just past the cap is kept, clamped to the edge, so the curve reaches the frame)
        let mut segs: Vec<Vec<(f64, f64)>> = vec![];
        let mut cur: Vec<(f64, f64)> = vec![];
        let mut prev: Option<(f64, f64, f64)> = None; // (a, p, c_phi)
        for &(a, p, c) in &pts {
            match (p, c) {
                (Some(p), Some(c)) if p.is_finite() => {
                    let crossed = prev.is_some_and(|(_, _, c0)| (c0 < 0.0) != (c < 0.0));
                    if crossed {
                        flush(&mut segs, &mut cur);
                    }
                    let inside = p.abs() <= ycap;
                    let prev_inside = prev.is_some_and(|(_, p0, _)| p0.abs() <= ycap);
                    if inside {
                        if !prev_inside && !crossed {
                            if let Some((a0, p0, _)) = prev {
                                cur.push((a0, p0.clamp(-ycap, ycap)));
                            }
                        }
                        cur.push((a, p));
                    } else if prev_inside && !crossed {
                        cur.push((a, p.clamp(-ycap, ycap)));
                        flush(&mut segs, &mut cur);
                    }
                    prev = Some((a, p, c));
                }
                _ => {
                    flush(&mut segs, &mut cur);
                    prev = None;
                }
            }
        }
        flush(&mut segs, &mut cur);
        branches.push(segs);
    }
    let root = canvas(path, (1200, 800))?;
    let mut chart = chart(
        &root,
        format!("Core-helix pitch p_H(a) on the envelope branches k = 1..4, ρH = {rh}, ρG = {rg} (Fig. 9)"),
        24,
        a0..a1,
        -ycap..ycap,
    )?;
    axes(
        &mut chart,
        "a  (dimensionless, eq. 2.21)",
        "p_H  (units of √(K0/F); clipped to ±50)",
        (20, 16),
        Mesh::Full,
    )?;
    for (i, segs) in branches.iter().enumerate() {
        let style = TAB[i].stroke_width(if i < 2 { 3 } else { 2 });
        curve(
            &mut chart,
            segs.iter().flat_map(|s| LineSeries::new(s.clone(), style)),
            format!("branch k = {}", i + 1),
            line_key(style),
        )?;
        if segs.is_empty() {
            eprintln!("figure p-h: branch k = {} absent on [{a0}, {a1}]", i + 1);
        }
    }
    // branches sharing one asymptote get one line and one label
    let mut merged: Vec<(String, f64)> = vec![];
    for &(k, a) in &asym {
        match merged
            .iter_mut()
            .find(|m| (m.1 - a).abs() <= 1e-12 * a.abs())
        {
            Some(m) => m.0.push_str(&format!(", {k}")),
            None => merged.push((format!("{k}"), a)),
        }
    }
    let thin = BLACK_.stroke_width(1);
    for (ks, a) in merged {
        let lab = format!("asymptote c_φ = 0, k = {ks}: a = {a:.12}");
        eprintln!("figure p-h: {lab}");
        curve(
            &mut chart,
            DashedLineSeries::new(vec![(a, -ycap), (a, ycap)], 8, 6, thin),
            lab,
            dashed_key(6, thin),
        )?;
    }
    legend(&mut chart, SeriesLabelPosition::UpperLeft, 16, 0.9)?;
    root.present().map_err(e)
}

// ---------------------------------------------------------------------------------------------
// (4) chirality: {S_H, S_G, S_P} over (λ, a) at tP = 0.5 (Sec. V A 4, Fig. 8 style)

fn sign_str(s: i8) -> &'static str {
    match s {
        1 => "+",
        -1 => "−",
        _ => "0",
    }
}

fn chirality(path: &Path) -> Res {
    let tp = 0.5;
    let (l0, l1, nl) = (-3.0, 3.0, 121);
    let (a0, a1, na) = (-4.5, 6.0, 126);
    let (hl, ha) = (
        (l1 - l0) / (nl - 1) as f64 / 2.0,
        (a1 - a0) / (na - 1) as f64 / 2.0,
    );
    let classes: [((i8, i8), RGBColor); 4] = [
        ((1, 1), RGBColor(214, 39, 40)),
        ((1, -1), RGBColor(255, 160, 90)),
        ((-1, 1), RGBColor(31, 119, 180)),
        ((-1, -1), RGBColor(140, 200, 240)),
    ];
    let frontier = RGBColor(120, 120, 120);
    let outside = RGBColor(235, 235, 235);
    let mut cells = vec![];
    let mut s_p = 0i8;
    for l in lin(l0, l1, nl) {
        for a in lin(a0, a1, na) {
            let c = match Rod::new(l, tp, a) {
                Ok(r) => {
                    let ch = r.chirality();
                    s_p = ch.s_p;
                    classes
                        .iter()
                        .find(|(k, _)| *k == (ch.s_h, ch.s_g))
                        .map_or(frontier, |x| x.1)
                }
                Err(_) => outside,
            };
            cells.push((l, a, c));
        }
    }
    let amin: Vec<(f64, Option<f64>)> = lin(l0, l1, 601)
        .map(|l| (l, elastica::a_min(l, tp).ok()))
        .collect();
    let root = canvas(path, (1300, 850))?;
    let mut chart = chart(
        &root,
        format!("Chirality classes {{S_H, S_G, S_P}} over (λ, a) at tP = {tp} (Sec. V A 4, Fig. 8 style)"),
        24,
        l0..l1,
        a0..a1,
    )?;
    axes(
        &mut chart,
        "λ  (dimensionless axial moment)",
        "a  (dimensionless, eq. 2.21)",
        (20, 16),
        Mesh::Off,
    )?;
    chart
        .draw_series(
            cells
                .iter()
                .map(|&(l, a, c)| Rectangle::new([(l - hl, a - ha), (l + hl, a + ha)], c.filled())),
        )
        .map_err(e)?;
    for r in runs(&amin) {
        chart
            .draw_series(LineSeries::new(r, BLACK_.stroke_width(2)))
            .map_err(e)?;
    }
    for &((sh, sg), c) in &classes {
        let label = format!(
            "{{S_H, S_G, S_P}} = {{{}, {}, {}}}",
            sign_str(sh),
            sign_str(sg),
            sign_str(s_p)
        );
        key_only(&mut chart, label, box_key(18, 7, c))?;
    }
    let frontier_label = "S_H or S_G = 0 (frontier, helix, or undefined)";
    key_only(&mut chart, frontier_label, box_key(18, 7, frontier))?;
    let outside_label = "outside the domain (a < a_Min)";
    key_only(&mut chart, outside_label, box_key(18, 7, outside))?;
    let helices = "a = a_Min(λ, tP) (helices)";
    key_only(&mut chart, helices, line_key(BLACK_.stroke_width(2)))?;
    legend(&mut chart, SeriesLabelPosition::LowerRight, 16, 0.9)?;
    root.present().map_err(e)
}

// ---------------------------------------------------------------------------------------------
// (5) rod: one rod with its core helix (eq. 5.2) and tube (eq. 5.9), isometric projection

/// Isometric projection, z up: u = (x − y)/√2, v = (2z − x − y)/√6.
fn iso(p: [f64; 3]) -> (f64, f64) {
    let [x, y, z] = p;
    (
        (x - y) / std::f64::consts::SQRT_2,
        (2.0 * z - x - y) / 6f64.sqrt(),
    )
}

fn rod(path: &Path) -> Res {
    let (lambda, tp, a) = (0.3, 0.2, 1.5);
    let periods = 3.0;
    let r = Rod::new(lambda, tp, a).map_err(e)?;
    let c = r.constants();
    let s_per = c.s_per.ok_or("rod: infinite period")?;
    let s_end = periods * s_per;
    let h = r.core_helix();
    let ch = r.chirality();
    let trajectory: Vec<(f64, f64)> = lin(0.0, s_end, 1500)
        .filter_map(|s| r.position(s).ok().map(iso))
        .collect();
    let core: Vec<(f64, f64)> = lin(0.0, s_end, 600).map(|s| iso(h.point(s))).collect();
    let n_circ = 10;
    let circles: Vec<Vec<(f64, f64)>> = lin(0.0, s_end, n_circ)
        .map(|s| {
            lin(0.0, std::f64::consts::TAU, 73)
                .filter_map(|al| h.tube_point(s, al).map(iso))
                .collect()
        })
        .collect();
    // Frame: equal scale on both axes.
    let all = trajectory
        .iter()
        .chain(&core)
        .chain(circles.iter().flatten());
    let (mut u0, mut u1, mut v0, mut v1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(u, v) in all {
        u0 = u0.min(u);
        u1 = u1.max(u);
        v0 = v0.min(v);
        v1 = v1.max(v);
    }
    let (pw, ph) = (1000.0 - 40.0 - 80.0, 1000.0 - 40.0 - 60.0 - 40.0); // plotting area px
    let span = ((u1 - u0) / pw).max((v1 - v0) / ph) * 1.08;
    let (uc, vc) = ((u0 + u1) / 2.0, (v0 + v1) / 2.0);
    let (u0, u1) = (uc - span * pw / 2.0, uc + span * pw / 2.0);
    let (v0, v1) = (vc - span * ph / 2.0, vc + span * ph / 2.0);
    let root = canvas(path, (1000, 1000))?;
    let mut chart = chart(
        &root,
        format!(
            "Rod (λ, tP, a) = ({lambda}, {tp}, {a}), 3 periods: core helix and tube (Fig. 6 style); class {{{}, {}, {}}}",
            sign_str(ch.s_h),
            sign_str(ch.s_g),
            sign_str(ch.s_p)
        ),
        20,
        u0..u1,
        v0..v1,
    )?;
    axes(
        &mut chart,
        "isometric u = (x − y)/√2  (units of √(K0/F))",
        "isometric v = (2z − x − y)/√6  (units of √(K0/F))",
        (18, 15),
        Mesh::White,
    )?;
    let tube = RGBColor(170, 170, 170).stroke_width(1);
    curve(
        &mut chart,
        circles
            .iter()
            .flat_map(|cc| LineSeries::new(cc.clone(), tube)),
        format!("tube circles, radius ρG = {:.4} (eq. 5.9)", h.rho_g),
        line_key(tube),
    )?;
    let rod_style = TAB[0].stroke_width(3);
    curve(
        &mut chart,
        LineSeries::new(trajectory, rod_style),
        "rod r(s), s ∈ [0, 3 s_per]",
        line_key(rod_style),
    )?;
    let helix_style = TAB[1].stroke_width(3);
    let p_h = h.p_h.map_or("∞".to_string(), |p| format!("{p:.4}"));
    curve(
        &mut chart,
        DashedLineSeries::new(core, 10, 6, helix_style),
        format!(
            "core helix r_H(s_H), ρH = {:.4}, p_H = {p_h} (eq. 5.2)",
            h.rho_h
        ),
        dashed_key(8, helix_style),
    )?;
    // axis triad at the lower-left corner
    let len = span * 90.0;
    let o = (u0 + span * 110.0, v0 + span * 70.0);
    for (name, d) in [
        ("x", [1.0, 0.0, 0.0]),
        ("y", [0.0, 1.0, 0.0]),
        ("z", [0.0, 0.0, 1.0]),
    ] {
        let (du, dv) = iso(d);
        let tip = (o.0 + du * len, o.1 + dv * len);
        chart
            .draw_series(LineSeries::new(vec![o, tip], BLACK_.stroke_width(2)))
            .map_err(e)?;
        chart
            .draw_series(std::iter::once(Text::new(
                name.to_string(),
                (tip.0 + span * 5.0, tip.1 + span * 12.0),
                ("sans-serif", 18).into_font(),
            )))
            .map_err(e)?;
    }
    legend(&mut chart, SeriesLabelPosition::UpperLeft, 15, 0.9)?;
    root.present().map_err(e)
}
