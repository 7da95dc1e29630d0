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
    /// The program name in the [`super::shaders::ShaderSet`] (`model`, `bloom`, `post`, ...).
    pub module: String,
    pub entry_points: Vec<String>,
    /// Index = group number.
    pub groups: Vec<Vec<wgpu::BindGroupLayoutEntry>>,
    /// The fields the renderer writes into each buffer binding (from the built-in WGSL).
    pub blocks: BlockLayouts,
}

/// A mismatch, with the span of the WGSL declaration and the global's name when there is one.
#[derive(Clone, Debug)]
pub struct BindingIssue {
    pub span: naga::Span,
    /// The WGSL global (as naga names it; decorated when declared in an imported module).
    pub global: Option<String>,
    pub message: String,
}

/// One field of a parameter block as the renderer writes it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Field {
    pub name: String,
    pub offset: u32,
    /// WGSL spelling (`vec4<f32>`, `array<vec4<f32>, 64>`).
    pub ty: String,
}

/// The fields of the block a buffer binding holds, by (group, binding): what the Rust side
/// (generated from the built-in WGSL) writes. The check compares a shader's struct with it.
pub type BlockLayouts = Vec<((u32, u32), Vec<Field>)>;

/// WGSL spelling of a type, for messages and the field comparison.
pub fn type_name(module: &naga::Module, ty: naga::Handle<naga::Type>) -> String {
    let t = &module.types[ty];
    let scalar = |s: &naga::Scalar| match (s.kind, s.width) {
        (ScalarKind::Float, 4) => "f32".to_string(),
        (ScalarKind::Float, 2) => "f16".to_string(),
        (ScalarKind::Sint, 4) => "i32".to_string(),
        (ScalarKind::Uint, 4) => "u32".to_string(),
        (ScalarKind::Bool, _) => "bool".to_string(),
        (k, w) => format!("{k:?}{}", w * 8),
    };
    match &t.inner {
        TypeInner::Scalar(s) => scalar(s),
        TypeInner::Vector { size, scalar: s } => format!("vec{}<{}>", *size as u8, scalar(s)),
        TypeInner::Matrix {
            columns,
            rows,
            scalar: s,
        } => {
            format!("mat{}x{}<{}>", *columns as u8, *rows as u8, scalar(s))
        }
        TypeInner::Array { base, size, .. } => match size {
            naga::ArraySize::Constant(n) => format!("array<{}, {n}>", type_name(module, *base)),
            _ => format!("array<{}>", type_name(module, *base)),
        },
        TypeInner::Atomic(s) => format!("atomic<{}>", scalar(s)),
        _ => crate::validate::shaders::undecorate(t.name.as_deref().unwrap_or("?")),
    }
}

/// The fields of a struct type (empty for a non-struct).
pub fn struct_fields(module: &naga::Module, ty: naga::Handle<naga::Type>) -> Vec<Field> {
    match &module.types[ty].inner {
        TypeInner::Struct { members, .. } => members
            .iter()
            .map(|m| Field {
                name: m.name.clone().unwrap_or_default(),
                offset: m.offset,
                ty: type_name(module, m.ty),
            })
            .collect(),
        _ => Vec::new(),
    }
}

/// Cheap (CPU): every buffer binding's block fields in `module`, by (group, binding).
pub fn block_layouts(module: &naga::Module) -> BlockLayouts {
    module
        .global_variables
        .iter()
        .filter_map(|(_, g)| {
            let b = g.binding.as_ref()?;
            matches!(
                g.space,
                AddressSpace::Uniform | AddressSpace::Storage { .. }
            )
            .then(|| ((b.group, b.binding), struct_fields(module, g.ty)))
        })
        .collect()
}

