//! The built-in WGSL, composed from `shaders/`: each module is `common.wgsl` followed by its own
//! file (plain concatenation keeps line numbers easy to map back).
use crate::validate::shaders::ShaderSet;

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
pub const MODEL_MODULE: &[(&str, &str)] =
    &[COMMON, SHADOW_COMMON, MODEL_BINDINGS, MATERIAL_MODEL, MODEL];
pub const BLOOM_MODULE: &[(&str, &str)] = &[COMMON, BLOOM];
pub const POST_MODULE: &[(&str, &str)] = &[COMMON, POST];
pub const MODULES: [&[(&str, &str)]; 3] = [MODEL_MODULE, BLOOM_MODULE, POST_MODULE];

/// The module names, in [`MODULES`] order (hot reload and `validate-shaders` use them).
pub const MODULE_NAMES: [&str; 3] = ["model", "bloom", "post"];

/// Cheap: the built-in shaders as a [`ShaderSet`] (for validation and hot reload).
pub fn builtin_set() -> ShaderSet {
    let named: Vec<(&str, &[(&str, &str)])> = MODULE_NAMES
        .iter()
        .zip(MODULES.iter())
        .map(|(n, m)| (*n, *m))
        .collect();
    ShaderSet::from_parts(&named)
}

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

/// Error scopes for validation, internal (backend compile) and out-of-memory errors, so a
/// shader wgpu refuses becomes an error instead of reaching the uncaptured-error handler.
/// Error scopes belong to the calling thread: create what they should catch on this thread.
pub fn push_scopes(device: &wgpu::Device) -> [wgpu::ErrorScopeGuard; 3] {
    [
        device.push_error_scope(wgpu::ErrorFilter::OutOfMemory),
        device.push_error_scope(wgpu::ErrorFilter::Internal),
        device.push_error_scope(wgpu::ErrorFilter::Validation),
    ]
}

/// Pops [`push_scopes`] (innermost first); the errors they caught, joined.
pub fn pop_scopes(scopes: [wgpu::ErrorScopeGuard; 3]) -> Result<(), String> {
    let mut errors = Vec::new();
    for scope in scopes.into_iter().rev() {
        if let Some(e) = pollster::block_on(scope.pop()) {
            errors.push(e.to_string());
        }
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(errors.join("\n"))
    }
}
