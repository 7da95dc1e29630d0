//! The built-in WGSL, composed from `shaders/`: each module is `common.wgsl` followed by its own
//! file (plain concatenation keeps line numbers easy to map back).

/// (file name, source) of each piece.
pub const COMMON: (&str, &str) = ("common.wgsl", include_str!("../../shaders/common.wgsl"));
pub const MODEL: (&str, &str) = ("model.wgsl", include_str!("../../shaders/model.wgsl"));
pub const BLOOM: (&str, &str) = ("bloom.wgsl", include_str!("../../shaders/bloom.wgsl"));
pub const POST: (&str, &str) = ("post.wgsl", include_str!("../../shaders/post.wgsl"));
pub const PREFILTER: (&str, &str) = (
    "prefilter.wgsl",
    include_str!("../../shaders/prefilter.wgsl"),
);
/// The variance shadow lookup, an include piece for shading modules (group 3 bindings).
pub const SHADOW_COMMON: (&str, &str) = (
    "shadow_common.wgsl",
    include_str!("../../shaders/shadow_common.wgsl"),
);
pub const SHADOW: (&str, &str) = ("shadow.wgsl", include_str!("../../shaders/shadow.wgsl"));
pub const SHADOW_PROBE: (&str, &str) = (
    "shadow_probe.wgsl",
    include_str!("../../shaders/shadow_probe.wgsl"),
);

/// The modules the renderer builds, each as the list of pieces it is made of.
pub const MODULES: [&[(&str, &str)]; 3] = [&[COMMON, MODEL], &[COMMON, BLOOM], &[COMMON, POST]];

pub fn compose(pieces: &[(&str, &str)]) -> String {
    let mut s = String::new();
    for (_, src) in pieces {
        s.push_str(src);
        if !src.ends_with('\n') {
            s.push('\n');
        }
    }
    s
}

/// Costly (needs a `Device`): parses and validates the WGSL and creates the module.
pub fn create_module(
    device: &wgpu::Device,
    label: &str,
    pieces: &[(&str, &str)],
) -> wgpu::ShaderModule {
    device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(compose(pieces).into()),
    })
}
