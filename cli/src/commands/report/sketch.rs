//! The sketch of a model's stations (for a model with station positions that is not a
//! station rotor, which is drawn to scale instead).

use std::fmt::Write;

use crate::model::Loaded;
use crate::svg::esc;

/// An SVG sketch of the rotor: the shaft along z, each station a disk, bearings as
/// triangles under the stations they act on. `None` without station positions.
pub fn rotor_svg(model: &Loaded) -> Option<String> {
    let stations = model.stations();
    let zs: Vec<f64> = stations.iter().filter_map(|s| s.position).collect();
    if zs.is_empty() || zs.len() != stations.len() {
        return None;
    }
    let (lo, hi) = zs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), z| {
            (a.min(*z), b.max(*z))
        });
    let span = if hi > lo { hi - lo } else { 1.0 };
    let (w, h, pad) = (640.0, 220.0, 60.0);
    let x = |z: f64| {
        if hi > lo {
            pad + (z - lo) / span * (w - 2.0 * pad)
        } else {
            w / 2.0
        }
    };
    let bearing_dofs: Vec<usize> = match model.derivation() {
        Some(d) => d
            .damping
            .entries
            .iter()
            .chain(&d.stiffness.entries)
            .filter(|(i, j, e)| i == j && d.names.text(e).contains("bearing"))
            .map(|(i, _, _)| *i)
            .collect(),
        // A matrix model: stations with damping to ground.
        None => model
            .matrices_at(crate::commands::rpm_to_rad_s(
                crate::sweep::default_speed_rpm(model),
            ))
            .map(|m| {
                (0..m.ndof())
                    .filter(|&i| m.damping[(i, i)] != 0.0)
                    .collect()
            })
            .unwrap_or_default(),
    };
    let mut s = String::new();
    let _ = write!(
        s,
        r##"<svg xmlns="http://www.w3.org/2000/svg" class="plot" id="rotor-sketch" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"##
    );
    let _ = write!(s, r##"<rect width="{w}" height="{h}" fill="#ffffff"/>"##);
    let _ = write!(
        s,
        r##"<line x1="{}" y1="100" x2="{}" y2="100" stroke="#555" stroke-width="6"/>"##,
        x(lo) - 20.0,
        x(hi) + 20.0
    );
    for st in &stations {
        let z = st.position.unwrap_or(lo);
        let cx = x(z);
        let _ = write!(
            s,
            r##"<rect x="{}" y="70" width="12" height="60" rx="3" fill="#2a6fb0"/><text x="{cx}" y="55" text-anchor="middle">station {}</text><text x="{cx}" y="190" text-anchor="middle">z = {} m</text>"##,
            cx - 6.0,
            esc(&st.name),
            rotorgen::analysis::plot::number(z)
        );
        if bearing_dofs.contains(&st.x) {
            let _ = write!(
                s,
                r##"<polygon points="{},160 {},135 {},160" fill="#c0392b"/>"##,
                cx - 14.0,
                cx,
                cx + 14.0
            );
        }
    }
    s.push_str("</svg>");
    Some(s)
}
