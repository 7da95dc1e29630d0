//! A leaf module (ssbh_lib, binrw, error_text). Why an SSBH file (numatb, numshb, nuanmb, …) failed to parse, in words. ssbh_lib tries
//! each file type in turn, and binrw's summary quotes the first variant tried ("bad magic at
//! 0x10: [76, 84, 65, 77]" for a truncated numatb, whose magic is right): here the variant
//! whose magic matched is followed to its cause, and a read past the end is called what it is.
use binrw_ssbh::Error as BinError;
use ssbh_lib::ReadSsbhError;

/// The reason for `err`, a read error of a file of `len` bytes.
pub fn describe(err: &(dyn std::error::Error + 'static), len: u64) -> String {
    let bin = err
        .downcast_ref::<ReadSsbhError>()
        .and_then(|e| match e {
            ReadSsbhError::BinRead(b) => Some(b),
            _ => None,
        })
        .or_else(|| err.downcast_ref::<BinError>());
    match bin {
        Some(b) => describe_bin(b, len, &[]),
        None => crate::error_text::one_line(err),
    }
}

/// `within`: the variants followed so far, outermost first ("Matl", "V16"); the first two
/// name the file type and version in the message.
fn describe_bin(err: &BinError, len: u64, within: &[&str]) -> String {
    let what = within.iter().take(2).copied().collect::<Vec<_>>().join(" ");
    let inside = || {
        if what.is_empty() {
            String::new()
        } else {
            format!(" in its {what} data")
        }
    };
    // Reading past the end is a cut-off file, or a damaged offset inside a whole one.
    let past_end = || {
        format!(
            "truncated or damaged: a read{} goes past the end of the file ({len} bytes)",
            inside()
        )
    };
    match err {
        BinError::Backtrace(bt) => describe_bin(&bt.error, len, within),
        BinError::Io(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => past_end(),
        BinError::BadMagic { pos: 0, .. } => {
            "not an SSBH file: it does not start with the tag HBSS".to_string()
        }
        BinError::EnumErrors {
            pos,
            variant_errors,
        } => {
            // A variant whose magic or version did not match was never this file's format;
            // the one that got further is what the file claims to be.
            let tried = |e: &BinError| {
                matches!(
                    e.root_cause(),
                    BinError::BadMagic { .. } | BinError::AssertFail { .. }
                )
            };
            let matched: Vec<&(&str, BinError)> =
                variant_errors.iter().filter(|(_, e)| !tried(e)).collect();
            match matched.as_slice() {
                [(name, e)] => {
                    let mut path = within.to_vec();
                    path.push(name);
                    describe_bin(e, len, &path)
                }
                _ if *pos + 4 > len || variant_errors.iter().all(|(_, e)| e.is_eof()) => format!(
                    "truncated: the file is {len} bytes, too short for its header{}",
                    inside()
                ),
                [] if variant_errors
                    .iter()
                    .all(|(_, e)| matches!(e.root_cause(), BinError::BadMagic { .. })) =>
                {
                    format!(
                        "not a known SSBH file: the type tag at {pos:#x} is none of {}",
                        list(variant_errors)
                    )
                }
                [] => format!(
                    "an unsupported version{}: the reader knows {}",
                    inside(),
                    list(variant_errors)
                ),
                _ => crate::error_text::one_line(err),
            }
        }
        other if other.is_eof() => past_end(),
        other => {
            let text = crate::error_text::one_line(other);
            if what.is_empty() {
                text
            } else {
                format!("damaged {what} data: {text}")
            }
        }
    }
}

fn list(variants: &[(&str, BinError)]) -> String {
    let names: Vec<&str> = variants.iter().map(|(n, _)| *n).collect();
    names.join(", ")
}

/// A `.nuanmb` parsed as ssbh_data's `AnimData`, the reason in words on failure. Version 1.2
/// files (not Smash Ultimate's: its animations are 2.0 and 2.1) are refused before ssbh_data
/// converts them, because its 1.2 track reader unwraps a buffer index taken from the file and
/// panics on a bad one (found by the stage_light fuzz target; a panic in a fuzz run or a
/// batch is a crash, not an error).
pub fn read_anim(bytes: &[u8]) -> Result<ssbh_data::anim_data::AnimData, String> {
    use ssbh_lib::formats::anim::Anim;
    let len = bytes.len() as u64;
    let anim = Anim::read(&mut std::io::Cursor::new(bytes)).map_err(|e| describe(&e, len))?;
    if matches!(anim, Anim::V12 { .. }) {
        return Err(
            "version 1.2 animations are not read (Smash Ultimate's are 2.0 and 2.1)".into(),
        );
    }
    ssbh_data::anim_data::AnimData::try_from(&anim).map_err(|e| {
        format!(
            "damaged animation data: {}",
            crate::error_text::one_line(&e)
        )
    })
}
