//! The built-in WGSL, composed from `shaders/`: each module is `common.wgsl` followed by its own
//! file (plain concatenation keeps line numbers easy to map back).

/// (file name, source) of each piece.
pub const COMMON: (&str, &str) = ("common.wgsl", include_str!("../../shaders/common.wgsl"));
pub const MODEL_BINDINGS: (&str, &str) = (
    "model_bindings.wgsl",
    include_str!("../../shaders/model_bindings.wgsl"),
);
pub const MATERIAL_MODEL: (&str, &str) = (
    "material_model.wgsl",
    include_str!("../../shaders/material_model.wgsl"),
);
pub const MODEL: (&str, &str) = ("model.wgsl", include_str!("../../shaders/model.wgsl"));
pub const BLOOM: (&str, &str) = ("bloom.wgsl", include_str!("../../shaders/bloom.wgsl"));
pub const POST: (&str, &str) = ("post.wgsl", include_str!("../../shaders/post.wgsl"));

/// The modules the renderer builds, each as the list of pieces it is made of.
pub const MODEL_MODULE: &[(&str, &str)] = &[COMMON, MODEL_BINDINGS, MATERIAL_MODEL, MODEL];
pub const BLOOM_MODULE: &[(&str, &str)] = &[COMMON, BLOOM];
pub const POST_MODULE: &[(&str, &str)] = &[COMMON, POST];
pub const MODULES: [&[(&str, &str)]; 3] = [MODEL_MODULE, BLOOM_MODULE, POST_MODULE];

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
