//! JS values in and out of serde, without a JS-specific serde format.
//!
//! Out: serde_json writes the text and `JSON.parse` reads it (one call across the
//! boundary; every number the bindings hand out is a finite f64, which the text
//! carries exactly). In: a plain JS value is walked into a `serde_json::Value`, which
//! the derived `Deserialize` impls read as they read the command line's JSON. Neither
//! direction needs a second serde format, nor serde_json's text parser.

use js_sys::{Array, Error, Object, Reflect};
use serde::Serialize;
use serde_json::{Map, Number, Value};
use wasm_bindgen::{JsCast, JsValue};

/// The deepest nesting `value_of` reads (params need 3: `surface.pivot[0]`), so that
/// a cyclic or absurdly deep object is refused instead of exhausting the stack.
const MAX_DEPTH: usize = 16;

/// The largest integer a JS number holds exactly, 2^53 - 1.
const MAX_SAFE_INTEGER: f64 = 9_007_199_254_740_991.0;

/// A Rust value as a JS value: serde_json's text, read by `JSON.parse`.
pub(crate) fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsValue> {
    let text = serde_json::to_string(value).map_err(|e| Error::new(&e.to_string()))?;
    js_sys::JSON::parse(&text)
}

/// A plain JS value (objects, arrays, strings, numbers, booleans, null) as a JSON
/// value, as `JSON.stringify` would write it: an object's entries that are
/// `undefined` are left out, and elsewhere `undefined` is null; a number that is a safe integer becomes an integer
/// (so it reads as a count), any other finite number an f64 of the same bits, and a
/// non-finite one null; functions, symbols and BigInts are refused.
pub(crate) fn value_of(js: &JsValue) -> Result<Value, String> {
    value_at(js, 0)
}

fn value_at(js: &JsValue, depth: usize) -> Result<Value, String> {
    if depth > MAX_DEPTH {
        return Err(format!("nested more than {MAX_DEPTH} levels deep"));
    }
    if js.is_null() || js.is_undefined() {
        return Ok(Value::Null);
    }
    if let Some(b) = js.as_bool() {
        return Ok(Value::Bool(b));
    }
    if let Some(x) = js.as_f64() {
        return Ok(number(x));
    }
    if let Some(s) = js.as_string() {
        return Ok(Value::String(s));
    }
    if Array::is_array(js) {
        let array: &Array = js.unchecked_ref();
        return array.iter().map(|item| value_at(&item, depth + 1)).collect::<Result<_, _>>().map(Value::Array);
    }
    if js.is_object() && !js.is_function() {
        let object: &Object = js.unchecked_ref();
        let mut map = Map::new();
        for key in Object::keys(object).iter() {
            let name = key.as_string().unwrap_or_default();
            let item = Reflect::get(object, &key).map_err(|_| format!("`{name}` cannot be read"))?;
            if !item.is_undefined() {
                map.insert(name, value_at(&item, depth + 1)?);
            }
        }
        return Ok(Value::Object(map));
    }
    Err("expected plain values (objects, arrays, strings, numbers, booleans)".to_string())
}

/// A JS number as a JSON number: safe integers as integers, as JSON text would read.
fn number(x: f64) -> Value {
    if x.fract() == 0.0 && x.abs() <= MAX_SAFE_INTEGER {
        if x >= 0.0 {
            Value::Number((x as u64).into())
        } else {
            Value::Number((x as i64).into())
        }
    } else {
        Number::from_f64(x).map_or(Value::Null, Value::Number)
    }
}
