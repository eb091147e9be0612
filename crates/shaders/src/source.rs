//! The read stage: what a WGSL source may be before naga sees it (its size, a byte-order mark), and
//! how a byte offset in it is shown to a person (`path:line:column` and the source line).

/// The largest WGSL source, in bytes, that [`crate::validate`] parses.
///
/// naga 30's front end is quadratic on long functions and long expressions, and it recurses once per
/// operator of a chain like `~~…~x` or `a+a+…`. Parse + validate of generated worst cases on this
/// project's 2-core machine (naga optimised; first figure with the machine idle, second with other
/// builds running; `cargo run --release -p shadecheck-shaders --example source_size` repeats it):
///
/// | shape (one function or one `const`) | 32 KiB        | 64 KiB        | 1 MiB  |
/// |--------------------------------------|---------------|---------------|--------|
/// | `x+=1;` repeated                     | 0.11 / 0.28 s | 0.50 / 0.83 s |        |
/// | `let y = a+a+…+a;`                   | 0.12 / 0.21 s | 0.38 / 0.67 s |        |
/// | `const c = 1.+1.+…;`                 | 0.11 / 0.23 s | 0.37 / 0.61 s |        |
/// | `x = x * 1.0001 + 0.5;` repeated     | 0.02 / 0.04 s | 0.06 / 0.09 s | 15.2 s |
/// | `let y = ~~…~a;` (64 Ki deep)        | 0.04 s        | 0.07 s        |        |
///
/// 64 KiB keeps every shape under a second (issue 9 saw 1.1 s at 270 KB and 14.6 s at 1 MB, and the
/// quadratic shapes take 4 × as long at each doubling), and is 16 times the project's own shaders
/// (about 4 KB each): no hand-written lighting shader comes near it.
pub const MAX_SOURCE_BYTES: usize = 64 * 1024;

/// The stack naga runs on: the deepest operator chain that fits in [`MAX_SOURCE_BYTES`] (`!!…!x`, one
/// level per byte) needed between 32 and 40 MiB (under 640 bytes a level); this is 1 KiB a byte. A
/// thread's default 2 MiB overflows at a 16 KiB chain, which aborts the whole process. Only the pages
/// a parse touches are ever committed.
pub(crate) const PARSER_STACK_BYTES: usize = MAX_SOURCE_BYTES * 1024;

/// The UTF-8 byte-order mark some editors write at the start of a file.
const BOM: char = '\u{feff}';

/// `source` without a leading UTF-8 byte-order mark. An editor shows no character for it, so line and
/// column numbers counted in what remains are the ones the person sees.
pub(crate) fn strip_bom(source: &str) -> &str {
    source.strip_prefix(BOM).unwrap_or(source)
}

/// A place in a WGSL file, as editors and compilers name it: `path:line:column` (1-based, the column
/// counted in characters).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Location {
    /// The path the source was attributed to.
    pub path: String,
    /// 1-based line.
    pub line: u32,
    /// 1-based column, in characters.
    pub column: u32,
}

impl Location {
    /// The location of byte `offset` of `source` (clamped to its length and to a character boundary).
    pub fn at(path: &str, source: &str, offset: usize) -> Location {
        let mut offset = offset.min(source.len());
        while !source.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &source[..offset];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let line = before.matches('\n').count() + 1;
        let column = before[line_start..].chars().count() + 1;
        Location { path: path.to_string(), line: saturate(line), column: saturate(column) }
    }
}

fn saturate(n: usize) -> u32 {
    u32::try_from(n).unwrap_or(u32::MAX)
}

impl std::fmt::Display for Location {
    /// `path:line:column`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}:{}", self.path, self.line, self.column)
    }
}

/// How many characters of a long source line a snippet shows on each side of the column.
const SNIPPET_HALF_WIDTH: usize = 40;

/// The source line of `location` with a caret under its column, in the shape of naga's diagnostics:
///
/// ```text
///   ┌─ student.wgsl:3:5
///   │
/// 3 │     loop {
///   │     ^ this loop never ends
/// ```
///
/// A line longer than the terminal is cut around the column (marked `…`).
pub fn snippet(source: &str, location: &Location, label: &str) -> String {
    let text = source.lines().nth(location.line.saturating_sub(1) as usize).unwrap_or("");
    let chars: Vec<char> = text.chars().collect();
    let column = (location.column.saturating_sub(1) as usize).min(chars.len());
    let start = column.saturating_sub(SNIPPET_HALF_WIDTH);
    let end = (column + SNIPPET_HALF_WIDTH).min(chars.len());
    let (lead, tail) = (if start > 0 { "…" } else { "" }, if end < chars.len() { "…" } else { "" });
    let shown: String = chars[start..end].iter().collect();
    let caret_at = lead.chars().count() + column - start;
    let number = location.line.to_string();
    let gutter = " ".repeat(number.len());
    format!(
        "{gutter} ┌─ {location}\n{gutter} │\n{number} │ {lead}{shown}{tail}\n{gutter} │ {}^ {label}\n",
        " ".repeat(caret_at)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locations_count_lines_and_characters_from_one() {
        let source = "ab\ncdé\nf";
        let at = |offset| {
            let l = Location::at("x.wgsl", source, offset);
            (l.line, l.column)
        };
        assert_eq!(at(0), (1, 1));
        assert_eq!(at(3), (2, 1));
        // 'é' is two bytes: the 'f' on line 3 is at byte 8, and an offset inside 'é' rounds down.
        assert_eq!(at(5), (2, 3));
        assert_eq!(at(6), (2, 3));
        assert_eq!(at(8), (3, 1));
        assert_eq!(at(1000), (3, 2));
        assert_eq!(Location::at("x.wgsl", source, 4).to_string(), "x.wgsl:2:2");
    }

    #[test]
    fn a_bom_is_stripped_and_nothing_else() {
        assert_eq!(strip_bom("\u{feff}fn f() {}"), "fn f() {}");
        assert_eq!(strip_bom("fn f() {}"), "fn f() {}");
        assert_eq!(strip_bom("\u{feff}\u{feff}x"), "\u{feff}x");
    }

    #[test]
    fn a_snippet_shows_the_line_and_a_caret_under_the_column() {
        let source = "fn f() {\n    loop {\n    }\n}\n";
        let location = Location { path: "s.wgsl".into(), line: 2, column: 5 };
        let text = snippet(source, &location, "here");
        println!("{text}");
        assert_eq!(text, "  ┌─ s.wgsl:2:5\n  │\n2 │     loop {\n  │     ^ here\n");
    }

    #[test]
    fn a_long_line_is_cut_around_the_column() {
        let line = format!("let x = {}1.0{};", "(".repeat(500), ")".repeat(500));
        let location = Location { path: "s.wgsl".into(), line: 1, column: 300 };
        let text = snippet(&line, &location, "here");
        println!("{text}");
        let shown = text.lines().nth(2).unwrap();
        assert!(shown.starts_with("1 │ …") && shown.ends_with('…'), "{shown}");
        assert_eq!(shown.chars().count(), "1 │ …".chars().count() + 2 * SNIPPET_HALF_WIDTH + 1);
        // The caret sits under the character at the column.
        let caret = text.lines().nth(3).unwrap().chars().position(|c| c == '^').unwrap();
        assert_eq!(shown.chars().nth(caret), line.chars().nth(299));
    }
}
