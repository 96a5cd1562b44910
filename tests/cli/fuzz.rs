//! Arbitrary input never panics, aborts or yields a non-finite number: proptest over
//! arbitrary bytes, JSON-like text and arbitrary JSON values through every entry of
//! the input path (the params text, `--set` assignments, `Params::from_value`), and
//! the runs it lets through. Bounded: a fixed number of cases, small runs only.

use flexarm::input::{params_of, params_value};
use flexarm::model::validate::output_numbers;
use flexarm::{simulate, Params};
use proptest::prelude::*;
use serde_json::Value;

/// Text built from JSON's own tokens, numbers of every kind and the keys of the
/// params, so that many cases get past the first character.
fn json_like() -> impl Strategy<Value = String> {
    let token = prop_oneof![
        Just("{".to_string()),
        Just("}".to_string()),
        Just("[".to_string()),
        Just("]".to_string()),
        Just(":".to_string()),
        Just(",".to_string()),
        Just("null".to_string()),
        Just("true".to_string()),
        prop::sample::select(vec![
            "\"ks\"",
            "\"steps\"",
            "\"surface\"",
            "\"a\"",
            "\"pivot\"",
            "\"path\"",
            "\"profile\"",
            "\"dwell\"",
            "\"modes\"",
            "\"joint_profile\""
        ])
        .prop_map(str::to_string),
        prop::sample::select(vec![
            "1e309",
            "-1e400",
            "1e-400",
            "0x10",
            "-0",
            "5",
            " 5 ",
            "2.5",
            "1e5",
            "NaN",
            "\"sine\"",
            "\"gaussian\""
        ])
        .prop_map(str::to_string),
        any::<f64>().prop_map(|v| v.to_string()),
        "[a-z\\\\\"]{0,6}".prop_map(|s| format!("\"{s}\"")),
    ];
    prop::collection::vec(token, 0..40).prop_map(|t| t.concat())
}

/// Arbitrary JSON values, nested a few levels.
fn json_value() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<f64>().prop_filter("JSON numbers are finite", |v| v.is_finite()).prop_map(|v| serde_json::json!(v)),
        any::<i64>().prop_map(|v| serde_json::json!(v)),
        "[a-z_]{0,12}".prop_map(Value::String),
    ];
    leaf.prop_recursive(4, 48, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            prop::collection::btree_map(
                prop::sample::select(vec![
                    "ks", "steps", "modes", "surface", "a", "pivot", "path", "u_end", "profile", "dwell", "x"
                ])
                .prop_map(str::to_string),
                inner,
                0..6
            )
            .prop_map(|m| Value::Object(m.into_iter().collect())),
        ]
    })
}

/// `--set` assignments: known and unknown keys, indices, depths, any value text.
fn assignment() -> impl Strategy<Value = String> {
    let key = prop::sample::select(vec![
        "ks",
        "steps",
        "surface.a",
        "surface.pivot[0]",
        "surface.pivot[9]",
        "path.u_end",
        "dwell",
        "modes",
        "a.b.c",
        "ks.x",
        "",
        "surface",
        "beam_points",
        "replay",
        "joint_profile",
    ]);
    let value =
        prop_oneof!["[ -~]{0,12}", Just("1e309".to_string()), Just("[1,2]".to_string()), Just("{}".to_string())];
    (key, value, any::<bool>()).prop_map(|(k, v, eq)| if eq { format!("{k}={v}") } else { format!("{k}{v}") })
}

/// Runs what the input lets through, if it is small, and checks the outcome.
fn run_if_small(p: &Params) -> Result<(), TestCaseError> {
    if output_numbers(p) > 300_000 || p.steps > 3000 {
        return Ok(());
    }
    match simulate(p) {
        Ok(r) => {
            for (c, v) in r.columns() {
                prop_assert!(v.iter().all(|x| x.is_finite()), "{} not finite", c.name);
            }
        }
        Err(e) => prop_assert!(!e.param().is_empty() && !e.to_string().is_empty()),
    }
    Ok(())
}

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig { cases, failure_persistence: None, ..ProptestConfig::default() }
}

proptest! {
    #![proptest_config(config(1500))]

    #[test]
    fn arbitrary_bytes_are_refused_with_a_message_naming_the_key_or_read(bytes in prop::collection::vec(any::<u8>(), 0..512)) {
        let text = String::from_utf8_lossy(&bytes);
        match Params::from_json(&text) {
            // Read: the command line reads the same text, to the same params.
            Ok(p) => {
                let v = params_value("-", &text);
                prop_assert!(v.is_ok(), "{:?}", v);
                prop_assert_eq!(params_of(v.ok(), &[]), Ok(p));
            }
            // Refused: the message names the key (`params` for the text as a whole), and
            // the command line's says the same of its source.
            Err(e) => {
                let key = e.param().to_string();
                prop_assert!(!key.is_empty() && e.to_string().starts_with(&format!("{key}: ")), "{}", e);
                let cli = params_value("-", &text);
                prop_assert_eq!(cli, Err(format!("--params -: {e}")));
            }
        }
    }

    #[test]
    fn json_like_text_is_refused_with_a_short_message_or_read(text in json_like()) {
        match params_value("-", &text) {
            Ok(v) => {
                let p = params_of(Some(v), &[]);
                if let Ok(p) = p {
                    run_if_small(&p)?;
                }
            }
            Err(e) => prop_assert!(e.len() < 2000, "{}", e),
        }
    }
}

proptest! {
    #![proptest_config(config(400))]

    #[test]
    fn arbitrary_json_values_and_assignments_never_panic(v in json_value(), sets in prop::collection::vec(assignment(), 0..4)) {
        let _ = Params::from_value(v.clone());
        match params_of(Some(v), &sets) {
            Ok(p) => run_if_small(&p)?,
            Err(e) => prop_assert!(e.len() < 2000, "{}", e),
        }
    }
}
