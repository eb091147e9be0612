//! Nothing panics on any input: random bytes, and random mutations of valid scene files, only ever give
//! `Ok` or a `SceneError`.

use std::path::Path;

use proptest::prelude::*;
use shadecheck_scene::Scene;

const EVIL: &[&str] = &[
    "nan",
    "-nan",
    "inf",
    "-inf",
    "0",
    "-0",
    "-1",
    "1e308",
    "-1e308",
    "1e-308",
    "4294967295",
    "4294967296",
    "-4294967296",
    "9223372036854775807",
    "0.0",
    "\"x\"",
    "[]",
    "[1, 2]",
    "[1, 2, 3, 4]",
    "{}",
    "true",
    "1979-05-27",
    "[nan, 0, 0]",
    "[0, 0, 0]",
    "[1e308, 1e308, 1e308]",
    "\"\"",
    "\"../../../etc/passwd\"",
];

fn seeds() -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
    let mut seeds: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    seeds.sort();
    seeds
}

/// Parses as if the file sat in the catalog (so OBJ paths resolve), and renders the error if any, so
/// that Display is exercised too.
fn parse(text: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/fuzzed.toml");
    match Scene::parse(text, &path) {
        Ok(scene) => {
            let frame = scene.frame().expect("a scene that parsed resolves");
            let _ = frame.content_hash();
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
}

#[derive(Clone, Debug)]
enum Edit {
    Delete(usize, usize),
    Insert(usize, u8),
    Replace(usize, u8),
    /// Replace the value after the n-th `=` with an evil one.
    Value(usize, usize),
    /// Duplicate a line.
    Duplicate(usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), 1..20usize).prop_map(|(a, n)| Edit::Delete(a, n)),
        (any::<usize>(), any::<u8>()).prop_map(|(a, b)| Edit::Insert(a, b)),
        (any::<usize>(), prop::sample::select(b"[]{}=\"#\n ,.-0123456789nfe".to_vec()))
            .prop_map(|(a, b)| Edit::Replace(a, b)),
        (any::<usize>(), 0..EVIL.len()).prop_map(|(a, e)| Edit::Value(a, e)),
        (any::<usize>()).prop_map(Edit::Duplicate),
    ]
}

fn apply(text: &str, edit: &Edit) -> String {
    let mut bytes = text.as_bytes().to_vec();
    let n = bytes.len().max(1);
    match *edit {
        Edit::Delete(at, len) => {
            let at = at % n;
            bytes.drain(at..(at + len).min(bytes.len()));
        }
        Edit::Insert(at, b) => bytes.insert(at % (bytes.len() + 1), b),
        Edit::Replace(at, b) => {
            if !bytes.is_empty() {
                bytes[at % n] = b;
            }
        }
        Edit::Value(which, evil) => {
            let eqs: Vec<usize> = text.match_indices(" = ").map(|(i, _)| i + 3).collect();
            if !eqs.is_empty() {
                let start = eqs[which % eqs.len()];
                let end = text[start..].find(['\n', '#']).map_or(text.len(), |i| start + i);
                return format!("{}{}{}", &text[..start], EVIL[evil], &text[end..]);
            }
        }
        Edit::Duplicate(which) => {
            let lines: Vec<&str> = text.lines().collect();
            if !lines.is_empty() {
                let i = which % lines.len();
                let mut out: Vec<&str> = lines.clone();
                out.insert(i, lines[i]);
                return out.join("\n");
            }
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        parse(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn mutated_scenes_never_panic(seed in any::<usize>(), edits in prop::collection::vec(edit(), 1..6)) {
        let seeds = seeds();
        let mut text = seeds[seed % seeds.len()].clone();
        for e in &edits {
            text = apply(&text, e);
        }
        parse(&text);
    }
}

#[test]
fn every_evil_value_in_every_field_of_every_seed_is_handled() {
    for seed in seeds() {
        let fields = seed.matches(" = ").count();
        for which in 0..fields {
            for evil in 0..EVIL.len() {
                parse(&apply(&seed, &Edit::Value(which, evil)));
            }
        }
    }
}
