//! Creation counters for the costly GPU objects (buffers and bind groups; pipelines are counted
//! by [`super::pipelines::ModelPipelines::created`]). Every buffer and bind group this crate
//! makes goes through these wrappers, so a test can prove that an edit created none.
//!
//! [`counts`] are process-wide: compare two snapshots taken while holding the renderer.
//! [`thread_counts`] are the calling thread's own, which other threads (a parallel test, a
//! background load) cannot disturb: the frame's statistics use those.
use std::cell::Cell;
use std::sync::atomic::{AtomicU64, Ordering};

static BUFFERS: AtomicU64 = AtomicU64::new(0);
static BIND_GROUPS: AtomicU64 = AtomicU64::new(0);

thread_local! {
    static LOCAL: Cell<Counts> = const { Cell::new(Counts { buffers: 0, bind_groups: 0 }) };
}

/// Counts one creation, process-wide (`global`) and on this thread (`local`).
fn count(global: &AtomicU64, local: impl FnOnce(&mut Counts)) {
    global.fetch_add(1, Ordering::Relaxed);
    LOCAL.with(|c| {
        let mut v = c.get();
        local(&mut v);
        c.set(v);
    });
}

fn count_buffer() {
    count(&BUFFERS, |c| c.buffers += 1);
}

fn count_bind_group() {
    count(&BIND_GROUPS, |c| c.bind_groups += 1);
}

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

/// The creations made on the calling thread so far.
pub fn thread_counts() -> Counts {
    LOCAL.with(Cell::get)
}

/// Costly (needs a `Device`): `device.create_buffer`, counted.
pub fn buffer(device: &wgpu::Device, desc: &wgpu::BufferDescriptor) -> wgpu::Buffer {
    count_buffer();
    device.create_buffer(desc)
}

/// Costly (needs a `Device`): `device.create_buffer_init`, counted.
pub fn buffer_init(device: &wgpu::Device, desc: &wgpu::util::BufferInitDescriptor) -> wgpu::Buffer {
    use wgpu::util::DeviceExt;
    count_buffer();
    device.create_buffer_init(desc)
}

/// Costly (needs a `Device`): `device.create_bind_group`, counted.
pub fn bind_group(device: &wgpu::Device, desc: &wgpu::BindGroupDescriptor) -> wgpu::BindGroup {
    count_bind_group();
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
