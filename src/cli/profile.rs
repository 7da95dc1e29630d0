//! `render --profile`: what each pass of a frame costs, printed after the image is written.
use super::render_cmd::ProfileTiming;
use crate::render::{FrameProfile, GpuScene, Renderer, Timing};
use crate::scene::{Camera, RenderSettings};

/// Costly: one extra frame measured pass by pass ([`Renderer::profile_frame`]: GPU timestamps
/// where the adapter has them, else CPU timing); prints one line per pass and the total to
/// stderr (stdout stays for the written files).
pub fn print_profile(
    renderer: &mut Renderer,
    label: &str,
    scene: &GpuScene,
    camera: &Camera,
    settings: &RenderSettings,
    timing: ProfileTiming,
) -> crate::Result<()> {
    let profile = match timing {
        ProfileTiming::Auto => renderer.profile_frame(scene, camera, settings)?,
        ProfileTiming::Gpu => renderer.profile_frame_with(scene, camera, settings, Timing::Gpu)?,
        ProfileTiming::Cpu => renderer.profile_frame_with(scene, camera, settings, Timing::Cpu)?,
    };
    eprint!("{}", table(label, &profile));
    Ok(())
}

/// The profile as printed: a header naming the timing, one line per pass, the total.
pub fn table(label: &str, profile: &FrameProfile) -> String {
    let mut out = format!(
        "profile {label} ({}x{}, {}):\n",
        profile.width,
        profile.height,
        profile.timing.describe()
    );
    for (pass, ms) in &profile.passes {
        out.push_str(&format!("  {pass:<16} {ms:>8.2} ms\n"));
    }
    out.push_str(&format!(
        "  {:<16} {:>8.2} ms\n",
        "total",
        profile.total_ms()
    ));
    out
}
