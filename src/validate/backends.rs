//! Writes a validated module with naga's SPIR-V, MSL, HLSL and GLSL back ends, one entry point
//! at a time, the way wgpu's Vulkan, Metal, DX12 and GL back ends would. Cheap (CPU only).
use super::shaders::Stage;
use naga::back::{glsl, hlsl, msl, spv};

/// The back ends, in report order.
pub const BACKENDS: [Stage; 4] = [Stage::Spirv, Stage::Msl, Stage::Hlsl, Stage::Glsl];

/// Writes entry point `index` of `module` with `backend`; the error text says why not (four
/// back ends' different error types, all reported as a diagnostic's message).
pub fn write(
    backend: Stage,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    index: usize,
) -> Result<(), String> {
    let Some(ep) = module.entry_points.get(index) else {
        return Err(format!("no entry point {index}"));
    };
    let (stage, name) = (ep.stage, ep.name.clone());
    // Pipeline-overridable constants take their WGSL defaults, as a pipeline that sets none
    // would (the renderer sets `TEXTURES_READ` per pipeline; every value compiles alike).
    let (module, info) = naga::back::pipeline_constants::process_overrides(
        module,
        info,
        Some((stage, &name)),
        &Default::default(),
    )
    .map_err(|e| format!("pipeline constants: {e}"))?;
    let (module, info) = (module.as_ref(), info.as_ref());
    match backend {
        Stage::Spirv => {
            let pipeline = spv::PipelineOptions {
                shader_stage: stage,
                entry_point: name,
            };
            spv::write_vec(module, info, &spv::Options::default(), Some(&pipeline))
                .map(drop)
                .map_err(|e| e.to_string())
        }
        Stage::Msl => {
            // MSL 2.0: the lowest version wgpu's Metal back end runs.
            let options = msl::Options {
                lang_version: (2, 0),
                ..Default::default()
            };
            let pipeline = msl::PipelineOptions {
                entry_point: Some((stage, name)),
                ..Default::default()
            };
            msl::write_string(module, info, &options, &pipeline)
                .map(drop)
                .map_err(|e| e.to_string())
        }
        Stage::Hlsl => {
            let mut out = String::new();
            let options = hlsl::Options::default();
            let pipeline = hlsl::PipelineOptions {
                entry_point: Some((stage, name)),
            };
            hlsl::Writer::new(&mut out, &options, &pipeline)
                .write(module, info, None)
                .map(drop)
                .map_err(|e| e.to_string())
        }
        Stage::Glsl => {
            // GLSL ES 3.10 with explicit bindings, numbered in declaration order as wgpu's GL
            // back end does per resource.
            let mut options = glsl::Options::default();
            let mut next = 0u8;
            for (_, g) in module.global_variables.iter() {
                if let Some(b) = &g.binding {
                    options.binding_map.insert(*b, next);
                    next = next.wrapping_add(1);
                }
            }
            let pipeline = glsl::PipelineOptions {
                shader_stage: stage,
                entry_point: name,
                multiview: None,
            };
            let mut out = String::new();
            glsl::Writer::new(
                &mut out,
                module,
                info,
                &options,
                &pipeline,
                naga::proc::BoundsCheckPolicies::default(),
            )
            .and_then(|mut w| w.write())
            .map(drop)
            .map_err(|e| e.to_string())
        }
        _ => Err(format!("{backend:?} is not a back end")),
    }
}
