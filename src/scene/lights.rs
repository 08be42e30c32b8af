//! `KHR_lights_punctual` as plain data: the file's lights (directional, point, spot) and the
//! nodes that carry them. [`read`] takes the file's raw JSON and never refuses the file: a
//! broken light, or a node's reference to one, is left out with a warning naming its JSON
//! pointer (the glTF-Validator's rules for the extension). Where a light is in the world at a
//! pose (its node's global matrix) is the renderer's business (`render::shadow::frame_lights`).

use serde_json::Value;

use super::vrm::{index, number, object};

/// The extension's name.
pub const LIGHTS_PUNCTUAL: &str = "KHR_lights_punctual";

/// What kind of light, with a spot's cone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// Parallel rays along the node's −Z; intensity in lux.
    Directional,
    /// From the node's position in every direction; intensity in candela.
    Point,
    /// From the node's position along its −Z, full inside `inner`, none past `outer`
    /// (radians from the axis, 0 ≤ inner < outer ≤ π/2); intensity in candela.
    Spot { inner: f32, outer: f32 },
}

/// One light of `extensions.KHR_lights_punctual.lights`.
#[derive(Clone, Debug, PartialEq)]
pub struct Light {
    pub name: String,
    pub kind: LightKind,
    /// Linear RGB, each 0…1 (default white).
    pub color: [f32; 3],
    /// Lux (directional) or candela (point, spot); default 1.
    pub intensity: f32,
    /// Distance where point and spot lights end (None: infinite).
    pub range: Option<f32>,
}

/// A node that carries a light (`nodes[node].extensions.KHR_lights_punctual.light`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LightNode {
    pub node: usize,
    pub light: usize,
}

/// The file's lights, and the nodes that place them (in node order).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Lights {
    pub lights: Vec<Light>,
    pub nodes: Vec<LightNode>,
}

/// Every light and light node of `root`, warnings for the broken ones. A broken light keeps
/// its index (so the nodes' references stay right) but no node places it.
pub fn read(root: &Value, node_count: usize, warnings: &mut Vec<String>) -> Lights {
    let here = format!("/extensions/{LIGHTS_PUNCTUAL}/lights");
    let list = root.get("extensions").and_then(|e| e.get(LIGHTS_PUNCTUAL)).and_then(|e| e.get("lights"));
    let list: &[Value] = match list {
        None => &[],
        Some(Value::Array(a)) => a,
        Some(_) => {
            warnings.push(format!("{here}: must be an array; the file's lights are ignored"));
            &[]
        }
    };
    let mut lights = Vec::with_capacity(list.len());
    let mut broken = Vec::new();
    for (i, l) in list.iter().enumerate() {
        match read_light(l, &format!("{here}/{i}")) {
            Ok(light) => lights.push(light),
            Err(why) => {
                warnings.push(format!("{why}; the light is ignored"));
                broken.push(i);
                lights.push(Light {
                    name: String::new(),
                    kind: LightKind::Point,
                    color: [0.0; 3],
                    intensity: 0.0,
                    range: None,
                });
            }
        }
    }
    let nodes_json = root.get("nodes").and_then(Value::as_array).map(Vec::as_slice).unwrap_or_default();
    let mut nodes = Vec::new();
    for (n, node) in nodes_json.iter().enumerate().take(node_count) {
        let Some(ext) = node.get("extensions").and_then(|e| e.get(LIGHTS_PUNCTUAL)) else { continue };
        let ptr = format!("/nodes/{n}/extensions/{LIGHTS_PUNCTUAL}");
        let light =
            object(ext, &ptr).and_then(|o| index(o.get("light"), &format!("{ptr}/light"), lights.len(), "light"));
        match light {
            Ok(l) if !broken.contains(&l) => nodes.push(LightNode { node: n, light: l }),
            Ok(_) => {}
            Err(why) => warnings.push(format!("{why}; the node carries no light")),
        }
    }
    Lights { lights, nodes }
}

