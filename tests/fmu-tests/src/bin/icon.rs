//! Renders the FMU's icon `model.png`: a ship towing a faired cable down to a body, with the
//! tether trailing behind, on a sea background. Run by `cargo xtask icon`; the result is
//! committed as `fmu-build/model.png`.

use anyhow::{Context, Result};
use plotters::prelude::*;

/// Side of the square icon [px].
const SIZE: u32 = 256;

fn main() -> Result<()> {
    let path = std::env::args().nth(1).context("usage: icon OUTPUT.png")?;
    render(&path)?;
    println!("icon: wrote {path}");
    Ok(())
}

fn render(path: &str) -> Result<()> {
    let area = BitMapBackend::new(path, (SIZE, SIZE)).into_drawing_area();
    let sky = RGBColor(225, 238, 250);
    let sea = RGBColor(24, 78, 140);
    let deep_sea = RGBColor(12, 44, 92);
    area.fill(&sky)?;
    let waterline = 78;
    // The sea darkens with depth.
    let bands = 12;
    for band in 0..bands {
        let fraction = band as f64 / (bands - 1) as f64;
        let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * fraction).round() as u8;
        let color = RGBColor(
            mix(sea.0, deep_sea.0),
            mix(sea.1, deep_sea.1),
            mix(sea.2, deep_sea.2),
        );
        let top = waterline + band * (SIZE as i32 - waterline) / bands;
        let bottom = waterline + (band + 1) * (SIZE as i32 - waterline) / bands;
        area.draw(&Rectangle::new(
            [(0, top), (SIZE as i32, bottom)],
            color.filled(),
        ))?;
    }
    // Ship: hull below the waterline's top, superstructure and mast, bow to the left.
    let hull = vec![(20, 60), (150, 60), (142, 84), (36, 84)];
    area.draw(&Polygon::new(hull, RGBColor(70, 74, 82).filled()))?;
    area.draw(&Rectangle::new(
        [(60, 42), (118, 60)],
        RGBColor(150, 156, 166).filled(),
    ))?;
    area.draw(&Rectangle::new(
        [(80, 26), (96, 42)],
        RGBColor(150, 156, 166).filled(),
    ))?;
    area.draw(&PathElement::new(
        vec![(88, 26), (88, 8)],
        RGBColor(70, 74, 82).stroke_width(3),
    ))?;
    // Faired cable from the stern to the body: a sagging curve.
    let towpoint = (146.0, 80.0);
    let body = (212.0, 200.0);
    let cable: Vec<(i32, i32)> = (0..=40)
        .map(|i| {
            let s = i as f64 / 40.0;
            let x = towpoint.0 + (body.0 - towpoint.0) * s.powf(1.6);
            let y = towpoint.1 + (body.1 - towpoint.1) * s;
            (x.round() as i32, y.round() as i32)
        })
        .collect();
    area.draw(&PathElement::new(
        cable,
        RGBColor(250, 210, 60).stroke_width(4),
    ))?;
    // Tether and array trailing from the body toward the edge.
    let tether: Vec<(i32, i32)> = (0..=30)
        .map(|i| {
            let s = i as f64 / 30.0;
            let x = body.0 - 8.0 + 60.0 * s;
            let y = body.1 + 18.0 + 6.0 * (s * std::f64::consts::PI).sin();
            (x.round() as i32, y.round() as i32)
        })
        .collect();
    area.draw(&PathElement::new(
        tether,
        RGBColor(255, 140, 40).stroke_width(3),
    ))?;
    // Towed body: a rounded fish with a tail fin.
    let (bx, by) = (body.0 as i32, body.1 as i32 + 8);
    area.draw(&Circle::new(
        (bx - 22, by),
        10,
        RGBColor(255, 196, 0).filled(),
    ))?;
    area.draw(&Rectangle::new(
        [(bx - 22, by - 10), (bx + 12, by + 10)],
        RGBColor(255, 196, 0).filled(),
    ))?;
    area.draw(&Circle::new(
        (bx + 12, by),
        10,
        RGBColor(255, 196, 0).filled(),
    ))?;
    let fin = vec![
        (bx + 14, by - 6),
        (bx + 30, by - 18),
        (bx + 30, by + 18),
        (bx + 14, by + 6),
    ];
    area.draw(&Polygon::new(fin, RGBColor(230, 150, 0).filled()))?;
    area.present()?;
    Ok(())
}
