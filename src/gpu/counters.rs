//! Creation counters for the costly GPU objects (buffers and bind groups; pipelines are counted
//! by [`super::pipelines::ModelPipelines::created`]). Every buffer and bind group this crate
//! makes goes through these wrappers, so a test can prove that an edit created none.
//!
//! The counts are process-wide: compare two snapshots taken while holding the renderer.
use std::sync::atomic::{AtomicU64, Ordering};

static BUFFERS: AtomicU64 = AtomicU64::new(0);
static BIND_GROUPS: AtomicU64 = AtomicU64::new(0);

/// A snapshot of the counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Counts {
    pub buffers: u64,
    pub bind_groups: u64,
}

pub fn counts() -> Counts {
    Counts {
        buffers: BUFFERS.load(Ordering::Relaxed),
        bind_groups: BIND_GROUPS.load(Ordering::Relaxed),
    }
}

/// Costly (needs a `Device`): `device.create_buffer`, counted.
pub fn buffer(device: &wgpu::Device, desc: &wgpu::BufferDescriptor) -> wgpu::Buffer {
    BUFFERS.fetch_add(1, Ordering::Relaxed);
    device.create_buffer(desc)
}

/// Costly (needs a `Device`): `device.create_buffer_init`, counted.
pub fn buffer_init(device: &wgpu::Device, desc: &wgpu::util::BufferInitDescriptor) -> wgpu::Buffer {
    use wgpu::util::DeviceExt;
    BUFFERS.fetch_add(1, Ordering::Relaxed);
    device.create_buffer_init(desc)
}

/// Costly (needs a `Device`): `device.create_bind_group`, counted.
pub fn bind_group(device: &wgpu::Device, desc: &wgpu::BindGroupDescriptor) -> wgpu::BindGroup {
    BIND_GROUPS.fetch_add(1, Ordering::Relaxed);
    device.create_bind_group(desc)
}

/// Costly: a writable parameter block of `size` bytes (read-only storage in the shader, see
/// `gpu::pipelines`) and a bind group holding it alone at binding 0, both counted.
pub fn block_bind_group(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::BindGroupLayout,
    size: u64,
) -> (wgpu::Buffer, wgpu::BindGroup) {
    let buffer = self::buffer(
        device,
        &wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        },
    );
    let group = bind_group(
        device,
        &wgpu::BindGroupDescriptor {
            label: Some(label),
            layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: buffer.as_entire_binding(),
            }],
        },
    );
    (buffer, group)
}
