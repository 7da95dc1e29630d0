//! Compares the `@group/@binding` declarations naga reflects from a module with the bind group
//! layouts the Rust code builds: binding kind, texture dimension and sample type, sampler kind,
//! buffer sizes and shader stage visibility. Cheap (CPU only; layout entries are plain data).
use naga::{AddressSpace, ImageClass, ImageDimension, ScalarKind, TypeInner};
use wgpu::{BindingType, BufferBindingType, TextureSampleType, TextureViewDimension};

/// One pipeline the renderer builds from a module: its entry points and, per bind group, the
/// entries of the layout it is created with.
#[derive(Clone, Debug)]
pub struct PipelineInterface {
    pub label: String,
    /// The module name in the [`super::shaders::ShaderSet`] (`model`, `bloom`, `post`).
    pub module: String,
    pub entry_points: Vec<String>,
    /// Index = group number.
    pub groups: Vec<Vec<wgpu::BindGroupLayoutEntry>>,
}

/// A mismatch, with the span of the WGSL declaration when there is one.
#[derive(Clone, Debug)]
pub struct BindingIssue {
    pub span: naga::Span,
    pub message: String,
}

fn stage_bit(stage: naga::ShaderStage) -> wgpu::ShaderStages {
    match stage {
        naga::ShaderStage::Vertex => wgpu::ShaderStages::VERTEX,
        naga::ShaderStage::Fragment => wgpu::ShaderStages::FRAGMENT,
        naga::ShaderStage::Compute => wgpu::ShaderStages::COMPUTE,
        _ => wgpu::ShaderStages::all(),
    }
}

fn dimension_of(dim: ImageDimension, arrayed: bool) -> TextureViewDimension {
    match (dim, arrayed) {
        (ImageDimension::D1, _) => TextureViewDimension::D1,
        (ImageDimension::D2, false) => TextureViewDimension::D2,
        (ImageDimension::D2, true) => TextureViewDimension::D2Array,
        (ImageDimension::D3, _) => TextureViewDimension::D3,
        (ImageDimension::Cube, false) => TextureViewDimension::Cube,
        (ImageDimension::Cube, true) => TextureViewDimension::CubeArray,
    }
}

/// Why the WGSL global does not fit the layout entry, if it does not.
fn mismatch(
    module: &naga::Module,
    global: &naga::GlobalVariable,
    entry: &wgpu::BindGroupLayoutEntry,
) -> Option<String> {
    let inner = &module.types[global.ty].inner;
    match (global.space, inner, &entry.ty) {
        (
            AddressSpace::Uniform,
            _,
            BindingType::Buffer {
                ty,
                min_binding_size,
                ..
            },
        ) => {
            if *ty != BufferBindingType::Uniform {
                return Some(format!(
                    "WGSL declares a uniform buffer, the layout has {ty:?}"
                ));
            }
            size_mismatch(module, inner, *min_binding_size)
        }
        (
            AddressSpace::Storage { access },
            _,
            BindingType::Buffer {
                ty,
                min_binding_size,
                ..
            },
        ) => {
            let read_only = !access.contains(naga::StorageAccess::STORE);
            match ty {
                BufferBindingType::Storage { read_only: r } if *r == read_only => {
                    size_mismatch(module, inner, *min_binding_size)
                }
                _ => Some(format!(
                    "WGSL declares a storage buffer (read_only = {read_only}), the layout has {ty:?}"
                )),
            }
        }
        (
            AddressSpace::Handle,
            TypeInner::Image {
                dim,
                arrayed,
                class,
            },
            BindingType::Texture {
                sample_type,
                view_dimension,
                multisampled,
            },
        ) => {
            let want = dimension_of(*dim, *arrayed);
            if want != *view_dimension {
                return Some(format!(
                    "WGSL declares a {want:?} texture, the layout has {view_dimension:?}"
                ));
            }
            let (ok, multi) = match class {
                ImageClass::Sampled { kind, multi } => (
                    matches!(
                        (kind, sample_type),
                        (ScalarKind::Float, TextureSampleType::Float { .. })
                            | (ScalarKind::Sint, TextureSampleType::Sint)
                            | (ScalarKind::Uint, TextureSampleType::Uint)
                    ),
                    *multi,
                ),
                ImageClass::Depth { multi } => (*sample_type == TextureSampleType::Depth, *multi),
                _ => (false, false),
            };
            if !ok {
                return Some(format!(
                    "WGSL declares {class:?}, the layout's sample type is {sample_type:?}"
                ));
            }
            (multi != *multisampled)
                .then(|| format!("WGSL multisampled = {multi}, the layout's = {multisampled}"))
        }
        (
            AddressSpace::Handle,
            TypeInner::Image {
                class: ImageClass::Storage { .. },
                ..
            },
            BindingType::StorageTexture { .. },
        ) => None,
        (AddressSpace::Handle, TypeInner::Sampler { comparison }, BindingType::Sampler(t)) => {
            let layout_comparison = *t == wgpu::SamplerBindingType::Comparison;
            (*comparison != layout_comparison)
                .then(|| format!("WGSL comparison sampler = {comparison}, the layout has {t:?}"))
        }
        (space, inner, ty) => Some(format!(
            "WGSL declares {space:?} {}, the layout has {ty:?}",
            describe(inner)
        )),
    }
}

