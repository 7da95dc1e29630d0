//! Reflects a composed program's `@group/@binding` declarations into Rust constants: per group
//! the `wgpu::BindGroupLayoutEntry` list (binding kind, texture dimension and sample type,
//! storage format, buffer size as `min_binding_size`, and the stages of the program that use
//! it), and per pipeline the groups its entry points use. Part of build.rs.
use crate::programs::ProgramSpec;
use naga::{AddressSpace, ImageClass, ImageDimension, ScalarKind, TypeInner};
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;

fn stage_bits(stage: naga::ShaderStage) -> u32 {
    match stage {
        naga::ShaderStage::Vertex => 1,
        naga::ShaderStage::Fragment => 2,
        naga::ShaderStage::Compute => 4,
        _ => 0,
    }
}

fn view_dimension(dim: ImageDimension, arrayed: bool) -> &'static str {
    match (dim, arrayed) {
        (ImageDimension::D1, _) => "D1",
        (ImageDimension::D2, false) => "D2",
        (ImageDimension::D2, true) => "D2Array",
        (ImageDimension::D3, _) => "D3",
        (ImageDimension::Cube, false) => "Cube",
        (ImageDimension::Cube, true) => "CubeArray",
    }
}

fn binding_type(module: &naga::Module, global: &naga::GlobalVariable) -> Result<String, String> {
    let inner = &module.types[global.ty].inner;
    let size = inner.size(module.to_ctx());
    Ok(match (global.space, inner) {
        (AddressSpace::Uniform, _) => format!(
            "wgpu::BindingType::Buffer {{ ty: wgpu::BufferBindingType::Uniform, has_dynamic_offset: false, min_binding_size: wgpu::BufferSize::new({size}) }}"
        ),
        (AddressSpace::Storage { access }, _) => format!(
            "wgpu::BindingType::Buffer {{ ty: wgpu::BufferBindingType::Storage {{ read_only: {} }}, has_dynamic_offset: false, min_binding_size: wgpu::BufferSize::new({size}) }}",
            !access.contains(naga::StorageAccess::STORE)
        ),
        (AddressSpace::Handle, TypeInner::Image { dim, arrayed, class }) => {
            let dim = view_dimension(*dim, *arrayed);
            match class {
                ImageClass::Sampled { kind, multi } => {
                    let sample = match kind {
                        ScalarKind::Sint => "wgpu::TextureSampleType::Sint".to_string(),
                        ScalarKind::Uint => "wgpu::TextureSampleType::Uint".to_string(),
                        _ => "wgpu::TextureSampleType::Float { filterable: true }".to_string(),
                    };
                    format!("wgpu::BindingType::Texture {{ sample_type: {sample}, view_dimension: wgpu::TextureViewDimension::{dim}, multisampled: {multi} }}")
                }
                ImageClass::Depth { multi } => format!(
                    "wgpu::BindingType::Texture {{ sample_type: wgpu::TextureSampleType::Depth, view_dimension: wgpu::TextureViewDimension::{dim}, multisampled: {multi} }}"
                ),
                ImageClass::Storage { format, access } => {
                    let access = match (
                        access.contains(naga::StorageAccess::LOAD),
                        access.contains(naga::StorageAccess::STORE),
                    ) {
                        (true, true) => "ReadWrite",
                        (true, false) => "ReadOnly",
                        _ => "WriteOnly",
                    };
                    let format = match format {
                        naga::StorageFormat::Rgba16Float => "Rgba16Float",
                        naga::StorageFormat::Rgba32Float => "Rgba32Float",
                        naga::StorageFormat::Rgba8Unorm => "Rgba8Unorm",
                        naga::StorageFormat::R32Float => "R32Float",
                        other => return Err(format!("storage format {other:?} is not mapped in build/layouts.rs")),
                    };
                    format!("wgpu::BindingType::StorageTexture {{ access: wgpu::StorageTextureAccess::{access}, format: wgpu::TextureFormat::{format}, view_dimension: wgpu::TextureViewDimension::{dim} }}")
                }
                ImageClass::External => return Err("external textures are not supported".into()),
            }
        }
        (AddressSpace::Handle, TypeInner::Sampler { comparison }) => format!(
            "wgpu::BindingType::Sampler(wgpu::SamplerBindingType::{})",
            if *comparison { "Comparison" } else { "Filtering" }
        ),
        (space, other) => return Err(format!("binding of {space:?} {other:?} is not supported")),
    })
}

/// The Rust module `layouts::<program>` for one program.
pub fn program_layouts(
    program: &ProgramSpec,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    wgsl_path: &Path,
) -> Result<String, String> {
    // group → binding → (stages, type)
    let mut groups: BTreeMap<u32, BTreeMap<u32, (u32, String)>> = BTreeMap::new();
    for (h, g) in module.global_variables.iter() {
        let Some(b) = &g.binding else { continue };
        let mut stages = 0;
        for (i, ep) in module.entry_points.iter().enumerate() {
            if !info.get_entry_point(i)[h].is_empty() {
                stages |= stage_bits(ep.stage);
            }
        }
        let ty = binding_type(module, g).map_err(|e| format!("{}: {e}", program.file))?;
        groups
            .entry(b.group)
            .or_default()
            .insert(b.binding, (stages, ty));
    }
    let count = groups.keys().next_back().map_or(0, |g| g + 1);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "/// `shaders/{}`: the composed source and its bind group layouts.",
        program.file
    );
    let _ = writeln!(s, "pub mod {} {{", program.name);
    let _ = writeln!(
        s,
        "    pub const SOURCE: &str = include_str!({:?});",
        wgsl_path.display().to_string()
    );
    let _ = writeln!(s, "    /// Layout entries per group (index = group number; empty: the program declares none there).");
    let _ = writeln!(
        s,
        "    pub const GROUPS: [&[wgpu::BindGroupLayoutEntry]; {count}] = ["
    );
    for g in 0..count {
        let _ = writeln!(s, "        &[");
        for (binding, (stages, ty)) in groups.get(&g).into_iter().flatten() {
            let _ = writeln!(s, "            wgpu::BindGroupLayoutEntry {{ binding: {binding}, visibility: wgpu::ShaderStages::from_bits_truncate({stages}), ty: {ty}, count: None }},");
        }
        let _ = writeln!(s, "        ],");
    }
    let _ = writeln!(s, "    ];");
    let _ = writeln!(s, "    /// (pipeline, the groups its entry points use).");
    let _ = writeln!(s, "    pub const PIPELINE_GROUPS: &[(&str, &[u32])] = &[");
    for p in program.pipelines {
        let mut used = std::collections::BTreeSet::new();
        for name in p.entry_points {
            let i = module
                .entry_points
                .iter()
                .position(|e| e.name == *name)
                .ok_or_else(|| {
                    format!(
                        "{}: no entry point {name} (pipeline {})",
                        program.file, p.name
                    )
                })?;
            for (h, g) in module.global_variables.iter() {
                if let Some(b) = &g.binding {
                    if !info.get_entry_point(i)[h].is_empty() {
                        used.insert(b.group);
                    }
                }
            }
        }
        let list: Vec<String> = used.iter().map(|g| g.to_string()).collect();
        let _ = writeln!(s, "        ({:?}, &[{}]),", p.name, list.join(", "));
    }
    let _ = writeln!(s, "    ];");
    let _ = writeln!(s, "}}");
    Ok(s)
}
