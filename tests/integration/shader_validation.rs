//! naga validation of the WGSL (syntax and type errors located in the right piece file and
//! line, all four back ends), the binding check against the Rust layouts, `validate-shaders`
//! as a user runs it, and shader hot reload on the shared renderer.
use crate::common::{
    add_quad, assert_no_gpu_errors, front_ortho, pixel, renderer, settings, temp_dir,
    unlit_material,
};
use glam::{Vec2, Vec3};
use smush_viewer::gpu::hot_reload::ShaderWatcher;
use smush_viewer::gpu::shaders::builtin_set;
use smush_viewer::render::interfaces::pipeline_interfaces;
use smush_viewer::scene::{RenderPass, Scene};
use smush_viewer::validate::shaders::default_capabilities;
use smush_viewer::validate::{validate_set, Checks, Report, ShaderSet, Stage};
use std::path::{Path, PathBuf};

fn full_checks(pipelines: &[smush_viewer::validate::bindings::PipelineInterface]) -> Checks<'_> {
    Checks {
        backends: true,
        pipelines,
        strict_bindings: true,
    }
}

/// A copy of the built-in shaders in a temp folder.
fn shader_copy(name: &str) -> PathBuf {
    let dir = temp_dir(name);
    for f in &builtin_set().files {
        std::fs::write(dir.join(&f.name), &f.source).unwrap();
    }
    dir
}

/// Replaces `from` by `to` in the copied `file` (which must contain it: a moved line fails
/// here with `what`, not later as a puzzling pass).
fn edit_copy(file: &Path, from: &str, to: &str, what: &str) {
    let src = std::fs::read_to_string(file).unwrap();
    let edited = src.replace(from, to);
    assert_ne!(edited, src, "{what} moved: update this test");
    std::fs::write(file, edited).unwrap();
}

/// Inserts `line` after the first line containing `after`; returns its 1-based line number.
fn plant(file: &Path, after: &str, line: &str) -> u32 {
    let src = std::fs::read_to_string(file).unwrap();
    let mut lines: Vec<&str> = src.lines().collect();
    let at = lines.iter().position(|l| l.contains(after)).unwrap() + 1;
    lines.insert(at, line);
    std::fs::write(file, lines.join("\n") + "\n").unwrap();
    at as u32 + 1
}

fn validate_dir(dir: &Path) -> Report {
    let set = ShaderSet::from_dir(dir, &builtin_set()).unwrap();
    let interfaces = pipeline_interfaces();
    validate_set(&set, default_capabilities(), &full_checks(&interfaces))
}

#[test]
fn builtin_shaders_validate_and_write_spirv_msl_hlsl_glsl_for_every_entry_point() {
    let interfaces = pipeline_interfaces();
    let report = validate_set(
        &builtin_set(),
        default_capabilities(),
        &full_checks(&interfaces),
    );
    let errors: Vec<String> = report.errors().map(|e| e.to_string()).collect();
    assert!(report.ok, "{}", errors.join("\n"));
    for name in ["model", "bloom", "post"] {
        let m = report.module(name).unwrap();
        assert!(m.entry_points.iter().any(|e| e == "vs_main"), "{name}");
        assert_eq!(m.backends.len(), m.entry_points.len() * 4, "{name}");
        assert!(m.backends.iter().all(|b| b.ok), "{name}");
    }
    // vs_main, fs_threshold, fs_blur_x/y, fs_upsample_x/y, fs_combine.
    assert_eq!(report.module("bloom").unwrap().entry_points.len(), 7);
    // common.wgsl is composed on its own as an importable module.
    assert!(report.module("common.wgsl").unwrap().include);
    // Every registered program was checked, none skipped.
    for p in smush_viewer::shader_interface::programs::PROGRAMS {
        let m = report.module(p.name).unwrap();
        assert!(
            m.skipped.is_none() && !m.entry_points.is_empty(),
            "{}",
            p.name
        );
        assert!(!m.backends.is_empty(), "{}", p.name);
    }
}

