//! Stations: the x–y coordinate pairs at which whirl and orbits are defined, and how they are
//! found from coordinate names. Below both the model traits ([`DynMatrices`](crate::DynMatrices)
//! defaults) and the analyses (re-exported as `rotorgen::analysis::Station`).

use std::sync::Arc;

/// A point of the shaft with a translational x–y coordinate pair.
///
/// JSON fields: `name` (the coordinate suffix, e.g. `"2"` for `x2`/`y2`), `x` and `y` (indices
/// of the two coordinates in the model's DOF order), `position` (axial position in m, or null).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Station {
    /// The station's name: the common suffix of its coordinates (`"2"` for `x2`, `y2`);
    /// shared, since every mode's whirl refers to it.
    pub name: Arc<str>,
    /// Index of the x coordinate.
    pub x: usize,
    /// Index of the y coordinate.
    pub y: usize,
    /// Axial position (m), when known.
    pub position: Option<f64>,
}

/// Finds the stations of a model from its coordinate names: every `x<s>` that has a `y<s>`
/// with the same suffix `<s>` (`x1`/`y1`, `x`/`y`, `x_disk`/`y_disk`), in the order of the x
/// coordinates. Angle pairs such as `theta_x`/`theta_y` are not stations.
///
/// ```
/// # #[cfg(feature = "analysis")] {
/// use rotorgen::analysis::detect_stations;
/// let names: Vec<String> = ["x1", "y1", "x2", "y2", "theta_x", "theta_y", "x3", "y3"]
///     .iter().map(|s| s.to_string()).collect();
/// let st = detect_stations(&names);
/// assert_eq!(st.len(), 3);
/// assert_eq!((&*st[1].name, st[1].x, st[1].y), ("2", 2, 3));
/// # }
/// ```
pub fn detect_stations(dof_names: &[String]) -> Vec<Station> {
    stations_of_names(dof_names)
}

/// [`detect_stations`] over any string slices (the macro models' `&'static str` names).
pub(crate) fn stations_of_names<S: AsRef<str>>(dof_names: &[S]) -> Vec<Station> {
    let mut out = Vec::new();
    for (i, name) in dof_names.iter().enumerate() {
        if let Some(suffix) = name.as_ref().strip_prefix('x') {
            let partner = dof_names
                .iter()
                .position(|n| n.as_ref().strip_prefix('y') == Some(suffix));
            if let Some(j) = partner {
                out.push(Station {
                    name: suffix.into(),
                    x: i,
                    y: j,
                    position: None,
                });
            }
        }
    }
    out
}

/// Removes the stations with an angular coordinate (x–y pairs are translations).
pub(crate) fn drop_angles(stations: &mut Vec<Station>, angles: &[usize]) {
    stations.retain(|s| !angles.contains(&s.x) && !angles.contains(&s.y));
}
