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
