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

/// The profile as printed: a header naming the timing and the frames measured, one line per
/// pass (its share in pass floors, then milliseconds), the total, the shadow redraw and the
/// floor itself, then what the frame recorded (counts, no clock).
pub fn table(label: &str, profile: &FrameProfile) -> String {
    let mut out = format!(
        "profile {label} ({}x{}, {}; median of {} steady frames after {} warm-up):\n",
        profile.width,
        profile.height,
        profile.timing.describe(),
        profile.frames,
        crate::render::view_builder::WARM_UP,
    );
    let row = |name: &str, ms: f64| {
        format!(
            "  {name:<16} {:>7.1} floors {ms:>9.2} ms\n",
            profile.floors(ms)
        )
    };
    for (pass, ms) in &profile.passes {
        out.push_str(&row(pass, *ms));
    }
    out.push_str(&row("total", profile.total_ms()));
    if let Some(ms) = profile.shadow_redraw_ms {
        out.push_str(&format!(
            "  shadow redraw (only when what casts or the light moves; not in the total): {ms:.2} ms\n"
        ));
    }
    out.push_str(&format!(
        "  pass floor (a trivial fullscreen pass at this size): {:.2} ms\n",
        profile.floor_ms
    ));
    out.push_str("counts of a steady frame:\n");
    out.push_str(&profile.stats.table());
    out
}
