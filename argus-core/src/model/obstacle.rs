use crate::geometry::Segment;
use glam::DVec2;

/// An obstacle: a polyline that blocks sightlines (paper §3.1), or, when `closed`, a polygon
/// whose inside is solid.
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    /// Identifier, unique among obstacles.
    pub id: String,
    /// Vertices, at least two.
    pub points: Vec<DVec2>,
    /// Whether the last vertex joins the first, enclosing a solid region.
    pub closed: bool,
    /// 3D only: height of the walls (and roof, when closed) above the ground, metres; `None`
    /// means unbounded: it blocks at every altitude, as in 2D.
    pub height: Option<f64>,
}

impl Obstacle {
    /// The edges of the polyline (and the closing edge when closed).
    ///
    /// ```
    /// use argus_core::Obstacle;
    /// use glam::DVec2;
    /// let square = Obstacle {
    ///     id: "box".into(),
    ///     points: vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y],
    ///     closed: true,
    ///     height: None,
    /// };
    /// assert_eq!(square.edges().count(), 4);
    /// ```
    pub fn edges(&self) -> impl Iterator<Item = Segment> + '_ {
        let n = self.points.len();
        let count = if self.closed && n > 2 {
            n
        } else {
            n.saturating_sub(1)
        };
        (0..count).map(move |i| Segment::new(self.points[i], self.points[(i + 1) % n]))
    }
}
