//! The plot module end to end: figures written as PNG and SVG, and the errors it reports.
//!
//! Set `HARNESS_PLOT_OUT=/some/dir` to keep the figures for looking at them.

use std::path::{Path, PathBuf};

use harness_core::plot::{save, validate, Chart, Figure, PlotError, Series};

/// The least fraction of a panel's half of the picture that is drawn on.
/// (Measured: 12 % of the top half, 4.7 % of the bottom, the PSD's single curve; a panel
/// left blank has none.)
const MINIMUM_INK: f64 = 0.02;

fn out_dir() -> (PathBuf, Option<tempfile::TempDir>) {
    match std::env::var_os("HARNESS_PLOT_OUT") {
        Some(dir) => {
            let dir = PathBuf::from(dir);
            std::fs::create_dir_all(&dir).unwrap();
            (dir, None)
        }
        None => {
            let tmp = tempfile::tempdir().unwrap();
            (tmp.path().to_path_buf(), Some(tmp))
        }
    }
}

fn time_trace(label: &str, n: usize, freq: f64, amp: f64) -> Series {
    let dt = 0.002;
    let x: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let y = x
        .iter()
        .map(|t| amp * (2.0 * std::f64::consts::PI * freq * t).sin() * (-0.1 * t).exp())
        .collect();
    Series::new(label, x, y)
}

fn psd() -> Series {
    // A resonance-like PSD over 0..80 Hz, with a zero at DC (skipped on the log axis).
    let x: Vec<f64> = (0..=800).map(|i| i as f64 * 0.1).collect();
    let y = x
        .iter()
        .map(|&f| {
            if f == 0.0 {
                0.0
            } else {
                let r1 = 1.0 / (1.0 + ((f - 2.5) / 0.4).powi(2));
                let r2 = 0.05 / (1.0 + ((f - 11.0) / 1.5).powi(2));
                1e-4 * (r1 + r2) + 1e-8
            }
        })
        .collect();
    Series::new("PSD", x, y)
}

fn two_panel_figure() -> Figure {
    Figure {
        charts: vec![
            Chart {
                title: "Seat displacement over time".into(),
                x_label: "time t [s]".into(),
                y_label: "z_seat [m]".into(),
                series: vec![
                    time_trace("case 1: 8 km/h", 5000, 1.7, 0.02),
                    time_trace("case 2: 12 km/h", 5000, 2.3, 0.015),
                    time_trace("case 3: 16 km/h", 5000, 3.1, 0.01),
                ],
                ..Default::default()
            },
            Chart {
                title: "Seat acceleration PSD".into(),
                x_label: "frequency f [Hz]".into(),
                y_label: "PSD [(m/s²)²/Hz]".into(),
                series: vec![psd()],
                log_x: true,
                log_y: true,
                markers: vec![(2.5, "2.50 Hz".into()), (11.0, "11.0 Hz".into())],
                x_range: None,
                y_range: None,
                x_ticks: Vec::new(),
            },
        ],
        width: 1000,
        height: 800,
    }
}

/// Decodes the PNG at `path` whole and returns its size.
fn png_dimensions(path: &Path) -> (u32, u32) {
    let image = image::ImageReader::open(path)
        .unwrap()
        .with_guessed_format()
        .unwrap()
        .decode()
        .unwrap();
    assert_eq!(image.color(), image::ColorType::Rgb8);
    (image.width(), image.height())
}

/// The fraction of pixels that are not white in the top and in the bottom half of the PNG.
fn inked_fractions(path: &Path) -> (f64, f64) {
    let image = image::open(path).unwrap().to_rgb8();
    let (width, height) = image.dimensions();
    let inked = |rows: std::ops::Range<u32>| {
        let count = rows.clone().len() as f64 * f64::from(width);
        let marked = rows
            .flat_map(|y| (0..width).map(move |x| (x, y)))
            .filter(|&(x, y)| image.get_pixel(x, y).0 != [255, 255, 255])
            .count();
        marked as f64 / count
    };
    (inked(0..height / 2), inked(height / 2..height))
}