/// Every file in shaders/ is in the registry's set: an importable module or a registered
/// program's entry file; an unmodified copy of the folder validates.
#[test]
fn every_file_in_shaders_is_registered_and_a_copy_of_the_folder_validates() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let set = builtin_set();
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".wgsl"))
        .collect();
    names.sort();
    let mut built_in: Vec<String> = set.files.iter().map(|f| f.name.clone()).collect();
    built_in.sort();
    assert_eq!(names, built_in);
    for f in &set.files {
        let is_program = smush_viewer::shader_interface::programs::PROGRAMS
            .iter()
            .any(|p| p.file == f.name);
        assert!(
            is_program ^ f.import_path().is_some(),
            "{}: neither a registered program nor an importable module",
            f.name
        );
    }
    let report = validate_dir(&dir);
    let errors: Vec<String> = report.errors().map(|e| e.to_string()).collect();
    assert!(report.ok, "{}", errors.join("\n"));
    let copy = shader_copy("unmodified_copy");
    let report = validate_dir(&copy);
    assert!(report.ok, "{:?}", report.errors().collect::<Vec<_>>());
}

/// The hand-packed vertex buffer (unorm colour sets) gives every input of the model program's
/// vertex stage at its location, and the check notices a wrong one.
#[test]
fn the_vertex_layout_matches_the_model_programs_inputs() {
    use smush_viewer::validate::bindings::check_vertex_layout;
    let source = smush_viewer::shader_interface::layouts::MODEL.source;
    let module = naga::front::wgsl::parse_str(source).unwrap();
    let attributes = smush_viewer::gpu::mesh::VERTEX_ATTRIBUTES;
    assert!(check_vertex_layout(&module, "vs_main", &attributes).is_empty());
    let mut wrong = attributes;
    wrong[2].format = wgpu::VertexFormat::Float32x2;
    let issues = check_vertex_layout(&module, "vs_main", &wrong);
    assert_eq!(issues.len(), 1, "{issues:?}");
    assert!(issues[0].contains("@location(2)"), "{issues:?}");
    let missing = &attributes[..14];
    assert!(check_vertex_layout(&module, "vs_main", missing)
        .iter()
        .any(|i| i.contains("@location(14)")));
}

/// Swapping two vec4 fields of the frame block keeps every size: the field comparison still
/// catches it (the renderer would write the eye into what the shader reads as the light).
#[test]
fn swapped_fields_of_a_block_are_reported() {
    let dir = shader_copy("swapped_fields");
    edit_copy(
        &dir.join("frame.wgsl"),
        "    eye: vec4<f32>,\n    // The stage's g_fresnelColor (scene CustomVector8): rim light colour and amount; 1 without a stage.\n    fresnel_color: vec4<f32>,",
        "    fresnel_color: vec4<f32>,\n    // moved\n    eye: vec4<f32>,",
        "frame.wgsl's eye and fresnel_color fields",
    );
    let report = validate_dir(&dir);
    let msgs: Vec<String> = report
        .errors()
        .filter(|e| e.stage == Stage::Bindings)
        .map(|e| e.message.clone())
        .collect();
    assert!(
        msgs.iter()
            .any(|m| m.contains("`fresnel_color: vec4<f32>`") && m.contains("`eye: vec4<f32>`")),
        "{msgs:#?}"
    );
}

#[test]
fn every_wgsl_binding_matches_the_rust_bind_group_layouts() {
    // The same reflection the report runs, over the renderer's real layout entries; strict:
    // every layout entry is declared, every declared binding is used, every buffer has a size.
    let interfaces = pipeline_interfaces();
    let report = validate_set(
        &builtin_set(),
        default_capabilities(),
        &full_checks(&interfaces),
    );
    let bindings: Vec<String> = report
        .errors()
        .filter(|e| e.stage == Stage::Bindings)
        .map(|e| e.to_string())
        .collect();
    assert!(bindings.is_empty(), "{}", bindings.join("\n"));
    // The layout entries really are compared: the model pipeline has all four groups (frame,
    // mesh, material, shadow) and none is empty (strict mode above fails on any entry the WGSL
    // does not declare).
    let model = interfaces
        .iter()
        .find(|p| p.label == "model shaded")
        .unwrap();
    assert_eq!(model.groups.len(), 4);
    assert!(model.groups.iter().all(|g| !g.is_empty()));
}

