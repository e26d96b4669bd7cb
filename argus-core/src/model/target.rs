use crate::geometry::Segment;
use glam::DVec2;

/// An oriented line segment target (OLS, paper §3.1): the cross-section of an object, with the
/// side it must be seen from.
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    /// Identifier, unique among targets.
    pub id: String,
    /// Start point.
    pub a: DVec2,
    /// End point.
    pub b: DVec2,
    /// The pose: the unit normal of `a → b` on the side the target faces.
    pub pose: DVec2,
    /// Width of the centred feature that must be covered (paper §8.3); `None` means the whole
    /// segment. The whole segment occludes other targets either way.
    pub feature_width: Option<f64>,
    /// 3D only: height of the vertical rectangle standing on the segment, metres; `None` in 2D.
    pub height: Option<f64>,
    /// 3D only: height of the rectangle's lower edge above the ground, metres.
    pub base: f64,
}

impl Target {
    /// A target facing the left of `a → b` (counter-clockwise normal).
    ///
    /// ```
    /// use argus_core::Target;
    /// use glam::DVec2;
    /// let t = Target::facing_left("t1", DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0));
    /// assert_eq!(t.pose, DVec2::new(0.0, 1.0));
    /// ```
    pub fn facing_left(id: impl Into<String>, a: DVec2, b: DVec2) -> Self {
        Target {
            id: id.into(),
            a,
            b,
            pose: (b - a).perp().normalize(),
            feature_width: None,
            height: None,
            base: 0.0,
        }
    }

    /// The same target as a vertical rectangle from `base` to `base + height` (3D).
    ///
    /// ```
    /// use argus_core::Target;
    /// use glam::DVec2;
    /// let person = Target::facing_left("p1", DVec2::ZERO, DVec2::X * 0.5).standing(0.0, 1.8);
    /// assert_eq!(person.top(), 1.8);
    /// ```
    pub fn standing(mut self, base: f64, height: f64) -> Self {
        self.base = base;
        self.height = Some(height);
        self
    }

    /// Height of the rectangle's upper edge: `base + height` (just `base` in 2D).
    pub fn top(&self) -> f64 {
        self.base + self.height.unwrap_or(0.0)
    }

    /// The whole segment, as it occludes.
    pub fn segment(&self) -> Segment {
        Segment::new(self.a, self.b)
    }

    /// Width of the whole segment, `W_j`.
    pub fn width(&self) -> f64 {
        self.a.distance(self.b)
    }

    /// Midpoint `M_j`.
    pub fn midpoint(&self) -> DVec2 {
        (self.a + self.b) * 0.5
    }

    /// The part that must be covered: the whole segment, or its centred feature.
    pub fn feature(&self) -> Segment {
        match self.feature_width {
            Some(fw) if fw < self.width() => {
                let m = self.midpoint();
                let half = (self.b - self.a).normalize() * (fw * 0.5);
                Segment::new(m - half, m + half)
            }
            _ => self.segment(),
        }
    }

    /// Whether the pose is the left (counter-clockwise) normal of `a → b`.
    pub fn faces_left(&self) -> bool {
        (self.b - self.a).perp_dot(self.pose) > 0.0
    }
}
