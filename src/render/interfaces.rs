//! The pipelines the renderer builds, with the bind group layout entries each is created
//! with: the binding check (validate-shaders, the tests and hot reload) compares the WGSL's
//! `@group/@binding` declarations with exactly these. Cheap (plain data, no `Device`).
use crate::gpu::{material, mesh, pipelines};
use crate::render::{bloom, frame::FrameUniforms, post};
use crate::validate::bindings::PipelineInterface;

pub fn pipeline_interfaces() -> Vec<PipelineInterface> {
    let frame = pipelines::frame_layout_entries(std::mem::size_of::<FrameUniforms>() as u64);
    let mut v = vec![PipelineInterface {
        label: "model".into(),
        module: "model".into(),
        entry_points: vec!["vs_main".into(), "fs_main".into(), "fs_debug".into()],
        groups: vec![
            frame,
            mesh::bind_group_layout_entries(),
            material::bind_group_layout_entries(),
            super::shadow::ShadowPass::lookup_layout_entries().to_vec(),
        ],
    }];
    for (entry, combined) in bloom::PIPELINES {
        v.push(PipelineInterface {
            label: format!("bloom {entry}"),
            module: "bloom".into(),
            entry_points: vec!["vs_main".into(), entry.into()],
            groups: vec![if combined {
                bloom::combine_layout_entries()
            } else {
                bloom::step_layout_entries()
            }],
        });
    }
    v.push(PipelineInterface {
        label: "post".into(),
        module: "post".into(),
        entry_points: vec!["vs_main".into(), "fs_main".into()],
        groups: vec![post::post_layout_entries()],
    });
    v
}
