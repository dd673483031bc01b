//! The rotor drawing (to scale, every element, disk, bearing and seal at its node) and the mode
//! shapes along the shaft, interpolated between the nodes by the element shape functions.

use nalgebra::DMatrix;
use rotorgen::analysis::plot::*;
use rotorgen::analysis::*;

mod svg_checks;

/// A `<rect>` of an SVG document: x, y, width, height (px) and fill.
#[derive(Debug)]
struct Rect {
    x: f64,
    y: f64,
    w: f64,
    h: f64,
    fill: String,
}

fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

fn rects(svg: &str) -> Vec<Rect> {
    svg.split("<rect")
        .skip(1)
        .filter_map(|t| {
            let t = &t[..t.find("/>")?];
            let num = |n: &str| attr(t, n).and_then(|v| v.parse::<f64>().ok());
            Some(Rect {
                x: num("x")?,
                y: num("y")?,
                w: num("width")?,
                h: num("height")?,
                fill: attr(t, "fill")?.to_string(),
            })
        })
        .collect()
}

fn node(z: f64) -> GeometryNode {
    GeometryNode { z, dofs: None }
}

fn section(n: usize, od: f64, id: f64, layer: usize) -> ShaftSection {
    ShaftSection { n, od, id, layer }
}

/// Three elements (0.2, 0.4, 0.1 m): solid 60 mm, hollow 80/40 mm under a 120 mm sleeve,
/// solid 50 mm; a disk, a bearing, a seal.
fn sample() -> RotorGeometry {
    RotorGeometry {
        nodes: vec![node(0.0), node(0.2), node(0.6), node(0.7)],
        sections: vec![
            section(0, 0.06, 0.0, 0),
            section(1, 0.08, 0.04, 0),
            section(1, 0.12, 0.08, 1),
            section(2, 0.05, 0.0, 0),
        ],
        disks: vec![DiskMark {
            n: 2,
            m: 20.0,
            it: 0.25,
            ip: 0.4,
        }],
        supports: vec![
            SupportMark {
                n: 0,
                label: "drive-end bearing".into(),
                kind: SupportKind::Bearing,
            },
            SupportMark {
                n: 3,
                label: "end seal".into(),
                kind: SupportKind::Seal,
            },
        ],
    }
}

const SHAFT_FILL: &str = "#969696";
const SLEEVE_FILL: &str = "#CDCDCD";
const DISK_FILL: &str = "#4678BE";

#[test]
fn the_drawing_has_every_element_to_scale() {
    let g = sample();
    let svg = rotor_svg(&g, "Sample rotor").unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    let all = rects(&svg);
    // Each section is its wall above and below the axis.
    let mut core: Vec<&Rect> = all.iter().filter(|r| r.fill == SHAFT_FILL).collect();
    assert_eq!(core.len(), 6, "two walls per core element: {core:?}");
    let sleeve: Vec<&Rect> = all.iter().filter(|r| r.fill == SLEEVE_FILL).collect();
    assert_eq!(sleeve.len(), 2, "two walls of the one layer: {sleeve:?}");
    core.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    // One scale on both axes: px per m from the first element's length.
    let scale = core[0].w / 0.2;
    assert!(scale > 100.0, "a readable scale, got {scale} px/m");
    let lengths = [0.2, 0.4, 0.1];
    let walls = [(0.03, 0.0), (0.04, 0.02), (0.025, 0.0)];
    for (k, pair) in core.chunks(2).enumerate() {
        for r in pair {
            assert!(
                (r.w - lengths[k] * scale).abs() <= 1.5,
                "element {k} width {} px, expected {} px",
                r.w,
                lengths[k] * scale
            );
            let wall = walls[k].0 - walls[k].1;
            assert!(
                (r.h - wall * scale).abs() <= 1.5,
                "element {k} wall height {} px, expected {} px",
                r.h,
                wall * scale
            );
        }
        // The elements follow one another along z.
        let start: f64 = lengths[..k].iter().sum();
        assert!((pair[0].x - (core[0].x + start * scale)).abs() <= 1.5);
        // The upper and lower walls of a hollow element leave the bore (2 × id/2) between them.
        let gap = pair[1].y - (pair[0].y + pair[0].h);
        assert!((gap - 2.0 * walls[k].1 * scale).abs() <= 1.5, "bore of {k}");
    }
    // The sleeve sits on element 1, from its od to the sleeve's.
    for r in &sleeve {
        assert!((r.x - core[2].x).abs() <= 1.0 && (r.w - core[2].w).abs() <= 1.0);
        assert!((r.h - 0.02 * scale).abs() <= 1.5);
    }
    // The disk: the uniform disk of its mass and inertias (d = √(8 ip / m) = 0.4 m), at node 2.
    let disk = all.iter().find(|r| r.fill == DISK_FILL).expect("a disk");
    assert!((disk.h - 0.4 * scale).abs() <= 1.5, "disk {} px", disk.h);
    let node2 = core[0].x + 0.6 * scale;
    assert!((disk.x + 0.5 * disk.w - node2).abs() <= 1.5);
    for label in [
        "drive-end bearing",
        "end seal",
        "20 kg",
        "Sample rotor",
        "seal",
    ] {
        assert!(svg.contains(label), "the drawing lacks `{label}`");
    }
    // Bearings (red) and seals (green) are drawn in their own colours.
    assert!(svg.contains("#C83228") && svg.contains("#289646"));
}

