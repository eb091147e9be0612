// a BOM, then a missing semicolon on line 3
fn f() -> f32 {
    let x = 1.0
    return x;
}
