//! The built-in WGSL lives in the shader registry (`crate::shader_interface`: composed at
//! build time, one entry per program); this module keeps the wgpu error scopes that creating
//! shaders and pipelines from a user's WGSL runs inside.
use crate::validate::shaders::ShaderSet;

/// Cheap: the built-in shaders as a [`ShaderSet`] (for validation and hot reload).
pub fn builtin_set() -> ShaderSet {
    ShaderSet::builtin()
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

/// Pops [`push_scopes`] (innermost first); the errors they caught, joined as text: the caller
/// adds which model, material, texture or shader program it was and reports it as a warning or
/// a shader diagnostic, both text.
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

/// Runs `f` inside [`push_scopes`], so a wgpu error it causes is returned with its result
/// instead of reaching the uncaptured-error handler: the caller says which model, material or
/// texture it came from. Cheap beyond `f` (the scopes are popped synchronously on native).
pub fn scoped<T>(device: &wgpu::Device, f: impl FnOnce() -> T) -> (T, Option<String>) {
    let scopes = push_scopes(device);
    let value = f();
    (value, pop_scopes(scopes).err())
}