/// The number of vertices of every `<polyline>` and `<path>` of an SVG.
fn polyline_vertices(svg: &str) -> usize {
    svg.split("points=\"")
        .skip(1)
        .map(|rest| {
            rest.split('"')
                .next()
                .unwrap_or("")
                .split_whitespace()
                .count()
        })
        .sum()
}

#[test]
fn two_panel_figure_writes_png_and_svg() {
    let (dir, _keep) = out_dir();
    let paths = save(&two_panel_figure(), &dir.join("two_panel")).unwrap();

    assert_eq!(
        paths,
        vec![dir.join("two_panel.png"), dir.join("two_panel.svg")]
    );

    let png = std::fs::read(&paths[0]).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(png_dimensions(&paths[0]), (1000, 800));
    // Both panels are drawn: each half of the picture has curves, axes and text on it.
    let (top, bottom) = inked_fractions(&paths[0]);
    assert!(top > MINIMUM_INK && bottom > MINIMUM_INK, "{top}, {bottom}");

    let svg = std::fs::read_to_string(&paths[1]).unwrap();
    assert!(
        svg.starts_with("<svg") || svg.starts_with("<?xml"),
        "{}",
        &svg[..80.min(svg.len())]
    );
    assert!(svg.contains("Seat displacement over time"));
    assert!(svg.contains("Seat acceleration PSD"));
    assert!(svg.contains("2.50 Hz") && svg.contains("case 2: 12 km/h"));
    assert!(svg.contains("<polyline") || svg.contains("<path"));
    assert!(svg.contains("font-family=\"sans-serif\""));
    // Thinning: three 5000-point traces do not end up as 15000 SVG vertices.
    let vertices = polyline_vertices(&svg);
    assert!(vertices > 0 && vertices < 15_000, "{vertices} vertices");
}

#[test]
fn nine_cases_constant_and_single_point_series_render() {
    let (dir, _keep) = out_dir();
    let nine = Chart {
        title: "Nine cases".into(),
        x_label: "t [s]".into(),
        y_label: "z [mm]".into(),
        series: (0..9)
            .map(|k| {
                time_trace(
                    &format!("case {}", k + 1),
                    5000,
                    1.0 + 0.3 * k as f64,
                    10.0 + k as f64,
                )
            })
            .collect(),
        ..Default::default()
    };
    let flat = Chart {
        title: "Constant, single point, empty".into(),
        x_label: "generation".into(),
        y_label: "best cost".into(),
        series: vec![
            Series::new("constant", vec![0.0, 1.0, 2.0], vec![3.0; 3]),
            Series::new("single", vec![1.5], vec![3.1]),
            Series::new("empty", vec![], vec![]),
        ],
        ..Default::default()
    };
    let figure = Figure {
        charts: vec![nine, flat],
        width: 900,
        height: 700,
    };
    let paths = save(&figure, &dir.join("nine_cases")).unwrap();
    assert_eq!(png_dimensions(&paths[0]), (900, 700));
    let svg = std::fs::read_to_string(&paths[1]).unwrap();
    assert!(svg.contains("case 9"));
}

fn one_chart(series: Vec<Series>) -> Figure {
    Figure {
        charts: vec![Chart {
            title: "t".into(),
            series,
            ..Default::default()
        }],
        width: 600,
        height: 400,
    }
}

#[test]
fn empty_figure_is_an_error() {
    let fig = Figure {
        charts: vec![],
        width: 600,
        height: 400,
    };
    assert!(matches!(validate(&fig), Err(PlotError::EmptyFigure)));
    let tmp = tempfile::tempdir().unwrap();
    assert!(matches!(
        save(&fig, &tmp.path().join("x")),
        Err(PlotError::EmptyFigure)
    ));
    assert!(
        std::fs::read_dir(tmp.path()).unwrap().next().is_none(),
        "nothing written"
    );
}

