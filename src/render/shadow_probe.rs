//! Test probes for the shadow lookup (shaders/shadow_probe.wgsl): run `shadow_factor` at world
//! points against a rendered [`ShadowPass`], or `variance_shadow` for given inputs, on the GPU
//! and read the results back. Tests compare them with [`crate::twin::shadow`].
use super::shadow::ShadowPass;
use crate::error::Result;
use crate::shader_interface::layouts::SHADOW_PROBE;
use crate::shader_interface::registry;
use glam::{Vec3, Vec4};
use wgpu::util::DeviceExt;

pub struct ShadowProbe {
    layout: wgpu::BindGroupLayout,
    lookup_layout: wgpu::BindGroupLayout,
    points: wgpu::ComputePipeline,
    vsm: wgpu::ComputePipeline,
}

impl ShadowProbe {
    /// Costly: compiles the registry's `shadow_probe` program (two compute pipelines).
    pub fn new(device: &wgpu::Device, shadow: &ShadowPass) -> Self {
        Self::from_modules(device, shadow, &registry::ProgramModules::builtin())
    }

    /// Costly: as [`ShadowProbe::new`], with the `shadow_probe` program's module from `modules`.
    pub fn from_modules(
        device: &wgpu::Device,
        _shadow: &ShadowPass,
        modules: &registry::ProgramModules,
    ) -> Self {
        let module = modules.module(device, &SHADOW_PROBE);
        let layout = SHADOW_PROBE.bind_group_layout(device, 0);
        let lookup_layout = SHADOW_PROBE.bind_group_layout(device, 1);
        let pipeline = |name: &str, entry: &str| {
            let pipeline_layout =
                registry::pipeline_layout(device, &SHADOW_PROBE, name, &[&layout, &lookup_layout]);
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(entry),
                layout: Some(&pipeline_layout),
                module: &module,
                entry_point: Some(entry),
                compilation_options: Default::default(),
                cache: None,
            })
        };
        ShadowProbe {
            points: pipeline("points", "probe_points"),
            vsm: pipeline("vsm", "probe_vsm"),
            layout,
            lookup_layout,
        }
    }

    /// Costly: `shadow_factor` at each world point: (lit fraction, moments uv, light depth).
    pub fn shadow_at(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        shadow: &ShadowPass,
        points: &[Vec3],
    ) -> Result<Vec<Vec4>> {
        let inputs: Vec<Vec4> = points.iter().map(|p| p.extend(1.0)).collect();
        self.run(device, queue, Some(shadow), &self.points, &inputs)
    }

    /// Costly: `variance_shadow(vec2(m1, m2), z)` for each (m1, m2, z).
    pub fn variance_shadow(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _shadow: &ShadowPass,
        inputs: &[Vec3],
    ) -> Result<Vec<f32>> {
        let inputs: Vec<Vec4> = inputs.iter().map(|v| v.extend(0.0)).collect();
        Ok(self
            .run(device, queue, None, &self.vsm, &inputs)?
            .into_iter()
            .map(|v| v.x)
            .collect())
    }

    fn run(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        shadow: Option<&ShadowPass>,
        pipeline: &wgpu::ComputePipeline,
        inputs: &[Vec4],
    ) -> Result<Vec<Vec4>> {
        let size = (inputs.len().max(1) * 16) as u64;
        let input = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("probe inputs"),
            contents: bytemuck::cast_slice(inputs),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let output = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("probe results"),
            size,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("probe readback"),
            size,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("shadow probe"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: input.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: output.as_entire_binding(),
                },
            ],
        });
        let lookup = shadow.map(|s| {
            let (light, moments, sampler) = s.lookup_resources();
            device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("shadow probe lookup"),
                layout: &self.lookup_layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: light.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::TextureView(moments),
                    },
                    wgpu::BindGroupEntry {
                        binding: 2,
                        resource: wgpu::BindingResource::Sampler(sampler),
                    },
                ],
            })
        });
        let mut encoder = device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_compute_pass(&Default::default());
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &bind_group, &[]);
            if let Some(lookup) = &lookup {
                pass.set_bind_group(1, lookup, &[]);
            }
            pass.dispatch_workgroups((inputs.len() as u32).div_ceil(64), 1, 1);
        }
        encoder.copy_buffer_to_buffer(&output, 0, &readback, 0, size);
        queue.submit([encoder.finish()]);
        let bytes = super::readback::map_buffer(device, &readback)?;
        Ok(bytemuck::pod_collect_to_vec::<u8, Vec4>(&bytes)
            .into_iter()
            .take(inputs.len())
            .collect())
    }
}
