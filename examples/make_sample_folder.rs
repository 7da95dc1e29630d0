//! Writes synthetic Smash model folders (no game files needed):
//!
//! ```sh
//! cargo run --example make_sample_folder -- OUT_DIR [MESHES] [MATERIALS] [FOLDERS]
//! cargo run --example make_sample_folder -- --png col.png OUT.nutexb [--linear]
//! cargo run --example make_sample_folder -- --animated OUT_DIR
//! ```
//!
//! The first form writes FOLDERS model folders (`OUT_DIR/c00`, `c01`, ... or OUT_DIR itself
//! when FOLDERS is 1) of MESHES quads and MATERIALS materials each: model.numshb/numdlb/numatb/
//! nusktb/numshexb plus BC7 and RGBA8 nutexb textures including a cube map. Materials use a
//! real program (SFX_PBS_010000080a008269) with every parameter it reads. The second form
//! converts a PNG to a mipmapped BC7 nutexb (sRGB, or unorm with `--linear` for NOR/PRM maps).
//! The third writes the animated sample (a skinned and a rigid quad, see
//! `smush_viewer::load::sample_animated`) and its animation `OUT_DIR/sample_anim.nuanmb`:
//! `smush-viewer render OUT_DIR --anim OUT_DIR/sample_anim.nuanmb --gif walk.gif`.
// Test and tool code: a panic here is a failed run, not a crash in front of a user.
#![allow(clippy::unwrap_used, clippy::expect_used)]
use smush_viewer::load::sample_folder::{png_to_nutexb, SampleFolder};
use std::path::PathBuf;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = if args.first().map(String::as_str) == Some("--animated") {
        let dir = PathBuf::from(args.get(1).cloned().unwrap_or_else(|| "sample_anim".into()));
        smush_viewer::load::sample_animated::write_animated(&dir).map(|p| {
            println!("wrote {} and {}", dir.display(), p.display());
        })
    } else if args.first().map(String::as_str) == Some("--png") {
        match (args.get(1), args.get(2)) {
            (Some(png), Some(out)) => png_to_nutexb(
                png.as_ref(),
                out.as_ref(),
                !args.iter().any(|a| a == "--linear"),
            ),
            _ => {
                eprintln!("usage: make_sample_folder --png IN.png OUT.nutexb [--linear]");
                std::process::exit(2);
            }
        }
    } else {
        let dir = PathBuf::from(
            args.first()
                .cloned()
                .unwrap_or_else(|| "sample_model".into()),
        );
        let num = |i: usize, d: usize| args.get(i).and_then(|a| a.parse().ok()).unwrap_or(d);
        let (meshes, materials, folders) = (num(1, 4), num(2, 4), num(3, 1));
        SampleFolder::new(meshes, materials).and_then(|s| {
            if folders <= 1 {
                return s.write(&dir);
            }
            (0..folders).try_for_each(|i| s.write(&dir.join(format!("c{i:02}"))))
        })
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