#[test]
fn charts_without_points_are_errors() {
    assert!(matches!(
        validate(&one_chart(vec![])),
        Err(PlotError::EmptyChart { chart: 0, .. })
    ));
    assert!(matches!(
        validate(&one_chart(vec![Series::new("e", vec![], vec![])])),
        Err(PlotError::EmptyChart { .. })
    ));
    let mut fig = one_chart(vec![Series::new("neg", vec![0.0, 1.0], vec![0.0, -1.0])]);
    fig.charts[0].log_y = true;
    assert!(matches!(
        validate(&fig),
        Err(PlotError::NoPositiveValues { .. })
    ));
}

#[test]
fn length_mismatch_is_an_error() {
    let fig = one_chart(vec![
        Series::new("ok", vec![0.0, 1.0], vec![0.0, 1.0]),
        Series::new("bad", vec![0.0, 1.0, 2.0], vec![0.0, 1.0]),
    ]);
    match validate(&fig) {
        Err(PlotError::LengthMismatch {
            series: 1,
            x_len: 3,
            y_len: 2,
            label,
            ..
        }) => assert_eq!(label, "bad"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn non_finite_values_are_errors() {
    let fig = one_chart(vec![Series::new(
        "nan",
        vec![0.0, 1.0, 2.0],
        vec![0.0, f64::NAN, 1.0],
    )]);
    match validate(&fig) {
        Err(PlotError::NonFinite {
            axis: 'y',
            index: 1,
            ..
        }) => {}
        other => panic!("{other:?}"),
    }
    let fig = one_chart(vec![Series::new(
        "inf",
        vec![0.0, f64::INFINITY],
        vec![0.0, 1.0],
    )]);
    assert!(matches!(
        validate(&fig),
        Err(PlotError::NonFinite { axis: 'x', .. })
    ));
    let mut fig = one_chart(vec![Series::new("ok", vec![0.0, 1.0], vec![0.0, 1.0])]);
    fig.charts[0].markers.push((f64::NAN, "peak".into()));
    assert!(matches!(
        validate(&fig),
        Err(PlotError::NonFiniteMarker { marker: 0, .. })
    ));
}

#[test]
fn too_small_figure_is_an_error() {
    let mut fig = one_chart(vec![Series::new("ok", vec![0.0, 1.0], vec![0.0, 1.0])]);
    fig.height = 100;
    assert!(matches!(validate(&fig), Err(PlotError::InvalidSize { .. })));
    fig.height = 400;
    fig.width = 0;
    assert!(matches!(validate(&fig), Err(PlotError::InvalidSize { .. })));
}

#[test]
fn unwritable_path_is_an_io_error() {
    let tmp = tempfile::tempdir().unwrap();
    let blocker = tmp.path().join("a_file");
    std::fs::write(&blocker, b"not a directory").unwrap();
    let fig = one_chart(vec![Series::new("ok", vec![0.0, 1.0], vec![0.0, 1.0])]);
    let err = save(&fig, &blocker.join("sub").join("fig")).unwrap_err();
    assert!(matches!(err, PlotError::Io { .. }), "{err:?}");
    assert!(err.to_string().contains("a_file"), "{err}");
}

#[test]
fn convergence_spectrum_and_crowded_markers_render() {
    let (dir, _keep) = out_dir();
    let gens: Vec<f64> = (0..200).map(f64::from).collect();
    let best: Vec<f64> = gens.iter().map(|g| 0.4 + 0.6 * (-g / 25.0).exp()).collect();
    let mean: Vec<f64> = gens.iter().map(|g| 0.5 + 0.9 * (-g / 40.0).exp()).collect();
    let convergence = Chart {
        title: "GA convergence".into(),
        x_label: "generation".into(),
        y_label: "cost".into(),
        series: vec![
            Series::new("best", gens.clone(), best),
            Series::new("population mean", gens, mean),
        ],
        ..Default::default()
    };
    let mut spectrum = Chart {
        title: "Narrow log range, close peaks, one at the right edge".into(),
        x_label: "f [Hz]".into(),
        y_label: "|A| [m/s²]".into(),
        series: vec![Series::new(
            "spectrum",
            (0..500).map(|i| i as f64 * 0.1).collect(),
            (0..500)
                .map(|i| 2.2 + 0.6 * ((i as f64) * 0.05).sin().abs())
                .collect(),
        )],
        log_y: true,
        ..Default::default()
    };
    spectrum.markers = vec![
        (10.0, "10.0 Hz".into()),
        (10.4, "10.4 Hz".into()),
        (10.8, "10.8 Hz".into()),
        (49.9, "49.9 Hz".into()),
    ];
    let mut many = Chart {
        title: "More series than the legend holds".into(),
        ..Default::default()
    };
    many.series = (0..14)
        .map(|k| {
            Series::new(
                format!("a rather long series label number {k}"),
                vec![0.0, 1.0],
                vec![0.0, k as f64],
            )
        })
        .collect();
    let figure = Figure {
        charts: vec![convergence, spectrum, many],
        width: 1000,
        height: 900,
    };
    let paths = save(&figure, &dir.join("varied")).unwrap();
    assert_eq!(png_dimensions(&paths[0]), (1000, 900));
    let svg = std::fs::read_to_string(&paths[1]).unwrap();
    assert!(svg.contains("49.9 Hz") && svg.contains("more"));
    // The close peaks' labels (0.4 Hz apart, a few pixels) stand in rows of their own: no
    // two of them share a row within a label's width of each other.
    let labels: Vec<(f64, f64, String)> = svg_texts(&svg)
        .into_iter()
        .filter(|(_, _, text)| text.ends_with(" Hz") && text.starts_with("10."))
        .collect();
    assert_eq!(labels.len(), 3, "{labels:?}");
    for (index, first) in labels.iter().enumerate() {
        for second in &labels[index + 1..] {
            assert!(
                first.1 != second.1 || (first.0 - second.0).abs() > 45.0,
                "{first:?} and {second:?} overlap"
            );
        }
    }
}

#[test]
fn concurrent_saves_work() {
    let tmp = tempfile::tempdir().unwrap();
    std::thread::scope(|scope| {
        for k in 0..4 {
            let path = tmp.path().join(format!("fig{k}"));
            scope.spawn(move || save(&two_panel_figure(), &path).unwrap());
        }
    });
    for k in 0..4 {
        assert!(tmp.path().join(format!("fig{k}.png")).is_file());
        assert!(tmp.path().join(format!("fig{k}.svg")).is_file());
    }
}

/// A spectrum as `spectral` draws it: the DC bin at 0 Hz, then 0.1 Hz steps.
fn spectrum_chart(log_y: bool) -> Chart {
    let x: Vec<f64> = (0..600).map(|i| i as f64 * 0.1).collect();
    let y = x
        .iter()
        .map(|&f| 1e-3 / (1.0 + ((f - 2.5) / 0.3).powi(2)) + 1e-7)
        .collect();
    Chart {
        title: "Spectrum with a DC bin".into(),
        x_label: "frequency (Hz)".into(),
        y_label: "PSD ((m/s²)²/Hz)".into(),
        series: vec![Series::new("PSD", x, y)],
        log_x: true,
        log_y,
        markers: vec![(0.0, "DC".into()), (2.5, "2.50 Hz".into())],
        x_range: None,
        y_range: None,
        x_ticks: Vec::new(),
    }
}

#[test]
fn log_x_chart_with_a_dc_bin_renders() {
    let (dir, _keep) = out_dir();
    let figure = Figure {
        charts: vec![spectrum_chart(true), spectrum_chart(false)],
        width: 900,
        height: 700,
    };
    validate(&figure).unwrap();
    let paths = save(&figure, &dir.join("log_x")).unwrap();
    assert_eq!(png_dimensions(&paths[0]), (900, 700));
    let svg = std::fs::read_to_string(&paths[1]).unwrap();
    // Decade labels on the frequency axis; the marker at 0 Hz has no place on it.
    let texts: Vec<&str> = svg.lines().map(str::trim).collect();
    for label in ["0.1", "1", "10", "2.50 Hz", "1e-4"] {
        assert!(texts.contains(&label), "no text {label} in the SVG");
    }
    assert!(!texts.contains(&"DC"));

    // Only x ≤ 0: nothing to draw on the log x axis.
    let mut dc_only = spectrum_chart(false);
    dc_only.series = vec![Series::new("DC", vec![0.0], vec![1.0])];
    let figure = Figure {
        charts: vec![dc_only],
        width: 600,
        height: 400,
    };
    assert!(matches!(
        validate(&figure),
        Err(PlotError::NoPositiveValues { chart: 0, .. })
    ));
}

#[test]
fn saving_replaces_both_files_and_leaves_no_temporary_behind() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("fig");
    save(
        &one_chart(vec![Series::new("a", vec![0.0, 1.0], vec![0.0, 1.0])]),
        &path,
    )
    .unwrap();
    let first = std::fs::read(tmp.path().join("fig.svg")).unwrap();
    save(&two_panel_figure(), &path).unwrap();
    let second = std::fs::read(tmp.path().join("fig.svg")).unwrap();
    assert_ne!(first, second);
    assert_eq!(png_dimensions(&tmp.path().join("fig.png")), (1000, 800));
    let mut names: Vec<_> = std::fs::read_dir(tmp.path())
        .unwrap()
        .map(|entry| entry.unwrap().file_name())
        .collect();
    names.sort();
    assert_eq!(names, ["fig.png", "fig.svg"]);
}

#[test]
fn a_failed_save_keeps_the_previous_files() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("fig");
    save(&two_panel_figure(), &path).unwrap();
    let svg_before = std::fs::read(tmp.path().join("fig.svg")).unwrap();
    // A folder where the PNG goes: its temporary file cannot replace it.
    std::fs::remove_file(tmp.path().join("fig.png")).unwrap();
    std::fs::create_dir(tmp.path().join("fig.png")).unwrap();
    std::fs::write(tmp.path().join("fig.png").join("keep"), b"x").unwrap();

    let other = one_chart(vec![Series::new("a", vec![0.0, 1.0], vec![0.0, 1.0])]);
    let err = save(&other, &path).unwrap_err();
    assert!(matches!(err, PlotError::Io { .. }), "{err:?}");
    assert!(err.to_string().contains("fig.png"), "{err}");

    assert_eq!(
        std::fs::read(tmp.path().join("fig.svg")).unwrap(),
        svg_before
    );
    assert!(tmp.path().join("fig.png").join("keep").is_file());
    let mut names: Vec<_> = std::fs::read_dir(tmp.path())
        .unwrap()
        .map(|entry| entry.unwrap().file_name())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["fig.png", "fig.svg"],
        "a temporary file was left behind"
    );
}

