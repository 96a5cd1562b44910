//! Reading params as the command line gives them: a JSON text (a file or standard
//! input) and `--set key=value` assignments on top. Pure functions with documented
//! limits, so that no input of any size or shape can exhaust memory or the stack;
//! the command line (src/main.rs) adds only the files and the terminal.

use serde_json::{Map, Value};

use crate::model::choice::cut;
use crate::model::Params;

/// The largest params text read, bytes (1 MB): the defaults take 700.
pub const MAX_PARAMS_BYTES: usize = 1 << 20;

/// The deepest `--set` key, in dotted parts (the deepest parameter has 2).
pub const MAX_SET_DEPTH: usize = 32;

/// Parses a params text as the base for `--set`: strict JSON, an object, every key
/// known, no duplicate key, every number finite (each error names its dotted key).
/// `source` names the input in messages.
pub fn params_value(source: &str, text: &str) -> Result<Value, String> {
    if text.len() > MAX_PARAMS_BYTES {
        return Err(format!(
            "--params {source}: more than {MAX_PARAMS_BYTES} bytes (1 MB); params take well under 1 KB"
        ));
    }
    Params::from_json(text).map_err(|e| format!("--params {source}: {e}"))?;
    serde_json::from_str(text).map_err(|e| format!("--params {source}: not valid JSON: {e}"))
}

/// One part of a `--set` key: a name, or a name with an array index (`pivot[0]`).
fn split_index(part: &str) -> (&str, Option<usize>) {
    if let Some(name) = part.strip_suffix(']') {
        if let Some((name, index)) = name.split_once('[') {
            if let Ok(i) = index.parse() {
                return (name, Some(i));
            }
        }
    }
    (part, None)
}

/// Applies `key.path=value` to the params object, creating nested objects as needed;
/// `surface.pivot[0]=1` sets one element of an array. The value is read as JSON, else
/// as text. Keys are at most [`MAX_SET_DEPTH`] parts deep.
pub fn apply_set(root: &mut Value, assignment: &str) -> Result<(), String> {
    let shown = cut(assignment);
    let (key, raw) =
        assignment.split_once('=').ok_or_else(|| format!("--set {shown}: expected KEY=VALUE, e.g. --set ks=20"))?;
    let parts: Vec<&str> = key.split('.').take(MAX_SET_DEPTH + 1).collect();
    if parts.len() > MAX_SET_DEPTH {
        return Err(format!("--set {shown}: the key has more than {MAX_SET_DEPTH} dotted parts"));
    }
    if parts.iter().any(|p| p.is_empty()) {
        return Err(format!("--set {shown}: the key `{}` has an empty part", cut(key)));
    }
    let value = match serde_json::from_str::<Value>(raw) {
        Ok(v) => v,
        Err(_) if raw.trim().parse::<f64>().is_ok_and(f64::is_infinite) => {
            return Err(format!("--set {shown}: `{}` is beyond the range of finite numbers", cut(raw)));
        }
        Err(_) => Value::String(raw.to_string()),
    };
    let mut node = root;
    for (depth, part) in parts.iter().enumerate() {
        let Value::Object(map) = node else {
            return Err(format!("--set {shown}: `{}` is not an object of params", cut(&parts[..depth].join("."))));
        };
        let (name, index) = split_index(part);
        let last = depth + 1 == parts.len();
        match index {
            Some(i) => {
                let Some(Value::Array(items)) = map.get_mut(name) else {
                    return Err(format!("--set {shown}: `{}` is not a list to index", cut(name)));
                };
                let len = items.len();
                let Some(slot) = items.get_mut(i) else {
                    return Err(format!("--set {shown}: index {i} is outside the {len} values of `{}`", cut(name)));
                };
                if last {
                    *slot = value;
                    return Ok(());
                }
                node = slot;
            }
            None if last => {
                map.insert(name.to_string(), value);
                return Ok(());
            }
            None => node = map.entry(name.to_string()).or_insert_with(|| Value::Object(Map::new())),
        }
    }
    Ok(())
}

/// The params of a base value and assignments, as the command line reads them: the
/// defaults under the base, the assignments in order on top.
pub fn params_of(base: Option<Value>, sets: &[String]) -> Result<Params, String> {
    // The defaults carry every key, so `--set surface.pivot[0]=1` finds its array.
    let mut value = serde_json::to_value(Params::default()).map_err(|e| e.to_string())?;
    if let Some(base) = base {
        merge(&mut value, base);
    }
    for assignment in sets {
        apply_set(&mut value, assignment)?;
    }
    Params::from_value(value).map_err(|e| e.to_string())
}

/// Writes every key of `from` over `into`, descending into objects present in both.
fn merge(into: &mut Value, from: Value) {
    match (into, from) {
        (Value::Object(a), Value::Object(b)) => {
            for (k, v) in b {
                match a.get_mut(&k) {
                    Some(slot) if slot.is_object() && v.is_object() => merge(slot, v),
                    _ => {
                        a.insert(k, v);
                    }
                }
            }
        }
        (slot, v) => *slot = v,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sets_nested_keys_and_array_elements() {
        let p = params_of(None, &["ks=20".into(), "surface.profile=gaussian".into(), "surface.pivot[1]=0.3".into()])
            .unwrap();
        assert_eq!((p.ks, p.surface.pivot), (20.0, [0.9, 0.3]));
        assert_eq!(p.surface.profile, crate::model::SurfaceProfile::Gaussian);
    }

    #[test]
    fn refuses_deep_keys_infinite_numbers_and_bad_indices_with_a_short_message() {
        let deep = vec!["a"; 60_000].join(".") + "=1";
        let e = params_of(None, &[deep]).unwrap_err();
        assert!(e.contains("more than 32 dotted parts") && e.len() < 300, "{e}");
        let e = params_of(None, &["surface.a=1e309".into()]).unwrap_err();
        assert!(e.contains("surface.a=1e309") && e.contains("finite"), "{e}");
        let e = params_of(None, &["surface.pivot[2]=1".into()]).unwrap_err();
        assert!(e.contains("index 2 is outside the 2 values"), "{e}");
        let e = params_of(None, &[format!("joint_profile={}", "x".repeat(100_000))]).unwrap_err();
        assert!(e.starts_with("joint_profile: unknown variant") && e.len() < 400, "{e}");
    }
}
