//! A small SVG line plot for the time response (the analyses' plots cover the rest).

use std::fmt::Write;

/// "Nice" tick positions covering `[lo, hi]`, about `n` of them.
pub fn ticks(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        return vec![lo];
    }
    let raw = (hi - lo) / n.max(1) as f64;
    let p = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * p);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

fn label(v: f64, step: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let digits = if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()) as usize
            + usize::from((step / 10f64.powf(step.log10().floor()) - 2.5).abs() < 1e-9)
    };
    format!("{v:.digits$}")
}

/// One curve.
pub struct Series<'a> {
    /// Legend text.
    pub name: &'a str,
    /// Colour (CSS).
    pub color: &'a str,
    /// y values, one per x.
    pub y: &'a [f64],
}

/// A line plot of `series` against `x`, 960×440, with axes, grid, labels and a legend.
pub fn line_plot(
    title: &str,
    x_label: &str,
    y_label: &str,
    x: &[f64],
    series: &[Series<'_>],
) -> String {
    let (w, h) = (960.0, 440.0);
    // The legend sits in a row between the title and the plot area, never over the data.
    let (left, right, top, bottom) = (90.0, 30.0, 72.0, 60.0);
    let (pw, ph) = (w - left - right, h - top - bottom);
    let (x0, x1) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(*v), b.max(*v))
        });
    let (mut y0, mut y1) = series
        .iter()
        .flat_map(|s| s.y.iter())
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(*v), b.max(*v))
        });
    if !(y0.is_finite() && y1.is_finite()) || y1 - y0 <= 0.0 {
        let m = if y0.is_finite() {
            y0.abs().max(1.0)
        } else {
            1.0
        };
        y0 = if y0.is_finite() { y0 - m } else { -1.0 };
        y1 = y0 + 2.0 * m;
    } else {
        let pad = 0.05 * (y1 - y0);
        y0 -= pad;
        y1 += pad;
    }
    let (x0, x1) = if x1 > x0 { (x0, x1) } else { (x0, x0 + 1.0) };
    let sx = |v: f64| left + (v - x0) / (x1 - x0) * pw;
    let sy = |v: f64| top + (y1 - v) / (y1 - y0) * ph;
    let mut s = String::new();
    let _ = write!(
        s,
        r##"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif">"##
    );
    let _ = write!(s, r##"<rect width="{w}" height="{h}" fill="#ffffff"/>"##);
    let _ = write!(
        s,
        r##"<text x="{}" y="30" text-anchor="middle" font-size="22">{}</text>"##,
        w / 2.0,
        esc(title)
    );
    let xt = ticks(x0, x1, 8);
    let xstep = if xt.len() > 1 { xt[1] - xt[0] } else { 1.0 };
    for t in &xt {
        let px = sx(*t);
        let _ = write!(
            s,
            r##"<line x1="{px:.1}" y1="{top}" x2="{px:.1}" y2="{}" stroke="#ebebeb"/><text x="{px:.1}" y="{}" text-anchor="middle" font-size="14">{}</text>"##,
            top + ph,
            top + ph + 20.0,
            label(*t, xstep)
        );
    }
    let yt = ticks(y0, y1, 6);
    let ystep = if yt.len() > 1 { yt[1] - yt[0] } else { 1.0 };
    for t in &yt {
        let py = sy(*t);
        let _ = write!(
            s,
            r##"<line x1="{left}" y1="{py:.1}" x2="{}" y2="{py:.1}" stroke="#ebebeb"/><text x="{}" y="{:.1}" text-anchor="end" font-size="14">{}</text>"##,
            left + pw,
            left - 8.0,
            py + 5.0,
            label(*t, ystep)
        );
    }
    let _ = write!(
        s,
        r##"<rect x="{left}" y="{top}" width="{pw}" height="{ph}" fill="none" stroke="#000"/>"##
    );
    let _ = write!(
        s,
        r##"<text x="{}" y="{}" text-anchor="middle" font-size="16">{}</text>"##,
        left + pw / 2.0,
        h - 15.0,
        esc(x_label)
    );
    let _ = write!(
        s,
        r##"<text x="22" y="{0}" text-anchor="middle" font-size="16" transform="rotate(-90 22 {0})">{1}</text>"##,
        top + ph / 2.0,
        esc(y_label)
    );
    for (k, ser) in series.iter().enumerate() {
        let mut d = String::new();
        for (i, (xv, yv)) in x.iter().zip(ser.y).enumerate() {
            if !yv.is_finite() {
                continue;
            }
            let _ = write!(
                d,
                "{}{:.2},{:.2}",
                if i == 0 { "M" } else { " L" },
                sx(*xv),
                sy(*yv)
            );
        }
        let _ = write!(
            s,
            r##"<path d="{d}" fill="none" stroke="{}" stroke-width="1.5"/>"##,
            ser.color
        );
        let ly = top - 14.0;
        let lx = left + pw - 110.0 * (series.len() - k) as f64;
        let _ = write!(
            s,
            r##"<line x1="{lx}" y1="{ly}" x2="{}" y2="{ly}" stroke="{}" stroke-width="2"/><text x="{}" y="{}" font-size="14">{}</text>"##,
            lx + 24.0,
            ser.color,
            lx + 30.0,
            ly + 5.0,
            esc(ser.name)
        );
    }
    s.push_str("</svg>");
    s
}

/// Escapes text for SVG/HTML.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_ticks() {
        assert_eq!(ticks(0.0, 1.0, 5).len(), 6);
        assert_eq!(label(0.25, 0.25), "0.25");
        let svg = line_plot(
            "t",
            "x",
            "y",
            &[0.0, 1.0],
            &[Series {
                name: "a",
                color: "#f00",
                y: &[0.0, 1.0],
            }],
        );
        assert!(svg.starts_with("<svg") && svg.ends_with("</svg>"));
    }
}