/// The binding check fails when the Rust side drifts from the WGSL.
#[test]
fn binding_check_reports_a_wrong_dimension_size_or_missing_binding() {
    let mut interfaces = pipeline_interfaces();
    let model = interfaces
        .iter_mut()
        .find(|p| p.label == "model shaded")
        .unwrap();
    // texture0 (group 2, binding 1) as a cube; the frame block 16 bytes too large.
    for e in model.groups[2].iter_mut() {
        if e.binding == 1 {
            if let wgpu::BindingType::Texture { view_dimension, .. } = &mut e.ty {
                *view_dimension = wgpu::TextureViewDimension::Cube;
            }
        }
    }
    if let wgpu::BindingType::Buffer {
        min_binding_size, ..
    } = &mut model.groups[0][0].ty
    {
        *min_binding_size = wgpu::BufferSize::new(min_binding_size.unwrap().get() + 16);
    }
    // The post layout loses its LUT binding.
    let post = interfaces
        .iter_mut()
        .find(|p| p.label == "post post")
        .unwrap();
    post.groups[0].retain(|e| e.binding != 3);
    let report = validate_set(
        &builtin_set(),
        default_capabilities(),
        &full_checks(&interfaces),
    );
    let msgs: Vec<&str> = report
        .errors()
        .filter(|e| e.stage == Stage::Bindings)
        .map(|e| e.message.as_str())
        .collect();
    assert!(
        msgs.iter()
            .any(|m| m.contains("@group(2) @binding(1) var texture0") && m.contains("Cube")),
        "{msgs:#?}"
    );
    assert!(
        msgs.iter()
            .any(|m| m.contains("@group(0) @binding(0) var frame") && m.contains("bytes")),
        "{msgs:#?}"
    );
    assert!(
        msgs.iter()
            .any(|m| m.contains("@group(0) @binding(3) var lut") && m.contains("no binding 3")),
        "{msgs:#?}"
    );
    // Located at the declaration in model_bindings.wgsl, with naga's snippet.
    let d = report
        .errors()
        .find(|e| e.message.contains("var texture0"))
        .unwrap();
    assert!(d.file.ends_with("model_bindings.wgsl"), "{}", d.file);
    assert!(d.snippet.contains("var texture0"), "{}", d.snippet);
}

#[test]
fn planted_syntax_error_is_reported_in_its_file_and_line() {
    let dir = shader_copy("syntax_error");
    let line = plant(&dir.join("bloom.wgsl"), "fn fs_blur", "    let broken = ;");
    let report = validate_dir(&dir);
    assert!(!report.ok);
    let errors: Vec<_> = report.errors().collect();
    assert_eq!(errors.len(), 1, "{errors:#?}");
    let e = errors[0];
    assert_eq!(e.stage, Stage::Parse);
    assert_eq!(e.module, "bloom");
    assert_eq!(e.file, dir.join("bloom.wgsl").display().to_string());
    assert_eq!(e.line, Some(line));
    assert!(
        e.snippet
            .contains(&format!("{}:{line}:", dir.join("bloom.wgsl").display())),
        "{}",
        e.snippet
    );
    assert!(e.snippet.contains("let broken = ;"), "{}", e.snippet);
    // The other modules still validated and wrote their back ends.
    assert!(report.module("model").unwrap().errors.is_empty());
    assert_eq!(report.module("post").unwrap().backends.len(), 8);
}

