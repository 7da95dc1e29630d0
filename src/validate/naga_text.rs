//! naga and naga_oil text made readable for modders: a composed source without the module
//! markers naga_oil adds to imported names, and IR handles ("naga::ir::Expression [14]") in
//! words. Cheap string work.

const MARKER: &str = "X_naga_oil_mod_X";

/// `source` without naga_oil's `X_naga_oil_mod_X<base32>X` markers, which is the user's own
/// spelling (`frame.sh_red`), and a map from every byte offset of `source` (`len + 1` of
/// them) to the same place in the result: a label inside a marker lands at its start.
pub fn strip_markers(source: &str) -> (String, Vec<usize>) {
    let mut out = String::with_capacity(source.len());
    let mut map = Vec::with_capacity(source.len() + 1);
    let mut rest = source;
    let mut done = 0;
    while let Some(i) = rest.find(MARKER) {
        let after = &rest[i + MARKER.len()..];
        let end = after
            .find(|c: char| !c.is_ascii_alphanumeric())
            .unwrap_or(after.len());
        for k in 0..i {
            map.push(out.len() + k);
        }
        out.push_str(&rest[..i]);
        for _ in 0..MARKER.len() + end {
            map.push(out.len());
        }
        done += i + MARKER.len() + end;
        rest = &source[done..];
    }
    for k in 0..=rest.len() {
        map.push(out.len() + k);
    }
    out.push_str(rest);
    (out, map)
}

/// naga's IR handles in words: "naga::ir::Expression [14]" → "this expression",
/// "Function [35] 'sh_ambient'" → "function 'sh_ambient'", "Expression [14]" → "this
/// expression". Other text is kept.
pub fn plain_ir(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(open) = rest.find(" [") {
        let tail = &rest[open + 2..];
        let digits = tail
            .find(|c: char| !c.is_ascii_digit())
            .unwrap_or(tail.len());
        let closes = digits > 0 && tail[digits..].starts_with(']');
        let head = &rest[..open];
        let word_start = head
            .rfind(|c: char| !c.is_ascii_alphabetic())
            .map_or(0, |p| p + 1);
        let word = &head[word_start..];
        if !closes || !word.starts_with(|c: char| c.is_ascii_uppercase()) {
            out.push_str(&rest[..open + 2]);
            rest = tail;
            continue;
        }
        let before = head[..word_start]
            .strip_suffix("naga::ir::")
            .unwrap_or(&head[..word_start]);
        let after = &tail[digits + 1..];
        out.push_str(before);
        if !after.starts_with(" '") {
            out.push_str("this ");
        }
        out.push_str(&word.to_ascii_lowercase());
        rest = after;
    }
    out.push_str(rest);
    out
}

/// Where in `source` the item a span-less message names is declared: "Entry point fs_main at
/// Fragment is invalid", "function 'f' …", "… `f` …" → the byte offset of `fn NAME`. naga
/// reports some errors without a span; the line of the function is better than none.
pub fn locate(message: &str, source: &str) -> Option<usize> {
    let mut names: Vec<&str> = Vec::new();
    if let Some(rest) = message.split("Entry point ").nth(1) {
        names.extend(rest.split(' ').next());
    }
    for quote in ['\'', '`'] {
        names.extend(message.split(quote).skip(1).step_by(2));
    }
    names.into_iter().find_map(|name| {
        let ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
        if name.is_empty() || !name.chars().all(ident) {
            return None;
        }
        source
            .match_indices(&format!("fn {name}"))
            .find_map(|(i, m)| {
                let next = source[i + m.len()..].chars().next();
                (!next.is_some_and(ident)).then_some(i)
            })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markers_are_stripped_and_offsets_follow() {
        let src = "dot(v, frameX_naga_oil_mod_XONWXK43IX.sh_red)";
        let (s, map) = strip_markers(src);
        assert_eq!(s, "dot(v, frame.sh_red)");
        assert_eq!(map.len(), src.len() + 1);
        let dot = src.find(".sh_red").unwrap();
        assert_eq!(&s[map[dot]..], ".sh_red)");
        assert_eq!(map[src.len()], s.len());
        assert_eq!(strip_markers("plain").0, "plain");
    }

    #[test]
    fn spanless_errors_find_their_function() {
        let src = "fn vs_main() {}\nfn fs_floor_x() {}\nfn fs_floor() {}\n";
        let at = locate("Entry point fs_floor at Fragment is invalid", src).unwrap();
        assert_eq!(&src[at..at + 11], "fn fs_floor");
        assert_eq!(at, src.find("fn fs_floor(").unwrap());
        assert!(locate("function 'vs_main' is invalid", src).is_some());
        assert_eq!(locate("no names here", src), None);
    }

    #[test]
    fn ir_handles_read_as_words() {
        assert_eq!(
            plain_ir("Function [35] 'sh_ambient' is invalid"),
            "function 'sh_ambient' is invalid"
        );
        assert_eq!(plain_ir("naga::ir::Expression [14]"), "this expression");
        assert_eq!(
            plain_ir("Expression [14] is invalid"),
            "this expression is invalid"
        );
        assert_eq!(plain_ir("array [4] of x"), "array [4] of x");
        assert_eq!(plain_ir("a [b]"), "a [b]");
    }
}
