//! A `#define_import_path` that naga_oil's preprocessor cannot see (an unclosed block comment
//! before it): the file is then neither a module nor checked, and every importer says only
//! "import not found". `validate_set` reports it in the file itself. Cheap string work.
/// A `#define_import_path` line the preprocessor does not read, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct HiddenImport {
    pub path: String,
    /// 1-based, of the directive.
    pub line: usize,
    /// 1-based, of what hides it (the comment's start), or the directive's own.
    pub cause_line: usize,
    pub why: String,
}

/// The first line of `source` that starts with `#define_import_path`, for a file naga_oil
/// found none in: inside an unclosed (nesting) block comment, or otherwise unreadable.
pub fn hidden_import_path(source: &str) -> Option<HiddenImport> {
    let (index, text) = source
        .lines()
        .enumerate()
        .find(|(_, l)| l.trim_start().starts_with("#define_import_path"))?;
    let path = text
        .trim_start()
        .trim_start_matches("#define_import_path")
        .trim()
        .to_string();
    let before: String = source.lines().take(index).collect::<Vec<_>>().join("\n");
    let (line, cause_line, why) = match unclosed_comment(&before) {
        Some(open) => (
            index + 1,
            open,
            format!("the /* comment opened on line {open} is never closed before it"),
        ),
        None => (
            index + 1,
            index + 1,
            "the preprocessor does not take it as a directive (it must start its own line, \
             outside comments)"
                .to_string(),
        ),
    };
    Some(HiddenImport {
        path,
        line,
        cause_line,
        why,
    })
}

/// The 1-based line of the outermost block comment still open at the end of `text` (WGSL
/// block comments nest; `//` comments end at the line).
fn unclosed_comment(text: &str) -> Option<usize> {
    let bytes = text.as_bytes();
    let (mut i, mut line, mut depth, mut opened) = (0, 1, 0usize, 0);
    while i < bytes.len() {
        match (bytes[i], bytes.get(i + 1)) {
            (b'\n', _) => line += 1,
            (b'/', Some(b'*')) => {
                if depth == 0 {
                    opened = line;
                }
                depth += 1;
                i += 1;
            }
            (b'*', Some(b'/')) if depth > 0 => {
                depth -= 1;
                i += 1;
            }
            (b'/', Some(b'/')) if depth == 0 => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    (depth > 0).then_some(opened)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unclosed_comment_before_the_directive_is_named() {
        let src =
            "// ok\n/* one\n/* nested */ still open\n#define_import_path smush::x\nfn f() {}\n";
        let h = hidden_import_path(src).expect("found");
        assert_eq!(h.path, "smush::x");
        assert_eq!((h.line, h.cause_line), (4, 2));
        assert!(h.why.contains("line 2"), "{}", h.why);
        assert_eq!(unclosed_comment("/* a */ // /* b\nfn f() {}"), None);
    }
}