#[test]
fn planted_type_error_is_reported_in_its_file_and_line() {
    let dir = shader_copy("type_error");
    let line = plant(
        &dir.join("model.wgsl"),
        "fn fs_main(",
        "    let wrong: f32 = vec3<f32>(1.0);",
    );
    let report = validate_dir(&dir);
    let errors: Vec<_> = report.errors().collect();
    assert_eq!(errors.len(), 1, "{errors:#?}");
    let e = errors[0];
    assert_eq!(e.module, "model");
    assert!(e.file.ends_with("model.wgsl"), "{}", e.file);
    // Line in model.wgsl, not in the composed common + model source.
    assert_eq!(e.line, Some(line));
    // naga points at the binding whose type is wrong.
    assert_eq!(e.column, Some(9), "{e:?}");
    assert!(e.message.contains("vec3<f32>"), "{}", e.message);
}

#[test]
fn error_in_an_include_piece_is_reported_once_in_that_piece() {
    let dir = shader_copy("include_error");
    let line = plant(
        &dir.join("common.wgsl"),
        "fn max3(",
        "    let wrong: u32 = 1.5;",
    );
    let report = validate_dir(&dir);
    let errors: Vec<_> = report.errors().collect();
    assert_eq!(errors.len(), 1, "{errors:#?}");
    assert!(errors[0].file.ends_with("common.wgsl"));
    assert_eq!(errors[0].line, Some(line));
    for m in ["model", "bloom", "post"] {
        assert!(report.module(m).unwrap().skipped.is_some(), "{m}");
    }
}

#[test]
fn validate_shaders_command_exits_0_on_builtin_and_1_with_json_errors() {
    let bin = env!("CARGO_BIN_EXE_smush-viewer");
    let ok = std::process::Command::new(bin)
        .arg("validate-shaders")
        .output()
        .unwrap();
    assert_eq!(
        ok.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    assert!(String::from_utf8_lossy(&ok.stdout).contains("all shaders valid"));

    let dir = shader_copy("cli_error");
    let line = plant(
        &dir.join("post.wgsl"),
        "fn fs_main(",
        "    let x = undefined_name;",
    );
    let out = std::process::Command::new(bin)
        .arg("validate-shaders")
        .arg(&dir)
        .arg("--json")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["ok"], false);
    let post = json["modules"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "post")
        .unwrap();
    let e = &post["errors"][0];
    assert_eq!(e["file"], dir.join("post.wgsl").display().to_string());
    assert_eq!(e["line"], line);
    assert_eq!(e["stage"], "parse");
    assert!(e["snippet"].as_str().unwrap().contains("undefined_name"));

    let missing = std::process::Command::new(bin)
        .args(["validate-shaders", "/no/such/shader/dir"])
        .output()
        .unwrap();
    assert_eq!(missing.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("/no/such/shader/dir"));
}

/// Reloads the built-in shaders when dropped, so a failing test leaves the shared renderer
/// as the other tests expect it.
struct RestoreBuiltin<'a>(&'a mut smush_viewer::render::Renderer);

impl Drop for RestoreBuiltin<'_> {
    fn drop(&mut self) {
        let _ = self.0.reload_shaders(&builtin_set());
    }
}

