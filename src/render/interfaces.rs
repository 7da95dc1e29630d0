//! The pipelines the renderer builds, with the bind group layout entries each is created
//! with: the binding check (validate-shaders, the tests and hot reload) compares the WGSL's
//! `@group/@binding` declarations with exactly these. All of it comes from the shader
//! registry (generated from shaders/ at build time). Cheap (plain data, no `Device`).
use crate::shader_interface::layouts::MODEL;
use crate::shader_interface::registry;
use crate::validate::bindings::{self, PipelineInterface};

/// Every registered pipeline with the layouts the renderer creates it with.
pub fn pipeline_interfaces() -> Vec<PipelineInterface> {
    let mut v = Vec::new();
    for program in registry::programs() {
        let Some(spec) = program.spec() else { continue };
        // The blocks the renderer writes: the built-in WGSL's structs (the Rust structs are
        // generated from them), compared field by field with a user's shader.
        let blocks = naga::front::wgsl::parse_str(program.source)
            .map(|m| bindings::block_layouts(&m))
            .unwrap_or_default();
        for p in spec.pipelines {
            let used = program.pipeline_groups(p.name);
            let count = used.iter().max().map_or(0, |g| *g + 1);
            let groups = (0..count)
                .map(|g| {
                    if !used.contains(&g) {
                        Vec::new()
                    } else if program.name == "shadow_depth" && g == 1 {
                        // The shadow pass draws the scene's mesh bind groups: the model
                        // program's group 1 layout.
                        MODEL.group(1).to_vec()
                    } else {
                        program.group(g).to_vec()
                    }
                })
                .collect();
            v.push(PipelineInterface {
                label: format!("{} {}", program.name, p.name),
                module: program.name.into(),
                entry_points: p.entry_points.iter().map(|e| e.to_string()).collect(),
                groups,
                blocks: blocks.clone(),
            });
        }
    }
    v
}