#[test]
fn bad_geometry_is_an_error() {
    let mut g = sample();
    g.sections[0].od = -1.0;
    assert!(rotor_svg(&g, "x").is_err());
    let mut g = sample();
    g.disks[0].n = 9;
    let e = rotor_svg(&g, "x").unwrap_err().to_string();
    assert!(e.contains("node 9"), "{e}");
    assert!(rotor_svg(&RotorGeometry::default(), "x").is_err());
}

/// Cubic Hermite (Euler–Bernoulli, Φ = 0) shape functions: x from (x, θy), y from (y, −θx).
fn hermite(length: f64) -> impl Fn(usize, &[f64; 8], f64) -> (f64, f64) {
    move |_, q, xi| {
        let n1 = 1.0 - 3.0 * xi * xi + 2.0 * xi.powi(3);
        let n2 = length * (xi - 2.0 * xi * xi + xi.powi(3));
        let n3 = 3.0 * xi * xi - 2.0 * xi.powi(3);
        let n4 = length * (-xi * xi + xi.powi(3));
        (
            n1 * q[0] + n2 * q[3] + n3 * q[4] + n4 * q[7],
            n1 * q[1] - n2 * q[2] + n3 * q[5] - n4 * q[6],
        )
    }
}

/// A uniform Euler–Bernoulli beam of `elements` elements of length `le`, pinned at both ends
/// by stiff springs on x and y: DOFs x, y, θx, θy per node.
fn pinned_beam(elements: usize, le: f64) -> MatrixModel {
    let (ei, rho_a) = (1.0e5, 20.0);
    let n = 4 * (elements + 1);
    let mut m = DMatrix::zeros(n, n);
    let mut k = DMatrix::zeros(n, n);
    let l = le;
    let kb = [
        [12.0, 6.0 * l, -12.0, 6.0 * l],
        [6.0 * l, 4.0 * l * l, -6.0 * l, 2.0 * l * l],
        [-12.0, -6.0 * l, 12.0, -6.0 * l],
        [6.0 * l, 2.0 * l * l, -6.0 * l, 4.0 * l * l],
    ];
    let mb = [
        [156.0, 22.0 * l, 54.0, -13.0 * l],
        [22.0 * l, 4.0 * l * l, 13.0 * l, -3.0 * l * l],
        [54.0, 13.0 * l, 156.0, -22.0 * l],
        [-13.0 * l, -3.0 * l * l, -22.0 * l, 4.0 * l * l],
    ];
    for e in 0..elements {
        let b = 4 * e;
        // x plane (x, θy) and y plane (y, −θx).
        let planes = [
            ([b, b + 3, b + 4, b + 7], [1.0; 4]),
            ([b + 1, b + 2, b + 5, b + 6], [1.0, -1.0, 1.0, -1.0]),
        ];
        for (idx, sign) in planes {
            for i in 0..4 {
                for j in 0..4 {
                    let s = sign[i] * sign[j];
                    k[(idx[i], idx[j])] += s * ei / l.powi(3) * kb[i][j];
                    m[(idx[i], idx[j])] += s * rho_a * l / 420.0 * mb[i][j];
                }
            }
        }
    }
    for d in [0, 1, n - 4, n - 3] {
        k[(d, d)] += 1.0e12;
    }
    let names = (0..=elements)
        .flat_map(|i| {
            [
                format!("x{i}"),
                format!("y{i}"),
                format!("theta_x{i}"),
                format!("theta_y{i}"),
            ]
        })
        .collect();
    let zero = DMatrix::zeros(n, n);
    MatrixModel::new(names, m, zero.clone(), zero, k).unwrap()
}

