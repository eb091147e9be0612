//! Measures naga's parse + validate time against source size, for the shapes of large WGSL that are
//! slowest (naga's front end is quadratic on them), to choose `shaders::MAX_SOURCE_BYTES`. naga runs on
//! a thread with a 1 GiB stack so the deep shapes do not overflow it. Run with
//! `cargo run --release -p shadecheck-shaders --example source_size [SIZES]` (SIZES: comma-separated
//! bytes, default 16384,32768,65536,131072). A shape stops growing once it takes over 3 s.

use std::time::Instant;

use shadecheck_shaders::naga;

/// One function whose body repeats `statement` until the source is `bytes` long.
fn body(statement: &str, bytes: usize) -> String {
    let mut s = String::from("fn f(a: f32) -> f32 {\n    var x = a;\n");
    while s.len() < bytes {
        s += statement;
    }
    s + "    return x;\n}\n"
}

/// One `let` whose expression is `head` and `repeat` until the source is `bytes` long.
fn expression(head: &str, repeat: &str, tail: &str, bytes: usize) -> String {
    let mut s = format!("fn f(a: u32) -> u32 {{\n    let y = {head}");
    while s.len() < bytes {
        s += repeat;
    }
    s + tail + ";\n    return y;\n}\n"
}

type Shape = (&'static str, fn(usize) -> String);

const SHAPES: [Shape; 6] = [
    ("`x+=1;` repeated", |b| body("x+=1;", b)),
    ("`x = x * 1.0001 + 0.5;`", |b| body("    x = x * 1.0001 + 0.5;\n", b)),
    ("`let y = a+a+…+a;`", |b| expression("a", "+a", "", b)),
    ("`let y = ~~…~a;`", |b| expression("", "~", "a", b)),
    ("`if … else if …` chain", |b| body("if x > 1.0 { x = 0.0; } else if x < 0.0 { x = 1.0; }\n", b)),
    ("`const c = 1.+1.+…;`", |b| {
        let mut s = String::from("const c = 1.");
        while s.len() < b {
            s += "+1.";
        }
        s + ";\n"
    }),
];

fn parse_and_validate(source: &str) -> bool {
    naga::front::wgsl::parse_str(source).is_ok_and(|module| {
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), Default::default()).validate(&module).is_ok()
    })
}

fn main() {
    let sizes: Vec<usize> = std::env::args()
        .nth(1)
        .map(|s| s.split(',').filter_map(|x| x.parse().ok()).collect())
        .unwrap_or_else(|| vec![16_384, 32_768, 65_536, 131_072]);
    for (name, make) in SHAPES {
        for &bytes in &sizes {
            let source = make(bytes);
            let worker = std::thread::Builder::new().stack_size(1 << 30).spawn(move || {
                let t = Instant::now();
                let valid = parse_and_validate(&source);
                (t.elapsed().as_secs_f64(), valid)
            });
            let Ok((seconds, valid)) = worker.expect("a thread with a 1 GiB stack").join() else {
                println!("{name:28} {bytes:>8} bytes: naga panicked");
                break;
            };
            let verdict = if valid { "valid" } else { "rejected" };
            println!("{name:28} {bytes:>8} bytes: {seconds:7.3} s ({verdict})");
            if seconds > 3.0 {
                break;
            }
        }
    }
}
