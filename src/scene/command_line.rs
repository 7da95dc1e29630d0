//! The `render` command line that draws what the viewer shows: the viewer's "Copy as command
//! line". Cheap (text only). `tests/integration/cli.rs` parses it back and compares. It lives
//! below both front ends (the viewer writes it, `render` reads it) so neither imports the other.
use crate::scene::{Background, Camera, DebugMode, Projection, RenderSettings};
use std::path::Path;

/// `smush-viewer render INPUT -o OUTPUT …` with every option that differs from its default,
/// shell-quoted. Orthographic views keep `--ortho`, whose size `render` derives from the
/// bounds (the viewer's zoom is not an option).
pub fn render_command(
    input: Option<&Path>,
    output: &Path,
    camera: &Camera,
    s: &RenderSettings,
) -> String {
    let mut words: Vec<String> = vec!["smush-viewer".into(), "render".into()];
    if let Some(input) = input {
        words.push(input.display().to_string());
    }
    words.push("-o".into());
    words.push(output.display().to_string());
    let mut opt = |name: &str, value: String| {
        words.push(format!("--{name}"));
        if !value.is_empty() {
            words.push(value);
        }
    };
    opt("width", s.width.to_string());
    opt("height", s.height.to_string());
    let c = camera;
    opt(
        "camera",
        nums(&[c.yaw_degrees, c.pitch_degrees, c.distance]),
    );
    opt("target", nums(&c.target.to_array()));
    match c.projection {
        Projection::Perspective { fov_y_degrees } => opt("fov", nums(&[fov_y_degrees])),
        Projection::Orthographic { .. } => opt("ortho", String::new()),
    }
    if let Background::Color(rgb) = s.background {
        opt("background", hex(rgb));
    } else {
        opt("background", "transparent".into());
    }
    let (yaw, pitch) = s.light.yaw_pitch();
    opt("light", nums(&[yaw, pitch, s.light.intensity]));
    opt("light-color", nums(&s.light.color.to_array()));
    // Every stage light as drawn (they need `--stage-render`, which the caller adds).
    for (i, (_, l)) in s.stage.lights.iter().enumerate() {
        let (yaw, pitch) = l.yaw_pitch();
        opt(
            "stage-light",
            format!("{i}:{}", nums(&[yaw, pitch, l.intensity])),
        );
        opt(
            "stage-light-color",
            format!("{i}:{}", nums(&l.color.to_array())),
        );
    }
    opt("aa", s.anti_aliasing().name().to_string());
    if s.debug_mode != DebugMode::Shaded {
        opt("debug-mode", s.debug_mode.name());
    }
    let t = &s.toggles;
    let flags = [
        (!s.bloom, "no-bloom"),
        (!s.post_processing, "no-post"),
        (s.grid, "grid"),
        (s.skeleton, "skeleton"),
        (!t.diffuse, "no-diffuse"),
        (!t.specular, "no-specular"),
        (!t.emission, "no-emission"),
        (!t.rim, "no-rim"),
        (!t.vertex_color, "no-vertex-color"),
        (!t.vertex_color_scale, "no-vertex-color-scale"),
        (!t.shadows, "no-shadows"),
    ];
    for (on, name) in flags {
        if on {
            opt(name, String::new());
        }
    }
    // A word shlex cannot quote holds a NUL, which no path or number here can.
    words
        .iter()
        .map(|w| shlex::try_quote(w).map_or_else(|_| w.clone(), |q| q.into_owned()))
        .collect::<Vec<_>>()
        .join(" ")
}

/// Linear RGB as the `#rrggbb` sRGB hex `--background` parses.
fn hex(rgb: glam::Vec3) -> String {
    let byte =
        |c: f32| (crate::scene::settings::linear_to_srgb(c.clamp(0.0, 1.0)) * 255.0).round() as u8;
    format!("#{:02x}{:02x}{:02x}", byte(rgb.x), byte(rgb.y), byte(rgb.z))
}

/// Numbers joined by commas, at most 4 decimals and no trailing zeros (`45`, not
/// `45.000004`): what a person would type, close enough for every option here.
fn nums(values: &[f32]) -> String {
    values
        .iter()
        .map(|v| {
            let t = format!("{v:.4}");
            let t = t.trim_end_matches('0').trim_end_matches('.');
            if t == "-0" {
                "0".to_string()
            } else {
                t.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join(",")
}
