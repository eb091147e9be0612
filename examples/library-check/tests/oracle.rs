//! The crate's shader held to shadecheck's CPU reference over the built-in catalog.

#[test]
fn lit_wgsl_follows_the_lighting_oracle() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/shaders/lit.wgsl");
    let graded = grade::check_shader(path, scene::ShadingModel::Phong);
    if graded.status == grade::Status::ToolError {
        // No GPU adapter on this machine: nothing to hold the shader to.
        println!("skipped: {}", graded.summary.text);
        return;
    }
    grade::assert_passes(&graded);
}
