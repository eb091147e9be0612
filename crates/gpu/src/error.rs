//! Everything that can go wrong between a frame and its image, with what to do about it.

/// A failed GPU operation. Each message names the adapter (as `AdapterDescription` displays it) or the
/// shader file, and says what to do.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    /// The adapter description does not name an adapter this process sees.
    #[error(
        "no adapter #{index} ({name}) in this process; list them again with `gpu::adapters()` \
         (`WGPU_BACKEND` and `WGPU_ADAPTER_NAME` filter the list)"
    )]
    NoSuchAdapter { index: usize, name: String },
    /// The adapter refused to create a device.
    #[error("{adapter}: could not create a device ({message}); try another adapter (`WGPU_BACKEND=vulkan` or `gl`)")]
    Device { adapter: String, message: String },
    /// The WGSL does not parse or validate; the message is naga's diagnostic with file:line:column.
    #[error("{0}{advice}", advice = shader_advice(.0))]
    // Not marked as the error's source: the message already is naga's whole diagnostic, and an error
    // chain printing it again as "caused by" would only repeat it.
    Shader(shaders::ShaderError),
    /// wgpu rejected the shader module or the pipeline (usually: the shader does not follow the
    /// contract's bindings, attributes or entry points). `problems` lists what the interface check found.
    #[error("{adapter}: {path}: the render pipeline could not be created:\n{message}{}", hints(problems))]
    Pipeline { adapter: String, path: String, message: String, problems: Vec<shaders::InterfaceProblem> },
    /// The module does not follow the student contract (checked before any pipeline is built, so
    /// wgpu's own messages never come first); `problems` say what to change, in the lecture's words.
    #[error("{path}: the shader does not follow shaders/contract.wgsl:\n{}", list(problems))]
    Contract { path: String, problems: Vec<shaders::InterfaceProblem> },
    /// The frame itself cannot be drawn (size, mismatched vertex arrays, indices out of range).
    #[error("the frame cannot be drawn: {0}; fix the scene (or the mesh) that produced it")]
    Frame(String),
    /// wgpu reported an error while drawing or reading back.
    #[error("{adapter}: {path}: drawing failed:\n{message}")]
    Draw { adapter: String, path: String, message: String },
    /// The draw did not finish in time (a shader loop that never ends, or a hung driver). The device
    /// draws nothing else until it has ended ([`GpuError::Busy`]).
    #[error(
        "{adapter}: {path}: the draw did not finish within {seconds} s; check the shader's loops end \
         (this device draws nothing else until that draw has ended)"
    )]
    Timeout { adapter: String, path: String, seconds: u64 },
    /// An earlier draw on this device exceeded its time limit and has not ended: the device draws
    /// nothing until it has (in-process nothing can stop it; only ending the process does).
    #[error(
        "{adapter}: this device cannot draw now: an earlier draw with {path} did not finish within {seconds} s \
         and is still running; check that shader's loops end, and render in a new process (or once it ends)"
    )]
    Busy { adapter: String, path: String, seconds: u64 },
    /// The static checks found that the shader would hang or crash the GPU (see [`shaders::lint`]); it
    /// was not handed to the driver.
    #[error(
        "{path}: not drawn, because it would hang or crash the GPU:\n{}\nfix these and render again",
        list(problems)
    )]
    Refused { path: String, problems: Vec<shaders::LintProblem> },
    /// The device was lost (driver reset or crash); a new `Gpu` must be opened.
    #[error("{adapter}: the device was lost ({message}); open the adapter again with `Gpu::open`")]
    DeviceLost { adapter: String, message: String },
}

/// What to do about a shader error: where naga marked a place, fix it there.
fn shader_advice(e: &shaders::ShaderError) -> &'static str {
    match e {
        shaders::ShaderError::Parse { location: None, .. } => "\nfix the shader and render again",
        shaders::ShaderError::TooLarge { .. } | shaders::ShaderError::Overrides { .. } => "",
        _ => "\nfix the shader at the place marked above and render again",
    }
}

/// One problem a line, indented.
fn list(problems: &[impl std::fmt::Display]) -> String {
    problems.iter().map(|p| format!("  - {p}")).collect::<Vec<_>>().join("\n")
}

fn hints(problems: &[shaders::InterfaceProblem]) -> String {
    if problems.is_empty() {
        return String::new();
    }
    let list: Vec<String> = problems.iter().map(|p| format!("  - {p}")).collect();
    format!("\nthe shader does not follow shaders/contract.wgsl:\n{}", list.join("\n"))
}

impl From<shaders::ShaderError> for GpuError {
    fn from(e: shaders::ShaderError) -> Self {
        GpuError::Shader(e)
    }
}
