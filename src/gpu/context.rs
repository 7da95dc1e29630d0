//! The headless device: a Vulkan adapter without a surface, with validation errors captured.
use super::error_log::{ErrorLog, GpuError};
use crate::error::{Error, Result};
use std::sync::{Arc, Mutex};

/// The optional features the renderer asks for (those the adapter has; timestamp queries time
/// the per-pass profile). Shader validation
/// without a device (`validate-shaders`) assumes all of them.
pub const REQUESTED_FEATURES: wgpu::Features = wgpu::Features::TEXTURE_COMPRESSION_BC
    .union(wgpu::Features::POLYGON_MODE_LINE)
    .union(wgpu::Features::TEXTURE_ADAPTER_SPECIFIC_FORMAT_FEATURES)
    .union(wgpu::Features::FLOAT32_FILTERABLE)
    // The game's ClampToBorder wrap mode (material samplers).
    .union(wgpu::Features::ADDRESS_MODE_CLAMP_TO_BORDER)
    .union(wgpu::Features::ADDRESS_MODE_CLAMP_TO_ZERO)
    .union(TIMESTAMP_FEATURES);

/// The device features GPU timing needs (the per-pass profile, `render::Timing::Gpu`).
pub const TIMESTAMP_FEATURES: wgpu::Features =
    wgpu::Features::TIMESTAMP_QUERY.union(wgpu::Features::TIMESTAMP_QUERY_INSIDE_ENCODERS);

/// Device, queue and the errors wgpu reported outside an error scope.
///
/// Creating a `GpuContext` is costly (instance + adapter + device, 0.1–0.3 s on lavapipe);
/// make one and share it across every model of a batch.
pub struct GpuContext {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub adapter_info: wgpu::AdapterInfo,
    /// The adapter's downlevel flags; with `device.features()` they give the naga capabilities
    /// wgpu validates shaders with ([`GpuContext::shader_capabilities`]).
    pub downlevel: wgpu::DownlevelFlags,
    errors: Arc<Mutex<ErrorLog>>,
}

impl GpuContext {
    /// Cheap: whether the adapter rasterizes on the CPU (lavapipe, llvmpipe, SwiftShader),
    /// where per-sample work is expensive (see `scene::AntiAliasing::default_for`).
    pub fn is_software(&self) -> bool {
        self.adapter_info.device_type == wgpu::DeviceType::Cpu
    }

    /// Picks an adapter: `WGPU_BACKEND` (default: vulkan) and `WGPU_ADAPTER_NAME` (substring,
    /// case-insensitive) are honoured. No adapter → [`Error::NoAdapter`] with the fix.
    pub fn new() -> Result<Self> {
        pollster::block_on(Self::new_async())
    }