/// A chart given an x range shows that range, whatever its data span: the two panels of a
/// spectrum share their frequencies. The data's first point (1 Hz) then lies well right of
/// the plot's left edge (0.5 Hz), where without the range it is the edge.
#[test]
fn an_x_range_is_shown_whatever_the_data_span() {
    let first_x = |x_range: Option<(f64, f64)>| -> f64 {
        let chart = Chart {
            title: "PSD".into(),
            x_label: "frequency (Hz)".into(),
            y_label: "PSD".into(),
            series: vec![Series::new(
                "PSD",
                vec![1.0, 2.0, 40.0],
                vec![1.0, 2.0, 3.0],
            )],
            log_x: true,
            x_range,
            ..Chart::default()
        };
        let figure = Figure {
            charts: vec![chart],
            width: 800,
            height: 400,
        };
        let folder = tempfile::tempdir().unwrap();
        harness_core::plot::save(&figure, &folder.path().join("range")).unwrap();
        let svg = std::fs::read_to_string(folder.path().join("range.svg")).unwrap();
        // The data line, in the first colour of the palette.
        let line = svg
            .split("<polyline")
            .find(|element| element.contains("stroke=\"#1F77B4\""))
            .expect("the data line");
        let points = line.split("points=\"").nth(1).unwrap();
        points.split(',').next().unwrap().trim().parse().unwrap()
    };
    let (tight, ranged) = (first_x(None), first_x(Some((0.5, 80.0))));
    // 1 Hz on a 0.5–80 Hz log axis lies 13.7 % of the width in (log 2 / log 160).
    assert!(ranged > tight + 60.0, "{tight} {ranged}");
}

