/// Why a pixel is exempt from comparison: a conforming rasterizer may decide it differently.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Exemption {
    /// An edge passes so close to the pixel centre that a different (legal) rounding of the vertex
    /// positions before snapping could flip the coverage decision.
    Coverage,
    /// Two fragments' depths are so close that f32 depth arithmetic could pick the other winner.
    Depth,
}

impl Exemption {
    fn bit(self) -> u8 {
        match self {
            Exemption::Coverage => 1,
            Exemption::Depth => 2,
        }
    }
}

/// Per-pixel exemption flags, row-major, row 0 at the top. A pixel with no flag must match.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mask {
    pub width: u32,
    pub height: u32,
    /// Bit 0: [`Exemption::Coverage`], bit 1: [`Exemption::Depth`].
    pub flags: Vec<u8>,
}

impl Mask {
    /// A mask with no exempt pixel.
    pub fn none(width: u32, height: u32) -> Self {
        Mask { width, height, flags: vec![0; width as usize * height as usize] }
    }

    /// Marks pixel (x, y) exempt for `why`.
    pub fn exempt(&mut self, x: u32, y: u32, why: Exemption) {
        let i = y as usize * self.width as usize + x as usize;
        self.flags[i] |= why.bit();
    }

    /// Whether pixel (x, y) is exempt for any reason.
    pub fn is_exempt(&self, x: u32, y: u32) -> bool {
        self.flags[y as usize * self.width as usize + x as usize] != 0
    }

    /// Whether pixel index `i` (row-major) is exempt for `why`.
    pub fn has(&self, i: usize, why: Exemption) -> bool {
        self.flags[i] & why.bit() != 0
    }

    /// Number of exempt pixels (for any reason).
    pub fn count(&self) -> usize {
        self.flags.iter().filter(|&&f| f != 0).count()
    }

    /// Number of pixels exempt for `why`.
    pub fn count_of(&self, why: Exemption) -> usize {
        self.flags.iter().filter(|&&f| f & why.bit() != 0).count()
    }
}