#[test]
fn hot_reload_keeps_the_last_good_shader_on_error_and_switches_when_fixed() {
    let mut guard = renderer();
    let r = RestoreBuiltin(&mut guard);
    let mut scene = Scene::default();
    let m = unlit_material(&mut scene, "unlit", RenderPass::Opaque, [200, 60, 10], 255);
    add_quad(&mut scene, m, Vec3::ZERO, Vec2::splat(2.0));
    let (cam, s) = (front_ortho(1.0), settings(16, 16));
    let render = |r: &mut smush_viewer::render::Renderer| {
        let gpu = r.upload_scene(&scene);
        r.render_frame(&gpu, &cam, &s).unwrap();
        let hdr = r.read_hdr().unwrap();
        pixel(&hdr, 16, 8, 8)
    };
    let good = render(r.0);
    assert!(good[0] > good[2] + 0.3, "{good:?}");

    // Broken: a syntax error in model.wgsl. The error names the file and line; the next frame
    // draws exactly what the last good shader drew.
    let dir = shader_copy("reload");
    let model = dir.join("model.wgsl");
    let builtin_model = std::fs::read_to_string(&model).unwrap();
    let line = plant(&model, "fn fs_main(", "    let broken = ;");
    let err = r.0.reload_shaders_from_dir(&dir).unwrap_err();
    assert_eq!(err.0.len(), 1, "{err}");
    assert_eq!(err.0[0].file, model.display().to_string());
    assert_eq!(err.0[0].line, Some(line));
    assert!(err.to_string().contains("let broken = ;"), "{err}");
    assert_eq!(render(r.0), good);

    // Valid WGSL whose binding does not exist in the Rust layout: rejected before wgpu sees it.
    std::fs::write(&model, &builtin_model).unwrap();
    let bindings = dir.join("model_bindings.wgsl");
    let builtin_bindings = std::fs::read_to_string(&bindings).unwrap();
    std::fs::write(
        &bindings,
        builtin_bindings.replace(
            "@group(2) @binding(1) var texture0",
            "@group(2) @binding(40) var texture0",
        ),
    )
    .unwrap();
    let err = r.0.reload_shaders_from_dir(&dir).unwrap_err();
    std::fs::write(&bindings, &builtin_bindings).unwrap();
    assert!(err.0.iter().all(|d| d.stage == Stage::Bindings), "{err}");
    assert!(err.to_string().contains("binding 40"), "{err}");
    assert_eq!(render(r.0), good);

    // Valid for naga and the binding check, refused by wgpu at pipeline creation (a vertex
    // input no vertex buffer provides): caught in the error scope, reported, nothing changes.
    std::fs::write(
        &model,
        builtin_model.replacen(
            "struct VertexIn {",
            "struct VertexIn {\n    @location(30) not_in_any_buffer: vec4<f32>,",
            1,
        ),
    )
    .unwrap();
    let err = r.0.reload_shaders_from_dir(&dir).unwrap_err();
    assert_eq!(err.0[0].stage, Stage::Device, "{err}");
    assert_eq!(render(r.0), good);
    assert_no_gpu_errors(r.0);

    // Fixed: the fragment output swaps red and blue; the next frame uses it.
    let fixed = builtin_model.replace(
        "return channel_mask(vec4<f32>(color, alpha));",
        "return channel_mask(vec4<f32>(color.bgr, alpha));",
    );
    assert_ne!(
        fixed, builtin_model,
        "the shaded return statement moved: update this test"
    );
    std::fs::write(&model, fixed).unwrap();
    r.0.reload_shaders_from_dir(&dir).unwrap();
    let swapped = render(r.0);
    let want = [good[2], good[1], good[0], good[3]];
    for c in 0..4 {
        assert!(
            (swapped[c] - want[c]).abs() < 1e-3,
            "{swapped:?} vs {want:?}"
        );
    }

    // Back to the built-in shaders: the original image again.
    r.0.reload_shaders(&builtin_set()).unwrap();
    assert_eq!(render(r.0), good);
    assert_no_gpu_errors(r.0);
}

#[test]
fn shader_watcher_reports_a_wgsl_change_once_and_ignores_other_files() {
    let dir = temp_dir("watcher");
    let mut w = ShaderWatcher::new(&dir).unwrap();
    assert!(!w.poll());
    let wait = |w: &mut ShaderWatcher| {
        crate::common::wait_until(std::time::Duration::from_secs(3), || w.poll())
    };
    std::fs::write(dir.join("notes.txt"), "x").unwrap();
    assert!(!wait(&mut w), "a .txt change triggered a reload");
    std::fs::write(dir.join("model.wgsl"), "// edited").unwrap();
    assert!(wait(&mut w));
    assert!(!w.poll(), "one change is reported once");
    assert!(ShaderWatcher::new(&dir.join("missing")).is_err());
}