/// One light, checked as the glTF-Validator checks it.
fn read_light(v: &Value, here: &str) -> Result<Light, String> {
    let o = object(v, here)?;
    let name = o.get("name").and_then(Value::as_str).unwrap_or_default().to_string();
    let color = match o.get("color") {
        None => [1.0; 3],
        Some(Value::Array(a)) if a.len() == 3 => {
            let mut c = [0.0; 3];
            for (k, x) in a.iter().enumerate() {
                let ptr = format!("{here}/color/{k}");
                c[k] = number(Some(x), &ptr, 0.0)?;
                if !(0.0..=1.0).contains(&c[k]) {
                    return Err(format!("{ptr}: {} is outside 0…1", c[k]));
                }
            }
            c
        }
        Some(_) => return Err(format!("{here}/color: must be an array of 3 numbers")),
    };
    let intensity = number(o.get("intensity"), &format!("{here}/intensity"), 1.0)?;
    if intensity < 0.0 {
        return Err(format!("{here}/intensity: {intensity} is negative"));
    }
    let range = match o.get("range") {
        None => None,
        Some(r) => {
            let r = number(Some(r), &format!("{here}/range"), 0.0)?;
            if r <= 0.0 {
                return Err(format!("{here}/range: {r} is not above 0"));
            }
            Some(r)
        }
    };
    let kind = match o.get("type").and_then(Value::as_str) {
        Some("directional") => LightKind::Directional,
        Some("point") => LightKind::Point,
        Some("spot") => read_spot(o.get("spot"), &format!("{here}/spot"))?,
        Some(t) => return Err(format!("{here}/type: {t:?} is not directional, point or spot")),
        None => return Err(format!("{here}/type: missing")),
    };
    Ok(Light { name, kind, color, intensity, range })
}

/// A spot light's cone: 0 ≤ inner < outer ≤ π/2 (defaults 0 and π/4).
fn read_spot(v: Option<&Value>, here: &str) -> Result<LightKind, String> {
    let o = object(v.ok_or_else(|| format!("{here}: missing (the light is a spot)"))?, here)?;
    let inner = number(o.get("innerConeAngle"), &format!("{here}/innerConeAngle"), 0.0)?;
    let outer = number(o.get("outerConeAngle"), &format!("{here}/outerConeAngle"), std::f32::consts::FRAC_PI_4)?;
    let half_pi = std::f32::consts::FRAC_PI_2;
    if !(0.0..half_pi).contains(&inner) {
        return Err(format!("{here}/innerConeAngle: {inner} is outside [0, π/2)"));
    }
    if outer <= 0.0 || outer > half_pi {
        return Err(format!("{here}/outerConeAngle: {outer} is outside (0, π/2]"));
    }
    if inner >= outer {
        return Err(format!("{here}/innerConeAngle: {inner} is not below outerConeAngle {outer}"));
    }
    Ok(LightKind::Spot { inner, outer })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_lights_and_warns_with_pointers() {
        let root: Value = serde_json::from_str(
            r#"{"extensions":{"KHR_lights_punctual":{"lights":[
                {"type":"spot","color":[1,0.5,0],"intensity":20,"range":7,"spot":{"innerConeAngle":0.2,"outerConeAngle":0.6}},
                {"type":"spot","spot":{"innerConeAngle":0.7,"outerConeAngle":0.6}},
                {"type":"directional"}]}},
              "nodes":[{"extensions":{"KHR_lights_punctual":{"light":0}}},
                       {"extensions":{"KHR_lights_punctual":{"light":1}}},
                       {"extensions":{"KHR_lights_punctual":{"light":9}}},
                       {"extensions":{"KHR_lights_punctual":{"light":2}}}]}"#,
        )
        .unwrap();
        let mut w = Vec::new();
        let l = read(&root, 4, &mut w);
        assert_eq!(l.nodes, vec![LightNode { node: 0, light: 0 }, LightNode { node: 3, light: 2 }]);
        assert_eq!(l.lights[0].kind, LightKind::Spot { inner: 0.2, outer: 0.6 });
        assert_eq!((l.lights[0].color, l.lights[0].intensity, l.lights[0].range), ([1.0, 0.5, 0.0], 20.0, Some(7.0)));
        assert_eq!(l.lights[2].kind, LightKind::Directional);
        assert_eq!(w.len(), 2, "{w:?}");
        assert!(w[0].starts_with("/extensions/KHR_lights_punctual/lights/1/spot/innerConeAngle"), "{w:?}");
        assert!(w[1].starts_with("/nodes/2/extensions/KHR_lights_punctual/light"), "{w:?}");
    }
}
