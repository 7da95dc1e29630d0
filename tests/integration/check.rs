//! `check`: every rule has a sample folder that triggers it and one that does not (the clean
//! sample triggers nothing at all).
use crate::common::temp_dir;
use smush_viewer::load::nutexb::encode_rgba8;
use smush_viewer::load::sample_folder::SampleFolder;
use smush_viewer::scene::TextureFormat;
use smush_viewer::validate::{check_path, CheckReport, Severity};
use ssbh_data::matl_data::{
    BlendFactor, MatlEntryData, MaxAnisotropy, MinFilter, ParamId, Vector4Param, WrapMode,
};
use ssbh_data::mesh_data::VectorData;
use ssbh_data::modl_data::ModlEntryData;
use std::process::Command;

fn sample() -> SampleFolder {
    SampleFolder::new(2, 2).unwrap()
}

fn check(name: &str, s: &SampleFolder) -> (std::path::PathBuf, CheckReport) {
    let dir = temp_dir(&format!("check_{name}"));
    s.write(&dir).unwrap();
    let r = check_path(&dir);
    (dir, r)
}

fn mat0(s: &mut SampleFolder) -> &mut MatlEntryData {
    &mut s.matl.entries[0]
}

fn set_texture(s: &mut SampleFolder, id: ParamId, name: &str) {
    let t = mat0(s)
        .textures
        .iter_mut()
        .find(|t| t.param_id == id)
        .unwrap();
    t.data = name.to_string();
}

fn replace_texture(s: &mut SampleFolder, stem: &str, rgba: [u8; 4], f: TextureFormat) {
    let data = encode_rgba8(16, 16, 1, &rgba.repeat(256), f).unwrap();
    let t = s.textures.iter_mut().find(|(n, _)| n == stem).unwrap();
    t.1 = data;
}

/// Asserts `rule` fired with `severity`, naming `file`, a subject (unless file-level) and a fix.
fn assert_rule(r: &CheckReport, rule: &str, severity: Severity, file: &str) {
    let found = r.rule(rule);
    assert!(
        !found.is_empty(),
        "rule {rule} did not fire:\n{}",
        r.to_text()
    );
    for f in found {
        assert_eq!(f.severity, severity, "{rule}: {f:?}");
        assert_eq!(
            f.file.file_name().unwrap().to_string_lossy(),
            file,
            "{rule}: {f:?}"
        );
        assert!(!f.fix.is_empty() && !f.message.is_empty(), "{f:?}");
        if !matches!(rule, "unreadable-file" | "missing-file") {
            assert!(
                f.subject.starts_with("material '") || f.subject.starts_with("mesh '"),
                "{f:?}"
            );
        }
    }
}

#[test]
fn the_clean_sample_triggers_no_rule() {
    let (_, r) = check("clean", &sample());
    assert!(r.findings.is_empty(), "{}", r.to_text());
    assert!(!r.has_errors());
}

#[test]
fn missing_attribute_is_an_error() {
    let mut s = sample();
    s.mesh.objects[0].texture_coordinates.clear();
    s.mesh.objects[1].tangents.clear();
    let (_, r) = check("attr", &s);
    assert_rule(&r, "missing-attribute", Severity::Error, "model.numshb");
    let msgs: Vec<_> = r
        .rule("missing-attribute")
        .iter()
        .map(|f| f.message.clone())
        .collect();
    assert!(msgs.iter().any(|m| m.contains("map1")), "{msgs:?}");
    assert!(msgs.iter().any(|m| m.contains("Tangent0")), "{msgs:?}");
    // The fix says what each missing attribute is (it said "a UV map" for every kind).
    let fixes: Vec<_> = r
        .rule("missing-attribute")
        .iter()
        .map(|f| f.fix.clone())
        .collect();
    assert!(
        fixes.iter().any(|f| f.contains("a UV map named map1")),
        "{fixes:?}"
    );
    assert!(
        fixes.iter().any(|f| f.contains("tangents (Tangent0)")),
        "{fixes:?}"
    );
    assert!(r.has_errors());
}

#[test]
fn unknown_shader_label_is_an_error() {
    let mut s = sample();
    mat0(&mut s).shader_label = "SFX_PBS_ffffffffffffffff_opaque".into();
    let (_, r) = check("shader", &s);
    assert_rule(&r, "unknown-shader", Severity::Error, "model.numatb");
}

