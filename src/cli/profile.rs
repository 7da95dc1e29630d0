//! `render --profile`: what each pass of a frame costs, printed after the image is written.
use crate::render::{GpuScene, Renderer};
use crate::scene::{Camera, RenderSettings};

/// Costly: one extra frame with each pass submitted alone ([`Renderer::profile_frame`]);
/// prints one line per pass and the total to stderr (stdout stays for the written files).
pub fn print_profile(
    renderer: &mut Renderer,
    label: &str,
    scene: &GpuScene,
    camera: &Camera,
    settings: &RenderSettings,
) -> crate::Result<()> {
    let times = renderer.profile_frame(scene, camera, settings)?;
    eprintln!(
        "profile {label} ({}x{}, wall time per pass on the device queue):",
        settings.width, settings.height
    );
    for (pass, ms) in &times {
        eprintln!("  {pass:<16} {ms:>8.2} ms");
    }
    let total: f64 = times.iter().map(|(_, ms)| ms).sum();
    eprintln!("  {:<16} {total:>8.2} ms", "total");
    Ok(())
}
