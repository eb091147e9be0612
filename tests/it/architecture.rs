//! The workspace's dependency graph, as `cargo metadata` resolves it, held to ARCHITECTURE.md: data flows
//! one way (each crate's direct workspace dependencies are exactly the ones listed here, so a new edge
//! is a deliberate change of this table and of the document), only `gpu` links wgpu, only `glsl` links
//! glslang, and the crates a report, a fuzz target or another tool takes stay free of both.

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

use serde_json::Value;

/// Each workspace crate (package name without `shadecheck-`) and its direct normal dependencies among
/// the workspace's crates. The binary (`shadecheck`) may call any library.
const EDGES: &[(&str, &[&str])] = &[
    ("lighting", &[]),
    ("scene", &["lighting"]),
    ("files", &[]),
    ("location", &[]),
    ("framebuffer", &["files"]),
    ("reference", &["framebuffer", "lighting", "scene"]),
    ("shaders", &["location", "scene"]),
    ("glsl", &["location", "scene", "shaders"]),
    ("gpu", &["framebuffer", "scene", "shaders"]),
    ("compare", &["files", "framebuffer"]),
    ("golden", &["files", "framebuffer", "reference", "scene"]),
    ("outcome", &["compare", "location"]),
    ("intake", &["outcome", "shaders"]),
    ("browser", &[]),
    ("page", &["lighting", "outcome", "scene"]),
    ("judge", &["compare", "framebuffer", "outcome", "reference", "scene"]),
    (
        "grade",
        &[
            "browser",
            "compare",
            "files",
            "framebuffer",
            "glsl",
            "golden",
            "gpu",
            "intake",
            "judge",
            "outcome",
            "page",
            "reference",
            "scene",
            "shaders",
        ],
    ),
    ("report", &["files", "framebuffer", "outcome"]),
    ("platform", &["files", "grade", "outcome", "report", "scene"]),
    ("measure", &["compare", "files", "framebuffer", "glsl", "gpu", "grade", "judge", "reference", "scene", "shaders"]),
    ("testkit", &[]),
];

/// The crates whose dependency trees must hold neither wgpu nor glslang: everything below the GPU and
/// the GLSL front end, the judge, the plain results, the front stages the fuzz target runs, reports.
const GPU_FREE: &[&str] = &[
    "browser",
    "lighting",
    "location",
    "scene",
    "files",
    "framebuffer",
    "reference",
    "compare",
    "golden",
    "outcome",
    "intake",
    "judge",
    "page",
    "report",
    "testkit",
];

struct Graph {
    /// Package id → name.
    names: BTreeMap<String, String>,
    /// Package id → the ids of its normal (not dev, not build) dependencies.
    deps: BTreeMap<String, Vec<String>>,
    workspace: BTreeSet<String>,
}

fn graph() -> Graph {
    let host = String::from_utf8(Command::new("rustc").arg("-vV").output().expect("rustc runs").stdout).unwrap();
    let host = host.lines().find_map(|l| l.strip_prefix("host: ")).expect("rustc -vV names the host").to_string();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--filter-platform", &host])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(out.status.success(), "cargo metadata: {}", String::from_utf8_lossy(&out.stderr));
    let m: Value = serde_json::from_slice(&out.stdout).expect("cargo metadata prints JSON");
    let names = m["packages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p["id"].as_str().unwrap().to_string(), p["name"].as_str().unwrap().to_string()))
        .collect();
    let workspace =
        m["workspace_members"].as_array().unwrap().iter().map(|v| v.as_str().unwrap().to_string()).collect();
    let deps = m["resolve"]["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| {
            let normal = n["deps"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|d| d["dep_kinds"].as_array().unwrap().iter().any(|k| k["kind"].is_null()))
                .map(|d| d["pkg"].as_str().unwrap().to_string())
                .collect();
            (n["id"].as_str().unwrap().to_string(), normal)
        })
        .collect();
    Graph { names, deps, workspace }
}

impl Graph {
    fn id(&self, short: &str) -> &str {
        let name = format!("shadecheck-{short}");
        self.names
            .iter()
            .find(|(id, n)| **n == name && self.workspace.contains(*id))
            .map(|(id, _)| id.as_str())
            .unwrap_or_else(|| panic!("no workspace crate {name}"))
    }

    /// Every package `id` depends on, directly or not, by name.
    fn tree(&self, id: &str) -> BTreeSet<String> {
        let mut seen = BTreeSet::new();
        let mut todo = vec![id.to_string()];
        while let Some(next) = todo.pop() {
            for d in self.deps.get(&next).into_iter().flatten() {
                if seen.insert(self.names[d].clone()) {
                    todo.push(d.clone());
                }
            }
        }
        seen
    }
}

#[test]
fn the_workspace_graph_is_the_documented_one() {
    let g = graph();
    let listed: BTreeSet<String> = EDGES.iter().map(|(c, _)| format!("shadecheck-{c}")).collect();
    let members: BTreeSet<String> =
        g.workspace.iter().map(|id| g.names[id].clone()).filter(|n| n != "shadecheck").collect();
    assert_eq!(listed, members, "every workspace crate is in EDGES (and ARCHITECTURE.md), and only they are");
    for (krate, allowed) in EDGES {
        let direct: BTreeSet<String> = g.deps[g.id(krate)]
            .iter()
            .filter(|d| g.workspace.contains(*d))
            .map(|d| g.names[d].trim_start_matches("shadecheck-").to_string())
            .collect();
        let allowed: BTreeSet<String> = allowed.iter().map(|s| s.to_string()).collect();
        assert_eq!(direct, allowed, "{krate}'s workspace dependencies changed: update EDGES and ARCHITECTURE.md");
    }
}

#[test]
fn only_gpu_links_wgpu_only_glsl_links_glslang_and_the_plain_crates_neither() {
    let g = graph();
    for krate in GPU_FREE {
        let tree = g.tree(g.id(krate));
        for banned in ["wgpu", "wgpu-core", "wgpu-hal", "glslang", "glslang-sys", "shadecheck-gpu", "shadecheck-glsl"] {
            assert!(!tree.contains(banned), "{krate} depends on {banned}: it must stay GPU- and glslang-free");
        }
    }
    for (krate, _) in EDGES {
        let direct: BTreeSet<String> = g.deps[g.id(krate)].iter().map(|d| g.names[d].clone()).collect();
        assert!(*krate == "gpu" || !direct.contains("wgpu"), "{krate} depends on wgpu directly: only gpu may");
        assert!(*krate == "glsl" || !direct.contains("glslang"), "{krate} depends on glslang directly: only glsl may");
    }
    // The front stages' tree is what the grade_front fuzz target builds: naga without its GPU path.
    let intake = g.tree(g.id("intake"));
    assert!(intake.contains("naga") && !intake.contains("wgpu-hal"), "intake: {intake:?}");
}

#[test]
fn nothing_depends_on_measure_platform_report_or_testkit_but_the_binary_and_tests() {
    let g = graph();
    // The last stages: only the binary calls them, and of them only `platform` (the platforms' runs and
    // kits) writes `report`'s formats.
    for (top, besides) in
        [("measure", None), ("platform", None), ("report", Some("shadecheck-platform")), ("testkit", None)]
    {
        let id = g.id(top).to_string();
        for member in &g.workspace {
            let name = &g.names[member];
            if name != "shadecheck" && Some(name.as_str()) != besides {
                assert!(!g.deps[member].contains(&id), "{name} depends on {top}: only the binary may");
            }
        }
    }
}