/// `view --shader-dir` reloads through `reload_shaders_from_dir`: an expression naga would
/// overflow its stack on is refused with the guard's message, and the renderer keeps drawing.
#[test]
fn hot_reload_refuses_a_20000_term_expression_and_keeps_drawing() {
    let mut guard = renderer();
    let r = RestoreBuiltin(&mut guard);
    let mut scene = Scene::default();
    let m = unlit_material(&mut scene, "unlit", RenderPass::Opaque, [200, 60, 10], 255);
    add_quad(&mut scene, m, Vec3::ZERO, Vec2::splat(2.0));
    let (cam, s) = (front_ortho(1.0), settings(16, 16));
    let gpu = r.0.upload_scene(&scene);
    r.0.render_frame(&gpu, &cam, &s).unwrap();
    let good = r.0.read_hdr().unwrap();
    let dir = shader_copy("reload_bomb");
    let expr = vec!["x"; 20_000].join(" + ");
    let model = dir.join("model.wgsl");
    let src = std::fs::read_to_string(&model).unwrap();
    std::fs::write(
        &model,
        format!("{src}\nfn bomb(x: f32) -> f32 {{\n  return {expr};\n}}\n"),
    )
    .unwrap();
    let err = r.0.reload_shaders_from_dir(&dir).unwrap_err();
    assert!(err.to_string().contains("operators"), "{err}");
    assert_eq!(err.0[0].file, model.display().to_string());
    r.0.render_frame(&gpu, &cam, &s).unwrap();
    assert_eq!(r.0.read_hdr().unwrap(), good);
    assert_no_gpu_errors(r.0);
}

/// Hot reload goes through the registry: every registered program is replaced, also those
/// that are not model, bloom or post. Editing the floor grid in a copied shader folder changes
/// the grid's pixels after the reload, and the built-in shaders bring the old ones back.
#[test]
fn hot_reload_replaces_every_registered_program_and_an_edited_grid_changes_the_pixels() {
    let mut guard = renderer();
    let r = RestoreBuiltin(&mut guard);
    let scene = Scene::default();
    let gpu = r.0.upload_scene(&scene);
    // Looking down at the floor: nothing but the grid is drawn.
    let cam = smush_viewer::scene::Camera {
        target: Vec3::ZERO,
        yaw_degrees: 0.0,
        pitch_degrees: 89.0,
        distance: 10.0,
        projection: smush_viewer::scene::Projection::Orthographic { half_height: 2.0 },
        near: 0.1,
        far: 100.0,
    };
    let mut s = settings(48, 48);
    s.bloom = false;
    s.grid = true;
    let render = |r: &mut smush_viewer::render::Renderer| {
        r.render_frame(&gpu, &cam, &s).unwrap();
        r.read_hdr().unwrap()
    };
    // Line pixels (alpha > 0.05) and how many of them are clearly green (the built-in grid
    // draws grey lines and red and blue axes).
    let lines = |hdr: &[[f32; 4]]| {
        let line: Vec<&[f32; 4]> = hdr.iter().filter(|p| p[3] > 0.05).collect();
        let green = line
            .iter()
            .filter(|p| p[1] > 2.0 * p[0].max(p[2]) + 0.02)
            .count();
        (line.len(), green)
    };
    let (grey, green) = lines(&render(r.0));
    assert!(
        grey > 40 && green == 0,
        "built-in grid: {grey} line pixels, {green} green"
    );

    let dir = shader_copy("reload_grid");
    edit_copy(
        &dir.join("grid.wgsl"),
        "    return c * (in.opacity * fade);",
        "    return vec4<f32>(0.0, 0.6, 0.0, 1.0) * (c.a * in.opacity * fade);",
        "grid.wgsl's colour",
    );
    r.0.reload_shaders_from_dir(&dir).unwrap();
    let registered: Vec<&str> = smush_viewer::shader_interface::programs::PROGRAMS
        .iter()
        .map(|p| p.name)
        .collect();
    assert_eq!(r.0.reloaded_programs(), registered);
    let (edited, green) = lines(&render(r.0));
    assert!(
        edited > 40 && green == edited,
        "reloaded grid: {edited} line pixels, {green} green"
    );

    r.0.reload_shaders(&builtin_set()).unwrap();
    assert_eq!(lines(&render(r.0)), (grey, 0));
    assert_no_gpu_errors(r.0);
}

