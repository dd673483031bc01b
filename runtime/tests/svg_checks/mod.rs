//! Reading a plot's SVG back: tags and attributes, the plot boxes of the sub-pixel layers,
//! the curves, the texts; and the checks every plot must pass (curves at sub-pixel
//! precision, texts without silly precision, `-0` or empty fields, legends outside the box).
#![allow(dead_code)]

/// The value of attribute `name` in the tag `tag`.
pub fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let i = tag.find(&key)? + key.len();
    Some(&tag[i..i + tag[i..].find('"')?])
}

/// Every tag `<name ...>` of the document.
pub fn tags<'a>(svg: &'a str, name: &str) -> Vec<&'a str> {
    let open = format!("<{name} ");
    svg.match_indices(&open)
        .map(|(i, _)| &svg[i..i + svg[i..].find('>').unwrap()])
        .collect()
}

/// The clip rectangles of the sub-pixel layers: (left, top, right, bottom).
pub fn plot_boxes(svg: &str) -> Vec<(f64, f64, f64, f64)> {
    let defs: Vec<&str> = svg.split("<clipPath ").skip(1).collect();
    defs.iter()
        .map(|d| {
            let r = &d[d.find("<rect ").unwrap()..];
            let f = |k| attr(r, k).unwrap().parse::<f64>().unwrap();
            let (x, y) = (f("x"), f("y"));
            (x, y, x + f("width"), y + f("height"))
        })
        .collect()
}

/// The points of the sub-pixel polylines of colour `stroke` (any colour: `None`).
pub fn curve_points(svg: &str, stroke: Option<&str>) -> Vec<(f64, f64)> {
    tags(svg, "polyline")
        .into_iter()
        .filter(|t| t.contains("stroke-linejoin=\"round\""))
        .filter(|t| stroke.is_none_or(|s| attr(t, "stroke") == Some(s)))
        .flat_map(|t| {
            attr(t, "points")
                .unwrap()
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

/// The (x, y) of the `<text>` whose content is `content`.
pub fn text_at(svg: &str, content: &str) -> Option<(f64, f64)> {
    let i = svg.find(&format!(">\n{content}\n</text>"))?;
    let tag = &svg[svg[..i].rfind("<text ")?..i];
    Some((attr(tag, "x")?.parse().ok()?, attr(tag, "y")?.parse().ok()?))
}

/// The (x, y) of the first `<text>` that starts with `prefix`.
pub fn text_starting(svg: &str, prefix: &str) -> Option<(f64, f64)> {
    let i = svg.find(&format!(">\n{prefix}"))?;
    let tag = &svg[svg[..i].rfind("<text ")?..i];
    Some((attr(tag, "x")?.parse().ok()?, attr(tag, "y")?.parse().ok()?))
}

/// Every text of the document.
pub fn texts(svg: &str) -> Vec<String> {
    svg.split("<text ")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            Some(body[..body.find("</text>")?].trim().to_string())
        })
        .collect()
}

/// Numbers of the tick labels left of the plot box `b` (the y axis).
pub fn y_tick_values(svg: &str, b: (f64, f64, f64, f64)) -> Vec<f64> {
    svg.split("<text ")
        .skip(1)
        .filter_map(|t| {
            let t = &format!(" {t}");
            let x: f64 = attr(t, "x")?.parse().ok()?;
            let y: f64 = attr(t, "y")?.parse().ok()?;
            let body = t[t.find('>')? + 1..].trim();
            let body = body.split('<').next()?.trim();
            (x < b.0 && y >= b.1 - 10.0 && y <= b.3 + 10.0)
                .then(|| body.parse::<f64>().ok())
                .flatten()
        })
        .collect()
}

/// The numbers written in `text` (not the digits of a name such as `x2`): each with its
/// sign, the mantissa only.
pub fn numbers_in(text: &str) -> Vec<String> {
    let c: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        let named = i > 0 && (c[i - 1].is_alphanumeric() || c[i - 1] == '_');
        if c[i].is_ascii_digit() && !named {
            let neg = i > 0 && (c[i - 1] == '-' || c[i - 1] == '−');
            let start = i;
            while i < c.len() && (c[i].is_ascii_digit() || c[i] == '.') {
                i += 1;
            }
            let s: String = c[start..i].iter().collect();
            out.push(if neg { format!("-{s}") } else { s });
        } else {
            i += 1;
        }
    }
    out
}

/// Every curve of `name` at sub-pixel precision: at least `min_points` points in the
/// clipped sub-pixel layer, most of them off the whole pixel.
pub fn assert_sub_pixel(name: &str, svg: &str, min_points: usize) {
    assert!(
        svg.contains("clip-path=\"url(#"),
        "{name}: no sub-pixel layer"
    );
    let pts = curve_points(svg, None);
    assert!(pts.len() >= min_points, "{name}: {} points", pts.len());
    let fractional = pts
        .iter()
        .filter(|(x, y)| x.fract() != 0.0 || y.fract() != 0.0)
        .count();
    assert!(
        fractional * 2 > pts.len(),
        "{name}: {fractional} of {}",
        pts.len()
    );
    // No curve drawn by plotters (whole pixels) besides the axes' frame and grid.
    let snapped = tags(svg, "polyline")
        .into_iter()
        .filter(|t| !t.contains("stroke-linejoin=\"round\""))
        .filter(|t| attr(t, "points").is_some_and(|p| p.split_whitespace().count() > 2))
        .count();
    assert_eq!(snapped, 0, "{name}: {snapped} curves at whole pixels");
}

/// The texts of `name`: no zero written with a sign or decimals (`-0`, `0.000`), no decimal
/// with more than 4 significant digits or a trailing zero (`0.4000`), no empty field (`station ,`, `()`, `, ,`).
pub fn assert_clean_text(name: &str, svg: &str) {
    for t in texts(svg) {
        for n in numbers_in(&t) {
            let digits: String = n.chars().filter(|c| c.is_ascii_digit()).collect();
            let significant = digits.trim_start_matches('0');
            assert!(
                !(significant.is_empty() && (n.starts_with('-') || n.contains('.'))),
                "{name}: `{n}` in `{t}`"
            );
            if n.contains('.') {
                assert!(significant.len() <= 4, "{name}: `{n}` in `{t}`");
                assert!(
                    !n.ends_with('0') && !n.ends_with('.'),
                    "{name}: `{n}` in `{t}`"
                );
            }
        }
        for empty in [" ,", "()", ", ,", ": ,", "station ,", "at ,"] {
            assert!(!t.contains(empty), "{name}: `{empty}` in `{t}`");
        }
        assert!(!t.ends_with(',') && !t.ends_with(':'), "{name}: `{t}`");
    }
}

/// The text starting with `label` lies above the plot box `b` (a legend that covers no
/// curve).
pub fn assert_above(name: &str, svg: &str, label: &str, b: (f64, f64, f64, f64)) {
    let (_, y) = text_starting(svg, label).unwrap_or_else(|| panic!("{name}: no `{label}`"));
    assert!(
        y + 12.0 < b.1,
        "{name}: `{label}` at y {y} inside the box from {}",
        b.1
    );
}
