//! Where a source nests too deeply for naga: its "Parser recursion limit exceeded" error carries no
//! span, so the place is found here from the brackets.

/// naga's WGSL parser stops at 200 nested rules, and each `(`, `[` or `{` costs it one (an expression
/// or a statement) besides the few rules around the outermost; past this depth a source is too deep.
pub(crate) const NAGA_NESTING_LIMIT: usize = 190;

/// The nesting of a source: the byte offset of the first bracket at which it reaches
/// `min(deepest, NAGA_NESTING_LIMIT)` levels, and the deepest level it reaches. Comments (`//` to the end
/// of the line, `/* */`, which nest in WGSL) are skipped. `None`: no brackets at all.
pub(crate) fn deepest_nesting(source: &str) -> Option<(usize, usize)> {
    let deepest = depths(source).map(|(_, depth)| depth).max()?;
    let target = deepest.min(NAGA_NESTING_LIMIT);
    let offset = depths(source).find(|&(_, depth)| depth == target).map(|(offset, _)| offset)?;
    Some((offset, deepest))
}

/// Every opening bracket outside comments, with the depth it opens (1 for an outermost bracket).
fn depths(source: &str) -> impl Iterator<Item = (usize, usize)> + '_ {
    let bytes = source.as_bytes();
    let (mut i, mut depth, mut comment_depth) = (0, 0usize, 0usize);
    std::iter::from_fn(move || {
        while i < bytes.len() {
            let (here, next) = (bytes[i], bytes.get(i + 1).copied());
            i += 1;
            if comment_depth > 0 {
                match (here, next) {
                    (b'*', Some(b'/')) => (comment_depth, i) = (comment_depth - 1, i + 1),
                    (b'/', Some(b'*')) => (comment_depth, i) = (comment_depth + 1, i + 1),
                    _ => {}
                }
                continue;
            }
            match (here, next) {
                (b'/', Some(b'/')) => i = bytes[i..].iter().position(|&b| b == b'\n').map_or(bytes.len(), |p| i + p),
                (b'/', Some(b'*')) => (comment_depth, i) = (1, i + 1),
                (b'(' | b'[' | b'{', _) => {
                    depth += 1;
                    return Some((i - 1, depth));
                }
                (b')' | b']' | b'}', _) => depth = depth.saturating_sub(1),
                _ => {}
            }
        }
        None
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_place_is_the_bracket_where_naga_gives_up() {
        // 2000 parentheses on line 2: naga stops near the 190th; that is the column reported.
        let source = format!("fn f() {{\n    let x = {}1.0{};\n}}\n", "(".repeat(2000), ")".repeat(2000));
        let (offset, deepest) = deepest_nesting(&source).unwrap();
        assert_eq!(deepest, 2001, "the function's brace and 2000 parentheses");
        let first_paren = source.find("((").unwrap();
        assert_eq!(offset, first_paren + NAGA_NESTING_LIMIT - 2);
    }

    #[test]
    fn a_shallow_source_points_at_its_deepest_bracket_and_comments_do_not_count() {
        let source = "// ((((((\n/* [[[[ /* {{{{ */ ]]]] */ fn f() { let x = (1.0 + (2.0)); }";
        let (offset, deepest) = deepest_nesting(source).unwrap();
        assert_eq!(deepest, 3);
        assert_eq!(&source[offset..offset + 4], "(2.0");
        assert_eq!(deepest_nesting("let x = 1;"), None);
    }
}
