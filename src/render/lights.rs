//! The frame bind group (group 0): the frame block and, beside it, the scene's light array,
//! LightChr then the stage's LightStg0.. with no fixed count (shaders/frame.wgsl
//! `DirectionalLight`). A mesh's light set indexes it (shaders/model_bindings.wgsl
//! `mesh_light`).
use super::frame::FrameUniforms;
use crate::scene::{Camera, Light, RenderSettings};
use crate::shader_interface::frame::DirectionalLight;

/// One view's frame block, light array and the bind group over both.
pub struct FrameBlock {
    pub(super) buffer: wgpu::Buffer,
    lights: wgpu::Buffer,
    /// How many lights `lights` holds room for.
    capacity: usize,
    /// The entries written each frame, kept so that a frame allocates nothing.
    scratch: Vec<DirectionalLight>,
    pub(super) bind_group: wgpu::BindGroup,
}

fn light_entry(light: &Light) -> DirectionalLight {
    DirectionalLight {
        direction: light.direction.normalize_or_zero().extend(0.0).to_array(),
        color: (light.color * light.intensity).extend(1.0).to_array(),
    }
}

/// The light array a frame of `settings` uses: LightChr, then each stage light in order.
pub fn light_array(settings: &RenderSettings) -> impl Iterator<Item = DirectionalLight> + '_ {
    std::iter::once(&settings.light)
        .chain(settings.stage.lights.iter().map(|(_, l)| l))
        .map(light_entry)
}

impl FrameBlock {
    /// Costly (needs a `Device`): buffers for the frame block and `capacity` lights (at least
    /// one) and their bind group.
    pub fn new(device: &wgpu::Device, layout: &wgpu::BindGroupLayout, capacity: usize) -> Self {
        let capacity = capacity.max(1);
        let storage = |label: &str, size: usize| {
            crate::gpu::counters::buffer(
                device,
                &wgpu::BufferDescriptor {
                    label: Some(label),
                    size: size as u64,
                    usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                },
            )
        };
        let buffer = storage("frame", std::mem::size_of::<FrameUniforms>());
        let lights = storage("lights", capacity * std::mem::size_of::<DirectionalLight>());
        let bind_group = crate::gpu::counters::bind_group(
            device,
            &wgpu::BindGroupDescriptor {
                label: Some("frame"),
                layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: buffer.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: lights.as_entire_binding(),
                    },
                ],
            },
        );
        FrameBlock {
            buffer,
            lights,
            capacity,
            scratch: Vec::with_capacity(capacity),
            bind_group,
        }
    }

    /// Writes a frame's block and lights: cheap (`Queue` writes) while the lights fit; costly
    /// (new buffers and bind group, `Device`) the first time a stage has more lights than the
    /// view held room for. The array is bound whole, so the shader's `arrayLength` is the
    /// capacity: entries past the scene's lights repeat LightChr, which is what a light set
    /// the scene lacks falls back to anyway.
    pub fn write(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        layout: &wgpu::BindGroupLayout,
        camera: &Camera,
        settings: &RenderSettings,
        size: (u32, u32),
    ) {
        let count = 1 + settings.stage.lights.len();
        if count > self.capacity {
            *self = FrameBlock::new(device, layout, count);
        }
        self.scratch.clear();
        self.scratch.extend(light_array(settings));
        self.scratch
            .resize(self.capacity, light_entry(&settings.light));
        let block = FrameUniforms::new(camera, settings, size);
        queue.write_buffer(&self.buffer, 0, bytemuck::bytes_of(&block));
        queue.write_buffer(&self.lights, 0, bytemuck::cast_slice(&self.scratch));
    }
}
