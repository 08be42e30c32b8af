//! What the feet stand on: a height `y = h(x, z)` in world space, queried where a foot is.
//!
//! * A horizontal plane: the grid's (the rest-pose mesh's lowest point) or any height.
//! * A slope: a plane through the rest ground's point under the origin, rising toward the
//!   model's front (+Z, glTF's forward) by an angle.
//! * A height field: sinew's metaballs ([`crate::mc`]) as uneven ground. The metaballs panel's
//!   default blobs (at time 0) are laid on one level below the ground plane, so only their
//!   caps rise above it, flattened to half their height (slopes up to about 30°, which a
//!   walk can take), and the ground is the plane or the top of the metaball surface,
//!   whichever is higher — found by a vertical ray query on the field's implicit function
//!   (the column's point on the plane, then a march and bisection to where the ray leaves
//!   the surface). Blobs on one level make the top of the surface a single-valued,
//!   continuous function with finite slopes (a blob whose centre sits above the plane would
//!   make a cliff at its silhouette, and the foot on it a jump); with Gauss blobs it is the
//!   closed form `sqrt(ln(Σ/τ)/σ) − sink` that the tests check the query against.

use glam::Vec3;

use crate::mc::{Kernel, MetaballField, MetaballParams};

/// The metaballs as ground: `field` lives in its own space, mapped to the world by
/// `world = (scale·x, base + flatten·scale·y, scale·z)`; the plane `y = 0` of that space is
/// the ground plane.
#[derive(Clone, Debug, PartialEq)]
pub struct MetaballGround {
    pub field: MetaballField,
    /// World metres per metaball unit.
    pub scale: f32,
    /// The vertical squash (1: the blobs' own shape).
    pub flatten: f32,
    /// World height of the plane under the blobs.
    pub base: f32,
}

/// Metres per metaball unit of `--ground metaballs` by default: the blobs' paths (within
/// ±0.54 units of the centre) spread over ±0.54 m around the character's feet.
pub const METABALL_SCALE: f32 = 1.0;
/// How far below the plane (metaball units) the blobs' centres lie: a lone blob's cap barely
/// rises; merged blobs make bumps up to about 6 cm under the walk's feet (default scale).
pub const METABALL_SINK: f32 = 0.2;
/// The vertical squash of the metaball ground: half height keeps its steepest slope near 30°
/// (measured over the walk's feet: 48° unsquashed).
pub const METABALL_FLATTEN: f32 = 0.5;

impl MetaballGround {
    /// The metaballs panel's default field at time 0, every blob moved to `y = −SINK`.
    pub fn default_blobs(scale: f32, base: f32) -> Self {
        let mut field = MetaballParams::for_kernel(Kernel::Gauss, 12, 64).field(0.0);
        for b in &mut field.blobs {
            b.center.y = -METABALL_SINK;
        }
        Self { field, scale, flatten: METABALL_FLATTEN, base }
    }

