//! Limits on WGSL that naga cannot handle without overflowing the stack. naga lowers
//! expressions recursively, one stack frame per operand, so a single expression of 20,000
//! `+` terms (or parentheses nested thousands deep) aborts the process — `validate-shaders`
//! and the viewer's `--shader-dir` reload alike; a stack overflow cannot be caught. This scan
//! runs first and refuses such source with an ordinary error.
//!
//! Limits (far beyond hand-written or generated game shaders, which stay below a hundred):
//! [`MAX_OPERATORS`] operators in one statement and [`MAX_NESTING`] levels of `(`/`[`.
//! Measured with naga 30 in this build (`materials_io::probe_naga_stack`): parsing takes about
//! 0.5 KB of stack per `+` term — 4,000 terms fit in a 2 MiB thread stack, 8,000 do not;
//! 16,000 fit in 8 MiB, 20,000 do not. The limit leaves a factor of 4 on a 2 MiB test thread,
//! and `validate-shaders` runs naga on a 64 MiB thread on top.

/// Most operators (`+`, `*`, `==`, `&&`, …) one statement may hold.
pub const MAX_OPERATORS: usize = 1000;
/// Deepest nesting of parentheses and brackets.
pub const MAX_NESTING: usize = 128;

const OPERATOR_CHARS: &[u8] = b"+-*/%&|^<>!=~";

/// Checks `source` against the limits; the error names the line of the statement. Text: it
/// becomes a shader diagnostic's message, as naga's errors do.
pub fn check(source: &str) -> Result<(), String> {
    let bytes = source.as_bytes();
    let (mut i, mut line) = (0usize, 1usize);
    let (mut operators, mut statement_line) = (0usize, 1usize);
    let mut depth = 0usize;
    let mut prev_operator = false;
    while i < bytes.len() {
        let b = bytes[i];
        if b == b'/' && bytes.get(i + 1) == Some(&b'/') {
            while i < bytes.len() && bytes[i] != b'\n' {
                i += 1;
            }
            continue;
        }
        if b == b'/' && bytes.get(i + 1) == Some(&b'*') {
            i = skip_block_comment(bytes, i, &mut line);
            continue;
        }
        let is_operator = OPERATOR_CHARS.contains(&b);
        match b {
            b'\n' => line += 1,
            b';' | b'{' | b'}' => {
                operators = 0;
                statement_line = line;
            }
            b'(' | b'[' => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Err(format!(
                        "line {line}: parentheses nested more than {MAX_NESTING} deep; \
                         split the expression (naga would overflow its stack)"
                    ));
                }
            }
            b')' | b']' => depth = depth.saturating_sub(1),
            _ => {}
        }
        // A run of operator characters (`<=`, `&&`, `->`) is one operator.
        if is_operator && !prev_operator {
            operators += 1;
            if operators > MAX_OPERATORS {
                return Err(format!(
                    "line {statement_line}: a statement with more than {MAX_OPERATORS} \
                     operators; split it into several (naga would overflow its stack)"
                ));
            }
        }
        prev_operator = is_operator;
        i += 1;
    }
    Ok(())
}

/// The guard, then naga's WGSL parser and validator (all capabilities `validate-shaders`
/// assumes): the checks a WGSL file gets, from a string (fuzzing, tests).
pub fn validate_source(source: &str) -> Result<(), String> {
    check(source)?;
    let module = naga::front::wgsl::parse_str(source).map_err(|e| e.message().to_string())?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        super::shaders::default_capabilities(),
    )
    .validate(&module)
    .map(drop)
    .map_err(|e| e.as_inner().to_string())
}

/// Skips a (nested) block comment starting at `i`, counting its lines.
fn skip_block_comment(bytes: &[u8], mut i: usize, line: &mut usize) -> usize {
    let mut level = 0usize;
    while i < bytes.len() {
        match (bytes[i], bytes.get(i + 1)) {
            (b'/', Some(b'*')) => {
                level += 1;
                i += 2;
            }
            (b'*', Some(b'/')) => {
                level -= 1;
                i += 2;
                if level == 0 {
                    return i;
                }
            }
            (b'\n', _) => {
                *line += 1;
                i += 1;
            }
            _ => i += 1,
        }
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sum(terms: usize) -> String {
        let expr = vec!["x"; terms].join(" + ");
        format!("fn f(x: f32) -> f32 {{\n  return {expr};\n}}\n")
    }

    #[test]
    fn long_sums_and_deep_nesting_are_refused_with_the_line() {
        assert!(check(&sum(100)).is_ok());
        let e = check(&sum(20_000)).expect_err("too long");
        assert!(e.contains("line 1") || e.contains("line 2"), "{e}");
        let nested = format!("const c = {}1{};", "(".repeat(500), ")".repeat(500));
        assert!(check(&nested).expect_err("deep").contains("nested"));
        // Operators in comments do not count.
        let commented = format!(
            "// {}\n/* {} */ fn f() {{}}",
            "+ ".repeat(5000),
            "- ".repeat(5000)
        );
        assert!(check(&commented).is_ok());
    }
}