#[test]
fn srgb_mismatch_is_a_warning_in_both_directions() {
    let mut s = sample();
    replace_texture(
        &mut s,
        "sample_col",
        [0, 0, 0, 255],
        TextureFormat::Bc7Unorm,
    );
    replace_texture(
        &mut s,
        "sample_prm",
        [0, 255, 255, 0],
        TextureFormat::Bc7Srgb,
    );
    let (_, r) = check("srgb", &s);
    assert_eq!(r.rule("srgb-mismatch").len(), 4, "{}", r.to_text()); // 2 materials × 2 slots
    assert!(r.rule("srgb-mismatch")[0]
        .file
        .to_string_lossy()
        .ends_with(".nutexb"));
    assert!(r.findings.iter().all(|f| f.severity == Severity::Warning));
}

#[test]
fn wrong_texture_dimension_is_an_error_both_ways() {
    let mut s = sample();
    set_texture(&mut s, ParamId::Texture7, "sample_col");
    set_texture(&mut s, ParamId::Texture0, "SAMPLE_CUBE");
    let (_, r) = check("dim", &s);
    assert_rule(&r, "texture-dimension", Severity::Error, "model.numatb");
    assert_eq!(r.rule("texture-dimension").len(), 2);
}

#[test]
fn texture_name_resolving_to_nothing_is_an_error_but_defaults_resolve() {
    let mut s = sample();
    set_texture(&mut s, ParamId::Texture0, "no_such_texture");
    set_texture(
        &mut s,
        ParamId::Texture6,
        "/common/shader/sfxPBS/default_Params",
    );
    set_texture(&mut s, ParamId::Texture7, "#replace_cubemap");
    let (_, r) = check("tex", &s);
    assert_rule(&r, "missing-texture", Severity::Error, "model.numatb");
    assert_eq!(r.rule("missing-texture").len(), 1, "{}", r.to_text());
}

fn renormal(s: &mut SampleFolder) {
    mat0(s).material_label = "RENORMAL_sample_mat0".into();
    s.modl.entries[0].material_label = "RENORMAL_sample_mat0".into();
}

#[test]
fn renormal_without_adjb_warns_and_with_adjb_does_not() {
    let mut s = sample();
    renormal(&mut s);
    let (_, r) = check("renormal", &s);
    assert_rule(&r, "renormal-no-adjb", Severity::Warning, "model.adjb");
    let mut s = sample().with_adjacency();
    renormal(&mut s);
    let (_, r) = check("renormal_ok", &s);
    assert!(r.findings.is_empty(), "{}", r.to_text());
}

#[test]
fn clamped_sampler_with_uvs_outside_the_range_warns() {
    let mut s = sample();
    let sampler = mat0(&mut s)
        .samplers
        .iter_mut()
        .find(|p| p.param_id == ParamId::Sampler0)
        .unwrap();
    sampler.data.wraps = WrapMode::ClampToEdge;
    let (_, r) = check("uv_inside", &s);
    assert!(
        r.rule("clamped-uvs").is_empty(),
        "UVs in 0..1: {}",
        r.to_text()
    );
    s.mesh.objects[0].texture_coordinates[0].data =
        VectorData::Vector2(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]);
    let (_, r) = check("uv_outside", &s);
    assert_rule(&r, "clamped-uvs", Severity::Warning, "model.numshb");
}

#[test]
fn premultiplied_program_with_src_alpha_warns() {
    let mut s = sample();
    mat0(&mut s).shader_label = "SFX_PBS_0000000000010080_sort".into();
    let (_, r) = check("premul_one", &s);
    assert!(r.rule("premultiplied-srcalpha").is_empty());
    mat0(&mut s).blend_states[0].data.source_color = BlendFactor::SourceAlpha;
    let (_, r) = check("premul", &s);
    assert_rule(
        &r,
        "premultiplied-srcalpha",
        Severity::Warning,
        "model.numatb",
    );
}

#[test]
fn duplicate_material_labels_are_an_error() {
    let mut s = sample();
    let copy = s.matl.entries[0].clone();
    s.matl.entries.push(copy);
    let (_, r) = check("dup", &s);
    assert_rule(&r, "duplicate-label", Severity::Error, "model.numatb");
}

#[test]
fn anisotropy_with_nearest_filter_warns() {
    let mut s = sample();
    let sampler = &mut mat0(&mut s).samplers[0].data;
    sampler.max_anisotropy = MaxAnisotropy::Four;
    let (_, r) = check("aniso_linear", &s);
    assert!(r.rule("anisotropy-nearest").is_empty());
    mat0(&mut s).samplers[0].data.min_filter = MinFilter::Nearest;
    let (_, r) = check("aniso", &s);
    assert_rule(&r, "anisotropy-nearest", Severity::Warning, "model.numatb");
}

