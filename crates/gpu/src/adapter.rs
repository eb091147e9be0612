//! The process's one `wgpu::Instance` and the adapters it sees.

use std::sync::OnceLock;

/// An adapter as plain data: enough to name it in every line of output and to open it.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct AdapterDescription {
    /// Position in [`adapters`]' list: what [`crate::Gpu::open`] uses to find it again.
    pub index: usize,
    /// `vulkan`, `gl`, `metal`, `dx12`.
    pub backend: String,
    /// E.g. `llvmpipe (LLVM 19.1.7, 256 bits)`.
    pub name: String,
    /// E.g. `llvmpipe`.
    pub driver: String,
    /// E.g. `Mesa 25.0.7-2`.
    pub driver_info: String,
    /// `Cpu`, `DiscreteGpu`, `IntegratedGpu`, `VirtualGpu`, `Other`.
    pub device_type: String,
}

impl std::fmt::Display for AdapterDescription {
    /// `vulkan/llvmpipe (LLVM 15.0.6, 256 bits)/llvmpipe Mesa 22.3.6`: backend, name, driver and
    /// driver info, leaving out what the driver does not report.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.backend, self.name)?;
        let driver: Vec<&str> =
            [&self.driver, &self.driver_info].into_iter().map(|s| s.trim()).filter(|s| !s.is_empty()).collect();
        if !driver.is_empty() {
            write!(f, "/{}", driver.join(" "))?;
        }
        Ok(())
    }
}

pub(crate) struct Runtime {
    /// Kept for the life of the process: the adapters and their devices belong to it.
    _instance: wgpu::Instance,
    pub adapters: Vec<(wgpu::Adapter, AdapterDescription)>,
}

/// The one instance, created on first use with every backend (or those named in `WGPU_BACKEND`, e.g.
/// `vulkan`, `gl`), and the adapters whose name contains `WGPU_ADAPTER_NAME` (case-insensitive), as
/// wgpu's own tooling filters them.
pub(crate) fn runtime() -> &'static Runtime {
    static RUNTIME: OnceLock<Runtime> = OnceLock::new();
    RUNTIME.get_or_init(|| {
        // Backends from WGPU_BACKEND, flags from WGPU_VALIDATION/WGPU_DEBUG, ... (all backends if unset).
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let wanted = std::env::var("WGPU_ADAPTER_NAME").ok().map(|s| s.to_lowercase());
        let adapters = pollster::block_on(instance.enumerate_adapters(wgpu::Backends::all()))
            .into_iter()
            .filter(|a| wanted.as_ref().is_none_or(|w| a.get_info().name.to_lowercase().contains(w)))
            .enumerate()
            .map(|(index, adapter)| {
                let info = adapter.get_info();
                let description = AdapterDescription {
                    index,
                    backend: info.backend.to_str().to_string(),
                    name: info.name,
                    driver: info.driver,
                    driver_info: info.driver_info,
                    device_type: format!("{:?}", info.device_type),
                };
                (adapter, description)
            })
            .collect();
        Runtime { _instance: instance, adapters }
    })
}

/// Every adapter the process can render with, after the `WGPU_BACKEND` and `WGPU_ADAPTER_NAME`
/// filters. Empty if there is none (no driver installed): callers say so and skip GPU work.
pub fn adapters() -> Vec<AdapterDescription> {
    runtime().adapters.iter().map(|(_, d)| d.clone()).collect()
}
