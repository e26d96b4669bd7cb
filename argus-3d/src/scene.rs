//! The 3D shapes of a scenario, apart from any query on them (as parry keeps shapes apart from
//! queries): target rectangles, and the vertical walls that block sightlines.

use argus_core::geometry::{winding_number, Segment};
use argus_core::{Occluder, Scenario, Target};
use glam::{DVec2, DVec3};

/// A vertical rectangle over the segment `a → b`, from `z0` up to `z1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    /// Footprint start.
    pub a: DVec2,
    /// Footprint end.
    pub b: DVec2,
    /// Lower edge height, metres.
    pub z0: f64,
    /// Upper edge height, metres.
    pub z1: f64,
}

impl Rect {
    /// The corners `a@z0, b@z0, b@z1, a@z1`: a closed loop around the rectangle.
    ///
    /// ```
    /// use argus_3d::scene::Rect;
    /// use glam::DVec2;
    /// let r = Rect { a: DVec2::ZERO, b: DVec2::X, z0: 0.0, z1: 2.0 };
    /// assert_eq!(r.corners()[2].to_array(), [1.0, 0.0, 2.0]);
    /// ```
    pub fn corners(&self) -> [DVec3; 4] {
        [
            self.a.extend(self.z0),
            self.b.extend(self.z0),
            self.b.extend(self.z1),
            self.a.extend(self.z1),
        ]
    }

    /// The centre of the rectangle.
    pub fn centre(&self) -> DVec3 {
        ((self.a + self.b) * 0.5).extend((self.z0 + self.z1) * 0.5)
    }

    /// The point of the rectangle nearest `p`.
    pub fn nearest(&self, p: DVec3) -> DVec3 {
        let d = self.b - self.a;
        let s = ((p.truncate() - self.a).dot(d) / d.length_squared()).clamp(0.0, 1.0);
        (self.a + d * s).extend(p.z.clamp(self.z0, self.z1))
    }

    /// The footprint as a segment.
    pub fn footprint(&self) -> Segment {
        Segment::new(self.a, self.b)
    }
}

/// A thin vertical occluder: a target's whole rectangle, or one edge of an obstacle's walls
/// (from the ground up to the obstacle's height; `z1 = ∞` for an obstacle without height).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wall {
    /// What it belongs to.
    pub by: Occluder,
    /// The vertical rectangle (`z1` may be infinite).
    pub rect: Rect,
}

/// Every 3D shape of a scenario, prepared once.
#[derive(Debug, Clone)]
pub struct Scene<'s> {
    /// The scenario, heights and all.
    pub scenario: &'s Scenario,
    /// Each target's whole rectangle, as it occludes.
    pub targets: Vec<Rect>,
    /// Each target's feature rectangle: what must be seen.
    pub features: Vec<Rect>,
    /// Targets first (in index order), then obstacle edges (obstacle order, edge order), so
    /// that the first blocking wall found is the one the 2D predicate would name.
    pub walls: Vec<Wall>,
}

impl<'s> Scene<'s> {
    /// The shapes of `scenario`. Obstacles without a height are unbounded; a target without a
    /// height (which validation allows only in 2D scenarios) is a flat strip at its base.
    pub fn new(scenario: &'s Scenario) -> Self {
        let rect = |t: &Target, seg: Segment| Rect {
            a: seg.a,
            b: seg.b,
            z0: t.base,
            z1: t.top(),
        };
        let targets: Vec<Rect> = scenario
            .targets
            .iter()
            .map(|t| rect(t, t.segment()))
            .collect();
        let features = scenario
            .targets
            .iter()
            .map(|t| rect(t, t.feature()))
            .collect();
        let mut walls: Vec<Wall> = targets
            .iter()
            .enumerate()
            .map(|(i, r)| Wall {
                by: Occluder::Target(i),
                rect: *r,
            })
            .collect();
        for (k, o) in scenario.obstacles.iter().enumerate() {
            for e in o.edges() {
                walls.push(Wall {
                    by: Occluder::Obstacle(k),
                    rect: Rect {
                        a: e.a,
                        b: e.b,
                        z0: 0.0,
                        z1: o.height.unwrap_or(f64::INFINITY),
                    },
                });
            }
        }
        Scene {
            scenario,
            targets,
            features,
            walls,
        }
    }

    /// The closed obstacle whose solid contains `p` (footprint strictly inside, below its
    /// roof), if any (lowest index).
    pub fn inside_obstacle(&self, p: DVec3) -> Option<usize> {
        self.scenario.obstacles.iter().position(|o| {
            o.closed
                && p.z < o.height.unwrap_or(f64::INFINITY)
                && winding_number(&o.points, p.truncate()) != 0
        })
    }
}
