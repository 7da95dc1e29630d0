//! GPU skinning (shaders/skinning.wgsl): the frame's compute slot moves every skinned mesh's
//! Position0/Normal0/Tangent0 by its bone influences, straight into the mesh's vertex buffer,
//! then recomputes `RENORMAL_` meshes' normals from their adjacency. The shadow and model
//! passes read those buffers unchanged, so nothing else knows a mesh is animated.
//!
//! Costs: [`SkinningPipelines::new`] and [`SkinningJob::new`] are costly (need a `Device`);
//! [`SkinningJob::write_pose`] is cheap (one `Queue` write of 128 bytes a bone). The job
//! dispatches only in frames after a new pose: a still frame records nothing.
//!
//! Rigid meshes (a parent bone, no weights) are not here: a pose rewrites their mesh block's
//! matrix instead ([`GpuMesh::write_transform`]).
use super::recorder::Recorder;
use super::ComputeJob;
use crate::anim::{Binding, Pose};
use crate::gpu::mesh::{GpuMesh, Vertex};
use crate::scene::Mesh;
use crate::shader_interface::bindings::skinning::{Bone, Influence, SkinParams, SourceVertex};
use crate::shader_interface::layouts::SKINNING;
use crate::shader_interface::registry;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use wgpu::util::DeviceExt;

const WORKGROUP: u32 = 64;

/// The `skin` and `renormal` pipelines with their layouts.
pub struct SkinningPipelines {
    bones_layout: wgpu::BindGroupLayout,
    mesh_layout: wgpu::BindGroupLayout,
    skin: wgpu::ComputePipeline,
    renormal: wgpu::ComputePipeline,
}

impl SkinningPipelines {
    /// Costly: two compute pipelines from the `skinning` program's `module`.
    pub fn new(device: &wgpu::Device, module: &wgpu::ShaderModule) -> Self {
        let bones_layout = SKINNING.bind_group_layout(device, 0);
        let mesh_layout = SKINNING.bind_group_layout(device, 1);
        let pipeline = |name: &str| {
            let layout =
                registry::pipeline_layout(device, &SKINNING, name, &[&bones_layout, &mesh_layout]);
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(name),
                layout: Some(&layout),
                module,
                entry_point: Some(name),
                compilation_options: Default::default(),
                cache: None,
            })
        };
        SkinningPipelines {
            skin: pipeline("skin"),
            renormal: pipeline("renormal"),
            bones_layout,
            mesh_layout,
        }
    }
}

/// One skinned mesh's dispatch.
struct SkinnedMesh {
    bind_group: wgpu::BindGroup,
    vertex_count: u32,
    renormal: bool,
}

/// The skinning of one uploaded scene: its bone block and its skinned meshes.
pub struct SkinningJob {
    pipelines: Arc<SkinningPipelines>,
    bones: wgpu::Buffer,
    bone_count: usize,
    bones_group: wgpu::BindGroup,
    meshes: Vec<SkinnedMesh>,
    /// A pose was written and not yet dispatched.
    pending: AtomicBool,
}

fn pad3(m: glam::Mat3) -> [[f32; 4]; 4] {
    [
        m.x_axis.extend(0.0).to_array(),
        m.y_axis.extend(0.0).to_array(),
        m.z_axis.extend(0.0).to_array(),
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn storage(device: &wgpu::Device, label: &str, contents: &[u8]) -> wgpu::Buffer {
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents,
        usage: wgpu::BufferUsages::STORAGE,
    })
}

