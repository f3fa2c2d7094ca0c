//! Drawing a validated figure on a plotters backend (bitmap or SVG).

use plotters::coord::Shift;
use plotters::drawing::DrawingAreaErrorKind;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters_backend::DrawingErrorKind;

use super::axis::Axis;
use super::decimate::min_max_per_column;
use super::font::FAMILY;
use super::{Chart, Figure, PlotError, Series};

/// Tableau 10: distinct colours, readable on white, in a fixed order (series `i` always gets
/// colour `i mod 10`, so the same case has the same colour in every figure).
pub(crate) const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];
const MARKER_COLOUR: RGBColor = RGBColor(90, 90, 90);
const TEXT_COLOUR: RGBColor = RGBColor(30, 30, 30);

const TITLE_SIZE: f64 = 18.0;
const DESC_SIZE: f64 = 15.0;
const TICK_SIZE: f64 = 13.0;
const LEGEND_SIZE: f64 = 13.0;
const MARKER_SIZE: f64 = 12.0;

/// The RGB pixels (row-major, 3 bytes a pixel) of the figure.
pub(crate) fn render_rgb(figure: &Figure) -> Result<Vec<u8>, PlotError> {
    let (w, h) = (figure.width, figure.height);
    let mut buf = vec![0u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        draw_figure(&root, figure)?;
        root.present().map_err(draw_error)?;
    }
    Ok(buf)
}

/// The SVG document of the figure.
pub(crate) fn render_svg(figure: &Figure) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root =
            SVGBackend::with_string(&mut svg, (figure.width, figure.height)).into_drawing_area();
        draw_figure(&root, figure)?;
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}

fn draw_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> PlotError {
    match e {
        DrawingAreaErrorKind::BackendError(DrawingErrorKind::FontError(f)) => {
            PlotError::Font(f.to_string())
        }
        other => PlotError::Draw(other.to_string()),
    }
}

/// A series to draw: its index (for its colour), itself, and its drawable segments.
type Drawn<'a> = (usize, &'a Series, Vec<Vec<(f64, f64)>>);

/// The points of `series` that can be drawn on an axis pair, split where a log axis has no place
/// for a point (y ≤ 0); y values are in axis units (decades on a log axis).
fn segments(series: &Series, log_y: bool) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut current = Vec::new();
    for (&x, &y) in series.x.iter().zip(&series.y) {
        if log_y && y <= 0.0 {
            if !current.is_empty() {
                out.push(std::mem::take(&mut current));
            }
            continue;
        }
        current.push((x, if log_y { y.log10() } else { y }));
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

/// The x and y axes of chart number `index`, or why it has nothing to draw.
pub(crate) fn chart_axes(index: usize, chart: &Chart) -> Result<(Axis, Axis), PlotError> {
    let (mut x_min, mut x_max) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut y_min, mut y_max) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut any_point = false;
    for s in &chart.series {
        for (&x, &y) in s.x.iter().zip(&s.y) {
            any_point = true;
            if chart.log_y && y <= 0.0 {
                continue;
            }
            x_min = x_min.min(x);
            x_max = x_max.max(x);
            y_min = y_min.min(y);
            y_max = y_max.max(y);
        }
    }
    if !any_point {
        return Err(PlotError::EmptyChart {
            chart: index,
            title: chart.title.clone(),
        });
    }
    if x_min > x_max {
        return Err(PlotError::NoPositiveValues {
            chart: index,
            title: chart.title.clone(),
        });
    }
    for (x, _) in &chart.markers {
        x_min = x_min.min(*x);
        x_max = x_max.max(*x);
    }
    let x = Axis::tight(x_min, x_max);
    let y = if chart.log_y {
        Axis::log_padded(y_min, y_max)
    } else {
        Axis::padded(y_min, y_max)
    };
    Ok((x, y))
}

fn text_size(text: &str, size: f64) -> (u32, u32) {
    (FAMILY, size)
        .into_font()
        .box_size(text)
        .unwrap_or((text.chars().count() as u32 * size as u32 / 2, size as u32))
}

