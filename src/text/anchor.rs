//! Where a line of text sits relative to its origin point.

/// Horizontal alignment of a text line on its origin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum HAlign {
    /// The line starts at the origin (default).
    #[default]
    Left,
    /// The line's advance width is centred on the origin.
    Centre,
    /// The line ends at the origin.
    Right,
}

/// Vertical alignment of a text line on its origin.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum VAlign {
    /// The baseline passes through the origin (default).
    #[default]
    Baseline,
    /// Half the cap height is at the origin.
    Middle,
    /// The cap height (top of capital letters) is at the origin.
    Top,
}

/// Horizontal and vertical alignment together.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Anchor {
    /// Horizontal alignment.
    pub h: HAlign,
    /// Vertical alignment.
    pub v: VAlign,
}

impl Anchor {
    /// Left, baseline: ordinary running text.
    pub const LEFT: Anchor = Anchor::new(HAlign::Left, VAlign::Baseline);
    /// Centred on the origin both ways (middle of the cap height).
    pub const CENTRE: Anchor = Anchor::new(HAlign::Centre, VAlign::Middle);
    /// Right, middle: y-axis tick labels left of the axis.
    pub const RIGHT_MIDDLE: Anchor = Anchor::new(HAlign::Right, VAlign::Middle);
    /// Centre, top: x-axis tick labels below the axis.
    pub const CENTRE_TOP: Anchor = Anchor::new(HAlign::Centre, VAlign::Top);

    /// An anchor from its two alignments.
    pub const fn new(h: HAlign, v: VAlign) -> Self {
        Self { h, v }
    }

    /// The offset, as fractions of (width, cap height), that moves the anchor point to the origin.
    pub(crate) fn fractions(&self) -> (f64, f64) {
        let fx = match self.h {
            HAlign::Left => 0.0,
            HAlign::Centre => 0.5,
            HAlign::Right => 1.0,
        };
        let fy = match self.v {
            VAlign::Baseline => 0.0,
            VAlign::Middle => 0.5,
            VAlign::Top => 1.0,
        };
        (fx, fy)
    }
}