    /// The top of the metaball surface above world `(x, z)`, or None where the column holds
    /// no surface above the plane.
    pub fn top(&self, x: f32, z: f32) -> Option<f32> {
        let (u, w) = (x / self.scale, z / self.scale);
        let at = |y: f32| self.field.value(Vec3::new(u, y, w));
        // Inside at the plane: the column's cap; march up to where the ray leaves it.
        if at(0.0) >= 0.0 {
            return None;
        }
        let (mut lo, mut hi) = (0.0f32, 0.0f32);
        let step = 1.0 / 64.0;
        loop {
            hi += step;
            if at(hi) >= 0.0 {
                break;
            }
            lo = hi;
            if hi > 4.0 {
                // The field's blobs end well inside ±1; a column this tall is not ground.
                return Some(self.base + self.flatten * self.scale * hi);
            }
        }
        for _ in 0..30 {
            let mid = 0.5 * (lo + hi);
            if at(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(self.base + self.flatten * self.scale * 0.5 * (lo + hi))
    }
}

/// The ground under the feet.
#[derive(Clone, Debug, PartialEq)]
pub enum Ground {
    /// `y = height`.
    Plane { height: f32 },
    /// Through `(0, height, 0)`, rising `tan(degrees)` per metre toward +Z.
    Slope { height: f32, degrees: f32 },
    /// The plane `y = base` or the metaball surface over it.
    Metaballs(MetaballGround),
}

impl Ground {
    /// The ground's height under world `(x, z)`.
    pub fn height(&self, x: f32, z: f32) -> f32 {
        match self {
            Self::Plane { height } => *height,
            Self::Slope { height, degrees } => height + z * degrees.to_radians().tan(),
            Self::Metaballs(m) => m.top(x, z).map_or(m.base, |t| t.max(m.base)),
        }
    }

    /// The height at a point's `x, z`.
    pub fn under(&self, p: Vec3) -> f32 {
        self.height(p.x, p.z)
    }

    /// A short description for reports: `plane y=0.002 m`, `slope 10°`, `metaballs (12 blobs)`.
    pub fn describe(&self) -> String {
        match self {
            Self::Plane { height } => format!("plane y={height:.3} m"),
            Self::Slope { height, degrees } => format!("slope {degrees}° up toward +Z through y={height:.3} m"),
            Self::Metaballs(m) => {
                format!("metaballs ({} blobs, {} m per unit, over y={:.3} m)", m.field.blobs.len(), m.scale, m.base)
            }
        }
    }
}

/// `--ground SPEC` against the rest ground `base` (world y): `plane` (at `base`), `plane:Y`,
/// `slope:DEG` (−60 < DEG < 60), `metaballs` or `metaballs:SCALE` (metres per metaball unit,
/// 0.05 to 10). The error names the spec and what is wrong with it.
pub fn parse_ground(spec: &str, base: f32) -> Result<Ground, String> {
    let (kind, arg) = match spec.split_once(':') {
        Some((k, a)) => (k.trim(), Some(a.trim())),
        None => (spec.trim(), None),
    };
    let number = |what: &str, a: &str| -> Result<f32, String> {
        match a.parse::<f32>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(format!("ground {spec:?}: {what} {a:?} is not a finite number")),
        }
    };
    match (kind, arg) {
        ("plane", None) => Ok(Ground::Plane { height: base }),
        ("plane", Some(a)) => Ok(Ground::Plane { height: number("height", a)? }),
        ("slope", Some(a)) => {
            let degrees = number("angle", a)?;
            if degrees.abs() >= 60.0 {
                return Err(format!("ground {spec:?}: the slope must be between −60° and 60°, not {degrees}°"));
            }
            Ok(Ground::Slope { height: base, degrees })
        }
        ("slope", None) => Err(format!("ground {spec:?}: a slope needs its angle, as slope:DEG (e.g. slope:10)")),
        ("metaballs", a) => {
            let scale = match a {
                Some(a) => number("scale", a)?,
                None => METABALL_SCALE,
            };
            if !(0.05..=10.0).contains(&scale) {
                return Err(format!("ground {spec:?}: the metaball scale must be 0.05 to 10 m per unit"));
            }
            Ok(Ground::Metaballs(MetaballGround::default_blobs(scale, base)))
        }
        _ => Err(format!("unknown ground {spec:?} (plane, plane:Y, slope:DEG, metaballs or metaballs:SCALE)")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specs_parse_and_bad_ones_say_why() {
        assert_eq!(parse_ground("plane", 0.5), Ok(Ground::Plane { height: 0.5 }));
        assert_eq!(parse_ground("plane:-1", 0.5), Ok(Ground::Plane { height: -1.0 }));
        assert_eq!(parse_ground("slope:10", 0.0), Ok(Ground::Slope { height: 0.0, degrees: 10.0 }));
        assert!(matches!(parse_ground("metaballs", 0.0), Ok(Ground::Metaballs(_))));
        for bad in ["hill", "slope", "slope:x", "slope:75", "plane:nan", "metaballs:0", ""] {
            let e = parse_ground(bad, 0.0).unwrap_err();
            assert!(e.contains(&format!("{bad:?}")), "{e}");
        }
    }

    #[test]
    fn the_slope_rises_toward_the_front() {
        let g = Ground::Slope { height: 0.1, degrees: 45.0 };
        assert!((g.height(3.0, 0.5) - 0.6).abs() < 1e-6);
    }
}
