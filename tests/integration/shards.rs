//! `render --shard I/N --manifest FILE.jsonl`: four shards in four processes together equal
//! one batch, images and manifest lines alike.
use crate::common::temp_dir;
use crate::gltf_import::{write_glb, OPAQUE_MATERIAL};
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

fn render(input: &Path, out: &Path, manifest: &Path, shard: Option<&str>) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_smush-viewer"));
    c.args(["render", "--quiet", "--width", "24", "--height", "24", "-o"])
        .arg(out)
        .arg("--manifest")
        .arg(manifest)
        .arg(input);
    if let Some(s) = shard {
        c.args(["--shard", s]);
    }
    c
}

/// Output file name → bytes.
fn images(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .map(|rd| {
            rd.flatten()
                .map(|e| {
                    let bytes = std::fs::read(e.path()).expect("read");
                    (e.file_name().to_string_lossy().into_owned(), bytes)
                })
                .collect()
        })
        .unwrap_or_default()
}

/// Manifest lines without the timing, keyed by input.
fn records(files: &[&Path]) -> BTreeMap<String, serde_json::Value> {
    let mut out = BTreeMap::new();
    for f in files {
        let text = std::fs::read_to_string(f).expect("manifest");
        for line in text.lines() {
            let mut v: serde_json::Value = serde_json::from_str(line).expect("json line");
            assert!(v["ms"].is_u64(), "{line}");
            v.as_object_mut().expect("object").remove("ms");
            // The two runs write to different folders: compare the file names.
            if let Some(out) = v["output"].as_str().map(str::to_string) {
                let name = Path::new(&out)
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned());
                v["output"] = serde_json::json!(name);
            }
            let key = v["input"].as_str().expect("input").to_string();
            assert!(
                out.insert(key, v).is_none(),
                "an input in two shards: {line}"
            );
        }
    }
    out
}

#[test]
fn four_shard_processes_equal_the_single_batch() {
    let input = temp_dir("shard_in");
    for i in 0..6 {
        write_glb(&input.join(format!("m{i}.glb")), OPAQUE_MATERIAL);
    }
    std::fs::write(input.join("m3_broken.glb"), b"glTF\x02\0\0\0garbage").expect("write");
    let whole = temp_dir("shard_whole");
    let whole_manifest = whole.join("all.jsonl");
    let o = render(&input, &whole.join("img"), &whole_manifest, None)
        .output()
        .expect("run");
    assert_eq!(o.status.code(), Some(1), "the broken input fails");

    let parts = temp_dir("shard_parts");
    let children: Vec<_> = (0..4)
        .map(|i| {
            render(
                &input,
                &parts.join("img"),
                &parts.join(format!("{i}.jsonl")),
                Some(&format!("{i}/4")),
            )
            .spawn()
            .expect("spawn")
        })
        .collect();
    let codes: Vec<Option<i32>> = children
        .into_iter()
        .map(|c| c.wait_with_output().expect("wait").status.code())
        .collect();
    assert_eq!(
        codes.iter().filter(|c| **c == Some(1)).count(),
        1,
        "{codes:?}"
    );
    assert_eq!(
        codes.iter().filter(|c| **c == Some(0)).count(),
        3,
        "{codes:?}"
    );

    let whole_images = images(&whole.join("img"));
    assert_eq!(whole_images.len(), 6);
    assert_eq!(images(&parts.join("img")), whole_images);
    let manifests: Vec<_> = (0..4).map(|i| parts.join(format!("{i}.jsonl"))).collect();
    let refs: Vec<&Path> = manifests.iter().map(|p| p.as_path()).collect();
    let merged = records(&refs);
    assert_eq!(merged, records(&[&whole_manifest]));
    assert_eq!(merged.len(), 7);
    let broken = merged
        .values()
        .find(|v| v["status"] == "error")
        .expect("an error line");
    assert!(broken["input"]
        .as_str()
        .is_some_and(|s| s.ends_with("m3_broken.glb")));
    assert!(broken["output"].is_null() && broken["error"].is_string());
}

/// The batch pipeline (reading ahead, writing behind) keeps the manifest in input order and
/// gives each job its own outcome: a broken input fails at reading, an output path that is a
/// folder fails at writing, and the inputs between and after them are written.
#[test]
fn a_pipelined_batch_records_reading_and_writing_failures_in_input_order() {
    let dir = temp_dir("pipeline_in");
    let out = temp_dir("pipeline_out");
    for name in ["a", "c", "d", "f"] {
        write_glb(&dir.join(format!("{name}.glb")), OPAQUE_MATERIAL);
    }
    std::fs::write(dir.join("b.glb"), b"glTF\x02\0\0\0garbage").expect("write");
    write_glb(&dir.join("e.glb"), OPAQUE_MATERIAL);
    // e's image cannot be written: its path is a non-empty folder.
    std::fs::create_dir_all(out.join("e.png").join("keep")).expect("dir");
    let manifest = out.join("manifest.jsonl");
    let o = render(&dir, &out, &manifest, None).output().expect("run");
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = std::fs::read_to_string(&manifest).expect("manifest");
    let lines: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).expect("json"))
        .collect();
    let got: Vec<(String, String)> = lines
        .iter()
        .map(|v| {
            let input = v["input"].as_str().unwrap_or_default();
            let name = Path::new(input)
                .file_name()
                .unwrap()
                .to_string_lossy()
                .into_owned();
            (name, v["status"].as_str().unwrap_or_default().to_string())
        })
        .collect();
    let want: Vec<(String, String)> = [
        ("a.glb", "ok"),
        ("b.glb", "error"),
        ("c.glb", "ok"),
        ("d.glb", "ok"),
        ("e.glb", "error"),
        ("f.glb", "ok"),
    ]
    .iter()
    .map(|(n, s)| (n.to_string(), s.to_string()))
    .collect();
    assert_eq!(got, want, "{text}");
    for name in ["a", "c", "d", "f"] {
        assert!(out.join(format!("{name}.png")).is_file(), "{name}.png");
    }
    assert!(
        out.join("e.png").join("keep").is_dir(),
        "the folder is left alone"
    );
}
