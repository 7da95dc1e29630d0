//! `render --stage-render DIR`: a stage's light, reflection cube and LUT.
use crate::load::stage;
use crate::render::Renderer;
use crate::scene::Light;
use std::path::Path;

/// Costly: uploads the stage cube and LUT. Returns LightChr at `frame` of the light
/// animation when the folder has one. Broken files are printed as warnings (naming the file);
/// the rest is still used.
pub fn apply(renderer: &mut Renderer, dir: &Path, frame: usize) -> crate::Result<Option<Light>> {
    let s = stage::read_at(dir, frame)?;
    for e in &s.errors {
        eprintln!("warning: {e}");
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
    Ok(s.chr_light)
}