/// The texts of an SVG written by the plot module: (x, y, text) of each `<text>` element.
fn svg_texts(svg: &str) -> Vec<(f64, f64, String)> {
    svg.split("<text")
        .skip(1)
        .map(|element| {
            let attribute = |name: &str| -> f64 {
                let start = element.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
                let end = start + element[start..].find('"').unwrap();
                element[start..end].parse().unwrap()
            };
            let body = &element[element.find('>').unwrap() + 1..];
            let text = body[..body.find("</text>").unwrap()].trim().to_string();
            (attribute("x"), attribute("y"), text)
        })
        .collect()
}

/// The 23 one-third-octave bands from 0.5 to 80 Hz, as a chart of bars with their centre
/// frequencies as the x ticks.
fn band_chart() -> Chart {
    let nominal = [
        0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0,
        25.0, 31.5, 40.0, 50.0, 63.0, 80.0,
    ];
    let centre = |index: usize| 10f64.powf((index as f64 - 10.0) / 10.0);
    let edges: Vec<(f64, f64)> = (0..nominal.len())
        .map(|index| {
            let middle = centre(index + 7);
            (
                middle * 2f64.powf(-1.0 / 6.0),
                middle * 2f64.powf(1.0 / 6.0),
            )
        })
        .collect();
    Chart {
        title: "bands".into(),
        x_label: "one-third-octave band, centre frequency (Hz)".into(),
        y_label: "r.m.s. (m/s²)".into(),
        series: vec![Series::bars(
            "bands",
            edges.clone(),
            (0..nominal.len()).map(|index| 1.0 + index as f64).collect(),
        )],
        log_x: true,
        x_ticks: edges
            .iter()
            .zip(nominal)
            .map(|((lower, upper), nominal)| ((lower * upper).sqrt(), nominal.to_string()))
            .collect(),
        ..Chart::default()
    }
}