/// The shadow programs are hot-reloaded too: a `shadow_moments.wgsl` that writes zero moments
/// (every receiver behind the occluder) darkens a lit PBR ground after the reload, and the
/// built-in shaders light it again.
#[test]
fn hot_reload_of_the_shadow_moments_program_changes_the_shadowing() {
    use smush_viewer::load::demo::pbr_material;
    use smush_viewer::shader_db::known;
    let mut guard = renderer();
    let r = RestoreBuiltin(&mut guard);
    let mut scene = Scene::default();
    let ground = pbr_material(
        &mut scene,
        "ground",
        known::PBR,
        RenderPass::Opaque,
        [150, 150, 150, 255],
        [0.0, 1.0, 1.0, 0.0],
    );
    add_quad(&mut scene, ground, Vec3::ZERO, Vec2::splat(2.0));
    let gpu = r.0.upload_scene(&scene);
    let mut s = settings(16, 16);
    s.bloom = false;
    s.light.direction = Vec3::new(1.0, 0.0, 1.0).normalize();
    s.toggles.shadows = true;
    let cam = front_ortho(2.0);
    let lum = |r: &mut smush_viewer::render::Renderer| {
        r.render_frame(&gpu, &cam, &s).unwrap();
        let p = pixel(&r.read_hdr().unwrap(), 16, 8, 8);
        p[0] + p[1] + p[2]
    };
    let lit = lum(r.0);
    assert!(lit > 0.05, "the ground is lit: {lit}");

    let dir = shader_copy("reload_shadow");
    edit_copy(
        &dir.join("shadow_moments.wgsl"),
        "return m * 0.25;",
        "return m * 0.0;",
        "fs_moments' return",
    );
    r.0.reload_shaders_from_dir(&dir).unwrap();
    let shadowed = lum(r.0);
    assert!(
        shadowed < 0.7 * lit,
        "zero moments shadow the ground: {shadowed} vs {lit}"
    );

    r.0.reload_shaders(&builtin_set()).unwrap();
    assert!((lum(r.0) - lit).abs() < 1e-4);
    assert_no_gpu_errors(r.0);
}

/// `render --shader-dir`: an edited `post.wgsl` (red and blue dropped after grading) is what
/// the image shows, and a folder whose shader does not compile renders nothing, exits 1 and
/// names the file and line.
#[test]
fn render_with_a_shader_dir_uses_the_edited_shaders_and_refuses_a_broken_one() {
    let bin = env!("CARGO_BIN_EXE_smush-viewer");
    let render = |dir: Option<&Path>, out: &Path| {
        let mut c = std::process::Command::new(bin);
        c.args(["render", "--width", "48", "--height", "48"]);
        if let Some(dir) = dir {
            c.arg("--shader-dir").arg(dir);
        }
        c.arg("-o").arg(out).output().unwrap()
    };
    let green = shader_copy("render_shader_dir_green");
    edit_copy(
        &green.join("post.wgsl"),
        "        color = post_processing(color);\n",
        "        color = post_processing(color);\n        color = vec3<f32>(0.0, color.g, 0.0);\n",
        "post's grading call",
    );
    // Pixels that are pure green: the model's, once red and blue are dropped (the background
    // is drawn by another return and keeps its grey).
    let green_pixels = |out: &Path| {
        let img = image::open(out).unwrap().to_rgba8();
        img.pixels()
            .filter(|p| p[0] == 0 && p[2] == 0 && p[1] > 0)
            .count()
    };
    let plain = green.join("plain.png");
    let o = render(None, &plain);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let out = green.join("green.png");
    let o = render(Some(&green), &out);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let (before, after) = (green_pixels(&plain), green_pixels(&out));
    // (The model's antialiased edges mix with the background, so not all of it is pure.)
    assert!(
        before < 10 && after > 48 * 48 / 10,
        "pure green pixels {before} -> {after}"
    );

    let broken = shader_copy("render_shader_dir_broken");
    let line = plant(
        &broken.join("post.wgsl"),
        "fn fs_main",
        "    let x = undefined_name;",
    );
    let out = broken.join("broken.png");
    let o = render(Some(&broken), &out);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(!out.exists(), "an image was written with a broken shader");
    assert!(
        stderr.contains("post.wgsl") && stderr.contains(&format!(":{line}:")),
        "{stderr}"
    );
}

