//! Issue 13 item 8: on a terminal, log lines and error lines never cut through the progress bar.
//! The bar is only drawn on a terminal, so the batch runs under `script` (util-linux), which gives
//! it a pseudo-terminal and copies everything written to it, escape codes included.
use crate::bad_input::panicking_gltfs;
use crate::common::temp_dir;
use crate::gltf_import::{glb, gltf_json, quad_buffer, OPAQUE_MATERIAL};
use std::process::Command;

/// What the terminal showed on each row: the text after the last carriage return or
/// erase-line code before each newline (what a reader sees, not every repaint).
fn rows_as_shown(raw: &str) -> Vec<String> {
    raw.split('\n')
        .map(|row| {
            let row = row.trim_end_matches('\r');
            let from = [
                row.rfind('\r'),
                row.rfind("\u{1b}[2K"),
                row.rfind("\u{1b}[K"),
            ]
            .into_iter()
            .flatten()
            .max()
            .unwrap_or(0);
            // Drop the rest of the escape sequence that was found, and any colour codes.
            let tail = &row[from..];
            let mut out = String::new();
            let mut chars = tail.chars().peekable();
            while let Some(c) = chars.next() {
                if c == '\u{1b}' {
                    // CSI: ESC [ params final-byte
                    if chars.peek() == Some(&'[') {
                        chars.next();
                        for d in chars.by_ref() {
                            if d.is_ascii_alphabetic() {
                                break;
                            }
                        }
                    }
                } else if c != '\r' {
                    out.push(c);
                }
            }
            out
        })
        .collect()
}

#[test]
fn log_and_error_lines_never_share_a_row_with_the_progress_bar() {
    if Command::new("script").arg("--version").output().is_err() {
        // util-linux is part of every Debian-like base system; say so rather than pass silently.
        panic!("this test needs `script` (util-linux) to give the batch a terminal");
    }
    let dir = temp_dir("progress_tty");
    let inputs = dir.join("in");
    std::fs::create_dir_all(&inputs).expect("dir");
    // Good quads whose texture file is missing (a warning each), and inputs that fail (an error
    // line each), interleaved so the bar is on screen when each message comes.
    let (buf, ranges) = quad_buffer();
    let images = r#","textures":[{"source":0}],"images":[{"uri":"missing_texture.png"}]"#;
    let material = OPAQUE_MATERIAL.replacen(
        r#""pbrMetallicRoughness":{"#,
        r#""pbrMetallicRoughness":{"baseColorTexture":{"index":0},"#,
        1,
    );
    assert_ne!(material, OPAQUE_MATERIAL, "the material names its texture");
    let json = gltf_json(None, buf.len(), &ranges, &material, images);
    for i in 0..6 {
        std::fs::write(inputs.join(format!("q{i}_warns.glb")), glb(&json, &buf)).expect("write");
    }
    let broken = panicking_gltfs(&inputs);
    let out = dir.join("out");
    let cmd = format!(
        "{} render --width 32 --height 32 -o '{}' '{}'",
        env!("CARGO_BIN_EXE_smush-viewer"),
        out.display(),
        inputs.display()
    );
    let o = Command::new("script")
        .args(["-qefc", &cmd, "/dev/null"])
        .env("TERM", "xterm")
        .env("COLUMNS", "160")
        .env_remove("RUST_LOG")
        .output()
        .expect("script runs");
    let raw = String::from_utf8_lossy(&o.stdout).into_owned();
    assert_eq!(o.status.code(), Some(1), "some inputs fail: {raw}");

    // The bar was on the terminal (else this test would prove nothing) …
    assert!(
        raw.contains(&format!("/{}", 6 + broken.len())),
        "no progress bar drawn: {raw:?}"
    );
    let rows = rows_as_shown(&raw);
    let messages: Vec<&String> = rows
        .iter()
        .filter(|r| r.contains("missing_texture.png") || r.contains("error:"))
        .collect();
    assert!(
        messages.iter().any(|r| r.contains("missing_texture.png")),
        "a warning for the missing texture: {rows:#?}"
    );
    assert!(
        messages.iter().filter(|r| r.contains("error:")).count() >= broken.len(),
        "an error line per broken input: {rows:#?}"
    );
    // … and no message row carries any of the bar's text (its counter `N/11` or its glyphs).
    let total = format!("/{}", 6 + broken.len());
    for row in messages {
        assert!(
            !row.contains(&total) && !row.contains('█') && !row.contains('░'),
            "a message shares its row with the bar: {row:?}"
        );
    }
}
