//! `render --stage-render DIR`: a stage's light, reflection cube and LUT.
use super::error::CliError;
use super::render_cmd::{LightDir, RenderArgs};
use crate::load::stage;
use crate::render::Renderer;
use crate::scene::{Light, StageLighting};
use glam::Vec3;
use std::path::Path;

/// Costly: uploads the stage cube and LUT. Returns LightChr at `frame` of the light
/// animation when the folder has one, and the stage lights and scene parameters. A file of the
/// folder that cannot be used (an unreadable light animation or one without lights, a cube
/// that is not a square cube map, a LUT of the wrong size) is an error naming it, exit 1, as
/// the same file through `--lut` is: a render without it would not be the stage's.
pub fn apply(
    renderer: &mut Renderer,
    dir: &Path,
    frame: usize,
) -> crate::Result<(Option<Light>, StageLighting)> {
    let mut s = stage::read_at(dir, frame)?;
    if !s.errors.is_empty() {
        let first = s.errors.remove(0);
        for e in &s.errors {
            super::logging::error_line(&e.to_string());
        }
        return Err(first);
    }
    for w in &s.warnings {
        eprintln!("warning: {w}");
    }
    if let Some(cube) = &s.reflection_cube {
        renderer.set_stage_cube(cube)?;
    }
    if let Some(lut) = &s.lut {
        renderer.set_lut(lut)?;
    }
    if s.chr_light.is_none()
        && s.reflection_cube.is_none()
        && s.lut.is_none()
        && s.errors.is_empty()
    {
        eprintln!(
            "warning: {}: no light/light00.nuanmb, reflection_cubemap.nutexb or color_grading_lut.nutexb found",
            dir.display()
        );
    }
    Ok((s.chr_light, s.lighting()))
}

/// `--stage-light N:YAW,PITCH[,INTENSITY]`.
pub fn parse_stage_light(s: &str) -> Result<(usize, LightDir), String> {
    let (n, rest) = index_and(s, "N:YAW,PITCH[,INTENSITY]")?;
    Ok((n, super::render_cmd::parse_light(rest)?))
}

/// `--stage-light-color N:R,G,B`.
pub fn parse_stage_light_color(s: &str) -> Result<(usize, Vec3), String> {
    let (n, rest) = index_and(s, "N:R,G,B")?;
    Ok((n, super::render_cmd::parse_light_color(rest)?))
}

fn index_and<'a>(s: &'a str, form: &str) -> Result<(usize, &'a str), String> {
    let bad = || format!("'{s}': expected {form} (N = the LightStg number)");
    let (n, rest) = s.split_once(':').ok_or_else(bad)?;
    let n = n.trim().parse::<usize>().map_err(|_| bad())?;
    Ok((n, rest))
}

/// The stage's lights with `--stage-light` / `--stage-light-color` applied (an N the stage
/// lacks was refused by [`check_overrides`]).
pub fn lighting_for(args: &RenderArgs) -> StageLighting {
    let mut stage = args.stage.clone();
    for (n, d) in &args.stage_light {
        if let Some((_, l)) = stage.lights.get_mut(*n) {
            l.direction = Light::direction_from_yaw_pitch(d.yaw, d.pitch);
            if let Some(i) = d.intensity {
                l.intensity = i;
            }
        }
    }
    for (n, c) in &args.stage_light_color {
        if let Some((_, l)) = stage.lights.get_mut(*n) {
            l.color = *c;
        }
    }
    stage
}

/// Refuses a `--stage-light` or `--stage-light-color` for a light the stage does not have.
pub fn check_overrides(args: &RenderArgs) -> Result<(), CliError> {
    let count = args.stage.lights.len();
    let named = args.stage_light.iter().map(|(n, _)| *n);
    let named = named.chain(args.stage_light_color.iter().map(|(n, _)| *n));
    match named.max() {
        Some(n) if n >= count => Err(CliError::StageLight { index: n, count }),
        _ => Ok(()),
    }
}