// Issue 25 item 8. Before: material.wgsl was listed as fine and every importer failed with
// "import `smush::material` not found".
#[test]
fn a_define_import_path_hidden_by_an_unclosed_comment_is_reported_in_its_file() {
    let dir = shader_copy("hidden_import_path");
    let file = dir.join("material.wgsl");
    let src = std::fs::read_to_string(&file).unwrap();
    std::fs::write(&file, format!("/* a note never closed\n{src}")).unwrap();
    let report = validate_dir(&dir);
    let errors: Vec<_> = report.errors().collect();
    assert_eq!(errors.len(), 1, "{errors:#?}");
    assert!(
        errors[0].file.ends_with("material.wgsl"),
        "{}",
        errors[0].file
    );
    assert_eq!(errors[0].line, Some(1));
    assert!(
        errors[0]
            .message
            .contains("`#define_import_path smush::material`")
            && errors[0].message.contains("never closed"),
        "{}",
        errors[0].message
    );
    assert!(report.module("model").unwrap().skipped.is_some());
}

// Before: the snippet quoted the composed source, `frameX_naga_oil_mod_XONWXK43I…X.sh_red`,
// labelled "naga::ir::Expression [14]", under "Function [35] 'sh_ambient' is invalid".
#[test]
fn snippets_show_the_source_as_written_without_naga_handles() {
    let dir = shader_copy("unmangled");
    edit_copy(
        &dir.join("model.wgsl"),
        "dot(v, frame.sh_blue))",
        "frame.sh_blue)",
        "sh_ambient's return",
    );
    let report = validate_dir(&dir);
    let errors: Vec<_> = report.errors().collect();
    assert_eq!(errors.len(), 1, "{errors:#?}");
    let e = errors[0];
    assert!(e.snippet.contains("frame.sh_blue"), "{}", e.snippet);
    for bad in ["naga_oil_mod", "naga::ir::", "[35]", "Expression ["] {
        assert!(
            !e.snippet.contains(bad) && !e.message.contains(bad),
            "{bad} in {e}"
        );
    }
    assert!(
        e.message.starts_with("function 'sh_ambient' is invalid"),
        "{}",
        e.message
    );
    assert!(e.line.is_some());
}

// Before: "error: --shader-dir DIR: error: expected …" (the prefix twice on one line).
#[test]
fn render_shader_dir_errors_say_error_once_a_line() {
    let dir = shader_copy("prefix_once");
    plant(&dir.join("model.wgsl"), "fn fs_main(", "    let x = ;");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_smush-viewer"))
        .args(["render", "--width", "32", "--height", "32", "--shader-dir"])
        .arg(&dir)
        .arg("-o")
        .arg(dir.join("x.png"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.lines().all(|l| l.matches("error:").count() <= 1),
        "{err}"
    );
    assert!(err.contains("1 shader error(s)"), "{err}");
    assert!(err.contains("model.wgsl:"), "{err}");
}
