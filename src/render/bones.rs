//! The skeleton overlay (shaders/bones.wgsl): a line from each bone's parent to the bone, in
//! the overlays slot, over the models. [`BoneLines`] is a scene's line buffer, written with
//! every pose ([`super::Renderer::set_pose`]); [`BonesPass`] holds the pipelines.
use crate::anim::Skeleton;
use crate::shader_interface::layouts::BONES;
use crate::shader_interface::registry;
use glam::{Mat4, Vec3};
use std::collections::HashMap;
use wgpu::util::DeviceExt;

/// A scene's bone lines: two points a bone that has a parent, and the joints on the CPU (the
/// viewer names the bone under the pointer).
pub struct BoneLines {
    buffer: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    vertex_count: u32,
    /// (child, parent) bone indices, in the buffer's order.
    pairs: Vec<(usize, usize)>,
    /// Every bone's joint (its world translation) at the last pose.
    pub joints: Vec<Vec3>,
}

/// Two points a (child, parent) pair: the parent's joint, then the child's.
fn line_points(pairs: &[(usize, usize)], world: &[Mat4]) -> Vec<[f32; 4]> {
    let at = |b: usize| world.get(b).map_or(Vec3::ZERO, |m| m.w_axis.truncate());
    pairs
        .iter()
        .flat_map(|&(c, p)| [at(p).extend(1.0).to_array(), at(c).extend(1.0).to_array()])
        .collect()
}

impl BoneLines {
    /// Cheap (only a `Queue`): the lines of the pose whose world matrices are `world`.
    pub fn write(&mut self, queue: &wgpu::Queue, world: &[Mat4]) {
        if self.pairs.is_empty() {
            return;
        }
        let points = line_points(&self.pairs, world);
        queue.write_buffer(&self.buffer, 0, bytemuck::cast_slice(&points));
        self.joints = world.iter().map(|m| m.w_axis.truncate()).collect();
    }
}

pub struct BonesPass {
    module: wgpu::ShaderModule,
    layout: wgpu::PipelineLayout,
    lines_layout: wgpu::BindGroupLayout,
    /// One pipeline per sample count.
    pipelines: HashMap<u32, wgpu::RenderPipeline>,
}

impl BonesPass {
    /// Costly: the module and layouts (pipelines are built on first use). `frame_layout` is the
    /// model program's group 0.
    pub fn new(device: &wgpu::Device, frame_layout: &wgpu::BindGroupLayout) -> Self {
        Self::from_modules(device, frame_layout, &registry::ProgramModules::builtin())
    }

    /// Costly: as [`BonesPass::new`], with the `bones` program's module from `modules` (shader
    /// hot reload).
    pub fn from_modules(
        device: &wgpu::Device,
        frame_layout: &wgpu::BindGroupLayout,
        modules: &registry::ProgramModules,
    ) -> Self {
        let lines_layout = BONES.bind_group_layout(device, 1);
        let layout =
            registry::pipeline_layout(device, &BONES, "bones", &[frame_layout, &lines_layout]);
        BonesPass {
            module: modules.module(device, &BONES),
            layout,
            lines_layout,
            pipelines: HashMap::new(),
        }
    }

    /// Costly (needs a `Device`): the line buffer of `skel` in its rest pose; `None` for a
    /// skeleton without a bone that has a parent.
    pub fn lines(&self, device: &wgpu::Device, skel: &Skeleton) -> Option<BoneLines> {
        let pairs: Vec<(usize, usize)> = (0..skel.len())
            .filter_map(|b| skel.parent(b).map(|p| (b, p)))
            .collect();
        if pairs.is_empty() {
            return None;
        }
        let points = line_points(&pairs, skel.rest_world());
        let buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("bone lines"),
            contents: bytemuck::cast_slice(&points),
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("bone lines"),
            layout: &self.lines_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: buffer.as_entire_binding(),
            }],
        });
        Some(BoneLines {
            buffer,
            bind_group,
            vertex_count: (pairs.len() * 2) as u32,
            pairs,
            joints: skel
                .rest_world()
                .iter()
                .map(|m| m.w_axis.truncate())
                .collect(),
        })
    }

    /// Cheap: how many pipelines [`Self::prepare`] has built.
    pub fn built(&self) -> usize {
        self.pipelines.len()
    }

    /// Costly the first time for a sample count (pipeline compile), cheap after.
    pub fn prepare(&mut self, device: &wgpu::Device, samples: u32) {
        if self.pipelines.contains_key(&samples) {
            return;
        }
        let state = super::overlay::OverlayState {
            label: "bones",
            topology: wgpu::PrimitiveTopology::LineList,
            depth_compare: wgpu::CompareFunction::Always,
            blend: None,
        };
        let p = super::overlay::pipeline(device, &self.layout, &self.module, &state, samples);
        self.pipelines.insert(samples, p);
    }

    /// Cheap: records the lines into an open model-target pass (after [`Self::prepare`]).
    pub fn draw(
        &self,
        pass: &mut super::recorder::CountedRenderPass,
        frame: &wgpu::BindGroup,
        lines: &BoneLines,
        samples: u32,
    ) {
        let Some(pipeline) = self.pipelines.get(&samples) else {
            return;
        };
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, frame, &[]);
        pass.set_bind_group(1, &lines.bind_group, &[]);
        pass.draw(0..lines.vertex_count, 0..1);
    }
}