/// A chart's own x ticks replace the axis's labels: each band is labelled by its centre
/// frequency where there is room (all 23 at 1100 px), and where there is not the powers of
/// ten stay and no two labels overlap.
#[test]
fn band_centres_label_the_axis_without_overlapping() {
    let labels_at = |width: u32| -> Vec<(f64, String)> {
        let figure = Figure {
            charts: vec![band_chart()],
            width,
            height: 400,
        };
        let folder = tempfile::tempdir().unwrap();
        save(&figure, &folder.path().join("bands")).unwrap();
        let svg = std::fs::read_to_string(folder.path().join("bands.svg")).unwrap();
        let texts = svg_texts(&svg);
        // The tick labels: the texts on the lowest row but the axis's description.
        let row = texts
            .iter()
            .filter(|(_, _, text)| text == "0.5" || text == "1")
            .map(|(_, y, _)| *y)
            .fold(f64::NAN, f64::max);
        texts
            .into_iter()
            .filter(|(_, y, _)| *y == row)
            .map(|(x, _, text)| (x, text))
            .collect()
    };
    let wide = labels_at(1100);
    let names: Vec<&str> = wide.iter().map(|(_, text)| text.as_str()).collect();
    assert_eq!(names.len(), 23, "{names:?}");
    for expected in ["0.5", "0.63", "1.25", "3.15", "6.3", "12.5", "31.5", "80"] {
        assert!(names.contains(&expected), "{expected}: {names:?}");
    }
    // No numbers of the axis's own (0.5 Hz is a band; 2 Hz too, but 3 is not).
    assert!(
        !names.contains(&"3") && !names.contains(&"0.3"),
        "{names:?}"
    );

    let narrow = labels_at(420);
    let names: Vec<&str> = narrow.iter().map(|(_, text)| text.as_str()).collect();
    assert!(
        names.len() < 23 && names.contains(&"1") && names.contains(&"10"),
        "{names:?}"
    );
    let mut placed = narrow.clone();
    placed.sort_by(|a, b| a.0.total_cmp(&b.0));
    for pair in placed.windows(2) {
        // At least half of each label's width apart (a digit is over 6 px at 13 px).
        let half_widths = 3.0 * (pair[0].1.len() + pair[1].1.len()) as f64;
        assert!(
            pair[1].0 - pair[0].0 >= half_widths,
            "{:?} and {:?} overlap",
            pair[0],
            pair[1]
        );
    }
}