fn describe(inner: &TypeInner) -> String {
    match inner {
        TypeInner::Image { dim, class, .. } => format!("{dim:?} texture ({class:?})"),
        TypeInner::Sampler { comparison } => format!("sampler (comparison = {comparison})"),
        TypeInner::Struct { .. } => "struct".into(),
        other => format!("{other:?}"),
    }
}

fn global_label(module: &naga::Module, g: &naga::GlobalVariable) -> String {
    let b = g.binding.as_ref();
    format!(
        "@group({}) @binding({}) var {}",
        b.map(|b| b.group).unwrap_or_default(),
        b.map(|b| b.binding).unwrap_or_default(),
        g.name.as_deref().unwrap_or("?")
    )
    .replace(
        "var ?",
        &format!("var (type {:?})", module.types[g.ty].name),
    )
}

/// Checks every binding the pipeline's entry points use against its layouts, as wgpu will at
/// pipeline creation (plus buffer sizes and kinds, which wgpu checks later or not at all).
///
/// `strict` adds what a hot-reloaded user shader may do but the built-in shaders must not:
/// a layout entry the WGSL does not declare, a declared binding no pipeline uses, and a buffer
/// entry without `min_binding_size` (its size could not be compared).
pub fn check(
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    pipelines: &[&PipelineInterface],
    strict: bool,
) -> Vec<BindingIssue> {
    let mut issues = Vec::new();
    let mut used_somewhere = vec![false; module.global_variables.len()];
    for p in pipelines {
        // Global → the stages of this pipeline that use it.
        let mut stages = vec![wgpu::ShaderStages::NONE; module.global_variables.len()];
        for name in &p.entry_points {
            let Some(index) = module.entry_points.iter().position(|e| &e.name == name) else {
                issues.push(BindingIssue {
                    span: naga::Span::default(),
                    message: format!("pipeline {}: no entry point `{name}`", p.label),
                });
                continue;
            };
            let ep_info = info.get_entry_point(index);
            let bit = stage_bit(module.entry_points[index].stage);
            for (h, _) in module.global_variables.iter() {
                if !ep_info[h].is_empty() {
                    stages[h.index()] |= bit;
                }
            }
        }
        for (h, g) in module.global_variables.iter() {
            let Some(b) = &g.binding else { continue };
            let used = stages[h.index()];
            if used.is_empty() {
                continue;
            }
            used_somewhere[h.index()] = true;
            let span = module.global_variables.get_span(h);
            let label = global_label(module, g);
            let Some(group) = p.groups.get(b.group as usize) else {
                issues.push(BindingIssue {
                    span,
                    message: format!(
                        "{label}: pipeline {} has {} bind groups, no group {}",
                        p.label,
                        p.groups.len(),
                        b.group
                    ),
                });
                continue;
            };
            let Some(entry) = group.iter().find(|e| e.binding == b.binding) else {
                issues.push(BindingIssue {
                    span,
                    message: format!(
                        "{label}: the Rust layout of group {} (pipeline {}) has no binding {}",
                        b.group, p.label, b.binding
                    ),
                });
                continue;
            };
            if let Some(why) = mismatch(module, g, entry) {
                issues.push(BindingIssue {
                    span,
                    message: format!("{label} (pipeline {}): {why}", p.label),
                });
            }
            if !entry.visibility.contains(used) {
                issues.push(BindingIssue {
                    span,
                    message: format!(
                        "{label} (pipeline {}): used in {used:?}, the layout is visible to {:?}",
                        p.label, entry.visibility
                    ),
                });
            }
            if strict
                && matches!(
                    entry.ty,
                    BindingType::Buffer {
                        min_binding_size: None,
                        ..
                    }
                )
            {
                issues.push(BindingIssue {
                    span,
                    message: format!(
                        "{label} (pipeline {}): the layout gives no min_binding_size, so the \
                         buffer size cannot be compared",
                        p.label
                    ),
                });
            }
        }
    }
    if strict {
        for p in pipelines {
            for (group, entries) in p.groups.iter().enumerate() {
                for e in entries {
                    let declared = module.global_variables.iter().any(|(_, g)| {
                        g.binding
                            .as_ref()
                            .is_some_and(|b| b.group as usize == group && b.binding == e.binding)
                    });
                    if !declared {
                        issues.push(BindingIssue {
                            span: naga::Span::default(),
                            message: format!(
                                "pipeline {}: the Rust layout has @group({group}) @binding({}) \
                                 ({:?}), the WGSL declares nothing there",
                                p.label, e.binding, e.ty
                            ),
                        });
                    }
                }
            }
        }
        for (h, g) in module.global_variables.iter() {
            if g.binding.is_some() && !used_somewhere[h.index()] {
                issues.push(BindingIssue {
                    span: module.global_variables.get_span(h),
                    message: format!(
                        "{}: declared but no pipeline's entry points use it",
                        global_label(module, g)
                    ),
                });
            }
        }
    }
    issues
}

/// A fixed-size block whose WGSL size differs from the layout's `min_binding_size` (the Rust
/// struct and the WGSL struct disagree).
fn size_mismatch(
    module: &naga::Module,
    inner: &TypeInner,
    min_binding_size: Option<wgpu::BufferSize>,
) -> Option<String> {
    let wgsl = inner.size(module.to_ctx()) as u64;
    match min_binding_size {
        Some(n) if n.get() != wgsl => Some(format!(
            "the WGSL type is {wgsl} bytes, the layout's min_binding_size is {n} bytes \
             (the Rust struct and the WGSL struct differ)"
        )),
        _ => None,
    }
}
