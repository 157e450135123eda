//! SVG charts drawn with plotters: victories per game per agent (bars with standard-error whiskers)
//! and mean victories against configuration (lines).

use anyhow::{Result, anyhow};
use plotters::prelude::*;

use super::analysis::{Analysis, ConfigAnalysis};

const COLOURS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

fn colour(i: usize) -> RGBColor {
    COLOURS[i % COLOURS.len()]
}

fn draw_error<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow!("cannot draw chart: {e:?}")
}

/// Grouped bars: one group per game, one bar per agent, height the victory rate in percent.
pub fn win_rate_bars(c: &ConfigAnalysis) -> Result<String> {
    let games = c.games();
    let agents = c.agents();
    let width = (110 + 70 * games.len() as u32).max(640);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let n = games.len().max(1) as f64;
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("Victories per game, configuration {}", c.config), ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(-0.5f64..n - 0.5, 0f64..105f64)
            .map_err(draw_error)?;
        let label = |x: &f64| {
            let i = x.round();
            if (x - i).abs() < 1e-6 && i >= 0.0 {
                games.get(i as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        };
        chart
            .configure_mesh()
            .disable_x_mesh()
            .light_line_style(WHITE)
            .y_labels(11)
            .x_labels(games.len().max(1))
            .x_label_formatter(&label)
            .y_desc("victories (%)")
            .draw()
            .map_err(draw_error)?;
        let k = agents.len().max(1) as f64;
        let slot = 0.8 / k;
        for (j, agent) in agents.iter().enumerate() {
            let col = colour(j);
            let mut bars = Vec::new();
            let mut whiskers = Vec::new();
            for (i, g) in games.iter().enumerate() {
                let Some(cell) = c.cell(g, agent).filter(|c| c.runs > 0) else { continue };
                let x0 = i as f64 - 0.4 + j as f64 * slot;
                let (pct, se) = (100.0 * cell.wins.mean, 100.0 * cell.wins.std_err);
                bars.push(Rectangle::new([(x0 + 0.05 * slot, 0.0), (x0 + 0.95 * slot, pct)], col.filled()));
                let xc = x0 + slot / 2.0;
                if se > 0.0 {
                    whiskers
                        .push(PathElement::new(vec![(xc, (pct - se).max(0.0)), (xc, (pct + se).min(100.0))], BLACK));
                }
            }
            chart
                .draw_series(bars)
                .map_err(draw_error)?
                .label(agent.as_str())
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], col.filled()));
            chart.draw_series(whiskers).map_err(draw_error)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(draw_error)?;
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}

/// One line per agent: its mean victory rate over games at each configuration.
pub fn win_rate_lines(a: &Analysis) -> Result<String> {
    let configs: Vec<&str> = a.configs.iter().map(|c| c.config.as_str()).collect();
    let width = (110 + 110 * configs.len() as u32).max(640);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(draw_error)?;
        let n = configs.len().max(1) as f64;
        let mut chart = ChartBuilder::on(&root)
            .caption("Mean victories over games, per configuration", ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(-0.5f64..n - 0.5, 0f64..105f64)
            .map_err(draw_error)?;
        let label = |x: &f64| {
            let i = x.round();
            if (x - i).abs() < 1e-6 && i >= 0.0 {
                configs.get(i as usize).map(|s| s.to_string()).unwrap_or_default()
            } else {
                String::new()
            }
        };
        chart
            .configure_mesh()
            .light_line_style(WHITE)
            .y_labels(11)
            .x_labels(configs.len().max(1))
            .x_label_formatter(&label)
            .y_desc("victories (%)")
            .draw()
            .map_err(draw_error)?;
        for (j, agent) in a.agents.iter().enumerate() {
            let col = colour(j);
            let points: Vec<(f64, f64)> = a
                .configs
                .iter()
                .enumerate()
                .filter_map(|(i, c)| c.mean_win_rate(agent).map(|(m, _)| (i as f64, 100.0 * m)))
                .collect();
            chart
                .draw_series(LineSeries::new(points.clone(), col.stroke_width(2)))
                .map_err(draw_error)?
                .label(agent.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], col.stroke_width(2)));
            chart.draw_series(points.into_iter().map(|p| Circle::new(p, 4, col.filled()))).map_err(draw_error)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(draw_error)?;
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}
