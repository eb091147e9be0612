//! The read stage: what a WGSL source may be before naga sees it (its size, a byte-order mark), and
//! the stack naga parses on (where a byte offset is shown to a person: the `location` crate).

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bom_is_stripped_and_nothing_else() {
        assert_eq!(strip_bom("\u{feff}fn f() {}"), "fn f() {}");
        assert_eq!(strip_bom("fn f() {}"), "fn f() {}");
        assert_eq!(strip_bom("\u{feff}\u{feff}x"), "\u{feff}x");
    }
}
