//! The shader programs, registered once: each is one entry file in `shaders/` and the
//! pipelines the renderer builds from it (their entry points). `build.rs` composes every
//! program from this table, generates its Rust interface and embeds its WGSL; the renderer,
//! `validate-shaders`, hot reload and the tests all read the same table. Plain data (no
//! dependencies), so `build.rs` includes this file too.

/// One pipeline built from a program.
#[derive(Clone, Copy, Debug)]
pub struct PipelineSpec {
    pub name: &'static str,
    pub entry_points: &'static [&'static str],
}

/// One shader program: an entry file and its pipelines.
#[derive(Clone, Copy, Debug)]
pub struct ProgramSpec {
    /// The program's name (`model`), also its generated module's name.
    pub name: &'static str,
    /// Its entry file in `shaders/`; the modules it imports are found by `#define_import_path`.
    pub file: &'static str,
    pub pipelines: &'static [PipelineSpec],
    /// Groups built with another program's layout instead of this program's own, as
    /// (group, program, that program's group): the shadow depth pass draws the scene's mesh bind
    /// groups, the grid the view's frame bind group. The binding check compares against those.
    pub shared_groups: &'static [(u32, &'static str, u32)],
}

impl ProgramSpec {
    pub fn pipeline(&self, name: &str) -> Option<&'static PipelineSpec> {
        self.pipelines.iter().find(|p| p.name == name)
    }
}

const fn pipeline(name: &'static str, entry_points: &'static [&'static str]) -> PipelineSpec {
    PipelineSpec { name, entry_points }
}

pub const PROGRAMS: &[ProgramSpec] = &[
    ProgramSpec {
        name: "model",
        file: "model.wgsl",
        pipelines: &[
            pipeline("shaded", &["vs_main", "fs_main"]),
            pipeline("debug", &["vs_main", "fs_debug"]),
        ],
        shared_groups: &[],
    },
    ProgramSpec {
        name: "bloom",
        file: "bloom.wgsl",
        pipelines: &[
            pipeline("threshold", &["vs_main", "fs_threshold"]),
            pipeline("blur_x", &["vs_main", "fs_blur_x"]),
            pipeline("blur_y", &["vs_main", "fs_blur_y"]),
            pipeline("upsample_x", &["vs_main", "fs_upsample_x"]),
            pipeline("upsample_y", &["vs_main", "fs_upsample_y"]),
            pipeline("combine", &["vs_main", "fs_combine"]),
        ],
        shared_groups: &[],
    },
    ProgramSpec {
        name: "post",
        file: "post.wgsl",
        pipelines: &[
            pipeline("post", &["vs_main", "fs_main"]),
            pipeline("graded", &["vs_main", "fs_main"]),
        ],
        shared_groups: &[],
    },
    // Before the overlays: wgsl_to_wgpu keeps the root items (the `SetBindGroup` trait
    // among them) of the last render program, and this one binds nothing.
    ProgramSpec {
        name: "floor",
        file: "floor.wgsl",
        pipelines: &[pipeline("floor", &["vs_main", "fs_floor"])],
        shared_groups: &[],
    },
    ProgramSpec {
        name: "fxaa",
        file: "fxaa.wgsl",
        pipelines: &[pipeline("fxaa", &["vs_main", "fs_fxaa"])],
        shared_groups: &[],
    },
    ProgramSpec {
        name: "prefilter",
        file: "prefilter.wgsl",
        pipelines: &[
            pipeline("equirect", &["equirect_to_cube"]),
            pipeline("downsample", &["downsample"]),
            pipeline("prefilter", &["prefilter"]),
        ],
        shared_groups: &[],
    },
    ProgramSpec {
        name: "shadow_depth",
        file: "shadow_depth.wgsl",
        pipelines: &[pipeline("depth", &["vs_depth"])],
        shared_groups: &[(1, "model", 1)],
    },
    ProgramSpec {
        name: "shadow_moments",
        file: "shadow_moments.wgsl",
        pipelines: &[pipeline("moments", &["vs_main", "fs_moments"])],
        shared_groups: &[],
    },
    ProgramSpec {
        name: "grid",
        file: "grid.wgsl",
        pipelines: &[pipeline("grid", &["vs_main", "fs_main"])],
        shared_groups: &[(0, "model", 0)],
    },
    ProgramSpec {
        name: "bones",
        file: "bones.wgsl",
        pipelines: &[pipeline("bones", &["vs_main", "fs_main"])],
        shared_groups: &[(0, "model", 0)],
    },
    ProgramSpec {
        name: "skinning",
        file: "skinning.wgsl",
        pipelines: &[
            pipeline("skin", &["skin"]),
            pipeline("renormal", &["renormal"]),
        ],
        shared_groups: &[],
    },
    ProgramSpec {
        name: "shadow_probe",
        file: "shadow_probe.wgsl",
        pipelines: &[
            pipeline("points", &["probe_points"]),
            pipeline("vsm", &["probe_vsm"]),
        ],
        shared_groups: &[],
    },
];

/// Cheap: the program registered under `name`.
pub fn program(name: &str) -> Option<&'static ProgramSpec> {
    PROGRAMS.iter().find(|p| p.name == name)
}