/// The panels of one figure share their plotting area's edges, with a legend or without:
/// the same x range starts and ends at the same pixel in each.
#[test]
fn the_panels_of_a_figure_line_up() {
    let chart = |series: Vec<Series>| Chart {
        title: "panel".into(),
        x_label: "frequency (Hz)".into(),
        y_label: "value".into(),
        series,
        log_x: true,
        x_range: Some((0.5, 80.0)),
        ..Chart::default()
    };
    let line = |label: &str, scale: f64| {
        Series::new(
            label,
            vec![0.5, 2.0, 80.0],
            vec![scale, 1000.0 * scale, 2.0 * scale],
        )
    };
    let figure = Figure {
        charts: vec![
            chart(vec![line("one line", 1.0)]),
            chart(vec![
                line("a curve with a long legend entry", 1.0),
                line("and another", 0.001),
            ]),
        ],
        width: 900,
        height: 600,
    };
    let folder = tempfile::tempdir().unwrap();
    save(&figure, &folder.path().join("panels")).unwrap();
    let svg = std::fs::read_to_string(folder.path().join("panels.svg")).unwrap();
    // The ends of each data line in the first colour, one per panel.
    let ends: Vec<(f64, f64)> = svg
        .split("<polyline")
        .filter(|element| element.contains("stroke=\"#1F77B4\""))
        .map(|element| {
            let points = element.split("points=\"").nth(1).unwrap();
            let points = &points[..points.find('"').unwrap()];
            let xs: Vec<f64> = points
                .split_whitespace()
                .map(|point| point.split(',').next().unwrap().parse().unwrap())
                .collect();
            (xs[0], xs[xs.len() - 1])
        })
        .collect();
    // Two data lines, then the legend's sample line.
    assert_eq!(ends.len(), 3, "{ends:?}");
    assert_eq!(ends[0], ends[1]);
}

/// Intervals are whiskers: one per point, drawn in black over the bars; a length that does
/// not match the points is refused before anything is drawn, and the axis holds every
/// whisker's ends.
#[test]
fn intervals_are_drawn_as_whiskers_and_checked() {
    let bars = Series::bars("a", vec![(0.6, 1.4), (1.6, 2.4)], vec![1.0, 2.0]);
    let chart = |series: Series| Chart {
        title: "whiskers".into(),
        x_label: "x (1)".into(),
        y_label: "y (1)".into(),
        series: vec![series],
        ..Chart::default()
    };
    let figure = |series: Series| Figure {
        charts: vec![chart(series)],
        width: 600,
        height: 400,
    };
    let plain = harness_core::plot::png_bytes(&figure(bars.clone())).unwrap();
    let whiskered = bars.clone().with_intervals(vec![(0.5, 1.5), (1.0, 6.0)]);
    let drawn = harness_core::plot::png_bytes(&figure(whiskered)).unwrap();
    assert_ne!(plain, drawn);
    let wrong = bars.with_intervals(vec![(0.5, 1.5)]);
    assert!(harness_core::plot::validate(&figure(wrong)).is_err());
}