    async fn new_async() -> Result<Self> {
        let backends = wgpu::Backends::from_env().unwrap_or(wgpu::Backends::VULKAN);
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = backends;
        desc.flags = instance_flags();
        let instance = wgpu::Instance::new(desc);
        let adapter = pick_adapter(&instance, backends).await?;
        let adapter_info = adapter.get_info();
        let downlevel = adapter.get_downlevel_capabilities().flags;
        check_usable(&adapter_info, downlevel)?;
        let features = adapter.features() & REQUESTED_FEATURES;
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("smush_viewer"),
                required_features: features,
                required_limits: required_limits(&adapter.limits()),
                ..Default::default()
            })
            .await
            .map_err(|e| Error::Device(e.to_string()))?;
        let errors = capture_errors(&device);
        Ok(GpuContext {
            device,
            queue,
            adapter_info,
            downlevel,
            errors,
        })
    }

    /// Cheap: the naga capabilities wgpu validates this device's shaders with.
    pub fn shader_capabilities(&self) -> naga::valid::Capabilities {
        wgpu_naga_bridge::features_to_naga_capabilities(self.device.features(), self.downlevel)
    }

    /// Wraps a device another owner created (eframe's wgpu backend in `view`), so the viewport
    /// is drawn by the same renderer as `render`. Cheap; installs the error capture on `device`.
    pub fn from_existing(
        device: wgpu::Device,
        queue: wgpu::Queue,
        adapter_info: wgpu::AdapterInfo,
    ) -> Self {
        let errors = capture_errors(&device);
        GpuContext {
            device,
            queue,
            adapter_info,
            // The owner's adapter is not at hand; shaders are validated for a compliant device.
            downlevel: wgpu::DownlevelFlags::compliant(),
            errors,
        }
    }

    /// The errors not handed out before, each once with how often it was reported so far
    /// (deduplicated: one that recurs every frame comes out once). Tests assert this is empty.
    pub fn take_errors(&self) -> Vec<GpuError> {
        self.errors
            .lock()
            .map(|mut log| log.take_new())
            .unwrap_or_default()
    }

    /// Every distinct error since the last [`GpuContext::clear_errors`], with its count so far
    /// (also those [`GpuContext::take_errors`] handed out already).
    pub fn all_errors(&self) -> Vec<GpuError> {
        self.errors.lock().map(|log| log.all()).unwrap_or_default()
    }

    /// Forgets the errors so far, so that the next occurrence is reported again: errors another
    /// input (or test) left behind are not the next one's.
    pub fn clear_errors(&self) {
        if let Ok(mut log) = self.errors.lock() {
            log.clear();
        }
    }

    /// Errors not handed out before as a `Result`, for front ends that must fail on any.
    pub fn check_errors(&self) -> Result<()> {
        let errs = self.take_errors();
        if errs.is_empty() {
            Ok(())
        } else {
            let lines: Vec<String> = errs.iter().map(ToString::to_string).collect();
            Err(Error::Validation(lines.join("\n")))
        }
    }

    /// Blocks until all submitted GPU work is done.
    pub fn wait_idle(&self) {
        let _ = self.device.poll(wgpu::PollType::wait_indefinitely());
    }
}

/// `WGPU_ADAPTER_NAME` (substring, case-insensitive) or the best adapter: a real GPU, then
/// anything (lavapipe reports DeviceType::Cpu).
async fn pick_adapter(
    instance: &wgpu::Instance,
    backends: wgpu::Backends,
) -> Result<wgpu::Adapter> {
    let adapters = instance.enumerate_adapters(backends).await;
    let wanted = std::env::var("WGPU_ADAPTER_NAME")
        .ok()
        .map(|s| s.to_lowercase());
    let names: Vec<String> = adapters.iter().map(|a| a.get_info().name).collect();
    let adapter = match &wanted {
        Some(w) => adapters
            .into_iter()
            .find(|a| a.get_info().name.to_lowercase().contains(w)),
        None => {
            let mut sorted = adapters;
            sorted.sort_by_key(|a| match a.get_info().device_type {
                wgpu::DeviceType::DiscreteGpu => 0,
                wgpu::DeviceType::IntegratedGpu => 1,
                wgpu::DeviceType::VirtualGpu => 2,
                wgpu::DeviceType::Cpu => 3,
                wgpu::DeviceType::Other => 4,
            });
            sorted.into_iter().next()
        }
    };
    adapter.ok_or_else(|| {
        let detail = match (&wanted, names.is_empty()) {
            (Some(w), false) => format!(
                " matching WGPU_ADAPTER_NAME='{w}' (found: {})",
                names.join(", ")
            ),
            (Some(w), true) => {
                format!(" matching WGPU_ADAPTER_NAME='{w}' (backends {backends:?})")
            }
            (None, _) => format!(" (backends {backends:?})"),
        };
        Error::NoAdapter { detail }
    })
}

