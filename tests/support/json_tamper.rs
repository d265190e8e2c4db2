//! JSON walking shared by the certificate tamper tests
//! (`tests/tamper_*.rs`): the paths to every number of a certificate, the
//! leaf at a path, and the checker's verdict. Include it with
//!
//! ```ignore
//! #[path = "support/json_tamper.rs"]
//! mod json_tamper;
//! ```

#![allow(dead_code)] // each test file uses the part it needs

use pushproof::check::check_document;
use pushproof::exact::Rational;
use serde_json::Value;

/// Which leaves [`number_paths`] collects.
pub struct Leaves<'a> {
    /// Object keys not descended into (labels, format tags).
    pub skip: &'a [&'a str],
    /// Also skip keys ending in `_f64` (display-only floats).
    pub skip_f64_fields: bool,
    /// Also collect JSON numbers (integers: indices, counts, `bits`), not
    /// only exact-number strings.
    pub json_numbers: bool,
}

/// Paths to every exact-number string leaf (and, if asked, every JSON
/// number) of `v`, outside the skipped keys.
pub fn number_paths(v: &Value, which: &Leaves) -> Vec<Vec<Value>> {
    fn walk(v: &Value, which: &Leaves, path: &mut Vec<Value>, out: &mut Vec<Vec<Value>>) {
        match v {
            Value::Object(m) => {
                for (k, x) in m {
                    if which.skip.contains(&k.as_str())
                        || (which.skip_f64_fields && k.ends_with("_f64"))
                    {
                        continue;
                    }
                    path.push(Value::String(k.clone()));
                    walk(x, which, path, out);
                    path.pop();
                }
            }
            Value::Array(a) => {
                for (i, x) in a.iter().enumerate() {
                    path.push(Value::from(i));
                    walk(x, which, path, out);
                    path.pop();
                }
            }
            Value::String(s) if Rational::parse(s).is_ok() => out.push(path.clone()),
            Value::Number(_) if which.json_numbers => out.push(path.clone()),
            _ => {}
        }
    }
    let mut out = Vec::new();
    walk(v, which, &mut Vec::new(), &mut out);
    out
}

/// Visit every node below `v` (object fields and array elements, in
/// pre-order: a node before its children) with its path.
fn visit(v: &Value, path: &mut Vec<Value>, f: &mut dyn FnMut(&[Value], &Value)) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                path.push(Value::String(k.clone()));
                f(path, x);
                visit(x, path, f);
                path.pop();
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                path.push(Value::from(i));
                f(path, x);
                visit(x, path, f);
                path.pop();
            }
        }
        _ => {}
    }
}

/// Paths to every object field and array element of `v` (for dropping),
/// a node before its children.
pub fn node_paths(v: &Value) -> Vec<Vec<Value>> {
    let mut out = Vec::new();
    visit(v, &mut Vec::new(), &mut |p, _| out.push(p.to_vec()));
    out
}

/// Paths to every leaf of `v` (a value that is neither an object nor an
/// array, `null` included), in document order.
pub fn leaf_paths(v: &Value) -> Vec<Vec<Value>> {
    let mut out = Vec::new();
    visit(v, &mut Vec::new(), &mut |p, x| {
        if !x.is_object() && !x.is_array() {
            out.push(p.to_vec());
        }
    });
    out
}

/// `path` as a JSON pointer (`/steps/0/rest`), for `Value::pointer`.
pub fn pointer(path: &[Value]) -> String {
    path.iter()
        .map(|k| match k {
            Value::String(s) => format!("/{}", s.replace('~', "~0").replace('/', "~1")),
            other => format!("/{other}"),
        })
        .collect()
}

/// The value at `path` (object keys and array indices).
pub fn at<'a>(v: &'a mut Value, path: &[Value]) -> &'a mut Value {
    path.iter().fold(v, |v, k| match k {
        Value::String(s) => &mut v[s.as_str()],
        Value::Number(n) => &mut v[n.as_u64().unwrap() as usize],
        _ => unreachable!(),
    })
}

/// The locations of the checker's violations, or `None` if the document is
/// unusable.
pub fn verdict(v: &Value) -> Option<Vec<String>> {
    check_document(v)
        .ok()
        .map(|r| r.violations.into_iter().map(|x| x.location).collect())
}