fn beam_geometry(elements: usize, le: f64) -> RotorGeometry {
    RotorGeometry {
        nodes: (0..=elements)
            .map(|i| GeometryNode {
                z: i as f64 * le,
                dofs: Some([4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3]),
            })
            .collect(),
        sections: (0..elements).map(|i| section(i, 0.05, 0.0, 0)).collect(),
        disks: vec![],
        supports: vec![
            SupportMark {
                n: 0,
                label: "left".into(),
                kind: SupportKind::Bearing,
            },
            SupportMark {
                n: elements,
                label: "right".into(),
                kind: SupportKind::Bearing,
            },
        ],
    }
}

#[test]
fn mode_shape_between_nodes_follows_the_shape_functions() {
    // Three elements: the first pinned–pinned mode is sin(πz/L); between the nodes the
    // interpolated curve follows it (a straight line between nodal values would miss the
    // curvature by about 5 % at mid-element).
    let (elements, le) = (3, 0.4);
    let length = elements as f64 * le;
    let model = pinned_beam(elements, le);
    let modal = modal_analysis(&model, 0.0).unwrap();
    let g = beam_geometry(elements, le);
    let interp = hermite(le);
    let curves = shaft_mode_curves(&modal.modes[0], &g, &interp).unwrap();
    assert_eq!(curves.z.len(), elements * 12 + 1);
    assert!(
        (curves.z[6] - 0.2).abs() < 1e-12,
        "mid-element sample of element 0"
    );
    // Whichever plane the degenerate pair chose, x and y are each ∝ sin(πz/L).
    let mid = curves.z.len() / 2;
    for values in [&curves.x, &curves.y] {
        let amp = values[mid];
        if amp.abs() < 1e-3 {
            continue;
        }
        for (z, v) in curves.z.iter().zip(values.iter()) {
            let exact = amp * (std::f64::consts::PI * z / length).sin();
            assert!(
                (v - exact).abs() < 5e-3 * amp.abs(),
                "z = {z}: {v} against sin {exact}"
            );
        }
    }
    let svg = shaft_mode_shapes_svg(&modal, &g, &[0, 2], &interp).unwrap();
    for t in [
        "Mode shapes along the shaft at 0 rpm",
        "mode 1:",
        "mode 3:",
        "x (solid)",
        "y (dashed)",
        "bearing",
    ] {
        assert!(svg.contains(t), "lacks `{t}`");
    }
    // Sub-pixel curves (two modes, x and y, 37 samples each), clean texts, the legend
    // above the plot.
    svg_checks::assert_sub_pixel("shaft mode shapes", &svg, 2 * 2 * 37);
    svg_checks::assert_clean_text("shaft mode shapes", &svg);
    let b = svg_checks::plot_boxes(&svg)[0];
    for label in ["mode 1:", "mode 3:", "x (solid)", "bearing"] {
        svg_checks::assert_above("shaft mode shapes", &svg, label, b);
    }
}

#[test]
fn mode_shapes_along_the_shaft_need_every_nodal_dof() {
    let model = pinned_beam(2, 0.5);
    let modal = modal_analysis(&model, 0.0).unwrap();
    let mut g = beam_geometry(2, 0.5);
    let interp = hermite(0.5);
    assert!(shaft_mode_shapes_svg(&modal, &g, &[99], &interp).is_err());
    g.nodes[1].dofs = None;
    let e = shaft_mode_shapes_svg(&modal, &g, &[0], &interp)
        .unwrap_err()
        .to_string();
    assert!(e.contains("node 1"), "{e}");
}