/// Refuses adapters the renderer cannot run on, before a device is made.
fn check_usable(info: &wgpu::AdapterInfo, downlevel: wgpu::DownlevelFlags) -> Result<()> {
    if info.backend == wgpu::Backend::Gl {
        // wgpu's GL backend lacks what the pipelines need and fails with a page of
        // validation errors: as unusable as no adapter at all.
        return Err(Error::UnusableBackend {
            adapter: info.name.clone(),
        });
    }
    if !downlevel.contains(wgpu::DownlevelFlags::VERTEX_STORAGE) {
        // The parameter blocks are storage buffers (see the `gpu::pipelines` module docs).
        return Err(Error::Device(format!(
            "{} ({:?}) has no storage buffers in vertex shaders; use the Vulkan, Metal or \
             DX12 backend (WGPU_BACKEND)",
            info.name, info.backend
        )));
    }
    Ok(())
}

/// Errors wgpu reports outside an error scope, kept for [`GpuContext::take_errors`]; each
/// distinct message is logged once, when it first occurs.
fn capture_errors(device: &wgpu::Device) -> Arc<Mutex<ErrorLog>> {
    let errors = Arc::new(Mutex::new(ErrorLog::default()));
    let sink = errors.clone();
    device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
        let message = super::error_log::one_line(&e.to_string());
        let new = sink.lock().map(|mut log| log.record(message.clone()));
        if new.unwrap_or(true) {
            log::error!("wgpu: {message}");
        }
    }));
    errors
}

/// Call once at start-up, before any thread exists. Without a usable `XDG_RUNTIME_DIR`
/// (containers, CI) Mesa's Vulkan device-select layer tries to reach a Wayland compositor and
/// libwayland prints `error: XDG_RUNTIME_DIR is invalid or not set` for every instance; the
/// layer only orders GPUs by the compositor's, so it is switched off (`NODEVICE_SELECT=1`)
/// when there is no compositor to ask. An explicit `NODEVICE_SELECT` is left alone.
pub fn quiet_headless_env() {
    let runtime_dir_ok = std::env::var_os("XDG_RUNTIME_DIR")
        .map(std::path::PathBuf::from)
        .is_some_and(|d| d.is_absolute() && d.is_dir());
    if !runtime_dir_ok && std::env::var_os("NODEVICE_SELECT").is_none() {
        std::env::set_var("NODEVICE_SELECT", "1");
    }
}

/// The default limits raised where the material model needs more: 16 material textures and
/// samplers plus the shadow map's, and the largest texture the adapter allows. The viewer
/// asks eframe for the same limits.
pub fn required_limits(adapter: &wgpu::Limits) -> wgpu::Limits {
    let mut l = wgpu::Limits::default().using_resolution(adapter.clone());
    l.max_sampled_textures_per_shader_stage =
        adapter.max_sampled_textures_per_shader_stage.clamp(16, 32);
    l.max_samplers_per_shader_stage = adapter.max_samplers_per_shader_stage.clamp(16, 32);
    l
}

/// wgpu's build-config flags without [`wgpu::InstanceFlags::DEBUG`] unless `WGPU_DEBUG=1`.
/// In a debug build DEBUG makes naga write SPIR-V line info, and each line number is found by
/// counting the newlines before it (quadratic in shader size): ≈ 100 ms of the dev build's
/// warm-cache cold start for the model shader. Release builds never set it. VALIDATION stays
/// as the build config has it (it only matters where a Vulkan validation layer is installed).
fn instance_flags() -> wgpu::InstanceFlags {
    (wgpu::InstanceFlags::from_build_config() - wgpu::InstanceFlags::DEBUG).with_env()
}

#[cfg(test)]
mod tests {
    #[test]
    fn shader_debug_info_is_off_unless_asked_for() {
        let flags = super::instance_flags();
        match std::env::var("WGPU_DEBUG") {
            Ok(v) if v != "0" => assert!(flags.contains(wgpu::InstanceFlags::DEBUG)),
            _ => assert!(!flags.contains(wgpu::InstanceFlags::DEBUG)),
        }
    }
}
