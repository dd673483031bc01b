//! The orbit of a station at one speed.

use num_complex::Complex64;
use plotters::prelude::*;

use super::common::*;
use crate::analysis::UnbalanceResponse;
use crate::analysis::error::AnalysisError;
use crate::analysis::stations::Station;
use crate::analysis::unbalance::OrbitEllipse;
use crate::analysis::whirl::WhirlDirection;

/// What an orbit plot draws: the complex amplitudes (µm or µrad), the axis names and units.
struct Orbit {
    x: Complex64,
    y: Complex64,
    names: (String, String),
    units: (&'static str, &'static str),
    ellipse: OrbitEllipse,
}

impl Orbit {
    /// The position at phase `t` (rad) of the revolution.
    fn at(&self, t: f64) -> (f64, f64) {
        let r = Complex64::from_polar(1.0, t);
        ((self.x * r).re, (self.y * r).re)
    }
}

/// Orbit of station `station` at the sweep point `speed_index`: the ellipse traced by
/// `(x, y)` (µm) over one revolution, the position at t = 0 (key phaser) marked, and the
/// sense of whirl shown by arrows.
pub fn orbit_svg(
    response: &UnbalanceResponse,
    stations: &[Station],
    station: &str,
    speed_index: usize,
) -> Result<String, AnalysisError> {
    let st = find_station(stations, station)?;
    let o = orbit_of(response, st, speed_index)?;
    let r = o.ellipse.semi_major.max(f64::MIN_POSITIVE) * 1.2;
    let color = whirl_style(o.ellipse.direction).0;
    let legend = orbit_legend(&o, color);
    let mut svg = String::new();
    let curves = {
        let full = SVGBackend::with_string(&mut svg, SQUARE).into_drawing_area();
        full.fill(&WHITE).map_err(plot_err)?;
        let title = orbit_title(response, station, speed_index, &o);
        let root = full.titled(&title, (FONT, 22)).map_err(plot_err)?;
        let (strip, body) = root.split_vertically(legend.height(SQUARE.0 - 100));
        legend.draw(&strip, 88)?;
        let chart = square_chart(
            &body,
            r,
            format!("{} ({})", o.names.0, o.units.0),
            format!("{} ({})", o.names.1, o.units.1),
        )?;
        let mut curves = Curves::new(&chart);
        let pts = (0..=360).map(|k| o.at(f64::from(k).to_radians()));
        curves.line(pts, Stroke::solid(color, 2.0));
        arrows(&mut curves, &o, color);
        curves.dot(o.at(0.0), 6.0, BLACK);
        full.present().map_err(plot_err)?;
        curves
    };
    let id = plot_id("orbit", [o.x.re, o.x.im, o.y.re, o.y.im].into_iter());
    curves.append_to(&mut svg, &id);
    Ok(svg)
}

/// The station named `station`, or an error listing the stations.
fn find_station<'a>(stations: &'a [Station], station: &str) -> Result<&'a Station, AnalysisError> {
    stations
        .iter()
        .find(|s| &*s.name == station)
        .ok_or_else(|| {
            AnalysisError::InvalidInput(format!(
                "no station `{station}`; stations: {}",
                stations
                    .iter()
                    .map(|s| &*s.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })
}

/// The orbit of `st` at sweep point `k`, its axis names and units from the coordinates
/// themselves (an angle in µrad, never µm).
fn orbit_of(response: &UnbalanceResponse, st: &Station, k: usize) -> Result<Orbit, AnalysisError> {
    let q = response.complex.get(k).ok_or_else(|| {
        AnalysisError::InvalidInput(format!(
            "speed index {k} outside the sweep of {}",
            response.complex.len()
        ))
    })?;
    let (x, y) = (q[st.x] * 1e6, q[st.y] * 1e6);
    let unit = |i: usize| match response.dofs.get(i).map(|d| d.unit) {
        Some("rad") => "µrad",
        _ => "µm",
    };
    let name = |i: usize| {
        response
            .dofs
            .get(i)
            .map_or_else(|| format!("q{i}"), |d| d.dof.clone())
    };
    Ok(Orbit {
        x,
        y,
        names: (name(st.x), name(st.y)),
        units: (unit(st.x), unit(st.y)),
        ellipse: OrbitEllipse::from_amplitudes(x, y),
    })
}

/// "Orbit at station S, N rpm (forward whirl)": the coordinates instead of an empty station
/// name, and the stability statement above the onset.
fn orbit_title(response: &UnbalanceResponse, station: &str, k: usize, o: &Orbit) -> String {
    let place = if station.trim().is_empty() {
        format!("{}, {}", o.names.0, o.names.1)
    } else {
        format!("station {}", station.trim())
    };
    let rpm = number(response.speeds_rpm[k]);
    let unstable = response
        .stability_onset_rad_s
        .is_some_and(|onset| response.speeds_rad_s[k] >= onset);
    if unstable {
        return format!("Orbit at {place}, {rpm} rpm: above the stability onset, no steady orbit");
    }
    let sense = match o.ellipse.direction {
        WhirlDirection::Forward => "forward whirl",
        WhirlDirection::Backward => "backward whirl",
        WhirlDirection::Planar => "planar",
        _ => "no motion",
    };
    format!("Orbit at {place}, {rpm} rpm ({sense})")
}

/// The legend above the plot: the key phaser and the ellipse's semi-axes and inclination
/// (4 significant digits).
fn orbit_legend(o: &Orbit, color: RGBColor) -> Legend {
    let unit = if o.units.0 == o.units.1 {
        o.units.0
    } else {
        "µm, µrad"
    };
    let e = &o.ellipse;
    Legend {
        entries: vec![
            (Mark::Dot(BLACK), "position at t = 0 (key phaser)".into()),
            (
                Mark::Line(Stroke::solid(color, 2.0)),
                format!(
                    "semi-axes {} / {} {unit}, inclination {}°",
                    number(e.semi_major),
                    number(e.semi_minor),
                    number((e.inclination_deg * 10.0).round() / 10.0)
                ),
            ),
        ],
    }
}

/// Four arrow heads along the orbit, pointing in the direction of motion (in pixels, so
/// they keep their shape on unequal axes).
fn arrows(curves: &mut Curves, o: &Orbit, color: RGBColor) {
    for k in 0..4 {
        let t = (45.0 + 90.0 * f64::from(k)).to_radians();
        let p = o.at(t);
        let (a, b) = (curves.pixel(p), curves.pixel(o.at(t + 0.08)));
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = dx.hypot(dy);
        if len.is_finite() && len > 0.0 {
            let (ux, uy) = (dx / len * 12.0, dy / len * 12.0);
            let head = [(ux, uy), (-uy * 0.6, ux * 0.6), (uy * 0.6, -ux * 0.6)];
            curves.polygon(p, &head, color);
        }
    }
}