#[test]
fn numdlb_entries_naming_missing_meshes_and_materials() {
    let mut s = sample();
    s.modl.entries.push(ModlEntryData {
        mesh_object_name: "ghost".into(),
        mesh_object_subindex: 0,
        material_label: "sample_mat0".into(),
    });
    s.modl.entries[0].material_label = "ghost_material".into();
    let (_, r) = check("numdlb", &s);
    assert_rule(&r, "numdlb-missing-mesh", Severity::Info, "model.numdlb");
    assert_rule(
        &r,
        "numdlb-missing-material",
        Severity::Error,
        "model.numdlb",
    );
}

#[test]
fn required_params_missing_are_info_and_unused_params_warn() {
    let mut s = sample();
    mat0(&mut s)
        .vectors
        .retain(|v| v.param_id != ParamId::CustomVector3);
    mat0(&mut s).vectors.push(Vector4Param {
        param_id: ParamId::CustomVector30,
        data: ssbh_data::Vector4::new(1.0, 0.0, 0.0, 0.0),
    });
    let (_, r) = check("params", &s);
    assert_rule(&r, "missing-param", Severity::Info, "model.numatb");
    assert_rule(&r, "unused-param", Severity::Warning, "model.numatb");
    assert!(r.rule("missing-param")[0].message.contains("CustomVector3"));
    assert!(r.rule("unused-param")[0].message.contains("CustomVector30"));
    assert!(!r.has_errors());
}

#[test]
fn brightness_advice_for_col_prm_and_color_set1() {
    let mut s = sample();
    replace_texture(
        &mut s,
        "sample_col",
        [170, 170, 170, 255],
        TextureFormat::Bc7Srgb,
    );
    replace_texture(
        &mut s,
        "sample_prm",
        [0, 255, 255, 41],
        TextureFormat::Bc7Unorm,
    );
    let (_, r) = check("bright_ok", &s);
    assert!(r.findings.is_empty(), "{}", r.to_text());

    replace_texture(
        &mut s,
        "sample_col",
        [240, 230, 235, 255],
        TextureFormat::Bc7Srgb,
    );
    replace_texture(
        &mut s,
        "sample_prm",
        [0, 255, 255, 200],
        TextureFormat::Bc7Unorm,
    );
    s.mesh.objects[0].color_sets[0].data = VectorData::Vector4(vec![[0.8, 0.8, 0.8, 0.5]; 4]);
    let (_, r) = check("bright", &s);
    assert_rule(&r, "bright-col", Severity::Warning, "sample_col.nutexb");
    assert_rule(
        &r,
        "bright-prm-specular",
        Severity::Warning,
        "sample_prm.nutexb",
    );
    assert_rule(&r, "bright-colorset1", Severity::Warning, "model.numshb");
    // Both materials sample the same Col and PRM: one finding per texture, not per material.
    assert_eq!(r.rule("bright-col").len(), 1, "{}", r.to_text());
    assert_eq!(r.rule("bright-prm-specular").len(), 1, "{}", r.to_text());
}

#[test]
fn unreadable_and_missing_files_are_errors() {
    let (dir, _) = check("files", &sample());
    std::fs::write(dir.join("model.numatb"), b"not a matl").unwrap();
    std::fs::remove_file(dir.join("model.numdlb")).unwrap();
    let r = check_path(&dir);
    assert_rule(&r, "unreadable-file", Severity::Error, "model.numatb");
    assert_rule(&r, "missing-file", Severity::Error, "model.numdlb");
}

#[test]
fn check_command_exit_codes_and_json_report() {
    let bin = env!("CARGO_BIN_EXE_smush-viewer");
    let (clean, _) = check("cli_clean", &sample());
    let out = Command::new(bin).arg("check").arg(&clean).output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("0 error(s)"));

    let mut s = sample();
    mat0(&mut s).shader_label = "SFX_PBS_ffffffffffffffff_opaque".into();
    let (bad, _) = check("cli_bad", &s);
    // A tree of folders: the clean one and the bad one below one root.
    let root = temp_dir("cli_tree");
    for (name, d) in [("a", &clean), ("b", &bad)] {
        std::fs::create_dir_all(root.join(name)).unwrap();
        for e in std::fs::read_dir(d).unwrap().flatten() {
            std::fs::copy(e.path(), root.join(name).join(e.file_name())).unwrap();
        }
    }
    let out = Command::new(bin)
        .args(["check", "--json"])
        .arg(&root)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["folders"].as_array().unwrap().len(), 2);
    let f = &json["findings"][0];
    assert_eq!(f["severity"], "error");
    assert_eq!(f["rule"], "unknown-shader");
    assert!(f["file"].as_str().unwrap().ends_with("model.numatb"));
    assert_eq!(f["subject"], "material 'sample_mat0'");
}