/// Field-by-field differences between the block the WGSL declares and the one the renderer
/// writes: a field at another offset, of another type, or named differently at the same
/// offset (two swapped `vec4` fields are the same size but read each other's data).
pub fn field_mismatches(wgsl: &[Field], expected: &[Field]) -> Vec<String> {
    let mut out = Vec::new();
    for e in expected {
        match wgsl.iter().find(|f| f.offset == e.offset) {
            None => out.push(format!(
                "the renderer writes `{}` ({}) at offset {}, the WGSL struct has no field there",
                e.name, e.ty, e.offset
            )),
            Some(f) if f.name != e.name || f.ty != e.ty => out.push(format!(
                "at offset {} the WGSL struct has `{}: {}`, the renderer writes `{}: {}` there",
                e.offset, f.name, f.ty, e.name, e.ty
            )),
            Some(_) => {}
        }
    }
    for f in wgsl {
        if !expected.iter().any(|e| e.offset == f.offset) && !expected.is_empty() {
            out.push(format!(
                "the WGSL struct's `{}: {}` at offset {} is written by nothing",
                f.name, f.ty, f.offset
            ));
        }
    }
    out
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
    // An imported module's global is decorated by naga_oil: name the item, then its module.
    let name = g
        .name
        .as_deref()
        .map(crate::validate::shaders::undecorate)
        .map(|n| match n.rsplit_once("::") {
            Some((m, item)) => format!("{item} ({m})"),
            None => n,
        })
        .unwrap_or_else(|| format!("(type {:?})", module.types[g.ty].name));
    format!(
        "@group({}) @binding({}) var {name}",
        b.map(|b| b.group).unwrap_or_default(),
        b.map(|b| b.binding).unwrap_or_default(),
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
                    global: None,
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
                    global: g.name.clone(),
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
                    global: g.name.clone(),
                    message: format!(
                        "{label}: the Rust layout of group {} (pipeline {}) has no binding {}",
                        b.group, p.label, b.binding
                    ),
                });
                continue;
            };
            if let Some((_, expected)) = p.blocks.iter().find(|(k, _)| *k == (b.group, b.binding)) {
                for why in field_mismatches(&struct_fields(module, g.ty), expected) {
                    issues.push(BindingIssue {
                        span,
                        global: g.name.clone(),
                        message: format!("{label} (pipeline {}): {why}", p.label),
                    });
                }
            }
            if let Some(why) = mismatch(module, g, entry) {
                issues.push(BindingIssue {
                    span,
                    global: g.name.clone(),
                    message: format!("{label} (pipeline {}): {why}", p.label),
                });
            }
            if !entry.visibility.contains(used) {
                issues.push(BindingIssue {
                    span,
                    global: g.name.clone(),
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
                    global: g.name.clone(),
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
                            global: None,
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
                    global: g.name.clone(),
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

/// Compares a vertex entry point's `@location` inputs with a vertex buffer's attributes (the
/// one hand-packed part of the interface, `gpu::mesh::Vertex`): every input needs an attribute
/// at its location with as many components, of the same kind (float, signed, unsigned;
/// normalized formats read as float).
pub fn check_vertex_layout(
    module: &naga::Module,
    entry_point: &str,
    attributes: &[wgpu::VertexAttribute],
) -> Vec<String> {
    let Some(ep) = module.entry_points.iter().find(|e| e.name == entry_point) else {
        return vec![format!("no entry point `{entry_point}`")];
    };
    let mut inputs = Vec::new();
    for arg in &ep.function.arguments {
        match (&arg.binding, &module.types[arg.ty].inner) {
            (Some(naga::Binding::Location { location, .. }), _) => {
                inputs.push((*location, arg.ty, arg.name.clone().unwrap_or_default()));
            }
            (None, TypeInner::Struct { members, .. }) => {
                for m in members {
                    if let Some(naga::Binding::Location { location, .. }) = &m.binding {
                        inputs.push((*location, m.ty, m.name.clone().unwrap_or_default()));
                    }
                }
            }
            _ => {}
        }
    }
    let mut issues = Vec::new();
    for (location, ty, name) in inputs {
        let Some(a) = attributes.iter().find(|a| a.shader_location == location) else {
            issues.push(format!(
                "`{name}` (@location({location})) has no vertex attribute in the Rust layout"
            ));
            continue;
        };
        let (count, kind) = match &module.types[ty].inner {
            TypeInner::Scalar(s) => (1, s.kind),
            TypeInner::Vector { size, scalar } => (*size as u32, scalar.kind),
            _ => (0, ScalarKind::Float),
        };
        let format = format!("{:?}", a.format);
        // `Float32x3` → 3, `Float32` → 1 (wgpu has no component count for vertex formats).
        let a_count = format
            .rsplit_once('x')
            .and_then(|(_, n)| n.parse::<u32>().ok())
            .unwrap_or(1);
        let a_kind = if format.starts_with("Sint") {
            ScalarKind::Sint
        } else if format.starts_with("Uint") {
            ScalarKind::Uint
        } else {
            ScalarKind::Float
        };
        if a_count != count || a_kind != kind {
            issues.push(format!(
                "`{name}` (@location({location})) is {}, the Rust vertex layout gives {format}",
                type_name(module, ty)
            ));
        }
    }
    issues
}
