//! File and folder names made from students' names, which come from whatever a class handed in.
//!
//! A sanitised name is one path component on every common file system: no separators, no `.` or `..`
//! (no leading dot at all, so nothing hidden), no control, bidirectional or zero-width characters, none
//! of Windows' reserved characters or device names, no trailing dot or space, at most [`MAX_NAME_BYTES`]
//! bytes of UTF-8, never empty. Letters of any script and accents are kept as they are.

use std::collections::HashSet;

use crate::escape::is_unsafe_char;

/// The longest sanitised name, in bytes of UTF-8 (file systems allow 255; this leaves room for suffixes).
pub const MAX_NAME_BYTES: usize = 80;

/// The name given to a student whose name sanitises to nothing.
pub const EMPTY_NAME: &str = "unnamed";

/// `name` as one safe path component (see the module docs). Deterministic and idempotent:
/// `sanitise_name(&sanitise_name(x)) == sanitise_name(x)`.
pub fn sanitise_name(name: &str) -> String {
    let mut out = String::with_capacity(name.len().min(MAX_NAME_BYTES * 2));
    for c in name.chars() {
        let c =
            if is_unsafe_char(c) || c.is_control() || matches!(c, '/' | '\\' | ':' | '*' | '?' | '"' | '<' | '>' | '|')
            {
                '_'
            } else if c.is_whitespace() {
                ' '
            } else {
                c
            };
        // No `..` anywhere: a run of dots is one dot.
        if c == '.' && out.ends_with('.') {
            continue;
        }
        out.push(c);
        if out.len() > MAX_NAME_BYTES * 2 {
            break;
        }
    }
    let mut name = trim(&out).to_string();
    if name.len() > MAX_NAME_BYTES {
        name = trim(truncate(&name, MAX_NAME_BYTES)).to_string();
    }
    if name.is_empty() {
        name = EMPTY_NAME.to_string();
    }
    if is_reserved_on_windows(&name) {
        // `NUL.wgsl` is as reserved as `NUL`: mark the stem, not the end.
        let stem_end = name.find('.').unwrap_or(name.len());
        name.insert(stem_end, '_');
    }
    name
}

/// The sanitised `names`, made distinct where two would collide: the later of two equal names (equal
/// ignoring case, as on macOS and Windows) gets `-2`, `-3`, … Deterministic for a given order.
pub fn unique_names(names: &[String]) -> Vec<String> {
    let mut taken: HashSet<String> = HashSet::new();
    names
        .iter()
        .map(|name| {
            let base = sanitise_name(name);
            let mut candidate = base.clone();
            let mut n = 2u64;
            while taken.contains(&candidate.to_lowercase()) {
                let suffix = format!("-{n}");
                candidate = format!("{}{suffix}", trim(truncate(&base, MAX_NAME_BYTES - suffix.len())));
                n += 1;
            }
            taken.insert(candidate.to_lowercase());
            candidate
        })
        .collect()
}

/// `s` without leading dots and spaces (hidden files, `.`/`..`) or trailing ones (Windows drops them).
fn trim(s: &str) -> &str {
    s.trim_matches(|c: char| c == '.' || c == ' ')
}

/// The longest prefix of `s` of at most `max` bytes that ends on a character boundary.
fn truncate(s: &str, max: usize) -> &str {
    if s.len() <= max {
        return s;
    }
    let mut end = max;
    while !s.is_char_boundary(end) {
        end -= 1;
    }
    &s[..end]
}

/// Windows' device names (`CON`, `NUL`, `COM1`, …), reserved with any extension.
fn is_reserved_on_windows(name: &str) -> bool {
    let stem = name.split('.').next().unwrap_or("").trim_end().to_ascii_uppercase();
    matches!(stem.as_str(), "CON" | "PRN" | "AUX" | "NUL")
        || ((stem.starts_with("COM") || stem.starts_with("LPT"))
            && stem.len() == 4
            && stem.as_bytes()[3].is_ascii_digit()
            && stem.as_bytes()[3] != b'0')
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn letters_and_accents_stay_and_separators_go() {
        assert_eq!(sanitise_name("Zoë Łukasz-Müller"), "Zoë Łukasz-Müller");
        assert_eq!(sanitise_name("山田 太郎"), "山田 太郎");
        assert_eq!(sanitise_name("../../etc/passwd"), "_._etc_passwd");
        assert_eq!(sanitise_name("a\\b:c*d?e\"f<g>h|i"), "a_b_c_d_e_f_g_h_i");
        assert_eq!(sanitise_name("new\nline\ttab"), "new_line_tab");
        assert_eq!(sanitise_name("rlo\u{202E}gpj.exe"), "rlo_gpj.exe");
        assert_eq!(sanitise_name("<script>alert(1)</script>"), "_script_alert(1)__script_");
    }

    #[test]
    fn no_dot_names_hidden_files_or_trailing_dots() {
        for (input, expected) in [
            ("..", EMPTY_NAME),
            (".", EMPTY_NAME),
            ("", EMPTY_NAME),
            ("   ", EMPTY_NAME),
            (".hidden", "hidden"),
            ("a..b", "a.b"),
            ("name. ", "name"),
            ("...x...", "x"),
        ] {
            assert_eq!(sanitise_name(input), expected, "{input:?}");
        }
        assert!(!sanitise_name("a....b").contains(".."));
    }

    #[test]
    fn windows_device_names_are_changed() {
        assert_eq!(sanitise_name("CON"), "CON_");
        assert_eq!(sanitise_name("nul.wgsl"), "nul_.wgsl");
        assert_eq!(sanitise_name("COM1"), "COM1_");
        assert_eq!(sanitise_name("COM0"), "COM0");
        assert_eq!(sanitise_name("CONSOLE"), "CONSOLE");
    }

    #[test]
    fn long_names_are_cut_on_a_character_boundary() {
        let long = "é".repeat(100);
        let name = sanitise_name(&long);
        assert!(name.len() <= MAX_NAME_BYTES);
        assert_eq!(name, "é".repeat(MAX_NAME_BYTES / 2));
        let huge = "x".repeat(1 << 20);
        assert_eq!(sanitise_name(&huge).len(), MAX_NAME_BYTES);
    }

    #[test]
    fn sanitising_is_idempotent() {
        for input in ["../a", "CON", ".x.", "é".repeat(90).as_str(), "a  b", "a\u{0}b", "x. .y", "COM1 .txt"] {
            let once = sanitise_name(input);
            assert_eq!(sanitise_name(&once), once, "{input:?}");
        }
    }

    #[test]
    fn unique_names_are_distinct_ignoring_case_and_deterministic() {
        let names: Vec<String> =
            ["alice", "Alice", "alice", "alice-2", "bob/", "bob?", &"x".repeat(200), &"x".repeat(201)]
                .iter()
                .map(|s| s.to_string())
                .collect();
        let unique = unique_names(&names);
        assert_eq!(&unique[..6], ["alice", "Alice-2", "alice-3", "alice-2-2", "bob_", "bob_-2"]);
        let lower: HashSet<String> = unique.iter().map(|n| n.to_lowercase()).collect();
        assert_eq!(lower.len(), names.len());
        assert!(unique.iter().all(|n| n.len() <= MAX_NAME_BYTES && sanitise_name(n) == *n));
        assert_eq!(unique, unique_names(&names));
    }
}