/// The skinning and `--anim` rules: the animated sample and its animation trigger none; bad
/// weights, unknown bones, too many influences and tracks naming nothing each trigger theirs.
#[test]
fn skin_weight_bone_and_animation_rules() {
    use smush_viewer::load::sample_animated::{
        animated_folder, node, sample_animation, track, ANIM_FILE,
    };
    use smush_viewer::validate::check_path_with;
    use ssbh_data::anim_data::{GroupData, GroupType, TrackValues};
    use ssbh_data::mesh_data::{BoneInfluence, VertexWeight};
    let rules = [
        "skin-weights-sum",
        "unknown-bone",
        "too-many-influences",
        "helper-unknown-bone",
        "anim-unknown-bone",
        "anim-unknown-mesh",
        "anim-unknown-material",
    ];
    let clean = temp_dir("check_anim_clean");
    smush_viewer::load::sample_animated::write_animated(&clean).unwrap();
    let r = check_path_with(&clean, &[clean.join(ANIM_FILE)]);
    for rule in rules {
        assert!(r.rule(rule).is_empty(), "{rule}: {:?}", r.rule(rule));
    }

    let mut s = animated_folder().unwrap();
    let body = &mut s.mesh.objects[0];
    // Vertex 0 weighs 0.5 in all; vertex 3 gets a bone the skeleton lacks and four more
    // influences (six in all).
    body.bone_influences[0].vertex_weights[0].vertex_weight = 0.5;
    for k in 0..5 {
        body.bone_influences.push(BoneInfluence {
            bone_name: if k == 0 {
                "Ghost".into()
            } else {
                format!("Trans{k}")
            },
            vertex_weights: vec![VertexWeight {
                vertex_index: 3,
                vertex_weight: 0.0,
            }],
        });
    }
    // A helper-bone constraint whose source the skeleton lacks.
    s.hlpb = Some(ssbh_data::hlpb_data::HlpbData {
        major_version: 1,
        minor_version: 0,
        aim_constraints: vec![],
        orient_constraints: vec![ssbh_data::hlpb_data::OrientConstraintData {
            name: "nuHelperBoneRotateInterp9".into(),
            parent_bone_name1: "Trans".into(),
            parent_bone_name2: "Trans".into(),
            source_bone_name: "GhostHelperSource".into(),
            target_bone_name: "Trans".into(),
            unk_type: 1,
            constraint_axes: ssbh_data::Vector3::new(1.0, 1.0, 1.0),
            quat1: ssbh_data::Vector4::new(0.0, 0.0, 0.0, 1.0),
            quat2: ssbh_data::Vector4::new(0.0, 0.0, 0.0, 1.0),
            range_min: ssbh_data::Vector3::new(-180.0, -180.0, -180.0),
            range_max: ssbh_data::Vector3::new(180.0, 180.0, 180.0),
        }],
    });
    let dir = temp_dir("check_anim_bad");
    s.write(&dir).unwrap();
    let mut anim = sample_animation();
    anim.groups.push(GroupData {
        group_type: GroupType::Visibility,
        nodes: vec![node(
            "Nothing",
            vec![track("Visibility", TrackValues::Boolean(vec![true]))],
        )],
    });
    for g in &mut anim.groups {
        match g.group_type {
            GroupType::Transform => g.nodes[0].name = "NoSuchBone".into(),
            GroupType::Material => g.nodes[0].name = "no_such_material".into(),
            _ => {}
        }
    }
    let anim_path = dir.join("bad.nuanmb");
    anim.write_to_file(&anim_path).unwrap();
    let broken = dir.join("broken.nuanmb");
    std::fs::write(&broken, b"nope").unwrap();
    let r = check_path_with(&dir, &[anim_path.clone(), broken.clone()]);
    let one = |rule: &str| {
        let f = r.rule(rule);
        assert_eq!(f.len(), 1, "{rule}: {f:?}");
        assert_eq!(f[0].severity, Severity::Warning, "{rule}");
        f[0].message.clone()
    };
    assert!(one("skin-weights-sum").contains("vertex 0: 0.500"));
    assert!(one("unknown-bone").contains("Ghost"));
    assert!(one("too-many-influences").contains("1 vertices"));
    assert!(one("helper-unknown-bone").contains("GhostHelperSource"));
    assert!(one("anim-unknown-bone").contains("NoSuchBone"));
    assert!(one("anim-unknown-mesh").contains("Nothing"));
    assert!(one("anim-unknown-material").contains("no_such_material"));
    assert!(r
        .rule("unreadable-file")
        .iter()
        .any(|f| f.file == broken && f.severity == Severity::Error));
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&clean);
}
