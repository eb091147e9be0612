/// A linear RGBA image in f32, row-major, row 0 at the top.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    /// `width * height` pixels, row-major from the top-left.
    pub pixels: Vec<[f32; 4]>,
}

/// A channel as an 8-bit unsigned normalized target (a WebGL page's default framebuffer) stores it:
/// clamped to [0, 1], NaN as 0 (as Vulkan and Direct3D define the conversion; GL leaves it open).
pub fn canvas_channel(c: f32) -> f32 {
    if c.is_nan() {
        0.0
    } else {
        c.clamp(0.0, 1.0)
    }
}

impl Image {
    /// The image as a canvas shows it: [`canvas_channel`] on every channel (before the 8-bit rounding,
    /// which the tolerances are far below).
    pub fn on_canvas(&self) -> Image {
        Image {
            width: self.width,
            height: self.height,
            pixels: self.pixels.iter().map(|p| p.map(canvas_channel)).collect(),
        }
    }

    /// An image of `width × height` pixels, all set to `fill`.
    pub fn new(width: u32, height: u32, fill: [f32; 4]) -> Self {
        Image { width, height, pixels: vec![fill; width as usize * height as usize] }
    }

    /// The pixel at column `x`, row `y` (row 0 at the top). Panics if out of bounds (a programming error).
    pub fn get(&self, x: u32, y: u32) -> [f32; 4] {
        self.pixels[self.index(x, y)]
    }

    /// Sets the pixel at column `x`, row `y`.
    pub fn set(&mut self, x: u32, y: u32, value: [f32; 4]) {
        let i = self.index(x, y);
        self.pixels[i] = value;
    }

    fn index(&self, x: u32, y: u32) -> usize {
        assert!(x < self.width && y < self.height, "pixel ({x}, {y}) outside {}x{}", self.width, self.height);
        y as usize * self.width as usize + x as usize
    }

    /// Quantizes to 16-bit unsigned normalized values, as a 16-bit PNG stores them:
    /// `round(clamp(v, 0, 1) * 65535)`. Non-finite values become 0 for NaN, clamp for ±inf.
    pub fn to_unorm16(&self) -> Vec<[u16; 4]> {
        self.pixels.iter().map(|p| p.map(unorm16)).collect()
    }

    /// The inverse of [`Image::to_unorm16`]: `v / 65535`.
    pub fn from_unorm16(width: u32, height: u32, data: &[[u16; 4]]) -> Self {
        let pixels = data.iter().map(|p| p.map(|c| c as f32 / 65535.0)).collect();
        Image { width, height, pixels }
    }
}

/// `round(clamp(v, 0, 1) * 65535)`, NaN → 0.
pub fn unorm16(v: f32) -> u16 {
    if v.is_nan() {
        0
    } else {
        (v.clamp(0.0, 1.0) * 65535.0).round() as u16
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_canvas_clamps_every_channel_and_writes_nan_as_zero() {
        assert_eq!(canvas_channel(-0.25), 0.0);
        assert_eq!(canvas_channel(1.5), 1.0);
        assert_eq!(canvas_channel(0.5), 0.5);
        assert_eq!(canvas_channel(f32::NAN), 0.0);
        assert_eq!(canvas_channel(f32::INFINITY), 1.0);
        assert_eq!(canvas_channel(f32::NEG_INFINITY), 0.0);
        let image = Image::new(1, 1, [-0.5, 0.25, 2.0, f32::NAN]);
        assert_eq!(image.on_canvas().pixels, vec![[0.0, 0.25, 1.0, 0.0]]);
    }

    #[test]
    fn unorm16_round_trips_every_code() {
        for code in [0u16, 1, 2, 32767, 32768, 65534, 65535] {
            assert_eq!(unorm16(code as f32 / 65535.0), code);
        }
        assert_eq!(unorm16(-0.5), 0);
        assert_eq!(unorm16(1.5), 65535);
        assert_eq!(unorm16(f32::NAN), 0);
    }
}
