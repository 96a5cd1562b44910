//! `Params::from_value` (the page's and `--set`'s reading) finds the refused key
//! itself; serde_path_to_error, which tracks the path as serde reads (and which
//! `Params::from_json` uses for the params text), must name the same key with the
//! same message, or both read the same params. Proptest over params-shaped values:
//! known and unknown keys at both levels, values of every JSON type, pivot arrays of
//! any length and content.

use flexarm::{FlexError, Params};
use proptest::prelude::*;
use serde_json::{Map, Value};

/// The keys of one level of the defaults as `flexarm defaults` writes them, and one unknown key.
fn keys_of(defaults: &Value, unknown: &str) -> Vec<String> {
    let mut keys: Vec<String> = defaults.as_object().unwrap().keys().cloned().collect();
    keys.push(unknown.to_string());
    keys
}

/// Any JSON value but an object: numbers of every kind, option names, short arrays.
fn leaf() -> impl Strategy<Value = Value> {
    let scalar = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<f64>().prop_filter("JSON numbers are finite", |v| v.is_finite()).prop_map(|v| serde_json::json!(v)),
        (-10i64..3000).prop_map(|v| serde_json::json!(v)),
        any::<u64>().prop_map(|v| serde_json::json!(v)),
        prop::sample::select(vec!["sine", "gaussian", "task", "up", "paper", "unilateral", "flexible", "cubic", ""])
            .prop_map(|s| Value::String(s.to_string())),
    ];
    // Arrays mostly of numbers, so that a pivot is often refused only at its second element.
    let number = (-5.0..5.0f64).prop_map(|v| serde_json::json!(v));
    let item = prop_oneof![3 => number, 1 => scalar.clone()];
    prop_oneof![
        3 => scalar,
        2 => prop::collection::vec(item, 0..4).prop_map(Value::Array),
    ]
}

/// An object of some of the keys of `defaults` and `unknown`, each holding its
/// default (so that a refusal can lie behind accepted entries) or any leaf;
/// `nested` fills the keys whose defaults are objects.
fn object_like(defaults: &Value, unknown: &str, nested: BoxedStrategy<Value>) -> BoxedStrategy<Value> {
    let defaults = defaults.clone();
    let keys = keys_of(&defaults, unknown);
    prop::collection::vec((prop::sample::select(keys), any::<bool>(), leaf(), nested), 0..6)
        .prop_map(move |entries| {
            let mut map = Map::new();
            for (key, keep, leaf, nested) in entries {
                let value = match defaults.get(&key) {
                    Some(Value::Object(_)) => nested,
                    Some(default) if keep => default.clone(),
                    _ => leaf,
                };
                map.insert(key, value);
            }
            Value::Object(map)
        })
        .boxed()
}

/// Params-shaped values: `surface` and `path` are objects of their own keys.
fn params_like() -> impl Strategy<Value = Value> {
    let defaults = serde_json::to_value(Params::default()).unwrap();
    let surface = object_like(&defaults["surface"], "tilt", Just(Value::Null).boxed());
    let path = object_like(&defaults["path"], "speed", Just(Value::Null).boxed());
    let nested = prop_oneof![surface, path].boxed();
    object_like(&defaults, "kss", nested)
}

/// The reading by serde_path_to_error, as an independent account of the refused key.
fn tracked(value: &Value) -> Result<Params, FlexError> {
    serde_path_to_error::deserialize(value.clone()).map_err(|e: serde_path_to_error::Error<serde_json::Error>| {
        FlexError::from_path_error(&e.path().to_string(), &e.inner().to_string())
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn a_value_is_refused_where_serde_path_to_error_finds_the_refusal(value in params_like()) {
        prop_assert_eq!(Params::from_value(value.clone()), tracked(&value), "{}", value);
    }
}

#[test]
fn each_kind_of_refusal_names_its_key() {
    for (json, key) in [
        (r#"{"kss": 1}"#, "kss"),
        (r#"{"kss": {"a": 1}}"#, "kss"),
        (r#"{"surface": {"tilt": [1]}}"#, "surface.tilt"),
        (r#"{"ks": 1, "path": {"u_end": "far"}}"#, "path.u_end"),
        (r#"{"surface": {"pivot": [1]}}"#, "surface.pivot"),
        (r#"{"surface": {"pivot": [1, 2, 3]}}"#, "surface.pivot"),
        (r#"{"surface": {"pivot": [1, "a"]}}"#, "surface.pivot[1]"),
        (r#"{"surface": {"pivot": {"x": 1}}}"#, "surface.pivot"),
        (r#"{"steps": 2.5, "ks": "a"}"#, "ks"),
        (r#"{"joint_profile": "cubic"}"#, "joint_profile"),
    ] {
        let value: Value = serde_json::from_str(json).unwrap();
        let refused = Params::from_value(value).expect_err(json);
        assert_eq!(refused.param(), key, "{json}: {refused}");
        assert_eq!(Err(refused), tracked(&serde_json::from_str(json).unwrap()), "{json}");
    }
}