/// `text` cut (with an ellipsis) to fit `width` pixels.
fn fit_text(text: &str, size: f64, width: u32) -> String {
    if text_size(text, size).0 <= width {
        return text.to_string();
    }
    let chars: Vec<char> = text.chars().collect();
    for keep in (0..chars.len()).rev() {
        let candidate: String = chars[..keep].iter().collect::<String>() + "…";
        if text_size(&candidate, size).0 <= width {
            return candidate;
        }
    }
    String::new()
}

fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: &Figure,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(draw_error)?;
    let panels = root.split_evenly((figure.charts.len(), 1));
    for (index, (panel, chart)) in panels.iter().zip(&figure.charts).enumerate() {
        draw_chart(panel, index, chart)?;
    }
    Ok(())
}

fn draw_chart<DB: DrawingBackend>(
    panel: &DrawingArea<DB, Shift>,
    index: usize,
    chart: &Chart,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let (mut x_axis, mut y_axis) = chart_axes(index, chart)?;
    let drawn: Vec<Drawn> = chart
        .series
        .iter()
        .enumerate()
        .map(|(i, s)| (i, s, segments(s, chart.log_y)))
        .filter(|(_, _, segs)| !segs.is_empty())
        .collect();

    // The legend, when there is one, gets a column on the right of the panel.
    let (panel_w, panel_h) = panel.dim_in_pixel();
    let show_legend = drawn.len() > 1;
    let legend_w = if show_legend {
        let widest = drawn
            .iter()
            .map(|(_, s, _)| text_size(&s.label, LEGEND_SIZE).0)
            .max()
            .unwrap_or(0);
        (widest + 44).clamp(80, panel_w * 3 / 10)
    } else {
        0
    };
    let (plot_panel, legend_panel) = panel.split_horizontally(panel_w - legend_w);

    let top = if chart.title.is_empty() { 10 } else { 0 };
    let x_area = TICK_SIZE as u32
        + 14
        + if chart.x_label.is_empty() {
            0
        } else {
            DESC_SIZE as u32 + 6
        };
    let caption_h = if chart.title.is_empty() {
        0
    } else {
        TITLE_SIZE as u32 + 12
    };
    let plot_w = (panel_w - legend_w).saturating_sub(110);
    let plot_h = panel_h.saturating_sub(x_area + caption_h + 12);
    x_axis.labels = (plot_w / 80).clamp(3, 12) as usize;
    y_axis.labels = (plot_h / 32).clamp(3, 10) as usize;
    let widest_y_label = y_axis
        .labels_text()
        .iter()
        .map(|l| text_size(l, TICK_SIZE).0)
        .max()
        .unwrap_or(0);
    let y_area = widest_y_label
        + 14
        + if chart.y_label.is_empty() {
            0
        } else {
            DESC_SIZE as u32 + 8
        };

    let mut builder = ChartBuilder::on(&plot_panel);
    builder
        .margin_top(6 + top)
        .margin_bottom(4)
        .margin_left(6)
        .margin_right(16)
        .x_label_area_size(x_area)
        .y_label_area_size(y_area);
    if !chart.title.is_empty() {
        builder.caption(
            &chart.title,
            (FAMILY, TITLE_SIZE).into_font().color(&TEXT_COLOUR),
        );
    }
    let mut ctx = builder
        .build_cartesian_2d(x_axis, y_axis)
        .map_err(draw_error)?;

    ctx.configure_mesh()
        .x_labels(x_axis.labels)
        .y_labels(y_axis.labels)
        .x_desc(chart.x_label.as_str())
        .y_desc(chart.y_label.as_str())
        .label_style((FAMILY, TICK_SIZE).into_font().color(&TEXT_COLOUR))
        .axis_desc_style((FAMILY, DESC_SIZE).into_font().color(&TEXT_COLOUR))
        .bold_line_style(BLACK.mix(0.13))
        .light_line_style(BLACK.mix(0.045))
        .max_light_lines(4)
        .axis_style(BLACK.mix(0.7))
        .draw()
        .map_err(draw_error)?;

    // Markers behind the data.
    for (x, _) in &chart.markers {
        ctx.draw_series(DashedLineSeries::new(
            vec![(*x, y_axis.lo), (*x, y_axis.hi)],
            5,
            4,
            MARKER_COLOUR.stroke_width(1),
        ))
        .map_err(draw_error)?;
    }

    let columns = ctx.plotting_area().dim_in_pixel().0 as usize;
    for (i, _, segs) in &drawn {
        let colour = PALETTE[i % PALETTE.len()];
        for seg in segs {
            if seg.len() == 1 {
                ctx.draw_series(std::iter::once(Circle::new(seg[0], 2, colour.filled())))
                    .map_err(draw_error)?;
            } else {
                let pts = min_max_per_column(seg, x_axis.lo, x_axis.hi, columns);
                ctx.draw_series(LineSeries::new(pts, colour.stroke_width(1)))
                    .map_err(draw_error)?;
            }
        }
    }

    // Marker labels on top, on a light box, staggered over three rows so neighbours stay legible.
    let (x_pixels, _) = ctx.plotting_area().get_pixel_range();
    for (k, (x, label)) in chart.markers.iter().enumerate() {
        if label.is_empty() {
            continue;
        }
        let (tw, th) = text_size(label, MARKER_SIZE);
        let (px, _) = ctx.backend_coord(&(*x, y_axis.hi));
        let dy = 4 + (k % 3) as i32 * (th as i32 + 5);
        let right_side = px + 4 + tw as i32 + 2 < x_pixels.end;
        let (dx, anchor) = if right_side {
            (4, HPos::Left)
        } else {
            (-4, HPos::Right)
        };
        let (bx0, bx1) = if right_side {
            (dx - 2, dx + tw as i32 + 2)
        } else {
            (dx - tw as i32 - 2, dx + 2)
        };
        let style = (FAMILY, MARKER_SIZE)
            .into_font()
            .color(&MARKER_COLOUR)
            .pos(Pos::new(anchor, VPos::Top));
        let element = EmptyElement::at((*x, y_axis.hi))
            + Rectangle::new(
                [(bx0, dy - 2), (bx1, dy + th as i32 + 2)],
                WHITE.mix(0.85).filled(),
            )
            + Text::new(label.clone(), (dx, dy), style);
        ctx.draw_series(std::iter::once(element))
            .map_err(draw_error)?;
    }

    if show_legend {
        draw_legend(&legend_panel, &drawn, caption_h + 6 + top)?;
    }
    Ok(())
}

fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    drawn: &[Drawn],
    top: u32,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let (w, h) = area.dim_in_pixel();
    let row = LEGEND_SIZE as i32 + 6;
    let text_w = w.saturating_sub(36);
    let fits = ((h.saturating_sub(top + 8)) as i32 / row).max(1) as usize;
    let shown = if drawn.len() <= fits {
        drawn.len()
    } else {
        fits - 1
    };
    let style = (FAMILY, LEGEND_SIZE).into_font().color(&TEXT_COLOUR);
    for (k, (i, series, _)) in drawn.iter().take(shown).enumerate() {
        let y = top as i32 + k as i32 * row;
        let colour = PALETTE[i % PALETTE.len()];
        area.draw(&PathElement::new(
            vec![(4, y + row / 2 - 2), (26, y + row / 2 - 2)],
            colour.stroke_width(2),
        ))
        .map_err(draw_error)?;
        let label = fit_text(&series.label, LEGEND_SIZE, text_w);
        area.draw(&Text::new(label, (32, y), style.clone()))
            .map_err(draw_error)?;
    }
    if shown < drawn.len() {
        let y = top as i32 + shown as i32 * row;
        let more = format!("… {} more", drawn.len() - shown);
        area.draw(&Text::new(more, (32, y), style))
            .map_err(draw_error)?;
    }
    Ok(())
}