impl SkinningJob {
    /// Costly (needs a `Device`): the buffers and bind groups of every skinned mesh of `meshes`
    /// (each with its upload and the interleaved vertices it was uploaded from); `None` when
    /// none is skinned. The vertex buffers start in the bind pose, so a scene never posed
    /// draws as stored.
    pub fn new(
        device: &wgpu::Device,
        pipelines: Arc<SkinningPipelines>,
        bone_count: usize,
        meshes: &[(&Mesh, &GpuMesh, &[Vertex])],
    ) -> Option<SkinningJob> {
        let mut skinned = Vec::new();
        for (mesh, gpu, vertices) in meshes {
            let Binding::Skinned(inf) = &mesh.binding else {
                continue;
            };
            let n = mesh.positions.len();
            if n == 0 || inf.bones.len() != n {
                continue;
            }
            let source: Vec<SourceVertex> = vertices
                .iter()
                .map(|v| SourceVertex {
                    position: [v.position[0], v.position[1], v.position[2], 1.0],
                    normal: [v.normal[0], v.normal[1], v.normal[2], 0.0],
                    tangent: v.tangent,
                })
                .collect();
            let influences: Vec<Influence> = inf
                .bones
                .iter()
                .zip(&inf.weights)
                .map(|(b, w)| Influence {
                    bones: *b,
                    weights: *w,
                })
                .collect();
            let adjacency: Vec<i32> = match &mesh.adjacency {
                Some(a) if a.len() >= n * 18 => a.iter().map(|&i| i32::from(i)).collect(),
                _ => vec![-1; 18],
            };
            let params = SkinParams {
                vertex_count: n as u32,
                stride: (std::mem::size_of::<Vertex>() / 4) as u32,
                bone_count: bone_count as u32,
                _pad: 0,
            };
            let params = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("skin params"),
                contents: bytemuck::bytes_of(&params),
                usage: wgpu::BufferUsages::UNIFORM,
            });
            let source = storage(device, "skin source", bytemuck::cast_slice(&source));
            let influences = storage(device, "skin influences", bytemuck::cast_slice(&influences));
            let adjacency_buffer = storage(
                device,
                "renormal adjacency",
                bytemuck::cast_slice(&adjacency),
            );
            let entries = [
                params.as_entire_binding(),
                source.as_entire_binding(),
                influences.as_entire_binding(),
                gpu.vertex_buffer.as_entire_binding(),
                adjacency_buffer.as_entire_binding(),
            ];
            let entries: Vec<wgpu::BindGroupEntry> = entries
                .into_iter()
                .enumerate()
                .map(|(i, resource)| wgpu::BindGroupEntry {
                    binding: i as u32,
                    resource,
                })
                .collect();
            skinned.push(SkinnedMesh {
                bind_group: device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some(&mesh.name),
                    layout: &pipelines.mesh_layout,
                    entries: &entries,
                }),
                vertex_count: n as u32,
                renormal: mesh.adjacency.as_ref().is_some_and(|a| a.len() >= n * 18),
            });
        }
        if skinned.is_empty() {
            return None;
        }
        let bones = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("pose"),
            size: (bone_count.max(1) * std::mem::size_of::<Bone>()) as u64,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bones_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("pose"),
            layout: &pipelines.bones_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: bones.as_entire_binding(),
            }],
        });
        Some(SkinningJob {
            pipelines,
            bones,
            bone_count,
            bones_group,
            meshes: skinned,
            pending: AtomicBool::new(false),
        })
    }

    /// Cheap (only a `Queue`): the pose the next frame skins with (one write, 128 bytes a bone).
    /// A pose with fewer bones than the skeleton leaves the rest at their last value.
    pub fn write_pose(&self, queue: &wgpu::Queue, pose: &Pose) {
        let bones: Vec<Bone> = pose
            .skinning
            .iter()
            .zip(&pose.skinning_normal)
            .take(self.bone_count)
            .map(|(m, n)| Bone {
                skinning: m.to_cols_array_2d(),
                normal: pad3(*n),
            })
            .collect();
        if !bones.is_empty() {
            queue.write_buffer(&self.bones, 0, bytemuck::cast_slice(&bones));
            self.pending.store(true, Ordering::Release);
        }
    }

    /// How many meshes the job skins.
    pub fn mesh_count(&self) -> usize {
        self.meshes.len()
    }
}

impl ComputeJob for SkinningJob {
    fn label(&self) -> &str {
        "skinning"
    }

    fn pending(&self) -> bool {
        self.pending.load(Ordering::Acquire)
    }

    fn encode(&self, encoder: &mut Recorder) {
        if !self.pending.swap(false, Ordering::AcqRel) {
            return;
        }
        let mut pass = encoder.compute_pass("skinning");
        pass.set_bind_group(0, &self.bones_group, &[]);
        pass.set_pipeline(&self.pipelines.skin);
        for m in &self.meshes {
            pass.set_bind_group(1, &m.bind_group, &[]);
            pass.dispatch_workgroups(m.vertex_count.div_ceil(WORKGROUP), 1, 1);
        }
        drop(pass);
        // Renormal reads every skinned position: a pass of its own, after all of skinning.
        // With both in one pass the CPU-twin test saw vertex 0 of a RENORMAL_ mesh keep its
        // bind-pose x on lavapipe, although wgpu should order the two dispatches; two passes
        // made it exact (cause not pinned down).
        let mut pass = encoder.compute_pass("renormal");
        pass.set_pipeline(&self.pipelines.renormal);
        for m in self.meshes.iter().filter(|m| m.renormal) {
            pass.set_bind_group(1, &m.bind_group, &[]);
            pass.dispatch_workgroups(m.vertex_count.div_ceil(WORKGROUP), 1, 1);
        }
    }
}

impl super::Renderer {
    /// Costly (waits for the GPU): a skinned mesh's vertices as the last frame left them, for
    /// tests against the CPU twin. Only skinned meshes' vertex buffers can be copied (another
    /// mesh's is a wgpu validation error).
    pub fn read_vertices(&self, mesh: &GpuMesh) -> crate::error::Result<Vec<Vertex>> {
        let device = &self.ctx.device;
        let size = mesh.vertex_buffer.size();
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("vertex readback"),
            size,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = device.create_command_encoder(&Default::default());
        encoder.copy_buffer_to_buffer(&mesh.vertex_buffer, 0, &readback, 0, size);
        self.ctx.queue.submit([encoder.finish()]);
        let bytes = super::readback::map_buffer(device, &readback)?;
        Ok(bytemuck::pod_collect_to_vec(&bytes))
    }
}
