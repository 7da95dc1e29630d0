//! The pipelines the renderer builds, with the bind group layout entries each is created
//! with: the binding check (validate-shaders, the tests and hot reload) compares the WGSL's
//! `@group/@binding` declarations with exactly these. All of it comes from the shader
//! registry (generated from shaders/ at build time). Cheap (plain data, no `Device`).
use crate::shader_interface::programs::ProgramSpec;
use crate::shader_interface::registry::{self, ProgramLayout};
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
                    } else {
                        layout_of(spec, program, g).to_vec()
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

/// The layout entries group `g` of `program` is built with: its own, or the shared program's
/// ([`crate::shader_interface::programs::ProgramSpec::shared_groups`]).
fn layout_of(
    spec: &ProgramSpec,
    program: &ProgramLayout,
    g: u32,
) -> &'static [wgpu::BindGroupLayoutEntry] {
    spec.shared_groups
        .iter()
        .find(|(group, _, _)| *group == g)
        .and_then(|(_, other, og)| registry::program(other).map(|p| p.group(*og)))
        .unwrap_or_else(|| program.group(g))
}
