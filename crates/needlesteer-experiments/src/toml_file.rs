//! Reading TOML study files into the library's own types, with errors that name the
//! file, the line, the key and what was expected.
//!
//! A file is parsed into toml's spanned document, rearranged where a type takes a value
//! from another table (the controller's `radius` is the needle's), and deserialized.
//! Every error carries a span from toml, from which the line and the key are found.

use crate::ExperimentError;
use serde::de::DeserializeOwned;
use std::borrow::Cow;
use std::ops::Range;
use toml::de::{DeTable, DeValue};
use toml::Spanned;

/// A parsed document: the text and its spanned table.
pub(crate) struct Document<'a> {
    source: &'a str,
    text: &'a str,
    root: Spanned<DeTable<'a>>,
    /// The span of each inherited value, and the key it was written under.
    inherited: Vec<(Range<usize>, String)>,
}

impl<'a> Document<'a> {
    /// Parses `text`; `source` names it in errors.
    pub(crate) fn parse(text: &'a str, source: &'a str) -> Result<Self, ExperimentError> {
        let root = DeTable::parse(text).map_err(|e| Self::error_in(source, text, e))?;
        Ok(Self {
            source,
            text,
            root,
            inherited: Vec::new(),
        })
    }

    fn table_mut(&mut self, name: &str) -> Option<&mut DeTable<'a>> {
        match self.root.get_mut().get_mut(name)?.get_mut() {
            DeValue::Table(t) => Some(t),
            _ => None,
        }
    }

    fn value(&self, table: &str, key: &str) -> Option<&Spanned<DeValue<'a>>> {
        match self.root.get_ref().get(table)?.get_ref() {
            DeValue::Table(t) => t.get(key),
            _ => None,
        }
    }

    /// Gives `to.0` a key `to.1` with the value (and span) of `from.0.from.1`, unless
    /// it has one or there is none to give (creating the table `to.0` if needed).
    pub(crate) fn inherit(&mut self, from: (&str, &str), to: (&'a str, &'a str)) {
        let Some(value) = self.value(from.0, from.1).cloned() else {
            return;
        };
        let span = value.span();
        self.inherited
            .push((span.clone(), format!("{}.{}", from.0, from.1)));
        let root = self.root.get_mut();
        let table = root
            .entry(Spanned::new(span.clone(), Cow::Borrowed(to.0)))
            .or_insert_with(|| Spanned::new(span.clone(), DeValue::Table(DeTable::new())));
        if let DeValue::Table(t) = table.get_mut() {
            if !t.contains_key(to.1) {
                t.insert(Spanned::new(span, Cow::Borrowed(to.1)), value);
            }
        }
    }

    /// An error if `key.0.key.1` is written: `why` says where it belongs.
    pub(crate) fn forbid(&self, key: (&str, &str), why: &str) -> Result<(), ExperimentError> {
        match self.value(key.0, key.1) {
            Some(v) => Err(self.invalid(
                v.span(),
                format!("{}.{}: not a key here ({why})", key.0, key.1),
            )),
            None => Ok(()),
        }
    }

    /// Moves `table.key` to the top level under the name `"table.key"`, so a type can
    /// take the rest of `table` as its own while the file keeps one section.
    pub(crate) fn hoist(&mut self, table: &str, key: &'a str, top: &'a str) {
        let Some(t) = self.table_mut(table) else {
            return;
        };
        if let Some((k, v)) = t.remove_entry(key) {
            self.root
                .get_mut()
                .insert(Spanned::new(k.span(), Cow::Borrowed(top)), v);
        }
    }

    /// Deserializes the (rearranged) document.
    pub(crate) fn deserialize<T: DeserializeOwned>(&self) -> Result<T, ExperimentError> {
        let de = toml::de::Deserializer::from(self.root.clone());
        T::deserialize(de).map_err(|e| self.error(e))
    }

    /// A toml error, with the line and key of its span.
    fn error(&self, e: toml::de::Error) -> ExperimentError {
        let message = e.message().replace('\n', " ");
        self.at(e.span(), message)
    }

    /// An error at `span`, named by the key written there (an inherited value is named
    /// by the key it was written under).
    fn at(&self, span: Option<Range<usize>>, message: String) -> ExperimentError {
        // The root table's span is empty: no key names a file-level error.
        let key = span.as_ref().filter(|s| !s.is_empty()).and_then(|s| {
            match self.inherited.iter().find(|(i, _)| i == s) {
                Some((_, from)) => Some(from.clone()),
                None => key_at(self.root.get_ref(), s, ""),
            }
        });
        located(self.source, self.text, span, key, message)
    }

    fn error_in(source: &str, text: &str, e: toml::de::Error) -> ExperimentError {
        let message = e.message().replace('\n', " ");
        located(source, text, e.span(), None, message)
    }

    /// An error about the value at `span` (from a [`Spanned`] field).
    pub(crate) fn invalid(&self, span: Range<usize>, message: String) -> ExperimentError {
        self.at(Some(span), message)
    }
}

fn located(
    source: &str,
    text: &str,
    span: Option<Range<usize>>,
    key: Option<String>,
    message: String,
) -> ExperimentError {
    let line = span
        .as_ref()
        .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
    let message = match key {
        Some(k) if !message.contains(&k) => format!("{k}: {message}"),
        _ => message,
    };
    ExperimentError::Scenario {
        origin: source.to_string(),
        line,
        message,
    }
}

fn contains(outer: &Range<usize>, inner: &Range<usize>) -> bool {
    outer.start <= inner.start && inner.end <= outer.end
}

/// The dotted path of the innermost key whose key or value span holds `span`. (A
/// table's span is its header, not its keys, so every table is searched.)
fn key_at(table: &DeTable<'_>, span: &Range<usize>, prefix: &str) -> Option<String> {
    table.iter().find_map(|(k, v)| {
        let path = if prefix.is_empty() {
            k.get_ref().to_string()
        } else {
            format!("{prefix}.{}", k.get_ref())
        };
        if contains(&k.span(), span) {
            return Some(path);
        }
        value_key(v, span, &path)
    })
}

/// The path of `span` within the value `v` written at `path`.
fn value_key(v: &Spanned<DeValue<'_>>, span: &Range<usize>, path: &str) -> Option<String> {
    let inner = match v.get_ref() {
        DeValue::Table(t) => key_at(t, span, path),
        DeValue::Array(a) => a
            .iter()
            .enumerate()
            .find_map(|(i, item)| value_key(item, span, &format!("{path}[{i}]"))),
        _ => None,
    };
    inner.or_else(|| contains(&v.span(), span).then(|| path.to_string()))
}
