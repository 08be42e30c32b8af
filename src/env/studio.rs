//! The default studio environment, generated (no third-party HDR ships): a soft grey sky
//! fading to a darker floor, with three large softboxes (key, fill, top). Deterministic: a
//! pure function of the direction, evaluated at pixel centres, then rounded through RGBE so
//! that `sinew env studio --out studio.hdr` and `--env studio` are exactly the same map.

use super::Environment;

/// The default size (1024×512: prefiltered into a 256-texel cube face).
pub const DEFAULT_SIZE: (u32, u32) = (1024, 512);

/// A rectangular softbox seen from the centre, in angles.
struct Softbox {
    /// Centre azimuth (degrees, 0 = +X, 90 = +Z) and elevation (degrees above the horizon).
    azimuth: f64,
    elevation: f64,
    /// Half extents in degrees (azimuth, elevation) and the edge softness in degrees.
    half: (f64, f64),
    soft: f64,
    radiance: f64,
}

const BOXES: [Softbox; 3] = [
    // Key: front-right, above.
    Softbox { azimuth: 40.0, elevation: 30.0, half: (22.0, 14.0), soft: 4.0, radiance: 9.0 },
    // Fill: front-left, lower and dimmer.
    Softbox { azimuth: -70.0, elevation: 15.0, half: (26.0, 12.0), soft: 6.0, radiance: 3.0 },
    // Top: overhead strip, slightly behind.
    Softbox { azimuth: 180.0, elevation: 70.0, half: (40.0, 10.0), soft: 5.0, radiance: 5.0 },
];

fn smoothstep(e0: f64, e1: f64, x: f64) -> f64 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The studio's radiance (linear RGB) in unit direction `d` (+Y up).
pub fn radiance(d: [f64; 3]) -> [f64; 3] {
    let y = d[1].clamp(-1.0, 1.0);
    // Sky: 0.55 at the horizon rising to 0.8 overhead; floor: 0.18, blended over ±5°.
    let sky = 0.55 + 0.25 * y.max(0.0);
    let floor = 0.18;
    let t = smoothstep(-0.09, 0.09, y);
    let mut grey = floor + (sky - floor) * t;
    let azimuth = d[2].atan2(d[0]).to_degrees();
    let elevation = y.asin().to_degrees();
    for b in &BOXES {
        let mut da = (azimuth - b.azimuth).abs() % 360.0;
        if da > 180.0 {
            da = 360.0 - da;
        }
        // Narrower in azimuth near the pole, so a box keeps its shape on the sphere.
        let da = da * elevation.to_radians().cos();
        let de = (elevation - b.elevation).abs();
        let wa = 1.0 - smoothstep(b.half.0 - b.soft, b.half.0 + b.soft, da);
        let we = 1.0 - smoothstep(b.half.1 - b.soft, b.half.1 + b.soft, de);
        grey += b.radiance * wa * we;
    }
    // A faintly warm key and cool sky would colour-cast skin; the studio stays neutral grey.
    [grey, grey, grey]
}

/// The studio at `width × height`, rounded through RGBE (as the written file holds it).
pub fn studio(width: u32, height: u32) -> Result<Environment, String> {
    let exact = Environment::from_fn("studio", width, height, radiance);
    exact.validate()?;
    let bytes = super::hdr::encode(&exact)?;
    let mut env = super::hdr::read_bytes("studio", &bytes)?;
    env.name = "studio".into();
    Ok(env)
}
